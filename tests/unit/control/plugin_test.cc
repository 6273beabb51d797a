// Tests of core/control/plugin_loader.cc and plugin blocks in core/control/control_system.cc,
// with the example plugin samples/plugins/quaternion_feedback.c and the broken fixtures in
// tests/unit/control/fixtures/ (all built into <build>/plugins by samples/plugins/CMakeLists.txt).
// Reference: the quaternion-feedback law written out by hand below,
//   torque = -(kp sign(q_w) q_v + kd w + ki z),  z' = sign(q_w) q_v,  each axis clipped.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/control/control_system.h"
#include "core/control/plugin_loader.h"
#include "core/io/model_file_control.h"

namespace flexdyn::control {
namespace {

std::string PluginPath(const std::string& name) {
  return std::string(FLEXDYN_BINARY_DIR) + "/plugins/lib" + name + ".so";
}

const std::vector<std::string> kSignals = {"sensor.st.q_w", "sensor.st.q_x", "sensor.st.q_y",
                                           "sensor.st.q_z", "sensor.st.w_x", "sensor.st.w_y",
                                           "sensor.st.w_z"};
const std::vector<std::string> kCommands = {"wheel.x.torque", "wheel.y.torque", "wheel.z.torque"};

std::string ControllerText(const std::string& library, const std::string& parameters) {
  return R"(controllers:
  - name: att
    blocks:
      - name: law
        type: plugin
        library: )" + library + R"(
        parameters: )" + parameters + R"(
        input: {q_w: sensor.st.q_w, q_x: sensor.st.q_x, q_y: sensor.st.q_y, q_z: sensor.st.q_z,
                w_x: sensor.st.w_x, w_y: sensor.st.w_y, w_z: sensor.st.w_z}
    outputs:
      wheel.x.torque: law[torque_x]
      wheel.y.torque: "law[1]"
      wheel.z.torque: law[torque_z]
)";
}

std::shared_ptr<const ControlSystem> Compile(const std::string& text, Diagnostics* diags) {
  const std::vector<ControllerSpec> specs = io::ReadControllersText(text, "att.yaml", diags);
  EXPECT_FALSE(diags->has_errors()) << diags->FormatAll();
  return ControlSystem::Compile(specs, kSignals, kCommands, diags);
}

TEST(ControlPlugin, ExampleLoadsAndEvaluates) {
  ASSERT_TRUE(std::filesystem::exists(PluginPath("flexdyn_quaternion_feedback")))
      << PluginPath("flexdyn_quaternion_feedback") << " was not built";
  Diagnostics diags;
  auto cs = Compile(ControllerText(PluginPath("flexdyn_quaternion_feedback"),
                                   "{kp: 2, kd: 5, ki: 0.1, torque_limit: 0.3}"),
                    &diags);
  ASSERT_TRUE(cs) << diags.FormatAll();
  EXPECT_EQ(cs->num_continuous_states(), 3);
  EXPECT_EQ(cs->continuous_state_names()[0], "control.att.law.int_x");
  EXPECT_EQ(cs->InitialContinuousState(), Eigen::VectorXd::Zero(3));

  // q_w < 0 exercises the short-way sign; z nonzero exercises the integral term; w_x drives the
  // x axis into the limit.
  Eigen::VectorXd signals(7), x(3), commands, x_dot;
  signals << -0.9, 0.1, -0.2, 0.05, 0.2, 0.01, -0.02;
  x << 0.3, -0.1, 0.2;
  cs->CalcOutputsAndDerivatives(0.0, x, Eigen::VectorXd(), signals, &commands, &x_dot);
  const double s = -1.0;
  for (int k = 0; k < 3; ++k) {
    const double unclipped = -(2 * s * signals(1 + k) + 5 * signals(4 + k) + 0.1 * x(k));
    EXPECT_NEAR(commands(k), std::max(-0.3, std::min(0.3, unclipped)), 1e-15) << k;
    EXPECT_NEAR(x_dot(k), s * signals(1 + k), 1e-15) << k;
  }
  EXPECT_DOUBLE_EQ(commands(0), -0.3);  // -(2*(-0.1) + 1 + 0.03) = -0.83 -> clipped
}

TEST(ControlPlugin, BadParametersAreReportedWithThePluginMessage) {
  Diagnostics diags;
  auto cs = Compile(ControllerText(PluginPath("flexdyn_quaternion_feedback"), "{kp: 2, kq: 1}"),
                    &diags);
  EXPECT_EQ(cs, nullptr);
  EXPECT_NE(diags.FormatAll().find("unknown parameter 'kq'"), std::string::npos)
      << diags.FormatAll();
  EXPECT_NE(diags.FormatAll().find("att.yaml:7:"), std::string::npos) << diags.FormatAll();
}

TEST(ControlPlugin, WrongAbiVersionAndMissingEntryPointGiveClearErrors) {
  std::string error;
  EXPECT_EQ(PluginLibrary::Open(PluginPath("flexdyn_test_plugin_wrong_abi"), &error), nullptr);
  EXPECT_NE(error.find("ABI version 999, this FlexDyn needs version 1"), std::string::npos) << error;
  error.clear();
  EXPECT_EQ(PluginLibrary::Open(PluginPath("flexdyn_test_plugin_no_entry"), &error), nullptr);
  EXPECT_NE(error.find("has no symbol 'flexdyn_control_plugin_api'"), std::string::npos) << error;
  error.clear();
  EXPECT_EQ(PluginLibrary::Open("/nonexistent/libnothing.so", &error), nullptr);
  EXPECT_NE(error.find("cannot load plugin library"), std::string::npos) << error;

  // Through the model file: the message lands on the library line.
  Diagnostics diags;
  auto cs = Compile(ControllerText(PluginPath("flexdyn_test_plugin_wrong_abi"), "{}"), &diags);
  EXPECT_EQ(cs, nullptr);
  EXPECT_NE(diags.FormatAll().find("att.yaml:6:18: error: controllers[att].blocks[law].library"),
            std::string::npos) << diags.FormatAll();
}

TEST(ControlPlugin, SearchPathAndMissingPorts) {
  // A bare name is looked up as lib<name>.so in FLEXDYN_PLUGIN_PATH.
  const std::string dir = std::string(FLEXDYN_BINARY_DIR) + "/plugins";
  setenv("FLEXDYN_PLUGIN_PATH", ("/nonexistent:" + dir).c_str(), 1);
  std::vector<std::string> tried;
  EXPECT_EQ(FindPluginLibrary("flexdyn_quaternion_feedback", "/tmp/model.yaml", &tried),
            std::filesystem::absolute(PluginPath("flexdyn_quaternion_feedback")).string());
  unsetenv("FLEXDYN_PLUGIN_PATH");

  Diagnostics diags;
  std::string text = ControllerText(PluginPath("flexdyn_quaternion_feedback"), "{kp: 1}");
  text.replace(text.find("w_z: sensor.st.w_z"), 18, "w_q: sensor.st.w_z");
  auto cs = Compile(text, &diags);
  EXPECT_EQ(cs, nullptr);
  const std::string all = diags.FormatAll();
  EXPECT_NE(all.find("has no input 'w_q'"), std::string::npos) << all;
  EXPECT_NE(all.find("plugin input 'w_z' is not connected"), std::string::npos) << all;
}

}  // namespace
}  // namespace flexdyn::control
