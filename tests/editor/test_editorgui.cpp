// The editor's widgets driven through QtTest: rendering into the canvas, camera dragging,
// connecting by dragging between ports, deleting with undo, property widgets, the palette,
// and processor failures landing in the log instead of killing the editor.
#include "core/gl/glcontext.h"
#include "core/gl/shadermanager.h"
#include "core/networkxml.h"
#include "core/properties.h"
#include "core/registry.h"
#include "processors/builtin.h"

#include <memory>

#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QPlainTextEdit>
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>
#include <QApplication>

#include "apps/editor/canvas.h"
#include "apps/editor/editordocument.h"
#include "apps/editor/graphview.h"
#include "apps/editor/mainwindow.h"
#include "apps/editor/propertypanel.h"

using namespace lucent;
using namespace lucent::editor;

class EditorGuiTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() {
        registerBuiltinProcessors(registry_);
        gl_ = GLContext::create(GLBackend::OSMesa);
        shaders_ = std::make_unique<ShaderManager>();
    }
    void init() {
        window_ = std::make_unique<MainWindow>(registry_, gl_.get(), shaders_.get(), false);
        QVERIFY(window_->openFile(QString(LUCENT_SOURCE_DIR) + "/networks/showcase.xml"));
        window_->show();
        window_->renderer().renderNow();
    }
    void cleanup() {
        window_->document().undoStack()->setClean();
        window_.reset();
    }
    void cleanupTestCase() {
        gl_->makeCurrent();
        shaders_.reset();
        gl_.reset();
    }

    void rendersShowcaseIntoTheCanvas() {
        QCOMPARE(window_->renderer().port(), std::string("raycaster.image"));
        QVERIFY(window_->renderer().lastReport().ok());
        const QImage& img = window_->renderer().image();
        QCOMPARE(img.size(), QSize(512, 512));
        QVERIFY(img.pixelColor(256, 256) != img.pixelColor(5, 5));  // the head, not background
        // Sinks are not run for the canvas: no file is written on every change.
        QVERIFY(window_->renderer().lastReport().outputs.empty());
        QCOMPARE(window_->renderer().cameraPath(), std::string("raycaster.camera"));
    }

    void canvasDragRotatesTheLinkedCamera() {
        auto& net = window_->document().network();
        const std::string before = net.findProperty("eep.camera").toString();
        int commands = window_->document().undoStack()->count();
        auto* canvas = window_->findChild<Canvas*>();
        QVERIFY(canvas);
        QPoint c = canvas->rect().center();
        QTest::mousePress(canvas, Qt::LeftButton, {}, c);
        QTest::mouseMove(canvas, c + QPoint(40, 0));
        QTest::mouseMove(canvas, c + QPoint(80, 10));
        QTest::mouseRelease(canvas, Qt::LeftButton, {}, c + QPoint(80, 10));
        QVERIFY(net.findProperty("raycaster.camera").toString() != before);
        QCOMPARE(net.findProperty("eep.camera").toString(), net.findProperty("raycaster.camera").toString());
        QCOMPARE(window_->document().undoStack()->count(), commands + 1);  // one drag, one step
        window_->renderer().renderNow();
        QVERIFY(window_->renderer().lastReport().ok());
        window_->document().undoStack()->undo();
        QCOMPARE(net.findProperty("eep.camera").toString(), before);

        // Wheel zoom moves the eye towards the center.
        const auto& cam = static_cast<CameraProperty&>(net.findProperty("raycaster.camera"));
        float dist = glm::length(cam.get().eye - cam.get().center);
        QWheelEvent wheel(QPointF(c), canvas->mapToGlobal(QPointF(c)), QPoint(), QPoint(0, 120),
                          Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(canvas, &wheel);
        QVERIFY(glm::length(cam.get().eye - cam.get().center) < dist);
    }

    // Interactive quality: while the camera is dragged, frames shrink to stay within the
    // budget (here 1 ms: the smallest scale); the release renders the full-size frame. The
    // network's image size, which is saved, never changes; the gradients are not recomputed.
    void draggingRendersSmallerFramesThenTheFullOne() {
        RenderController& r = window_->renderer();
        auto& net = window_->document().network();
        r.setInteractiveBudget(1.0, 0.25);
        auto* canvas = window_->findChild<Canvas*>();
        QPoint c = canvas->rect().center();
        QTest::mousePress(canvas, Qt::LeftButton, {}, c);
        QVERIFY(r.interacting());
        QTest::mouseMove(canvas, c + QPoint(30, 0));
        r.renderNow();  // full size: the first frame measures the cost
        QTest::mouseMove(canvas, c + QPoint(60, 0));
        r.renderNow();
        QCOMPARE(r.image().size(), QSize(128, 128));
        QCOMPARE(r.imageScale(), 0.25);
        QVERIFY(r.lastReport().ok());
        QVERIFY(r.image().pixelColor(64, 64) != r.image().pixelColor(2, 2));  // still the head
        // However fast the reduced frames were, the release itself asks for the full one.
        r.setInteractiveBudget(1e6);
        QTest::mouseRelease(canvas, Qt::LeftButton, {}, c + QPoint(60, 0));
        QVERIFY(!r.interacting());
        QTRY_COMPARE(r.image().size(), QSize(512, 512));
        QCOMPARE(r.imageScale(), 1.0);
        QCOMPARE(net.imageSize(), glm::ivec2(512, 512));
        const ProcessorRun* source = r.lastReport().find("source");
        QVERIFY(source && !source->ran);

        // A click without a move renders nothing.
        const int renders = r.renderCount();
        r.setInteractiveBudget(1.0, 0.25);
        QTest::mousePress(canvas, Qt::LeftButton, {}, c);
        QTest::mouseRelease(canvas, Qt::LeftButton, {}, c);
        QTest::qWait(50);
        QCOMPARE(r.renderCount(), renders);

        // Off: every frame of a drag is full size.
        r.setAdaptiveResolution(false);
        QTest::mousePress(canvas, Qt::LeftButton, {}, c);
        QTest::mouseMove(canvas, c + QPoint(30, 0));
        r.renderNow();
        QTest::mouseMove(canvas, c + QPoint(60, 0));
        r.renderNow();
        QCOMPARE(r.image().size(), QSize(512, 512));
        QTest::mouseRelease(canvas, Qt::LeftButton, {}, c + QPoint(60, 0));
        r.setAdaptiveResolution(true);
        r.setInteractiveBudget(100.0);
    }

    // The graph shows every node once the window has its size (not just the size it had when
    // the file was opened), and keeps doing so on resizes until the user zooms.
    void graphFitsEveryNodeAfterLayoutUntilTheUserZooms() {
        auto* view = window_->findChild<GraphView*>();
        QVERIFY(view);
        auto allNodesVisible = [&] {
            const QRectF visible = view->mapToScene(view->viewport()->rect()).boundingRect();
            int nodes = 0;
            for (auto* item : view->scene()->items()) {
                if (!dynamic_cast<NodeItem*>(item)) continue;
                ++nodes;
                if (!visible.contains(item->sceneBoundingRect())) return false;
            }
            return nodes == 5;
        };
        QVERIFY(view->fitsOnResize());
        QVERIFY(allNodesVisible());
        view->resize(view->width() / 2, view->height() / 2);
        QVERIFY(allNodesVisible());
        QWheelEvent zoom(QPointF(10, 10), view->mapToGlobal(QPointF(10, 10)), QPoint(), QPoint(0, 480),
                         Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(view->viewport(), &zoom);
        QVERIFY(!view->fitsOnResize());
        view->fitAll();
        QVERIFY(view->fitsOnResize());
    }

    void draggingBetweenPortsConnects() {
        auto& doc = window_->document();
        QVERIFY(doc.disconnectPorts("raycaster.image", "writer.image"));
        GraphScene& scene = window_->graph();
        PortItem* out = scene.node("raycaster")->portItem("image");
        PortItem* in = scene.node("writer")->portItem("image");
        QVERIFY(out && in);
        scene.beginConnectionDrag(out, out->anchor());
        scene.updateConnectionDrag((out->anchor() + in->anchor()) / 2);
        scene.endConnectionDrag(in->anchor());
        auto& net = doc.network();
        QVERIFY(net.isConnected(static_cast<OutportBase&>(net.findPort("raycaster.image")),
                                static_cast<InportBase&>(net.findPort("writer.image"))));
        QCOMPARE(in->edges.size(), std::size_t(1));
    }

    void refusedConnectionShowsTheReason() {
        GraphScene& scene = window_->graph();
        QSignalSpy refused(&scene, &GraphScene::refused);
        int commands = window_->document().undoStack()->count();
        PortItem* out = scene.node("source")->portItem("volume");
        PortItem* in = scene.node("raycaster")->portItem("tf");
        scene.beginConnectionDrag(out, out->anchor());
        scene.endConnectionDrag(in->anchor());
        QCOMPARE(refused.count(), 1);
        QString reason = refused.front().front().toString();
        QVERIFY2(reason.contains("Volume") && reason.contains("TransferFunction"), qPrintable(reason));
        QCOMPARE(window_->document().undoStack()->count(), commands);
        QVERIFY(window_->findChild<QPlainTextEdit*>()->toPlainText().contains("TransferFunction"));
    }

    void deleteSelectionAndUndo() {
        GraphScene& scene = window_->graph();
        scene.selectProcessor("raycaster");
        scene.deleteSelection();
        QVERIFY(!window_->document().network().processor("raycaster"));
        QVERIFY(!scene.node("raycaster"));
        window_->renderer().renderNow();  // no image port left but the writer's: no crash
        window_->document().undoStack()->undo();
        QVERIFY(scene.node("raycaster"));
        QCOMPARE(scene.node("writer")->portItem("image")->edges.size(), std::size_t(1));
        QCOMPARE(window_->document().network().links().size(), std::size_t(1));
        window_->renderer().renderNow();
        QVERIFY(window_->renderer().lastReport().ok());
        QVERIFY(!window_->renderer().image().isNull());
    }

    void propertyWidgetsEditLiveAndUndo() {
        window_->graph().selectProcessor("raycaster");
        auto* panel = window_->findChild<PropertyPanel*>();
        QCOMPARE(panel->processorName(), QString("raycaster"));
        auto spins = panel->findChildren<QDoubleSpinBox*>();
        QVERIFY(!spins.isEmpty());
        spins.front()->setValue(3.0);  // samplingRate
        auto& rate = window_->document().network().findProperty("raycaster.samplingRate");
        QCOMPARE(rate.toString(), std::string("3"));
        window_->document().undoStack()->undo();
        QCOMPARE(rate.toString(), std::string("2"));
        QCOMPARE(spins.front()->value(), 2.0);
    }

    void transferFunctionEditorShowsTheHistogram() {
        window_->graph().selectProcessor("tf");
        auto* tfe = window_->findChild<TransferFunctionEditor*>();
        QVERIFY(tfe);
        QCOMPARE(tfe->keys().size(), std::size_t(6));
        double total = 0;
        for (double b : tfe->histogram()) total += b;
        QVERIFY(total > 1000);
    }

    void paletteAddsProcessors() {
        auto* palette = window_->findChild<Palette*>();
        QVERIFY(palette);
        emit palette->addRequested("Raycaster");
        QVERIFY(window_->document().network().processor("raycaster2"));
        QVERIFY(window_->graph().node("raycaster2"));
        QCOMPARE(window_->findChild<PropertyPanel*>()->processorName(), QString("raycaster2"));
    }

    void processorFailureGoesToTheLog() {
        QVERIFY(window_->document().setProperty("source.file", "/nonexistent/volume.nii"));
        window_->renderer().renderNow();
        QVERIFY(!window_->renderer().lastReport().ok());
        QString log = window_->findChild<QPlainTextEdit*>()->toPlainText();
        QVERIFY2(log.contains("'source' (VolumeSource)"), qPrintable(log));
        window_->document().undoStack()->undo();
        window_->renderer().renderNow();
        QVERIFY(window_->renderer().lastReport().ok());
    }

    // A processor's warnings reach the log too: once while its runs repeat them (a frame in
    // which it does not run says nothing either way), again where one comes back after a run
    // without it.
    void warningsGoToTheLogOnce() {
        QVERIFY(window_->openFile(QString(LUCENT_SOURCE_DIR) + "/networks/procedural-cube.xml"));
        RenderController& r = window_->renderer();
        QSignalSpy logged(&r, &RenderController::logMessage);
        auto warnings = [&] {
            int n = 0;
            for (const QList<QVariant>& m : logged)
                if (m.at(1).toInt() == 1 && m.at(0).toString().contains("the longest rays take up to")) ++n;
            return n;
        };
        QVERIFY(window_->document().setProperty("source.size", "300"));
        QVERIFY(window_->document().setProperty("raycaster.samplingRate", "32"));  // 16 630 samples
        r.renderNow();
        QVERIFY(r.lastReport().ok());
        if (!gl_->isLlvmpipe()) QSKIP("not llvmpipe: no loop limit");
        QCOMPARE(r.lastReport().warnings.size(), std::size_t(1));
        QCOMPARE(warnings(), 1);
        r.renderNow();  // nothing changed: nothing runs
        QCOMPARE(warnings(), 1);
        QVERIFY(window_->document().setProperty("raycaster.background", "0 0 0.5 1"));
        r.renderNow();  // the raycaster runs again and says the same
        QCOMPARE(r.lastReport().warnings.size(), std::size_t(1));
        QCOMPARE(warnings(), 1);
        QVERIFY(window_->document().setProperty("raycaster.samplingRate", "4"));
        r.renderNow();
        QVERIFY(r.lastReport().warnings.empty());
        QVERIFY(window_->document().setProperty("raycaster.samplingRate", "32"));
        r.renderNow();
        QCOMPARE(warnings(), 2);
        const QString log = window_->findChild<QPlainTextEdit*>()->toPlainText();
        QVERIFY2(log.contains("'raycaster' (Raycaster): the longest rays"), qPrintable(log));
        // A network opened anew says its warnings anew, though its raycaster has the same name.
        const QString saved = QDir::temp().filePath("lucent-gui-warnings.xml");
        saveNetwork(window_->document().network(), saved.toStdString());
        QVERIFY(window_->openFile(saved));
        r.renderNow();
        QCOMPARE(r.lastReport().warnings.size(), std::size_t(1));
        QCOMPARE(warnings(), 3);
        QFile::remove(saved);
    }

private:
    ProcessorRegistry registry_;
    std::unique_ptr<GLContext> gl_;
    std::unique_ptr<ShaderManager> shaders_;
    std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(EditorGuiTest)
#include "test_editorgui.moc"
