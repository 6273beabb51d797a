// A user-code controller (the C ABI plugin samples/plugins/quaternion_feedback.c) in a model run,
// through the real CLI.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

// A free rigid bus, set off 0.4 rad from the target attitude with some rate, and an ideal
// torquer (a load at the star tracker driven by the controller).
std::string Model(const std::string& name, const std::string& controller) {
  return "flexdyn_model: 1\nname: " + name + R"(
simulation: {t_end: 300 s, output_step: 0.5 s, rtol: 1e-11, atol: 1e-13}
bodies:
  - {name: bus, mass: 800 kg, inertia: {xx: 600, yy: 500, zz: 400, xy: 10}}
hinges:
  - name: float
    p: {body: inertial}
    q: {body: bus}
    type: free
    coordinates:
      theta1: {initial: 0.3, rate: 0.01}
      theta2: {initial: -0.2, rate: -0.02}
      theta3: {initial: 0.15}
sensors:
  - {name: st, body: bus, position: [0.4, 0.1, 0.6]}
loads:
  - {name: torquer, sensor: st}
controllers:
)" + controller;
}

// Reference: the same law written with built-in blocks (a PI block on the quaternion vector,
// rate feedback, a saturation): torque = -(kp q_v + kd w + ki z), z' = q_v (Wie sec. 7.3; the
// sensor's q_w >= 0, so sign(q_w) = 1). Two independent implementations of one law driving
// one plant must give the same motion.
TEST(PluginController, QuaternionFeedbackPluginMatchesBuiltInBlocks) {
  const std::string library = std::string(FLEXDYN_BINARY_DIR) +
                              "/plugins/libflexdyn_quaternion_feedback.so";
  const io::ResultsTable plugin = SimulateText("plugin_law", Model("plugin_law", R"(
  - name: acs
    blocks:
      - name: law
        type: plugin
        library: )" + library + R"(
        parameters: {kp: 20, kd: 150, ki: 1, torque_limit: 1.5}
        input: {q_w: sensor.st.q_w, q_x: sensor.st.q_x, q_y: sensor.st.q_y, q_z: sensor.st.q_z,
                w_x: sensor.st.w_x, w_y: sensor.st.w_y, w_z: sensor.st.w_z}
    outputs:
      load.torquer.torque_x: "law[torque_x]"
      load.torquer.torque_y: "law[torque_y]"
      load.torquer.torque_z: "law[torque_z]"
)"));
  const io::ResultsTable blocks = SimulateText("block_law", Model("block_law", R"(
  - name: acs
    blocks:
      - {name: pi, type: pid, input: [sensor.st.q_x, sensor.st.q_y, sensor.st.q_z], kp: 20, ki: 1, anti_windup: none}
      - {name: rate, type: gain, gain: 150, input: [sensor.st.w_x, sensor.st.w_y, sensor.st.w_z]}
      - {name: sum, type: sum, input: [pi, rate], signs: "--"}
      - {name: law, type: saturation, input: sum, limits: [-1.5, 1.5]}
    outputs:
      load.torquer.torque_x: "law[0]"
      load.torquer.torque_y: "law[1]"
      load.torquer.torque_z: "law[2]"
)"));
  ASSERT_GT(plugin.num_rows(), 200);
  ASSERT_EQ(plugin.num_rows(), blocks.num_rows());
  double worst = 0.0, saturated = 0.0;
  for (const char* c : {"sensor.st.q_x", "sensor.st.q_y", "sensor.st.q_z", "sensor.st.w_x",
                        "sensor.st.w_y", "sensor.st.w_z"}) {
    const auto& a = plugin.column(c);
    const auto& b = blocks.column(c);
    for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  }
  const auto& H = plugin.column("H_x");
  for (double v : H) saturated = std::max(saturated, std::abs(v - H.front()));
  const double q_end = std::hypot(plugin.column("sensor.st.q_x").back(),
                                  plugin.column("sensor.st.q_y").back(),
                                  plugin.column("sensor.st.q_z").back());
  std::printf("plugin vs built-in blocks: max difference %.3e; |q_v| at the end %.2e\n", worst, q_end);
  // The two sum the terms in different orders: round-off, amplified by the adaptive steps over
  // 300 s at rtol 1e-11 (7e-10 seen), not a model difference.
  EXPECT_LT(worst, 1e-8);
  EXPECT_LT(q_end, 1e-3);     // the law regulates to the target
  EXPECT_GT(saturated, 1.0);  // and the torquer did work on the bus (H changed by > 1 N m s)
}

}  // namespace
}  // namespace flexdyn::test
