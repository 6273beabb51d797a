#pragma once
// Eclipses of the sun by the central body, for solar radiation pressure and the thermal model
// (beyond the report, whose SRP is not in vol. 1). Montenbruck & Gill, "Satellite Orbits" (2000),
// section 3.4.2: seen from the spacecraft, the sun is a disc of apparent radius
// a = asin(R_sun / |r_sun - r|), the central body one of radius b = asin(R_body / |r|), their
// centres c apart. The visible fraction of the sun's disc is
//   1                          c >= a + b          (sunlight)
//   0                          c <= b - a          (umbra)
//   1 - b^2 / a^2              c <= a - b          (annular: body disc inside the sun's)
//   1 - A / (pi a^2)           otherwise           (penumbra),
//   A = a^2 acos(x/a) + b^2 acos((c - x)/b) - c y, x = (c^2 + a^2 - b^2)/(2c), y = sqrt(a^2 - x^2)
// (the overlap of two flat discs). The cylindrical model is 0 behind the body within its radius
// of the sun line and 1 elsewhere (discontinuous, kept for comparison with simpler tools).

#include <Eigen/Core>

#include "core/model/model.h"

namespace flexdyn::dynamics {

/// Visible fraction of the solar disc in [0, 1] at r_N (from the central body's centre, in N).
/// 1 when env has no shadow model.
double CalcSunlitFraction(const Environment& env, const Eigen::Vector3d& r_N);

/// Sunlit fraction at a point p_N of N (from N's origin) at time t: the reference orbit's
/// position is added when there is a central body.
double CalcSunlitFractionAt(const Environment& env, double t, const Eigen::Vector3d& p_N);

}  // namespace flexdyn::dynamics
