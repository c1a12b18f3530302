#pragma once
#include <memory>

#include <QMainWindow>
#include <QStringList>

class QComboBox;
class QLabel;
class QMenu;
class QPlainTextEdit;
class QSplitter;

namespace lucent {
class GLContext;
class ProcessorRegistry;
class ShaderManager;
struct EvaluationReport;
}  // namespace lucent

namespace lucent::editor {

class Canvas;
class EditorDocument;
class GraphScene;
class GraphView;
class Palette;
class PropertyPanel;
class RenderController;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    /// `persistent`: remember recent files and the window geometry in QSettings (off for
    /// screenshots and tests, which must not touch the user's settings).
    MainWindow(const ProcessorRegistry& registry, GLContext* gl, ShaderManager* shaders,
               bool persistent, QWidget* parent = nullptr);
    ~MainWindow() override;

    bool openFile(const QString& path);
    EditorDocument& document() { return *doc_; }
    RenderController& renderer() { return *renderer_; }
    GraphScene& graph() { return *scene_; }
    /// Canvas image area and graph area in window coordinates (for the end-to-end test).
    QRect canvasImageRect() const;
    QRect graphRect() const;
    void selectProcessor(const QString& name);

public slots:
    /// level: 0 info, 1 warning, 2 error.
    void log(const QString& text, int level = 0);

protected:
    void closeEvent(QCloseEvent* e) override;

private:
    void buildMenus();
    void newFile();
    void openDialog();
    bool save();
    bool saveAs();
    bool saveTo(const QString& path);
    bool maybeSave();
    void updateTitle();
    void addRecent(const QString& path);
    void rebuildRecentMenu();
    void refreshPorts();
    void showReport(const EvaluationReport& report);

    std::unique_ptr<EditorDocument> doc_;
    RenderController* renderer_ = nullptr;
    GraphScene* scene_ = nullptr;
    GraphView* view_ = nullptr;
    Palette* palette_ = nullptr;
    PropertyPanel* properties_ = nullptr;
    Canvas* canvas_ = nullptr;
    QComboBox* portBox_ = nullptr;
    QPlainTextEdit* log_ = nullptr;
    QLabel* frameLabel_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QSplitter* mainSplitter_ = nullptr;
    bool persistent_;
};

}  // namespace lucent::editor
