#include "core/network.h"
#include "core/registry.h"

#include "apps/editor/graphview.h"

#include <algorithm>
#include <cmath>

#include <QDrag>
#include <QGraphicsSceneMouseEvent>
#include <QKeyEvent>
#include <QLineEdit>
#include <QMimeData>
#include <QResizeEvent>
#include <QPainter>
#include <QScrollBar>
#include <QStyleOptionGraphicsItem>
#include <QVBoxLayout>

#include "apps/editor/editordocument.h"

namespace lucent::editor {

namespace {

QString qstr(const std::string& s) { return QString::fromStdString(s); }

constexpr qreal kPortRadius = 6.0;
constexpr qreal kPortSpacing = 56.0;
const QColor kNodeFill(45, 50, 62);
const QColor kNodeHeader(58, 66, 82);
const QColor kText(225, 228, 235);
const QColor kSubText(150, 158, 172);

QFont smallFont(qreal pt) {
    QFont f;
    f.setPointSizeF(pt);
    return f;
}

/// Vertical data flow: curves leave outports downwards and enter inports from above.
QPainterPath curve(QPointF a, QPointF b) {
    QPainterPath path(a);
    qreal dy = std::max(40.0, std::abs(b.y() - a.y()) * 0.5);
    path.cubicTo(a + QPointF(0, dy), b - QPointF(0, dy), b);
    return path;
}

}  // namespace

// ---- PortItem

PortItem::PortItem(Port& port, QGraphicsItem* parent)
    : QGraphicsEllipseItem(-kPortRadius, -kPortRadius, 2 * kPortRadius, 2 * kPortRadius, parent),
      port_(port), color_(port.dataTypeColor()) {
    setBrush(color_);
    setPen(QPen(color_.darker(160), 1.5));
    setAcceptHoverEvents(true);
    setCursor(Qt::CrossCursor);
    setToolTip(QStringLiteral("<b>%1</b> %2 (%3)<br>%4")
                   .arg(qstr(port.name()), isInport() ? "inport" : "outport",
                        port.dataTypeName(), qstr(port.description()).toHtmlEscaped()));
    setZValue(1);
}

bool PortItem::isInport() const { return port_.isInport(); }
QString PortItem::path() const { return qstr(port_.path()); }
QPointF PortItem::anchor() const { return scenePos(); }

GraphScene* PortItem::graph() const { return static_cast<GraphScene*>(scene()); }

void PortItem::setHint(int hint) {
    hint_ = hint;
    if (hint > 0) setPen(QPen(QColor(120, 230, 120), 3));
    else if (hint < 0) setPen(QPen(QColor(120, 120, 120), 1.5));
    else setPen(QPen(color_.darker(160), 1.5));
    setOpacity(hint < 0 ? 0.35 : 1.0);
}

void PortItem::mousePressEvent(QGraphicsSceneMouseEvent* e) {
    if (e->button() != Qt::LeftButton) {
        e->ignore();
        return;
    }
    graph()->beginConnectionDrag(this, e->scenePos());
    e->accept();
}

void PortItem::mouseMoveEvent(QGraphicsSceneMouseEvent* e) { graph()->updateConnectionDrag(e->scenePos()); }

void PortItem::mouseReleaseEvent(QGraphicsSceneMouseEvent* e) { graph()->endConnectionDrag(e->scenePos()); }

void PortItem::hoverEnterEvent(QGraphicsSceneHoverEvent*) {
    if (hint_ == 0) setPen(QPen(Qt::white, 2));
}

void PortItem::hoverLeaveEvent(QGraphicsSceneHoverEvent*) { setHint(hint_); }

// ---- NodeItem

NodeItem::NodeItem(Processor& p) : processor_(p) {
    setFlags(ItemIsMovable | ItemIsSelectable | ItemSendsGeometryChanges);
    setZValue(2);
    QFontMetricsF title(smallFont(10));
    QFontMetricsF sub(smallFont(8));
    auto nIn = qreal(p.inports().size());
    auto nOut = qreal(p.outports().size());
    width_ = std::max({140.0, title.horizontalAdvance(qstr(p.name())) + 28,
                       sub.horizontalAdvance(qstr(p.info().type)) + 28,
                       nIn * kPortSpacing, nOut * kPortSpacing});
    auto place = [&](const auto& ports, qreal y) {
        qreal n = qreal(ports.size());
        for (std::size_t i = 0; i < ports.size(); ++i) {
            auto* item = new PortItem(*ports[i], this);
            item->setPos(width_ * (qreal(i) + 0.5) / n, y);
            ports_.push_back(item);
        }
    };
    place(p.inports(), 0);
    place(p.outports(), height_);
    setToolTip(QStringLiteral("<b>%1</b> (%2)<br>%3")
                   .arg(qstr(p.name()), qstr(p.info().type),
                        qstr(p.info().description).toHtmlEscaped()));
}

QString NodeItem::name() const { return qstr(processor_.name()); }

QRectF NodeItem::boundingRect() const {
    return QRectF(-3, -3, width_ + 6, height_ + 6);
}

void NodeItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    painter->setRenderHint(QPainter::Antialiasing);
    QRectF r(0, 0, width_, height_);
    QPainterPath body;
    body.addRoundedRect(r, 7, 7);
    painter->fillPath(body, kNodeFill);
    // Header band with the processor name.
    painter->save();
    painter->setClipPath(body);
    painter->fillRect(QRectF(0, 15, width_, 24), kNodeHeader);
    painter->restore();
    painter->setPen(isSelected() ? QPen(QColor(240, 192, 64), 2.5) : QPen(QColor(90, 98, 115), 1.2));
    painter->drawPath(body);

