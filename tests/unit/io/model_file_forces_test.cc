// Tests core/io/model_file_forces.cc and the compile checks of core/model/compile_force_elements.cc:
// the values written by hand in a `force_elements:` section (units converted by hand), the
// round trip through FormatModelText, and the diagnostics of bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "core/io/model_file.h"
#include "core/io/spec_fields.h"
#include "core/model/model.h"
#include "test_paths.h"

namespace flexdyn::io {
namespace {

const char* kModel = R"(flexdyn_model: 1
name: forces
bodies:
  - {name: bus, mass: 10, inertia: {xx: 1, yy: 1, zz: 1}}
  - {name: probe, mass: 1, inertia: {xx: 0.1, yy: 0.1, zz: 0.1}}
hinges:
  - {name: h1, p: {body: inertial}, q: {body: bus}, type: free}
  - {name: h2, p: {body: bus, position: [0, 0, 1]}, q: {body: probe}, type: free}
force_elements:
  - name: strut
    from: {body: inertial, position: [0, 0, 10 cm]}
    to: {body: bus, position: [1, 2, 3]}
    stiffness: 4.53 kN/m
    damping: 5 N s/m
    free_length: 77.85 mm
    preload: 10 N
  - name: tether
    type: spring
    from: {body: bus}
    to: {body: probe}
    table: [[1 m, 0], [110 cm, 50 N], [1.2, 200]]
    tension_only: true
  - name: mount
    type: bushing
    from: {body: bus, position: [0, 0, 1], orientation: {sequence: "123", angles: [0, 0, 90 deg]}}
    to: {body: probe}
    stiffness: [200, 200, 300, 1e5, 1e5, 2e5]
    damping: [[1, 0, 0, 0, 0, 0], [0, 1, 0, 0, 0, 0], [0, 0, 1, 0, 0, 0], [0, 0, 0, 2, 0, 0], [0, 0, 0, 0, 2, 0], [0, 0, 0, 0, 0, 2.5]]
)";

void ExpectSame(const ForceElementSpec& a, const ForceElementSpec& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.from.body, b.from.body);
  EXPECT_EQ(a.to.body, b.to.body);
  EXPECT_TRUE(a.from.position_B.isApprox(b.from.position_B, 0.0) ||
              a.from.position_B == b.from.position_B);
  EXPECT_EQ(a.to.position_B, b.to.position_B);
  EXPECT_TRUE((a.from.R_BP0 - b.from.R_BP0).cwiseAbs().maxCoeff() < 1e-15);
  EXPECT_EQ(a.stiffness, b.stiffness);
  EXPECT_EQ(a.damping, b.damping);
  EXPECT_EQ(a.free_length, b.free_length);
  EXPECT_EQ(a.preload, b.preload);
  EXPECT_EQ(a.table_length, b.table_length);
  EXPECT_EQ(a.table_tension, b.table_tension);
  EXPECT_EQ(a.tension_only, b.tension_only);
  EXPECT_EQ(a.stiffness6, b.stiffness6);
  EXPECT_EQ(a.damping6, b.damping6);
}

