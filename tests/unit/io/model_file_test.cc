// Tests core/io/model_file.cc on the good example files in tests/unit/io/data/. References: the
// values written by hand in those files (and in their side files), converted to SI by hand here
// (e.g. 0.5 Hz -> omega = pi rad/s -> k = pi^2; 6000 rpm = 200 pi rad/s), the report DOF order
// of CR-144020 eq. A-6 converted to node order by hand for chosen entries, and the elementary
// rotation Rz(90 deg) written out. The round-trip test compares two independently read specs.
#include "core/io/model_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_paths.h"
#include "model_spec_compare.h"

namespace flexdyn::io {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTol = 1e-12;

std::string DataPath(const std::string& name) {
  return test::SourcePath("tests/unit/io/data/" + name);
}

ModelSpec ReadGood(const std::string& name) {
  Diagnostics diagnostics;
  ModelSpec spec = ReadModelFile(DataPath(name), &diagnostics);
  EXPECT_EQ(diagnostics.items().size(), 0u) << diagnostics.FormatAll();
  return spec;
}

const BodySpec& Body(const ModelSpec& spec, const std::string& name) {
  for (const BodySpec& b : spec.bodies)
    if (b.name == name) return b;
  ADD_FAILURE() << "no body " << name;
  return spec.bodies.at(0);
}

const HingeSpec& Hinge(const ModelSpec& spec, const std::string& name) {
  for (const HingeSpec& h : spec.hinges)
    if (h.name == name) return h;
  ADD_FAILURE() << "no hinge " << name;
  return spec.hinges.at(0);
}

TEST(ModelFileTest, ReadsGoodSpacecraftTopLevelAndRigidBodies) {
  const ModelSpec spec = ReadGood("good_spacecraft.yaml");
  EXPECT_EQ(spec.format_version, 1);
  EXPECT_EQ(spec.name, "spacecraft");
  EXPECT_EQ(spec.source_file, DataPath("good_spacecraft.yaml"));
  EXPECT_DOUBLE_EQ(spec.simulation.t_end, 120.0);        // 2 min
  EXPECT_DOUBLE_EQ(spec.simulation.output_step, 0.05);   // 50 ms
  EXPECT_EQ(spec.simulation.rtol, 1e-9);
  EXPECT_EQ(spec.simulation.atol, 1e-11);
  EXPECT_EQ(spec.simulation.max_step, 0.5);
  EXPECT_EQ(spec.simulation.method, IntegrationMethod::kBdf);
  EXPECT_EQ(spec.simulation.loc.line, 6);  // the "simulation:" key
  ASSERT_EQ(spec.bodies.size(), 4u);
  ASSERT_EQ(spec.hinges.size(), 4u);

  const BodySpec& hub = spec.bodies[0];
  EXPECT_EQ(hub.name, "hub");
  EXPECT_EQ(hub.loc.line, 14);
  EXPECT_EQ(hub.loc.column, 5);
  EXPECT_EQ(hub.loc.file, DataPath("good_spacecraft.yaml"));
  EXPECT_EQ(hub.mass, 1200.0);
  EXPECT_TRUE(hub.mass_properties_given);
  EXPECT_FALSE(hub.flexible.has_value());
  EXPECT_EQ(hub.first_moment_B, Eigen::Vector3d(0, 0, 600));  // 1200 kg * 0.5 m
  Eigen::Matrix3d J;
  J << 1500, -12, 3.5, -12, 1400, 0, 3.5, 0, 900;  // xy = J(0,1), xz = J(0,2), yz = J(1,2)
  EXPECT_EQ(hub.inertia_B, J);

  const BodySpec& wheel = Body(spec, "wheel");
  EXPECT_DOUBLE_EQ(wheel.mass, 5.0);                 // 5000 g
  EXPECT_DOUBLE_EQ(wheel.inertia_B(2, 2), 1.0);      // 1000 g m^2
  EXPECT_EQ(wheel.first_moment_B, Eigen::Vector3d::Zero());
  EXPECT_EQ(Body(spec, "scanner").inertia_B, Eigen::Matrix3d::Identity());
}

TEST(ModelFileTest, ReadsGoodSpacecraftModalIntegralBody) {
  const ModelSpec spec = ReadGood("good_spacecraft.yaml");
  const BodySpec& panel = Body(spec, "panel");
  EXPECT_EQ(panel.mass, 50.0);
  EXPECT_EQ(panel.first_moment_B, Eigen::Vector3d(0, 25, 0));
  EXPECT_EQ(panel.inertia_B, Eigen::Vector3d(60, 2, 62).asDiagonal().toDenseMatrix());
  ASSERT_TRUE(panel.flexible.has_value());
  const FlexibleSpec& flex = *panel.flexible;
  EXPECT_EQ(flex.source, FlexibleSpec::Source::kModalIntegrals);
  EXPECT_EQ(flex.num_modes, 2);
  EXPECT_EQ(flex.loc.line, 25);  // the 'flexible:' key
  EXPECT_EQ(flex.loc.column, 5);
  Eigen::MatrixXd a(3, 2);
  a << 0, 0, 0, 0, 3.0, 0.5;
  EXPECT_EQ(flex.integrals.a, a);
  EXPECT_EQ(flex.integrals.e, Eigen::MatrixXd::Identity(2, 2));
  Eigen::MatrixXd d0(3, 2);
  d0 << 4.0, 0.2, 0, 0, 0, 0;
  EXPECT_EQ(flex.integrals.d0, d0);
  ASSERT_EQ(flex.integrals.b.size(), 2u);
  EXPECT_EQ(flex.integrals.b[0](2, 1), 1.5);
  EXPECT_EQ(flex.integrals.b[1](2, 1), 0.25);
  EXPECT_EQ(flex.integrals.b[1].cwiseAbs().sum(), 0.25);
  // c from the side file, blocks c00, c01, c10, c11 (index j*N+k).
  ASSERT_EQ(flex.integrals.c.size(), 4u);
  EXPECT_EQ(flex.integrals.c[0](2, 2), 1.0);
  EXPECT_EQ(flex.integrals.c[1](2, 2), 0.1);
  EXPECT_EQ(flex.integrals.c[2](2, 2), 0.1);
  EXPECT_EQ(flex.integrals.c[3](2, 2), 1.0);
  EXPECT_EQ(flex.integrals.c[3].cwiseAbs().sum(), 1.0);
  // 0.5 Hz and 2 Hz: omega = pi and 4 pi rad/s; k = omega^2; c = 2 zeta omega.
  EXPECT_NEAR(flex.stiffness(0, 0), kPi * kPi, kTol);
  EXPECT_NEAR(flex.stiffness(1, 1), 16 * kPi * kPi, kTol);
  EXPECT_EQ(flex.stiffness(0, 1), 0.0);
  EXPECT_NEAR(flex.damping(0, 0), 2 * 0.01 * kPi, kTol);
  EXPECT_NEAR(flex.damping(1, 1), 2 * 0.02 * 4 * kPi, kTol);
  EXPECT_EQ(flex.damping(1, 0), 0.0);
  const GeometricStiffnessSpec& g = flex.geometric_stiffness;
  EXPECT_TRUE(g.present);
  EXPECT_FALSE(g.from_fe);
  ASSERT_EQ(g.cases.size(), 12u);  // kGeometricLoadCases; wdot_* omitted -> 0
  EXPECT_EQ(g.cases[0](1, 1), 0.2);                  // W_xx
  EXPECT_EQ(g.cases[8](0, 1), 0.01);                 // a_z
  EXPECT_EQ(g.cases[4], Eigen::MatrixXd::Zero(2, 2));  // W_xz omitted -> 0
  EXPECT_EQ(g.cases[11], Eigen::MatrixXd::Zero(2, 2));  // wdot_z omitted -> 0
  EXPECT_EQ(flex.xi0, Eigen::Vector2d(0.001, 0));
  EXPECT_EQ(flex.xi_dot0, Eigen::Vector2d(0, -0.002));
}

TEST(ModelFileTest, ReadsGoodSpacecraftHingesTypesAndSprings) {
  const ModelSpec spec = ReadGood("good_spacecraft.yaml");
  const HingeSpec& h1 = spec.hinges[0];
  EXPECT_EQ(h1.name, "hub_free");
  EXPECT_EQ(h1.p.body, kInertialBodyName);
  EXPECT_EQ(h1.q.body, "hub");
  EXPECT_EQ(h1.sequence, kinematics::EulerSequence::k123);
  for (const CoordinateSpec& c : h1.coordinates) EXPECT_EQ(c.mode, CoordinateMode::kFree);
  EXPECT_NEAR(h1.coordinates[2].rate, 3 * 2 * kPi / 60, kTol);  // 3 rpm
  EXPECT_EQ(h1.coordinates[3].initial, 1000.0);                // 1 km
  EXPECT_TRUE(h1.q.modal_translation.size() == 0);             // rigid body: empty

  const HingeSpec& root = Hinge(spec, "panel_root");
  EXPECT_EQ(root.loc.line, 55);  // the '- name:' line
  EXPECT_EQ(root.sequence, kinematics::EulerSequence::k321);
  EXPECT_EQ(root.p.position_B, Eigen::Vector3d(0, 1.2, 0));
  Eigen::Matrix3d Rz90;
  Rz90 << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  EXPECT_TRUE(root.p.R_BP0.isApprox(Rz90, 1e-15)) << root.p.R_BP0;
  EXPECT_EQ(root.q.modal_translation, Eigen::MatrixXd::Zero(3, 2));
  EXPECT_EQ(root.q.modal_rotation(0, 0), 0.5);
  EXPECT_EQ(root.q.modal_rotation(0, 1), 0.1);
  // revolute about P axis 1 with sequence 321 (axes z, y, x): theta3 is free.
  EXPECT_EQ(root.coordinates[0].mode, CoordinateMode::kLocked);
  EXPECT_EQ(root.coordinates[1].mode, CoordinateMode::kLocked);
  EXPECT_EQ(root.coordinates[2].mode, CoordinateMode::kFree);
  for (int i = 3; i < 6; ++i) EXPECT_EQ(root.coordinates[i].mode, CoordinateMode::kLocked);
  const CoordinateSpec& theta3 = root.coordinates[2];
  EXPECT_NEAR(theta3.initial, 5 * kPi / 180, kTol);
  EXPECT_EQ(theta3.loc.line, 66);  // the 'theta3:' key
  const SpringSpec& spring = theta3.spring;
  EXPECT_TRUE(spring.present);
  EXPECT_EQ(spring.loc.line, 68);
  EXPECT_EQ(spring.table_x, (std::vector<double>{-1, 0, 1}));
  EXPECT_EQ(spring.table_force, (std::vector<double>{-200, 0, 200}));
  EXPECT_EQ(spring.damping, 2.0);
  EXPECT_EQ(spring.stiffness, 0.0);

  const HingeSpec& axle = Hinge(spec, "wheel_axle");
  EXPECT_EQ(axle.coordinates[2].mode, CoordinateMode::kPrescribed);
  const TimeFunctionSpec& spin = axle.coordinates[2].prescribed;
  EXPECT_EQ(spin.kind, TimeFunctionSpec::Kind::kSpinUp);
  EXPECT_NEAR(spin.final_rate, 200 * kPi, 1e-10);  // 6000 rpm
  EXPECT_EQ(spin.duration, 30.0);
  EXPECT_EQ(spin.value0, 0.0);
}

TEST(ModelFileTest, ReadsGoodSpacecraftEveryPrescribedType) {
  const ModelSpec spec = ReadGood("good_spacecraft.yaml");
  const HingeSpec& gimbal = Hinge(spec, "gimbal");
  EXPECT_EQ(gimbal.sequence, kinematics::EulerSequence::k123);  // "xyz"
  const auto& c = gimbal.coordinates;
  ASSERT_EQ(c[0].mode, CoordinateMode::kPrescribed);
  EXPECT_EQ(c[0].prescribed.kind, TimeFunctionSpec::Kind::kConstantRate);
  EXPECT_NEAR(c[0].prescribed.value0, 10 * kPi / 180, kTol);
  EXPECT_NEAR(c[0].prescribed.rate, kPi / 180, kTol);
  // mode inferred from the 'prescribed' section.
  ASSERT_EQ(c[1].mode, CoordinateMode::kPrescribed);
  EXPECT_EQ(c[1].prescribed.kind, TimeFunctionSpec::Kind::kPolynomial);
  EXPECT_EQ(c[1].prescribed.coefficients, (std::vector<double>{0, 0.1, 0.01}));
  ASSERT_EQ(c[2].mode, CoordinateMode::kPrescribed);
  EXPECT_EQ(c[2].prescribed.kind, TimeFunctionSpec::Kind::kSinusoid);
  EXPECT_NEAR(c[2].prescribed.amplitude, 5 * kPi / 180, kTol);
  EXPECT_NEAR(c[2].prescribed.frequency, kPi, kTol);  // 0.5 Hz = pi rad/s
  EXPECT_NEAR(c[2].prescribed.phase, kPi / 2, kTol);
  EXPECT_EQ(c[2].prescribed.offset, 0.0);
  ASSERT_EQ(c[3].mode, CoordinateMode::kPrescribed);
  EXPECT_EQ(c[3].prescribed.kind, TimeFunctionSpec::Kind::kTable);
  EXPECT_EQ(c[3].prescribed.table_time, (std::vector<double>{0, 1, 2}));
  ASSERT_EQ(c[3].prescribed.table_value.size(), 3u);
  EXPECT_DOUBLE_EQ(c[3].prescribed.table_value[1], 0.002);
  EXPECT_DOUBLE_EQ(c[3].prescribed.table_value[2], 0.005);
  EXPECT_EQ(c[4].mode, CoordinateMode::kLocked);  // omitted: locked at 0
  EXPECT_EQ(c[4].initial, 0.0);
  ASSERT_EQ(c[5].mode, CoordinateMode::kFree);
  EXPECT_EQ(c[5].initial, 0.01);
  EXPECT_TRUE(c[5].spring.present);
  EXPECT_EQ(c[5].spring.stiffness, 1000.0);  // 1 kN/m
  EXPECT_EQ(c[5].spring.damping, 10.0);
  EXPECT_DOUBLE_EQ(c[5].spring.neutral, 0.01);
  EXPECT_TRUE(c[5].spring.table_x.empty());
}

TEST(ModelFileTest, ReadsGoodFiniteElementBoom) {
  const ModelSpec spec = ReadGood("good_fe_boom.yaml");
  EXPECT_EQ(spec.name, "fe_boom");
  // No simulation section: defaults.
  EXPECT_EQ(spec.simulation.t_end, SimulationSpec{}.t_end);
  EXPECT_EQ(spec.simulation.method, IntegrationMethod::kAdams);
  const BodySpec& boom = Body(spec, "boom");
  EXPECT_FALSE(boom.mass_properties_given);
  ASSERT_TRUE(boom.flexible.has_value());
  const FlexibleSpec& flex = *boom.flexible;
  EXPECT_EQ(flex.source, FlexibleSpec::Source::kFiniteElement);
  EXPECT_EQ(flex.num_modes, 2);
  const FiniteElementSpec& fe = flex.fe;
  ASSERT_EQ(fe.node_positions_B.rows(), 3);
  EXPECT_EQ(fe.node_positions_B.row(2), Eigen::RowVector3d(2, 0, 0));
  ASSERT_EQ(fe.mass_matrix.rows(), 18);
  ASSERT_EQ(fe.mass_matrix.cols(), 18);
  // Node order: DOF 6*node + component. Translational masses 1, 2, 3; rotary 0.1, 0.2, 0.3.
  EXPECT_EQ(fe.mass_matrix(6 * 0 + 0, 6 * 0 + 0), 1.0);
  EXPECT_EQ(fe.mass_matrix(6 * 1 + 2, 6 * 1 + 2), 2.0);
  EXPECT_EQ(fe.mass_matrix(6 * 2 + 1, 6 * 2 + 1), 3.0);
  EXPECT_EQ(fe.mass_matrix(6 * 2 + 4, 6 * 2 + 4), 0.3);
  EXPECT_EQ(fe.mass_matrix(6 * 1 + 3, 6 * 1 + 3), 0.2);
  // The coupling between node 1 y (report row 4) and node 2 rz (report row 17).
  EXPECT_EQ(fe.mass_matrix(6 * 1 + 1, 6 * 2 + 5), 0.05);
  EXPECT_EQ(fe.mass_matrix(6 * 2 + 5, 6 * 1 + 1), 0.05);
  // node 0 z (report row 6, node row 2) with node 2 x (report row 2, node row 12).
  EXPECT_EQ(fe.mass_matrix(6 * 0 + 2, 6 * 2 + 0), 0.07);
  EXPECT_EQ(fe.mass_matrix(6 * 2 + 0, 6 * 0 + 2), 0.07);
  EXPECT_NEAR(fe.mass_matrix.sum(), 3 * (1 + 2 + 3) + 3 * (0.1 + 0.2 + 0.3) + 0.1 + 0.14, 1e-12);
  ASSERT_EQ(fe.mode_shapes.rows(), 18);
  ASSERT_EQ(fe.mode_shapes.cols(), 2);
  EXPECT_EQ(fe.mode_shapes(6 * 1 + 1, 0), 0.25);   // h_y node 1
  EXPECT_EQ(fe.mode_shapes(6 * 2 + 1, 0), 1.0);    // h_y node 2
  EXPECT_EQ(fe.mode_shapes(6 * 1 + 5, 0), 0.5);    // sigma_z node 1
  EXPECT_EQ(fe.mode_shapes(6 * 2 + 2, 1), 1.2);    // h_z node 2
  EXPECT_EQ(fe.mode_shapes(6 * 2 + 4, 1), -1.2);   // sigma_y node 2
  EXPECT_NEAR(fe.mode_shapes.cwiseAbs().sum(), 0.25 + 1 + 0.5 + 1 + 0.3 + 1.2 + 0.6 + 1.2, 1e-12);
  ASSERT_EQ(fe.beam_elements.size(), 2u);
  EXPECT_EQ(fe.beam_elements[1], (std::array<int, 2>{1, 2}));
  EXPECT_EQ(fe.root_node, 0);
  EXPECT_EQ(flex.stiffness, Eigen::Vector2d(4, 9).asDiagonal().toDenseMatrix());
  EXPECT_EQ(flex.damping(1, 1), 0.02);
  EXPECT_TRUE(flex.geometric_stiffness.present);
  EXPECT_TRUE(flex.geometric_stiffness.from_fe);

  const HingeSpec& tip = Hinge(spec, "tip_joint");
  EXPECT_EQ(tip.p.fe_node, 2);
  EXPECT_EQ(tip.p.position_B, Eigen::Vector3d(2, 0, 0));  // defaults to the node position
  ASSERT_EQ(tip.p.modal_translation.rows(), 3);
  ASSERT_EQ(tip.p.modal_translation.cols(), 2);
  Eigen::MatrixXd h(3, 2), sigma(3, 2);
  h << 0, 0, 1.0, 0, 0, 1.2;
  sigma << 0, 0, 0, -1.2, 1.0, 0;
  EXPECT_EQ(tip.p.modal_translation, h);
  EXPECT_EQ(tip.p.modal_rotation, sigma);
  EXPECT_EQ(tip.coordinates[3].mode, CoordinateMode::kFree);  // prismatic along x
  EXPECT_DOUBLE_EQ(tip.coordinates[3].initial, 0.02);
  EXPECT_DOUBLE_EQ(tip.coordinates[3].rate, 0.001);
  for (int i : {0, 1, 2, 4, 5}) EXPECT_EQ(tip.coordinates[i].mode, CoordinateMode::kLocked);
  const HingeSpec& boom_root = Hinge(spec, "boom_root");
  EXPECT_EQ(boom_root.q.fe_node, 0);
  EXPECT_EQ(boom_root.q.modal_translation, Eigen::MatrixXd::Zero(3, 2));
  for (const CoordinateSpec& c : boom_root.coordinates) EXPECT_EQ(c.mode, CoordinateMode::kLocked);
  const HingeSpec& bus = Hinge(spec, "bus_hinge");
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(bus.coordinates[i].mode, i < 3 ? CoordinateMode::kFree : CoordinateMode::kLocked);
  }
}

