#pragma once
// Rendering in the editor. The RenderController evaluates the network through core's
// Evaluator in core's own headless GL context (OSMesa by default), exactly as `lucent run`
// does, and reads the chosen RenderTarget back as a QImage. The Canvas is a plain QWidget
// that paints that image: no Qt GL context shares the process with core's, which keeps
// Qt's GL integration and core's OSMesa shim out of each other's way (see docs/editor.md).
#include <memory>
#include <string>
#include <vector>

#include <QImage>
#include <QObject>
#include <QPoint>
#include <QTimer>
#include <QWidget>

#include "core/adaptiveresolution.h"
#include "core/evaluator.h"

namespace lucent {
class GLContext;
class ShaderManager;
}  // namespace lucent

namespace lucent::editor {

class EditorDocument;

class RenderController : public QObject {
    Q_OBJECT
public:
    /// gl and shaders may be null (no GL available): GL processors then fail and say so.
    RenderController(EditorDocument& doc, GLContext* gl, ShaderManager* shaders,
                     QObject* parent = nullptr);
    ~RenderController() override;

    /// Every RenderTarget outport of the network ("processor.port").
    std::vector<std::string> imagePorts() const;
    /// The port an ImageWriter-like sink consumes, else a sink's own image outport, else the
    /// last image outport.
    std::string defaultPort() const;
    /// The shown port; "" selects the default.
    void setPort(const std::string& path);
    std::string port() const;
    /// The camera property the canvas drives: one of the producer's, else the nearest
    /// upstream processor's (links carry it to the others). "" when there is none.
    std::string cameraPath() const;

    const EvaluationReport& lastReport() const { return report_; }
    const QImage& image() const { return image_; }
    int renderCount() const { return renders_; }
    /// Why there is no image ("" when there is one or no port at all).
    const QString& statusText() const { return status_; }

    /// Interactive quality (core/adaptiveresolution.h): between beginInteraction() and
    /// endInteraction() (a camera drag), frames render at the scale that keeps them within
    /// the budget; the end renders the full-size frame. Off: every frame is full size.
    void setAdaptiveResolution(bool on);
    bool adaptiveResolution() const { return adaptiveOn_; }
    void setInteractiveBudget(double ms, double minScale = 0.25);
    void beginInteraction();
    void endInteraction();
    bool interacting() const { return interacting_; }
    /// The scale the last frame rendered at (1: full size).
    double imageScale() const { return renderedScale_; }

public slots:
    /// Coalesces requests: one evaluation after the current events are handled.
    void requestRender();
    void renderNow();
    /// Evaluates every sink, as `lucent run` does (writers write their files).
    void runSinks();

signals:
    void rendered(const QImage& image);
    void reportReady(const lucent::EvaluationReport& report);
    /// level: 0 info, 1 warning, 2 error.
    void logMessage(const QString& text, int level);
    void portsChanged();
    /// A processor's reported progress in [0,1] while it runs (long preprocessing).
    void progress(const QString& processor, double fraction);

private:
    void detach();
    void attach();
    void handleReport(const EvaluationReport& report);
    Processor* producer() const;

    EditorDocument& doc_;
    GLContext* gl_;
    ShaderManager* shaders_;
    std::unique_ptr<Evaluator> evaluator_;
    std::string port_;
    EvaluationReport report_;
    QImage image_;
    QString status_;
    QTimer timer_;
    int renders_ = 0;
    std::vector<std::string> lastErrors_;
    std::vector<std::string> lastWarnings_;
    AdaptiveResolution adaptive_;
    bool adaptiveOn_ = true;
    bool interacting_ = false;
    double renderedScale_ = 1.0;
};

/// Shows the controller's image (aspect kept) and turns mouse input into camera edits:
/// left drag rotates about the center, right drag or shift+left drag pans, the wheel zooms.
class Canvas : public QWidget {
    Q_OBJECT
public:
    Canvas(EditorDocument& doc, RenderController& renderer, QWidget* parent = nullptr);
    QSize sizeHint() const override { return {520, 520}; }
    /// Where the image is drawn, in widget coordinates.
    QRect imageRect() const;

public slots:
    void setImage(const QImage& image);

protected:
    void paintEvent(QPaintEvent*) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;

private:
    QTimer wheelEnd_;  // a pause in wheel zooming ends its interaction
    enum class Drag { None, Rotate, Pan };
    void applyCamera(Drag mode, QPoint delta, double zoomSteps);

    EditorDocument& doc_;
    RenderController& renderer_;
    QImage image_;
    Drag drag_ = Drag::None;
    QPoint last_;
};

}  // namespace lucent::editor