TEST(ModelFileForces, ReadsValuesInSi) {
  Diagnostics d;
  const ModelSpec spec = ReadModelText(kModel, "forces.yaml", &d);
  ASSERT_EQ(d.num_errors(), 0) << d.FormatAll();
  ASSERT_EQ(spec.force_elements.size(), 3u);
  const ForceElementSpec& s = spec.force_elements[0];
  EXPECT_EQ(s.type, ForceElementSpec::Type::kSpring);
  EXPECT_EQ(s.from.body, "inertial");
  EXPECT_DOUBLE_EQ(s.from.position_B.z(), 0.1);
  EXPECT_DOUBLE_EQ(s.stiffness, 4530.0);
  EXPECT_DOUBLE_EQ(s.damping, 5.0);
  EXPECT_DOUBLE_EQ(s.free_length, 0.07785);
  EXPECT_DOUBLE_EQ(s.preload, 10.0);
  const ForceElementSpec& t = spec.force_elements[1];
  EXPECT_TRUE(t.tension_only);
  ASSERT_EQ(t.table_length.size(), 3u);
  EXPECT_DOUBLE_EQ(t.table_length[1], 1.1);
  EXPECT_DOUBLE_EQ(t.table_tension[2], 200.0);
  const ForceElementSpec& b = spec.force_elements[2];
  EXPECT_EQ(b.type, ForceElementSpec::Type::kBushing);
  EXPECT_DOUBLE_EQ(b.stiffness6(2, 2), 300.0);
  EXPECT_DOUBLE_EQ(b.stiffness6(5, 5), 2e5);
  EXPECT_EQ(b.stiffness6(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(b.damping6(5, 5), 2.5);
  // Rz(90 deg): the triad's x axis is the body's y axis.
  EXPECT_NEAR(b.from.R_BP0(1, 0), 1.0, 1e-15);
  EXPECT_NEAR(b.from.R_BP0(0, 1), -1.0, 1e-15);
  Diagnostics cd;
  const auto model = Compile(spec, CompileOptions{}, &cd);
  ASSERT_TRUE(model) << cd.FormatAll();
  ASSERT_EQ(model->force_elements().size(), 3u);
  EXPECT_EQ(model->force_elements()[0].from.body, -1);
  EXPECT_EQ(model->force_elements()[1].to.body, 1);
}

TEST(ModelFileForces, RoundTripGivesTheSameSpec) {
  Diagnostics d1, d2;
  const ModelSpec a = ReadModelText(kModel, "forces.yaml", &d1);
  ASSERT_EQ(d1.num_errors(), 0) << d1.FormatAll();
  const std::string text = FormatModelText(a);
  const ModelSpec b = ReadModelText(text, "forces2.yaml", &d2);
  ASSERT_EQ(d2.num_errors(), 0) << d2.FormatAll() << "\n" << text;
  ASSERT_EQ(b.force_elements.size(), a.force_elements.size()) << text;
  for (size_t i = 0; i < a.force_elements.size(); ++i) ExpectSame(a.force_elements[i], b.force_elements[i]);
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string Errors(const std::string& text) {
  Diagnostics d;
  const ModelSpec spec = ReadModelText(text, "bad.yaml", &d);
  if (d.num_errors() == 0) Compile(spec, CompileOptions{}, &d);
  return d.FormatAll();
}

TEST(ModelFileForces, BadInputIsReportedWhere) {
  EXPECT_NE(Errors(Replace(kModel, "to: {body: bus, position: [1, 2, 3]}", "to: {body: bsu}"))
                .find("bad.yaml:12:"),
            std::string::npos);
  EXPECT_NE(Errors(Replace(kModel, "to: {body: bus, position: [1, 2, 3]}", "to: {body: bsu}"))
                .find("did you mean 'bus'"),
            std::string::npos);
  EXPECT_NE(Errors(Replace(kModel, "type: bushing", "type: bushin")).find("did you mean"),
            std::string::npos);
  EXPECT_NE(Errors(Replace(kModel, "    tension_only: true\n  - name: mount",
                           "    tension_only: maybe\n  - name: mount"))
                .find("tension_only"),
            std::string::npos);
  EXPECT_NE(Errors(Replace(kModel, "stiffness: [200, 200, 300, 1e5, 1e5, 2e5]",
                           "stiffness: [200, 200, 300, 1e5, 1e5]"))
                .find("stiffness"),
            std::string::npos);
  EXPECT_NE(Errors(Replace(kModel, "[0, 0, 0, 0, 0, 2.5]]\n",
                           "[0, 0, 0, 0, 0, 2.5]]\n    free_length: 1\n"))
                .find("belongs to a spring"),
            std::string::npos);
  // Not symmetric: a compile error.
  EXPECT_NE(Errors(Replace(kModel, "stiffness: [200, 200, 300, 1e5, 1e5, 2e5]",
                           "stiffness: [[1, 2, 0, 0, 0, 0], [0, 1, 0, 0, 0, 0], [0, 0, 1, 0, 0, 0], "
                           "[0, 0, 0, 1, 0, 0], [0, 0, 0, 0, 1, 0], [0, 0, 0, 0, 0, 1]]"))
                .find("not symmetric"),
            std::string::npos);
  EXPECT_NE(Errors(Replace(kModel, "    free_length: 77.85 mm\n", "")).find("free_length"),
            std::string::npos);
}

TEST(ModelFileForces, QuaternionHingeSpringRejectsTableAndNeutral) {
  const std::string base = R"(flexdyn_model: 1
bodies: [{name: ball, mass: 1, inertia: {xx: 1, yy: 1, zz: 1}}]
hinges:
  - name: h1
    p: {body: inertial}
    q: {body: ball}
    type: spherical
    coordinates:
      theta1: {spring: SPRING}
)";
  EXPECT_EQ(Errors(Replace(base, "SPRING", "{stiffness: 3, damping: 1}")), "");
  EXPECT_NE(Errors(Replace(base, "SPRING", "{stiffness: 3, damping_table: [[-1, -1], [1, 1]]}"))
                .find("linear springs only"),
            std::string::npos);
  EXPECT_NE(Errors(Replace(base, "SPRING", "{stiffness: 3, neutral: 0.1}")).find("neutral"),
            std::string::npos);
  EXPECT_NE(Errors(Replace(base, "SPRING", "{table: [[-1, -1], [1, 1]]}")).find("linear springs only"),
            std::string::npos);
}


// The property-panel fields of force_elements (core/io/spec_field_tables_forces.cc) address what
// the file stores: a value set through each descriptor is in the text and read back.
TEST(ModelFileForces, FieldTableSettersReachTheFile) {
  Diagnostics d;
  const ModelSpec base = ReadModelText(kModel, "forces.yaml", &d);
  ASSERT_EQ(d.num_errors(), 0) << d.FormatAll();
  int checked = 0;
  for (int index : {0, 2}) {  // a spring and a bushing
    for (const FieldDescriptor& f : SectionFields(SpecSection::kForceElement)) {
      ModelSpec spec = base;
      if (f.applies && !f.applies(spec, index)) continue;
      FieldValue value;
      if (f.kind == FieldKind::kQuantity) {
        const double old_value = std::get<double>(f.get(spec, index));
        value = old_value == 0 ? 0.125 : old_value * 0.5;
      } else if (f.kind == FieldKind::kVector3) {
        value = Eigen::Vector3d(std::get<Eigen::Vector3d>(f.get(spec, index)) +
                                Eigen::Vector3d(0.125, -0.25, 0.0625));
      } else if (f.kind == FieldKind::kMatrix) {
        Eigen::MatrixXd m = std::get<MatrixValue>(f.get(spec, index)).value;
        m(1, 4) = m(4, 1) = 0.5;
        value = MatrixValue{m};
      } else if (f.kind == FieldKind::kBool) {
        value = !std::get<bool>(f.get(spec, index));
      } else {
        continue;
      }
      f.set(&spec, index, value);
      const std::string text = FormatModelText(spec);
      EXPECT_NE(text, FormatModelText(base)) << f.key;
      Diagnostics back_d;
      const ModelSpec back = ReadModelText(text, "mem.yaml", &back_d);
      ASSERT_EQ(back_d.num_errors(), 0) << f.key << ": " << back_d.FormatAll();
      const FieldValue got = f.get(back, index);
      if (f.kind == FieldKind::kVector3 && f.dimension == kAngle) {  // orientation: angles
        EXPECT_TRUE(std::get<Eigen::Vector3d>(got).isApprox(std::get<Eigen::Vector3d>(value), 1e-12)) << f.key;
      } else {
        EXPECT_TRUE(got == value) << f.key;
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 12);
  // Every key is documented in docs/model-format.md.
  std::ifstream in(test::SourcePath("docs/model-format.md"));
  std::stringstream doc;
  doc << in.rdbuf();
  for (const FieldDescriptor& f : SectionFields(SpecSection::kForceElement)) {
    const std::string head = f.key.substr(0, f.key.find_first_of(".["));
    EXPECT_NE(doc.str().find("`" + head + "`"), std::string::npos) << f.key;
    EXPECT_FALSE(f.help.empty()) << f.key;
  }
}

TEST(ModelFileForces, HingeDampingTableReadsAndRoundTrips) {
  const std::string text = R"(flexdyn_model: 1
bodies: [{name: m, mass: 1, inertia: {xx: 1, yy: 1, zz: 1}}]
hinges:
  - name: h1
    p: {body: inertial}
    q: {body: m}
    type: prismatic
    axis: 1
    coordinates:
      x: {spring: {stiffness: 5, damping_table: [[-2 m/s, -3 N], [0, 0], [20 cm/s, 1 N]]}}
)";
  Diagnostics d;
  const ModelSpec a = ReadModelText(text, "dt.yaml", &d);
  ASSERT_EQ(d.num_errors(), 0) << d.FormatAll();
  const SpringSpec& s = a.hinges[0].coordinates[3].spring;
  ASSERT_EQ(s.damping_table_rate.size(), 3u);
  EXPECT_DOUBLE_EQ(s.damping_table_rate[2], 0.2);
  EXPECT_DOUBLE_EQ(s.damping_table_force[0], -3.0);
  Diagnostics d2;
  const ModelSpec b = ReadModelText(FormatModelText(a), "dt2.yaml", &d2);
  ASSERT_EQ(d2.num_errors(), 0) << d2.FormatAll();
  EXPECT_EQ(b.hinges[0].coordinates[3].spring.damping_table_rate, s.damping_table_rate);
  EXPECT_EQ(b.hinges[0].coordinates[3].spring.damping_table_force, s.damping_table_force);
  // Both damping and damping_table: an error at the table.
  Diagnostics d3;
  std::string both = text;
  both.replace(both.find("damping_table"), 0, "damping: 1, ");
  ReadModelText(both, "dt3.yaml", &d3);
  EXPECT_NE(d3.FormatAll().find("not both"), std::string::npos) << d3.FormatAll();
}

// A point on a flexible body: modal_translation / modal_rotation are checked 3 x N where they are
// read (file:line of the field), as for hinge points and sensors.
TEST(ModelFileForces, ModalColumnsOfAPointOnAFlexibleBodyAreChecked) {
  const std::string model = R"(flexdyn_model: 1
name: flex_point
bodies:
  - name: panel
    mass: 5
    inertia: {xx: 1, yy: 1, zz: 1}
    flexible:
      modal_integrals: {a: [[0, 0], [0.1, 0], [0, 0.1]], d0: [[0, 0], [0, 0], [0, 0]]}
      stiffness: {diagonal: [10, 40]}
hinges:
  - {name: h1, p: {body: inertial}, q: {body: panel}, type: free}
force_elements:
  - name: strut
    from: {body: inertial, position: [0, 0, 1]}
    to:
      body: panel
      modal_translation: [[0, 0], [1, 0], [0, 1]]
    stiffness: 10
    free_length: 0.5
)";
  Diagnostics d;
  const ModelSpec spec = ReadModelText(model, "flex.yaml", &d);
  ASSERT_FALSE(d.has_errors()) << d.FormatAll();
  ASSERT_EQ(spec.force_elements.size(), 1u);
  EXPECT_EQ(spec.force_elements[0].to.modal_translation.cols(), 2);
  const std::string errors =
      Errors(Replace(model, "[[0, 0], [1, 0], [0, 1]]", "[[0], [1], [0]]"));
  EXPECT_NE(errors.find("bad.yaml:17:7: error: force_elements[strut].to.modal_translation: matrix is 3 x 1, "
                        "expected 3 x 2 (3 x N for body 'panel' with N = 2 modes)"),
            std::string::npos)
      << errors;
}

}  // namespace
}  // namespace flexdyn::io
