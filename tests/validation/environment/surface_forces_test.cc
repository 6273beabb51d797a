// Solar radiation pressure and drag on flat plates (core/dynamics/surface_forces.h) through the
// real CLI, against closed forms of the translational motion they cause.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

// A free rigid body (100 kg) with a plate at its mass centre (no torque, so the attitude and the
// plate's normal stay put): the force is constant and x(t) = F t^2 / (2 m).
std::string PlateModel(const std::string& name, const std::string& environment,
                       const std::string& motion) {
  return "flexdyn_model: 1\nname: " + name + R"(
simulation: {t_end: 20 s, output_step: 0.5 s, rtol: 1e-12, atol: 1e-14}
bodies:
  - {name: plate, mass: 100 kg, inertia: {xx: 10, yy: 12, zz: 8}}
hinges:
  - name: float
    p: {body: inertial}
    q: {body: plate}
    type: free
    coordinates: )" + motion + R"(
sensors:
  - {name: cp, body: plate, position: [0, 0, 0], misalignment: {sequence: "123", angles: [0, 90 deg, 0]}}
surfaces:
  - {name: panel, sensor: cp, normal: n, area: 10 m^2, specular: 0.3, diffuse: 0.2, drag_coefficient: 2.2}
environment:
)" + environment;
}

// Reference: F = -P A cos(theta) [(1 - rho_s) s + 2 (rho_s cos(theta) + rho_d / 3) n] with the
// plate normal n = +x (the sensor's n axis turned 90 deg about y) and the sun at 30 deg from it in
// the x-y plane; a pressure of 1e-3 N/m^2 (instead of 4.56e-6) keeps the motion well above the
// integration error.
TEST(SurfaceForces, SolarPressureOnObliquePlateMatchesClosedForm) {
  const double P = 1e-3, A = 10.0, rs = 0.3, rd = 0.2, m = 100.0, th = M_PI / 6.0;
  const io::ResultsTable r = SimulateText(
      "srp_plate", PlateModel("srp_plate", R"(  solar_pressure: {sun_direction: [0.8660254037844387, 0.5, 0], pressure: 1e-3 N/m^2}
)", "{}"));
  ASSERT_GT(r.num_rows(), 20);
  const Eigen::Vector3d s(std::cos(th), std::sin(th), 0.0), n(1.0, 0.0, 0.0);
  const Eigen::Vector3d F = -P * A * std::cos(th) * ((1.0 - rs) * s + 2.0 * (rs * std::cos(th) + rd / 3.0) * n);
  const auto& t = r.column("t");
  double worst = 0.0;
  for (int i = 0; i < r.num_rows(); ++i) {
    const Eigen::Vector3d x(r.column("hinge.float.x")[i], r.column("hinge.float.y")[i],
                            r.column("hinge.float.z")[i]);
    worst = std::max(worst, (x - F * t[i] * t[i] / (2.0 * m)).norm());
  }
  std::printf("SRP plate: F = (%.6e, %.6e) N, max position error %.3e m of %.3e m\n", F.x(), F.y(),
              worst, F.norm() * t.back() * t.back() / (2.0 * m));
  EXPECT_LT(worst, 1e-10);
  // Turned away from the sun, the one-sided plate feels nothing.
  const io::ResultsTable dark = SimulateText(
      "srp_plate_dark", PlateModel("srp_plate_dark", R"(  solar_pressure: {sun_direction: [-1, 0, 0], pressure: 1e-3}
)", "{}"));
  EXPECT_EQ(dark.column("hinge.float.x").back(), 0.0);
}

// Reference: drag on a plate moving along its normal at v0 = 7 m/s through gas of constant
// density: m v' = -rho C_D A v^2 / 2, so v = v0 / (1 + k v0 t), x = ln(1 + k v0 t) / k,
// k = rho C_D A / (2 m).
TEST(SurfaceForces, DragOnPlateMatchesClosedForm) {
  const double rho = 1e-2, CD = 2.2, A = 10.0, m = 100.0, v0 = 7.0;
  const io::ResultsTable r = SimulateText(
      "drag_plate", PlateModel("drag_plate", "  atmosphere: {density: 1e-2 kg/m^3}\n",
                               "{x: {rate: 7}}"));
  ASSERT_GT(r.num_rows(), 20);
  const double k = rho * CD * A / (2.0 * m);
  const auto& t = r.column("t");
  double worst_x = 0.0, worst_v = 0.0;
  for (int i = 0; i < r.num_rows(); ++i) {
    worst_x = std::max(worst_x, std::abs(r.column("hinge.float.x")[i] - std::log1p(k * v0 * t[i]) / k));
    worst_v = std::max(worst_v, std::abs(r.column("hinge.float.x_dot")[i] - v0 / (1.0 + k * v0 * t[i])));
  }
  std::printf("drag plate: v(20 s) = %.9f m/s, max errors %.3e m, %.3e m/s\n",
              r.column("hinge.float.x_dot").back(), worst_x, worst_v);
  EXPECT_LT(worst_x, 1e-9);
  EXPECT_LT(worst_v, 1e-10);
  EXPECT_LT(r.column("hinge.float.x_dot").back(), 0.9 * v0);  // the drag did something
}

}  // namespace
}  // namespace flexdyn::test
