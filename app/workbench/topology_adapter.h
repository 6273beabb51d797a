#pragma once
// The topology graph's display data from a ModelSpec (core's DescribeTopology decides which
// hinges are in the tree and which close loops, as the compiler will).
#include "core/model/model_spec.h"
#include "widgets/topology_graph.h"

namespace flexdyn::workbench {

/// `diagnostics` (optional): bodies and hinges named by an error are flagged.
widgets::TopologyGraph MakeTopologyGraph(const ModelSpec& spec, const Diagnostics* diagnostics = nullptr);

}  // namespace flexdyn::workbench
