// Controllers that read state signals and drive generalized-force actuators
// (core/dynamics/control_coupling.h, core/dynamics/generalized_inputs.h): names, the state
// signals against the quantities they name, actuator commands against the generalized input
// forces of linear analysis, the actuator spec's file round trip and its compile errors.
#include "core/dynamics/control_coupling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "core/dynamics/monitors.h"
#include "core/dynamics/state_derivative.h"
#include "core/io/model_file.h"
#include "test_paths.h"
#include "unit/compile_text.h"

namespace flexdyn::dynamics {
namespace {

int IndexOf(const std::vector<std::string>& names, const std::string& n) {
  const auto it = std::find(names.begin(), names.end(), n);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

// Two rigid bodies: a free-flying bus (quaternion attitude) and a platform on a revolute hinge
// with an actuator on theta3; `controller` is appended.
std::string TwoBodyModel(const std::string& actuator, const std::string& controller) {
  return R"(
flexdyn_model: 1
name: two_body
bodies:
  - {name: bus, mass: 100 kg, inertia: {xx: 10, yy: 12, zz: 14}}
  - {name: platform, mass: 5 kg, inertia: {xx: 1, yy: 1.5, zz: 2}}
hinges:
  - {name: orbit, p: {body: inertial}, q: {body: bus}, type: free,
     coordinates: {theta1: {mode: free, rate: 0.01}, theta2: {mode: free, rate: -0.02}}}
  - name: gimbal
    p: {body: bus, position: [0.5, 0, 0.2]}
    q: {body: platform}
    type: revolute
    axis: 3
    coordinates:
      theta3: {mode: free, rate: 0.3, actuator: )" + actuator + R"(}
)" + controller;
}

TEST(ControlCoupling, SignalAndCommandNames) {
  Diagnostics d;
  const auto model = test::CompileModelText(TwoBodyModel("{max_torque: 2 N m}", ""), &d);
  ASSERT_NE(model, nullptr) << d.FormatAll();
  const std::vector<std::string>& s = model->control_signal_names();
  for (const char* n : {"hinge.gimbal.theta3", "hinge.gimbal.theta3_dot", "hinge.orbit.q_w",
                        "hinge.orbit.w_x", "hinge.orbit.theta1", "hinge.orbit.x_dot", "H_x", "L_z",
                        "energy", "closure_error"})
    EXPECT_GE(IndexOf(s, n), 0) << n;
  const std::vector<std::string>& c = model->control_command_names();
  for (const char* n : {"hinge.gimbal.theta3.torque", "hinge.orbit.w_x.torque", "hinge.orbit.z.force"})
    EXPECT_GE(IndexOf(c, n), 0) << n;
  EXPECT_EQ(model->actuators().size(), static_cast<size_t>(model->num_speeds()));
}

// The state signals a controller reads equal the state entries, the Euler angles and the
// monitors they name, computed after the evaluation (on a flexible body: [m](xi) and the
// wheel kinematics are formed before the controllers for the monitors).
TEST(ControlCoupling, StateSignalsAreTheQuantitiesTheyName) {
  std::ifstream in(test::SourcePath("samples/hub_appendage.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  const std::string controller = R"(
controllers:
  - name: monitor
    blocks:
      - {name: g, type: gain, gain: 1, input: [energy, H_x, H_z, L_y, body.boom.xi2, body.boom.xi1_dot, hinge.float.theta2]}
)";
  Diagnostics d;
  const auto model = test::CompileModelText(text.str() + controller, &d,
                                            test::SourcePath("samples/hub_appendage.yaml"));
  ASSERT_NE(model, nullptr) << d.FormatAll();
  ASSERT_EQ(model->control_state_signals().size(), 7u);
  Eigen::VectorXd y = model->initial_state();
  const std::vector<std::string> states = model->state_names();
  y(IndexOf(states, "body.boom.xi2")) = 0.02;
  y(IndexOf(states, "body.boom.xi1_dot")) = -0.05;
  Workspace ws(*model);
  Eigen::VectorXd ydot;
  ASSERT_TRUE(CalcStateDerivative(*model, 0.0, y, &ws, &ydot).ok);
  const Monitors mon = CalcMonitors(*model, ws);
  const std::vector<std::string>& names = model->control_signal_names();
  auto signal = [&](const std::string& n) { return ws.control_signals(IndexOf(names, n)); };
  EXPECT_NEAR(signal("energy"), mon.energy, 1e-13 * std::abs(mon.energy));
  EXPECT_NEAR(signal("H_x"), mon.H_N(0), 1e-13 * mon.H_N.norm());
  EXPECT_NEAR(signal("H_z"), mon.H_N(2), 1e-13 * mon.H_N.norm());
  EXPECT_NEAR(signal("L_y"), mon.L_N(1), 1e-13 * (1.0 + mon.L_N.norm()));
  EXPECT_EQ(signal("body.boom.xi2"), 0.02);
  EXPECT_EQ(signal("body.boom.xi1_dot"), -0.05);
  ASSERT_GE(IndexOf(states, "hinge.float.q_w"), 0) << "the float hinge carries a quaternion";
  int hub = -1;
  for (int k = 0; k < model->num_hinges(); ++k)
    if (model->hinge(k).name == "float") hub = k;
  EXPECT_EQ(signal("hinge.float.theta2"), ws.hinges[hub].coords.theta(1));
  // Signals no controller reads are not computed.
  EXPECT_EQ(signal("L_x"), 0.0);
}

// A torque command on an actuator gives the same state derivative as the same generalized input
// force of linear analysis; above max_torque it acts as max_torque.
TEST(ControlCoupling, ActuatorCommandIsTheGeneralizedForceSaturated) {
  Diagnostics d;
  const auto model = test::CompileModelText(TwoBodyModel("{max_torque: 2 N m}", ""), &d);
  ASSERT_NE(model, nullptr) << d.FormatAll();
  const int cmd = IndexOf(model->control_command_names(), "hinge.gimbal.theta3.torque");
  const int speed = IndexOf(model->speed_names(), "hinge.gimbal.theta3_dot");
  ASSERT_GE(cmd, 0);
  ASSERT_GE(speed, 0);
  const Eigen::VectorXd y = model->initial_state();
  for (double u : {1.5, 7.0, -9.0}) {
    Workspace ws_cmd(*model), ws_force(*model);
    ws_cmd.command_inputs = Eigen::VectorXd::Zero(static_cast<int>(model->control_command_names().size()));
    ws_cmd.command_inputs(cmd) = u;
    ws_force.input_forces = Eigen::VectorXd::Zero(model->num_speeds());
    ws_force.input_forces(speed) = std::clamp(u, -2.0, 2.0);
    Eigen::VectorXd a, b;
    ASSERT_TRUE(CalcStateDerivative(*model, 0.0, y, &ws_cmd, &a).ok);
    ASSERT_TRUE(CalcStateDerivative(*model, 0.0, y, &ws_force, &b).ok);
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-14 * (1.0 + b.norm())) << "u = " << u;
  }
}

TEST(ControlCoupling, SlewLimitedActuatorHasAStateAndTheLaw) {
  Diagnostics d;
  const auto model = test::CompileModelText(
      TwoBodyModel("{max_torque: 2 N m, slew_rate: 5 N m/s, time_constant: 20 ms}", ""), &d);
  ASSERT_NE(model, nullptr) << d.FormatAll();
  const std::vector<std::string> states = model->state_names();
  const int F = IndexOf(states, "hinge.gimbal.theta3.applied_torque");
  ASSERT_GE(F, 0);
  const int cmd = IndexOf(model->control_command_names(), "hinge.gimbal.theta3.torque");
  Eigen::VectorXd y = model->initial_state();
  y(F) = 1.9;
  Workspace ws(*model);
  ws.command_inputs = Eigen::VectorXd::Zero(static_cast<int>(model->control_command_names().size()));
  Eigen::VectorXd ydot;
  for (const auto& [u, rate] : std::vector<std::pair<double, double>>{
           {3.0, (2.0 - 1.9) / 0.02},  // saturated to 2: within the slew rate
           {-3.0, -5.0},               // slew-limited
           {1.95, (1.95 - 1.9) / 0.02}}) {
    ws.command_inputs(cmd) = u;
    ASSERT_TRUE(CalcStateDerivative(*model, 0.0, y, &ws, &ydot).ok);
    EXPECT_NEAR(ydot(F), rate, 1e-12) << "u = " << u;
  }
}

TEST(ControlCoupling, ActuatorSpecRoundTripsAndIsChecked) {
  Diagnostics d;
  const ModelSpec spec = io::ReadModelText(
      TwoBodyModel("{max_torque: 2 N m, slew_rate: 5 N m/s, time_constant: 20 ms}", ""), "a.yaml", &d);
  ASSERT_FALSE(d.has_errors()) << d.FormatAll();
  const ActuatorSpec& a = spec.hinges[1].coordinates[2].actuator;
  EXPECT_TRUE(a.present);
  EXPECT_EQ(a.max, 2.0);
  EXPECT_EQ(a.slew_rate, 5.0);
  EXPECT_EQ(a.time_constant, 0.02);
  const ModelSpec back = io::ReadModelText(io::FormatModelText(spec), "b.yaml", &d);
  ASSERT_FALSE(d.has_errors()) << d.FormatAll() << io::FormatModelText(spec);
  const ActuatorSpec& b = back.hinges[1].coordinates[2].actuator;
  EXPECT_TRUE(b.present);
  EXPECT_EQ(b.max, a.max);
  EXPECT_EQ(b.slew_rate, a.slew_rate);
  EXPECT_EQ(b.time_constant, a.time_constant);
  // A translation takes max_force, not max_torque; an actuator needs a free coordinate.
  Diagnostics d2;
  io::ReadModelText(R"(
flexdyn_model: 1
bodies: [{name: b, mass: 1 kg, inertia: {xx: 1, yy: 1, zz: 1}}]
hinges:
  - {name: h, p: {body: inertial}, q: {body: b}, coordinates: {x: {mode: free, actuator: {max_torque: 1}}}}
)", "c.yaml", &d2);
  EXPECT_TRUE(d2.has_errors());
  Diagnostics d3;
  const auto locked = test::CompileModelText(R"(
flexdyn_model: 1
bodies: [{name: b, mass: 1 kg, inertia: {xx: 1, yy: 1, zz: 1}}]
hinges:
  - {name: h, p: {body: inertial}, q: {body: b}, coordinates: {x: {mode: locked, actuator: {max_force: 1 N}}}}
)", &d3);
  EXPECT_EQ(locked, nullptr);
  EXPECT_NE(d3.FormatAll().find("an actuator needs a free coordinate"), std::string::npos) << d3.FormatAll();
}

}  // namespace
}  // namespace flexdyn::dynamics
