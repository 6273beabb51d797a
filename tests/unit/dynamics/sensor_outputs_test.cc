// Tests of core/dynamics/sensor_outputs.cc: the optional Euler-angle outputs of a sensor.
// Reference: the rotation rebuilt from the output angles with Eigen's AngleAxis (independent of
// FlexDyn's rotation code), compared with the sensor's quaternion output.
#include "core/dynamics/sensor_outputs.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <string>

#include "core/dynamics/state_derivative.h"
#include "core/model/model.h"
#include "unit/compile_text.h"

namespace flexdyn::dynamics {
namespace {

using Eigen::AngleAxisd;
using Eigen::Vector3d;

TEST(SensorOutputs, EulerAnglesInTheChosenSequence) {
  Diagnostics diags;
  const auto model = test::CompileModelText(R"(flexdyn_model: 1
name: euler
bodies:
  - {name: b, mass: 1, inertia: {xx: 1, yy: 2, zz: 3}}
hinges:
  - name: h
    p: {body: inertial}
    q: {body: b}
    type: free
    coordinates: {theta1: {initial: 0.4}, theta2: {initial: -1.1}, theta3: {initial: 2.5}}
sensors:
  - {name: s321, body: b, euler_sequence: "321", misalignment: {sequence: "123", angles: [0.2, 0, 0]}}
  - {name: s313, body: b, euler_sequence: zxz}
  - {name: plain, body: b}
)", &diags);
  ASSERT_TRUE(model) << diags.FormatAll();
  const std::vector<std::string> cols = SensorOutputColumns(*model);
  auto index = [&](const std::string& name) {
    const auto it = std::find(cols.begin(), cols.end(), name);
    EXPECT_NE(it, cols.end()) << name;
    return static_cast<int>(it - cols.begin());
  };
  EXPECT_EQ(std::count(cols.begin(), cols.end(), "sensor.plain.theta1"), 0);
  Workspace ws(*model);
  Eigen::VectorXd ydot, out;
  ASSERT_TRUE(CalcStateDerivative(*model, 0.0, model->initial_state(), &ws, &ydot).ok);
  CalcSensorOutputs(*model, 0.0, ws, &out);
  ASSERT_EQ(out.size(), static_cast<int>(cols.size()));
  struct Case {
    std::string sensor;
    Vector3d a1, a2, a3;
  };
  for (const Case& c : {Case{"s321", Vector3d::UnitZ(), Vector3d::UnitY(), Vector3d::UnitX()},
                        Case{"s313", Vector3d::UnitZ(), Vector3d::UnitX(), Vector3d::UnitZ()}}) {
    const std::string p = "sensor." + c.sensor + ".";
    const Eigen::Quaterniond q_angles = AngleAxisd(out(index(p + "theta1")), c.a1) *
                                        AngleAxisd(out(index(p + "theta2")), c.a2) *
                                        AngleAxisd(out(index(p + "theta3")), c.a3);
    const Eigen::Quaterniond q_out(out(index(p + "q_w")), out(index(p + "q_x")),
                                   out(index(p + "q_y")), out(index(p + "q_z")));
    EXPECT_NEAR(std::abs(q_angles.dot(q_out)), 1.0, 1e-14) << c.sensor;
  }
}

// Only the sensors a controller reads are computed at every right-hand side: their columns equal
// the full computation (a relative sensor's reference is evaluated for it), the others are 0.
TEST(SensorOutputs, WantedSensorsOnly) {
  Diagnostics diags;
  const auto model = test::CompileModelText(R"(flexdyn_model: 1
name: wanted
bodies:
  - {name: b, mass: 1, inertia: {xx: 1, yy: 2, zz: 3}}
hinges:
  - name: h
    p: {body: inertial}
    q: {body: b}
    type: free
    coordinates: {theta1: {initial: 0.4, rate: 0.1}, theta2: {initial: -0.3, rate: 0.2}, x: {rate: 1}}
sensors:
  - {name: ref, body: b, position: [1, 0, 0]}
  - {name: tip, body: b, position: [0, 2, 0], relative_to: ref}
  - {name: idle, body: b, position: [0, 0, 3]}
loads:
  - {name: jet, sensor: ref}
controllers:
  - name: c
    blocks:
      - {name: g, type: gain, gain: 2, input: sensor.tip.range}
    outputs: {load.jet.force_x: g}
)", &diags);
  ASSERT_TRUE(model) << diags.FormatAll();
  EXPECT_EQ(model->control_sensors_read(), (std::vector<bool>{false, true, false}));
  Workspace ws(*model);
  Eigen::VectorXd ydot, all, some;
  ASSERT_TRUE(CalcStateDerivative(*model, 0.0, model->initial_state(), &ws, &ydot).ok);
  CalcSensorOutputs(*model, 0.0, ws, &all);
  CalcSensorOutputs(*model, 0.0, ws, &some, &model->control_sensors_read());
  const std::vector<std::string> cols = SensorOutputColumns(*model);
  ASSERT_EQ(some.size(), all.size());
  for (size_t k = 0; k < cols.size(); ++k) {
    const bool tip = cols[k].rfind("sensor.tip.", 0) == 0;
    EXPECT_EQ(some(k), tip ? all(k) : 0.0) << cols[k];
  }
  EXPECT_NEAR(all(std::find(cols.begin(), cols.end(), "sensor.tip.range") - cols.begin()),
              std::sqrt(5.0), 1e-14);  // |(0, 2, 0) - (1, 0, 0)| on one rigid body
}

}  // namespace
}  // namespace flexdyn::dynamics
