#include "widgets/topology_graph.h"

#include <algorithm>

namespace flexdyn::widgets {

QMap<QString, QPointF> TidyLayout(const TopologyGraph& graph) {
  constexpr double kColumn = 290.0, kRow = 140.0;
  int max_depth = 0;
  for (const TopologyNode& n : graph.nodes) max_depth = std::max(max_depth, n.depth);
  QMap<int, int> rows;  // nodes placed per column
  QMap<QString, QPointF> positions;
  for (const TopologyNode& n : graph.nodes) {
    const int column = n.depth >= 0 ? n.depth : max_depth + 1;
    const int row = rows[column]++;
    positions[n.name] = QPointF(column * kColumn, row * kRow);
  }
  return positions;
}

}  // namespace flexdyn::widgets
