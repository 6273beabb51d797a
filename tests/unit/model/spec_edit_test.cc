// Structural spec edits: names stay unique, removal takes the dependents (by the references the
// compiler resolves), renames follow every reference, and DescribeTopology's tree/loop split
// equals the compiler's (Model::loop_hinges) on every sample.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/io/model_file.h"
#include "core/model/model.h"
#include "core/model/spec_edit.h"
#include "test_paths.h"

namespace flexdyn {
namespace {

using io::SpecItem;
using io::SpecSection;

ModelSpec Sample(const std::string& name) {
  Diagnostics d;
  ModelSpec spec = io::ReadModelFile(test::SourcePath("samples/" + name), &d);
  EXPECT_FALSE(d.has_errors()) << d.FormatAll();
  return spec;
}

TEST(SpecEdit, BuildsAChainThatCompiles) {
  ModelSpec spec;
  spec.name = "chain";
  const std::string a = UniqueItemName(spec, SpecSection::kBody, "body");
  AddRigidBody(&spec, a);
  const std::string b = UniqueItemName(spec, SpecSection::kBody, "body");
  EXPECT_EQ(b, "body2");
  AddRigidBody(&spec, b);
  AddHinge(&spec, "h1", kInertialBodyName, a);
  AddHinge(&spec, "h2", a, b);
  AddWheel(&spec, "rw", b);
  EXPECT_EQ(UniqueItemName(spec, SpecSection::kBody, kInertialBodyName), "inertial2");
  Diagnostics d;
  const std::shared_ptr<const Model> model = Compile(spec, CompileOptions{}, &d);
  ASSERT_TRUE(model) << d.FormatAll();
  // Free hinge: quaternion (4) + position (3), 6 speeds; revolute: 1 + 1; wheel angle + speed.
  EXPECT_EQ(model->num_states(), 7 + 6 + 2 + 2);
}

TEST(SpecEdit, RemoveBodyTakesItsDependents) {
  ModelSpec spec = Sample("dual_spin_damper.yaml");
  const std::vector<SpecItem> deps = DependentItems(spec, {SpecSection::kBody, 0});
  EXPECT_EQ(deps.size(), 4u);  // two hinges, the sensor, the wheel at the sensor
  const std::vector<std::string> removed = RemoveItem(&spec, {SpecSection::kBody, 0});
  EXPECT_EQ(removed.front(), "bodies[platform]");
  EXPECT_EQ(spec.bodies.size(), 1u);
  EXPECT_TRUE(spec.hinges.empty());
  EXPECT_TRUE(spec.sensors.empty());
  EXPECT_TRUE(spec.wheels.empty());
}

TEST(SpecEdit, RenameFollowsReferences) {
  ModelSpec spec = Sample("dual_spin_damper.yaml");
  std::string error;
  ASSERT_TRUE(RenameItem(&spec, {SpecSection::kBody, 0}, "bus", &error)) << error;
  EXPECT_EQ(spec.hinges[0].q.body, "bus");
  EXPECT_EQ(spec.hinges[1].p.body, "bus");
  EXPECT_EQ(spec.sensors[0].point.body, "bus");
  ASSERT_TRUE(RenameItem(&spec, {SpecSection::kSensor, 0}, "bearing", &error));
  EXPECT_EQ(spec.wheels[0].sensor, "bearing");
  EXPECT_FALSE(RenameItem(&spec, {SpecSection::kBody, 1}, "bus", &error));
  EXPECT_NE(error.find("already used"), std::string::npos);
  EXPECT_FALSE(RenameItem(&spec, {SpecSection::kBody, 1}, "9lives", &error));
  Diagnostics d;
  EXPECT_TRUE(Compile(spec, CompileOptions{}, &d)) << d.FormatAll();
}

TEST(SpecEdit, TopologyMatchesTheCompiler) {
  for (const auto& entry : std::filesystem::directory_iterator(test::SourcePath("samples"))) {
    if (entry.path().extension() != ".yaml") continue;
    const ModelSpec spec = Sample(entry.path().filename().string());
    Diagnostics d;
    const std::shared_ptr<const Model> model = Compile(spec, CompileOptions{}, &d);
    ASSERT_TRUE(model) << entry.path() << d.FormatAll();
    const SpecTopology topo = DescribeTopology(spec);
    std::vector<int> loops;
    for (size_t k = 0; k < spec.hinges.size(); ++k)
      if (!topo.hinge_in_tree[k]) loops.push_back(static_cast<int>(k));
    EXPECT_EQ(loops, model->loop_hinges()) << entry.path();
    for (int depth : topo.body_depth) EXPECT_GE(depth, 1) << entry.path();
  }
}

// Writes and reads back the spec: the text is stable and the reader reports nothing.
ModelSpec RoundTrip(const ModelSpec& spec) {
  const std::string text = io::FormatModelText(spec);
  Diagnostics d;
  ModelSpec back = io::ReadModelText(text, "edited.yaml", &d);
  EXPECT_FALSE(d.has_errors()) << d.FormatAll() << "\n" << text;
  EXPECT_EQ(io::FormatModelText(back), text);
  return back;
}

TEST(SpecEdit, AddControllerCompilesEmpty) {
  ModelSpec spec = Sample("three_axis_slew.yaml");
  EXPECT_EQ(UniqueItemName(spec, SpecSection::kController, "acs"), "acs2");
  const int c = AddController(&spec, UniqueItemName(spec, SpecSection::kController, "controller"));
  EXPECT_EQ(c, 1);
  EXPECT_EQ(spec.controllers[1].name, "controller");
  const ModelSpec back = RoundTrip(spec);
  ASSERT_EQ(back.controllers.size(), 2u);
  EXPECT_EQ(back.controllers[1].name, "controller");
  EXPECT_TRUE(back.controllers[1].blocks.empty());
  Diagnostics d;
  EXPECT_TRUE(Compile(back, CompileOptions{}, &d)) << d.FormatAll();
}

// Every block type: added without an input, it round-trips and the compiler names what is
// missing (sourceless types compile as they are); wired to the slew controller's error signal
// (3 wide; one element for the SISO/one-input types) every type but the plugin compiles.
TEST(SpecEdit, AddControllerBlockOfEveryType) {
  using control::BlockType;
  for (int k = 0; k <= static_cast<int>(BlockType::kPlugin); ++k) {
    const BlockType type = BlockType(k);
    const std::string type_name = control::BlockTypeName(type);
    SCOPED_TRACE(type_name);
    ModelSpec spec = Sample("three_axis_slew.yaml");
    const size_t blocks_before = spec.controllers[0].blocks.size();
    const std::string name = UniqueBlockName(spec, 0, type_name);
    const int flat = AddControllerBlock(&spec, 0, type, name);
    EXPECT_EQ(io::ControllerBlockOf(spec, flat), std::make_pair(0, static_cast<int>(blocks_before)));
    EXPECT_EQ(UniqueBlockName(spec, 0, name), name + "2");  // the sample has a "pid": "pid2" was taken
    ModelSpec back = RoundTrip(spec);
    ASSERT_EQ(back.controllers[0].blocks.size(), blocks_before + 1);
    EXPECT_EQ(back.controllers[0].blocks.back().type, type);
    EXPECT_EQ(back.controllers[0].blocks.back().name, name);
    const bool sourceless = type == BlockType::kConstant || type == BlockType::kFunction;
    Diagnostics d;
    const bool compiled = Compile(back, CompileOptions{}, &d) != nullptr;
    EXPECT_EQ(compiled, sourceless) << d.FormatAll();
    if (!sourceless && type != BlockType::kPlugin) {
      EXPECT_NE(d.FormatAll().find("has no input"), std::string::npos) << d.FormatAll();
    }
    if (sourceless) continue;
    const bool one_input = type == BlockType::kTransferFunction || type == BlockType::kDiscreteTransferFunction ||
                           type == BlockType::kStateSpace || type == BlockType::kDiscreteStateSpace;
    spec.controllers[0].blocks.back().inputs.push_back({one_input ? "error[0]" : "error", "", {}});
    back = RoundTrip(spec);
    Diagnostics d2;
    EXPECT_EQ(Compile(back, CompileOptions{}, &d2) != nullptr, type != BlockType::kPlugin) << d2.FormatAll();
    if (type == BlockType::kPlugin) {
      EXPECT_NE(d2.FormatAll().find("library"), std::string::npos) << d2.FormatAll();
    }
  }
  ModelSpec spec = Sample("three_axis_slew.yaml");
  EXPECT_THROW(AddControllerBlock(&spec, 1, BlockType::kGain, "g"), std::invalid_argument);
}

// The slew controller's PID becomes a saturation and then a transfer function: name and input
// stay (the distribution gain still reads it), the PID's keys are gone, the model compiles.
TEST(SpecEdit, SetControllerBlockTypeKeepsNameAndInputs) {
  using control::BlockType;
  ModelSpec spec = Sample("three_axis_slew.yaml");
  int flat = -1;
  for (int i = 0; i < io::SectionSize(spec, SpecSection::kControllerBlock); ++i)
    if (io::ItemName(spec, {SpecSection::kControllerBlock, i}) == "pid") flat = i;
  ASSERT_GE(flat, 0);
  const auto [c, b] = io::ControllerBlockOf(spec, flat);
  SetControllerBlockType(&spec, flat, BlockType::kSaturation);
  ModelSpec back = RoundTrip(spec);
  const control::BlockSpec& block = back.controllers[c].blocks[b];
  EXPECT_EQ(block.type, BlockType::kSaturation);
  EXPECT_EQ(block.name, "pid");
  ASSERT_EQ(block.inputs.size(), 1u);
  EXPECT_EQ(block.inputs[0].name, "error");
  EXPECT_EQ(spec.controllers[c].blocks[b].pid.kp, 0.0);  // reset to the reader default (3.5 is gone)
  EXPECT_EQ(io::FormatModelText(back).find("kp:"), std::string::npos);
  Diagnostics d;
  EXPECT_TRUE(Compile(back, CompileOptions{}, &d)) << d.FormatAll();
  // A SISO type on a 3-wide input: the compiler says so.
  SetControllerBlockType(&spec, flat, BlockType::kTransferFunction);
  back = RoundTrip(spec);
  EXPECT_EQ(back.controllers[c].blocks[b].denominator, (std::vector<double>{1.0, 1.0}));
  Diagnostics d2;
  EXPECT_FALSE(Compile(back, CompileOptions{}, &d2));
  EXPECT_NE(d2.FormatAll().find("a transfer function has one input"), std::string::npos) << d2.FormatAll();
  // To a constant: the inputs go (constants take none); its [0] is 1 wide, so only the
  // distribution gain that reads it complains.
  SetControllerBlockType(&spec, flat, BlockType::kConstant);
  back = RoundTrip(spec);
  EXPECT_TRUE(back.controllers[c].blocks[b].inputs.empty());
  Diagnostics d3;
  EXPECT_FALSE(Compile(back, CompileOptions{}, &d3));
  EXPECT_EQ(d3.num_errors(), 1) << d3.FormatAll();
  EXPECT_NE(d3.FormatAll().find("blocks[distribution].gain: gain matrix is 4 x 3 but the input is 1 wide"),
            std::string::npos) << d3.FormatAll();
  EXPECT_THROW(SetControllerBlockType(&spec, 999, BlockType::kGain), std::invalid_argument);
}

}  // namespace
}  // namespace flexdyn
