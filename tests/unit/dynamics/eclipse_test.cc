// Tests of core/dynamics/eclipse.cc. References: the geometry of the umbra and of the cylindrical
// shadow by hand, and the visible fraction of the sun's disc counted on a fine grid of the disc
// (an independent quadrature of the disc overlap, not the closed-form lens area).
#include "core/dynamics/eclipse.h"

#include <gtest/gtest.h>

#include <cmath>

namespace flexdyn {
namespace {

using Eigen::Vector3d;

Environment EarthShadow(Environment::Shadow shadow) {
  Environment env;
  env.central_body = true;
  env.mu = 3.986004418e14;
  env.body_radius = 6378137.0;
  env.solar_pressure = true;
  env.sun_N = Vector3d::UnitX();
  env.shadow = shadow;
  return env;
}

// Fraction of a disc of angular radius a (centre at the origin of the sky plane) not covered by a
// disc of radius b centred at (c, 0): n x n grid over the sun's disc.
double GridSunlitFraction(double a, double b, double c, int n) {
  long inside = 0, visible = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = a * (2.0 * (i + 0.5) / n - 1.0), y = a * (2.0 * (j + 0.5) / n - 1.0);
      if (x * x + y * y > a * a) continue;
      ++inside;
      if ((x - c) * (x - c) + y * y > b * b) ++visible;
    }
  }
  return static_cast<double>(visible) / inside;
}

TEST(Eclipse, SunlightUmbraAndCylinder) {
  const Environment conical = EarthShadow(Environment::Shadow::kConical);
  const Environment cylinder = EarthShadow(Environment::Shadow::kCylindrical);
  const double r = 7.0e6;
  for (const Environment* env : {&conical, &cylinder}) {
    EXPECT_EQ(dynamics::CalcSunlitFraction(*env, Vector3d(r, 0, 0)), 1.0);    // sunward
    EXPECT_EQ(dynamics::CalcSunlitFraction(*env, Vector3d(0, r, 0)), 1.0);    // terminator
    EXPECT_EQ(dynamics::CalcSunlitFraction(*env, Vector3d(-r, 0, 0)), 0.0);   // midnight
  }
  // Cylinder: dark just inside the Earth's radius from the sun line, lit just outside.
  EXPECT_EQ(dynamics::CalcSunlitFraction(cylinder, Vector3d(-r, 6378136.0, 0)), 0.0);
  EXPECT_EQ(dynamics::CalcSunlitFraction(cylinder, Vector3d(-r, 6378138.0, 0)), 1.0);
  // No shadow model: always lit.
  EXPECT_EQ(dynamics::CalcSunlitFraction(EarthShadow(Environment::Shadow::kNone), Vector3d(-r, 0, 0)),
            1.0);
}

TEST(Eclipse, PenumbraFractionMatchesDiscQuadrature) {
  const Environment env = EarthShadow(Environment::Shadow::kConical);
  const double r = 7.0e6;
  // Walk across the penumbra on the night side: points at angle phi from the anti-sun line.
  int penumbra_points = 0;
  double previous = -1.0;
  for (double phi = 1.0; phi <= 1.2; phi += 0.0005) {
    const Vector3d p(-r * std::cos(phi), r * std::sin(phi), 0.0);
    const double nu = dynamics::CalcSunlitFraction(env, p);
    EXPECT_GE(nu, previous - 1e-15) << "not monotonic at phi = " << phi;  // leaving the shadow
    previous = nu;
    if (nu <= 0.0 || nu >= 1.0) continue;
    ++penumbra_points;
    const Vector3d to_sun = env.sun_distance * env.sun_N - p;
    const double a = std::asin(env.sun_radius / to_sun.norm());
    const double b = std::asin(env.body_radius / p.norm());
    const double c = std::acos(-p.dot(to_sun) / (p.norm() * to_sun.norm()));
    EXPECT_NEAR(nu, GridSunlitFraction(a, b, c, 1200), 2e-3) << "phi = " << phi;
  }
  // The penumbra is ~0.009 rad wide at 7000 km (2 x the sun's 4.65 mrad over the slant): >= 10 points.
  EXPECT_GE(penumbra_points, 10);
}

TEST(Eclipse, AnnularEclipseByASmallBody) {
  Environment env = EarthShadow(Environment::Shadow::kConical);
  env.body_radius = 1.0e5;  // b = 1e-3 rad from 1e8 m, smaller than the sun's a = 4.65e-3 rad
  const Vector3d p(-1.0e8, 0, 0);
  const double a = std::asin(env.sun_radius / (env.sun_distance + 1.0e8));
  const double b = std::asin(1.0e5 / 1.0e8);
  EXPECT_NEAR(dynamics::CalcSunlitFraction(env, p), 1.0 - b * b / (a * a), 1e-14);
  EXPECT_NEAR(dynamics::CalcSunlitFraction(env, p), GridSunlitFraction(a, b, 0.0, 1500), 2e-3);
}

}  // namespace
}  // namespace flexdyn
