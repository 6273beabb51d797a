// Tests of core/dynamics/geometric_stiffness.cc. Independent references:
//  * element matrix: the strain energy of the axial force, 1/2 P int v'^2 dx, for fields the
//    cubic element represents exactly (rigid rotation, v = x^2);
//  * axial forces: hand statics (sum of outboard nodal loads) on a uniform beam and on a
//    branched tree;
//  * frame invariance: rotating the whole FE model and the load field by the same rotation must
//    leave the modal geometric stiffness unchanged;
//  * two code paths: the per-element modal projection vs Phi^T (assembled K_geo) Phi;
//  * angular acceleration cases (wdot_*): hand statics of a beam offset from the body origin,
//    whose axial body force -(w_dot x rho)_x = w_dot_z d_y - w_dot_y d_z per unit mass is
//    uniform, so the element force is mu f_x (L - x_mid) (consistent and lumped mass alike).
#include "core/dynamics/geometric_stiffness.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "core/dynamics/beam_fe.h"

namespace flexdyn::dynamics {
namespace {

TEST(GeometricStiffnessTest, ElementMatrixMatchesAxialForceEnergy) {
  const double P = 3.7, L = 0.8;
  const Eigen::MatrixXd k = CalcBeamElementGeometricStiffness(P, L);
  EXPECT_LT((k - k.transpose()).norm(), 1e-14);
  // Rigid rotation theta in the x-y plane: v = theta x, rz = theta. Energy P theta^2 L / 2.
  const double theta = 0.3;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(12);
  q(5) = theta;
  q(6 + 1) = theta * L;
  q(6 + 5) = theta;
  EXPECT_NEAR(0.5 * q.dot(k * q), 0.5 * P * theta * theta * L, 1e-14);
  // Same in the x-z plane: w = theta x, ry = -dw/dx = -theta.
  q.setZero();
  q(4) = -theta;
  q(6 + 2) = theta * L;
  q(6 + 4) = -theta;
  EXPECT_NEAR(0.5 * q.dot(k * q), 0.5 * P * theta * theta * L, 1e-14);
  // v = x^2: v(L) = L^2, rz(L) = 2L; energy P/2 int (2x)^2 = 2 P L^3 / 3.
  q.setZero();
  q(6 + 1) = L * L;
  q(6 + 5) = 2 * L;
  EXPECT_NEAR(0.5 * q.dot(k * q), 2.0 * P * L * L * L / 3.0, 1e-13);
  // Rigid translation and axial/torsion DOFs carry no geometric stiffness here.
  q.setZero();
  q(1) = q(6 + 1) = 1.0;
  q(0) = 0.4;
  q(3) = 0.2;
  EXPECT_NEAR(q.dot(k * q), 0.0, 1e-14);
}

BeamFeModel UniformBeam(bool lumped, int elements, int modes,
                        const Eigen::Vector3d& root = Eigen::Vector3d::Zero()) {
  BeamSection s;
  s.length = 2.0;
  s.mass_per_length = 1.5;
  s.EA = 1e6;
  s.EI_y = 50;
  s.EI_z = 20;
  s.GJ = 30;
  s.polar_inertia_per_length = 0.01;
  s.num_elements = elements;
  BeamFeOptions o;
  o.num_modes = modes;
  o.lumped = lumped;
  o.root_position_B = root;
  return MakeCantileverBeam({s}, o);
}

TEST(GeometricStiffnessTest, AxialForcesOfUniformBeamByStatics) {
  const int n = 8;
  const double mu = 1.5, L = 2.0, h = L / n;
  for (bool lumped : {true, false}) {
    const FiniteElementSpec fe = UniformBeam(lumped, n, 4).fe;
    // a_x case: f = -e_x per unit mass -> compression = outboard mass.
    const Eigen::VectorXd Pa =
        CalcBeamAxialForces(fe, Eigen::Matrix3d::Zero(), Eigen::Vector3d::UnitX());
    // W_xx case: f = -x e_x -> force = -sum_outboard m_i x_i (lumped node masses mu h, tip mu h/2).
    Eigen::Matrix3d Exx = Eigen::Matrix3d::Zero();
    Exx(0, 0) = 1.0;
    const Eigen::VectorXd Pw = CalcBeamAxialForces(fe, Exx, Eigen::Vector3d::Zero());
    ASSERT_EQ(Pa.size(), n);
    for (int e = 0; e < n; ++e) {
      double m_out = 0, mx_out = 0;
      for (int i = e + 1; i <= n; ++i) {
        const double m = (i == n ? 0.5 : 1.0) * mu * h;
        m_out += m;
        mx_out += m * i * h;
      }
      EXPECT_NEAR(Pa(e), -m_out, 1e-12) << lumped << " element " << e;
      if (lumped) {
        EXPECT_NEAR(Pw(e), -mx_out, 1e-12) << "element " << e;
      } else {
        // Consistent axial mass (mu h / 6 [2 1; 1 2]) gives the exact consistent load of the
        // linear field: the outboard resultant of element e is
        // mu int_{x_e+1}^{L} x dx + mu h (2 x_{e+1} + x_e) / 6.
        const double x0 = e * h, x1 = (e + 1) * h;
        const double ref = -(mu * (L * L - x1 * x1) / 2 + mu * h * (2 * x1 + x0) / 6);
        EXPECT_NEAR(Pw(e), ref, 1e-12) << "element " << e;
      }
    }
    // A transverse field produces no axial force in a beam along x.
    EXPECT_LT(CalcBeamAxialForces(fe, Eigen::Matrix3d::Zero(), Eigen::Vector3d::UnitY()).norm(),
              1e-12);
  }
}

TEST(GeometricStiffnessTest, AxialForcesOnBranchedTree) {
  // Root 0 at the origin, trunk 0-1-2 along x, arms 1-3 (+y, stored reversed) and 1-4 (-y).
  FiniteElementSpec fe;
  fe.node_positions_B.resize(5, 3);
  fe.node_positions_B << 0, 0, 0, 1, 0, 0, 2, 0, 0, 1, 1, 0, 1, -1, 0;
  const double m[5] = {9.0, 1.0, 2.0, 3.0, 4.0};
  fe.mass_matrix = Eigen::MatrixXd::Zero(30, 30);
  for (int i = 0; i < 5; ++i) {
    for (int a = 0; a < 3; ++a) fe.mass_matrix(6 * i + a, 6 * i + a) = m[i];
  }
  fe.beam_elements = {{0, 1}, {1, 2}, {3, 1}, {1, 4}};
  fe.root_node = 0;
  const Eigen::Matrix3d Z = Eigen::Matrix3d::Zero();
  const Eigen::VectorXd Py = CalcBeamAxialForces(fe, Z, Eigen::Vector3d::UnitY());
  EXPECT_NEAR(Py(0), 0.0, 1e-14);
  EXPECT_NEAR(Py(1), 0.0, 1e-14);
  EXPECT_NEAR(Py(2), -m[3], 1e-14);  // arm along +y pulled toward -y: compression
  EXPECT_NEAR(Py(3), +m[4], 1e-14);  // arm along -y pulled toward -y: tension
  const Eigen::VectorXd Px = CalcBeamAxialForces(fe, Z, Eigen::Vector3d::UnitX());
  EXPECT_NEAR(Px(0), -(m[1] + m[2] + m[3] + m[4]), 1e-14);
  EXPECT_NEAR(Px(1), -m[2], 1e-14);
  EXPECT_NEAR(Px(2), 0.0, 1e-14);
  // Spin about z (W = diag(-1, -1, 0), field +x, +y): arms and trunk in tension.
  Eigen::Matrix3d W = Eigen::Matrix3d::Zero();
  W(0, 0) = W(1, 1) = -1.0;
  const Eigen::VectorXd Ps = CalcBeamAxialForces(fe, W, Eigen::Vector3d::Zero());
  EXPECT_NEAR(Ps(2), m[3] * 1.0, 1e-14);
  EXPECT_NEAR(Ps(3), m[4] * 1.0, 1e-14);
  EXPECT_NEAR(Ps(1), m[2] * 2.0, 1e-14);
  EXPECT_NEAR(Ps(0), m[1] * 1 + m[2] * 2 + m[3] * 1 + m[4] * 1, 1e-14);

  FiniteElementSpec loop = fe;
  loop.beam_elements.push_back({2, 3});
  EXPECT_THROW(CalcBeamAxialForces(loop, Z, Eigen::Vector3d::UnitX()), std::invalid_argument);
  FiniteElementSpec cut = fe;
  cut.beam_elements = {{0, 1}, {3, 4}};
  EXPECT_THROW(CalcBeamAxialForces(cut, Z, Eigen::Vector3d::UnitX()), std::invalid_argument);
}

TEST(GeometricStiffnessTest, ModalProjectionMatchesAssembledMatrix) {
  const FiniteElementSpec fe = UniformBeam(false, 6, 5).fe;
  const std::vector<Eigen::MatrixXd> cases = CalcGeometricStiffnessFromBeams(fe);
  ASSERT_EQ(cases.size(), 12u);
  Eigen::Matrix3d E = Eigen::Matrix3d::Zero();
  E(0, 0) = 1.0;
  const Eigen::MatrixXd K =
      AssembleGeometricStiffness(fe, CalcBeamAxialForces(fe, E, Eigen::Vector3d::Zero()));
  const Eigen::MatrixXd ref = fe.mode_shapes.transpose() * K * fe.mode_shapes;
  EXPECT_LT((cases[0] - ref).norm(), 1e-12 * ref.norm());
  EXPECT_GT(ref.norm(), 1e-3);
  const Eigen::MatrixXd Ka =
      AssembleGeometricStiffness(fe, CalcBeamAxialForces(fe, Eigen::Matrix3d::Zero(),
                                                          Eigen::Vector3d::UnitX()));
  const Eigen::MatrixXd ref_a = fe.mode_shapes.transpose() * Ka * fe.mode_shapes;
  EXPECT_LT((cases[6] - ref_a).norm(), 1e-12 * ref_a.norm());
}

// The same FE body described in a frame turned by R: node positions, mass matrix and mode
// shapes (translation and rotation triples of every node) rotated.
FiniteElementSpec Rotated(const FiniteElementSpec& fe, const Eigen::Matrix3d& R) {
  FiniteElementSpec rot = fe;
  const int n_nodes = static_cast<int>(fe.node_positions_B.rows());
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(6 * n_nodes, 6 * n_nodes);
  for (int i = 0; i < 2 * n_nodes; ++i) T.block<3, 3>(3 * i, 3 * i) = R;
  rot.node_positions_B = fe.node_positions_B * R.transpose();
  rot.mass_matrix = T * fe.mass_matrix * T.transpose();
  rot.mode_shapes = T * fe.mode_shapes;
  return rot;
}

TEST(GeometricStiffnessTest, FrameInvariance) {
  const FiniteElementSpec fe = UniformBeam(false, 5, 6).fe;
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
  const FiniteElementSpec rot = Rotated(fe, R);
  const std::vector<Eigen::MatrixXd> c0 = CalcGeometricStiffnessFromBeams(fe);
  const std::vector<Eigen::MatrixXd> c1 = CalcGeometricStiffnessFromBeams(rot);
  // A load W in the original frame is R W R^T in the rotated one; compare for a general
  // symmetric W and acceleration a.
  Eigen::Matrix3d W;
  W << -2.0, 0.3, 0.1, 0.3, -1.5, -0.2, 0.1, -0.2, -0.7;
  const Eigen::Vector3d a(0.4, -1.1, 0.6);
  auto combine = [](const std::vector<Eigen::MatrixXd>& c, const Eigen::Matrix3d& W,
                    const Eigen::Vector3d& a, const Eigen::Vector3d& w_dot) {
    return Eigen::MatrixXd(W(0, 0) * c[0] + W(1, 1) * c[1] + W(2, 2) * c[2] + W(0, 1) * c[3] +
                           W(0, 2) * c[4] + W(1, 2) * c[5] + a(0) * c[6] + a(1) * c[7] +
                           a(2) * c[8] + w_dot(0) * c[9] + w_dot(1) * c[10] +
                           w_dot(2) * c[11]);
  };
  const Eigen::MatrixXd K0 = combine(c0, W, a, Eigen::Vector3d::Zero());
  const Eigen::MatrixXd K1 = combine(c1, R * W * R.transpose(), R * a, Eigen::Vector3d::Zero());
  EXPECT_LT((K0 - K1).norm(), 1e-10 * K0.norm());
  EXPECT_GT(K0.norm(), 1e-2);
  // w_dot transforms as R w_dot (the beam above passes through the origin, where these cases
  // vanish; the offset beam's are compared below).
  const Eigen::Vector3d w_dot(0.3, -0.8, 0.5);
  const Eigen::MatrixXd J0 = combine(c0, W, a, w_dot);
  const Eigen::MatrixXd J1 = combine(c1, R * W * R.transpose(), R * a, R * w_dot);
  EXPECT_LT((J0 - J1).norm(), 1e-10 * J0.norm());
}

TEST(GeometricStiffnessTest, AngularAccelerationAxialForcesByStatics) {
  const int n = 8;
  const double mu = 1.5, L = 2.0, h = L / n;
  const Eigen::Vector3d root(0.3, 0.7, -0.4);  // beam from root to root + L e_x
  const Eigen::Vector3d w_dot(0.9, -1.3, 2.1);  // rad/s^2
  const Eigen::Matrix3d E = (Eigen::Matrix3d() << 0, -w_dot.z(), w_dot.y(),  //
                             w_dot.z(), 0, -w_dot.x(),                        //
                             -w_dot.y(), w_dot.x(), 0).finished();            // skew(w_dot)
  // f = -w_dot x rho; its x component at rho = (x, d_y, d_z) is w_dot_z d_y - w_dot_y d_z.
  const double f_x = w_dot.z() * root.y() - w_dot.y() * root.z();
  for (bool lumped : {true, false}) {
    const FiniteElementSpec fe = UniformBeam(lumped, 8, 4, root).fe;
    const Eigen::VectorXd P = CalcBeamAxialForces(fe, E, Eigen::Vector3d::Zero());
    ASSERT_EQ(P.size(), n);
    for (int e = 0; e < n; ++e) {
      // Outboard mass of element e: mu (L - x_{e+1}) + half of the next element's node share;
      // both mass matrices give mu (L - x_mid) for a uniform field.
      const double ref = mu * f_x * (L - (e + 0.5) * h);
      EXPECT_NEAR(P(e), ref, 1e-12 * std::abs(mu * f_x * L)) << lumped << " element " << e;
    }
    EXPECT_GT(P(0), 1.0);  // tension: the field pulls toward the tip
  }
}

TEST(GeometricStiffnessTest, AngularAccelerationCasesOfOffsetBeam) {
  // For a straight beam along x through (x, d_y, d_z) only the axial field counts, and that of
  // wdot_z is d_y (f_x = +d_y), of wdot_y -d_z, of wdot_x 0, against -1 for a_x:
  //   K_wdot_x = 0, K_wdot_y = d_z K_a_x, K_wdot_z = -d_y K_a_x.
  const Eigen::Vector3d root(0.3, 0.7, -0.4);
  const std::vector<Eigen::MatrixXd> cases =
      CalcGeometricStiffnessFromBeams(UniformBeam(false, 8, 4, root).fe);
  ASSERT_EQ(cases.size(), kGeometricLoadCases.size());
  ASSERT_EQ(std::string(kGeometricLoadCases[9]), "wdot_x");
  const Eigen::MatrixXd& Ka = cases[6];
  EXPECT_GT(Ka.norm(), 1e-2);
  EXPECT_LT(cases[9].norm(), 1e-12 * Ka.norm());
  EXPECT_LT((cases[10] - root.z() * Ka).norm(), 1e-12 * Ka.norm());
  EXPECT_LT((cases[11] + root.y() * Ka).norm(), 1e-12 * Ka.norm());
  for (int c = 9; c < 12; ++c) EXPECT_LT((cases[c] - cases[c].transpose()).norm(), 1e-14);
  // Frame invariance of the offset beam under w_dot (axial vector: R w_dot).
  const FiniteElementSpec fe = UniformBeam(false, 8, 4, root).fe;
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(-1.1, Eigen::Vector3d(0.2, -1, 0.7).normalized()).toRotationMatrix();
  const FiniteElementSpec rot = Rotated(fe, R);
  const std::vector<Eigen::MatrixXd> rc = CalcGeometricStiffnessFromBeams(rot);
  const Eigen::Vector3d w_dot(0.3, -0.8, 0.5), w_dot_rot = R * w_dot;
  Eigen::MatrixXd J0 = Eigen::MatrixXd::Zero(4, 4), J1 = J0;
  for (int i = 0; i < 3; ++i) {
    J0 += w_dot(i) * cases[9 + i];
    J1 += w_dot_rot(i) * rc[9 + i];
  }
  EXPECT_GT(J0.norm(), 1e-2);
  EXPECT_LT((J0 - J1).norm(), 1e-10 * J0.norm());
}

}  // namespace
}  // namespace flexdyn::dynamics
