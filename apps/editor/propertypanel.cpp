#include "core/datatypes.h"
#include "core/network.h"
#include "core/properties.h"
#include "core/strutil.h"

#include "apps/editor/propertypanel.h"

#include <algorithm>
#include <cmath>

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QPointer>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>

#include "apps/editor/editordocument.h"

namespace lucent::editor {

namespace {

QString qstr(const std::string& s) { return QString::fromStdString(s); }

QColor toQColor(const glm::vec4& c) { return QColor::fromRgbF(c.r, c.g, c.b, c.a); }
QColor toQColor(const glm::dvec4& c) {
    return QColor::fromRgbF(float(std::clamp(c.r, 0.0, 1.0)), float(std::clamp(c.g, 0.0, 1.0)),
                            float(std::clamp(c.b, 0.0, 1.0)), 1.0f);
}

QIcon swatch(const QColor& c) {
    QPixmap pm(28, 16);
    pm.fill(Qt::transparent);
    QPainter p(&pm);
    for (int y = 0; y < 16; y += 4)
        for (int x = 0; x < 28; x += 4)
            p.fillRect(x, y, 4, 4, ((x + y) / 4) % 2 ? QColor(200, 200, 200) : QColor(120, 120, 120));
    p.fillRect(pm.rect(), c);
    p.setPen(Qt::black);
    p.drawRect(pm.rect().adjusted(0, 0, -1, -1));
    return QIcon(pm);
}

constexpr int kSliderSteps = 1000;
constexpr int kHistogramBins = 128;

}  // namespace

// ---- TransferFunctionEditor

TransferFunctionEditor::TransferFunctionEditor(QWidget* parent) : QWidget(parent) {
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    setMinimumHeight(120);
    setToolTip(tr("Drag keys (x: intensity, y: opacity) · double-click: add key / pick color · "
                  "right-click a key: remove"));
}

void TransferFunctionEditor::setTransferFunction(const TransferFunction& tf) {
    if (dragged_ >= 0) return;  // the drag itself is the source of truth meanwhile
    keys_ = tf.keys();
    update();
}

void TransferFunctionEditor::setHistogram(std::vector<double> bins) {
    bins_ = std::move(bins);
    update();
}

QRectF TransferFunctionEditor::plotRect() const { return QRectF(rect()).adjusted(7, 7, -7, -19); }

QPointF TransferFunctionEditor::toWidget(float x, float alpha) const {
    QRectF r = plotRect();
    return {r.left() + x * r.width(), r.bottom() - std::clamp(alpha, 0.0f, 1.0f) * r.height()};
}

int TransferFunctionEditor::keyAt(QPointF pos) const {
    int best = -1;
    double bestD = 8.0;
    for (std::size_t i = 0; i < keys_.size(); ++i) {
        QPointF k = toWidget(keys_[i].x, keys_[i].rgba.a);
        double d = std::hypot(k.x() - pos.x(), k.y() - pos.y());
        if (d <= bestD) {
            bestD = d;
            best = int(i);
        }
    }
    return best;
}

void TransferFunctionEditor::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), QColor(28, 31, 38));
    QRectF r = plotRect();
    p.setPen(QColor(60, 64, 74));
    p.drawRect(r);

    // Histogram on a log scale: the background voxels would flatten everything else.
    if (!bins_.empty()) {
        double maxLog = 0;
        for (double b : bins_) maxLog = std::max(maxLog, std::log1p(b));
        if (maxLog > 0) {
            QPainterPath hist(QPointF(r.left(), r.bottom()));
            for (std::size_t i = 0; i < bins_.size(); ++i) {
                double h = std::log1p(bins_[i]) / maxLog * r.height();
                qreal x0 = r.left() + r.width() * qreal(i) / qreal(bins_.size());
                qreal x1 = r.left() + r.width() * qreal(i + 1) / qreal(bins_.size());
                hist.lineTo(x0, r.bottom() - h);
                hist.lineTo(x1, r.bottom() - h);
            }
            hist.lineTo(r.right(), r.bottom());
            p.fillPath(hist, QColor(95, 100, 112, 150));
        }
    }
    if (keys_.empty()) return;
    TransferFunction tf(keys_);
    // The function: color under the opacity curve, and a color bar below the plot.
    for (int px = 0; px < int(r.width()); ++px) {
        double x = (px + 0.5) / r.width();
        glm::dvec4 c = tf.sample(x);
        QColor col = toQColor(c);
        qreal top = r.bottom() - std::clamp(c.a, 0.0, 1.0) * r.height();
        col.setAlphaF(0.55f);
        p.setPen(col);
        p.drawLine(QPointF(r.left() + px + 0.5, r.bottom()), QPointF(r.left() + px + 0.5, top));
        p.setPen(toQColor(c));
        p.drawLine(QPointF(r.left() + px + 0.5, r.bottom() + 5), QPointF(r.left() + px + 0.5, r.bottom() + 14));
    }
    QPolygonF line;
    line << toWidget(0.0f, keys_.front().rgba.a);
    for (auto& k : keys_) line << toWidget(k.x, k.rgba.a);
    line << toWidget(1.0f, keys_.back().rgba.a);
    p.setPen(QPen(QColor(235, 235, 235), 1.5));
    p.drawPolyline(line);
    for (std::size_t i = 0; i < keys_.size(); ++i) {
        auto& k = keys_[i];
        p.setBrush(toQColor(glm::vec4(glm::vec3(k.rgba), 1.0f)));
        p.setPen(QPen(int(i) == dragged_ ? QColor(240, 192, 64) : Qt::white, 1.5));
        p.drawEllipse(toWidget(k.x, k.rgba.a), 5, 5);
    }
}

