#pragma once
// A make-beam FE beam clamped to N at its root node, written as a model file: shared by the
// model/ tests (inspect, modes lists).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "test_paths.h"

namespace flexdyn::test {

struct ClampedBeam {
  double length_m = 2.0, mass_per_length_kg_m = 1.0, EI_y = 1.0, EI_z = 1.0;  // N m^2
  int elements = 20, modes = 6;  // make-beam's mode count
  bool lumped = false;
};

/// Runs make-beam into <scratch>/<name> and writes <scratch>/<name>.yaml: the beam with
/// `modes: <modes_key>` (a count or a list), `flexible_extra` lines appended to its `flexible:`
/// section, clamped by a fixed hinge at node 0. Returns the model's path.
inline std::string WriteClampedBeamModel(const std::string& name, const ClampedBeam& beam,
                                         const std::string& modes_key,
                                         const std::string& flexible_extra = "") {
  const std::string dir = ScratchPath(name);
  char args[512];
  std::snprintf(args, sizeof(args),
                "make-beam --length %g --mass-per-length %g --EA 1e9 --EI-y %g --EI-z %g --GJ 1e4 "
                "--polar-inertia 1e-3 --elements %d --modes %d --out-dir %s%s",
                beam.length_m, beam.mass_per_length_kg_m, beam.EI_y, beam.EI_z, beam.elements,
                beam.modes, dir.c_str(), beam.lumped ? " --lumped" : "");
  std::string out;
  EXPECT_EQ(RunCli(args, &out), 0) << out;
  const std::string model = ScratchPath(name + ".yaml");
  std::ofstream(model) << "flexdyn_model: 1\nname: " << name << "\nbodies:\n  - name: beam\n    flexible:\n"
                       << "      modes: " << modes_key << "\n      finite_element:\n"
                       << "        nodes: {file: " << dir << "/nodes.txt}\n"
                       << "        mass_matrix: {file: " << dir << "/mass.txt}\n"
                       << "        mode_shapes: {file: " << dir << "/modes.txt}\n"
                       << "        dof_order: node\n        root_node: 0\n"
                       << "      stiffness: {matrix: {file: " << dir << "/stiffness.txt}}\n"
                       << flexible_extra
                       << "hinges:\n  - name: root\n    p: {body: inertial}\n    q: {body: beam, fe_node: 0}\n"
                       << "    type: fixed\n";
  return model;
}

}  // namespace flexdyn::test
