// A gravity-gradient satellite on an elliptic reference orbit (samples/elliptic_orbit_pitch.yaml),
// run through the CLI.
//
// References:
//  1. The first-order (in e) forced pitch theta = -A sin(n t), A = 2 e / (3 K - 1) (Hughes,
//     Spacecraft Attitude Dynamics, 1986, ch. 9; derivation in the sample's header). The neglected
//     terms are O(e A) and O(A^3): a few per cent of A at e = 0.01, A = 0.04.
//  2. The same ellipse obtained a different way: the origin of N on a circular orbit of radius a,
//     and the body's translation in N (hinge 1's x, y, z) starting at the periapsis offset
//     -a e with the periapsis speed difference. Its position is then integrated by CVODE under the
//     exact tidal field instead of coming from Kepler's equation, and its attitude feels the
//     gravity gradient of the integrated position. Both runs must agree to integration accuracy.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

constexpr double kMu = 3.986004418e14, kA = 7.0e6, kE = 0.01;

TEST(KeplerianOrbit, EccentricityForcedPitchMatchesFirstOrderClosedForm) {
  const io::ResultsTable r = SimulateSample("samples/elliptic_orbit_pitch.yaml", "elliptic_orbit_pitch");
  ASSERT_GT(r.num_rows(), 2000);
  const double n = std::sqrt(kMu / (kA * kA * kA));
  const double K = (1000.0 - 400.0) / 1200.0, A = 2.0 * kE / (3.0 * K - 1.0);
  const std::vector<double>& t = r.column("t");
  const std::vector<double>& pitch = r.column("sensor.attitude.lvlh_theta2");
  double worst = 0.0, peak = 0.0, off_plane = 0.0;
  for (int i = 0; i < r.num_rows(); ++i) {
    worst = std::max(worst, std::abs(pitch[i] + A * std::sin(n * t[i])));
    peak = std::max(peak, std::abs(pitch[i]));
    off_plane = std::max({off_plane, std::abs(r.column("sensor.attitude.lvlh_theta1")[i]),
                          std::abs(r.column("sensor.attitude.lvlh_theta3")[i])});
  }
  std::printf("elliptic orbit: forced pitch peak %.5f rad (first order %.5f), largest difference "
              "from -A sin(n t) %.2e rad = %.1f %% of A, roll/yaw %.1e rad\n",
              peak, A, worst, 100.0 * worst / A, off_plane);
  EXPECT_LT(worst, 0.06 * A);
  EXPECT_LT(off_plane, 1e-9);
  // The rate relative to LVLH is the pitch rate (a single rotation about y_L): central
  // differences of lvlh_theta2 (O(h^2) = (n h)^2 A / 6 ~ 2e-9 rad/s at h = 5 s).
  const std::vector<double>& pitch_rate = r.column("sensor.attitude.lvlh_w_y");
  double worst_rate = 0.0;
  for (int i = 1; i + 1 < r.num_rows(); ++i)
    worst_rate = std::max(worst_rate, std::abs(pitch_rate[i] - (pitch[i + 1] - pitch[i - 1]) /
                                                                   (t[i + 1] - t[i - 1])));
  std::printf("elliptic orbit: LVLH pitch rate vs d(pitch)/dt %.2e rad/s (peak rate %.2e)\n",
              worst_rate, A * n);
  EXPECT_LT(worst_rate, 1e-3 * A * n);
  // The reference orbit's radius at periapsis and apoapsis, from the orbit.r columns.
  double r_min = 1e30, r_max = 0.0;
  for (int i = 0; i < r.num_rows(); ++i) {
    const double radius = std::hypot(r.column("orbit.r_x")[i], r.column("orbit.r_y")[i],
                                     r.column("orbit.r_z")[i]);
    r_min = std::min(r_min, radius);
    r_max = std::max(r_max, radius);
  }
  EXPECT_NEAR(r_min, kA * (1.0 - kE), 1e-6 * kA);
  EXPECT_NEAR(r_max, kA * (1.0 + kE), 1e-5 * kA);  // apoapsis between two output points
}

TEST(KeplerianOrbit, PrescribedEllipseEqualsEllipseIntegratedThroughHingeOne) {
  const io::ResultsTable kepler =
      SimulateSample("samples/elliptic_orbit_pitch.yaml", "elliptic_orbit_pitch_ref");
  const double v_difference = std::sqrt(kMu / kA * (1.0 + kE) / (1.0 - kE)) - std::sqrt(kMu / kA);
  char coords[256];
  std::snprintf(coords, sizeof coords,
                "      theta2: {initial: -1.5707963267948966, rate: -0.00114296084236235}\n"
                "      x: {initial: %.17g}\n      z: {rate: %.17g}\n",
                -kA * kE, v_difference);
  const std::string text = std::string(R"(flexdyn_model: 1
name: elliptic_orbit_integrated
simulation: {t_end: 11657 s, output_step: 5 s, rtol: 1e-12, atol: 1e-10, method: adams}
bodies:
  - name: bus
    mass: 500 kg
    center_of_mass: [0, 0, 0]
    inertia: {xx: 1000, yy: 1200, zz: 400}
hinges:
  - name: orbit
    p: {body: inertial}
    q: {body: bus}
    type: free
    coordinates:
)") + coords + R"(sensors:
  - {name: attitude, body: bus, position: [0, 0, 0]}
environment:
  central_body:
    mu: 3.986004418e14
    orbit: {type: circular, radius: 7000 km, inclination: 90 deg, raan: 0, arg_latitude: 0}
)";
  const io::ResultsTable integrated = SimulateText("elliptic_orbit_integrated", text);
  ASSERT_EQ(integrated.num_rows(), kepler.num_rows());
  double position = 0.0, attitude = 0.0;
  for (int i = 0; i < kepler.num_rows(); ++i) {
    const double dx = integrated.column("orbit.r_x")[i] + integrated.column("sensor.attitude.pos_x")[i] -
                      kepler.column("orbit.r_x")[i];
    const double dy = integrated.column("orbit.r_y")[i] + integrated.column("sensor.attitude.pos_y")[i] -
                      kepler.column("orbit.r_y")[i];
    const double dz = integrated.column("orbit.r_z")[i] + integrated.column("sensor.attitude.pos_z")[i] -
                      kepler.column("orbit.r_z")[i];
    position = std::max(position, std::sqrt(dx * dx + dy * dy + dz * dz));
    // Inertial attitudes (N is parallel in both runs): angle of q_a^-1 q_b.
    double dot = 0.0;
    for (const char* c : {"q_w", "q_x", "q_y", "q_z"})
      dot += integrated.column(std::string("sensor.attitude.") + c)[i] *
             kepler.column(std::string("sensor.attitude.") + c)[i];
    attitude = std::max(attitude, 2.0 * std::acos(std::min(1.0, std::abs(dot))));
  }
  std::printf("elliptic orbit: prescribed vs integrated ellipse over two orbits: position %.2e m "
              "(of %.0f m), attitude %.2e rad\n", position, kA, attitude);
  EXPECT_LT(position, 1e-2);
  EXPECT_LT(attitude, 1e-6);
}

}  // namespace
}  // namespace flexdyn::test
