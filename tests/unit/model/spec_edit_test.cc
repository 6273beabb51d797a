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

}  // namespace
}  // namespace flexdyn
