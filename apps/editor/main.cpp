// lucent-editor [NETWORK] [--screenshot FILE.png --quit-after-render]
// Sets up registry, plugins, GL and shaders the way `lucent run` does, then shows the editor.
#include "core/gl/glcontext.h"
#include "core/gl/shadermanager.h"
#include "core/network.h"
#include "core/plugin.h"
#include "core/registry.h"
#include "processors/builtin.h"

#include <cstdio>
#include <iostream>

#include <QApplication>
#include <QCommandLineParser>
#include <QImage>
#include <QPalette>
#include <QStyleFactory>
#include <QTimer>

#include "apps/editor/canvas.h"
#include "apps/editor/editordocument.h"
#include "apps/editor/mainwindow.h"

using namespace lucent;

namespace {

QString qstr(const std::string& s) { return QString::fromStdString(s); }

/// A dark Fusion theme: rendered images read better on dark surroundings.
void applyTheme(QApplication& app) {
    app.setStyle(QStyleFactory::create("Fusion"));
    QPalette p;
    const QColor window(40, 43, 50), base(30, 32, 38), text(220, 223, 230), dim(130, 135, 145);
    p.setColor(QPalette::Window, window);
    p.setColor(QPalette::WindowText, text);
    p.setColor(QPalette::Base, base);
    p.setColor(QPalette::AlternateBase, window);
    p.setColor(QPalette::ToolTipBase, QColor(55, 60, 70));
    p.setColor(QPalette::ToolTipText, text);
    p.setColor(QPalette::Text, text);
    p.setColor(QPalette::Button, QColor(52, 56, 65));
    p.setColor(QPalette::ButtonText, text);
    p.setColor(QPalette::BrightText, Qt::white);
    p.setColor(QPalette::Highlight, QColor(66, 120, 190));
    p.setColor(QPalette::HighlightedText, Qt::white);
    p.setColor(QPalette::PlaceholderText, dim);
    p.setColor(QPalette::Disabled, QPalette::Text, dim);
    p.setColor(QPalette::Disabled, QPalette::WindowText, dim);
    p.setColor(QPalette::Disabled, QPalette::ButtonText, dim);
    app.setPalette(p);
}

void printRect(const char* what, const QRect& r) {
    std::cout << what << " " << r.x() << " " << r.y() << " " << r.width() << " " << r.height() << "\n";
}

}  // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName("Lucent");
    QApplication::setApplicationName("lucent-editor");
    QApplication::setApplicationVersion("0.1");
    applyTheme(app);

    QCommandLineParser cli;
    cli.setApplicationDescription("Lucent network editor");
    cli.addHelpOption();
    cli.addPositionalArgument("network", "network file to open (XML)", "[NETWORK]");
    QCommandLineOption screenshot("screenshot", "After the first render, save the window to FILE.", "FILE");
    QCommandLineOption quitAfter("quit-after-render", "Exit after the first render (and screenshot).");
    QCommandLineOption select("select", "Select processor NAME (shows its properties).", "NAME");
    QCommandLineOption glOption("gl", "GL backend for evaluation: osmesa (default) or egl.", "BACKEND", "osmesa");
    QCommandLineOption pluginDir("plugin-dir", "Also load plugins from DIR (repeatable).", "DIR");
    cli.addOptions({screenshot, quitAfter, select, glOption, pluginDir});
    cli.process(app);
    const bool batch = cli.isSet(quitAfter) || cli.isSet(screenshot);

    QStringList startupLog;
    ProcessorRegistry registry;
    registerBuiltinProcessors(registry);
    PluginManager plugins(registry);
    auto dirs = PluginManager::defaultSearchPaths();
    for (const QString& d : cli.values(pluginDir)) dirs.push_back(d.toStdString());
    std::vector<std::string> pluginErrors;
    for (auto& rec : plugins.loadAll(dirs)) {
        if (!rec.loaded) pluginErrors.push_back(rec.error);
        else startupLog << QStringLiteral("plugin %1 %2 loaded from %3")
                               .arg(qstr(rec.name), qstr(rec.version), qstr(rec.file.string()));
    }

    // Core's own headless context, as `lucent run` uses: the editor never draws with GL itself.
    std::unique_ptr<GLContext> gl;
    std::unique_ptr<ShaderManager> shaders;
    QString glError;
    try {
        gl = GLContext::create(parseGLBackend(cli.value(glOption).toStdString()));
        shaders = std::make_unique<ShaderManager>();
        for (auto& p : plugins.shaderPaths()) shaders->addSearchPath(p);
        startupLog << QStringLiteral("GL %1: %2, %3")
                          .arg(glBackendName(gl->backend()), qstr(gl->version()), qstr(gl->renderer()));
    } catch (const std::exception& e) {
        glError = QStringLiteral("no GL context (%1): processors that need GL will fail").arg(e.what());
    }

    int exitCode = 0;
    {
        editor::MainWindow window(registry, gl.get(), shaders.get(), !batch);
        for (auto& l : startupLog) window.log(l);
        for (auto& e : pluginErrors) window.log(qstr(e), 1);
        if (!glError.isEmpty()) window.log(glError, 2);

        const QStringList args = cli.positionalArguments();
        bool opened = true;
        if (!args.isEmpty()) opened = window.openFile(args.front());
        if (cli.isSet(select)) window.selectProcessor(cli.value(select));
        window.show();

        if (batch) {
            // Wait for the first finished evaluation, let the canvas paint it, then grab.
            auto done = std::make_shared<bool>(false);
            auto finish = [&, done] {
                if (*done) return;
                *done = true;
                QTimer::singleShot(400, &window, [&] {
                    QApplication::processEvents();
                    auto& net = window.document().network();
                    std::cout << "processors:";
                    for (auto& p : net.processors()) std::cout << " " << p->name();
                    std::cout << "\n";
                    for (auto& p : net.processors())
                        std::cout << "processor " << p->name() << " (" << p->info().type << ")\n";
                    const auto& report = window.renderer().lastReport();
                    std::cout << "port " << window.renderer().port() << "\n";
                    std::cout << "frame-ms " << report.wallMs << "\n";
                    for (auto& e : report.errors) std::cout << "error " << e << "\n";
                    std::cout << "image " << window.renderer().image().width() << "x"
                              << window.renderer().image().height() << "\n";
                    printRect("canvas-image-rect", window.canvasImageRect());
                    printRect("graph-rect", window.graphRect());
                    if (cli.isSet(screenshot)) {
                        QString file = cli.value(screenshot);
                        QImage shot = window.grab().toImage();
                        if (shot.save(file)) {
                            std::cout << "screenshot " << file.toStdString() << " " << shot.width()
                                      << "x" << shot.height() << "\n";
                        } else {
                            std::cerr << "lucent-editor: cannot write " << file.toStdString() << "\n";
                            exitCode = 1;
                        }
                    }
                    if (!opened) exitCode = 1;
                    std::cout.flush();
                    if (cli.isSet(quitAfter)) {
                        // Unsaved-change questions make no sense here.
                        window.document().undoStack()->setClean();
                        QApplication::exit(exitCode);
                    }
                });
            };
            QObject::connect(&window.renderer(), &editor::RenderController::rendered, &window, finish);
            window.renderer().requestRender();
            // A render that never finishes must not hang a test forever.
            QTimer::singleShot(120000, &window, [&] {
                std::cerr << "lucent-editor: no render within 120 s\n";
                QApplication::exit(3);
            });
        }
        int rc = app.exec();
        if (rc != 0) exitCode = rc;
        if (shaders && gl) gl->makeCurrent();
    }
    // GL objects go while their context is still alive and current.
    shaders.reset();
    gl.reset();
    return exitCode;
}
