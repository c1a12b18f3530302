#include "core/evaluator.h"
#include "core/networkxml.h"

#include "apps/editor/mainwindow.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDateTime>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QVBoxLayout>

#include "apps/editor/canvas.h"
#include "apps/editor/editordocument.h"
#include "apps/editor/graphview.h"
#include "apps/editor/propertypanel.h"

namespace lucent::editor {

namespace {

QString qstr(const std::string& s) { return QString::fromStdString(s); }

constexpr int kMaxRecent = 8;

/// A pane with a small title row; extra widgets go to the right of the title.
QWidget* titled(const QString& title, QWidget* body, QList<QWidget*> extras = {}) {
    auto* pane = new QWidget;
    auto* col = new QVBoxLayout(pane);
    col->setContentsMargins(4, 4, 4, 4);
    col->setSpacing(3);
    auto* row = new QHBoxLayout;
    auto* label = new QLabel(title);
    label->setStyleSheet("font-weight: bold; color: #c9ced8;");
    row->addWidget(label);
    row->addStretch();
    for (auto* w : extras) row->addWidget(w);
    col->addLayout(row);
    col->addWidget(body, 1);
    return pane;
}

}  // namespace

MainWindow::MainWindow(const ProcessorRegistry& registry, GLContext* gl, ShaderManager* shaders,
                       bool persistent, QWidget* parent)
    : QMainWindow(parent), doc_(std::make_unique<EditorDocument>(registry)), persistent_(persistent) {
    renderer_ = new RenderController(*doc_, gl, shaders, this);
    scene_ = new GraphScene(*doc_, this);
    view_ = new GraphView(scene_);
    palette_ = new Palette(*doc_);
    properties_ = new PropertyPanel(*doc_);
    canvas_ = new Canvas(*doc_, *renderer_);
    portBox_ = new QComboBox;
    portBox_->setToolTip(tr("Image port shown on the canvas"));
    portBox_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    log_ = new QPlainTextEdit;
    log_->setReadOnly(true);
    log_->setMaximumBlockCount(5000);
    log_->setStyleSheet("QPlainTextEdit { background: #1b1d23; font-family: monospace; font-size: 9pt; }");

    auto* left = new QSplitter(Qt::Vertical);
    left->addWidget(titled(tr("Processors"), palette_));
    left->addWidget(titled(tr("Properties"), properties_));
    left->setSizes({230, 470});

    auto* views = new QSplitter(Qt::Horizontal);
    views->addWidget(titled(tr("Network"), view_));
    views->addWidget(titled(tr("Canvas"), canvas_, {portBox_}));
    views->setSizes({430, 550});

    auto* center = new QSplitter(Qt::Vertical);
    center->addWidget(views);
    center->addWidget(titled(tr("Log"), log_));
    center->setSizes({590, 130});

    mainSplitter_ = new QSplitter(Qt::Horizontal);
    mainSplitter_->addWidget(left);
    mainSplitter_->addWidget(center);
    mainSplitter_->setSizes({300, 980});
    mainSplitter_->setStretchFactor(1, 1);
    setCentralWidget(mainSplitter_);

    frameLabel_ = new QLabel;
    statusBar()->addPermanentWidget(frameLabel_);

    buildMenus();

    connect(palette_, &Palette::addRequested, this, [this](const QString& type) {
        std::string error;
        std::string name = doc_->addProcessor(type.toStdString(), view_->centerScenePos() - QPointF(70, 30), &error);
        if (name.empty()) log(qstr(error), 2);
        else scene_->selectProcessor(qstr(name));
    });
    connect(scene_, &GraphScene::processorSelected, properties_, &PropertyPanel::showProcessor);
    connect(scene_, &GraphScene::refused, this, [this](const QString& reason) {
        statusBar()->showMessage(reason, 10000);
        log(reason, 1);
    });
    connect(properties_, &PropertyPanel::message, this, &MainWindow::log);
    connect(doc_.get(), &EditorDocument::message, this, [this](const QString& m) { log(m, 2); });
    connect(renderer_, &RenderController::logMessage, this, &MainWindow::log);
    connect(renderer_, &RenderController::reportReady, this, &MainWindow::showReport);
    connect(renderer_, &RenderController::rendered, properties_, &PropertyPanel::refreshHistograms);
    connect(renderer_, &RenderController::portsChanged, this, &MainWindow::refreshPorts);
    // Evaluation runs on this thread: repaint the status bar now, not after the evaluation.
    connect(renderer_, &RenderController::progress, this, [this](const QString& name, double f) {
        statusBar()->showMessage(tr("%1: %2%").arg(name).arg(int(f * 100.0 + 0.5)), f >= 1.0 ? 3000 : 0);
        statusBar()->repaint();
    });
    connect(portBox_, &QComboBox::activated, this, [this](int i) {
        renderer_->setPort(portBox_->itemText(i).toStdString());
    });
    connect(doc_->undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
    connect(doc_.get(), &EditorDocument::filePathChanged, this, &MainWindow::updateTitle);
    connect(doc_.get(), &EditorDocument::networkReset, this, [this] { view_->fitAll(); });

    resize(1280, 800);
    if (persistent_) {
        QSettings settings;
        restoreGeometry(settings.value("geometry").toByteArray());
    }
    updateTitle();
    refreshPorts();
}

MainWindow::~MainWindow() {
    // The evaluator and the views refer to the document's network: they go first.
    delete renderer_;
    renderer_ = nullptr;
    delete mainSplitter_;
    delete scene_;
}

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&New"), QKeySequence::New, this, &MainWindow::newFile);
    file->addAction(tr("&Open\u2026"), QKeySequence::Open, this, &MainWindow::openDialog);
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    file->addAction(tr("&Save"), QKeySequence::Save, this, &MainWindow::save);
    file->addAction(tr("Save &As\u2026"), QKeySequence::SaveAs, this, &MainWindow::saveAs);
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
    rebuildRecentMenu();

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = doc_->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = doc_->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcuts({QKeySequence::Redo, QKeySequence(Qt::CTRL | Qt::Key_Y)});
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    // Delete belongs to the graph: in a text field the key must edit the text.
    QAction* del = edit->addAction(tr("&Delete Selection"), this, [this] { scene_->deleteSelection(); });
    del->setShortcut(QKeySequence::Delete);
    del->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    view_->addAction(del);
    QAction* selectAll = edit->addAction(tr("Select &All Processors"), this, [this] {
        for (auto* item : scene_->items())
            if (dynamic_cast<NodeItem*>(item)) item->setSelected(true);
    });
    selectAll->setShortcut(QKeySequence::SelectAll);
    selectAll->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    view_->addAction(selectAll);

    QMenu* net = menuBar()->addMenu(tr("&Network"));
    net->addAction(tr("&Render Canvas"), QKeySequence(Qt::Key_F5), renderer_, &RenderController::renderNow);
    net->addAction(tr("Run &Sinks (write files)"), QKeySequence(Qt::CTRL | Qt::Key_R), renderer_,
                   &RenderController::runSinks);
    net->addAction(tr("&Validate"), QKeySequence(Qt::CTRL | Qt::Key_T), this, [this] {
        auto problems = doc_->network().validate();
        for (auto& p : doc_->network().checkInputFiles()) problems.push_back(p);
        if (problems.empty()) log(tr("the network is valid"), 0);
        for (auto& p : problems) log(qstr(p.message), 1);
    });

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addAction(tr("&Fit Graph"), QKeySequence(Qt::CTRL | Qt::Key_0), this, [this] { view_->fitAll(); });
    view->addAction(tr("&Clear Log"), this, [this] { log_->clear(); });
    // Interactive quality: smaller frames while the camera moves, the full one when it stops.
    QAction* adaptive = view->addAction(tr("&Adaptive Resolution While Moving"));
    adaptive->setCheckable(true);
    adaptive->setChecked(renderer_->adaptiveResolution());
    connect(adaptive, &QAction::toggled, renderer_, &RenderController::setAdaptiveResolution);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About"), this, [this] {
        QMessageBox::about(this, tr("About Lucent Editor"),
                           tr("<b>Lucent Editor</b><br>A thin client of the Lucent core: "
                              "networks are evaluated by the same code as <tt>lucent run</tt>."));
    });
}

