// Tests of the commanded hinge coordinates in core/io/model_file.cc and core/model (reader,
// writer, compile checks). References: expected diagnostics (line, field, message) read off the
// test text by hand; SI values converted by hand (50 ms = 0.05 s, 30 deg/s = 0.5236 rad/s); the
// round trip compares every spec member field by field (model_spec_compare.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "unit/compile_text.h"
#include "core/io/model_file.h"
#include "model_spec_compare.h"

namespace flexdyn::io {
namespace {

// A bus with one gimbal; `coordinate` is the gimbal's theta3 entry (line 14), `tail` follows.
std::string GimbalModel(const std::string& coordinate, const std::string& tail = "") {
  return std::string(R"(flexdyn_model: 1
name: gimbal
bodies:
  - {name: bus, mass: 100 kg, inertia: {xx: 10, yy: 10, zz: 10}}
  - {name: gimbal, mass: 5 kg, inertia: {xx: 0.1, yy: 0.1, zz: 0.1}}
hinges:
  - {name: float, p: {body: inertial}, q: {body: bus}, type: free}
  - name: axis
    p: {body: bus}
    q: {body: gimbal}
    type: revolute
    axis: 3
    coordinates:
      theta3: )") + coordinate + "\n" + tail;
}

constexpr int kCoordinateLine = 14;

const char* kRateController = R"(controllers:
  - name: steer
    blocks:
      - {name: cmd, type: constant, value: 0.1}
    outputs: {hinge.axis.theta3.rate: cmd}
)";

// Finds a diagnostic of `severity` whose field and message contain the given text.
const Diagnostic* Find(const Diagnostics& diags, Severity severity, const std::string& field,
                       const std::string& message) {
  for (const Diagnostic& d : diags.items())
    if (d.severity == severity && d.field.find(field) != std::string::npos &&
        d.message.find(message) != std::string::npos)
      return &d;
  return nullptr;
}

TEST(ModelFileCommandedTest, ReadsTheServoLawInSiUnits) {
  Diagnostics diags;
  const ModelSpec spec = ReadModelText(
      GimbalModel("{mode: commanded, initial: 10 deg, rate: 30 deg/s, servo_time_constant: "
                  "50 ms, rate_limit: 60 deg/s, acceleration_limit: 2 rad/s^2}"),
      "gimbal.yaml", &diags);
  ASSERT_FALSE(diags.has_errors()) << diags.FormatAll();
  const CoordinateSpec& c = spec.hinges[1].coordinates[2];
  EXPECT_EQ(c.mode, CoordinateMode::kCommanded);
  EXPECT_EQ(c.commanded.kind, CommandedSpec::Kind::kRate);
  EXPECT_NEAR(c.initial, 10.0 * M_PI / 180.0, 1e-15);
  EXPECT_NEAR(c.rate, 30.0 * M_PI / 180.0, 1e-15);
  EXPECT_NEAR(c.commanded.servo_time_constant, 0.05, 1e-15);
  EXPECT_NEAR(c.commanded.rate_limit, M_PI / 3.0, 1e-15);
  EXPECT_NEAR(c.commanded.acceleration_limit, 2.0, 1e-15);
  // Servo keys without `mode` imply mode: commanded (as `prescribed:` implies prescribed).
  const ModelSpec implied = ReadModelText(
      GimbalModel("{command: acceleration}"), "gimbal.yaml", &diags);
  EXPECT_EQ(implied.hinges[1].coordinates[2].mode, CoordinateMode::kCommanded);
  EXPECT_EQ(implied.hinges[1].coordinates[2].commanded.kind, CommandedSpec::Kind::kAcceleration);
}

TEST(ModelFileCommandedTest, WriterRoundTripsTheCommandedFields) {
  Diagnostics diags;
  for (const char* coordinate :
       {"{mode: commanded, initial: 0.2, rate: -0.1, servo_time_constant: 0.02, rate_limit: 1.5}",
        "{mode: commanded, command: acceleration, acceleration_limit: 3}",
        "{mode: commanded, command: acceleration, servo_time_constant: 0.1, rate_limit: 2}"}) {
    SCOPED_TRACE(coordinate);
    const ModelSpec spec = ReadModelText(GimbalModel(coordinate), "gimbal.yaml", &diags);
    ASSERT_FALSE(diags.has_errors()) << diags.FormatAll();
    const std::string text = FormatModelText(spec);
    const ModelSpec back = ReadModelText(text, "gimbal.yaml", &diags);
    ASSERT_FALSE(diags.has_errors()) << diags.FormatAll() << "\n" << text;
    test::ExpectSameSpec(spec, back);
  }
}

TEST(ModelFileCommandedTest, MissingOrBadServoTimeConstantIsAnError) {
  {
    Diagnostics diags;
    ReadModelText(GimbalModel("{mode: commanded}"), "gimbal.yaml", &diags);
    const Diagnostic* d = Find(diags, Severity::kError, "hinges[axis].coordinates.theta3",
                               "needs servo_time_constant");
    ASSERT_NE(d, nullptr) << diags.FormatAll();
    EXPECT_EQ(d->loc.line, kCoordinateLine);
    EXPECT_NE(d->hint.find("servo_time_constant: 0.05 s"), std::string::npos) << d->hint;
  }
  for (const char* bad : {"0 s", "-20 ms"}) {
    Diagnostics diags;
    ReadModelText(GimbalModel(std::string("{mode: commanded, servo_time_constant: ") + bad + "}"),
                  "gimbal.yaml", &diags);
    const Diagnostic* d = Find(diags, Severity::kError, "theta3.servo_time_constant",
                               "servo_time_constant must be positive");
    ASSERT_NE(d, nullptr) << bad << "\n" << diags.FormatAll();
    EXPECT_EQ(d->loc.line, kCoordinateLine);
  }
  {
    Diagnostics diags;  // a rate limit in acceleration mode needs the approach time constant
    ReadModelText(GimbalModel("{mode: commanded, command: acceleration, rate_limit: 1}"),
                  "gimbal.yaml", &diags);
    EXPECT_NE(Find(diags, Severity::kError, "theta3.rate_limit", "needs servo_time_constant"),
              nullptr) << diags.FormatAll();
  }
  {
    Diagnostics diags;  // a servo_time_constant of wrong dimension
    ReadModelText(GimbalModel("{mode: commanded, servo_time_constant: 5 m}"), "gimbal.yaml",
                  &diags);
    EXPECT_NE(Find(diags, Severity::kError, "servo_time_constant", ""), nullptr)
        << diags.FormatAll();
  }
}

TEST(ModelFileCommandedTest, UnknownCommandKindAndStrayServoKeys) {
  {
    Diagnostics diags;
    ReadModelText(GimbalModel("{mode: commanded, command: rates, servo_time_constant: 0.05}"),
                  "gimbal.yaml", &diags);
    const Diagnostic* d = Find(diags, Severity::kError, "theta3.command", "unknown value 'rates'");
    ASSERT_NE(d, nullptr) << diags.FormatAll();
    EXPECT_NE(d->message.find("rate, acceleration"), std::string::npos) << d->message;
    EXPECT_NE(d->hint.find("did you mean 'rate'"), std::string::npos) << d->hint;
  }
  {
    Diagnostics diags;
    ReadModelText(GimbalModel("{mode: comanded, servo_time_constant: 0.05}"), "gimbal.yaml",
                  &diags);
    const Diagnostic* d = Find(diags, Severity::kError, "theta3.mode", "unknown value 'comanded'");
    ASSERT_NE(d, nullptr) << diags.FormatAll();
    EXPECT_NE(d->hint.find("did you mean 'commanded'"), std::string::npos) << d->hint;
  }
  {
    Diagnostics diags;
    ReadModelText(GimbalModel("{mode: free, rate_limit: 1 rad/s}"), "gimbal.yaml", &diags);
    const Diagnostic* d = Find(diags, Severity::kError, "theta3.rate_limit",
                               "'rate_limit' belongs to a commanded coordinate");
    ASSERT_NE(d, nullptr) << diags.FormatAll();
    EXPECT_NE(d->hint.find("mode: commanded"), std::string::npos) << d->hint;
  }
  {
    Diagnostics diags;
    ReadModelText(GimbalModel("{mode: commanded, servo_time_constant: 0.05, rate_limit: -1}"),
                  "gimbal.yaml", &diags);
    EXPECT_NE(Find(diags, Severity::kError, "rate_limit", "must be positive"), nullptr)
        << diags.FormatAll();
  }
}

TEST(ModelFileCommandedTest, CompileChecksSpecsBuiltInCode) {
  Diagnostics diags;
  ModelSpec spec = ReadModelText(GimbalModel("{mode: commanded, servo_time_constant: 0.05}"),
                                 "gimbal.yaml", &diags);
  ASSERT_FALSE(diags.has_errors()) << diags.FormatAll();
  spec.hinges[1].coordinates[2].commanded.servo_time_constant = 0.0;
  EXPECT_EQ(Compile(spec, CompileOptions{}, &diags), nullptr);
  EXPECT_NE(Find(diags, Severity::kError, "theta3.servo_time_constant", "needs servo_time_constant > 0"),
            nullptr) << diags.FormatAll();
}

TEST(ModelFileCommandedTest, CommandNameTypoInAControllerSuggestsTheCommand) {
  Diagnostics diags;
  const std::string tail = R"(controllers:
  - name: steer
    blocks:
      - {name: cmd, type: constant, value: 0.1}
    outputs: {hinge.axis.theta3.rat: cmd}
)";
  EXPECT_EQ(test::CompileModelText(
                GimbalModel("{mode: commanded, servo_time_constant: 0.05}", tail), &diags),
            nullptr);
  const Diagnostic* d = Find(diags, Severity::kError, "outputs.hinge.axis.theta3.rat",
                             "unknown command 'hinge.axis.theta3.rat'");
  ASSERT_NE(d, nullptr) << diags.FormatAll();
  EXPECT_NE(d->hint.find("did you mean 'hinge.axis.theta3.rate'"), std::string::npos) << d->hint;
  // The acceleration command of a rate-commanded coordinate does not exist either.
  Diagnostics diags2;
  const std::string wrong_kind = R"(controllers:
  - name: steer
    blocks:
      - {name: cmd, type: constant, value: 0.1}
    outputs: {hinge.axis.theta3.acceleration: cmd}
)";
  EXPECT_EQ(test::CompileModelText(
                GimbalModel("{mode: commanded, servo_time_constant: 0.05}", wrong_kind), &diags2),
            nullptr);
  d = Find(diags2, Severity::kError, "outputs.hinge.axis.theta3.acceleration", "unknown command");
  ASSERT_NE(d, nullptr) << diags2.FormatAll();
  EXPECT_NE(d->hint.find("hinge.axis.theta3.rate"), std::string::npos) << d->hint;
}

