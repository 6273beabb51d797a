#pragma once
// Graphics items of the topology graph: a node per body (and the ground), an edge per hinge.
#include <QGraphicsObject>
#include <QGraphicsPathItem>

#include "widgets/topology_graph.h"

namespace flexdyn::widgets {

class EdgeItem;

/// A body (rounded box; flexible bodies with a wavy green border) or the ground (hatched bar).
/// The small circle on its right edge is the connect port: drag from it to another node to
/// request a hinge.
class NodeItem : public QGraphicsObject {
  Q_OBJECT
 public:
  explicit NodeItem(const TopologyNode& node);
  const TopologyNode& node() const { return node_; }
  QString name() const { return node_.name; }
  QRectF boundingRect() const override;
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
  /// The port's centre and radius in item coordinates.
  QPointF portCenter() const;
  bool isOnPort(const QPointF& item_pos) const;
  /// Where an edge toward `toward` (scene) leaves the box.
  QPointF anchorToward(const QPointF& toward) const;
  void addEdge(EdgeItem* edge) { edges_.push_back(edge); }

 signals:
  void moved(const QString& name, const QPointF& position);

 protected:
  QVariant itemChange(GraphicsItemChange change, const QVariant& value) override;

 private:
  QRectF box() const;
  TopologyNode node_;
  QVector<EdgeItem*> edges_;
};

/// A hinge from p's node to q's node: an arrow labelled "name: type"; dashed orange when it
/// closes a loop; red when an end is missing. `parallel` offsets hinges between the same pair.
class EdgeItem : public QGraphicsPathItem {
 public:
  EdgeItem(const TopologyEdge& edge, NodeItem* from, NodeItem* to, int parallel);
  const TopologyEdge& edge() const { return edge_; }
  void updatePath();
  QRectF boundingRect() const override;
  QPainterPath shape() const override;
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

 private:
  TopologyEdge edge_;
  NodeItem* from_;
  NodeItem* to_;
  int parallel_;
  QPointF label_pos_, head_, head_dir_;
};

}  // namespace flexdyn::widgets
