// Core headers first: they bring GL/glew.h, which must precede any GL header Qt might pull in.
#include "core/datatypes.h"
#include "core/gl/glcontext.h"
#include "core/image/image.h"
#include "core/properties.h"
#include "core/strutil.h"

#include "apps/editor/canvas.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include "apps/editor/editordocument.h"

namespace lucent::editor {

namespace {

QString qstr(const std::string& s) { return QString::fromStdString(s); }

const Outport<RenderTarget>* asImagePort(const OutportBase* o) {
    // Port types are matched by name across libraries, as core's InportBase::accepts does.
    if (!o || std::string(o->dataTypeName()) != PortTraits<RenderTarget>::name) return nullptr;
    return static_cast<const Outport<RenderTarget>*>(o);
}

/// Render targets hold premultiplied color, which is what QImage's premultiplied format
/// wants; clamping color to alpha keeps the data valid for Qt's compositing.
QImage toQImage(const Image& img) {
    QImage out(img.width, img.height, QImage::Format_RGBA8888_Premultiplied);
    auto to8 = [](float v) { return static_cast<uchar>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
    for (int y = 0; y < img.height; ++y) {
        uchar* row = out.scanLine(y);
        for (int x = 0; x < img.width; ++x) {
            float r = img.at(x, y, 0);
            float g = img.channels > 1 ? img.at(x, y, 1) : r;
            float b = img.channels > 2 ? img.at(x, y, 2) : r;
            float a = img.channels > 3 ? std::clamp(img.at(x, y, 3), 0.0f, 1.0f) : 1.0f;
            row[4 * x + 0] = to8(std::min(r, a));
            row[4 * x + 1] = to8(std::min(g, a));
            row[4 * x + 2] = to8(std::min(b, a));
            row[4 * x + 3] = to8(a);
        }
    }
    return out;
}

CameraProperty* cameraOf(const Processor& p) {
    for (auto* prop : p.properties())
        if (auto* c = dynamic_cast<CameraProperty*>(prop)) return c;
    return nullptr;
}

}  // namespace

// ---- RenderController

RenderController::RenderController(EditorDocument& doc, GLContext* gl, ShaderManager* shaders,
                                   QObject* parent)
    : QObject(parent), doc_(doc), gl_(gl), shaders_(shaders) {
    timer_.setSingleShot(true);
    timer_.setInterval(0);
    connect(&timer_, &QTimer::timeout, this, &RenderController::renderNow);
    connect(&doc_, &EditorDocument::networkAboutToReset, this, [this] { detach(); });
    connect(&doc_, &EditorDocument::networkReset, this, [this] {
        attach();
        port_.clear();
        emit portsChanged();
        requestRender();
    });
    connect(&doc_, &EditorDocument::networkChanged, this, &RenderController::requestRender);
    connect(&doc_, &EditorDocument::nodeAdded, this, &RenderController::portsChanged);
    // Queued: the processor is still in the network while it is being removed.
    connect(&doc_, &EditorDocument::nodeRemoving, this, &RenderController::portsChanged,
            Qt::QueuedConnection);
    attach();
}

RenderController::~RenderController() { detach(); }

void RenderController::detach() {
    // Processors release their GL resources in deinitialize(): the context must be current.
    if (gl_) gl_->makeCurrent();
    evaluator_.reset();
}

void RenderController::attach() {
    // A new network says its errors and warnings anew.
    lastErrors_.clear();
    lastWarnings_.clear();
    evaluator_ = std::make_unique<Evaluator>(doc_.network(), gl_, shaders_);
    evaluator_->setProgressCallback([this](const Processor& p, double fraction) {
        emit progress(QString::fromStdString(p.name()), fraction);
    });
}

std::vector<std::string> RenderController::imagePorts() const {
    std::vector<std::string> out;
    for (auto& p : doc_.network().processors())
        for (auto* o : p->outports())
            if (asImagePort(o)) out.push_back(o->path());
    return out;
}

std::string RenderController::defaultPort() const {
    const Network& net = doc_.network();
    for (auto& p : net.processors()) {
        if (!p->isSink()) continue;
        for (auto* in : p->inports())
            if (asImagePort(in->connectedOutport())) return in->connectedOutport()->path();
    }
    for (auto& p : net.processors()) {
        if (!p->isSink()) continue;
        for (auto* o : p->outports())
            if (asImagePort(o)) return o->path();
    }
    auto all = imagePorts();
    return all.empty() ? std::string() : all.back();
}

void RenderController::setPort(const std::string& path) {
    if (path == port_) return;
    port_ = path;
    requestRender();
}

std::string RenderController::port() const {
    if (!port_.empty()) {
        try {
            if (asImagePort(dynamic_cast<OutportBase*>(&doc_.network().findPort(port_))))
                return port_;
        } catch (const std::exception&) {
            // The chosen port went away with its processor: fall back to the default.
        }
    }
    return defaultPort();
}

Processor* RenderController::producer() const {
    std::string path = port();
    if (path.empty()) return nullptr;
    try {
        return doc_.network().findPort(path).processor();
    } catch (const std::exception&) {
        return nullptr;
    }
}

std::string RenderController::cameraPath() const {
    Processor* p = producer();
    if (!p) return {};
    if (auto* c = cameraOf(*p)) return c->path();
    for (Processor* up : doc_.network().upstream(*p))
        if (auto* c = cameraOf(*up)) return c->path();
    return {};
}

void RenderController::requestRender() { timer_.start(); }

void RenderController::setAdaptiveResolution(bool on) {
    adaptiveOn_ = on;
    if (!on && renderedScale_ != 1.0) requestRender();  // replace the reduced frame
}

void RenderController::setInteractiveBudget(double ms, double minScale) {
    adaptive_ = AdaptiveResolution(ms, minScale);
}

// The scale is applied when a frame renders, not here: a click without a move re-renders
// nothing.
void RenderController::beginInteraction() { interacting_ = true; }

void RenderController::endInteraction() {
    if (!interacting_) return;
    interacting_ = false;
    if (renderedScale_ != 1.0) requestRender();  // the final frame, full size
}

void RenderController::renderNow() {
    timer_.stop();
    if (!evaluator_) return;
    Processor* p = producer();
    if (!p) {
        image_ = QImage();
        status_.clear();
        emit rendered(image_);
        return;
    }
    // Only what the shown image needs runs: sinks (file writers) wait for runSinks().
    EvaluationReport report;
    try {
        if (gl_) gl_->makeCurrent();
        const bool adapt = interacting_ && adaptiveOn_;
        evaluator_->setImageScale(adapt ? adaptive_.scale() : 1.0);
        renderedScale_ = evaluator_->imageScale();
        const auto start = std::chrono::steady_clock::now();
        report = evaluator_->evaluate({p});
        ++renders_;
        if (adapt) {
            // The next interactive frame's scale, from what this one cost at its scale.
            const double ms = std::chrono::duration<double, std::milli>(
                                  std::chrono::steady_clock::now() - start).count();
            adaptive_.update(ms, renderedScale_);
        }
        auto* out = asImagePort(dynamic_cast<OutportBase*>(&doc_.network().findPort(port())));
        auto rt = out ? out->data() : nullptr;
        image_ = rt ? toQImage(rt->readImage()) : QImage();
        status_.clear();
        if (image_.isNull())
            if (const ProcessorRun* run = report.find(p->name()))
                status_ = qstr(p->label() + ": " + (run->note.empty() ? "no output" : run->note));
    } catch (const std::exception& e) {
        report.errors.push_back(std::string("evaluation: ") + e.what());
        image_ = QImage();
        status_ = QString::fromUtf8(e.what());
    }
    handleReport(report);
    emit rendered(image_);
}

void RenderController::runSinks() {
    if (!evaluator_) return;
    EvaluationReport report;
    try {
        if (gl_) gl_->makeCurrent();
        evaluator_->setImageScale(1.0);  // files are written at the network's size
        report = evaluator_->evaluate();
    } catch (const std::exception& e) {
        report.errors.push_back(std::string("evaluation: ") + e.what());
    }
    handleReport(report);
    for (auto& f : report.outputs) emit logMessage("wrote " + qstr(f.string()), 0);
    if (report.outputs.empty() && report.ok()) emit logMessage("no sink wrote a file", 1);
    requestRender();
}

void RenderController::handleReport(const EvaluationReport& report) {
    report_ = report;
    // Repeating the same failure on every frame would drown the log.
    if (report.errors != lastErrors_) {
        for (auto& e : report.errors) emit logMessage(qstr(e), 2);
        if (report.errors.empty() && !lastErrors_.empty())
            emit logMessage("evaluation succeeds again", 0);
        lastErrors_ = report.errors;
    }
    // A warning once while its processor repeats it (every frame of an orbit does), again
    // once a run of that processor came without it. A processor that did not run this frame
    // still stands by what it said; one no longer in the network (removed, renamed) does not.
    // A report without runs (the evaluation threw) changes nothing.
    std::vector<std::string> standing;
    for (const std::string& w : lastWarnings_) {
        bool present = report.runs.empty(), rerun = false;
        for (const ProcessorRun& run : report.runs) {
            if (!run.processor || w.rfind(run.processor->label() + ": ", 0) != 0) continue;
            present = true;
            rerun = run.ran;
        }
        if (present && !rerun) standing.push_back(w);
    }
    for (const std::string& w : report.warnings) {
        if (std::find(lastWarnings_.begin(), lastWarnings_.end(), w) == lastWarnings_.end())
            emit logMessage(qstr(w), 1);
        appendUnique(standing, w);
    }
    lastWarnings_ = std::move(standing);
    emit reportReady(report_);
}

// ---- Canvas

Canvas::Canvas(EditorDocument& doc, RenderController& renderer, QWidget* parent)
    : QWidget(parent), doc_(doc), renderer_(renderer) {
    setMinimumSize(200, 200);
    setMouseTracking(false);
    setFocusPolicy(Qt::ClickFocus);
    setToolTip(tr("Left drag: rotate · Right or Shift+left drag: pan · Wheel: zoom"));
    connect(&renderer_, &RenderController::rendered, this, &Canvas::setImage);
    wheelEnd_.setSingleShot(true);
    wheelEnd_.setInterval(300);
    connect(&wheelEnd_, &QTimer::timeout, &renderer_, &RenderController::endInteraction);
    // The pause that ends a zoom counts from the last frame: a frame longer than the pause
    // must not end the interaction between two wheel steps.
    connect(&renderer_, &RenderController::rendered, this, [this] {
        if (wheelEnd_.isActive()) wheelEnd_.start();
    });
}

void Canvas::setImage(const QImage& image) {
    image_ = image;
    update();
}

QRect Canvas::imageRect() const {
    if (image_.isNull()) return rect();
    QSize s = image_.size().scaled(size(), Qt::KeepAspectRatio);
    return QRect(QPoint((width() - s.width()) / 2, (height() - s.height()) / 2), s);
}

void Canvas::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), QColor(24, 26, 31));
    if (image_.isNull()) {
        p.setPen(QColor(140, 145, 155));
        QString text = renderer_.port().empty() ? tr("No image port in the network")
                                                : tr("No image") + "\n" + renderer_.statusText();
        p.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap, text);
        return;
    }
    // A checkerboard shows where the image is transparent.
    QRect r = imageRect();
    const int cell = 12;
    for (int y = r.top(); y < r.bottom(); y += cell)
        for (int x = r.left(); x < r.right(); x += cell)
            p.fillRect(QRect(x, y, cell, cell).intersected(r),
                       ((x - r.left()) / cell + (y - r.top()) / cell) % 2 ? QColor(60, 60, 60)
                                                                          : QColor(90, 90, 90));
    p.setRenderHint(QPainter::SmoothPixmapTransform);
    p.drawImage(r, image_);
}

