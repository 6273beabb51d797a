// Tests of core/io/model_file_environment.cc: the model-file sections sensors:, loads: and
// environment: (docs/model-format.md), read through io::ReadModelText, written back by
// io::FormatModelText, and compiled by Compile (core/model/compile_environment.cc).
// References: the SI values below are converted by hand from the units written in the text
// (7000 km = 7e6 m, 90 deg = pi/2 rad, ...); the expected diagnostics (line, field, message) are
// read off the test text, not off the reader's output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "core/io/model_file.h"
#include "core/model/model.h"
#include "model_spec_compare.h"

namespace flexdyn::io {
namespace {

const char* kHeader = R"(flexdyn_model: 1
name: env
bodies:
  - name: hub
    mass: 100
    inertia: {xx: 10, yy: 12, zz: 8}
  - name: panel
    mass: 5
    inertia: {xx: 1, yy: 1, zz: 1}
    flexible:
      modes: 2
      modal_integrals:
        a: [[0.1, 0], [0, 0.2], [0, 0]]
        d0: [[0, 0], [0, 0], [0.1, 0.1]]
      stiffness: {frequencies_hz: [1, 2]}
hinges:
  - name: h1
    p: {body: inertial}
    q: {body: hub}
    type: free
  - name: h2
    p: {body: hub, position: [1, 0, 0]}
    q: {body: panel}
    type: fixed
)";

const char* kSections = R"(sensors:
  - name: imu
    body: hub
    position: [0.1, 20 cm, 0]
    misalignment: {sequence: "123", angles: [0, 0, 90 deg]}
    relative_to: tip
    boresight: [0, 2, 0]
  - name: tip
    body: panel
    position: [2, 0, 0]
    modal_translation: [[0, 0], [1, 0], [0, 1]]
    modal_rotation: [[0, 0], [0, 0], [0.5, 0]]
loads:
  - name: jet
    sensor: tip
    frame: inertial
    force: [1 kN, {type: step, time: 2 s, before: 0, after: 3 N}, {type: ramp, value0: 1, rate: 2}]
    torque: [{type: pulse_train, amplitude: 2 N m, start: 1 s, width: 100 ms, period: 1 s, count: 5},
             {type: sinusoid, amplitude: 0.5, frequency: 1 Hz},
             {type: table, table: [[0, 0], [1 s, 1 N m], [2, 0]]}]
  - name: wheel_drag
    sensor: imu
    torque: [0, 0, -0.01]
environment:
  central_body:
    mu: 3.986004418e14
    orbit: {type: circular, radius: 7000 km, inclination: 90 deg, raan: 10 deg, arg_latitude: 0.5}
)";

ModelSpec Read(const std::string& text, Diagnostics* diags) {
  return ReadModelText(text, "env.yaml", diags);
}

