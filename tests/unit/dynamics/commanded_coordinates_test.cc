// Tests of core/dynamics/commanded_coordinates.cc. References: the servo law evaluated by hand
// (rate servo, clamps, the rate-limit window); and the prescribed-coordinate path of the engine
// (a time function with the same value, rate and acceleration at one instant must give the same
// state derivative as a commanded coordinate whose states and command equal them), with the
// command injected through Workspace::command_inputs (the linear-analysis input path, no
// controller).
#include "core/dynamics/commanded_coordinates.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "unit/compile_text.h"
#include "core/dynamics/state_derivative.h"

namespace flexdyn::dynamics {
namespace {

CommandedSpec Law(CommandedSpec::Kind kind, double tau, double rate_limit = 0.0,
                  double accel_limit = 0.0) {
  CommandedSpec law;
  law.kind = kind;
  law.servo_time_constant = tau;
  law.rate_limit = rate_limit;
  law.acceleration_limit = accel_limit;
  return law;
}

TEST(CommandedCoordinatesTest, RateServoLawAndLimits) {
  using Kind = CommandedSpec::Kind;
  // (u - rate) / tau.
  EXPECT_DOUBLE_EQ(CalcCommandedAcceleration(Law(Kind::kRate, 0.05), 0.4, 0.1), 6.0);
  // Command clamped to the rate limit first: (1 - 0.1) / 0.05.
  EXPECT_DOUBLE_EQ(CalcCommandedAcceleration(Law(Kind::kRate, 0.05, 1.0), 3.0, 0.1), 18.0);
  EXPECT_DOUBLE_EQ(CalcCommandedAcceleration(Law(Kind::kRate, 0.05, 1.0), -3.0, 0.1), -22.0);
  // Then the acceleration limit.
  EXPECT_DOUBLE_EQ(CalcCommandedAcceleration(Law(Kind::kRate, 0.05, 1.0, 5.0), 3.0, 0.1), 5.0);
  EXPECT_DOUBLE_EQ(CalcCommandedAcceleration(Law(Kind::kRate, 0.05, 0.0, 5.0), -3.0, 0.1), -5.0);
}

TEST(CommandedCoordinatesTest, AccelerationCommandAndRateWindow) {
  using Kind = CommandedSpec::Kind;
  EXPECT_DOUBLE_EQ(CalcCommandedAcceleration(Law(Kind::kAcceleration, 0.0), 2.5, 100.0), 2.5);
  EXPECT_DOUBLE_EQ(CalcCommandedAcceleration(Law(Kind::kAcceleration, 0.0, 0.0, 2.0), 2.5, 0.0), 2.0);
  // Window [(-1 - rate) / tau, (1 - rate) / tau] = [-19, 1] at rate 0.9, tau 0.1.
  const CommandedSpec w = Law(Kind::kAcceleration, 0.1, 1.0);
  EXPECT_DOUBLE_EQ(CalcCommandedAcceleration(w, 2.5, 0.9), 1.0);
  EXPECT_DOUBLE_EQ(CalcCommandedAcceleration(w, 0.5, 0.9), 0.5);
  EXPECT_DOUBLE_EQ(CalcCommandedAcceleration(w, -30.0, 0.9), -19.0);
  // At and beyond the limit the rate is pulled back; the law is continuous in the rate (no
  // jump at the limit, which CVODE would have to locate).
  EXPECT_DOUBLE_EQ(CalcCommandedAcceleration(w, 2.5, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(CalcCommandedAcceleration(w, 2.5, 1.2), -2.0);
  double worst_jump = 0.0;
  for (double r = 0.8; r < 1.2; r += 1e-4)
    worst_jump = std::max(worst_jump, std::abs(CalcCommandedAcceleration(w, 2.5, r + 1e-9) -
                                               CalcCommandedAcceleration(w, 2.5, r)));
  EXPECT_LT(worst_jump, 1e-7);
  // In rate mode, clamping the command is the same window on the acceleration.
  const CommandedSpec rs = Law(Kind::kRate, 0.1, 1.0);
  for (double u : {-3.0, -0.5, 0.2, 0.99, 4.0})
    for (double r : {-1.5, -0.3, 0.0, 0.7, 1.3}) {
      const double demand = (u - r) / 0.1;
      EXPECT_NEAR(CalcCommandedAcceleration(rs, u, r),
                  std::clamp(demand, (-1.0 - r) / 0.1, (1.0 - r) / 0.1), 1e-12);
    }
}

// A free-floating bus with a gimbal on an offset revolute hinge; `coordinate` is its theta3.
std::string GimbalModel(const std::string& coordinate) {
  return R"(flexdyn_model: 1
name: gimbal
bodies:
  - {name: bus, mass: 100 kg, inertia: {xx: 10, yy: 12, zz: 9, xy: 0.5}}
  - {name: gimbal, mass: 5 kg, first_moment: [0.05, 0, 0.02], inertia: {xx: 0.3, yy: 0.2, zz: 0.25}}
hinges:
  - name: float
    p: {body: inertial}
    q: {body: bus}
    type: free
    coordinates: {theta1: {mode: free, initial: 0.1, rate: 0.03}, theta3: {mode: free, rate: -0.02}, y: {mode: free, rate: 0.1}}
  - name: axis
    p: {body: bus, position: [0.4, -0.2, 0.3]}
    q: {body: gimbal}
    type: revolute
    axis: 3
    coordinates:
      theta3: )" + coordinate + "\n";
}

TEST(CommandedCoordinatesTest, StateDerivativeMatchesPrescribedPath) {
  // Prescribed delta(t) = 0.2 + 0.3 sin(2 t): at t = 0.7 value, rate and acceleration.
  const double t = 0.7;
  const double value = 0.2 + 0.3 * std::sin(2.0 * t), rate = 0.6 * std::cos(2.0 * t),
               accel = -1.2 * std::sin(2.0 * t);
  Diagnostics diags;
  const auto prescribed = test::CompileModelText(
      GimbalModel("{mode: prescribed, prescribed: {type: sinusoid, offset: 0.2, amplitude: 0.3, "
                  "frequency: 2}}"),
      &diags);
  ASSERT_NE(prescribed, nullptr) << diags.FormatAll();
  for (CommandedSpec::Kind kind : {CommandedSpec::Kind::kAcceleration, CommandedSpec::Kind::kRate}) {
    const bool rate_servo = kind == CommandedSpec::Kind::kRate;
    SCOPED_TRACE(rate_servo ? "rate servo" : "acceleration command");
    const auto commanded = test::CompileModelText(
        GimbalModel(rate_servo ? "{mode: commanded, servo_time_constant: 0.25}"
                               : "{mode: commanded, command: acceleration}"),
        &diags);
    ASSERT_NE(commanded, nullptr) << diags.FormatAll();
    ASSERT_EQ(commanded->num_states(), prescribed->num_states() + 2);
    const int n = prescribed->num_states();
    Eigen::VectorXd y = commanded->initial_state();
    const int aux = commanded->aux_state_offset();
    y(aux) = value;
    y(aux + 1) = rate;
    Workspace ws_c(*commanded), ws_p(*prescribed);
    // The command that gives `accel`: u itself, or the rate u with (u - rate) / tau = accel.
    // Commands: the commanded coordinate's, then the generalized-force actuators (left at 0).
    ASSERT_EQ(commanded->control_command_names().size(), 1u + commanded->actuators().size());
    ws_c.command_inputs = Eigen::VectorXd::Zero(static_cast<int>(commanded->control_command_names().size()));
    ws_c.command_inputs(0) = rate_servo ? rate + 0.25 * accel : accel;
    Eigen::VectorXd ydot_c, ydot_p;
    ASSERT_TRUE(CalcStateDerivative(*commanded, t, y, &ws_c, &ydot_c).ok);
    ASSERT_TRUE(CalcStateDerivative(*prescribed, t, y.head(n), &ws_p, &ydot_p).ok);
    EXPECT_LT((ydot_c.head(n) - ydot_p).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + ydot_p.norm()))
        << "commanded " << ydot_c.head(n).transpose() << "\nprescribed " << ydot_p.transpose();
    EXPECT_DOUBLE_EQ(ydot_c(aux), rate);
    EXPECT_NEAR(ydot_c(aux + 1), accel, 1e-12);
    // Same hinge torques (multipliers) and gimbal velocity.
    EXPECT_LT((ws_c.lambda - ws_p.lambda).cwiseAbs().maxCoeff(), 1e-10 * (1.0 + ws_p.lambda.norm()));
    EXPECT_LT((ws_c.bodies[1].U - ws_p.bodies[1].U).cwiseAbs().maxCoeff(), 1e-14);
  }
}

}  // namespace
}  // namespace flexdyn::dynamics