TEST(ModelFileCommandedTest, UndrivenCommandedCoordinateWarns) {
  Diagnostics diags;
  ASSERT_NE(test::CompileModelText(GimbalModel("{mode: commanded, servo_time_constant: 0.05}"),
                                   &diags),
            nullptr)
      << diags.FormatAll();
  const Diagnostic* d = Find(diags, Severity::kWarning, "hinges[axis].coordinates.theta3",
                             "no controller driving hinge.axis.theta3.rate");
  ASSERT_NE(d, nullptr) << diags.FormatAll();
  EXPECT_EQ(d->loc.line, kCoordinateLine);
  Diagnostics driven;
  ASSERT_NE(test::CompileModelText(
                GimbalModel("{mode: commanded, servo_time_constant: 0.05}", kRateController),
                &driven),
            nullptr)
      << driven.FormatAll();
  EXPECT_EQ(Find(driven, Severity::kWarning, "theta3", "no controller driving"), nullptr)
      << driven.FormatAll();
}

// The compiled layout: two auxiliary states named like the other coordinate columns (the value
// position-like, the rate speed-like), a command and two signals for the controllers, and a
// constraint row (a multiplier column) like a prescribed coordinate.
TEST(ModelFileCommandedTest, CompiledStatesCommandsAndSignals) {
  Diagnostics diags;
  const auto model = test::CompileModelText(
      GimbalModel("{mode: commanded, initial: 0.25, rate: -0.5, servo_time_constant: 0.05}",
                  kRateController),
      &diags);
  ASSERT_NE(model, nullptr) << diags.FormatAll();
  const std::vector<std::string> names = model->state_names();
  const int aux = model->aux_state_offset();
  ASSERT_EQ(model->num_aux_states(), 2);
  EXPECT_EQ(names[aux], "hinge.axis.theta3");
  EXPECT_EQ(names[aux + 1], "hinge.axis.theta3_dot");
  EXPECT_FALSE(model->aux_state_is_speed(0));
  EXPECT_TRUE(model->aux_state_is_speed(1));
  EXPECT_EQ(model->initial_state()(aux), 0.25);
  EXPECT_EQ(model->initial_state()(aux + 1), -0.5);
  EXPECT_EQ(model->control_state_offset(), aux + 2);
  const auto& commands = model->control_command_names();
  EXPECT_NE(std::find(commands.begin(), commands.end(), "hinge.axis.theta3.rate"), commands.end());
  const auto& signals = model->control_signal_names();
  EXPECT_NE(std::find(signals.begin(), signals.end(), "hinge.axis.theta3"), signals.end());
  EXPECT_NE(std::find(signals.begin(), signals.end(), "hinge.axis.theta3_dot"), signals.end());
  // 6 free coordinates of `float` and 0 of `axis` in the state; 6 constrained rows of `axis`.
  EXPECT_EQ(model->num_independent_speeds(), 6);
  EXPECT_EQ(model->num_constraints(), 6);
  EXPECT_EQ(model->hinge(1).constrained_coords.size(), 6u);
}

}  // namespace
}  // namespace flexdyn::io