// ---- files

bool MainWindow::openFile(const QString& path) {
    try {
        auto issues = doc_->load(path.toStdString());
        for (auto& i : issues) log(qstr(i.str()), 1);
        log(tr("opened %1 (%2 processors)").arg(path).arg(doc_->network().processors().size()));
        addRecent(QFileInfo(path).absoluteFilePath());
        return true;
    } catch (const NetworkLoadError& e) {
        for (auto& i : e.issues()) log(qstr(i.str()), 2);
        if (e.issues().empty()) log(qstr(e.what()), 2);
    } catch (const std::exception& e) {
        log(tr("cannot open %1: %2").arg(path, e.what()), 2);
    }
    statusBar()->showMessage(tr("Could not open %1 (see the log)").arg(path), 10000);
    return false;
}

void MainWindow::newFile() {
    if (!maybeSave()) return;
    doc_->newNetwork();
    log(tr("new network"));
}

void MainWindow::openDialog() {
    if (!maybeSave()) return;
    QString dir = doc_->filePath().empty() ? QString() : qstr(doc_->filePath().parent_path().string());
    QString file = QFileDialog::getOpenFileName(this, tr("Open Network"), dir,
                                                tr("Lucent networks (*.xml);;All files (*)"));
    if (!file.isEmpty()) openFile(file);
}

