// Commanded hinge coordinates (core/dynamics/commanded_coordinates.h) through the real CLI:
// a controller drives a hinge coordinate's motion (a CMG gimbal-rate servo).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

// A platform turning about the inertial z axis on a commanded revolute hinge; `coordinate` is the
// theta3 entry, `command` the controller's constant command.
std::string PlatformModel(const std::string& name, const std::string& coordinate,
                          const std::string& command_name, double command) {
  return R"(
flexdyn_model: 1
name: )" + name + R"(
simulation: {t_end: 1 s, output_step: 0.01 s, rtol: 1e-11, atol: 1e-13}
bodies:
  - {name: platform, mass: 10 kg, inertia: {xx: 2, yy: 3, zz: 4}}
hinges:
  - name: gimbal
    p: {body: inertial}
    q: {body: platform}
    type: revolute
    axis: 3
    coordinates:
      theta3: )" + coordinate + R"(
controllers:
  - name: servo
    blocks:
      - {name: cmd, type: constant, value: )" + std::to_string(command) + R"(}
    outputs: {)" + command_name + R"(: cmd}
)";
}

// Reference: the first-order rate servo theta_ddot = (u - theta_dot) / tau from rest with a
// constant command u has the closed form
//   theta_dot = u (1 - exp(-t/tau)),  theta = u (t - tau (1 - exp(-t/tau))),
// and the hinge must supply the torque I_zz theta_ddot = I_zz (u/tau) exp(-t/tau) (Newton's law
// about the fixed axis; the platform's mass centre is on the axis).
TEST(CommandedHinge, RateServoFollowsFirstOrderClosedForm) {
  const double u = 0.4, tau = 0.05, I_zz = 4.0;
  const io::ResultsTable r = SimulateText(
      "commanded_rate_servo",
      PlatformModel("commanded_rate_servo", "{mode: commanded, servo_time_constant: 0.05 s}",
                    "hinge.gimbal.theta3.rate", u));
  ASSERT_GT(r.num_rows(), 90);
  const auto& t = r.column("t");
  const auto& theta = r.column("hinge.gimbal.theta3");
  const auto& rate = r.column("hinge.gimbal.theta3_dot");
  const auto& torque = r.column("lambda.gimbal.theta3");
  double e_theta = 0.0, e_rate = 0.0, e_torque = 0.0;
  for (int i = 0; i < r.num_rows(); ++i) {
    const double decay = std::exp(-t[i] / tau);
    e_theta = std::max(e_theta, std::abs(theta[i] - u * (t[i] - tau * (1.0 - decay))));
    e_rate = std::max(e_rate, std::abs(rate[i] - u * (1.0 - decay)));
    e_torque = std::max(e_torque, std::abs(std::abs(torque[i]) - I_zz * u / tau * decay));
  }
  std::printf("rate servo: max |theta - closed form| %.2e rad, |theta_dot - ..| %.2e rad/s, "
              "||lambda| - I theta_ddot| %.2e N m (peak %.1f N m)\n",
              e_theta, e_rate, e_torque, I_zz * u / tau);
  EXPECT_LT(e_theta, 1e-8);
  EXPECT_LT(e_rate, 1e-8);
  EXPECT_LT(e_torque, 1e-6);
}

// Reference: the same servo with u = 2 rad/s, rate_limit 1 rad/s and acceleration_limit 5 rad/s^2.
// The command is clamped to 1; the demanded (1 - theta_dot)/tau = 20 exceeds 5, so the rate ramps
// at 5 rad/s^2 until t1 = (1 - 5 tau)/5 = 0.15 s (theta_dot = 0.75, theta = 2.5 t1^2), then
//   theta_dot = 1 - 0.25 exp(-(t - t1)/tau),  theta = theta1 + (t - t1) - 0.25 tau (1 - exp(..)).
TEST(CommandedHinge, RateAndAccelerationLimitsFollowPiecewiseClosedForm) {
  const double tau = 0.05, a_max = 5.0, t1 = 0.15;
  const io::ResultsTable r = SimulateText(
      "commanded_rate_limits",
      PlatformModel("commanded_rate_limits",
                    "{mode: commanded, servo_time_constant: 0.05 s, rate_limit: 1 rad/s, "
                    "acceleration_limit: 5 rad/s^2}",
                    "hinge.gimbal.theta3.rate", 2.0));
  ASSERT_GT(r.num_rows(), 90);
  const auto& t = r.column("t");
  const auto& theta = r.column("hinge.gimbal.theta3");
  const auto& rate = r.column("hinge.gimbal.theta3_dot");
  double e_theta = 0.0, e_rate = 0.0, peak_rate = 0.0;
  for (int i = 0; i < r.num_rows(); ++i) {
    double theta_ref, rate_ref;
    if (t[i] <= t1) {
      rate_ref = a_max * t[i];
      theta_ref = 0.5 * a_max * t[i] * t[i];
    } else {
      const double decay = std::exp(-(t[i] - t1) / tau);
      rate_ref = 1.0 - 0.25 * decay;
      theta_ref = 0.5 * a_max * t1 * t1 + (t[i] - t1) - 0.25 * tau * (1.0 - decay);
    }
    e_theta = std::max(e_theta, std::abs(theta[i] - theta_ref));
    e_rate = std::max(e_rate, std::abs(rate[i] - rate_ref));
    peak_rate = std::max(peak_rate, rate[i]);
  }
  std::printf("limited servo: max |theta - closed form| %.2e rad, |theta_dot - ..| %.2e rad/s, "
              "peak rate %.12f rad/s\n", e_theta, e_rate, peak_rate);
  EXPECT_LT(e_theta, 1e-7);
  EXPECT_LT(e_rate, 1e-7);
  EXPECT_LE(peak_rate, 1.0 + 1e-9);
}

