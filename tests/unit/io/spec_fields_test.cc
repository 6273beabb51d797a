// io::SectionFields: every field's getter and setter address the spec member the model file
// reads (checked by writing a value through the descriptor and reading the model text back; for
// the function fields with the specs' exact equality), the function parameters convert units
// as the reader does, previews sample the core's evaluators,
// typed text is converted exactly as the reader converts it, ranges reject what the reader
// rejects, every key is documented in docs/model-format.md, and diagnostics paths resolve.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "core/io/function_fields.h"
#include "core/io/model_file.h"
#include "core/io/spec_field_parse.h"
#include "core/io/spec_fields.h"
#include "core/model/function_samples.h"
#include "core/model/spec_edit.h"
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
                              SpecSection::kGeometry, SpecSection::kController,
                              SpecSection::kControllerBlock, SpecSection::kThermal}) {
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

// initial_attitude / initial_rates of a quaternion hinge (docs/model-format.md "Initial
// attitude"): typed text is checked as the reader checks the file (same message for a non-unit
// quaternion), set values replace the theta values and reach the file, the converted R_PQ and
// angles follow, and the fields apply only to hinges with three free rotations.
TEST(SpecFields, InitialAttitudeOfAQuaternionHinge) {
  const ModelSpec base = Sample("rigid_tumbler.yaml");  // theta rates 0.05, 0.6, 0.02 at zero attitude
  const FieldDescriptor* q = FindField(SpecSection::kHinge, "initial_attitude");
  const FieldDescriptor* rates = FindField(SpecSection::kHinge, "initial_rates");
  const FieldDescriptor* angles = FindField(SpecSection::kHinge, "initial_attitude.angles");
  ASSERT_TRUE(q && rates && angles);
  EXPECT_TRUE(q->applies(base, 0));
  EXPECT_EQ(std::get<std::string>(q->get(base, 0)), "");
  EXPECT_EQ(std::get<Eigen::Vector3d>(rates->get(base, 0)), Eigen::Vector3d(0.05, 0.6, 0.02));
  FieldValue v;
  std::string error, hint;
  EXPECT_FALSE(ParseItemFieldText(*q, &base, 0, "[1, 1, 0, 0]", &v, &error, &hint));
  ModelSpec bad = base;
  bad.hinges[0].initial_quaternion = Eigen::Vector4d(1, 1, 0, 0);
  Diagnostics reader;
  ReadModelText(FormatModelText(bad), "mem.yaml", &reader);
  ASSERT_TRUE(reader.has_errors());
  EXPECT_EQ(error, reader.items().front().message);
  EXPECT_EQ(hint, reader.items().front().hint);
  EXPECT_FALSE(ParseItemFieldText(*q, &base, 0, "[1, 0, 0]", &v, &error, &hint));
  const double c = std::cos(M_PI / 12), s = std::sin(M_PI / 12);  // 30 deg about x
  char text[96];
  std::snprintf(text, sizeof text, "[%.17g, %.17g, 0, 0]", c, s);
  ASSERT_TRUE(ParseItemFieldText(*q, &base, 0, text, &v, &error, &hint)) << error;
  ModelSpec spec = base;
  q->set(&spec, 0, v);
  rates->set(&spec, 0, Eigen::Vector3d(0.1, 0.2, -0.3));
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(spec.hinges[0].coordinates[k].initial, 0.0);
    EXPECT_EQ(spec.hinges[0].coordinates[k].rate, 0.0);
  }
  EXPECT_NEAR(std::get<Eigen::Vector3d>(angles->get(spec, 0))[0], M_PI / 6, 1e-12);
  Diagnostics d;
  const ModelSpec back = ReadModelText(FormatModelText(spec), "mem.yaml", &d);
  ASSERT_FALSE(d.has_errors()) << d.FormatAll();
  EXPECT_EQ(q->get(back, 0), q->get(spec, 0));
  EXPECT_EQ(*back.hinges[0].initial_rates_Q, Eigen::Vector3d(0.1, 0.2, -0.3));
  // Cleared: the same attitude as Euler angles of the hinge's sequence.
  q->set(&spec, 0, std::string());
  EXPECT_FALSE(spec.hinges[0].initial_quaternion);
  EXPECT_NEAR(spec.hinges[0].coordinates[0].initial, M_PI / 6, 1e-12);
  // A revolute hinge has none of these fields.
  ModelSpec revolute = base;
  ASSERT_TRUE(SetHingeType(&revolute.hinges[0], "revolute 3"));
  EXPECT_FALSE(q->applies(revolute, 0));
  EXPECT_FALSE(rates->applies(revolute, 0));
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

// ---- Controllers, their blocks, thermal models, flexible data (issue 10 section 3) ----

// Types `text` into field `key` of `item` (parsed as the reader parses it), writes the model
// text, reads it back: the value read back is the value typed (canonical text for text fields).
void ExpectTypedValueReachesTheFile(const ModelSpec& base, SpecItem item, const std::string& key,
                                    const std::string& text) {
  SCOPED_TRACE(ItemPath(base, item) + "." + key + " = " + text);
  const FieldDescriptor* f = FindField(item.section, key);
  ASSERT_NE(f, nullptr);
  ModelSpec spec = base;
  ASSERT_TRUE(!f->applies || f->applies(spec, item.index));
  FieldValue value;
  std::string error, hint;
  ASSERT_TRUE(ParseItemFieldText(*f, &spec, item.index, text, &value, &error, &hint)) << error;
  ASSERT_FALSE(f->get(spec, item.index) == value) << "pick a value the sample does not have";
  f->set(&spec, item.index, value);
  EXPECT_TRUE(f->get(spec, item.index) == value) << FormatFieldValue(*f, f->get(spec, item.index));
  const std::string written = FormatModelText(spec);
  EXPECT_NE(written, FormatModelText(base));
  Diagnostics d;
  const ModelSpec back = ReadModelText(written, "mem.yaml", &d);
  ASSERT_FALSE(d.has_errors()) << d.FormatAll();
  EXPECT_TRUE(f->get(back, item.index) == value) << "read back " << FormatFieldValue(*f, f->get(back, item.index));
  EXPECT_EQ(FormatModelText(back), written);
}

SpecItem BlockItem(const ModelSpec& spec, const std::string& controller, const std::string& block) {
  for (size_t c = 0; c < spec.controllers.size(); ++c)
    for (size_t b = 0; b < spec.controllers[c].blocks.size(); ++b)
      if (spec.controllers[c].name == controller && spec.controllers[c].blocks[b].name == block)
        return {SpecSection::kControllerBlock, ControllerBlockIndex(spec, int(c), int(b))};
  ADD_FAILURE() << controller << "." << block << " not found";
  return {SpecSection::kControllerBlock, 0};
}

// The slew sample plus a controller with one block of every type the sample lacks.
ModelSpec WithEveryBlockType() {
  ModelSpec spec = Sample("three_axis_slew.yaml");
  control::ControllerSpec extra;
  extra.name = "extra";
  auto add = [&](const std::string& name, control::BlockType type) -> control::BlockSpec& {
    control::BlockSpec b;
    b.name = name;
    b.type = type;
    b.inputs.push_back({"time", "", {}});
    extra.blocks.push_back(b);
    return extra.blocks.back();
  };
  add("sat", control::BlockType::kSaturation).upper = 1.0;
  add("dead", control::BlockType::kDeadband);
  control::BlockSpec& tf = add("tf", control::BlockType::kTransferFunction);
  tf.numerator = {1.0};
  tf.denominator = {1.0, 1.0};
  control::BlockSpec& dtf = add("dtf", control::BlockType::kDiscreteTransferFunction);
  dtf.numerator = {1.0};
  dtf.denominator = {1.0, -0.5};
  dtf.sample_period = 0.1;
  add("dpid", control::BlockType::kDiscretePid).sample_period = 0.1;
  control::BlockSpec& ss = add("ss", control::BlockType::kStateSpace);
  ss.A = Eigen::MatrixXd::Constant(1, 1, -1.0);
  ss.B = ss.C = Eigen::MatrixXd::Constant(1, 1, 1.0);
  add("relay", control::BlockType::kOnOff).on_threshold = 0.1;
  add("pwm", control::BlockType::kPwm).sample_period = 0.5;
  control::BlockSpec& plugin = add("user", control::BlockType::kPlugin);
  plugin.library = "plugins/user.so";
  plugin.inputs = {{"time", "t", {}}};
  spec.controllers.push_back(extra);
  return spec;
}

TEST(SpecFieldsControl, BlockFieldsReachTheFile) {
  const ModelSpec base = WithEveryBlockType();
  const std::vector<std::array<std::string, 3>> edits = {
      {"acs", "pid", "kp"}, {"acs", "pid", "ki"}, {"acs", "pid", "kd"},
      {"acs", "pid", "derivative_time_constant"}, {"acs", "pid", "limits"},
      {"acs", "pid", "anti_windup"}, {"acs", "pid", "tracking_gain"}, {"acs", "pid", "integral0"},
      {"acs", "pid", "input"}, {"acs", "target", "value"}, {"acs", "ref", "rising"},
      {"acs", "ref", "falling"}, {"acs", "ref", "time_constant"}, {"acs", "ref", "initial"},
      {"acs", "attitude", "gain"}, {"acs", "attitude", "input"}, {"acs", "distribution", "gain"},
      {"acs", "error", "signs"}, {"extra", "sat", "limits"}, {"extra", "dead", "band"},
      {"extra", "tf", "numerator"}, {"extra", "tf", "denominator"}, {"extra", "dtf", "numerator"},
      {"extra", "dtf", "sample_period"}, {"extra", "dtf", "offset"}, {"extra", "dpid", "kp"},
      {"extra", "dpid", "sample_period"}, {"extra", "ss", "A"}, {"extra", "ss", "D"},
      {"extra", "ss", "x0"}, {"extra", "relay", "on_threshold"}, {"extra", "relay", "off_threshold"},
      {"extra", "relay", "level"}, {"extra", "pwm", "level"}, {"extra", "pwm", "min_on_time"},
      {"extra", "user", "parameters"}, {"extra", "user", "input"}, {"extra", "user", "library"},
      {"acs", "pid", "name"}};
  const std::map<std::string, std::string> text = {
      {"kp", "4.25"}, {"ki", "0.5"}, {"kd", "120"}, {"derivative_time_constant", "250 ms"},
      {"limits", "[-0.5, inf]"}, {"anti_windup", "back_calculation"}, {"tracking_gain", "2"},
      {"integral0", "0.1"}, {"value", "[0, 0.1, 0.2]"}, {"rising", "0.003"}, {"falling", "inf"},
      {"time_constant", "2 s"}, {"initial", "0.01"}, {"signs", "-+"}, {"band", "[-0.01, 0.02]"},
      {"numerator", "[2, 1]"}, {"denominator", "[1, 3, 2]"}, {"sample_period", "0.05"},
      {"offset", "0.01"}, {"A", "[[-2]]"}, {"D", "[[0.5]]"}, {"x0", "[1]"}, {"on_threshold", "0.2"},
      {"off_threshold", "0.1"}, {"level", "22"}, {"min_on_time", "20 ms"},
      {"parameters", "{k: 1.5, g: -2}"}, {"library", "plugins/other.so"}, {"name", "pid2"}};
  for (const auto& [controller, block, key] : edits) {
    std::string typed = text.count(key) ? text.at(key) : "";
    if (key == "input") typed = block == "user" ? "{t: time, u: sensor.st.w_x}" : "[sensor.st.q_x, ref]";
    if (key == "gain") typed = block == "attitude" ? "3" : "[[1, 2, 3], [4, 5, 6]]";
    ExpectTypedValueReachesTheFile(base, BlockItem(base, controller, block), key, typed);
  }
  // The block form of each type: the fields it shows are the keys the writer writes.
  const SpecItem pid = BlockItem(base, "acs", "pid");
  EXPECT_TRUE(FindField(SpecSection::kControllerBlock, "kp")->applies(base, pid.index));
  EXPECT_FALSE(FindField(SpecSection::kControllerBlock, "gain")->applies(base, pid.index));
  EXPECT_FALSE(FindField(SpecSection::kControllerBlock, "sample_period")->applies(base, pid.index));
  EXPECT_EQ(ItemPath(base, pid), "controllers[acs].blocks[pid]");
  EXPECT_EQ(ItemName(base, pid), "pid");
}

TEST(SpecFieldsControl, ControllerFieldsReachTheFile) {
  const ModelSpec base = Sample("three_axis_slew.yaml");
  const SpecItem acs{SpecSection::kController, 0};
  ExpectTypedValueReachesTheFile(base, acs, "outputs",
                                 "{wheel.rw1.torque: \"distribution[1]\", wheel.rw2.torque: \"distribution[0]\"}");
  ModelSpec declared = base;
  FindField(SpecSection::kController, "roles")->set(&declared, 0, true);
  ExpectTypedValueReachesTheFile(declared, acs, "roles.sensor_signals", "[sensor.st.q_x, sensor.st.q_y]");
  ExpectTypedValueReachesTheFile(declared, acs, "roles.plant_inputs", "[wheel.rw1.torque]");
  // The scissored CMG sample has a controller too.
  const ModelSpec cmg = Sample("cmg_scissored_slew.yaml");
  ASSERT_FALSE(cmg.controllers.empty());
  const FieldDescriptor* input = FindField(SpecSection::kControllerBlock, "input");
  ASSERT_TRUE(input->applies(cmg, 0) || cmg.controllers[0].blocks[0].inputs.empty());
  EXPECT_EQ(std::get<std::string>(input->get(cmg, 0)).empty(), cmg.controllers[0].blocks[0].inputs.empty());
}

// Text the reader rejects is rejected by the editor with the reader's own message.
TEST(SpecFieldsControl, ParseRejectsWhatTheReaderRejects) {
  const ModelSpec base = Sample("three_axis_slew.yaml");
  const std::string model = FormatModelText(base);
  auto reader_error = [&](const std::string& from, const std::string& to) {
    std::string text = model;
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    Diagnostics d;
    ReadModelText(text, "mem.yaml", &d);
    EXPECT_TRUE(d.has_errors()) << to;
    return d.items().empty() ? std::string() : d.items().front().message;
  };
  const SpecItem pid = BlockItem(base, "acs", "pid");
  struct Case {
    std::string key, typed, in_file, replaced;
  };
  const std::vector<Case> cases = {
      {"kp", "fast", "kp: 3.5", "kp: fast"},
      {"limits", "[1]", "limits: [-0.3, 0.3]", "limits: [1]"},
      {"derivative_time_constant", "3 kg", "derivative_time_constant: 0.5", "derivative_time_constant: 3 kg"},
      {"input", "{a: time}", "input: error", "input: {a: time}"},
  };
  for (const Case& c : cases) {
    const FieldDescriptor* f = FindField(SpecSection::kControllerBlock, c.key);
    FieldValue v;
    std::string error, hint;
    EXPECT_FALSE(ParseItemFieldText(*f, &base, pid.index, c.typed, &v, &error, &hint)) << c.key;
    EXPECT_EQ(error, reader_error(c.in_file, c.replaced)) << c.key;
  }
  // A key the block type does not use.
  control::BlockSpec gain;
  std::string error, hint;
  EXPECT_FALSE(ParseBlockKeyText("kp", "1", &gain, &error, &hint));
  EXPECT_EQ(error, "key 'kp' is not used by block type gain");
}

TEST(SpecFieldsControl, DiagnosticPathsResolveToBlocks) {
  const ModelSpec spec = Sample("three_axis_slew.yaml");
  SpecItem item;
  std::string key;
  ASSERT_TRUE(ResolveFieldPath(spec, "controllers[acs].blocks[pid].kd", &item, &key));
  EXPECT_EQ(item, BlockItem(spec, "acs", "pid"));
  EXPECT_EQ(key, "kd");
  ASSERT_TRUE(ResolveFieldPath(spec, "controllers[acs].blocks[1]", &item, &key));
  EXPECT_EQ(item, (SpecItem{SpecSection::kControllerBlock, 1}));
  EXPECT_EQ(key, "");
  ASSERT_TRUE(ResolveFieldPath(spec, "controllers[acs].outputs", &item, &key));
  EXPECT_EQ(item, (SpecItem{SpecSection::kController, 0}));
  EXPECT_EQ(ControllerBlockOf(spec, SectionSize(spec, SpecSection::kControllerBlock)).first, -1);
}

// Renaming a block (the form's name field goes through RenameItem) renames its references in
// its controller ("pid", "pid[0]") and nothing else; names are unique per controller.
TEST(SpecFieldsControl, RenamingABlockRenamesItsReferences) {
  ModelSpec spec = Sample("three_axis_slew.yaml");
  const SpecItem pid = BlockItem(spec, "acs", "pid");
  std::string error;
  EXPECT_FALSE(RenameItem(&spec, pid, "error", &error));
  EXPECT_NE(error.find("already used in controllers[acs]"), std::string::npos) << error;
  ASSERT_TRUE(RenameItem(&spec, BlockItem(spec, "acs", "distribution"), "mix", &error)) << error;
  ASSERT_TRUE(RenameItem(&spec, pid, "law", &error)) << error;
  const control::ControllerSpec& acs = spec.controllers[0];
  EXPECT_EQ(acs.blocks[BlockItem(spec, "acs", "mix").index].inputs[0].name, "law");
  EXPECT_EQ(acs.outputs[0].source.name, "mix[0]");
  Diagnostics d;
  const ModelSpec back = ReadModelText(FormatModelText(spec), "mem.yaml", &d);
  ASSERT_FALSE(d.has_errors()) << d.FormatAll();
  EXPECT_EQ(back.controllers[0].outputs[3].source.name, "mix[3]");
  // Removing a block removes just it.
  const size_t blocks = spec.controllers[0].blocks.size();
  EXPECT_EQ(RemoveItem(&spec, BlockItem(spec, "acs", "target")),
            std::vector<std::string>{"controllers[acs].blocks[target]"});
  EXPECT_EQ(spec.controllers[0].blocks.size(), blocks - 1);
}

ModelSpec WithThermal() {
  ModelSpec spec = Sample("hub_appendage.yaml");
  for (const char* name : {"tip", "mid"}) {  // the sample has no sensors: two on the boom
    SensorSpec s;
    s.name = name;
    s.point.body = "boom";
    spec.sensors.push_back(s);
  }
  ThermalSpec t;
  t.body = "boom";
  t.sensor = spec.sensors.front().name;
  t.xi_sun = Eigen::VectorXd::Zero(spec.bodies[1].flexible->num_modes);
  spec.thermal.push_back(t);
  Diagnostics d;  // as the reader completes it (the sensors' modal data)
  const ModelSpec read = ReadModelText(FormatModelText(spec), "mem.yaml", &d);
  EXPECT_FALSE(d.has_errors()) << d.FormatAll();
  return read;
}

TEST(SpecFieldsThermal, FieldsReachTheFile) {
  const ModelSpec base = WithThermal();
  const SpecItem thermal{SpecSection::kThermal, 0};
  EXPECT_EQ(ItemPath(base, thermal), "thermal[0]");
  ExpectTypedValueReachesTheFile(base, thermal, "normal", "l");
  ExpectTypedValueReachesTheFile(base, thermal, "sensor", base.sensors.back().name);
  ExpectTypedValueReachesTheFile(base, thermal, "xi_sun", "[0.001, 0, 0, 0, 0, 0]");
  ExpectTypedValueReachesTheFile(base, thermal, "model", "command");
  const FieldDescriptor* xi = FindField(SpecSection::kThermal, "xi_sun");
  FieldValue v;
  std::string error, hint, reader_error;
  EXPECT_FALSE(ParseFieldText(*xi, "0.5", &v, &error, &hint));
  EXPECT_EQ(error, "expected a list of modal amplitudes, got '0.5'") << error;
}

TEST(SpecFieldsFlexible, InitialModalStateAndMatrices) {
  const ModelSpec base = Sample("hub_appendage.yaml");
  const SpecItem boom{SpecSection::kBody, 1};
  const int n = base.bodies[1].flexible->num_modes;
  ASSERT_GT(n, 1);
  std::string xi = "[0.01";
  for (int k = 1; k < n; ++k) xi += ", 0";
  ExpectTypedValueReachesTheFile(base, boom, "flexible.initial.xi", xi + "]");
  ExpectTypedValueReachesTheFile(base, boom, "flexible.initial.xi_dot", xi + "]");
  // Wrong length: the reader's message, from the reader's code.
  const FieldDescriptor* f = FindField(SpecSection::kBody, "flexible.initial.xi");
  FieldValue v;
  std::string error, hint, reader_error, reader_hint;
  EXPECT_FALSE(ParseItemFieldText(*f, &base, 1, "[1, 2]", &v, &error, &hint));
  Eigen::VectorXd out;
  EXPECT_FALSE(ParseVectorText("[1, 2]", kDimensionless, n, &out, &reader_error, &reader_hint));
  EXPECT_EQ(error, reader_error);
  EXPECT_EQ(error, "expected " + std::to_string(n) + " values, got 2");

  // A matrix edited whole: one entry changed, written, read back.
  const FieldDescriptor* k = FindField(SpecSection::kBody, "flexible.stiffness");
  ASSERT_NE(k, nullptr);
  ModelSpec spec = base;
  Eigen::MatrixXd stiffness = std::get<MatrixValue>(k->get(spec, 1)).value;
  stiffness(0, 0) *= 1.5;
  k->set(&spec, 1, MatrixValue{stiffness});
  Diagnostics d;
  const ModelSpec back = ReadModelText(FormatModelText(spec), "mem.yaml", &d);
  ASSERT_FALSE(d.has_errors()) << d.FormatAll();
  EXPECT_TRUE(k->get(back, 1) == FieldValue(MatrixValue{stiffness}));
  // Modal integrals of a modal-integral body.
  Diagnostics dg;
  const ModelSpec good = ReadModelFile(test::SourcePath("tests/unit/io/data/good_spacecraft.yaml"), &dg);
  ASSERT_FALSE(dg.has_errors()) << dg.FormatAll();
  for (size_t b = 0; b < good.bodies.size(); ++b) {
    const FieldDescriptor* a = FindField(SpecSection::kBody, "flexible.modal_integrals.c");
    if (!a->applies(good, int(b))) continue;
    ModelSpec edited = good;
    Eigen::MatrixXd c = std::get<MatrixValue>(a->get(edited, int(b))).value;
    ASSERT_EQ(c.cols(), 3);
    c(1, 2) += 0.25;
    a->set(&edited, int(b), MatrixValue{c});
    Diagnostics d2;
    const ModelSpec back2 = ReadModelText(FormatModelText(edited), "mem.yaml", &d2);
    EXPECT_TRUE(a->get(back2, int(b)) == FieldValue(MatrixValue{c}));
  }
}

TEST(SpecFieldsFlexible, SideFilesAreReadAndCheckedByTheReader) {
  const ModelSpec base = Sample("hub_appendage.yaml");
  const FieldDescriptor* nodes = FindField(SpecSection::kBody, "flexible.finite_element.nodes");
  ASSERT_NE(nodes, nullptr);
  ASSERT_TRUE(nodes->load_file);
  FieldValue v;
  std::string error, hint;
  // The sample's own file reads back the sample's nodes.
  ASSERT_TRUE(nodes->load_file(base, 1, "data/appendage_boom/nodes.txt", &v, &error, &hint)) << error;
  EXPECT_TRUE(v == nodes->get(base, 1));
  // A missing file and a file of the wrong shape: the reader's messages.
  EXPECT_FALSE(nodes->load_file(base, 1, "data/appendage_boom/missing.txt", &v, &error, &hint));
  EXPECT_NE(error.find("missing.txt"), std::string::npos) << error;
  EXPECT_FALSE(nodes->load_file(base, 1, "data/appendage_boom/mass.txt", &v, &error, &hint));
  EXPECT_NE(error.find("expected"), std::string::npos) << error;
  EXPECT_NE(error.find("one row x, y, z per node"), std::string::npos) << error;
}

}  // namespace
}  // namespace flexdyn::io
