// Eclipse entry and exit of a circular equatorial orbit with the sun in the orbit plane, read from
// the `orbit.sunlit` column of the CLI's results (conical and cylindrical shadow models).
//
// Reference (geometry by hand): at argument of latitude u the directions to the Earth's centre and
// to the (distant) sun are c = pi - u apart; the Earth's disc has apparent radius b = asin(R / r),
// the sun's a = asin(R_sun / d_sun). The penumbra begins at c = a + b, the umbra at c = b - a, and
// the cylindrical shadow edge is c = b. With u = n t from sunward at t = 0:
//   t_penumbra = (pi - a - b) / n,  t_umbra = (pi - b + a) / n,  t_cylinder = (pi - b) / n.
// (The sun's 1.5e11 m distance shifts a by 5e-5 relative and the apex of the cone by ~1e-3 s.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

// First time where x crosses `level` going down, linearly interpolated; -1 if never.
double FirstDownCrossing(const std::vector<double>& t, const std::vector<double>& x, double level) {
  for (size_t i = 1; i < x.size(); ++i)
    if (x[i - 1] > level && x[i] <= level)
      return t[i - 1] + (t[i] - t[i - 1]) * (x[i - 1] - level) / (x[i - 1] - x[i]);
  return -1.0;
}

std::string EclipseModel(const std::string& shadow) {
  return R"(flexdyn_model: 1
name: eclipse_)" + shadow + R"(
simulation: {t_end: 3200 s, output_step: 0.25 s, rtol: 1e-10, atol: 1e-12, method: adams}
bodies:
  - {name: probe, mass: 100 kg, center_of_mass: [0, 0, 0], inertia: {xx: 10, yy: 10, zz: 10}}
hinges:
  - {name: orbit, p: {body: inertial}, q: {body: probe}, type: free}
sensors:
  - {name: face, body: probe, position: [0, 0, 0]}
surfaces:
  - {name: plate, sensor: face, normal: l, area: 1 m^2}
environment:
  central_body:
    radius: 6378137 m
    orbit: {type: circular, radius: 7000 km, inclination: 0, raan: 0, arg_latitude: 0}
  solar_pressure: {sun_direction: [1, 0, 0], shadow: )" + shadow + R"(}
)";
}

TEST(Eclipse, EntryTimesMatchTheShadowGeometry) {
  const double mu = 3.986004418e14, r = 7.0e6, R = 6378137.0;
  const double n = std::sqrt(mu / (r * r * r));
  const double a = std::asin(6.957e8 / 1.495978707e11), b = std::asin(R / r);
  const double t_penumbra = (M_PI - a - b) / n, t_umbra = (M_PI - b + a) / n,
               t_cylinder = (M_PI - b) / n;

  const io::ResultsTable conical = SimulateText("eclipse_conical", EclipseModel("conical"));
  const io::ResultsTable cylinder = SimulateText("eclipse_cylindrical", EclipseModel("cylindrical"));
  ASSERT_GT(conical.num_rows(), 1000);
  ASSERT_GT(cylinder.num_rows(), 1000);
  const std::vector<double>& t = conical.column("t");
  const std::vector<double>& sunlit = conical.column("orbit.sunlit");
  const double entry_penumbra = FirstDownCrossing(t, sunlit, 1.0 - 1e-12);
  const double entry_half = FirstDownCrossing(t, sunlit, 0.5);
  const double entry_umbra = FirstDownCrossing(t, sunlit, 1e-12);
  const double entry_cylinder =
      FirstDownCrossing(cylinder.column("t"), cylinder.column("orbit.sunlit"), 0.5);
  std::printf("eclipse: penumbra at %.2f s (geometry %.2f), half sun %.2f s, umbra %.2f s "
              "(geometry %.2f), cylinder %.2f s (geometry %.2f)\n",
              entry_penumbra, t_penumbra, entry_half, entry_umbra, t_umbra, entry_cylinder,
              t_cylinder);
  // Tolerance: the crossing lies inside the output step (0.25 s) where it is detected, plus the
  // parallax of the sun at 1 AU (R / d_sun / n = 0.04 s).
  EXPECT_NEAR(entry_penumbra, t_penumbra, 0.3);
  EXPECT_NEAR(entry_umbra, t_umbra, 0.3);
  EXPECT_NEAR(entry_cylinder, t_cylinder, 0.3);
  // Half the sun is hidden close to the cylindrical edge (the Earth's limb is nearly straight
  // across the small solar disc).
  EXPECT_NEAR(entry_half, t_cylinder, 0.5);
  // In the umbra the plate feels no sunlight at all: sunlit is exactly 0 there.
  double brightest_in_umbra = 0.0;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] > t_umbra + 1.0 && t[i] < t_umbra + 100.0)
      brightest_in_umbra = std::max(brightest_in_umbra, sunlit[i]);
  EXPECT_EQ(brightest_in_umbra, 0.0);
}

}  // namespace
}  // namespace flexdyn::test
