// Geometric stiffness of FE beam trees under body-frame inertial loading (see header).
#include "core/dynamics/geometric_stiffness.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

namespace flexdyn::dynamics {
namespace {

struct BeamTree {
  std::vector<int> order;        // nodes reached from the root, breadth first (root first)
  std::vector<int> parent;       // parent node, -1 for the root and unreached nodes
  std::vector<int> element;      // element joining a node to its parent, -1 if none
  std::vector<bool> flipped;     // element stored as (child, parent)
};

BeamTree BuildTree(const FiniteElementSpec& fe) {
  const int num_nodes = static_cast<int>(fe.node_positions_B.rows());
  const int num_elements = static_cast<int>(fe.beam_elements.size());
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("geometric stiffness: " + what);
  };
  if (fe.root_node < 0 || fe.root_node >= num_nodes) fail("root node out of range");
  std::vector<std::vector<int>> incident(num_nodes);
  for (int e = 0; e < num_elements; ++e) {
    const auto& ab = fe.beam_elements[e];
    if (ab[0] < 0 || ab[0] >= num_nodes || ab[1] < 0 || ab[1] >= num_nodes || ab[0] == ab[1]) {
      fail("beam element " + std::to_string(e) + " has bad node indices");
    }
    incident[ab[0]].push_back(e);
    incident[ab[1]].push_back(e);
  }
  BeamTree tree;
  tree.parent.assign(num_nodes, -1);
  tree.element.assign(num_nodes, -1);
  tree.flipped.assign(num_nodes, false);
  std::vector<bool> seen(num_nodes, false), used(num_elements, false);
  tree.order.push_back(fe.root_node);
  seen[fe.root_node] = true;
  for (size_t head = 0; head < tree.order.size(); ++head) {
    const int p = tree.order[head];
    for (int e : incident[p]) {
      if (used[e]) continue;
      used[e] = true;
      const auto& ab = fe.beam_elements[e];
      const int c = ab[0] == p ? ab[1] : ab[0];
      if (seen[c]) fail("beam elements form a closed loop (element " + std::to_string(e) + ")");
      seen[c] = true;
      tree.parent[c] = p;
      tree.element[c] = e;
      tree.flipped[c] = (ab[0] == c);
      tree.order.push_back(c);
    }
  }
  for (int e = 0; e < num_elements; ++e) {
    if (!used[e]) {
      fail("beam element " + std::to_string(e) + " is not connected to the root node " +
           std::to_string(fe.root_node));
    }
  }
  return tree;
}

// Rotation whose first column is the unit element axis (any completion; the geometric
// stiffness used here is isotropic about the axis).
Eigen::Matrix3d ElementTriad(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d e1 = axis.normalized();
  const Eigen::Vector3d trial =
      std::abs(e1.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e2 = e1.cross(trial).normalized();
  Eigen::Matrix3d R;
  R << e1, e2, e1.cross(e2);
  return R;
}

// Element geometric stiffness in the body frame, DOFs of (node a, node b).
Eigen::MatrixXd GlobalElementGeometricStiffness(const FiniteElementSpec& fe, int a, int b,
                                                double axial_force) {
  const Eigen::Vector3d d =
      (fe.node_positions_B.row(b) - fe.node_positions_B.row(a)).transpose();
  const double L = d.norm();
  if (!(L > 0.0)) {
    throw std::invalid_argument("geometric stiffness: beam element between nodes " +
                                std::to_string(a) + " and " + std::to_string(b) +
                                " has zero length");
  }
  const Eigen::Matrix3d R = ElementTriad(d);
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(12, 12);  // local = T * global
  for (int i = 0; i < 4; ++i) T.block<3, 3>(3 * i, 3 * i) = R.transpose();
  return T.transpose() * CalcBeamElementGeometricStiffness(axial_force, L) * T;
}

}  // namespace

Eigen::VectorXd CalcBeamAxialForces(const FiniteElementSpec& fe, const Eigen::Matrix3d& E_B,
                                    const Eigen::Vector3d& a_B) {
  const int num_nodes = static_cast<int>(fe.node_positions_B.rows());
  if (fe.mass_matrix.rows() != 6 * num_nodes || fe.mass_matrix.cols() != 6 * num_nodes) {
    throw std::invalid_argument("geometric stiffness: mass matrix must be 6 n_nodes square");
  }
  const BeamTree tree = BuildTree(fe);
  // Nodal inertia loads F = M_tt g, g_l = f(r_l) on the translational DOFs.
  Eigen::VectorXd g = Eigen::VectorXd::Zero(6 * num_nodes);
  for (int l = 0; l < num_nodes; ++l) {
    g.segment<3>(6 * l) = -E_B * fe.node_positions_B.row(l).transpose() - a_B;
  }
  const Eigen::VectorXd F = fe.mass_matrix * g;
  // Accumulate outboard loads leaf to root; the force in the element to the parent is the
  // outboard resultant along the element axis (parent -> child), tension positive.
  std::vector<Eigen::Vector3d> outboard(num_nodes, Eigen::Vector3d::Zero());
  Eigen::VectorXd axial = Eigen::VectorXd::Zero(static_cast<int>(fe.beam_elements.size()));
  for (auto it = tree.order.rbegin(); it != tree.order.rend(); ++it) {
    const int c = *it;
    outboard[c] += F.segment<3>(6 * c);
    const int p = tree.parent[c];
    if (p < 0) continue;
    const Eigen::Vector3d axis =
        (fe.node_positions_B.row(c) - fe.node_positions_B.row(p)).transpose();
    axial(tree.element[c]) = outboard[c].dot(axis.normalized());
    outboard[p] += outboard[c];
  }
  return axial;
}

Eigen::MatrixXd CalcBeamElementGeometricStiffness(double P, double L) {
  // Consistent geometric stiffness of a cubic Hermite element: P/(30 L) [36 3L -36 3L; ...].
  Eigen::Matrix4d kb;
  kb << 36, 3 * L, -36, 3 * L,  //
      3 * L, 4 * L * L, -3 * L, -L * L,  //
      -36, -3 * L, 36, -3 * L,  //
      3 * L, -L * L, -3 * L, 4 * L * L;
  kb *= P / (30.0 * L);
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(12, 12);
  // (v, rz) with rz = dv/dx; (w, ry) with ry = -dw/dx (rotation entries change sign).
  const int plane[2][2] = {{1, 5}, {2, 4}};
  const double sign[2] = {1.0, -1.0};
  for (int q = 0; q < 2; ++q) {
    const int idx[4] = {plane[q][0], plane[q][1], 6 + plane[q][0], 6 + plane[q][1]};
    const double sg[4] = {1.0, sign[q], 1.0, sign[q]};
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) k(idx[i], idx[j]) += sg[i] * sg[j] * kb(i, j);
    }
  }
  return k;
}