void TransferFunctionEditor::emitEdited() {
    update();
    emit edited(TransferFunction(keys_));
}

void TransferFunctionEditor::mousePressEvent(QMouseEvent* e) {
    int k = keyAt(e->position());
    if (k < 0) return;
    if (e->button() == Qt::RightButton) {
        if (keys_.size() <= 1) return;
        emit editStarted();
        keys_.erase(keys_.begin() + k);
        emitEdited();
        return;
    }
    if (e->button() == Qt::LeftButton) {
        emit editStarted();
        dragged_ = k;
        update();
    }
}

void TransferFunctionEditor::mouseMoveEvent(QMouseEvent* e) {
    if (dragged_ < 0) return;
    QRectF r = plotRect();
    float x = float((e->position().x() - r.left()) / r.width());
    float a = float((r.bottom() - e->position().y()) / r.height());
    // Keys keep their order: a key moves between its neighbours.
    float lo = dragged_ > 0 ? keys_[dragged_ - 1].x : 0.0f;
    float hi = dragged_ + 1 < int(keys_.size()) ? keys_[dragged_ + 1].x : 1.0f;
    keys_[dragged_].x = std::clamp(x, lo, hi);
    keys_[dragged_].rgba.a = std::clamp(a, 0.0f, 1.0f);
    emitEdited();
}

void TransferFunctionEditor::mouseReleaseEvent(QMouseEvent*) {
    dragged_ = -1;
    update();
}

void TransferFunctionEditor::mouseDoubleClickEvent(QMouseEvent* e) {
    if (e->button() != Qt::LeftButton) return;
    dragged_ = -1;
    int k = keyAt(e->position());
    if (k >= 0) {
        glm::vec4& c = keys_[k].rgba;
        QColor chosen = QColorDialog::getColor(QColor::fromRgbF(c.r, c.g, c.b), this, tr("Key color"));
        if (!chosen.isValid()) return;
        emit editStarted();
        c = glm::vec4(chosen.redF(), chosen.greenF(), chosen.blueF(), c.a);
        emitEdited();
        return;
    }
    QRectF r = plotRect();
    float x = std::clamp(float((e->position().x() - r.left()) / r.width()), 0.0f, 1.0f);
    float a = std::clamp(float((r.bottom() - e->position().y()) / r.height()), 0.0f, 1.0f);
    glm::dvec4 c = TransferFunction(keys_).sample(x);
    emit editStarted();
    keys_.push_back({x, glm::vec4(glm::vec3(c), a)});
    std::stable_sort(keys_.begin(), keys_.end(), [](auto& l, auto& r2) { return l.x < r2.x; });
    emitEdited();
}

