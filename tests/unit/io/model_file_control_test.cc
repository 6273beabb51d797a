// Tests of core/io/model_file_control.cc: the `controllers:` section (docs/model-format.md
// "controllers"). References: SI values converted by hand from the units in the text
// (100 ms = 0.1 s, 5 deg = 0.087266 rad, 2 Hz = 4 pi rad/s); expected diagnostics (line, column,
// field) read off the test text; the round trip compares every spec member field by field.
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/model_file_control.h"
#include "model_spec_compare.h"

namespace flexdyn::io {
namespace {

using control::BlockSpec;
using control::BlockType;
using control::ControllerSpec;

const char* kAllBlocks = R"(flexdyn_model: 1
controllers:
  - name: attitude
    blocks:
      - {name: ref, type: function, function: {type: step, time: 2 s, before: 0, after: 5 deg}}
      - {name: ramp, type: function, function: {type: sinusoid, amplitude: 1, frequency: 2 Hz, phase: 0.5}}
      - {name: tab, type: function, function: {type: table, table: [[0, 0], [1, 2], [3, 1]]}}
      - {name: c3, type: constant, value: [1, 2, 3 deg]}
      - name: err
        type: sum
        input: [ref, sensor.st.lvlh_theta2]
        signs: "+-"
      - {name: w, type: sum, input: [ref, ramp, tab], signs: [1, -1, 0.5]}
      - {name: k, type: gain, input: err, gain: 2.5}
      - {name: km, type: gain, input: c3, gain: [[1, 0, 0], [0, 1, 0]]}
      - name: pid
        type: pid
        input: err
        kp: 2
        ki: 0.1
        kd: 5
        derivative_time_constant: 100 ms
        limits: [-0.2, inf]
        anti_windup: back_calculation
        tracking_gain: 3
        integral0: 0.01
      - {name: sat, type: saturation, input: pid, limits: [-1, 1]}
      - {name: rl, type: rate_limit, input: sat, rising: 0.5, falling: 0.25, time_constant: 20 ms, initial: 0.1}
      - {name: dz, type: deadband, input: rl, band: [-0.01, 0.02]}
      - {name: tf, type: transfer_function, input: dz, numerator: [2, 1], denominator: [1, 3, 2]}
      - {name: ss, type: state_space, input: km, A: [[-1]], B: [[1, 0]], C: [[1]], D: [[0, 0.5]], x0: [0.3]}
      - {name: dtf, type: discrete_transfer_function, input: tf, numerator: [0.5], denominator: [1, -0.5], sample_period: 50 ms, offset: 10 ms}
      - {name: dss, type: discrete_state_space, input: tf, A: [[0.9]], B: [[0.1]], C: [[1]], sample_period: 0.1}
      - {name: dpid, type: discrete_pid, input: err, kp: 1, ki: 0.5, kd: 0.1, derivative_time_constant: 0, anti_windup: clamp, limits: [-1, 1], sample_period: 0.1}
      - {name: relay, type: on_off, input: err, on_threshold: 0.1, off_threshold: 0.05, level: 2 N, sample_period: 0.2}
      - {name: jet, type: pwm, input: err, level: 1 N, min_on_time: 20 ms, sample_period: 1}
      - name: law
        type: plugin
        library: libquat.so
        parameters: {kp: 2, kd: 1 N m s/rad}
        input: {q_w: sensor.st.q_w, w_x: sensor.st.w_x}
    outputs:
      wheel.rw1.torque: k
      load.jet.force_x: jet
    roles:
      sensor_signals: [sensor.st.lvlh_theta2]
      control_outputs: [wheel.rw1.torque]
      plant_inputs: [wheel.rw1.torque]
      sensor_noise: [sensor.st.lvlh_theta2]
  - name: second
    blocks:
      - {name: g, type: gain, input: control.attitude.k, gain: -1}
)";

void ExpectSameBlock(const BlockSpec& a, const BlockSpec& b) {
  SCOPED_TRACE(a.name);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.type, b.type);
  ASSERT_EQ(a.inputs.size(), b.inputs.size());
  for (size_t i = 0; i < a.inputs.size(); ++i) {
    EXPECT_EQ(a.inputs[i].name, b.inputs[i].name);
    EXPECT_EQ(a.inputs[i].port, b.inputs[i].port);
  }
  EXPECT_EQ(a.gain, b.gain);
  EXPECT_EQ(a.signs, b.signs);
  EXPECT_EQ(a.value, b.value);
  test::ExpectSameLoadFunction(a.name + ".function", a.function, b.function);
  EXPECT_EQ(a.pid.kp, b.pid.kp);
  EXPECT_EQ(a.pid.ki, b.pid.ki);
  EXPECT_EQ(a.pid.kd, b.pid.kd);
  EXPECT_EQ(a.pid.derivative_time_constant, b.pid.derivative_time_constant);
  EXPECT_EQ(a.pid.output_min, b.pid.output_min);
  EXPECT_EQ(a.pid.output_max, b.pid.output_max);
  EXPECT_EQ(a.pid.anti_windup, b.pid.anti_windup);
  EXPECT_EQ(a.pid.tracking_gain, b.pid.tracking_gain);
  EXPECT_EQ(a.pid.integral0, b.pid.integral0);
  EXPECT_EQ(a.lower, b.lower);
  EXPECT_EQ(a.upper, b.upper);
  EXPECT_EQ(a.rising_rate, b.rising_rate);
  EXPECT_EQ(a.falling_rate, b.falling_rate);
  EXPECT_EQ(a.time_constant, b.time_constant);
  EXPECT_EQ(a.initial_output, b.initial_output);
  EXPECT_EQ(a.numerator, b.numerator);
  EXPECT_EQ(a.denominator, b.denominator);
  EXPECT_EQ(a.A, b.A);
  EXPECT_EQ(a.B, b.B);
  EXPECT_EQ(a.C, b.C);
  EXPECT_EQ(a.D, b.D);
  EXPECT_EQ(a.x0, b.x0);
  EXPECT_EQ(a.sample_period, b.sample_period);
  EXPECT_EQ(a.sample_offset, b.sample_offset);
  EXPECT_EQ(a.on_threshold, b.on_threshold);
  EXPECT_EQ(a.off_threshold, b.off_threshold);
  EXPECT_EQ(a.level, b.level);
  EXPECT_EQ(a.min_on_time, b.min_on_time);
  EXPECT_EQ(a.library, b.library);
  EXPECT_EQ(a.parameters, b.parameters);
}

