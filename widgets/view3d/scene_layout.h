#pragma once
// What the 3-D view draws, gathered once from a compiled Model and its ModelSpec: per body its
// shapes (docs/model-format.md "geometry"), its undeformed FE nodes with beam elements and shell
// triangles, and a default shape for bodies without geometry; the wheels, force elements, hinges
// and sensors.
// The view builds its actors from this and never looks at the Model again (a benchmark or a
// test can build a layout by hand, e.g. a 5000-node plate whose mass matrix would not fit).

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/model/model.h"
#include "core/model/model_spec.h"

namespace flexdyn::view3d {

struct FeMeshLayout {
  Eigen::MatrixXd nodes_B;                    ///< (n x 3) undeformed node positions, m
  std::vector<std::array<int, 2>> beams;      ///< 0-based node pairs, drawn as lines
  std::vector<std::array<int, 3>> triangles;  ///< 0-based node triples, drawn as surface
  std::optional<Eigen::Vector3d> color;       ///< rgb in [0, 1]; empty = the body's default
  double opacity = 1.0;
};

struct BodyLayout {
  std::string name;
  /// Primitive and mesh shapes (not fe_mesh), in file order; mesh_file already resolved.
  std::vector<GeometrySpec> shapes;
  bool has_fe_mesh = false;
  FeMeshLayout fe_mesh;
};

struct WheelLayout {
  std::string name;
  int sensor = -1;                                    ///< index into SystemPose::sensors
  Eigen::Vector3d axis_S = Eigen::Vector3d::UnitZ();  ///< unit spin axis along S
};

struct ForceElementLayout {
  std::string name;
  bool bushing = false;       ///< a six-axis bushing (else a point-to-point spring-damper)
  bool tension_only = false;  ///< a tether: drawn as a line, dashed when slack
};

struct SceneLayout {
  std::vector<BodyLayout> bodies;  ///< Model::bodies() order
  std::vector<WheelLayout> wheels;
  std::vector<ForceElementLayout> force_elements;  ///< Model::force_elements() order
  std::vector<std::string> hinge_names, sensor_names;
  bool has_orbit = false;
};

/// Layout of `model` compiled from `spec`: the spec's geometry (mesh paths resolved against
/// spec.source_file), FE nodes from the model, beam elements and triangles from the spec. A
/// finite_element body without geometry gets one fe_mesh; any other body without geometry gets
/// its inertia-equivalent box (InertiaEquivalentBox on the model's mass properties).
SceneLayout MakeSceneLayout(const Model& model, const ModelSpec& spec);

/// The box of uniform density with the body's mass m (kg), first moment s_B = m p_BoBcm_B
/// (kg m) and inertia J_B about Bo (kg m^2): centred on the mass centre, edges along the
/// principal axes. Degenerate data (m <= 0, a line or point mass) give a 0.1 m cube at Bcm.
GeometrySpec InertiaEquivalentBox(double mass, const Eigen::Vector3d& s_B, const Eigen::Matrix3d& J_B);

}  // namespace flexdyn::view3d