// ---- PropertyPanel

PropertyPanel::PropertyPanel(EditorDocument& doc, QWidget* parent) : QScrollArea(parent), doc_(doc) {
    setWidgetResizable(true);
    setFrameShape(QFrame::NoFrame);
    connect(&doc_, &EditorDocument::propertyValueChanged, this, [this](const QString& path) {
        auto it = refreshers_.find(path.toStdString());
        if (it != refreshers_.end()) it->second();
    });
    connect(&doc_, &EditorDocument::nodeRemoving, this, [this](const QString& name) {
        if (name == name_) showProcessor(QString());
    });
    connect(&doc_, &EditorDocument::networkReset, this, [this] { showProcessor(QString()); });
    connect(&doc_, &EditorDocument::linksChanged, this, [this] {
        if (!name_.isEmpty()) rebuild();
    });
    rebuild();
}

void PropertyPanel::showProcessor(const QString& name) {
    if (name == name_ && widget()) return;
    name_ = name;
    rebuild();
}

void PropertyPanel::commit(const std::string& path, const std::string& value) {
    std::string error;
    if (!doc_.setProperty(path, value, &error)) {
        emit message(qstr(error), 2);
        auto it = refreshers_.find(path);
        if (it != refreshers_.end()) it->second();
    }
}

void PropertyPanel::rebuild() {
    refreshers_.clear();
    tfEditors_.clear();
    // Rebuilds can start inside a handler of one of the old widgets (a context menu's
    // action): the old page must outlive that handler.
    if (QWidget* old = takeWidget()) old->deleteLater();
    auto* page = new QWidget;
    auto* outer = new QVBoxLayout(page);
    Processor* p = name_.isEmpty() ? nullptr : doc_.network().processor(name_.toStdString());
    if (!p) {
        name_.clear();
        auto* hint = new QLabel(tr("Select a processor in the graph to edit its properties."));
        hint->setWordWrap(true);
        hint->setStyleSheet("color: #8a8f99;");
        outer->addWidget(hint);
        outer->addStretch();
        setWidget(page);
        return;
    }
    auto* header = new QLabel(QStringLiteral("<b>%1</b> &nbsp;<span style='color:#9aa0ab'>%2</span>"
                                             "<br><small>%3</small>")
                                  .arg(qstr(p->name()).toHtmlEscaped(), qstr(p->info().type),
                                       qstr(p->info().description).toHtmlEscaped()));
    header->setWordWrap(true);
    outer->addWidget(header);
    auto* form = new QFormLayout;
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    form->setLabelAlignment(Qt::AlignLeft | Qt::AlignVCenter);
    outer->addLayout(form);
    for (Property* prop : p->properties()) {
        bool linked = false;
        for (auto& l : doc_.network().links())
            if (l.a == prop || l.b == prop) linked = true;
        auto* label = new QLabel(qstr(prop->label()) + (linked ? QStringLiteral(" \u21c4") : QString()));
        label->setToolTip(QStringLiteral("<b>%1</b> (%2)<br>%3<br><i>%4</i>%5<br>Right-click: reset, link, unlink")
                              .arg(qstr(prop->id()), prop->typeName(),
                                   qstr(prop->description()).toHtmlEscaped(),
                                   qstr(prop->constraints()).toHtmlEscaped(),
                                   linked ? QStringLiteral("<br>linked") : QString()));
        label->setContextMenuPolicy(Qt::CustomContextMenu);
        connect(label, &QLabel::customContextMenuRequested, this, [this, prop, label](const QPoint& pos) {
            showLinkMenu(*prop, label->mapToGlobal(pos));
        });
        form->addRow(label, makeEditor(*prop));
    }
    outer->addStretch();
    setWidget(page);
    refreshHistograms();
}

