#pragma once
// What the topology graph editor shows: plain display data, filled by the workbench from a
// ModelSpec (app/workbench/topology_adapter.cc). The widgets draw it and report user requests;
// they never edit a model themselves.
#include <QMap>
#include <QPointF>
#include <QString>
#include <QStringList>
#include <QVector>

namespace flexdyn::widgets {

struct TopologyNode {
  enum class Kind { kGround, kRigid, kFlexible };
  QString name;
  Kind kind = Kind::kRigid;
  double mass_kg = 0.0;
  int num_modes = 0;
  QStringList sensors, wheels;  ///< drawn as badges on the node
  bool has_position = false;    ///< from the model's layout: section
  QPointF position;
  int depth = -1;               ///< tree depth (0 = ground), -1 = not connected
  bool has_error = false;       ///< a diagnostic of severity error names this body
};

struct TopologyEdge {
  QString name;
  QString from, to;  ///< p body, q body (names; "inertial" is the ground)
  QString type;      ///< "free", "revolute 3", ...
  bool loop = false;   ///< closes a loop (not in the spanning tree)
  bool valid = true;   ///< both ends exist
  bool has_error = false;  ///< a diagnostic of severity error names this hinge
};

struct TopologyGraph {
  QVector<TopologyNode> nodes;
  QVector<TopologyEdge> edges;
};

/// Layered layout: the ground on the left, each tree depth one column to the right, nodes of a
/// column in model order; unconnected bodies in a last column. Scene coordinates.
QMap<QString, QPointF> TidyLayout(const TopologyGraph& graph);

}  // namespace flexdyn::widgets
