// io::SectionFields: every field's getter and setter address the spec member the model file
// reads (checked by writing a value through the descriptor and reading the model text back; for
// the function fields with the specs' exact equality), the function parameters convert units
// as the reader does, previews sample the core's evaluators,
// typed text is converted exactly as the reader converts it, ranges reject what the reader
// rejects, every key is documented in docs/model-format.md, and diagnostics paths resolve.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/io/function_fields.h"
#include "core/io/model_file.h"
#include "core/io/spec_fields.h"
#include "core/model/function_samples.h"
#include "core/model/load_function.h"
#include "core/model/time_function.h"
#include "test_paths.h"

namespace flexdyn::io {
namespace {

ModelSpec Sample(const std::string& name) {
  Diagnostics d;
  ModelSpec spec = ReadModelFile(test::SourcePath("samples/" + name), &d);
  EXPECT_FALSE(d.has_errors()) << d.FormatAll();
  return spec;
}

TEST(SpecFields, TypedTextIsConvertedLikeTheReader) {
  const FieldDescriptor* speed = FindField(SpecSection::kWheel, "initial_speed");
  ASSERT_NE(speed, nullptr);
  FieldValue v;
  std::string error, hint;
  ASSERT_TRUE(ParseFieldText(*speed, "120 rpm", &v, &error, &hint)) << error;
  EXPECT_DOUBLE_EQ(std::get<double>(v), 4.0 * M_PI);
  double reader = 0;
  ASSERT_TRUE(ParseQuantity("120 rpm", kAngularRate, &reader, &error, &hint));
  EXPECT_EQ(std::get<double>(v), reader);
  // Wrong dimension: the reader's message.
  EXPECT_FALSE(ParseFieldText(*speed, "3 kg", &v, &error, &hint));
  std::string reader_error, reader_hint;
  EXPECT_FALSE(ParseQuantity("3 kg", kAngularRate, &reader, &reader_error, &reader_hint));
  EXPECT_EQ(error, reader_error);
  EXPECT_EQ(hint, reader_hint);
  // Ranges.
  const FieldDescriptor* mass = FindField(SpecSection::kBody, "mass");
  EXPECT_FALSE(ParseFieldText(*mass, "0", &v, &error, &hint));
  EXPECT_NE(error.find("must be > 0"), std::string::npos) << error;
  EXPECT_TRUE(ParseFieldText(*mass, "2.5 g", &v, &error, &hint));
  EXPECT_DOUBLE_EQ(std::get<double>(v), 0.0025);
  const FieldDescriptor* rtol = FindField(SpecSection::kSimulation, "rtol");
  EXPECT_FALSE(ParseFieldText(*rtol, "2", &v, &error, &hint));
}

// Setting each scalar field of a sample to a new value through its descriptor changes the
// model text (the writer sees it) and the file read back holds the value: the descriptor
// addresses what the file stores.
TEST(SpecFields, SettersReachTheFile) {
  ModelSpec base = Sample("three_axis_slew.yaml");
  SurfaceSpec plate;  // the sample has no surfaces, solar pressure or atmosphere: add them
  plate.name = "plate";
  plate.sensor = "st";
  plate.area = 2.0;
  plate.specular = 0.2;
  base.surfaces.push_back(plate);
  base.environment.solar_pressure = SolarPressureSpec{};
  base.environment.atmosphere = AtmosphereSpec{};
  base.environment.atmosphere->density0 = 1e-12;
  const std::string base_text = FormatModelText(base);
  int checked = 0;
  for (SpecSection section : {SpecSection::kSimulation, SpecSection::kEnvironment, SpecSection::kBody,
                              SpecSection::kHinge, SpecSection::kSensor, SpecSection::kWheel,
                              SpecSection::kSurface}) {
    for (const FieldDescriptor& f : SectionFields(section)) {
      if (f.kind != FieldKind::kQuantity && f.kind != FieldKind::kNumber) continue;
      const int index = section == SpecSection::kSimulation || section == SpecSection::kEnvironment ? -1 : 0;
      ModelSpec spec = base;
      if (f.applies && !f.applies(spec, index)) continue;
      const double old_value = std::get<double>(f.get(spec, index));
      const double new_value = old_value == 0 ? 0.125 : old_value * 0.5;
      f.set(&spec, index, new_value);
      EXPECT_EQ(std::get<double>(f.get(spec, index)), new_value) << f.key;
      const std::string text = FormatModelText(spec);
      EXPECT_TRUE(text != base_text) << SectionKey(section) << "." << f.key;
      Diagnostics d;
      const ModelSpec back = ReadModelText(text, "mem.yaml", &d);
      if (d.has_errors()) continue;  // e.g. a value the reader rejects in combination
      EXPECT_EQ(std::get<double>(f.get(back, index)), new_value) << f.key;
      ++checked;
    }
  }
  EXPECT_GT(checked, 40);
}

TEST(SpecFields, EveryKeyIsDocumented) {
  std::ifstream in(test::SourcePath("docs/model-format.md"));
  std::stringstream doc;
  doc << in.rdbuf();
  for (SpecSection section : {SpecSection::kModel, SpecSection::kSimulation, SpecSection::kEnvironment,
                              SpecSection::kBody, SpecSection::kHinge, SpecSection::kSensor,
                              SpecSection::kWheel, SpecSection::kLoad, SpecSection::kSurface,
                              SpecSection::kGeometry}) {
    for (const FieldDescriptor& f : SectionFields(section)) {
      const std::string head = f.key.substr(0, f.key.find_first_of(".["));
      // As `key` in a table, or as `key: ...` in an example cell.
      EXPECT_TRUE(doc.str().find("`" + head + "`") != std::string::npos ||
                  doc.str().find("`" + head + ":") != std::string::npos)
          << f.key;
      EXPECT_FALSE(f.help.empty()) << f.key;
      EXPECT_FALSE(f.label.empty()) << f.key;
    }
  }
}

// Function-valued fields: a new function set through the descriptor is in the model text, and
// the file read back holds exactly that function (compared with the specs' exact equality).
void ExpectFunctionReachesTheFile(const ModelSpec& base, SpecSection section, int index,
                                  const std::string& key, const FieldValue& value) {
  const FieldDescriptor* f = FindField(section, key);
  ASSERT_NE(f, nullptr) << key;
  ModelSpec spec = base;
  ASSERT_TRUE(!f->applies || f->applies(spec, index)) << key;
  ASSERT_FALSE(f->get(spec, index) == value) << key << ": pick a value the sample does not have";
  f->set(&spec, index, value);
  EXPECT_TRUE(f->get(spec, index) == value) << key;
  const std::string text = FormatModelText(spec);
  EXPECT_NE(text, FormatModelText(base)) << key;
  Diagnostics d;
  const ModelSpec back = ReadModelText(text, "mem.yaml", &d);
  ASSERT_FALSE(d.has_errors()) << d.FormatAll();
  EXPECT_TRUE(f->get(back, index) == value) << key << ": read back " << FormatFieldValue(*f, f->get(back, index));
}

TEST(SpecFields, FunctionFieldsReachTheFile) {
  // A wheel's motor torque: a step becomes a pulse train.
  LoadFunctionSpec pulses;
  pulses.kind = LoadFunctionSpec::Kind::kPulseTrain;
  pulses.amplitude = 0.03;
  pulses.start = 5.0;
  pulses.width = 2.5;
  pulses.period = 10.0;
  pulses.count = 4;
  ExpectFunctionReachesTheFile(Sample("reaction_wheel_bus.yaml"), SpecSection::kWheel, 0, "torque",
                               pulses);
  // Prescribed gimbal motion: the sinusoid's amplitude, and a table.
  const ModelSpec antenna = Sample("gimballed_antenna.yaml");
  int hinge = -1;
  for (int i = 0; i < static_cast<int>(antenna.hinges.size()); ++i)
    if (antenna.hinges[i].coordinates[0].mode == CoordinateMode::kPrescribed) hinge = i;
  ASSERT_GE(hinge, 0);
  FieldValue sinusoid = antenna.hinges[hinge].coordinates[0].prescribed;
  ASSERT_EQ(FunctionType(sinusoid), "sinusoid");
  std::get<TimeFunctionSpec>(sinusoid).amplitude = 5.0 * M_PI / 180.0;
  ExpectFunctionReachesTheFile(antenna, SpecSection::kHinge, hinge, "coordinates.theta1.prescribed",
                               sinusoid);
  FieldValue table = TimeFunctionSpec{};
  ASSERT_TRUE(SetFunctionType(&table, "table"));
  std::string error;
  ASSERT_TRUE(ParseFunctionList("0, 0; 10 s, 5 deg; 20, 0.25", kAngle, &table, &error)) << error;
  EXPECT_EQ(std::get<TimeFunctionSpec>(table).table_value[1], 5.0 * M_PI / 180.0);
  ExpectFunctionReachesTheFile(antenna, SpecSection::kHinge, hinge, "coordinates.theta1.prescribed",
                               table);
  // A type switched in an editor keeps the old type's parameters in memory (to switch back);
  // the file holds the new type's keys only.
  FieldValue switched = sinusoid;
  ASSERT_TRUE(SetFunctionType(&switched, "table"));
  ASSERT_TRUE(ParseFunctionList("0, 0; 10 s, 5 deg; 20, 0.25", kAngle, &switched, &error)) << error;
  EXPECT_FALSE(switched == table);
  const FieldDescriptor* prescribed = FindField(SpecSection::kHinge, "coordinates.theta1.prescribed");
  ModelSpec edited = antenna;
  prescribed->set(&edited, hinge, switched);
  Diagnostics d0;
  const ModelSpec edited_back = ReadModelText(FormatModelText(edited), "mem.yaml", &d0);
  ASSERT_FALSE(d0.has_errors()) << d0.FormatAll();
  EXPECT_TRUE(prescribed->get(edited_back, hinge) == table);
  EXPECT_EQ(FormatFieldValue(*prescribed, switched), FormatFieldValue(*prescribed, table));
  // Load components, and the load's other fields.
  const ModelSpec loads = Sample("hub_appendage_loads.yaml");
  for (const char* key : {"force[x]", "force[z]", "torque[y]"}) {
    FieldValue ramp = LoadFunctionSpec{};
    ASSERT_TRUE(SetFunctionType(&ramp, "ramp"));
    std::get<LoadFunctionSpec>(ramp).function.value0 = 0.5;
    std::get<LoadFunctionSpec>(ramp).function.rate = -0.125;
    ExpectFunctionReachesTheFile(loads, SpecSection::kLoad, 1, key, ramp);
  }
  FieldValue constant = LoadFunctionSpec{};
  std::get<LoadFunctionSpec>(constant).value = 2.0;
  ExpectFunctionReachesTheFile(loads, SpecSection::kLoad, 0, "torque[x]", constant);
  ModelSpec spec = loads;
  FindField(SpecSection::kLoad, "frame")->set(&spec, 0, std::string("body"));
  FindField(SpecSection::kLoad, "sensor")->set(&spec, 0, std::string("boom_tip"));
  Diagnostics d;
  const ModelSpec back = ReadModelText(FormatModelText(spec), "mem.yaml", &d);
  ASSERT_FALSE(d.has_errors()) << d.FormatAll();
  EXPECT_EQ(back.loads[0].frame, LoadSpec::Frame::kBody);
  EXPECT_EQ(back.loads[0].sensor, "boom_tip");
  EXPECT_EQ(FieldChoices(*FindField(SpecSection::kLoad, "sensor"), back).size(), back.sensors.size());
}

TEST(SpecFields, FunctionEqualityIsExact) {
  TimeFunctionSpec a;
  a.kind = TimeFunctionSpec::Kind::kTable;
  a.table_time = {0.0, 1.0};
  a.table_value = {0.0, 0.1};
  TimeFunctionSpec b = a;
  b.loc.line = 7;  // where it was read is not part of the value
  EXPECT_TRUE(FieldValue(a) == FieldValue(b));
  b.table_value[1] = std::nextafter(0.1, 1.0);
  EXPECT_FALSE(FieldValue(a) == FieldValue(b));
  LoadFunctionSpec l, m;
  l.kind = m.kind = LoadFunctionSpec::Kind::kTimeFunction;
  l.function = a;
  m.function = a;
  EXPECT_TRUE(FieldValue(l) == FieldValue(m));
  m.function.kind = TimeFunctionSpec::Kind::kPolynomial;
  EXPECT_FALSE(FieldValue(l) == FieldValue(m));
  EXPECT_FALSE(FieldValue(l) == FieldValue(a));  // different alternatives
}

// The parameter descriptions: each scalar parameter's text is converted like the reader's key
// (units), each type's parameters round-trip through get/set, and list text follows the
// reader's rules.
TEST(SpecFields, FunctionParametersAndLists) {
  FieldValue v = LoadFunctionSpec{};
  for (const std::string& type : FunctionTypes(FieldKind::kLoadFunction)) {
    ASSERT_TRUE(SetFunctionType(&v, type));
    EXPECT_EQ(FunctionType(v), type);
    for (const FunctionParameter& p : FunctionParameters(type, kTorque)) {
      p.set(&v, 3.0);
      EXPECT_EQ(p.get(v), 3.0) << type << "." << p.field.key;
      EXPECT_FALSE(p.field.help.empty());
    }
  }
  EXPECT_FALSE(SetFunctionType(&v, "spin_up"));  // not a load type
  const std::vector<FunctionParameter> sinusoid = FunctionParameters("sinusoid", kAngle);
  ASSERT_EQ(sinusoid.size(), 4u);
  FieldValue parsed;
  std::string error, hint;
  ASSERT_TRUE(ParseFieldText(sinusoid[2].field, "0.5 Hz", &parsed, &error, &hint)) << error;
  EXPECT_DOUBLE_EQ(std::get<double>(parsed), M_PI);
  ASSERT_TRUE(ParseFieldText(sinusoid[1].field, "5 deg", &parsed, &error, &hint)) << error;
  EXPECT_DOUBLE_EQ(std::get<double>(parsed), 5.0 * M_PI / 180.0);
  EXPECT_FALSE(ParseFieldText(sinusoid[1].field, "5 N", &parsed, &error, &hint));
  const std::vector<FunctionParameter> pulse = FunctionParameters("pulse_train", kForce);
  EXPECT_FALSE(ParseFieldText(pulse[2].field, "0", &parsed, &error, &hint));  // width > 0

  FieldValue poly = TimeFunctionSpec{};
  ASSERT_TRUE(SetFunctionType(&poly, "polynomial"));
  EXPECT_EQ(FormatFunctionList(poly), "0");  // never an empty list the reader would reject
  ASSERT_TRUE(ParseFunctionList("0, 1 deg/s, 0.1 deg/s^2", kAngle, &poly, &error)) << error;
  EXPECT_EQ(std::get<TimeFunctionSpec>(poly).coefficients.size(), 3u);
  EXPECT_DOUBLE_EQ(std::get<TimeFunctionSpec>(poly).coefficients[2], 0.1 * M_PI / 180.0);
  EXPECT_FALSE(ParseFunctionList("0, 1 deg", kAngle, &poly, &error));  // c1 is per s
  EXPECT_NE(error.find("c1"), std::string::npos) << error;
  EXPECT_FALSE(ParseFunctionList("", kAngle, &poly, &error));
  const std::string text = FormatFunctionList(poly);
  FieldValue again = poly;
  std::get<TimeFunctionSpec>(again).coefficients.clear();
  ASSERT_TRUE(ParseFunctionList(text, kAngle, &again, &error)) << error;
  EXPECT_TRUE(again == poly);  // shortest exact numbers read back exactly

  FieldValue table = LoadFunctionSpec{};
  ASSERT_TRUE(SetFunctionType(&table, "table"));
  EXPECT_FALSE(ParseFunctionList("0, 1", kForce, &table, &error));
  EXPECT_NE(error.find("at least 2 rows"), std::string::npos) << error;
  EXPECT_FALSE(ParseFunctionList("0, 1; 0, 2", kForce, &table, &error));
  EXPECT_NE(error.find("increase strictly"), std::string::npos) << error;
  EXPECT_FALSE(ParseFunctionList("0, 1; 1 s 2", kForce, &table, &error));
}

// Previews sample through the core's evaluators; an inconsistent function is a message.
TEST(SpecFields, FunctionSamplesAreTheEvaluatorsValues) {
  LoadFunctionSpec step;
  step.kind = LoadFunctionSpec::Kind::kStep;
  step.time = 2.5;
  step.after = 1.0;
  const FunctionSamples s = SampleLoadFunction(step, 0.0, 10.0, 11);
  ASSERT_TRUE(s.ok()) << s.error;
  ASSERT_EQ(s.t.size(), 13u);  // 11 even samples and both sides of the jump
  const LoadFunction f(step);
  for (size_t i = 0; i < s.t.size(); ++i) {
    EXPECT_EQ(s.value[i], f.Value(s.t[i]));
    if (i > 0) {
      EXPECT_LT(s.t[i - 1], s.t[i]);
    }
  }
  EXPECT_EQ(s.value[3], 0.0);  // just below t = 2.5
  EXPECT_EQ(s.t[4], 2.5);
  EXPECT_EQ(s.value[4], 1.0);

  LoadFunctionSpec pulse;
  pulse.kind = LoadFunctionSpec::Kind::kPulseTrain;
  pulse.width = 3.0;
  pulse.period = 2.0;
  const FunctionSamples bad = SampleLoadFunction(pulse, 0.0, 10.0, 50);
  EXPECT_FALSE(bad.ok());
  EXPECT_TRUE(bad.t.empty());
  try {
    LoadFunction unused(pulse);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(bad.error, e.what());
  }

  TimeFunctionSpec spin;
  spin.kind = TimeFunctionSpec::Kind::kSpinUp;
  spin.final_rate = 0.5;
  spin.duration = 4.0;
  const FunctionSamples m = SampleTimeFunction(spin, 0.0, 8.0, 33);
  ASSERT_TRUE(m.ok());
  ASSERT_EQ(m.t.size(), 33u);
  EXPECT_EQ(m.t.back(), 8.0);
  for (size_t i = 0; i < m.t.size(); ++i) EXPECT_EQ(m.value[i], TimeFunction(spin).Value(m.t[i]));
  spin.duration = 0.0;
  EXPECT_EQ(SampleTimeFunction(spin, 0.0, 8.0, 33).error, "spin_up: duration must be positive");
}

TEST(SpecFields, HingeTypesMatchTheFileShorthand) {
  const ModelSpec spec = Sample("dual_spin_damper.yaml");
  EXPECT_EQ(HingeTypeName(spec.hinges[0]), "free");
  EXPECT_EQ(HingeTypeName(spec.hinges[1]), "prismatic x");
  HingeSpec h;
  h.sequence = kinematics::EulerSequence::k321;
  ASSERT_TRUE(SetHingeType(&h, "revolute 1"));  // 321: the rotation about axis 1 is theta3
  EXPECT_EQ(h.coordinates[2].mode, CoordinateMode::kFree);
  EXPECT_EQ(h.coordinates[0].mode, CoordinateMode::kLocked);
  EXPECT_EQ(HingeTypeName(h), "revolute 1");
  h.sequence = kinematics::EulerSequence::k121;
  EXPECT_FALSE(SetHingeType(&h, "revolute 3"));  // 121 has no rotation about z
}

TEST(SpecFields, DiagnosticPathsResolve) {
  const ModelSpec spec = Sample("dual_spin_damper.yaml");
  SpecItem item;
  std::string key;
  ASSERT_TRUE(ResolveFieldPath(spec, "bodies[damper].inertia", &item, &key));
  EXPECT_EQ(item, (SpecItem{SpecSection::kBody, 1}));
  EXPECT_EQ(key, "inertia");
  ASSERT_TRUE(ResolveFieldPath(spec, "hinges[1].q.body", &item, &key));
  EXPECT_EQ(item, (SpecItem{SpecSection::kHinge, 1}));
  EXPECT_EQ(key, "q.body");
  ASSERT_TRUE(ResolveFieldPath(spec, "simulation.t_end", &item, &key));
  EXPECT_EQ(item.section, SpecSection::kSimulation);
  EXPECT_EQ(key, "t_end");
  EXPECT_FALSE(ResolveFieldPath(spec, "bodies[nope].mass", &item, &key));
}

}  // namespace
}  // namespace flexdyn::io