QWidget* PropertyPanel::makeEditor(Property& prop) {
    const std::string path = prop.path();

    if (auto* fp = dynamic_cast<FloatProperty*>(&prop)) {
        auto* w = new QWidget;
        auto* row = new QHBoxLayout(w);
        row->setContentsMargins(0, 0, 0, 0);
        const double lo = fp->min(), hi = fp->max();
        const bool sliderOk = std::isfinite(lo) && std::isfinite(hi) && hi > lo && hi - lo < 1e7;
        auto* spin = new QDoubleSpinBox;
        spin->setRange(lo, hi);
        spin->setDecimals(hi - lo > 100 ? 2 : 4);
        spin->setSingleStep(sliderOk ? std::max((hi - lo) / 100.0, 1e-4) : 0.1);
        spin->setKeyboardTracking(false);
        QSlider* slider = nullptr;
        if (sliderOk) {
            slider = new QSlider(Qt::Horizontal);
            slider->setRange(0, kSliderSteps);
            row->addWidget(slider, 1);
            connect(slider, &QSlider::sliderPressed, this, [this] { doc_.breakMerge(); });
            connect(slider, &QSlider::valueChanged, this, [this, path, lo, hi](int v) {
                commit(path, formatFloat(float(lo + (hi - lo) * v / kSliderSteps)));
            });
        }
        row->addWidget(spin);
        connect(spin, &QDoubleSpinBox::valueChanged, this,
                [this, path](double v) { commit(path, formatFloat(float(v))); });
        QPointer<QDoubleSpinBox> sp(spin);
        QPointer<QSlider> sl(slider);
        auto refresh = [fp, sp, sl, lo, hi] {
            if (sp) {
                QSignalBlocker b(sp);
                sp->setValue(fp->get());
            }
            if (sl) {
                QSignalBlocker b(sl);
                sl->setValue(int(std::lround((fp->get() - lo) / (hi - lo) * kSliderSteps)));
            }
        };
        refresh();
        refreshers_[path] = refresh;
        return w;
    }

    if (auto* ip = dynamic_cast<IntProperty*>(&prop)) {
        auto* spin = new QSpinBox;
        spin->setRange(ip->min(), ip->max());
        spin->setKeyboardTracking(false);
        connect(spin, &QSpinBox::valueChanged, this,
                [this, path](int v) { commit(path, std::to_string(v)); });
        QPointer<QSpinBox> sp(spin);
        auto refresh = [ip, sp] {
            if (!sp) return;
            QSignalBlocker b(sp);
            sp->setValue(ip->get());
        };
        refresh();
        refreshers_[path] = refresh;
        return spin;
    }

    if (auto* bp = dynamic_cast<BoolProperty*>(&prop)) {
        auto* box = new QCheckBox;
        connect(box, &QCheckBox::toggled, this, [this, path](bool on) {
            doc_.breakMerge();
            commit(path, on ? "true" : "false");
        });
        QPointer<QCheckBox> bx(box);
        auto refresh = [bp, bx] {
            if (!bx) return;
            QSignalBlocker b(bx);
            bx->setChecked(bp->get());
        };
        refresh();
        refreshers_[path] = refresh;
        return box;
    }

    if (auto* op = dynamic_cast<OptionProperty*>(&prop)) {
        auto* combo = new QComboBox;
        for (auto& o : op->options()) combo->addItem(qstr(o.label), qstr(o.key));
        connect(combo, &QComboBox::currentIndexChanged, this, [this, path, combo](int i) {
            if (i < 0) return;
            doc_.breakMerge();
            commit(path, combo->itemData(i).toString().toStdString());
        });
        QPointer<QComboBox> cb(combo);
        auto refresh = [op, cb] {
            if (!cb) return;
            QSignalBlocker b(cb);
            cb->setCurrentIndex(op->selectedIndex());
        };
        refresh();
        refreshers_[path] = refresh;
        return combo;
    }

    if (auto* cp = dynamic_cast<ColorProperty*>(&prop)) {
        auto* button = new QPushButton;
        connect(button, &QPushButton::clicked, this, [this, cp, path] {
            QColor chosen = QColorDialog::getColor(toQColor(cp->get()), this,
                                                   qstr(cp->label()), QColorDialog::ShowAlphaChannel);
            if (!chosen.isValid()) return;
            doc_.breakMerge();
            commit(path, formatVec(glm::vec4(chosen.redF(), chosen.greenF(), chosen.blueF(),
                                             chosen.alphaF())));
        });
        QPointer<QPushButton> bt(button);
        auto refresh = [cp, bt] {
            if (!bt) return;
            bt->setIcon(swatch(toQColor(cp->get())));
            bt->setText(qstr(cp->toString()));
        };
        refresh();
        refreshers_[path] = refresh;
        return button;
    }

    if (auto* fp = dynamic_cast<FileProperty*>(&prop)) {
        auto* w = new QWidget;
        auto* row = new QHBoxLayout(w);
        row->setContentsMargins(0, 0, 0, 0);
        auto* edit = new QLineEdit;
        auto* browse = new QToolButton;
        browse->setText("\u2026");
        browse->setToolTip(tr("Choose a file"));
        row->addWidget(edit, 1);
        row->addWidget(browse);
        connect(edit, &QLineEdit::editingFinished, this, [this, path, edit] {
            doc_.breakMerge();
            commit(path, edit->text().toStdString());
        });
        connect(browse, &QToolButton::clicked, this, [this, fp, path] {
            auto resolved = fp->resolved();
            QString start = resolved.empty() ? qstr(doc_.network().baseDirectory().string())
                                             : qstr(resolved.string());
            QString filter = qstr(fp->filter());
            QString file = fp->mode() == FileProperty::Mode::Open
                               ? QFileDialog::getOpenFileName(this, qstr(fp->label()), start, filter)
                               : QFileDialog::getSaveFileName(this, qstr(fp->label()), start, filter);
            if (file.isEmpty()) return;
            // Paths inside the network's folder stay relative, so the network can move.
            std::filesystem::path chosen = file.toStdString();
            auto base = doc_.network().baseDirectory();
            auto rel = chosen.lexically_relative(base);
            if (!doc_.network().filePath().empty() && !rel.empty() && *rel.begin() != "..")
                chosen = rel;
            doc_.breakMerge();
            commit(path, chosen.string());
        });
        QPointer<QLineEdit> ed(edit);
        auto refresh = [fp, ed] {
            if (!ed) return;
            QSignalBlocker b(ed);
            ed->setText(qstr(fp->get()));
            ed->setCursorPosition(0);
        };
        refresh();
        refreshers_[path] = refresh;
        return w;
    }

    // Everything else (string, camera, light, vec3, transfer function, plugin types): the
    // exact string form, which every property parses.
    auto* edit = new QLineEdit;
    edit->setToolTip(qstr(prop.constraints()));
    connect(edit, &QLineEdit::editingFinished, this, [this, path, edit] {
        if (!edit->isModified()) return;
        edit->setModified(false);
        doc_.breakMerge();
        commit(path, edit->text().toStdString());
    });
    QPointer<QLineEdit> ed(edit);
    Property* pp = &prop;
    std::function<void()> refresh = [pp, ed] {
        if (!ed) return;
        QSignalBlocker b(ed);
        ed->setText(qstr(pp->toString()));
        ed->setCursorPosition(0);
        ed->setModified(false);
    };

    if (auto* tp = dynamic_cast<TransferFunctionProperty*>(&prop)) {
        auto* w = new QWidget;
        auto* col = new QVBoxLayout(w);
        col->setContentsMargins(0, 0, 0, 0);
        auto* tfe = new TransferFunctionEditor;
        col->addWidget(tfe);
        col->addWidget(edit);
        tfEditors_.push_back(tfe);
        connect(tfe, &TransferFunctionEditor::editStarted, this, [this] { doc_.breakMerge(); });
        connect(tfe, &TransferFunctionEditor::edited, this, [this, path](const TransferFunction& tf) {
            commit(path, transferFunctionToString(tf));
        });
        QPointer<TransferFunctionEditor> te(tfe);
        refresh = [tp, te, inner = refresh] {
            inner();
            if (te) te->setTransferFunction(tp->get());
        };
        refresh();
        refreshers_[path] = refresh;
        return w;
    }
    refresh();
    refreshers_[path] = refresh;
    return edit;
}