    painter->setPen(kText);
    painter->setFont(smallFont(10));
    QFont bold = painter->font();
    bold.setBold(true);
    painter->setFont(bold);
    painter->drawText(QRectF(0, 15, width_, 24), Qt::AlignCenter, name());
    painter->setPen(kSubText);
    painter->setFont(smallFont(7.5));
    painter->drawText(QRectF(0, 40, width_, 13), Qt::AlignCenter, qstr(processor_.info().type));
    // Port names next to their ports.
    painter->setFont(smallFont(6.5));
    for (auto* port : ports_) {
        QPointF c = port->pos();
        QRectF label(c.x() - kPortSpacing / 2, port->isInport() ? 4 : height_ - 15, kPortSpacing, 10);
        // Names longer than the spacing are elided, so neighbours never overlap (the port's
        // tooltip has the whole name).
        const QString text = QFontMetricsF(painter->font())
                                 .elidedText(qstr(port->port().name()), Qt::ElideRight, kPortSpacing - 4);
        painter->drawText(label, Qt::AlignCenter, text);
    }
}

PortItem* NodeItem::portItem(const std::string& name) const {
    for (auto* p : ports_)
        if (p->port().name() == name) return p;
    return nullptr;
}

QPointF NodeItem::sideAnchor(bool right) const {
    return mapToScene(QPointF(right ? width_ : 0, height_ / 2));
}

QVariant NodeItem::itemChange(GraphicsItemChange change, const QVariant& value) {
    if (change == ItemPositionHasChanged && scene())
        static_cast<GraphScene*>(scene())->nodeGeometryChanged(this);
    return QGraphicsItem::itemChange(change, value);
}

// ---- EdgeItem

EdgeItem::EdgeItem(PortItem* from, PortItem* to) : from_(from), to_(to) {
    from_->edges.push_back(this);
    to_->edges.push_back(this);
    setFlags(ItemIsSelectable);
    setZValue(0);
    setPen(QPen(from->color(), 2.5));
    setToolTip(QStringLiteral("%1 \u2192 %2 (%3)")
                   .arg(from->path(), to->path(), from->port().dataTypeName()));
    updatePath();
}