void ExpectSame(const std::vector<ControllerSpec>& a, const std::vector<ControllerSpec>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t c = 0; c < a.size(); ++c) {
    EXPECT_EQ(a[c].name, b[c].name);
    ASSERT_EQ(a[c].blocks.size(), b[c].blocks.size());
    for (size_t i = 0; i < a[c].blocks.size(); ++i) ExpectSameBlock(a[c].blocks[i], b[c].blocks[i]);
    ASSERT_EQ(a[c].outputs.size(), b[c].outputs.size());
    for (size_t i = 0; i < a[c].outputs.size(); ++i) {
      EXPECT_EQ(a[c].outputs[i].command, b[c].outputs[i].command);
      EXPECT_EQ(a[c].outputs[i].source.name, b[c].outputs[i].source.name);
    }
    EXPECT_EQ(a[c].roles.declared, b[c].roles.declared);
    EXPECT_EQ(a[c].roles.sensor_signals, b[c].roles.sensor_signals);
    EXPECT_EQ(a[c].roles.control_outputs, b[c].roles.control_outputs);
    EXPECT_EQ(a[c].roles.plant_inputs, b[c].roles.plant_inputs);
    EXPECT_EQ(a[c].roles.sensor_noise, b[c].roles.sensor_noise);
  }
}

