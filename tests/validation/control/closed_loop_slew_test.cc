// Controllers in the loop (CR-144020 eq. II-4) through the real CLI, against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

// A bus turning about z only (I_z = 10 kg m^2 with the locked wheel), a wheel along z
// (J_s = 0.5 kg m^2), and a sensor measuring the bus angle relative to a marker on a body fixed
// to the ground (rel_theta3) and its rate (w_z).
constexpr const char* kSingleAxisBus = R"(
bodies:
  - {name: bus, mass: 50 kg, inertia: {xx: 12, yy: 11, zz: 10}}
  - {name: ground, mass: 1 kg, inertia: {xx: 1, yy: 1, zz: 1}}
hinges:
  - {name: pivot, p: {body: inertial}, q: {body: bus}, type: revolute, axis: 3}
  - {name: anchor, p: {body: inertial}, q: {body: ground}, type: fixed}
sensors:
  - {name: marker, body: ground, position: [0, 0, 0]}
  - {name: st, body: bus, position: [0, 0, 0], relative_to: marker}
  - {name: mount, body: bus, position: [0.3, 0, 0]}
wheels:
  - {name: rw, sensor: mount, spin_axis: n, spin_inertia: 0.5, transverse_inertia: 0.3}
)";

// Reference: a bus turning about z only (I_z = 10 kg m^2 with the locked wheel, J_s = 0.5) with a
// PD law on the wheel, T = kp (theta - theta_ref) + kd w. The bus obeys (I_z - J_s) theta'' = -T
// (momentum_wheel_test's closed form), so theta follows the second-order step response with
// wn^2 = kp/(I_z - J_s), 2 zeta wn = kd/(I_z - J_s) exactly (the equations are linear here).
// The angle is measured by a sensor relative to a marker on a body fixed to the ground.
TEST(ClosedLoopControl, WheelPdSlewMatchesSecondOrderStepResponse) {
  const double I = 10.0 - 0.5, kp = 2.0, kd = 4.0, theta_ref = 0.3;
  const io::ResultsTable r = SimulateText("pd_slew", R"(
flexdyn_model: 1
name: pd_slew
simulation: {t_end: 30 s, output_step: 0.1 s, rtol: 1e-11, atol: 1e-13}
)" + std::string(kSingleAxisBus) + R"(controllers:
  - name: attitude
    blocks:
      - {name: ref, type: constant, value: 0.3}
      - {name: err, type: sum, input: [sensor.st.rel_theta3, ref], signs: "+-"}
      - {name: law, type: sum, input: [err, sensor.st.w_z], signs: [2, 4]}
    outputs: {wheel.rw.torque: law}
)");
  ASSERT_GT(r.num_rows(), 100);
  const double wn = std::sqrt(kp / I), zeta = kd / (2.0 * I * wn);
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  const auto& t = r.column("t");
  const auto& theta = r.column("hinge.pivot.theta3");
  double worst = 0.0;
  for (int i = 0; i < r.num_rows(); ++i) {
    const double ref = theta_ref * (1.0 - std::exp(-zeta * wn * t[i]) *
                                              (std::cos(wd * t[i]) + zeta * wn / wd * std::sin(wd * t[i])));
    worst = std::max(worst, std::abs(theta[i] - ref));
  }
  std::printf("PD wheel slew: max |theta - closed form| = %.3e rad (final %.6f rad)\n", worst,
              theta.back());
  EXPECT_LT(worst, 1e-8);
}

// Reference: the same bus under a sampled PD law (discrete_pid, T = 0.1 s, zero-order hold). With
// the torque held between samples the bus is integrated exactly by hand:
//   w+ = w - u T / I,  theta+ = theta + w T - u T^2 / (2 I),  u[k] = kp e[k] + kd (e[k] - e[k-1]) / T
// (no derivative term at the first sample), e = theta - theta_ref. The simulator must stop at
// every sample hit, update the held command and restart CVODE.
TEST(ClosedLoopControl, SampledPdSlewMatchesExactZohRecurrence) {
  const double I = 10.0 - 0.5, kp = 2.0, kd = 4.0, theta_ref = 0.3, T = 0.1;
  const io::ResultsTable r = SimulateText("pd_slew_sampled", R"(
flexdyn_model: 1
name: pd_slew_sampled
simulation: {t_end: 20 s, output_step: 0.05 s, rtol: 1e-11, atol: 1e-13}
)" + std::string(kSingleAxisBus) + R"(controllers:
  - name: attitude
    blocks:
      - {name: ref, type: constant, value: 0.3}
      - {name: err, type: sum, input: [sensor.st.rel_theta3, ref], signs: "+-"}
      - {name: law, type: discrete_pid, input: err, kp: 2, kd: 4, sample_period: 0.1 s}
    outputs: {wheel.rw.torque: law}
)");
  ASSERT_GT(r.num_rows(), 100);
  const auto& t = r.column("t");
  const auto& theta = r.column("hinge.pivot.theta3");
  const auto& torque = r.column("wheel.rw.torque");
  double th = 0.0, w = 0.0, e_prev = 0.0, worst = 0.0, worst_torque = 0.0;
  int row = 0;
  for (int k = 0; k * T <= t.back() + 1e-9; ++k) {
    const double e = th - theta_ref;
    const double u = kp * e + (k == 0 ? 0.0 : kd * (e - e_prev) / T);
    e_prev = e;
    // Rows inside [kT, (k+1)T): exact motion under the held torque u.
    for (; row < r.num_rows() && t[row] < (k + 1) * T - 1e-9; ++row) {
      const double s = t[row] - k * T;
      worst = std::max(worst, std::abs(theta[row] - (th + w * s - u * s * s / (2.0 * I))));
      // A row on a sample time shows the command just updated there.
      worst_torque = std::max(worst_torque, std::abs(torque[row] - u));
    }
    th += w * T - u * T * T / (2.0 * I);
    w -= u * T / I;
  }
  std::printf("sampled PD slew: max |theta - ZOH recurrence| = %.3e rad, command %.3e N m "
              "(final theta %.6f rad)\n", worst, worst_torque, theta.back());
  EXPECT_LT(worst, 1e-8);
  EXPECT_LT(worst_torque, 1e-7);
  EXPECT_NEAR(theta.back(), theta_ref, 2e-3);
}

}  // namespace
}  // namespace flexdyn::test