EdgeItem::~EdgeItem() { detach(); }

void EdgeItem::detach() {
    if (from_) std::erase(from_->edges, this);
    if (to_) std::erase(to_->edges, this);
    from_ = to_ = nullptr;
}

void EdgeItem::updatePath() {
    if (from_ && to_) setPath(curve(from_->anchor(), to_->anchor()));
}

QPainterPath EdgeItem::shape() const {
    QPainterPathStroker s;
    s.setWidth(10);
    return s.createStroke(path());
}

void EdgeItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    painter->setRenderHint(QPainter::Antialiasing);
    QColor c = pen().color();
    if (isSelected()) {
        painter->setPen(QPen(QColor(240, 192, 64), 5));
        painter->drawPath(path());
    }
    painter->setPen(QPen(c, 2.5));
    painter->drawPath(path());
}

// ---- LinkItem

LinkItem::LinkItem(NodeItem* a, NodeItem* b, const QString& text) : a_(a), b_(b) {
    setPen(QPen(QColor(170, 175, 190), 1.5, Qt::DashLine));
    setZValue(-1);
    setToolTip(text);
    updatePath();
}

void LinkItem::updatePath() {
    QRectF ra = a_->sceneBoundingRect(), rb = b_->sceneBoundingRect();
    QPainterPath path;
    if (ra.right() < rb.left() || rb.right() < ra.left()) {
        // Side by side: join the facing sides.
        bool aLeft = ra.center().x() < rb.center().x();
        QPointF p = a_->sideAnchor(aLeft), q = b_->sideAnchor(!aLeft);
        qreal dx = (aLeft ? 1 : -1) * std::max(30.0, std::abs(q.x() - p.x()) * 0.4);
        path.moveTo(p);
        path.cubicTo(p + QPointF(dx, 0), q - QPointF(dx, 0), q);
    } else {
        // Stacked: an arc out on the left, clear of the connections in between.
        QPointF p = a_->sideAnchor(false), q = b_->sideAnchor(false);
        qreal x = std::min(p.x(), q.x()) - 40;
        path.moveTo(p);
        path.cubicTo(QPointF(x, p.y()), QPointF(x, q.y()), q);
    }
    setPath(path);
}

// ---- GraphScene

GraphScene::GraphScene(EditorDocument& doc, QObject* parent) : QGraphicsScene(parent), doc_(doc) {
    setItemIndexMethod(NoIndex);
    connect(&doc_, &EditorDocument::networkReset, this, &GraphScene::rebuild);
    connect(&doc_, &EditorDocument::nodeAdded, this, &GraphScene::addNode);
    connect(&doc_, &EditorDocument::nodeRemoving, this, &GraphScene::removeNode);
    connect(&doc_, &EditorDocument::edgeAdded, this, &GraphScene::addEdge);
    connect(&doc_, &EditorDocument::edgeRemoved, this, &GraphScene::removeEdge);
    connect(&doc_, &EditorDocument::linksChanged, this, &GraphScene::rebuildLinks);
    connect(&doc_, &EditorDocument::nodeMoved, this, [this](const QString& name, QPointF pos) {
        if (auto* n = node(name)) n->setPos(pos);
    });
    connect(this, &QGraphicsScene::selectionChanged, this, [this] {
        if (rebuilding_) return;
        QString selected;
        int count = 0;
        for (auto* item : selectedItems())
            if (auto* n = dynamic_cast<NodeItem*>(item)) {
                selected = n->name();
                ++count;
            }
        emit processorSelected(count == 1 ? selected : QString());
    });
    rebuild();
}

GraphScene::~GraphScene() {
    blockSignals(true);
    detachAllEdges();
    nodes_.clear();
    links_.clear();
    clear();
}

void GraphScene::detachAllEdges() {
    for (auto* item : items())
        if (auto* e = dynamic_cast<EdgeItem*>(item)) e->detach();
}

