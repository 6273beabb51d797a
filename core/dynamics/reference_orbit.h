#pragma once
// The prescribed reference orbit of the origin of N about the central body (docs/theory.md
// "Environment"): a Keplerian ellipse (circular as the case e = 0), and the LVLH triad on it.
// Beyond the report, whose gravity-gradient terms (II-113..II-127) assume a given orbit position.

#include <Eigen/Core>

#include "core/model/model.h"

namespace flexdyn::dynamics {

/// State of the reference orbit at one time.
struct OrbitState {
  Eigen::Vector3d r_N = Eigen::Vector3d::Zero();  ///< No from the central body's centre, in N, m
  Eigen::Vector3d v_N = Eigen::Vector3d::Zero();  ///< velocity of No, in N, m/s
  /// LVLH triad L in N: z to nadir (-r), y along the negative orbit normal -(r x v), x = y x z
  /// (along the velocity on a circular orbit, the local horizontal in general). Columns are the
  /// L axes in N (v_N = R_NL v_L).
  Eigen::Matrix3d R_NL = Eigen::Matrix3d::Identity();
  /// Angular velocity of L in N, along N: (r x v) / |r|^2 (the true anomaly's rate about the
  /// orbit normal), rad/s.
  Eigen::Vector3d w_NL_N = Eigen::Vector3d::Zero();
  double true_anomaly = 0.0;  ///< rad, in (-pi, pi]
};

/// Eccentric anomaly E of Kepler's equation E - e sin E = M for 0 <= e < 1 (Newton's method from
/// Danby's starter E0 = M + 0.85 e sign(sin M); converges to round-off in <= 6 steps). Hand-written:
/// a dozen lines, no Debian package offers it as a C++ library.
double SolveKeplerEquation(double mean_anomaly, double eccentricity);

/// Mean anomaly at true anomaly nu on an ellipse of eccentricity e.
double MeanAnomalyFromTrue(double true_anomaly, double eccentricity);

/// The reference orbit of env at time t (s). Requires env.central_body.
///   r = a (cos E - e) P + a sqrt(1 - e^2) sin E Q,
///   v = sqrt(mu a) / |r| (-sin E P + sqrt(1 - e^2) cos E Q),
/// with [P Q W] = R_z(raan) R_x(inclination) R_z(arg_periapsis) and E from M = M0 + n t.
OrbitState CalcReferenceOrbit(const Environment& env, double t);

}  // namespace flexdyn::dynamics
