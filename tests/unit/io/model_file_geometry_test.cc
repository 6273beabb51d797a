// Tests the display-only model-file parts of core/io/model_file_geometry.cc: per-body `geometry:`
// shapes and the top-level `layout:` (docs/model-format.md "geometry", "layout"). References: the
// values written by hand in the texts below, converted to SI by hand (30 cm = 0.3 m, 1 mm per file
// unit = 0.001, "#ff8000" = [1, 128/255, 0], Rz(90 deg) written out); expected diagnostic lines
// and columns are read off the texts (the column of a marker substring on the expected line).
// Round trips compare FormatModelText of two independently read specs, for every shipped sample.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/io/matrix_file.h"
#include "core/io/model_file.h"
#include "core/io/model_file_geometry.h"
#include "model_spec_compare.h"
#include "test_paths.h"

namespace flexdyn::io {
namespace {

namespace fs = std::filesystem;

std::string DataPath(const std::string& name) {
  return test::SourcePath("tests/unit/io/data/" + name);
}

// A fresh scratch directory with the mesh files meshes/bus.stl and antenna.OBJ (their content is
// never parsed by the reader).
// ctest runs the tests of this file in parallel processes: one directory per test.
fs::path MakeModelDir(const std::string& name) {
  const fs::path dir =
      test::ScratchPath(name + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::remove_all(dir);
  fs::create_directories(dir / "meshes");
  std::ofstream(dir / "meshes" / "bus.stl") << "solid bus\nendsolid bus\n";
  std::ofstream(dir / "antenna.OBJ") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  return dir;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A rigid body `bus` (geometry on line 7) and the 3-node FE boom of good_fe_boom.yaml (geometry
// on line 17), hinged inertial-bus-boom; `tail` goes after the hinges (line 21 on).
std::string Model(const std::string& bus_shape, const std::string& boom_shape = "{type: fe_mesh}",
                  const std::string& tail = "") {
  return "flexdyn_model: 1\n"                                                       // 1
         "bodies:\n"                                                                // 2
         "  - name: bus\n"                                                          // 3
         "    mass: 500\n"                                                          // 4
         "    inertia: {xx: 100, yy: 100, zz: 80}\n"                                // 5
         "    geometry:\n"                                                          // 6
         "      - " + bus_shape + "\n"                                              // 7
         "  - name: boom\n"                                                         // 8
         "    flexible:\n"                                                          // 9
         "      finite_element:\n"                                                  // 10
         "        nodes: {file: " + DataPath("fe_boom_nodes.csv") + "}\n"           // 11
         "        mass_matrix: {file: " + DataPath("fe_boom_mass.txt") + "}\n"      // 12
         "        mode_shapes: {file: " + DataPath("fe_boom_modes.csv") + "}\n"     // 13
         "        dof_order: report\n"                                              // 14
         "      stiffness: {diagonal: [4.0, 9.0]}\n"                                // 15
         "    geometry:\n"                                                          // 16
         "      - " + boom_shape + "\n"                                             // 17
         "hinges:\n"                                                                // 18
         "  - {name: h1, p: {body: inertial}, q: {body: bus}, type: spherical}\n"   // 19
         "  - {name: h2, p: {body: bus}, q: {body: boom, fe_node: 0}, type: fixed}\n"  // 20
         + tail;
}

// Checks that `diagnostics` holds a diagnostic of `severity` at `line` of `text`, at the column
// where `marker` starts on that line, with field path `field`, `message` in its message and
// `hint` in its hint.
void Expect(const Diagnostics& diagnostics, const std::string& text, const std::string& path,
            int line, const std::string& marker, const std::string& field,
            const std::string& message, const std::string& hint = "",
            Severity severity = Severity::kError) {
  std::istringstream lines(text);
  std::string line_text;
  for (int i = 0; i < line; ++i) std::getline(lines, line_text);
  const size_t at = line_text.find(marker);
  ASSERT_NE(at, std::string::npos) << "marker '" << marker << "' not on line " << line << ": "
                                   << line_text;
  const int column = static_cast<int>(at) + 1;
  for (const Diagnostic& d : diagnostics.items()) {
    if (d.field != field || d.message.find(message) == std::string::npos) continue;
    EXPECT_EQ(d.severity, severity) << Diagnostics::Format(d);
    EXPECT_EQ(d.loc.file, path) << Diagnostics::Format(d);
    EXPECT_EQ(d.loc.line, line) << Diagnostics::Format(d);
    EXPECT_EQ(d.loc.column, column) << Diagnostics::Format(d);
    EXPECT_NE(d.hint.find(hint), std::string::npos) << Diagnostics::Format(d);
    // What the CLI prints: file:line:col: error: field: message
    EXPECT_EQ(Diagnostics::Format(d).rfind(path + ":" + std::to_string(line) + ":" +
                                               std::to_string(column) + ": ",
                                           0),
              0u)
        << Diagnostics::Format(d);
    return;
  }
  ADD_FAILURE() << "no diagnostic " << field << ": " << message << "\namong:\n"
                << diagnostics.FormatAll();
}

// Reads Model(...) text located in the scratch model directory.
struct Read {
  std::string path, text;
  Diagnostics diagnostics;
  ModelSpec spec;
  Read(const std::string& bus_shape, const std::string& boom_shape = "{type: fe_mesh}",
       const std::string& tail = "") {
    path = (MakeModelDir("geometry_diagnostics") / "model.yaml").string();
    text = Model(bus_shape, boom_shape, tail);
    spec = ReadModelText(text, path, &diagnostics);
  }
  void Error(int line, const std::string& marker, const std::string& field,
             const std::string& message, const std::string& hint = "") const {
    Expect(diagnostics, text, path, line, marker, field, message, hint);
  }
};

TEST(ModelFileGeometry, ValidModelReadsWithoutDiagnostics) {
  const Read r("{type: sphere, radius: 1}");
  EXPECT_EQ(r.diagnostics.items().size(), 0u) << r.diagnostics.FormatAll();
  ASSERT_EQ(r.spec.bodies.size(), 2u);
  ASSERT_EQ(r.spec.bodies[1].geometry.size(), 1u);
  EXPECT_EQ(r.spec.bodies[1].geometry[0].type, GeometrySpec::Type::kFeMesh);
  EXPECT_EQ(r.spec.bodies[0].geometry[0].loc.line, 7);
  EXPECT_EQ(r.spec.bodies[0].geometry[0].loc.column, 9);  // the '{' of the shape
}

// ---------------------------------------------------------------------------------------------
// Every shape type, the layout, and round trips

// Line numbers of the shapes are used by the loc checks below.
std::string EveryTypeModel(const fs::path& dir) {
  return "flexdyn_model: 1\n"
         "name: display\n"
         "bodies:\n"
         "  - name: bus\n"
         "    mass: 500\n"
         "    inertia: {xx: 100, yy: 100, zz: 80}\n"
         "    geometry:\n"
         "      - {type: box, size: [1.2, 1 m, 80 cm], position: [0, 0, 30 cm], "
         "color: \"#ff8000\", opacity: 0.5}\n"
         "      - type: cylinder\n"
         "        radius: 10 cm\n"
         "        length: 0.5\n"
         "        axis: x\n"
         "        orientation: {sequence: \"123\", angles: [0, 0, 90 deg]}\n"
         "      - {type: sphere, radius: 0.2, position: [0.6, 0, 0], color: [0.1, 0.2, 0.3]}\n"
         "      - {type: cone, radius: 0.15, length: 0.3, axis: y}\n"
         "      - {type: mesh, file: meshes/bus.stl, scale: 1 mm, "
         "orientation: {matrix: [[0, -1, 0], [1, 0, 0], [0, 0, 1]]}}\n"
         "      - {type: mesh, file: " + (dir / "antenna.OBJ").string() + "}\n"
         "  - name: boom\n"
         "    flexible:\n"
         "      finite_element:\n"
         "        nodes: {file: " + DataPath("fe_boom_nodes.csv") + "}\n"
         "        mass_matrix: {file: " + DataPath("fe_boom_mass.txt") + "}\n"
         "        mode_shapes: {file: " + DataPath("fe_boom_modes.csv") + "}\n"
         "        dof_order: report\n"
         "      stiffness: {diagonal: [4.0, 9.0]}\n"
         "    geometry:\n"
         "      - {type: fe_mesh, triangles: [[0, 1, 2], [2, 1, 0]], color: \"#00FF00\"}\n"
         "  - name: tip\n"
         "    mass: 2\n"
         "    inertia: {xx: 0.01, yy: 0.01, zz: 0.01}\n"
         "hinges:\n"
         "  - {name: h1, p: {body: inertial}, q: {body: bus}, type: spherical}\n"
         "  - {name: h2, p: {body: bus}, q: {body: boom, fe_node: 0}, type: fixed}\n"
         "  - {name: h3, p: {body: boom, fe_node: 2}, q: {body: tip}, type: fixed}\n"
         "layout:\n"
         "  nodes:\n"
         "    inertial: [0, 0]\n"
         "    bus: [120, 40]\n"
         "    boom: [240.5, -16]\n";
}

TEST(ModelFileGeometry, ReadsEveryShapeTypeAndTheLayoutInSi) {
  const fs::path dir = MakeModelDir("geometry_every_type");
  const std::string path = (dir / "display.yaml").string();
  Diagnostics diagnostics;
  const ModelSpec spec = ReadModelText(EveryTypeModel(dir), path, &diagnostics);
  ASSERT_EQ(diagnostics.items().size(), 0u) << diagnostics.FormatAll();
  using Type = GeometrySpec::Type;
  const std::vector<GeometrySpec>& bus = spec.bodies[0].geometry;
  ASSERT_EQ(bus.size(), 6u);

  EXPECT_EQ(bus[0].type, Type::kBox);
  EXPECT_EQ(bus[0].loc.line, 8);
  EXPECT_EQ(bus[0].size, Eigen::Vector3d(1.2, 1.0, 0.8));
  EXPECT_EQ(bus[0].position_B, Eigen::Vector3d(0, 0, 0.3));
  ASSERT_TRUE(bus[0].color.has_value());
  EXPECT_EQ(*bus[0].color, Eigen::Vector3d(1.0, 128 / 255.0, 0.0));
  EXPECT_EQ(bus[0].opacity, 0.5);
  EXPECT_EQ(bus[0].R_BG, Eigen::Matrix3d::Identity());

  EXPECT_EQ(bus[1].type, Type::kCylinder);
  EXPECT_EQ(bus[1].loc.line, 9);
  EXPECT_DOUBLE_EQ(bus[1].radius, 0.1);
  EXPECT_EQ(bus[1].length, 0.5);
  EXPECT_EQ(bus[1].axis, 0);
  Eigen::Matrix3d Rz90;
  Rz90 << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  EXPECT_TRUE(bus[1].R_BG.isApprox(Rz90, 1e-15)) << bus[1].R_BG;
  EXPECT_FALSE(bus[1].color.has_value());
  EXPECT_EQ(bus[1].opacity, 1.0);

  EXPECT_EQ(bus[2].type, Type::kSphere);
  EXPECT_EQ(bus[2].radius, 0.2);
  EXPECT_EQ(*bus[2].color, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(bus[3].type, Type::kCone);
  EXPECT_EQ(bus[3].axis, 1);
  EXPECT_EQ(bus[3].length, 0.3);

  EXPECT_EQ(bus[4].type, Type::kMesh);
  EXPECT_EQ(bus[4].mesh_file, "meshes/bus.stl");  // as written, relative to the model file
  EXPECT_EQ(bus[4].mesh_scale, 0.001);
  EXPECT_EQ(bus[4].R_BG, Rz90);
  EXPECT_EQ(ResolveSidePath(bus[4].mesh_file, spec.source_file),
            (dir / "meshes" / "bus.stl").string());
  EXPECT_EQ(bus[5].mesh_file, (dir / "antenna.OBJ").string());  // extension case ignored
  EXPECT_EQ(bus[5].mesh_scale, 1.0);

  const std::vector<GeometrySpec>& boom = spec.bodies[1].geometry;
  ASSERT_EQ(boom.size(), 1u);
  EXPECT_EQ(boom[0].type, Type::kFeMesh);
  EXPECT_EQ(boom[0].triangles, (std::vector<std::array<int, 3>>{{0, 1, 2}, {2, 1, 0}}));
  EXPECT_EQ(*boom[0].color, Eigen::Vector3d(0, 1, 0));
  EXPECT_TRUE(spec.bodies[2].geometry.empty());  // the viewer's default

  ASSERT_EQ(spec.layout.node_positions.size(), 3u);
  EXPECT_EQ(spec.layout.node_positions.at("inertial"), Eigen::Vector2d(0, 0));
  EXPECT_EQ(spec.layout.node_positions.at("bus"), Eigen::Vector2d(120, 40));
  EXPECT_EQ(spec.layout.node_positions.at("boom"), Eigen::Vector2d(240.5, -16));
  EXPECT_EQ(spec.layout.loc.line, 35);
}

TEST(ModelFileGeometry, LayoutAndEveryShapeTypeRoundTrip) {
  const fs::path dir = MakeModelDir("geometry_round_trip");
  const std::string path = (dir / "display.yaml").string();
  Diagnostics diagnostics;
  const ModelSpec first = ReadModelText(EveryTypeModel(dir), path, &diagnostics);
  ASSERT_EQ(diagnostics.items().size(), 0u) << diagnostics.FormatAll();
  const std::string out = (dir / "written.yaml").string();
  std::string error;
  ASSERT_TRUE(WriteModelFile(first, out, &error)) << error;
  const std::string written = ReadText(out);
  // Same directory: the relative mesh path is written as it was read; colours that are k/255
  // are written back as "#rrggbb".
  EXPECT_NE(written.find("file: meshes/bus.stl"), std::string::npos) << written;
  EXPECT_NE(written.find("color: \"#ff8000\""), std::string::npos) << written;
  EXPECT_NE(written.find("color: \"#00ff00\""), std::string::npos) << written;
  EXPECT_NE(written.find("layout:"), std::string::npos) << written;
  Diagnostics again;
  const ModelSpec second = ReadModelFile(out, &again);
  ASSERT_EQ(again.items().size(), 0u) << again.FormatAll();
  test::ExpectSameSpec(first, second);
  EXPECT_EQ(FormatModelText(first), FormatModelText(second));
  EXPECT_EQ(FormatModelText(first), written);

  // The comparison sees a change in the new parts.
  ModelSpec changed = second;
  changed.bodies[0].geometry[3].axis = 2;
  EXPECT_FALSE(test::SameSpec(first, changed));
  changed = second;
  changed.layout.node_positions["bus"].y() += 1;
  EXPECT_FALSE(test::SameSpec(first, changed));
}

TEST(ModelFileGeometry, EmptyGeometryAndLayoutAreNotWritten) {
  Diagnostics diagnostics;
  const ModelSpec spec = ReadModelFile(DataPath("good_fe_boom.yaml"), &diagnostics);
  ASSERT_FALSE(diagnostics.has_errors()) << diagnostics.FormatAll();
  for (const BodySpec& b : spec.bodies) EXPECT_TRUE(b.geometry.empty());
  EXPECT_TRUE(spec.layout.node_positions.empty());
  const std::string text = FormatModelText(spec);
  EXPECT_EQ(text.find("geometry"), std::string::npos);
  EXPECT_EQ(text.find("layout"), std::string::npos);
}

TEST(ModelFileGeometry, EverySampleRoundTripsToTheSameText) {
  // Read -> WriteModelFile into a scratch directory (large matrices go to side files there) ->
  // read: both specs format to the same text.
  const fs::path dir = test::ScratchPath("geometry_samples_round_trip");
  fs::remove_all(dir);
  fs::create_directories(dir);
  int count = 0;
  for (const auto& entry : fs::directory_iterator(test::SourcePath("samples"))) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    ++count;
    Diagnostics diagnostics;
    const ModelSpec first = ReadModelFile(entry.path().string(), &diagnostics);
    ASSERT_FALSE(diagnostics.has_errors()) << diagnostics.FormatAll();
    const std::string path = (dir / entry.path().filename()).string();
    std::string error;
    ASSERT_TRUE(WriteModelFile(first, path, &error)) << error;
    Diagnostics again;
    const ModelSpec second = ReadModelFile(path, &again);
    ASSERT_FALSE(again.has_errors()) << again.FormatAll();
    EXPECT_EQ(FormatModelText(first), FormatModelText(second));
    test::ExpectSameSpec(first, second);
  }
  EXPECT_GT(count, 10);
}

TEST(ModelFileGeometry, RelativeMeshPathsStayRelativeToTheWrittenFile) {
  EXPECT_EQ(RebaseRelativePath("meshes/a.stl", "/x/m.yaml", "/x/sub/n.yaml"), "../meshes/a.stl");
  EXPECT_EQ(RebaseRelativePath("meshes/a.stl", "/x/y/m.yaml", "/z/n.yaml"),
            "../x/y/meshes/a.stl");
  EXPECT_EQ(RebaseRelativePath("./a.stl", "/x/m.yaml", "/x/n.yaml"), "./a.stl");  // same dir
  EXPECT_EQ(RebaseRelativePath("/abs/a.stl", "/x/m.yaml", "/y/n.yaml"), "/abs/a.stl");
  EXPECT_EQ(RebaseRelativePath("a.stl", "", "/y/n.yaml"), "a.stl");  // spec built in code

  // Save as into another directory: the written path names the same mesh file.
  const fs::path dir = MakeModelDir("geometry_save_as");
  Diagnostics diagnostics;
  const ModelSpec first = ReadModelText(EveryTypeModel(dir), (dir / "display.yaml").string(),
                                        &diagnostics);
  ASSERT_EQ(diagnostics.items().size(), 0u) << diagnostics.FormatAll();
  fs::create_directories(dir / "copies");
  const std::string out = (dir / "copies" / "display.yaml").string();
  std::string error;
  ASSERT_TRUE(WriteModelFile(first, out, &error)) << error;
  EXPECT_NE(ReadText(out).find("file: ../meshes/bus.stl"), std::string::npos) << ReadText(out);
  Diagnostics again;
  const ModelSpec second = ReadModelFile(out, &again);
  ASSERT_EQ(again.items().size(), 0u) << again.FormatAll();
  EXPECT_EQ(second.bodies[0].geometry[4].mesh_file, "../meshes/bus.stl");
  EXPECT_TRUE(fs::equivalent(ResolveSidePath(second.bodies[0].geometry[4].mesh_file, out),
                             dir / "meshes" / "bus.stl"));
  EXPECT_EQ(second.bodies[0].geometry[5].mesh_file, (dir / "antenna.OBJ").string());
}

// ---------------------------------------------------------------------------------------------
// Diagnostics of geometry

TEST(ModelFileGeometry, ZeroOrNegativeDimensionsAreErrors) {
  Read("{type: box, size: [1, -2 cm, 1]}")
      .Error(7, "-2 cm", "bodies[bus].geometry[0].size[1]",
             "box size must be positive, got '-2 cm'");
  Read("{type: cylinder, radius: 0, length: 1}")
      .Error(7, "0,", "bodies[bus].geometry[0].radius", "radius must be positive", "> 0");
  Read("{type: cone, radius: 1, length: -3}")
      .Error(7, "-3", "bodies[bus].geometry[0].length", "length must be positive");
  Read("{type: sphere, radius: -5 cm}")
      .Error(7, "-5 cm", "bodies[bus].geometry[0].radius", "radius must be positive");
  Read("{type: mesh, file: meshes/bus.stl, scale: 0}")
      .Error(7, "0}", "bodies[bus].geometry[0].scale", "scale must be positive");
  Read("{type: box}").Error(7, "{", "bodies[bus].geometry[0]", "type box needs 'size'", "size");
  Read("{type: box, size: [1, 2]}")
      .Error(7, "size", "bodies[bus].geometry[0].size", "expected 3 values, got 2");
  Read("{type: box, size: [1, 2, 3 kg]}")
      .Error(7, "3 kg", "bodies[bus].geometry[0].size[2]", "expected length");
}

TEST(ModelFileGeometry, UnknownTypesAndKeysSuggestTheClosest) {
  Read("{type: cilinder, radius: 1, length: 1}")
      .Error(7, "cilinder", "bodies[bus].geometry[0].type", "unknown geometry type 'cilinder'",
             "did you mean 'cylinder'?");
  Read("{size: [1, 1, 1]}").Error(7, "{", "bodies[bus].geometry[0]", "shape has no type");
  Read("{type: box, size: [1, 1, 1], colour: [1, 0, 0]}")
      .Error(7, "colour", "bodies[bus].geometry[0].colour", "unknown key 'colour'",
             "did you mean 'color'?");
  Read("{type: sphere, radius: 1, length: 2}")
      .Error(7, "2}", "bodies[bus].geometry[0].length", "key 'length' is not used by type sphere",
             "keys of sphere: radius");
  Read("{type: cylinder, radius: 1, length: 1, axis: w}")
      .Error(7, "w}", "bodies[bus].geometry[0].axis", "unknown value 'w'");
  Read("{type: sphere, radius: 1}", "{type: fe_mesh, position: [0, 0, 1]}")
      .Error(17, "position", "bodies[boom].geometry[0].position",
             "key 'position' is not used by type fe_mesh");
  // A map where the list of shapes belongs.
  const Read r("{}");
  std::string text = r.text;
  text.replace(text.find("      - {}"), 10, "      {type: box}");
  Diagnostics d;
  ReadModelText(text, r.path, &d);
  Expect(d, text, r.path, 6, "geometry", "bodies[bus].geometry", "expected a list of shapes");
}

TEST(ModelFileGeometry, OrientationUsesTheMisalignmentSyntax) {
  Read("{type: box, size: [1, 1, 1], orientation: {angles: [0, 0]}}")
      .Error(7, "angles", "bodies[bus].geometry[0].orientation.angles", "expected 3 values");
  Read("{type: box, size: [1, 1, 1], orientation: {matrix: [[1, 0, 0], [0, 1, 0], [0, 0, 2]]}}")
      .Error(7, "matrix", "bodies[bus].geometry[0].orientation.matrix", "matrix is not a rotation");
  Read("{type: box, size: [1, 1, 1], orientation: {sequence: \"124\", angles: [0, 0, 0]}}")
      .Error(7, "\"124\"", "bodies[bus].geometry[0].orientation.sequence",
             "unknown Euler sequence '124'");
  Read("{type: box, size: [1, 1, 1], orientation: {sequence: \"123\"}}")
      .Error(7, "orientation", "bodies[bus].geometry[0].orientation",
             "orientation has neither angles nor matrix");
}

TEST(ModelFileGeometry, ColourAndOpacityOutOfRange) {
  Read("{type: sphere, radius: 1, color: [1.5, 0, 0]}")
      .Error(7, "1.5", "bodies[bus].geometry[0].color[0]",
             "colour component must be between 0 and 1, got '1.5'", "#rrggbb");
  Read("{type: sphere, radius: 1, color: [0, 0, -0.1]}")
      .Error(7, "-0.1", "bodies[bus].geometry[0].color[2]", "colour component must be between 0");
  Read("{type: sphere, radius: 1, color: \"#ff00zz\"}")
      .Error(7, "\"#ff00zz\"", "bodies[bus].geometry[0].color",
             "expected a colour [r, g, b] or \"#rrggbb\", got '#ff00zz'");
  Read("{type: sphere, radius: 1, color: red}")
      .Error(7, "red", "bodies[bus].geometry[0].color", "expected a colour");
  // Unquoted, '#' starts a YAML comment and the value is missing (block style to keep the key).
  const Read unquoted("type: sphere\n        radius: 1\n        color: #ff0000");
  Expect(unquoted.diagnostics, unquoted.text, unquoted.path, 9, "color",
         "bodies[bus].geometry[0].color", "value missing: expected a colour", "in quotes");
  Read("{type: sphere, radius: 1, opacity: 1.5}")
      .Error(7, "1.5", "bodies[bus].geometry[0].opacity", "opacity must be between 0 and 1",
             "0 is invisible");
  Read("{type: sphere, radius: 1, opacity: -0.5}")
      .Error(7, "-0.5", "bodies[bus].geometry[0].opacity", "opacity must be between 0 and 1");
}

TEST(ModelFileGeometry, MissingMeshFileIsAnErrorNamingTheFile) {
  const Read r("{type: mesh, file: meshes/missing.stl}");
  const std::string resolved = (fs::path(r.path).parent_path() / "meshes" / "missing.stl").string();
  r.Error(7, "meshes/missing.stl", "bodies[bus].geometry[0].file",
          "mesh file 'meshes/missing.stl' not found (looked for '" + resolved + "')",
          "relative to the directory of the model file");
  Read("{type: mesh, file: meshes/bus.ply}")
      .Error(7, "meshes/bus.ply", "bodies[bus].geometry[0].file",
             "mesh file 'meshes/bus.ply' is not an STL or OBJ file");
  Read("{type: mesh, file: meshes}")
      .Error(7, "meshes}", "bodies[bus].geometry[0].file", "is not an STL or OBJ file");
  Read("{type: mesh}").Error(7, "{", "bodies[bus].geometry[0]", "type mesh needs 'file'");
}

TEST(ModelFileGeometry, TrianglesMustBeNodeTriplesOfAnFeBody) {
  Read("{type: sphere, radius: 1}", "{type: fe_mesh, triangles: [[0, 1, 3]]}")
      .Error(17, "3]]", "bodies[boom].geometry[0].triangles[0][2]",
             "triangle 0: 3 is not a node of 'boom'", "here 0 to 2");
  Read("{type: sphere, radius: 1}", "{type: fe_mesh, triangles: [[0, 1, 2], [-1, 0, 1]]}")
      .Error(17, "-1", "bodies[boom].geometry[0].triangles[1][0]",
             "triangle 1: -1 is not a node of 'boom'");
  Read("{type: sphere, radius: 1}", "{type: fe_mesh, triangles: [[0, 1, 1]]}")
      .Error(17, "[0, 1, 1]", "bodies[boom].geometry[0].triangles[0]",
             "triangle 0 [0, 1, 1] does not join three different nodes");
  Read("{type: sphere, radius: 1}", "{type: fe_mesh, triangles: [[0, 1]]}")
      .Error(17, "triangles", "bodies[boom].geometry[0].triangles",
             "triangles have 2 entries per row, expected 3");
  Read("{type: sphere, radius: 1}", "{type: fe_mesh, triangles: [[0, 1, 1.5]]}")
      .Error(17, "1.5", "bodies[boom].geometry[0].triangles[0][2]", "expected an integer");
  // On a rigid body: fe_mesh itself and its triangles.
  const Read rigid("{type: fe_mesh, triangles: [[0, 1, 2]]}");
  rigid.Error(7, "fe_mesh", "bodies[bus].geometry[0].type",
              "type fe_mesh needs a finite_element body; 'bus' is rigid");
  rigid.Error(7, "triangles", "bodies[bus].geometry[0].triangles",
              "triangles need a finite_element body; 'bus' has no FE nodes");
  Read("{type: box, size: [1, 1, 1], triangles: [[0, 1, 2]]}")
      .Error(7, "triangles", "bodies[bus].geometry[0].triangles",
             "key 'triangles' is not used by type box");
}

// ---------------------------------------------------------------------------------------------
// Diagnostics of layout

TEST(ModelFileGeometry, LayoutDiagnostics) {
  const std::string ok = "{type: sphere, radius: 1}";
  const std::string boom = "{type: fe_mesh}";
  {
    const Read r(ok, boom, "layout:\n  nodes:\n    buss: [1, 2]\n    bus: [3, 4]\n");
    EXPECT_FALSE(r.diagnostics.has_errors()) << r.diagnostics.FormatAll();
    EXPECT_EQ(r.diagnostics.num_warnings(), 1) << r.diagnostics.FormatAll();
    Expect(r.diagnostics, r.text, r.path, 23, "buss", "layout.nodes.buss",
           "layout of unknown node 'buss': it is neither a body nor 'inertial'",
           "did you mean 'bus'?", Severity::kWarning);
    EXPECT_EQ(r.spec.layout.node_positions.size(), 2u);  // kept
    EXPECT_EQ(r.spec.layout.node_positions.at("buss"), Eigen::Vector2d(1, 2));
  }
  Read(ok, boom, "layout:\n  node:\n    bus: [1, 2]\n")
      .Error(22, "node", "layout.node", "unknown key 'node' in layout", "did you mean 'nodes'?");
  Read(ok, boom, "layout:\n  nodes:\n    bus: 120\n")
      .Error(23, "120", "layout.nodes.bus", "expected a list of numbers, got '120'");
  Read(ok, boom, "layout:\n  nodes:\n    bus: [1, 2, 3]\n")
      .Error(23, "bus", "layout.nodes.bus", "expected 2 values, got 3");
  Read(ok, boom, "layout:\n  nodes:\n    bus: [1 m, 2]\n")
      .Error(23, "1 m", "layout.nodes.bus[0]", "expected a plain number, got '1 m'");
  Read(ok, boom, "layout:\n  nodes: [1, 2]\n")
      .Error(22, "nodes", "layout.nodes", "expected layout nodes");
  Read(ok, boom, "layout: [1, 2]\n").Error(21, "layout", "layout", "expected layout");
  Read(ok, boom, "layout:\n  nodes:\n    bus: [1, 2]\n    bus: [3, 4]\n")
      .Error(24, "bus", "layout.nodes.bus", "duplicate key 'bus'");
}

}  // namespace
}  // namespace flexdyn::io
