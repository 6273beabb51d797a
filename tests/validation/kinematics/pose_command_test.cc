// `flexdyn-cli pose` (the 3-D view's numbers, app/cli/cmd_pose.cc) against the results CSV that
// `simulate` wrote by its own output path: the sensor triad it prints at a time is the sensor's
// pos_x..z and q_w..z columns of the row at or before that time.
#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>
#include <string>

#include "core/io/results_csv.h"
#include "test_paths.h"

namespace flexdyn {
namespace {

TEST(PoseCommandTest, SensorFramesEqualTheSimulatedOutputs) {
  const std::string model = test::SourcePath("samples/spinning_sensor_body.yaml");
  const std::string csv = test::ScratchPath("pose_command_run.csv");
  std::string output;
  ASSERT_EQ(test::RunCli("simulate " + model + " --t-end 3 --out " + csv, &output), 0) << output;
  ASSERT_EQ(test::RunCli("pose " + model + " --results " + csv + " --at 1.234", &output), 0) << output;

  Diagnostics diags;
  const auto table = io::ReadResultsCsv(csv, &diags);
  ASSERT_TRUE(table) << diags.FormatAll();
  const std::vector<double>& t = table->column("t");
  int row = 0;
  while (row + 1 < static_cast<int>(t.size()) && t[row + 1] <= 1.234) ++row;
  EXPECT_NE(output.find("(row " + std::to_string(row) + " of"), std::string::npos) << output;

  // "sensor  star_tracker     p_N = [x y z] m  q_NF = [w x y z]"
  const size_t at = output.find("sensor  star_tracker");
  ASSERT_NE(at, std::string::npos) << output;
  std::string line = output.substr(at, output.find('\n', at) - at);
  for (char& c : line)
    if (c == '[' || c == ']' || c == '=') c = ' ';
  std::istringstream in(line);
  std::string kind, name, p_label, m_label, q_label;
  double p[3], q[4];
  in >> kind >> name >> p_label >> p[0] >> p[1] >> p[2] >> m_label >> q_label >> q[0] >> q[1] >> q[2] >> q[3];
  ASSERT_FALSE(in.fail()) << line;
  const char* axes[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(p[k], table->column(std::string("sensor.star_tracker.pos_") + axes[k])[row], 1e-11);
  const char* parts[] = {"w", "x", "y", "z"};
  for (int k = 0; k < 4; ++k)
    EXPECT_NEAR(q[k], table->column(std::string("sensor.star_tracker.q_") + parts[k])[row], 1e-11);
}

TEST(PoseCommandTest, ResultsOfAnotherModelAreRefused) {
  const std::string csv = test::ScratchPath("pose_command_other.csv");
  std::string output;
  ASSERT_EQ(test::RunCli("simulate " + test::SourcePath("samples/rigid_tumbler.yaml") +
                             " --t-end 1 --out " + csv, &output), 0) << output;
  EXPECT_EQ(test::RunCli("pose " + test::SourcePath("samples/spinning_sensor_body.yaml") +
                             " --results " + csv, &output), 1);
  EXPECT_NE(output.find("its columns are not the outputs of"), std::string::npos) << output;
}

// Force elements as the 3-D view draws them: both points, the length and the tension of a
// spring, by hand (a mass 1.7 m out along x on a spring from the origin: T = P + k (l - l0)).
TEST(PoseCommandTest, ForceElementPointsLengthAndTension) {
  const std::string model = test::ScratchPath("pose_command_spring.yaml");
  std::FILE* f = std::fopen(model.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs("flexdyn_model: 1\nname: pose_spring\nbodies:\n  - {name: mass, mass: 2, inertia: "
             "{xx: 1, yy: 1, zz: 1}}\nhinges:\n  - name: slide\n    p: {body: inertial}\n"
             "    q: {body: mass}\n    type: free\n    coordinates: {x: {initial: 1.7}, y: "
             "{initial: 0.4}}\nforce_elements:\n  - {name: strut, type: spring, from: {body: "
             "inertial, position: [0, 0.4, 0]}, to: {body: mass, position: [0, 0, 0]}, "
             "stiffness: 50, free_length: 1, preload: 2}\n",
             f);
  std::fclose(f);
  std::string output;
  ASSERT_EQ(test::RunCli("pose " + model, &output), 0) << output;
  EXPECT_NE(output.find("force.a strut            p_N = [ 0.000000000000e+00  4.000000000000e-01  0.000000000000e+00] m"),
            std::string::npos) << output;
  EXPECT_NE(output.find("force.b strut            p_N = [ 1.700000000000e+00  4.000000000000e-01  0.000000000000e+00] m"),
            std::string::npos) << output;
  // l = 1.7 m, T = 2 + 50 (1.7 - 1) = 37 N.
  EXPECT_NE(output.find("force   strut            length = 1.7 m  tension = 37 N\n"), std::string::npos)
      << output;
}

}  // namespace
}  // namespace flexdyn