TEST(ModelFileEnvironment, ReadsSensorsLoadsAndEnvironmentInSI) {
  Diagnostics diags;
  const ModelSpec spec = Read(std::string(kHeader) + kSections, &diags);
  ASSERT_FALSE(diags.has_errors()) << diags.FormatAll();
  ASSERT_EQ(spec.sensors.size(), 2u);
  EXPECT_EQ(spec.sensors[0].name, "imu");
  EXPECT_EQ(spec.sensors[0].point.body, "hub");
  EXPECT_NEAR(spec.sensors[0].point.position_B.y(), 0.2, 1e-15);
  // R_z(90 deg): sensor x is body y.
  EXPECT_NEAR(spec.sensors[0].point.R_BP0(1, 0), 1.0, 1e-15);
  EXPECT_EQ(spec.sensors[1].point.modal_translation.cols(), 2);
  EXPECT_EQ(spec.sensors[1].point.modal_rotation(2, 0), 0.5);
  ASSERT_EQ(spec.loads.size(), 2u);
  const LoadSpec& jet = spec.loads[0];
  EXPECT_EQ(jet.sensor, "tip");
  EXPECT_EQ(jet.frame, LoadSpec::Frame::kInertial);
  EXPECT_EQ(jet.force[0].kind, LoadFunctionSpec::Kind::kConstant);
  EXPECT_EQ(jet.force[0].value, 1000.0);
  EXPECT_EQ(jet.force[1].kind, LoadFunctionSpec::Kind::kStep);
  EXPECT_EQ(jet.force[1].after, 3.0);
  EXPECT_EQ(jet.force[2].function.kind, TimeFunctionSpec::Kind::kConstantRate);
  EXPECT_EQ(jet.force[2].function.rate, 2.0);
  EXPECT_EQ(jet.torque[0].kind, LoadFunctionSpec::Kind::kPulseTrain);
  EXPECT_NEAR(jet.torque[0].width, 0.1, 1e-15);
  EXPECT_EQ(jet.torque[0].count, 5);
  EXPECT_NEAR(jet.torque[1].function.frequency, 2.0 * M_PI, 1e-14);  // 1 Hz = 2 pi rad/s
  EXPECT_EQ(jet.torque[2].function.table_value.size(), 3u);
  EXPECT_EQ(spec.loads[1].frame, LoadSpec::Frame::kBody);
  ASSERT_TRUE(spec.environment.central_body.has_value());
  EXPECT_FALSE(spec.environment.uniform_gravity_N.has_value());
  EXPECT_EQ(spec.environment.central_body->orbit.radius, 7.0e6);
  EXPECT_NEAR(spec.environment.central_body->orbit.inclination, M_PI / 2, 1e-15);
  EXPECT_NEAR(spec.environment.central_body->orbit.raan, M_PI / 18, 1e-15);
  EXPECT_EQ(spec.environment.central_body->orbit.arg_latitude0, 0.5);

  Diagnostics compile_diags;
  auto model = Compile(spec, CompileOptions{}, &compile_diags);
  ASSERT_TRUE(model) << compile_diags.FormatAll();
  EXPECT_EQ(model->num_sensors(), 2);
  EXPECT_EQ(model->sensor(1).point.body, 1);
  EXPECT_EQ(model->sensor(0).relative_to, 1);
  EXPECT_EQ(model->sensor(0).boresight_R, Eigen::Vector3d(0, 1, 0));  // normalized
  EXPECT_EQ(model->sensor(1).relative_to, -1);
  EXPECT_EQ(model->loads().size(), 2u);
  EXPECT_EQ(model->loads()[0].sensor, 1);
  EXPECT_TRUE(model->environment().central_body);
  EXPECT_NEAR(model->environment().mean_motion, std::sqrt(3.986004418e14 / 3.43e20), 1e-15);
  // Load functions evaluate as written.
  EXPECT_EQ(model->loads()[0].force[1].Value(1.0), 0.0);
  EXPECT_EQ(model->loads()[0].force[1].Value(2.5), 3.0);
  EXPECT_EQ(model->loads()[0].torque[0].Value(3.05), 2.0);
  EXPECT_EQ(model->loads()[0].torque[0].Value(3.2), 0.0);
}

