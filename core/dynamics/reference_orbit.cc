#include "core/dynamics/reference_orbit.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "core/kinematics/rotation.h"

namespace flexdyn::dynamics {

double SolveKeplerEquation(double mean_anomaly, double eccentricity) {
  const double M = std::remainder(mean_anomaly, 2.0 * M_PI);
  const double e = eccentricity;
  double E = M + 0.85 * e * (std::sin(M) >= 0.0 ? 1.0 : -1.0);  // Danby (1987)
  for (int k = 0; k < 50; ++k) {
    const double f = E - e * std::sin(E) - M;
    const double dE = f / (1.0 - e * std::cos(E));
    E -= dE;
    if (std::abs(dE) <= 4.0 * std::numeric_limits<double>::epsilon() * (1.0 + std::abs(E))) break;
  }
  return E;
}

double MeanAnomalyFromTrue(double true_anomaly, double eccentricity) {
  const double e = eccentricity;
  const double E = 2.0 * std::atan2(std::sqrt(1.0 - e) * std::sin(0.5 * true_anomaly),
                                    std::sqrt(1.0 + e) * std::cos(0.5 * true_anomaly));
  return E - e * std::sin(E);
}

OrbitState CalcReferenceOrbit(const Environment& env, double t) {
  using kinematics::ElementaryRotation;
  const double a = env.semi_major_axis, e = env.eccentricity;
  const double E = SolveKeplerEquation(env.mean_anomaly0 + env.mean_motion * t, e);
  const double cos_E = std::cos(E), sin_E = std::sin(E);
  const double root = std::sqrt((1.0 - e) * (1.0 + e));
  const Eigen::Matrix3d R_NO = ElementaryRotation<double>(2, env.raan) *
                               ElementaryRotation<double>(0, env.inclination) *
                               ElementaryRotation<double>(2, env.arg_periapsis);
  OrbitState o;
  const Eigen::Vector3d r_O(a * (cos_E - e), a * root * sin_E, 0.0);
  const double r = r_O.norm();
  o.r_N = R_NO * r_O;
  o.v_N = (std::sqrt(env.mu * a) / r) * (R_NO * Eigen::Vector3d(-sin_E, root * cos_E, 0.0));
  o.true_anomaly = std::atan2(r_O.y(), r_O.x());
  const Eigen::Vector3d z = -o.r_N / r;
  const Eigen::Vector3d y = -o.r_N.cross(o.v_N).normalized();
  o.R_NL.col(0) = y.cross(z);
  o.R_NL.col(1) = y;
  o.R_NL.col(2) = z;
  o.w_NL_N = o.r_N.cross(o.v_N) / (r * r);
  return o;
}

}  // namespace flexdyn::dynamics
