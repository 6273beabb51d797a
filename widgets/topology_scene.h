#pragma once
// The topology graph editor's scene: shows a TopologyGraph and turns mouse and keyboard input
// into requests (add a body, connect two bodies by a hinge, rename, delete, move). The owner
// (the workbench) turns requests into undoable edits and calls setGraph() with the result.
//  * double-click on empty space: bodyRequested; double-click a body: rename in place
//  * drag from a node's port (circle on its right edge) to another node: hingeRequested
//  * drag a node: nodeMoved (one `session` per drag), Delete key: deleteRequested
#include <QGraphicsScene>
#include <QGraphicsView>

#include "widgets/topology_graph.h"

class QGraphicsLineItem;
class QGraphicsTextItem;

namespace flexdyn::widgets {

class NodeItem;

class TopologyScene : public QGraphicsScene {
  Q_OBJECT
 public:
  explicit TopologyScene(QObject* parent = nullptr);

  /// Rebuilds the items; nodes without a stored position are placed by TidyLayout. Keeps the
  /// selection (by name).
  void setGraph(const TopologyGraph& graph);
  const TopologyGraph& graph() const { return graph_; }
  /// Moves nodes to stored positions (after an undo of a move); no signals.
  void setNodePositions(const QMap<QString, QPointF>& positions);
  /// Selects the body node or hinge edge with this name ("" clears); no selectionRequested.
  void selectItem(const QString& kind, const QString& name);
  NodeItem* findNode(const QString& name) const;
  /// Scene position of a node's port (for tests and scripted drags).
  QPointF portScenePosition(const QString& node) const;
  QPointF nodeScenePosition(const QString& node) const;

 signals:
  void bodyRequested(const QPointF& scene_position);
  void hingeRequested(const QString& p_body, const QString& q_body);
  void renameRequested(const QString& kind, const QString& old_name, const QString& new_name);
  void deleteRequested(const QString& kind, const QString& name);
  void addSensorRequested(const QString& body);
  void addWheelRequested(const QString& body);
  void tidyRequested();
  void nodeMoved(const QString& name, const QPointF& position, int session);
  /// The user selected a body ("body") or hinge ("hinge") here; "" = nothing.
  void selectionRequested(const QString& kind, const QString& name);

 protected:
  void mousePressEvent(QGraphicsSceneMouseEvent* event) override;
  void mouseMoveEvent(QGraphicsSceneMouseEvent* event) override;
  void mouseReleaseEvent(QGraphicsSceneMouseEvent* event) override;
  void mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void contextMenuEvent(QGraphicsSceneContextMenuEvent* event) override;

 private:
  NodeItem* nodeAt(const QPointF& scene_pos) const;
  void startRename(NodeItem* node);
  void onSelectionChanged();

  TopologyGraph graph_;
  bool rebuilding_ = false;
  NodeItem* connect_from_ = nullptr;
  QGraphicsLineItem* rubber_line_ = nullptr;
  bool dragging_node_ = false;
  TopologyGraph pending_graph_;  // arrived during a gesture
  bool has_pending_graph_ = false;
  int drag_session_ = 0;
};

/// The view: antialiased, zoom with the wheel, rubber-band selection on empty space.
class TopologyView : public QGraphicsView {
  Q_OBJECT
 public:
  explicit TopologyView(TopologyScene* scene, QWidget* parent = nullptr);
  /// Fits the whole graph in the view.
  void fitGraph();

 protected:
  void wheelEvent(QWheelEvent* event) override;
};

}  // namespace flexdyn::widgets