TEST(ModelFileTest, FiniteElementMassPropertiesGivenAreKept) {
  const std::string text =
      "flexdyn_model: 1\n"
      "bodies:\n"
      "  - name: boom\n"
      "    mass: 20.5\n"
      "    inertia: {xx: 1, yy: 2, zz: 3}\n"
      "    flexible:\n"
      "      finite_element:\n"
      "        nodes: {file: fe_boom_nodes.csv}\n"
      "        mass_matrix: {file: fe_boom_mass.txt}\n"
      "        mode_shapes: {file: fe_boom_modes.csv}\n"
      "        dof_order: report\n"
      "      modes: 1\n"
      "      stiffness: {frequencies: [3 rad/s]}\n"
      "hinges:\n"
      "  - {name: h, p: {body: inertial}, q: {body: boom}, type: fixed}\n";
  Diagnostics diagnostics;
  const ModelSpec spec = ReadModelText(text, DataPath("in_memory.yaml"), &diagnostics);
  // One expected warning: frequencies assume mass-normalised modes, these are not.
  ASSERT_EQ(diagnostics.num_errors(), 0) << diagnostics.FormatAll();
  EXPECT_EQ(diagnostics.num_warnings(), 1) << diagnostics.FormatAll();
  EXPECT_NE(diagnostics.items()[0].message.find("not mass-normalised"), std::string::npos);
  ASSERT_EQ(spec.bodies.size(), 1u);
  EXPECT_TRUE(spec.bodies[0].mass_properties_given);
  EXPECT_EQ(spec.bodies[0].mass, 20.5);
  EXPECT_EQ(spec.bodies[0].flexible->num_modes, 1);               // modes: 1 keeps mode 1 only
  EXPECT_EQ(spec.bodies[0].flexible->fe.mode_shapes.cols(), 1);
  EXPECT_EQ(spec.bodies[0].flexible->stiffness(0, 0), 9.0);
  EXPECT_EQ(spec.name, "in_memory");  // no name: the file stem
}

