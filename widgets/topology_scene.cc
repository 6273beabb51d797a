#include "widgets/topology_scene.h"

#include <QGraphicsLineItem>
#include <QGraphicsSceneMouseEvent>
#include <QGraphicsTextItem>
#include <QKeyEvent>
#include <QMenu>
#include <QTextCursor>
#include <QWheelEvent>

#include "widgets/topology_items.h"

namespace flexdyn::widgets {
namespace {

constexpr const char* kGround = "inertial";

/// The in-place name editor: Enter or focus loss commits, Escape cancels.
class RenameItem : public QGraphicsTextItem {
 public:
  RenameItem(const QString& text, std::function<void(const QString&, bool)> done)
      : QGraphicsTextItem(text), done_(std::move(done)) {
    setTextInteractionFlags(Qt::TextEditorInteraction);
    setDefaultTextColor(Qt::black);
    setZValue(10);
  }
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override {
    painter->fillRect(boundingRect(), QColor(255, 255, 210));
    QGraphicsTextItem::paint(painter, option, widget);
  }

 protected:
  void keyPressEvent(QKeyEvent* event) override {
    if (event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter) return finish(true);
    if (event->key() == Qt::Key_Escape) return finish(false);
    QGraphicsTextItem::keyPressEvent(event);
  }
  void focusOutEvent(QFocusEvent* event) override {
    QGraphicsTextItem::focusOutEvent(event);
    finish(true);
  }

