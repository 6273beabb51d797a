#include "widgets/view3d/scene_layout.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/io/matrix_file.h"

namespace flexdyn::view3d {

GeometrySpec InertiaEquivalentBox(double mass, const Eigen::Vector3d& s_B, const Eigen::Matrix3d& J_B) {
  GeometrySpec box;
  box.type = GeometrySpec::Type::kBox;
  box.size = Eigen::Vector3d::Constant(0.1);
  if (!(mass > 0.0) || !J_B.allFinite() || !s_B.allFinite()) return box;
  const Eigen::Vector3d p_BoBcm_B = s_B / mass;
  box.position_B = p_BoBcm_B;
  // Parallel-axis theorem: inertia about the mass centre, then its principal axes.
  const Eigen::Matrix3d J_Bcm = J_B - mass * (p_BoBcm_B.squaredNorm() * Eigen::Matrix3d::Identity() -
                                               p_BoBcm_B * p_BoBcm_B.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (J_Bcm + J_Bcm.transpose()));
  if (eig.info() != Eigen::Success) return box;
  const Eigen::Vector3d I = eig.eigenvalues();
  // Uniform box: I_x = m (ly^2 + lz^2) / 12, so lx^2 = 6 (I_y + I_z - I_x) / m.
  Eigen::Vector3d size;
  for (int k = 0; k < 3; ++k) {
    const double l2 = 6.0 * (I.sum() - 2.0 * I(k)) / mass;
    size(k) = std::sqrt(std::max(l2, 0.0));
  }
  const double l_max = size.maxCoeff();
  if (!(l_max > 0.0)) return box;
  box.size = size.cwiseMax(0.05 * l_max);  // a plate or rod stays visible
  Eigen::Matrix3d R_BG = eig.eigenvectors();
  if (R_BG.determinant() < 0.0) R_BG.col(2) = -R_BG.col(2);
  box.R_BG = R_BG;
  return box;
}

namespace {

BodyLayout MakeBodyLayout(const Model& model, const ModelSpec& spec, int b) {
  const Body& body = model.body(b);
  const BodySpec* body_spec = b < static_cast<int>(spec.bodies.size()) ? &spec.bodies[b] : nullptr;
  BodyLayout layout;
  layout.name = body.name;
  const bool is_fe = body.fe_node_positions_B.rows() > 0;
  if (is_fe) layout.fe_mesh.nodes_B = body.fe_node_positions_B;
  if (is_fe && body_spec && body_spec->flexible) layout.fe_mesh.beams = body_spec->flexible->fe.beam_elements;

  if (body_spec) {
    for (const GeometrySpec& g : body_spec->geometry) {
      if (g.type == GeometrySpec::Type::kFeMesh) {
        if (!is_fe) continue;
        if (!layout.has_fe_mesh) {
          layout.fe_mesh.color = g.color;
          layout.fe_mesh.opacity = g.opacity;
        }
        layout.has_fe_mesh = true;
        layout.fe_mesh.triangles.insert(layout.fe_mesh.triangles.end(), g.triangles.begin(), g.triangles.end());
        continue;
      }
      GeometrySpec shape = g;
      if (shape.type == GeometrySpec::Type::kMesh)
        shape.mesh_file = io::ResolveSidePath(g.mesh_file, spec.source_file);
      layout.shapes.push_back(shape);
    }
  }
  const bool has_geometry = body_spec && !body_spec->geometry.empty();
  if (!has_geometry && is_fe) layout.has_fe_mesh = true;
  if (!has_geometry && !is_fe) {
    const dynamics::BodyInertia& m = body.inertia;
    const Eigen::Matrix3d J_B = m.m0.topLeftCorner<3, 3>();
    const Eigen::Vector3d s_B = m.CalcFirstMoment(Eigen::VectorXd::Zero(m.num_modes));
    GeometrySpec box = InertiaEquivalentBox(m.mass(), s_B, J_B);
    box.opacity = 0.6;  // a placeholder: let wheels and frames inside show through
    layout.shapes.push_back(box);
  }
  return layout;
}

}  // namespace

SceneLayout MakeSceneLayout(const Model& model, const ModelSpec& spec) {
  SceneLayout scene;
  for (int b = 0; b < model.num_bodies(); ++b) scene.bodies.push_back(MakeBodyLayout(model, spec, b));
  for (const MomentumWheel& w : model.wheels()) scene.wheels.push_back({w.name, w.sensor, w.axis_S.normalized()});
  for (const ForceElement& e : model.force_elements())
    scene.force_elements.push_back({e.name, e.type == ForceElementSpec::Type::kBushing, e.tension_only});
  for (const Hinge& h : model.hinges()) scene.hinge_names.push_back(h.name);
  for (const Sensor& s : model.sensors()) scene.sensor_names.push_back(s.name);
  scene.has_orbit = model.environment().central_body;
  return scene;
}

}  // namespace flexdyn::view3d
