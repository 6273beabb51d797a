#include "core/dynamics/eclipse.h"

#include <algorithm>
#include <cmath>

#include "core/dynamics/reference_orbit.h"

namespace flexdyn::dynamics {

double CalcSunlitFraction(const Environment& env, const Eigen::Vector3d& r_N) {
  if (env.shadow == Environment::Shadow::kNone || !env.central_body) return 1.0;
  const Eigen::Vector3d& s = env.sun_N;
  if (env.shadow == Environment::Shadow::kCylindrical) {
    const double along = r_N.dot(s);
    return (along < 0.0 && (r_N - along * s).norm() < env.body_radius) ? 0.0 : 1.0;
  }
  const Eigen::Vector3d to_sun = env.sun_distance * s - r_N;
  const double r = r_N.norm(), d = to_sun.norm();
  const double a = std::asin(std::min(1.0, env.sun_radius / d));
  const double b = std::asin(std::min(1.0, env.body_radius / r));
  const double c = std::acos(std::clamp(-r_N.dot(to_sun) / (r * d), -1.0, 1.0));
  if (c >= a + b) return 1.0;
  if (c <= b - a) return 0.0;
  if (c <= a - b) return 1.0 - (b * b) / (a * a);
  const double x = (c * c + a * a - b * b) / (2.0 * c);
  const double y = std::sqrt(std::max(0.0, a * a - x * x));
  const double A = a * a * std::acos(std::clamp(x / a, -1.0, 1.0)) +
                   b * b * std::acos(std::clamp((c - x) / b, -1.0, 1.0)) - c * y;
  return std::clamp(1.0 - A / (M_PI * a * a), 0.0, 1.0);
}

double CalcSunlitFractionAt(const Environment& env, double t, const Eigen::Vector3d& p_N) {
  if (env.shadow == Environment::Shadow::kNone || !env.central_body) return 1.0;
  return CalcSunlitFraction(env, CalcReferenceOrbit(env, t).r_N + p_N);
}

}  // namespace flexdyn::dynamics