// A single CMG on a free-floating bus: a gimbal on a revolute hinge (about the bus z axis at an
// offset point) carries a constant-speed 30 N m s rotor; the bus starts tumbling slowly.
// `gimbal` is the gimbal hinge's theta3 entry; `controllers` is appended.
std::string CmgModel(const std::string& name, const std::string& gimbal,
                     const std::string& controllers) {
  return R"(
flexdyn_model: 1
name: )" + name + R"(
simulation: {t_end: 30 s, output_step: 0.05 s, rtol: 1e-11, atol: 1e-13}
bodies:
  - {name: bus, mass: 500 kg, inertia: {xx: 300, yy: 250, zz: 200, xy: 5, xz: -3}}
  - {name: gimbal, mass: 10 kg, inertia: {xx: 0.2, yy: 0.15, zz: 0.15}}
hinges:
  - name: float
    p: {body: inertial}
    q: {body: bus}
    type: free
    coordinates: {theta1: {mode: free, rate: 0.01}, theta2: {mode: free, rate: -0.02}}
  - name: axis
    p: {body: bus, position: [0.5, 0.2, -0.4]}
    q: {body: gimbal}
    type: revolute
    axis: 3
    coordinates:
      theta3: )" + gimbal + R"(
sensors:
  - {name: st, body: bus, position: [0, 0, 0]}
  - {name: g, body: gimbal, position: [0, 0, 0]}
wheels:
  - {name: rotor, sensor: g, spin_axis: l, spin_inertia: 0.05, transverse_inertia: 0.03, constant_speed: true, initial_speed: 600 rad/s}
)" + controllers;
}

// Reference: the gimbal angle delta(t) = A sin(w t) as a prescribed sinusoid (the time-function
// path, no controller) and as a commanded coordinate with command: acceleration, driven by a
// controller's sinusoid u = -A w^2 sin(w t) from delta(0) = 0, delta_dot(0) = A w. Both impose the
// same motion, so the bus must respond identically. And (conservation) no external torque acts:
// the commanded gimbal exerts internal torques only, so H of bus + gimbal + rotor is constant.
TEST(CommandedHinge, AccelerationCommandMatchesPrescribedCmgGimbal) {
  const double A = 0.3, w = 0.5;
  const io::ResultsTable p = SimulateText(
      "cmg_gimbal_prescribed",
      CmgModel("cmg_gimbal_prescribed",
               "{mode: prescribed, prescribed: {type: sinusoid, amplitude: 0.3, frequency: 0.5}}",
               ""));
  const io::ResultsTable c = SimulateText(
      "cmg_gimbal_commanded",
      CmgModel("cmg_gimbal_commanded", "{mode: commanded, command: acceleration, rate: 0.15}",
               R"(controllers:
  - name: gimbal_drive
    blocks:
      - {name: accel, type: function, function: {type: sinusoid, amplitude: -0.075, frequency: 0.5}}
    outputs: {hinge.axis.theta3.acceleration: accel}
)"));
  // The gimbal locked at 0: how much the gimbal motion changes the bus rates.
  const io::ResultsTable l = SimulateText("cmg_gimbal_locked",
                                          CmgModel("cmg_gimbal_locked", "{mode: locked}", ""));
  ASSERT_GT(p.num_rows(), 500);
  ASSERT_EQ(p.num_rows(), c.num_rows());
  ASSERT_EQ(p.num_rows(), l.num_rows());
  double e_rate = 0.0, e_att = 0.0, e_delta = 0.0, effect = 0.0;
  for (const char* col : {"sensor.st.w_x", "sensor.st.w_y", "sensor.st.w_z"}) {
    for (int i = 0; i < p.num_rows(); ++i) {
      e_rate = std::max(e_rate, std::abs(p.column(col)[i] - c.column(col)[i]));
      effect = std::max(effect, std::abs(p.column(col)[i] - l.column(col)[i]));
    }
  }
  for (const char* col : {"hinge.float.q_x", "hinge.float.q_y", "hinge.float.q_z"})
    for (int i = 0; i < p.num_rows(); ++i)
      e_att = std::max(e_att, std::abs(p.column(col)[i] - c.column(col)[i]));
  const auto& t = c.column("t");
  const auto& delta = c.column("hinge.axis.theta3");
  for (int i = 0; i < c.num_rows(); ++i)
    e_delta = std::max(e_delta, std::abs(delta[i] - A * std::sin(w * t[i])));
  const double drift_p = MaxComponentDrift(p, "H_x", "H_y", "H_z");
  const double drift_c = MaxComponentDrift(c, "H_x", "H_y", "H_z");
  const double H0 = std::hypot(std::hypot(c.column("H_x")[0], c.column("H_y")[0]), c.column("H_z")[0]);
  std::printf("CMG gimbal commanded vs prescribed: max |w_bus diff| %.2e rad/s (gimbal effect %.3e), "
              "|q diff| %.2e, |delta - A sin wt| %.2e rad; H drift %.2e (prescribed) %.2e "
              "(commanded) of |H| %.2f N m s\n",
              e_rate, effect, e_att, e_delta, drift_p, drift_c, H0);
  EXPECT_GT(effect, 1e-3);  // the gimbal really moves the bus
  EXPECT_LT(e_rate, 1e-7);
  EXPECT_LT(e_att, 1e-7);
  EXPECT_LT(e_delta, 1e-7);
  EXPECT_LT(drift_c, 1e-8 * H0);
  EXPECT_LT(drift_p, 1e-8 * H0);
}

}  // namespace
}  // namespace flexdyn::test