TEST(ModelFileTest, ExplicitCoordinatesOverrideTypeExpansion) {
  const std::string text =
      "flexdyn_model: 1\n"
      "bodies: [{name: b, mass: 1, inertia: {xx: 1, yy: 1, zz: 1}}]\n"
      "hinges:\n"
      "  - name: h\n"
      "    p: {body: inertial}\n"
      "    q: {body: b}\n"
      "    type: spherical\n"
      "    coordinates:\n"
      "      theta2: {mode: locked, initial: 0.25}\n"
      "      y: {mode: free, rate: 2}\n";
  Diagnostics diagnostics;
  const ModelSpec spec = ReadModelText(text, "mem.yaml", &diagnostics);
  ASSERT_FALSE(diagnostics.has_errors()) << diagnostics.FormatAll();
  const auto& c = spec.hinges.at(0).coordinates;
  EXPECT_EQ(c[0].mode, CoordinateMode::kFree);
  EXPECT_EQ(c[1].mode, CoordinateMode::kLocked);
  EXPECT_EQ(c[1].initial, 0.25);
  EXPECT_EQ(c[2].mode, CoordinateMode::kFree);
  EXPECT_EQ(c[3].mode, CoordinateMode::kLocked);
  EXPECT_EQ(c[4].mode, CoordinateMode::kFree);
  EXPECT_EQ(c[4].rate, 2.0);
  EXPECT_EQ(c[5].mode, CoordinateMode::kLocked);
}