bool MainWindow::save() {
    if (doc_->filePath().empty()) return saveAs();
    return saveTo(qstr(doc_->filePath().string()));
}

bool MainWindow::saveAs() {
    QString start = doc_->filePath().empty() ? QStringLiteral("network.xml") : qstr(doc_->filePath().string());
    QString file = QFileDialog::getSaveFileName(this, tr("Save Network"), start,
                                                tr("Lucent networks (*.xml)"));
    if (file.isEmpty()) return false;
    return saveTo(file);
}

bool MainWindow::saveTo(const QString& path) {
    try {
        doc_->save(path.toStdString());
        log(tr("saved %1").arg(path));
        addRecent(QFileInfo(path).absoluteFilePath());
        return true;
    } catch (const std::exception& e) {
        log(tr("cannot save %1: %2").arg(path, e.what()), 2);
        QMessageBox::warning(this, tr("Save failed"), QString::fromUtf8(e.what()));
        return false;
    }
}

bool MainWindow::maybeSave() {
    if (!doc_->isDirty()) return true;
    auto answer = QMessageBox::question(
        this, tr("Unsaved changes"), tr("The network has unsaved changes. Save them?"),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save) return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::closeEvent(QCloseEvent* e) {
    if (!maybeSave()) {
        e->ignore();
        return;
    }
    if (persistent_) QSettings().setValue("geometry", saveGeometry());
    e->accept();
}

void MainWindow::updateTitle() {
    QString name = doc_->filePath().empty() ? tr("untitled") : qstr(doc_->filePath().filename().string());
    setWindowTitle(name + "[*] \u2014 Lucent Editor");
    setWindowModified(doc_->isDirty());
}

void MainWindow::addRecent(const QString& path) {
    if (!persistent_) return;
    QSettings settings;
    QStringList files = settings.value("recentFiles").toStringList();
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > kMaxRecent) files.removeLast();
    settings.setValue("recentFiles", files);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
    recentMenu_->clear();
    QStringList files = persistent_ ? QSettings().value("recentFiles").toStringList() : QStringList();
    for (const QString& f : files)
        recentMenu_->addAction(f, this, [this, f] {
            if (maybeSave()) openFile(f);
        });
    recentMenu_->setEnabled(!files.isEmpty());
}

// ---- status and log

void MainWindow::log(const QString& text, int level) {
    static const char* colors[] = {"#b8bec9", "#e8c15a", "#ef6b6b"};
    static const char* tags[] = {"", "warning: ", "error: "};
    level = std::clamp(level, 0, 2);
    log_->appendHtml(QStringLiteral("<span style='color:#6c717c'>%1</span> <span style='color:%2'>%3%4</span>")
                         .arg(QDateTime::currentDateTime().toString("hh:mm:ss"), colors[level],
                              tags[level], text.toHtmlEscaped()));
}

void MainWindow::refreshPorts() {
    portBox_->clear();
    for (auto& p : renderer_->imagePorts()) portBox_->addItem(qstr(p));
    portBox_->setCurrentText(qstr(renderer_->port()));
    portBox_->setEnabled(portBox_->count() > 0);
}

void MainWindow::showReport(const EvaluationReport& report) {
    QStringList parts;
    for (auto& r : report.runs)
        if (r.ran) parts << QStringLiteral("%1 %2").arg(qstr(r.processor->name())).arg(r.cpuMs, 0, 'f', 1);
    QString text = tr("frame %1 ms").arg(report.wallMs, 0, 'f', 1);
    if (renderer_->imageScale() != 1.0 || renderer_->interacting())
        text += tr(" at %1 %").arg(int(renderer_->imageScale() * 100.0 + 0.5));
    if (!parts.isEmpty()) text += QStringLiteral("  \u00b7  ") + parts.join(QStringLiteral(" \u00b7 ")) + " ms";
    if (!report.ok()) text += tr("  \u00b7  %1 error(s)").arg(report.errors.size());
    frameLabel_->setText(text);
}

QRect MainWindow::canvasImageRect() const {
    QRect r = canvas_->imageRect();
    return QRect(canvas_->mapTo(this, r.topLeft()), r.size());
}

QRect MainWindow::graphRect() const {
    QWidget* vp = view_->viewport();
    return QRect(vp->mapTo(this, QPoint(0, 0)), vp->size());
}

void MainWindow::selectProcessor(const QString& name) { scene_->selectProcessor(name); }

}  // namespace lucent::editor