void Canvas::mousePressEvent(QMouseEvent* e) {
    if (e->button() == Qt::LeftButton && !(e->modifiers() & Qt::ShiftModifier)) drag_ = Drag::Rotate;
    else if (e->button() == Qt::LeftButton || e->button() == Qt::RightButton ||
             e->button() == Qt::MiddleButton)
        drag_ = Drag::Pan;
    last_ = e->position().toPoint();
    // One drag is one undo step.
    doc_.breakMerge();
    if (drag_ != Drag::None) {
        wheelEnd_.stop();  // a zoom's pending end must not end this drag
        renderer_.beginInteraction();
    }
}

void Canvas::mouseMoveEvent(QMouseEvent* e) {
    if (drag_ == Drag::None) return;
    QPoint pos = e->position().toPoint();
    QPoint delta = pos - last_;
    last_ = pos;
    if (!delta.isNull()) applyCamera(drag_, delta, 0.0);
}

void Canvas::mouseReleaseEvent(QMouseEvent*) {
    if (drag_ != Drag::None) renderer_.endInteraction();
    drag_ = Drag::None;
}

void Canvas::wheelEvent(QWheelEvent* e) {
    double steps = e->angleDelta().y() / 120.0;
    if (steps != 0.0) {
        if (drag_ == Drag::None) {
            renderer_.beginInteraction();
            wheelEnd_.start();
        }
        applyCamera(Drag::None, {}, steps);
    }
    e->accept();
}

