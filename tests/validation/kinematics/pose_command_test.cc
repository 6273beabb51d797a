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

}  // namespace
}  // namespace flexdyn