TEST(ModelFileEnvironment, RoundTripThroughFormatModelText) {
  const char* kKeplerian = R"(sensors:
  - {name: st, body: hub, euler_sequence: "321"}
environment:
  central_body:
    radius: 6371 km
    orbit: {type: keplerian, semi_major_axis: 8000 km, eccentricity: 0.2, inclination: 30 deg,
            raan: 40 deg, arg_periapsis: 50 deg, true_anomaly: 60 deg}
  solar_pressure: {sun_direction: [0, 1, 0], shadow: cylindrical, sun_distance: 1.5e11 m}
)";
  for (const char* extra : {kSections, "environment:\n  uniform_gravity: [0, 0, -9.81]\n", kKeplerian}) {
    Diagnostics diags;
    const ModelSpec spec = Read(std::string(kHeader) + extra, &diags);
    ASSERT_FALSE(diags.has_errors()) << diags.FormatAll();
    const std::string text = FormatModelText(spec);
    Diagnostics diags2;
    const ModelSpec back = Read(text, &diags2);
    ASSERT_FALSE(diags2.has_errors()) << diags2.FormatAll() << "\n" << text;
    ASSERT_EQ(back.sensors.size(), spec.sensors.size());
    for (size_t i = 0; i < spec.sensors.size(); ++i) {
      const HingePointSpec& a = spec.sensors[i].point;
      const HingePointSpec& b = back.sensors[i].point;
      EXPECT_EQ(back.sensors[i].name, spec.sensors[i].name);
      EXPECT_EQ(b.body, a.body);
      EXPECT_EQ(b.position_B, a.position_B);
      EXPECT_EQ(b.R_BP0, a.R_BP0);
      EXPECT_EQ(b.modal_translation, a.modal_translation);
      EXPECT_EQ(b.modal_rotation, a.modal_rotation);
      EXPECT_EQ(b.fe_node, a.fe_node);
      EXPECT_EQ(back.sensors[i].relative_to, spec.sensors[i].relative_to);
      EXPECT_EQ(back.sensors[i].boresight_R, spec.sensors[i].boresight_R);
      EXPECT_EQ(back.sensors[i].euler_sequence, spec.sensors[i].euler_sequence);
    }
    ASSERT_EQ(back.loads.size(), spec.loads.size());
    for (size_t i = 0; i < spec.loads.size(); ++i) {
      const LoadSpec& a = spec.loads[i];
      const LoadSpec& b = back.loads[i];
      EXPECT_EQ(b.name, a.name);
      EXPECT_EQ(b.sensor, a.sensor);
      EXPECT_EQ(b.frame, a.frame);
      for (int c = 0; c < 3; ++c) {
        for (const auto* pair : {&a.force, &a.torque}) {
          const LoadFunctionSpec& x = (*pair)[c];
          const LoadFunctionSpec& y = pair == &a.force ? b.force[c] : b.torque[c];
          test::ExpectSameLoadFunction(a.name, x, y);
        }
      }
    }
    EXPECT_EQ(back.environment.uniform_gravity_N.has_value(),
              spec.environment.uniform_gravity_N.has_value());
    if (spec.environment.uniform_gravity_N) {
      EXPECT_EQ(*back.environment.uniform_gravity_N, *spec.environment.uniform_gravity_N);
    }
    ASSERT_EQ(back.environment.central_body.has_value(), spec.environment.central_body.has_value());
    if (spec.environment.central_body) {
      const CentralBodySpec& a = *spec.environment.central_body;
      const CentralBodySpec& b = *back.environment.central_body;
      EXPECT_EQ(b.mu, a.mu);
      EXPECT_EQ(b.orbit.radius, a.orbit.radius);
      EXPECT_EQ(b.orbit.inclination, a.orbit.inclination);
      EXPECT_EQ(b.orbit.raan, a.orbit.raan);
      EXPECT_EQ(b.orbit.arg_latitude0, a.orbit.arg_latitude0);
      EXPECT_EQ(b.radius, a.radius);
      EXPECT_EQ(b.orbit.type, a.orbit.type);
      EXPECT_EQ(b.orbit.semi_major_axis, a.orbit.semi_major_axis);
      EXPECT_EQ(b.orbit.eccentricity, a.orbit.eccentricity);
      EXPECT_EQ(b.orbit.arg_periapsis, a.orbit.arg_periapsis);
      EXPECT_EQ(b.orbit.true_anomaly0, a.orbit.true_anomaly0);
    }
    ASSERT_EQ(back.environment.solar_pressure.has_value(),
              spec.environment.solar_pressure.has_value());
    if (spec.environment.solar_pressure) {
      EXPECT_EQ(back.environment.solar_pressure->shadow, spec.environment.solar_pressure->shadow);
      EXPECT_EQ(back.environment.solar_pressure->sun_distance,
                spec.environment.solar_pressure->sun_distance);
    }
  }
}

struct ExpectedError {
  int line;
  std::string field;
  std::string message;
  std::string hint;
};