 private:
  void finish(bool commit) {
    if (finished_) return;
    finished_ = true;
    done_(toPlainText().trimmed(), commit);
  }
  std::function<void(const QString&, bool)> done_;
  bool finished_ = false;
};

}  // namespace

TopologyScene::TopologyScene(QObject* parent) : QGraphicsScene(parent) {
  connect(this, &QGraphicsScene::selectionChanged, this, &TopologyScene::onSelectionChanged);
}

NodeItem* TopologyScene::findNode(const QString& name) const {
  for (QGraphicsItem* item : items())
    if (auto* node = dynamic_cast<NodeItem*>(item); node && node->name() == name) return node;
  return nullptr;
}

QPointF TopologyScene::portScenePosition(const QString& name) const {
  NodeItem* node = findNode(name);
  return node ? node->mapToScene(node->portCenter()) : QPointF();
}

QPointF TopologyScene::nodeScenePosition(const QString& name) const {
  NodeItem* node = findNode(name);
  return node ? node->sceneBoundingRect().center() : QPointF();
}

void TopologyScene::setGraph(const TopologyGraph& graph) {
  if (dragging_node_ || connect_from_) {  // not under the mouse: after the gesture
    pending_graph_ = graph;
    has_pending_graph_ = true;
    return;
  }
  has_pending_graph_ = false;
  QString kind, name;
  for (QGraphicsItem* item : selectedItems()) {
    if (auto* node = dynamic_cast<NodeItem*>(item)) kind = "body", name = node->name();
    if (auto* edge = dynamic_cast<EdgeItem*>(item)) kind = "hinge", name = edge->edge().name;
  }
  rebuilding_ = true;
  connect_from_ = nullptr;
  rubber_line_ = nullptr;
  clear();
  graph_ = graph;
  const QMap<QString, QPointF> tidy = TidyLayout(graph);
  QMap<QString, NodeItem*> nodes;
  for (const TopologyNode& n : graph.nodes) {
    auto* item = new NodeItem(n);
    item->setPos(n.has_position ? n.position : tidy.value(n.name));
    addItem(item);
    nodes[n.name] = item;
    connect(item, &NodeItem::moved, this, [this](const QString& node, const QPointF& p) {
      if (!rebuilding_ && dragging_node_) emit nodeMoved(node, p, drag_session_);
    });
  }
  QMap<QPair<QString, QString>, int> pair_count;
  for (const TopologyEdge& e : graph.edges) {
    NodeItem* from = nodes.value(e.from);
    NodeItem* to = nodes.value(e.to);
    if (!from || !to || from == to) continue;  // a hinge naming an unknown body: shown by diagnostics
    const auto key = e.from < e.to ? qMakePair(e.from, e.to) : qMakePair(e.to, e.from);
    addItem(new EdgeItem(e, from, to, pair_count[key]++));
  }
  setSceneRect(itemsBoundingRect().adjusted(-200, -150, 200, 150));
  rebuilding_ = false;
  if (!name.isEmpty()) {
    rebuilding_ = true;
    selectItem(kind, name);
    rebuilding_ = false;
  }
}

void TopologyScene::setNodePositions(const QMap<QString, QPointF>& positions) {
  rebuilding_ = true;
  for (auto it = positions.begin(); it != positions.end(); ++it)
    if (NodeItem* node = findNode(it.key()); node && node->pos() != it.value()) node->setPos(it.value());
  rebuilding_ = false;
}

void TopologyScene::selectItem(const QString& kind, const QString& name) {
  const bool was = rebuilding_;
  rebuilding_ = true;
  clearSelection();
  for (QGraphicsItem* item : items()) {
    if (auto* node = dynamic_cast<NodeItem*>(item); node && kind == "body" && node->name() == name)
      node->setSelected(true);
    if (auto* edge = dynamic_cast<EdgeItem*>(item); edge && kind == "hinge" && edge->edge().name == name)
      edge->setSelected(true);
  }
  rebuilding_ = was;
}

void TopologyScene::onSelectionChanged() {
  if (rebuilding_) return;
  const QList<QGraphicsItem*> selected = selectedItems();
  if (selected.size() != 1) {
    if (selected.isEmpty()) emit selectionRequested("", "");
    return;
  }
  if (auto* node = dynamic_cast<NodeItem*>(selected.front()))
    emit selectionRequested(node->name() == kGround ? "" : "body", node->name() == kGround ? "" : node->name());
  if (auto* edge = dynamic_cast<EdgeItem*>(selected.front()))
    emit selectionRequested("hinge", edge->edge().name);
}

NodeItem* TopologyScene::nodeAt(const QPointF& scene_pos) const {
  for (QGraphicsItem* item : items(scene_pos))
    if (auto* node = dynamic_cast<NodeItem*>(item)) return node;
  return nullptr;
}

void TopologyScene::mousePressEvent(QGraphicsSceneMouseEvent* event) {
  if (event->button() == Qt::LeftButton) {
    NodeItem* node = nodeAt(event->scenePos());
    if (node && node->isOnPort(node->mapFromScene(event->scenePos()))) {
      connect_from_ = node;
      rubber_line_ = addLine(QLineF(event->scenePos(), event->scenePos()), QPen(Qt::darkBlue, 1.5, Qt::DashLine));
      rubber_line_->setZValue(5);
      event->accept();
      return;
    }
    if (node) {
      dragging_node_ = true;
      ++drag_session_;
    }
  }
  QGraphicsScene::mousePressEvent(event);
}

void TopologyScene::mouseMoveEvent(QGraphicsSceneMouseEvent* event) {
  if (connect_from_ && rubber_line_) {
    rubber_line_->setLine(QLineF(connect_from_->mapToScene(connect_from_->portCenter()), event->scenePos()));
    event->accept();
    return;
  }
  QGraphicsScene::mouseMoveEvent(event);
}

void TopologyScene::mouseReleaseEvent(QGraphicsSceneMouseEvent* event) {
  if (connect_from_) {
    const QString from = connect_from_->name();
    delete rubber_line_;
    rubber_line_ = nullptr;
    connect_from_ = nullptr;
    NodeItem* target = nodeAt(event->scenePos());
    if (target && target->name() != from) {
      // Hinges point from the inboard (p) body to the new one (q); the ground is always p.
      if (target->name() == kGround) emit hingeRequested(target->name(), from);
      else emit hingeRequested(from, target->name());
    }
    if (has_pending_graph_) setGraph(pending_graph_);
    event->accept();
    return;
  }
  QGraphicsScene::mouseReleaseEvent(event);
  dragging_node_ = false;
  if (has_pending_graph_) setGraph(pending_graph_);
}

void TopologyScene::mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event) {
  NodeItem* node = nodeAt(event->scenePos());
  if (!node) {
    if (!itemAt(event->scenePos(), QTransform())) emit bodyRequested(event->scenePos());
    event->accept();
    return;
  }
  if (node->name() != kGround) startRename(node);
  event->accept();
}