NodeItem* GraphScene::node(const QString& name) const {
    auto it = nodes_.find(name);
    return it == nodes_.end() ? nullptr : it->second;
}

void GraphScene::rebuild() {
    rebuilding_ = true;
    dragSource_ = nullptr;
    dragLine_ = nullptr;
    pressPositions_.clear();
    links_.clear();
    nodes_.clear();
    detachAllEdges();
    clear();
    for (auto& p : doc_.network().processors()) addNode(qstr(p->name()));
    for (auto& c : doc_.network().connections()) addEdge(qstr(c.from->path()), qstr(c.to->path()));
    rebuildLinks();
    rebuilding_ = false;
    emit processorSelected(QString());
}

void GraphScene::addNode(const QString& name) {
    Processor* p = doc_.network().processor(name.toStdString());
    if (!p || node(name)) return;
    auto* item = new NodeItem(*p);
    item->setPos(EditorDocument::position(*p).value_or(QPointF()));
    addItem(item);
    nodes_[name] = item;
}

void GraphScene::removeNode(const QString& name) {
    NodeItem* n = node(name);
    if (!n) return;
    // The network removes connections and links first; drop anything left defensively.
    for (auto* port : n->ports())
        for (auto* e : std::vector<EdgeItem*>(port->edges)) {
            e->detach();
            delete e;
        }
    for (auto* l : std::vector<LinkItem*>(links_))
        if (l->a() == n || l->b() == n) {
            std::erase(links_, l);
            delete l;
        }
    if (dragSource_ && dragSource_->parentItem() == n) {
        delete dragLine_;
        dragLine_ = nullptr;
        dragSource_ = nullptr;
    }
    pressPositions_.erase(n);
    nodes_.erase(name);
    delete n;
}

PortItem* GraphScene::portItem(const QString& path) const {
    int dot = path.indexOf('.');
    if (dot < 0) return nullptr;
    NodeItem* n = node(path.left(dot));
    return n ? n->portItem(path.mid(dot + 1).toStdString()) : nullptr;
}

void GraphScene::addEdge(const QString& from, const QString& to) {
    PortItem* a = portItem(from);
    PortItem* b = portItem(to);
    if (a && b) addItem(new EdgeItem(a, b));
}

void GraphScene::removeEdge(const QString& from, const QString& to) {
    PortItem* a = portItem(from);
    if (!a) return;
    for (auto* e : std::vector<EdgeItem*>(a->edges))
        if (e->from() == a && e->to() && e->to()->path() == to) delete e;
}

void GraphScene::rebuildLinks() {
    for (auto* l : links_) delete l;
    links_.clear();
    // One dashed line per pair of linked processors, listing every linked property pair.
    std::map<std::pair<NodeItem*, NodeItem*>, QStringList> pairs;
    for (auto& l : doc_.network().links()) {
        NodeItem* a = node(qstr(l.a->processor()->name()));
        NodeItem* b = node(qstr(l.b->processor()->name()));
        if (!a || !b || a == b) continue;
        auto key = a < b ? std::make_pair(a, b) : std::make_pair(b, a);
        pairs[key] << QStringLiteral("%1 \u2194 %2").arg(qstr(l.a->path()), qstr(l.b->path()));
    }
    for (auto& [key, texts] : pairs) {
        auto* item = new LinkItem(key.first, key.second, "Linked: " + texts.join(", "));
        addItem(item);
        links_.push_back(item);
    }
}

void GraphScene::nodeGeometryChanged(NodeItem* n) {
    for (auto* port : n->ports())
        for (auto* e : port->edges) e->updatePath();
    for (auto* l : links_)
        if (l->a() == n || l->b() == n) l->updatePath();
}

PortItem* GraphScene::portAt(QPointF scenePos) const {
    // Generous hit area: ports are small.
    for (auto* item : items(QRectF(scenePos - QPointF(8, 8), QSizeF(16, 16))))
        if (auto* p = dynamic_cast<PortItem*>(item)) return p;
    return nullptr;
}