void PropertyPanel::showLinkMenu(Property& prop, const QPoint& globalPos) {
    QMenu menu(this);
    const std::string path = prop.path();
    menu.addAction(tr("Reset to default"), this, [this, &prop, path] {
        // Core has no default-as-string accessor: take it from a reset, then restore, so the
        // change itself goes through an undoable command.
        std::string current = prop.toString();
        prop.resetToDefault();
        std::string def = prop.toString();
        prop.fromString(current);
        doc_.breakMerge();
        commit(path, def);
    });
    QMenu* linkMenu = menu.addMenu(tr("Link with"));
    QMenu* unlinkMenu = menu.addMenu(tr("Unlink from"));
    for (auto& other : doc_.network().processors()) {
        if (other.get() == prop.processor()) continue;
        for (Property* q : other->properties()) {
            if (!prop.canLinkTo(*q)) continue;
            std::string qpath = q->path();
            if (doc_.network().isLinked(prop, *q)) {
                unlinkMenu->addAction(qstr(qpath), this, [this, path, qpath] {
                    std::string error;
                    if (!doc_.unlinkProperties(path, qpath, &error)) emit message(qstr(error), 2);
                });
            } else {
                // The property clicked on keeps its value; the other one takes it.
                linkMenu->addAction(qstr(qpath), this, [this, path, qpath] {
                    std::string error;
                    if (!doc_.linkProperties(path, qpath, &error)) emit message(qstr(error), 2);
                });
            }
        }
    }
    linkMenu->setEnabled(!linkMenu->isEmpty());
    unlinkMenu->setEnabled(!unlinkMenu->isEmpty());
    menu.exec(globalPos);
}