TEST(ModelFileTest, DocumentationOverviewExampleIsValid) {
  // The first yaml block of docs/model-format.md is a complete model; keep it readable.
  std::ifstream in(test::SourcePath("docs/model-format.md"));
  std::ostringstream doc;
  doc << in.rdbuf();
  const std::string text = doc.str();
  const size_t begin = text.find("```yaml\n");
  ASSERT_NE(begin, std::string::npos);
  const size_t end = text.find("```", begin + 8);
  ASSERT_NE(end, std::string::npos);
  Diagnostics diagnostics;
  const ModelSpec spec =
      ReadModelText(text.substr(begin + 8, end - begin - 8), "overview.yaml", &diagnostics);
  EXPECT_EQ(diagnostics.items().size(), 0u) << diagnostics.FormatAll();
  EXPECT_EQ(spec.name, "spinner");
  ASSERT_EQ(spec.hinges.size(), 2u);
  EXPECT_EQ(spec.hinges[1].coordinates[2].mode, CoordinateMode::kPrescribed);
  EXPECT_NEAR(spec.hinges[1].coordinates[2].prescribed.rate, 20 * kPi, 1e-12);  // 600 rpm
}

TEST(ModelFileTest, RoundTripReadWriteReadGivesTheSameSpec) {
  for (const char* name : {"good_spacecraft.yaml", "good_fe_boom.yaml"}) {
    SCOPED_TRACE(name);
    const ModelSpec first = ReadGood(name);
    const std::string path = test::ScratchPath(std::string("roundtrip_") + name);
    std::string error;
    ASSERT_TRUE(WriteModelFile(first, path, &error)) << error;
    Diagnostics diagnostics;
    const ModelSpec second = ReadModelFile(path, &diagnostics);
    EXPECT_EQ(diagnostics.items().size(), 0u) << diagnostics.FormatAll();
    test::ExpectSameSpec(first, second);
    // Writing the re-read spec gives byte-identical text (the format is stable).
    EXPECT_EQ(FormatModelText(first), FormatModelText(second));
  }
}