void GraphScene::beginConnectionDrag(PortItem* source, QPointF scenePos) {
    dragSource_ = source;
    dragLine_ = new QGraphicsPathItem;
    dragLine_->setPen(QPen(source->color(), 2, Qt::DashLine));
    dragLine_->setZValue(3);
    addItem(dragLine_);
    // Show at once which ports would accept the connection.
    for (auto& [name, n] : nodes_)
        for (auto* p : n->ports()) {
            if (p == source) continue;
            if (p->isInport() == source->isInport() || p->parentItem() == source->parentItem()) {
                p->setHint(-1);
                continue;
            }
            auto& out = static_cast<OutportBase&>(source->isInport() ? p->port() : source->port());
            auto& in = static_cast<InportBase&>(source->isInport() ? source->port() : p->port());
            p->setHint(doc_.network().connectionProblem(out, in).empty() ? 1 : -1);
        }
    updateConnectionDrag(scenePos);
}

void GraphScene::updateConnectionDrag(QPointF scenePos) {
    if (!dragSource_ || !dragLine_) return;
    QPointF a = dragSource_->anchor();
    dragLine_->setPath(dragSource_->isInport() ? curve(scenePos, a) : curve(a, scenePos));
}

void GraphScene::endConnectionDrag(QPointF scenePos) {
    if (!dragSource_) return;
    PortItem* source = dragSource_;
    dragSource_ = nullptr;
    delete dragLine_;
    dragLine_ = nullptr;
    for (auto& [name, n] : nodes_)
        for (auto* p : n->ports()) p->setHint(0);
    PortItem* target = portAt(scenePos);
    if (!target || target == source) return;
    if (target->isInport() == source->isInport()) {
        emit refused(QStringLiteral("cannot connect '%1' to '%2': both are %3")
                         .arg(source->path(), target->path(),
                              source->isInport() ? "inports" : "outports"));
        return;
    }
    PortItem* out = source->isInport() ? target : source;
    PortItem* in = source->isInport() ? source : target;
    std::string error;
    if (!doc_.connectPorts(out->path().toStdString(), in->path().toStdString(), &error))
        emit refused(qstr(error));
}

void GraphScene::deleteSelection() {
    std::vector<std::string> procs;
    std::vector<std::pair<std::string, std::string>> conns;
    for (auto* item : selectedItems()) {
        if (auto* n = dynamic_cast<NodeItem*>(item)) procs.push_back(n->name().toStdString());
        else if (auto* e = dynamic_cast<EdgeItem*>(item); e && e->from() && e->to())
            conns.emplace_back(e->from()->path().toStdString(), e->to()->path().toStdString());
    }
    clearSelection();
    doc_.removeSelection(procs, conns);
}

void GraphScene::selectProcessor(const QString& name) {
    clearSelection();
    if (auto* n = node(name)) n->setSelected(true);
}

void GraphScene::mousePressEvent(QGraphicsSceneMouseEvent* e) {
    QGraphicsScene::mousePressEvent(e);
    pressPositions_.clear();
    for (auto* item : selectedItems())
        if (auto* n = dynamic_cast<NodeItem*>(item)) pressPositions_[n] = n->pos();
}

void GraphScene::mouseReleaseEvent(QGraphicsSceneMouseEvent* e) {
    QGraphicsScene::mouseReleaseEvent(e);
    // A finished drag of nodes becomes one MoveNodes command.
    std::vector<std::tuple<std::string, QPointF, QPointF>> moves;
    for (auto& [n, old] : pressPositions_)
        if (n->pos() != old) moves.emplace_back(n->name().toStdString(), old, n->pos());
    pressPositions_.clear();
    doc_.moveNodes(moves);
}

void GraphScene::dragEnterEvent(QGraphicsSceneDragDropEvent* e) {
    if (e->mimeData()->hasFormat(kProcessorMime)) e->acceptProposedAction();
    else e->ignore();
}

