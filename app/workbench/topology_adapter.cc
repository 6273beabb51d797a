#include "app/workbench/topology_adapter.h"

#include "core/io/spec_fields.h"
#include "core/model/spec_edit.h"

namespace flexdyn::workbench {

namespace {

bool NamedByError(const Diagnostics* diagnostics, const std::string& path) {
  if (!diagnostics) return false;
  for (const Diagnostic& d : diagnostics->items())
    if (d.severity == Severity::kError && d.field.compare(0, path.size(), path) == 0 &&
        (d.field.size() == path.size() || d.field[path.size()] == '.'))
      return true;
  return false;
}

}  // namespace

widgets::TopologyGraph MakeTopologyGraph(const ModelSpec& spec, const Diagnostics* diagnostics) {
  using widgets::TopologyNode;
  const SpecTopology topo = DescribeTopology(spec);
  widgets::TopologyGraph graph;
  auto place = [&](TopologyNode* node) {
    auto it = spec.layout.node_positions.find(node->name.toStdString());
    if (it == spec.layout.node_positions.end()) return;
    node->has_position = true;
    node->position = QPointF(it->second.x(), it->second.y());
  };
  TopologyNode ground;
  ground.name = kInertialBodyName;
  ground.kind = TopologyNode::Kind::kGround;
  ground.depth = 0;
  place(&ground);
  graph.nodes.push_back(ground);
  for (size_t b = 0; b < spec.bodies.size(); ++b) {
    const BodySpec& body = spec.bodies[b];
    TopologyNode node;
    node.name = QString::fromStdString(body.name);
    node.kind = body.flexible ? TopologyNode::Kind::kFlexible : TopologyNode::Kind::kRigid;
    node.mass_kg = body.mass_properties_given || !body.flexible ? body.mass : 0.0;
    node.num_modes = body.flexible ? body.flexible->num_modes : 0;
    node.depth = topo.body_depth[b];
    for (const SensorSpec& s : spec.sensors)
      if (s.point.body == body.name) node.sensors << QString::fromStdString(s.name);
    for (const WheelSpec& w : spec.wheels)
      for (const SensorSpec& s : spec.sensors)
        if (s.name == w.sensor && s.point.body == body.name) node.wheels << QString::fromStdString(w.name);
    node.has_error = NamedByError(diagnostics, io::ItemPath(spec, {io::SpecSection::kBody, static_cast<int>(b)}));
    place(&node);
    graph.nodes.push_back(node);
  }
  for (size_t k = 0; k < spec.hinges.size(); ++k) {
    const HingeSpec& h = spec.hinges[k];
    widgets::TopologyEdge edge;
    edge.name = QString::fromStdString(h.name);
    edge.from = QString::fromStdString(h.p.body);
    edge.to = QString::fromStdString(h.q.body);
    edge.type = QString::fromStdString(io::HingeTypeName(h));
    edge.valid = topo.hinge_valid[k];
    edge.loop = edge.valid && !topo.hinge_in_tree[k];
    edge.has_error = NamedByError(diagnostics, io::ItemPath(spec, {io::SpecSection::kHinge, static_cast<int>(k)}));
    graph.edges.push_back(edge);
  }
  return graph;
}

}  // namespace flexdyn::workbench