void TopologyScene::startRename(NodeItem* node) {
  const QString old_name = node->name();
  auto* editor = new RenameItem(old_name, [this, old_name](const QString& text, bool commit) {
    QMetaObject::invokeMethod(this, [this, old_name, text, commit] {
      for (QGraphicsItem* item : items())
        if (dynamic_cast<RenameItem*>(item)) delete item;
      if (commit && !text.isEmpty() && text != old_name) emit renameRequested("body", old_name, text);
    }, Qt::QueuedConnection);
  });
  addItem(editor);
  editor->setPos(node->pos() + QPointF(4, 0));
  editor->setFocus();
  QTextCursor cursor = editor->textCursor();
  cursor.select(QTextCursor::Document);
  editor->setTextCursor(cursor);
}

void TopologyScene::keyPressEvent(QKeyEvent* event) {
  if (focusItem()) return QGraphicsScene::keyPressEvent(event);  // the rename editor
  if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) {
    for (QGraphicsItem* item : selectedItems()) {
      if (auto* node = dynamic_cast<NodeItem*>(item); node && node->name() != kGround)
        return emit deleteRequested("body", node->name());
      if (auto* edge = dynamic_cast<EdgeItem*>(item)) return emit deleteRequested("hinge", edge->edge().name);
    }
  }
  QGraphicsScene::keyPressEvent(event);
}

void TopologyScene::contextMenuEvent(QGraphicsSceneContextMenuEvent* event) {
  QMenu menu;
  NodeItem* node = nodeAt(event->scenePos());
  EdgeItem* edge = nullptr;
  for (QGraphicsItem* item : items(event->scenePos()))
    if (!edge) edge = dynamic_cast<EdgeItem*>(item);
  const QPointF pos = event->scenePos();
  if (node && node->name() != kGround) {
    const QString name = node->name();
    menu.addAction("Add sensor", this, [this, name] { emit addSensorRequested(name); });
    menu.addAction("Add momentum wheel", this, [this, name] { emit addWheelRequested(name); });
    menu.addAction("Rename", this, [this, node] { startRename(node); });
    menu.addSeparator();
    menu.addAction("Delete body", this, [this, name] { emit deleteRequested("body", name); });
  } else if (edge) {
    const QString name = edge->edge().name;
    menu.addAction("Delete hinge", this, [this, name] { emit deleteRequested("hinge", name); });
  } else {
    menu.addAction("Add body here", this, [this, pos] { emit bodyRequested(pos); });
    menu.addAction("Tidy layout", this, [this] { emit tidyRequested(); });
  }
  menu.exec(event->screenPos());
}

TopologyView::TopologyView(TopologyScene* scene, QWidget* parent) : QGraphicsView(scene, parent) {
  setRenderHint(QPainter::Antialiasing);
  setDragMode(QGraphicsView::RubberBandDrag);
  setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
  setMinimumSize(300, 200);
}

void TopologyView::fitGraph() {
  const QRectF r = scene()->itemsBoundingRect().adjusted(-40, -40, 40, 40);
  if (r.isValid()) fitInView(r, Qt::KeepAspectRatio);
  if (transform().m11() > 1.0) setTransform(QTransform());  // never zoom in past 100 %
}

void TopologyView::wheelEvent(QWheelEvent* event) {
  const double factor = event->angleDelta().y() > 0 ? 1.15 : 1 / 1.15;
  scale(factor, factor);
  event->accept();
}

}  // namespace flexdyn::widgets