void GraphScene::dragMoveEvent(QGraphicsSceneDragDropEvent* e) {
    if (e->mimeData()->hasFormat(kProcessorMime)) e->acceptProposedAction();
    else e->ignore();
}

void GraphScene::dropEvent(QGraphicsSceneDragDropEvent* e) {
    if (!e->mimeData()->hasFormat(kProcessorMime)) return;
    std::string type = QString::fromUtf8(e->mimeData()->data(kProcessorMime)).toStdString();
    std::string error;
    std::string name = doc_.addProcessor(type, e->scenePos() - QPointF(70, 30), &error);
    if (name.empty()) emit refused(qstr(error));
    else selectProcessor(qstr(name));
    e->acceptProposedAction();
}

// ---- GraphView

GraphView::GraphView(GraphScene* scene, QWidget* parent) : QGraphicsView(scene, parent), graph_(scene) {
    setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing);
    setDragMode(RubberBandDrag);
    setViewportUpdateMode(FullViewportUpdate);
    setTransformationAnchor(AnchorUnderMouse);
    setAcceptDrops(true);
    setFocusPolicy(Qt::StrongFocus);
    setSceneRect(-5000, -5000, 10000, 10000);
    // Middle drag and the wheel navigate; scroll bars over a huge scene only add clutter.
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
}

void GraphView::fitAll() {
    fitOnResize_ = true;
    QRectF bounds;
    for (auto* item : scene()->items())
        if (dynamic_cast<NodeItem*>(item)) bounds |= item->sceneBoundingRect();
    if (bounds.isEmpty()) {
        resetTransform();
        centerOn(0, 0);
        return;
    }
    bounds.adjust(-40, -40, 40, 40);
    fitInView(bounds, Qt::KeepAspectRatio);
    if (transform().m11() > 1.0) {
        resetTransform();
    }
    centerOn(bounds.center());
}

QPointF GraphView::centerScenePos() const { return mapToScene(viewport()->rect().center()); }

void GraphView::drawBackground(QPainter* painter, const QRectF& rect) {
    painter->fillRect(rect, QColor(30, 33, 40));
    const qreal step = 20;
    QPen minor(QColor(38, 42, 51), 1);
    QPen major(QColor(46, 51, 62), 1);
    for (qreal x = std::floor(rect.left() / step) * step; x < rect.right(); x += step) {
        painter->setPen(std::fmod(std::abs(x), step * 5) < 0.5 ? major : minor);
        painter->drawLine(QPointF(x, rect.top()), QPointF(x, rect.bottom()));
    }
    for (qreal y = std::floor(rect.top() / step) * step; y < rect.bottom(); y += step) {
        painter->setPen(std::fmod(std::abs(y), step * 5) < 0.5 ? major : minor);
        painter->drawLine(QPointF(rect.left(), y), QPointF(rect.right(), y));
    }
}

void GraphView::keyPressEvent(QKeyEvent* e) {
    if (e->key() == Qt::Key_Delete || e->key() == Qt::Key_Backspace) {
        graph_->deleteSelection();
        return;
    }
    QGraphicsView::keyPressEvent(e);
}

void GraphView::resizeEvent(QResizeEvent* e) {
    QGraphicsView::resizeEvent(e);
    if (fitOnResize_) fitAll();
}

void GraphView::wheelEvent(QWheelEvent* e) {
    fitOnResize_ = false;  // the user's own zoom from now on
    double factor = std::pow(1.15, e->angleDelta().y() / 120.0);
    double s = transform().m11() * factor;
    if (s < 0.1 || s > 4.0) return;
    scale(factor, factor);
}

void GraphView::mousePressEvent(QMouseEvent* e) {
    // Middle drag pans; left drag on the background selects with a rubber band.
    if (e->button() == Qt::MiddleButton) {
        fitOnResize_ = false;  // the user's own view from now on
        panning_ = true;
        panLast_ = e->position().toPoint();
        setCursor(Qt::ClosedHandCursor);
        return;
    }
    QGraphicsView::mousePressEvent(e);
}