TEST(ModelFileControl, ReadsEveryBlockTypeInSI) {
  Diagnostics diags;
  const auto c = ReadControllersText(kAllBlocks, "m.yaml", &diags);
  ASSERT_FALSE(diags.has_errors()) << diags.FormatAll();
  ASSERT_EQ(c.size(), 2u);
  const auto& b = c[0].blocks;
  ASSERT_EQ(b.size(), 20u);
  EXPECT_EQ(b[0].function.kind, LoadFunctionSpec::Kind::kStep);
  EXPECT_DOUBLE_EQ(b[0].function.after, 5 * M_PI / 180);
  EXPECT_DOUBLE_EQ(b[1].function.function.frequency, 4 * M_PI);
  EXPECT_EQ(b[2].function.function.table_value, (std::vector<double>{0, 2, 1}));
  EXPECT_DOUBLE_EQ(b[3].value(2), 3 * M_PI / 180);
  EXPECT_EQ(b[4].signs, (std::vector<double>{1, -1}));
  EXPECT_EQ(b[4].inputs[1].name, "sensor.st.lvlh_theta2");
  EXPECT_EQ(b[4].inputs[1].loc.line, 11);
  EXPECT_EQ(b[5].signs, (std::vector<double>{1, -1, 0.5}));
  EXPECT_EQ(b[7].gain.rows(), 2);
  EXPECT_EQ(b[8].pid.derivative_time_constant, 0.1);
  EXPECT_EQ(b[8].pid.output_min, -0.2);
  EXPECT_TRUE(std::isinf(b[8].pid.output_max));
  EXPECT_EQ(b[8].pid.anti_windup, control::AntiWindup::kBackCalculation);
  EXPECT_EQ(b[8].LocOf("kd").line, 21);
  EXPECT_DOUBLE_EQ(b[10].time_constant, 0.02);
  EXPECT_EQ(b[12].numerator, (std::vector<double>{2, 1}));
  EXPECT_DOUBLE_EQ(b[14].sample_period, 0.05);
  EXPECT_DOUBLE_EQ(b[14].sample_offset, 0.01);
  EXPECT_EQ(b[17].off_threshold, 0.05);
  EXPECT_DOUBLE_EQ(b[18].min_on_time, 0.02);
  EXPECT_EQ(b[19].library, "libquat.so");
  ASSERT_EQ(b[19].parameters.size(), 2u);
  EXPECT_EQ(b[19].parameters[1].first, "kd");
  EXPECT_EQ(b[19].inputs[1].port, "w_x");
  ASSERT_EQ(c[0].outputs.size(), 2u);
  EXPECT_EQ(c[0].outputs[1].command, "load.jet.force_x");
  EXPECT_EQ(c[0].outputs[1].loc.line, 44);
  EXPECT_TRUE(c[0].roles.declared);
  EXPECT_EQ(c[0].roles.sensor_noise, std::vector<std::string>{"sensor.st.lvlh_theta2"});
  EXPECT_FALSE(c[1].roles.declared);
}

TEST(ModelFileControl, RoundTripIsExact) {
  Diagnostics diags;
  const auto first = ReadControllersText(kAllBlocks, "m.yaml", &diags);
  ASSERT_FALSE(diags.has_errors()) << diags.FormatAll();
  const std::string text = FormatControllersText(first);
  Diagnostics d2;
  const auto second = ReadControllersText(text, "again.yaml", &d2);
  ASSERT_FALSE(d2.has_errors()) << d2.FormatAll() << "\n" << text;
  ExpectSame(first, second);
  EXPECT_EQ(FormatControllersText(second), text);
}

TEST(ModelFileControl, DiagnosticsHaveLinesFieldsAndHints) {
  Diagnostics diags;
  ReadControllersText(R"(controllers:
  - name: c
    blocks:
      - {name: p, type: pid, input: e, kp: 1, kdd: 2}
      - {name: t, type: transfer_function, input: e, numerator: [1]}
      - {name: s, type: saturation, input: e, limits: [1], time_constant: 1}
      - {name: q, type: pidd, input: e}
      - {name: r, type: rate_limit, input: e, rising: 1, time_constant: 3 kg}
)", "bad.yaml", &diags);
  const std::string all = diags.FormatAll();
  EXPECT_NE(all.find("bad.yaml:4:47: error: controllers[c].blocks[p].kdd: unknown key 'kdd' in a "
                     "block (did you mean 'kd'?)"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.yaml:5:9: error: controllers[c].blocks[t]: block type transfer_function "
                     "needs 'denominator'"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.yaml:6:75: error: controllers[c].blocks[s].time_constant: key "
                     "'time_constant' is not used by block type saturation"), std::string::npos) << all;
  EXPECT_NE(all.find("expected [lower, upper], got 1 values"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.yaml:7:25: error: controllers[c].blocks[q].type: unknown value 'pidd'"),
            std::string::npos) << all;
  EXPECT_NE(all.find("did you mean 'pid'?"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.yaml:8:73: error: controllers[c].blocks[r].time_constant:"),
            std::string::npos) << all;
}

}  // namespace
}  // namespace flexdyn::io