std::shared_ptr<const Volume> PropertyPanel::volumeFor(const Processor& p) const {
    std::vector<const Processor*> candidates{&p};
    for (auto* d : doc_.network().downstream(p)) candidates.push_back(d);
    for (auto* c : candidates)
        for (auto* in : c->inports())
            if (std::string(in->dataTypeName()) == PortTraits<Volume>::name)
                if (auto v = static_cast<const Inport<Volume>*>(in)->data()) return v;
    return nullptr;
}

void PropertyPanel::refreshHistograms() {
    if (tfEditors_.empty()) return;
    Processor* p = doc_.network().processor(name_.toStdString());
    if (!p) return;
    auto volume = volumeFor(*p);
    if (!volume) {
        for (auto* e : tfEditors_) e->setHistogram({});
        return;
    }
    if (histogramVolume_.lock() != volume) {
        // Over the data range the transfer function is defined on; a strided subset of the
        // voxels is plenty for a display histogram.
        histogram_.assign(kHistogramBins, 0.0);
        glm::dvec2 range = volume->dataRange();
        double span = range.y - range.x;
        glm::ivec3 d = volume->dims();
        const double voxels = double(d.x) * d.y * d.z;
        const int stride = std::max(1, int(std::cbrt(voxels / 2.0e6)));
        if (span > 0)
            for (int k = 0; k < d.z; k += stride)
                for (int j = 0; j < d.y; j += stride)
                    for (int i = 0; i < d.x; i += stride) {
                        double v = (volume->voxel(i, j, k) - range.x) / span;
                        if (!std::isfinite(v)) continue;
                        int bin = std::clamp(int(v * kHistogramBins), 0, kHistogramBins - 1);
                        histogram_[bin] += 1.0;
                    }
        histogramVolume_ = volume;
    }
    for (auto* e : tfEditors_) e->setHistogram(histogram_);
}

}  // namespace lucent::editor