void GraphView::mouseMoveEvent(QMouseEvent* e) {
    if (panning_) {
        QPoint d = e->position().toPoint() - panLast_;
        panLast_ = e->position().toPoint();
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - d.x());
        verticalScrollBar()->setValue(verticalScrollBar()->value() - d.y());
        return;
    }
    QGraphicsView::mouseMoveEvent(e);
}

void GraphView::mouseReleaseEvent(QMouseEvent* e) {
    if (panning_ && e->button() == Qt::MiddleButton) {
        panning_ = false;
        unsetCursor();
        return;
    }
    QGraphicsView::mouseReleaseEvent(e);
}

// ---- Palette

namespace {

class PaletteTree : public QTreeWidget {
public:
    using QTreeWidget::QTreeWidget;

protected:
    QMimeData* mimeData(const QList<QTreeWidgetItem*>& items) const override {
        if (items.isEmpty() || items.front()->data(0, Qt::UserRole).toString().isEmpty())
            return nullptr;
        auto* mime = new QMimeData;
        mime->setData(kProcessorMime, items.front()->data(0, Qt::UserRole).toString().toUtf8());
        return mime;
    }
    QStringList mimeTypes() const override { return {kProcessorMime}; }
};

}  // namespace

Palette::Palette(const EditorDocument& doc, QWidget* parent) : QWidget(parent), doc_(doc) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    filter_ = new QLineEdit(this);
    filter_->setPlaceholderText(tr("Search processors\u2026"));
    filter_->setClearButtonEnabled(true);
    tree_ = new PaletteTree(this);
    tree_->setHeaderHidden(true);
    tree_->setDragEnabled(true);
    tree_->setDragDropMode(QAbstractItemView::DragOnly);
    tree_->setRootIsDecorated(true);
    layout->addWidget(filter_);
    layout->addWidget(tree_);
    connect(filter_, &QLineEdit::textChanged, this, &Palette::applyFilter);
    connect(tree_, &QTreeWidget::itemDoubleClicked, this, [this](QTreeWidgetItem* item) {
        QString type = item->data(0, Qt::UserRole).toString();
        if (!type.isEmpty()) emit addRequested(type);
    });
    populate();
}

void Palette::populate() {
    tree_->clear();
    std::map<std::string, QTreeWidgetItem*> categories;
    for (const ProcessorFactory* f : doc_.registry().entries()) {
        auto& cat = categories[f->info.category];
        if (!cat) {
            cat = new QTreeWidgetItem(tree_, {qstr(f->info.category)});
            cat->setFlags(Qt::ItemIsEnabled);
            QFont bold = cat->font(0);
            bold.setBold(true);
            cat->setFont(0, bold);
        }
        auto* item = new QTreeWidgetItem(cat, {qstr(f->info.type)});
        item->setData(0, Qt::UserRole, qstr(f->info.type));
        item->setToolTip(0, QStringLiteral("%1<br><i>%2</i>")
                                .arg(qstr(f->info.description).toHtmlEscaped(),
                                     qstr(f->origin).toHtmlEscaped()));
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsDragEnabled);
    }
    tree_->expandAll();
    applyFilter(filter_->text());
}

void Palette::applyFilter(const QString& text) {
    for (int i = 0; i < tree_->topLevelItemCount(); ++i) {
        auto* cat = tree_->topLevelItem(i);
        bool any = false;
        for (int j = 0; j < cat->childCount(); ++j) {
            auto* item = cat->child(j);
            bool match = text.isEmpty() || item->text(0).contains(text, Qt::CaseInsensitive) ||
                         item->toolTip(0).contains(text, Qt::CaseInsensitive) ||
                         cat->text(0).contains(text, Qt::CaseInsensitive);
            item->setHidden(!match);
            any = any || match;
        }
        cat->setHidden(!any);
    }
}

}  // namespace lucent::editor
