#pragma once
// The network as a graph: processors are nodes with inports on top and outports below,
// colored by their data type (PortTraits color); connections are curves; property links are
// dashed lines. Every edit goes to the EditorDocument as a command.
#include <map>
#include <string>
#include <vector>

#include <QGraphicsItem>
#include <QGraphicsPathItem>
#include <QGraphicsScene>
#include <QGraphicsView>
#include <QTreeWidget>
#include <QWidget>

class QLineEdit;

namespace lucent {
class Processor;
class Port;
}  // namespace lucent

namespace lucent::editor {

class EditorDocument;
class GraphScene;
class EdgeItem;

/// MIME type of a processor type dragged from the palette.
inline constexpr const char* kProcessorMime = "application/x-lucent-processor";

class PortItem : public QGraphicsEllipseItem {
public:
    PortItem(Port& port, QGraphicsItem* parent);
    Port& port() const { return port_; }
    bool isInport() const;
    QString path() const;
    QColor color() const { return color_; }
    /// Where connection curves attach, in scene coordinates.
    QPointF anchor() const;
    /// Highlight while a connection is dragged: 1 accepts, -1 refuses, 0 neutral.
    void setHint(int hint);
    std::vector<EdgeItem*> edges;

protected:
    void mousePressEvent(QGraphicsSceneMouseEvent* e) override;
    void mouseMoveEvent(QGraphicsSceneMouseEvent* e) override;
    void mouseReleaseEvent(QGraphicsSceneMouseEvent* e) override;
    void hoverEnterEvent(QGraphicsSceneHoverEvent* e) override;
    void hoverLeaveEvent(QGraphicsSceneHoverEvent* e) override;

private:
    GraphScene* graph() const;
    Port& port_;
    QColor color_;
    int hint_ = 0;
};

class NodeItem : public QGraphicsItem {
public:
    NodeItem(Processor& p);
    Processor& processor() const { return processor_; }
    QString name() const;
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*) override;
    PortItem* portItem(const std::string& name) const;
    const std::vector<PortItem*>& ports() const { return ports_; }
    /// Where link lines attach: the middle of the left or right edge.
    QPointF sideAnchor(bool right) const;

protected:
    QVariant itemChange(GraphicsItemChange change, const QVariant& value) override;

private:
    Processor& processor_;
    std::vector<PortItem*> ports_;
    qreal width_ = 150;
    qreal height_ = 70;
};

class EdgeItem : public QGraphicsPathItem {
public:
    EdgeItem(PortItem* from, PortItem* to);
    ~EdgeItem() override;
    PortItem* from() const { return from_; }
    PortItem* to() const { return to_; }
    void updatePath();
    QPainterPath shape() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*) override;
    /// The ports forget this edge (before either side is deleted).
    void detach();

private:
    PortItem* from_;
    PortItem* to_;
};

class LinkItem : public QGraphicsPathItem {
public:
    LinkItem(NodeItem* a, NodeItem* b, const QString& text);
    void updatePath();
    NodeItem* a() const { return a_; }
    NodeItem* b() const { return b_; }

private:
    NodeItem* a_;
    NodeItem* b_;
};

class GraphScene : public QGraphicsScene {
    Q_OBJECT
public:
    explicit GraphScene(EditorDocument& doc, QObject* parent = nullptr);
    ~GraphScene() override;
    EditorDocument& document() { return doc_; }
    NodeItem* node(const QString& name) const;
    /// Deletes the selected nodes and connections (one undo step).
    void deleteSelection();
    /// Selects the named processor's node alone.
    void selectProcessor(const QString& name);

    // Connection dragging, driven by PortItem.
    void beginConnectionDrag(PortItem* source, QPointF scenePos);
    void updateConnectionDrag(QPointF scenePos);
    void endConnectionDrag(QPointF scenePos);
    /// A node moved: its edges and links follow.
    void nodeGeometryChanged(NodeItem* node);

signals:
    /// The single selected processor, or "" when none or several are selected.
    void processorSelected(const QString& name);
    void refused(const QString& reason);

protected:
    void mousePressEvent(QGraphicsSceneMouseEvent* e) override;
    void mouseReleaseEvent(QGraphicsSceneMouseEvent* e) override;
    void dragEnterEvent(QGraphicsSceneDragDropEvent* e) override;
    void dragMoveEvent(QGraphicsSceneDragDropEvent* e) override;
    void dropEvent(QGraphicsSceneDragDropEvent* e) override;

private:
    void rebuild();
    /// Edges point at ports: unhook them before items are deleted in arbitrary order.
    void detachAllEdges();
    void addNode(const QString& name);
    void removeNode(const QString& name);
    void addEdge(const QString& from, const QString& to);
    void removeEdge(const QString& from, const QString& to);
    void rebuildLinks();
    PortItem* portAt(QPointF scenePos) const;
    PortItem* portItem(const QString& path) const;

    EditorDocument& doc_;
    std::map<QString, NodeItem*> nodes_;
    std::vector<LinkItem*> links_;
    PortItem* dragSource_ = nullptr;
    QGraphicsPathItem* dragLine_ = nullptr;
    std::map<NodeItem*, QPointF> pressPositions_;
    bool rebuilding_ = false;
};

class GraphView : public QGraphicsView {
    Q_OBJECT
public:
    GraphView(GraphScene* scene, QWidget* parent = nullptr);
    /// Shows every node, never magnified beyond 1:1. Until the user zooms or pans, the view
    /// fits again whenever it is resized (the window's first layout comes after a network
    /// is opened, so a fit at opening time alone would frame the wrong viewport).
    void fitAll();
    /// Whether the view still follows its size (no zoom or pan since the last fitAll).
    bool fitsOnResize() const { return fitOnResize_; }
    /// Scene position at the view's center (where palette double-clicks add nodes).
    QPointF centerScenePos() const;

protected:
    void drawBackground(QPainter* painter, const QRectF& rect) override;
    void keyPressEvent(QKeyEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void resizeEvent(QResizeEvent* e) override;

private:
    GraphScene* graph_;
    bool panning_ = false;
    bool fitOnResize_ = true;
    QPoint panLast_;
};

/// The registry's processor types by category, with a search filter; drag an entry into
/// the graph (or double-click it) to add a processor.
class Palette : public QWidget {
    Q_OBJECT
public:
    explicit Palette(const EditorDocument& doc, QWidget* parent = nullptr);
    void populate();

signals:
    void addRequested(const QString& type);

private:
    void applyFilter(const QString& text);
    const EditorDocument& doc_;
    QLineEdit* filter_;
    QTreeWidget* tree_;
};

}  // namespace lucent::editor
