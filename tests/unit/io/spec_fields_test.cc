// io::SectionFields: every field's getter and setter address the spec member the model file
// reads (checked by writing a value through the descriptor and reading the model text back),
// typed text is converted exactly as the reader converts it, ranges reject what the reader
// rejects, every key is documented in docs/model-format.md, and diagnostics paths resolve.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/io/model_file.h"
#include "core/io/spec_fields.h"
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
  const ModelSpec base = Sample("three_axis_slew.yaml");
  const std::string base_text = FormatModelText(base);
  int checked = 0;
  for (SpecSection section : {SpecSection::kSimulation, SpecSection::kEnvironment, SpecSection::kBody,
                              SpecSection::kHinge, SpecSection::kSensor, SpecSection::kWheel}) {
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
                              SpecSection::kWheel}) {
    for (const FieldDescriptor& f : SectionFields(section)) {
      const std::string head = f.key.substr(0, f.key.find('.'));
      EXPECT_NE(doc.str().find("`" + head + "`"), std::string::npos) << f.key;
      EXPECT_FALSE(f.help.empty()) << f.key;
      EXPECT_FALSE(f.label.empty()) << f.key;
    }
  }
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