Eigen::MatrixXd AssembleGeometricStiffness(const FiniteElementSpec& fe,
                                           const Eigen::VectorXd& axial_forces) {
  const int num_nodes = static_cast<int>(fe.node_positions_B.rows());
  if (axial_forces.size() != static_cast<int>(fe.beam_elements.size())) {
    throw std::invalid_argument("AssembleGeometricStiffness: one axial force per element");
  }
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(6 * num_nodes, 6 * num_nodes);
  for (size_t e = 0; e < fe.beam_elements.size(); ++e) {
    const int a = fe.beam_elements[e][0], b = fe.beam_elements[e][1];
    const Eigen::MatrixXd kg = GlobalElementGeometricStiffness(fe, a, b, axial_forces(e));
    const int nodes[2] = {a, b};
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) {
        K.block<6, 6>(6 * nodes[i], 6 * nodes[j]) += kg.block<6, 6>(6 * i, 6 * j);
      }
    }
  }
  return K;
}

std::vector<Eigen::MatrixXd> CalcGeometricStiffnessFromBeams(const FiniteElementSpec& fe) {
  if (fe.beam_elements.empty()) {
    throw std::invalid_argument("CalcGeometricStiffnessFromBeams: the FE data has no beam elements");
  }
  const int num_nodes = static_cast<int>(fe.node_positions_B.rows());
  const int N = static_cast<int>(fe.mode_shapes.cols());
  if (fe.mode_shapes.rows() != 6 * num_nodes) {
    throw std::invalid_argument("CalcGeometricStiffnessFromBeams: mode shapes need 6 n_nodes rows");
  }
  // Unit-coefficient fields in kGeometricLoadCases order.
  const int num_cases = static_cast<int>(kGeometricLoadCases.size());
  std::vector<Eigen::Matrix3d> E(num_cases, Eigen::Matrix3d::Zero());
  std::vector<Eigen::Vector3d> a(num_cases, Eigen::Vector3d::Zero());
  E[0](0, 0) = 1.0;
  E[1](1, 1) = 1.0;
  E[2](2, 2) = 1.0;
  E[3](0, 1) = E[3](1, 0) = 1.0;
  E[4](0, 2) = E[4](2, 0) = 1.0;
  E[5](1, 2) = E[5](2, 1) = 1.0;
  a[6] = Eigen::Vector3d::UnitX();
  a[7] = Eigen::Vector3d::UnitY();
  a[8] = Eigen::Vector3d::UnitZ();
  // Angular acceleration: f = -w_dot x rho = -skew(w_dot) rho, antisymmetric E.
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(i);
    E[9 + i] << 0.0, -e.z(), e.y(),  //
        e.z(), 0.0, -e.x(),          //
        -e.y(), e.x(), 0.0;
  }

  // Unit-force element matrices are reused: K_c = sum_e P_c,e Phi_e^T kg_e(1) Phi_e.
  const int num_elements = static_cast<int>(fe.beam_elements.size());
  std::vector<Eigen::MatrixXd> unit_modal(num_elements);
  for (int e = 0; e < num_elements; ++e) {
    const int na = fe.beam_elements[e][0], nb = fe.beam_elements[e][1];
    Eigen::MatrixXd Phi_e(12, N);
    Phi_e << fe.mode_shapes.middleRows(6 * na, 6), fe.mode_shapes.middleRows(6 * nb, 6);
    unit_modal[e] = Phi_e.transpose() * GlobalElementGeometricStiffness(fe, na, nb, 1.0) * Phi_e;
  }
  std::vector<Eigen::MatrixXd> cases(num_cases, Eigen::MatrixXd::Zero(N, N));
  for (int c = 0; c < num_cases; ++c) {
    const Eigen::VectorXd P = CalcBeamAxialForces(fe, E[c], a[c]);
    for (int e = 0; e < num_elements; ++e) {
      if (P(e) != 0.0) cases[c] += P(e) * unit_modal[e];
    }
    cases[c] = 0.5 * (cases[c] + cases[c].transpose()).eval();
  }
  return cases;
}

}  // namespace flexdyn::dynamics