void Canvas::applyCamera(Drag mode, QPoint delta, double zoomSteps) {
    std::string path = renderer_.cameraPath();
    if (path.empty()) return;
    CameraProperty* prop = nullptr;
    try {
        prop = dynamic_cast<CameraProperty*>(&doc_.network().findProperty(path));
    } catch (const std::exception&) {
        return;  // the camera's processor is gone; the next render picks another
    }
    if (!prop) return;
    Camera cam = prop->get();
    glm::vec3 offset = cam.eye - cam.center;
    float dist = glm::length(offset);
    if (dist <= 0.0f) return;
    glm::vec3 viewDir = -offset / dist;
    glm::vec3 up = glm::normalize(cam.up - glm::dot(cam.up, viewDir) * viewDir);
    glm::vec3 right = glm::normalize(glm::cross(viewDir, up));
    const float pixels = float(std::max(1, imageRect().height()));

    if (mode == Drag::Rotate) {
        // Trackball: horizontal motion turns about the view's up axis, vertical about its
        // right axis, both through the center; 180 degrees across the image height.
        float yaw = -float(delta.x()) / pixels * 180.0f;
        float pitch = -float(delta.y()) / pixels * 180.0f;
        glm::mat4 rot = glm::rotate(glm::mat4(1.0f), glm::radians(yaw), up) *
                        glm::rotate(glm::mat4(1.0f), glm::radians(pitch), right);
        cam.eye = cam.center + glm::vec3(rot * glm::vec4(offset, 0.0f));
        cam.up = glm::normalize(glm::vec3(rot * glm::vec4(up, 0.0f)));
    } else if (mode == Drag::Pan) {
        float visible = cam.projection == Camera::Projection::Orthographic
                            ? cam.orthoHeight
                            : 2.0f * dist * std::tan(glm::radians(cam.fovy) * 0.5f);
        float scale = visible / pixels;
        glm::vec3 shift = (-float(delta.x()) * right + float(delta.y()) * up) * scale;
        cam.eye += shift;
        cam.center += shift;
    } else if (zoomSteps != 0.0) {
        float factor = float(std::pow(0.85, zoomSteps));
        if (cam.projection == Camera::Projection::Orthographic)
            cam.orthoHeight = std::max(1e-4f, cam.orthoHeight * factor);
        else
            cam.eye = cam.center + offset * std::max(factor, 1e-3f / dist);
    }
    std::string error;
    if (!doc_.setProperty(path, cameraToString(cam), &error))
        emit renderer_.logMessage(QString::fromStdString(error), 2);
}

}  // namespace lucent::editor