TEST(ModelFileTest, RoundTripOfEverySample) {
  // The shipped samples (written by hand, independently of the writer) must read cleanly and
  // survive Read -> Write -> Read unchanged.
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::SourcePath("samples"))) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    ++count;
    Diagnostics diagnostics;
    const ModelSpec first = ReadModelFile(entry.path().string(), &diagnostics);
    ASSERT_FALSE(diagnostics.has_errors()) << diagnostics.FormatAll();
    const std::string path = test::ScratchPath("roundtrip_sample_" + entry.path().filename().string());
    std::string error;
    ASSERT_TRUE(WriteModelFile(first, path, &error)) << error;
    Diagnostics again;
    const ModelSpec second = ReadModelFile(path, &again);
    EXPECT_FALSE(again.has_errors()) << again.FormatAll();
    test::ExpectSameSpec(first, second);
  }
  EXPECT_GT(count, 0);
}

TEST(ModelFileTest, AngularAccelerationGeometricCasesRoundTrip) {
  // The wdot_* cases (docs/model-format.md "geometric_stiffness") are written by name and read
  // back; the file of good_spacecraft.yaml, which predates them, has them zero.
  ModelSpec first = ReadGood("good_spacecraft.yaml");
  GeometricStiffnessSpec& g = first.bodies[1].flexible->geometric_stiffness;
  ASSERT_EQ(g.cases.size(), 12u);
  EXPECT_TRUE(g.cases[10].isZero(0.0));
  g.cases[10] = (Eigen::Matrix2d() << 0.3, -0.05, -0.05, 0.7).finished();  // wdot_y
  const std::string path = test::ScratchPath("roundtrip_wdot.yaml");
  std::string error;
  ASSERT_TRUE(WriteModelFile(first, path, &error)) << error;
  EXPECT_NE(FormatModelText(first).find("wdot_y"), std::string::npos);
  Diagnostics diagnostics;
  const ModelSpec second = ReadModelFile(path, &diagnostics);
  EXPECT_EQ(diagnostics.items().size(), 0u) << diagnostics.FormatAll();
  EXPECT_EQ(second.bodies[1].flexible->geometric_stiffness.cases[10], g.cases[10]);
  test::ExpectSameSpec(first, second);
}

