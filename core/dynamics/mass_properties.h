#pragma once
// Mass properties of a compiled model, for inspection (flexdyn-cli inspect): per body the rigid
// mass, mass centre and inertia the compiler formed from the model file (CR-144020 eqs. II-30 to
// II-37 or appendix A), the clamped ("cantilever") modes of its flexible part and their effective
// modal masses; for the whole system the mass, mass centre and inertia in N at a state.
//
// Effective modal masses. With U = [w_B, v_B, xi_dot] the undeformed body mass matrix is
//   [m0] = [ J    Skew(s)  L_w ]      L = [L_w; L_v] (6 x N) the modal momentum coefficients
//          [ .    m I      L_v ]      (m_w,xi_k = int rho0 x phi_k dm, m_v,xi_k = a_k, II-33, II-36)
//          [ .    .        E   ]      E = e (N x N) the modal mass (II-34).
// The clamped modes solve K x = omega^2 E x (body reference point held fixed), normalized to
// x_r^T E x_r = 1. Mode r's effective mass along direction d (v_x, v_y, v_z in kg; w_x, w_y, w_z
// in kg m^2 about the reference point Bo) is (L x_r)_d^2. For a complete set of modes clamped at
// Bo the sums tend to the rigid mass m and to the diagonal of J (the mass not attached to the
// clamp); a truncated set shows how much of the body its modes represent.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/model/model.h"

namespace flexdyn::dynamics {

/// Rigid and modal mass properties of one body, undeformed (xi = 0), in its frame B.
struct BodyMassProperties {
  std::string name;
  double mass = 0.0;                                     ///< kg
  Eigen::Vector3d p_BoBcm_B = Eigen::Vector3d::Zero();    ///< mass centre from Bo, m
  Eigen::Matrix3d I_Bo_B = Eigen::Matrix3d::Zero();       ///< inertia about Bo, kg m^2
  Eigen::Matrix3d I_Bcm_B = Eigen::Matrix3d::Zero();      ///< inertia about the mass centre, kg m^2
  int num_modes = 0;                                      ///< N (0: rigid)
  /// Which parts of the modal description are present (non-zero) in the compiled body, by the
  /// report's names: "a" (II-33), "d" (II-36, incl. rotary inertia), "e" (II-34), "m1 (b)",
  /// "m2 (c)" (the deformation-dependent inertia, II-88/II-89), "stiffness", "damping",
  /// "geometric_stiffness", "fe_mode_shapes".
  std::vector<std::string> integrals_present;
  /// Clamped modes (N): omega_r, rad/s, ascending (0 for a mode without stiffness).
  Eigen::VectorXd clamped_omega_rad_s;
  /// (N x 6) effective modal masses, columns v_x, v_y, v_z (kg) then w_x, w_y, w_z (kg m^2
  /// about Bo), row r = clamped mode r.
  Eigen::MatrixXd effective_mass;
  Eigen::Matrix<double, 6, 1> effective_mass_sum = Eigen::Matrix<double, 6, 1>::Zero();
  /// effective_mass_sum / (m, m, m, J_xx, J_yy, J_zz about Bo); NaN where the divisor is 0.
  Eigen::Matrix<double, 6, 1> effective_mass_fraction = Eigen::Matrix<double, 6, 1>::Zero();
};

/// Mass, mass centre and inertia of all bodies together, in N.
struct SystemMassProperties {
  double mass = 0.0;                                     ///< kg
  Eigen::Vector3d p_NoScm_N = Eigen::Vector3d::Zero();    ///< system mass centre from No, m
  Eigen::Matrix3d I_Scm_N = Eigen::Matrix3d::Identity();  ///< inertia about it, along N, kg m^2
};

/// The mass properties of `body` (a compiled body). Throws std::invalid_argument if its modal
/// mass E is not positive definite.
BodyMassProperties CalcBodyMassProperties(const Body& body);

/// The system's mass properties at state y (Model::num_states() entries): each body placed by the
/// hinge coordinates and deformed by its xi ([m](xi), II-86), summed by the parallel-axis theorem.
/// Throws std::invalid_argument on a wrong size.
SystemMassProperties CalcSystemMassProperties(const std::shared_ptr<const Model>& model,
                                              const Eigen::VectorXd& y);

}  // namespace flexdyn::dynamics
