// Mass properties for inspection (core/dynamics/mass_properties.h).
#include "core/dynamics/mass_properties.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/dynamics/system_pose.h"

namespace flexdyn::dynamics {
namespace {

// s from the w-v block Skew(s) of [m] (body_inertia.h).
Eigen::Vector3d FirstMomentFromBlock(const Eigen::MatrixXd& m) {
  return Eigen::Vector3d(m(2, 4), m(0, 5), m(1, 3));
}

// Parallel-axis shift: inertia about the mass centre from the inertia about a point from which
// the mass centre lies at c (I_o = I_cm + m (|c|^2 1 - c c^T)).
Eigen::Matrix3d ShiftToMassCentre(const Eigen::Matrix3d& I_o, double mass, const Eigen::Vector3d& c) {
  return I_o - mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
}

bool NonZero(const Eigen::MatrixXd& M) { return M.size() > 0 && M.cwiseAbs().maxCoeff() > 0.0; }

}  // namespace

BodyMassProperties CalcBodyMassProperties(const Body& body) {
  const BodyInertia& in = body.inertia;
  const Eigen::MatrixXd& m0 = in.m0;
  BodyMassProperties p;
  p.name = body.name;
  p.mass = in.mass();
  p.p_BoBcm_B = FirstMomentFromBlock(m0) / p.mass;
  p.I_Bo_B = m0.topLeftCorner<3, 3>();
  p.I_Bcm_B = ShiftToMassCentre(p.I_Bo_B, p.mass, p.p_BoBcm_B);
  const int N = in.num_modes;
  p.num_modes = N;
  p.clamped_omega_rad_s.resize(N);
  p.effective_mass = Eigen::MatrixXd::Zero(N, 6);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (N == 0) {
    p.effective_mass_fraction.setConstant(nan);
    return p;
  }
  // CR-144020 eqs. II-33, II-36 (L_w, L_v) and II-34 (E) as the compiler placed them in [m0].
  const Eigen::MatrixXd L_v = m0.block(3, 6, 3, N);
  const Eigen::MatrixXd L_w = m0.block(0, 6, 3, N);
  const Eigen::MatrixXd E = m0.block(6, 6, N, N);
  if (NonZero(L_v)) p.integrals_present.push_back("a");
  if (NonZero(L_w)) p.integrals_present.push_back("d");
  p.integrals_present.push_back("e");
  bool m1 = false, m2 = false;
  for (const Eigen::MatrixXd& r : in.m1) m1 = m1 || NonZero(r);
  for (const Eigen::Matrix3d& c : in.m2) m2 = m2 || NonZero(c);
  if (m1) p.integrals_present.push_back("m1 (b)");
  if (m2) p.integrals_present.push_back("m2 (c)");
  if (NonZero(body.stiffness)) p.integrals_present.push_back("stiffness");
  if (NonZero(body.damping)) p.integrals_present.push_back("damping");
  bool kg = false;
  for (const Eigen::MatrixXd& c : body.geometric_stiffness) kg = kg || NonZero(c);
  if (kg) p.integrals_present.push_back("geometric_stiffness");
  if (body.fe_mode_shapes.size() > 0) p.integrals_present.push_back("fe_mode_shapes");

  // Clamped modes: K x = omega^2 E x, x^T E x = 1 (E symmetric positive definite).
  const Eigen::MatrixXd K = body.stiffness.size() == N * N ? body.stiffness : Eigen::MatrixXd::Zero(N, N);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ges(0.5 * (K + K.transpose()),
                                                                 0.5 * (E + E.transpose()));
  if (ges.info() != Eigen::Success) {
    throw std::invalid_argument("body '" + body.name + "': the modal mass e is not positive definite");
  }
  const Eigen::MatrixXd X = ges.eigenvectors();  // columns E-orthonormal, ascending omega^2
  for (int r = 0; r < N; ++r) {
    const double w2 = ges.eigenvalues()(r);
    p.clamped_omega_rad_s(r) = std::sqrt(std::max(w2, 0.0));
    const Eigen::Vector3d lv = L_v * X.col(r);
    const Eigen::Vector3d lw = L_w * X.col(r);
    for (int d = 0; d < 3; ++d) {
      p.effective_mass(r, d) = lv(d) * lv(d);
      p.effective_mass(r, 3 + d) = lw(d) * lw(d);
    }
  }
  p.effective_mass_sum = p.effective_mass.colwise().sum().transpose();
  for (int d = 0; d < 6; ++d) {
    const double ref = d < 3 ? p.mass : p.I_Bo_B(d - 3, d - 3);
    p.effective_mass_fraction(d) = ref != 0.0 ? p.effective_mass_sum(d) / ref : nan;
  }
  return p;
}

SystemMassProperties CalcSystemMassProperties(const std::shared_ptr<const Model>& model,
                                              const Eigen::VectorXd& y) {
  if (!model) throw std::invalid_argument("CalcSystemMassProperties: no model");
  PoseEvaluator poser(model);
  const SystemPose& pose = poser.Evaluate(0.0, y);
  const int nb = model->num_bodies();
  std::vector<double> m(static_cast<size_t>(nb));
  std::vector<Eigen::Vector3d> p_cm(static_cast<size_t>(nb));
  std::vector<Eigen::Matrix3d> I_cm_N(static_cast<size_t>(nb));
  SystemMassProperties sys;
  sys.I_Scm_N.setZero();
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::MatrixXd mb;
  for (int b = 0; b < nb; ++b) {
    const BodyInertia& in = model->body(b).inertia;
    // CR-144020 eq. II-86: [m](xi) at the body's deformation.
    in.CalcMassMatrix(pose.xi[static_cast<size_t>(b)], &mb);
    const size_t i = static_cast<size_t>(b);
    m[i] = in.mass();
    const Eigen::Vector3d c_B = FirstMomentFromBlock(mb) / m[i];
    const Eigen::Matrix3d& R_NB = pose.bodies[i].R_NF;
    p_cm[i] = pose.bodies[i].p_NF_N + R_NB * c_B;
    I_cm_N[i] = R_NB * ShiftToMassCentre(mb.topLeftCorner<3, 3>(), m[i], c_B) * R_NB.transpose();
    sys.mass += m[i];
    first += m[i] * p_cm[i];
  }
  if (!(sys.mass > 0.0)) throw std::invalid_argument("CalcSystemMassProperties: the model has no mass");
  sys.p_NoScm_N = first / sys.mass;
  for (size_t i = 0; i < m.size(); ++i) {
    const Eigen::Vector3d d = p_cm[i] - sys.p_NoScm_N;
    sys.I_Scm_N += I_cm_N[i] + m[i] * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  sys.I_Scm_N = 0.5 * (sys.I_Scm_N + sys.I_Scm_N.transpose());
  return sys;
}

}  // namespace flexdyn::dynamics