TEST(ModelFileTest, RoundTripDetectsAChange) {
  // The comparison used above must be able to fail.
  ModelSpec a = ReadGood("good_spacecraft.yaml");
  ModelSpec b = a;
  b.hinges[3].coordinates[2].prescribed.phase += 1e-15;
  EXPECT_FALSE(test::SameSpec(a, b));
  b = a;
  b.bodies[1].flexible->integrals.c[2](2, 2) = 0.1000000000000001;
  EXPECT_FALSE(test::SameSpec(a, b));
  EXPECT_TRUE(test::SameSpec(a, a));
}

// A finite-element body with a 180 x 180 mass matrix; random values (fixed seed) exercise the
// shortest round-trip number formatting.
ModelSpec MakeLargeFiniteElementSpec() {
  std::srand(7);
  const int nodes = 30, modes = 16;
  ModelSpec spec;
  spec.name = "large";
  BodySpec body;
  body.name = "boom";
  body.mass_properties_given = false;
  FlexibleSpec flex;
  flex.source = FlexibleSpec::Source::kFiniteElement;
  flex.num_modes = modes;
  flex.fe.node_positions_B = Eigen::MatrixXd::Random(nodes, 3);
  const Eigen::MatrixXd m = Eigen::MatrixXd::Random(6 * nodes, 6 * nodes);
  flex.fe.mass_matrix = m * m.transpose();
  flex.fe.mode_shapes = Eigen::MatrixXd::Random(6 * nodes, modes);
  flex.stiffness = Eigen::MatrixXd::Random(modes, modes);
  flex.damping = Eigen::MatrixXd::Zero(modes, modes);
  flex.xi0 = Eigen::VectorXd::Zero(modes);
  flex.xi_dot0 = Eigen::VectorXd::Zero(modes);
  body.flexible = flex;
  spec.bodies.push_back(body);
  HingeSpec hinge;
  hinge.name = "root";
  hinge.p.body = kInertialBodyName;
  hinge.q.body = "boom";
  hinge.q.fe_node = 0;
  hinge.q.position_B = flex.fe.node_positions_B.row(0).transpose();
  hinge.q.modal_translation = flex.fe.mode_shapes.topRows(3);
  hinge.q.modal_rotation = flex.fe.mode_shapes.middleRows(3, 3);
  spec.hinges.push_back(hinge);
  return spec;
}