void ExpectErrors(const std::string& sections, const std::vector<ExpectedError>& expected) {
  Diagnostics diags;
  Read(std::string(kHeader) + sections, &diags);
  const int header_lines = static_cast<int>(std::count(kHeader, kHeader + std::strlen(kHeader), '\n'));
  for (const ExpectedError& e : expected) {
    bool found = false;
    for (const Diagnostic& d : diags.items()) {
      if (d.severity != Severity::kError || d.loc.line != header_lines + e.line ||
          d.field != e.field || d.message.find(e.message) == std::string::npos)
        continue;
      EXPECT_NE(d.hint.find(e.hint), std::string::npos) << Diagnostics::Format(d);
      found = true;
    }
    EXPECT_TRUE(found) << "no error at section line " << e.line << " " << e.field << ": "
                       << e.message << "\namong:\n" << diags.FormatAll();
  }
}

TEST(ModelFileEnvironment, DiagnosticsNameLineFieldAndFix) {
  ExpectErrors(R"(sensors:
  - name: imu
    body: hubb
    positon: [0, 0, 0]
loads:
  - name: jet
    sensor: imuu
    torque: [1 N, 0, {type: pulse_train, amplitude: 1, widht: 1}]
    frame: sensor
enviroment:
  uniform_gravity: [0, 0, -9.81]
)",
               {
                   {3, "sensors[imu].body", "unknown body 'hubb'", "did you mean 'hub'?"},
                   {4, "sensors[imu].positon", "unknown key 'positon' in a sensor",
                    "did you mean 'position'?"},
                   {7, "loads[jet].sensor", "unknown sensor 'imuu'", "did you mean 'imu'?"},
                   {8, "loads[jet].torque[0]", "unit 'N' is force", ""},
                   {8, "loads[jet].torque[2].widht", "unknown key 'widht' in a load component",
                    "did you mean 'width'?"},
                   {9, "loads[jet].frame", "unknown value 'sensor'", ""},
                   {10, "enviroment", "unknown key 'enviroment' in the top level",
                    "did you mean 'environment'?"},
               });
  ExpectErrors(R"(sensors:
  - name: s1
    body: inertial
  - name: s2
    body: hub
    fe_node: 3
    relative_to: s3
environment:
  uniform_gravity: [0, 0, -9.81]
  central_body: {orbit: {type: elliptic, radius: -1}}
)",
               {
                   {3, "sensors[s1].body", "a sensor must be on a body", ""},
                   {6, "sensors[s2].fe_node", "body 'hub' is not flexible", ""},
                   {7, "sensors[s2].relative_to", "unknown sensor 's3'", "did you mean"},
                   {10, "environment.central_body.orbit.type", "unknown value 'elliptic'", ""},
                   {10, "environment.central_body.orbit.radius", "radius must be positive", ""},
                   {8, "environment", "give either uniform_gravity or central_body", ""},
               });
  ExpectErrors(R"(environment:
  central_body:
    radius: -5 km
    orbit: {type: keplerian, radius: 7000 km, semi_major_axis: 7000 km, eccentricity: 1.2}
  solar_pressure: {sun_direction: [1, 0, 0], shadow: penumbral}
  atmosphere: {density: 1e-12, body_radius: 6378 km}
)",
               {
                   {3, "environment.central_body.radius", "radius must be positive", "6378.137 km"},
                   {4, "environment.central_body.orbit.radius",
                    "radius does not belong to a keplerian orbit", "semi_major_axis"},
                   {4, "environment.central_body.orbit.eccentricity",
                    "eccentricity must be in [0, 1)", "elliptic"},
                   {5, "environment.solar_pressure.shadow", "unknown value 'penumbral'", ""},
                   {6, "environment.atmosphere.body_radius", "moved to central_body.radius",
                    "central_body"},
               });
}

TEST(ModelFileEnvironment, DuplicateNamesAreErrors) {
  ExpectErrors(R"(sensors:
  - {name: a, body: hub}
  - {name: a, body: hub}
loads:
  - {name: l, sensor: a, torque: [0, 0, 1]}
  - {name: l, sensor: a, force: [1, 0, 0]}
)",
               {
                   {3, "sensors[a].name", "duplicate sensor name 'a'", ""},
                   {6, "loads[l].name", "duplicate load name 'l'", ""},
               });
}

}  // namespace
}  // namespace flexdyn::io