TEST(ModelFileTest, LargeMatricesGoToSideFilesAndRoundTrip) {
  const ModelSpec spec = MakeLargeFiniteElementSpec();
  const std::filesystem::path dir = test::ScratchPath("side_file_write");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "large.yaml").string();
  std::string error;
  ASSERT_TRUE(WriteModelFile(spec, path, &error)) << error;
  // 180 x 180 and 180 x 16 exceed kSideFileEntries; 30 x 3 nodes and 16 x 16 stiffness do not.
  EXPECT_TRUE(std::filesystem::exists(dir / "large.boom.mass_matrix.txt"));
  EXPECT_TRUE(std::filesystem::exists(dir / "large.boom.mode_shapes.txt"));
  EXPECT_FALSE(std::filesystem::exists(dir / "large.boom.nodes.txt"));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir),
                          std::filesystem::directory_iterator()),
            3);
  Diagnostics diagnostics;
  const ModelSpec back = ReadModelFile(path, &diagnostics);
  EXPECT_EQ(diagnostics.num_errors(), 0) << diagnostics.FormatAll();
  test::ExpectSameSpec(spec, back);

  // Everything inline on request: one file, same spec.
  const std::string inline_path = (dir / "inline.yaml").string();
  ASSERT_TRUE(WriteModelFile(spec, inline_path, &error, -1)) << error;
  EXPECT_FALSE(std::filesystem::exists(dir / "inline.boom.mass_matrix.txt"));
  Diagnostics inline_diagnostics;
  test::ExpectSameSpec(spec, ReadModelFile(inline_path, &inline_diagnostics));
  EXPECT_EQ(inline_diagnostics.num_errors(), 0) << inline_diagnostics.FormatAll();
}

TEST(ModelFileTest, WriteIsAtomicAndKeepsNoTemporaryFiles) {
  const ModelSpec spec = ReadGood("good_spacecraft.yaml");
  const std::filesystem::path dir = test::ScratchPath("atomic_write");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "model.yaml").string();
  {
    std::ofstream old(path);
    old << "old content\n";
  }
  std::string error;
  ASSERT_TRUE(WriteModelFile(spec, path, &error)) << error;
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(entry.path().filename(), "model.yaml");
  }
  EXPECT_EQ(files, 1);
  std::ifstream in(path);
  std::string first_line;
  std::getline(in, first_line);
  EXPECT_NE(first_line, "old content");
  // A directory that does not exist: an error, no exception.
  EXPECT_FALSE(WriteModelFile(spec, (dir / "no_such_dir" / "m.yaml").string(), &error));
  EXPECT_NE(error.find("temporary"), std::string::npos) << error;
}

}  // namespace
}  // namespace flexdyn::io
