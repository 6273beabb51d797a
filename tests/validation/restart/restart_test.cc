// A run continued from one of its own rows (SimulationOptions::t_start / initial_state, what
// `flexdyn-cli simulate --restart` does) equals the uninterrupted run: same output grid, rows
// equal to the integration tolerance — wheels, controllers (restart at a sample hit), flexible
// bodies, loop closures and commanded coordinates included.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/integration/simulator.h"
#include "core/io/results_csv.h"
#include "test_paths.h"
#include "unit/compile_text.h"

namespace flexdyn::integration {
namespace {

struct RestartCase {
  const char* sample;
  double t_end_s;
  int restart_row;      // row of the first run to continue from
  double tolerance;     // per column, relative to the column's largest |value|
};

void ExpectRestartEqualsUninterrupted(const RestartCase& c) {
  Diagnostics diags;
  const auto model = test::CompileModelFile(test::SourcePath(c.sample), &diags);
  ASSERT_TRUE(model) << diags.FormatAll();
  SimulationOptions options = SimulationOptions::FromSpec(model->simulation());
  options.t_end = c.t_end_s;
  TimeHistory full;
  ASSERT_EQ(Simulate(model, options, &full).status, RunStatus::kCompleted) << c.sample;
  ASSERT_GT(full.num_rows(), c.restart_row + 2) << c.sample;

  const Eigen::VectorXd from = full.Row(c.restart_row);
  SimulationOptions restart = options;
  restart.t_start = from(0);
  restart.initial_state = from.segment(1, model->num_states());
  TimeHistory continued;
  const RunResult result = Simulate(model, restart, &continued);
  ASSERT_EQ(result.status, RunStatus::kCompleted) << c.sample << ": " << result.message;
  ASSERT_EQ(continued.num_rows(), full.num_rows() - c.restart_row) << c.sample;

  const Eigen::MatrixXd a = full.Snapshot().bottomRows(continued.num_rows());
  const Eigen::MatrixXd b = continued.Snapshot();
  EXPECT_EQ(a.col(0), b.col(0)) << c.sample << ": the output grid";
  // The state columns (t excluded): the integration tolerance, relative to each column's size,
  // above an absolute floor of 1000 atol (CVODE bounds a weighted norm of the error, so a state
  // much smaller than the others, e.g. the rate of an unexcited mode, gets only atol-level
  // absolute accuracy).
  double worst = 0.0;
  std::string worst_column;
  for (int k = 1; k <= model->num_states(); ++k) {
    const double scale = a.col(k).cwiseAbs().maxCoeff();
    const double excess = std::max(0.0, (a.col(k) - b.col(k)).cwiseAbs().maxCoeff() - 1000.0 * options.atol);
    const double error = scale > 0.0 ? excess / scale : excess;
    if (error > worst) {
      worst = error;
      worst_column = full.columns()[static_cast<size_t>(k)];
    }
  }
  const int w = full.ColumnIndex(worst_column);
  EXPECT_LE(worst, c.tolerance) << c.sample << ": worst column " << worst_column << " (largest |value| "
                                << a.col(w).cwiseAbs().maxCoeff() << ", largest difference "
                                << (a.col(w) - b.col(w)).cwiseAbs().maxCoeff() << ")";
}

TEST(RestartTest, ContinuedRunsEqualUninterruptedOnes) {
  // Wheels and a sampled attitude controller (restart at a row that is a sample hit).
  ExpectRestartEqualsUninterrupted({"samples/three_axis_slew.yaml", 100.0, 60, 1e-5});
  ExpectRestartEqualsUninterrupted({"samples/reaction_wheel_bus.yaml", 60.0, 40, 1e-6});
  // Flexible appendage and a loop closure.
  // (its worst column is the rate of the 6th boom mode, the smallest state: 1.3e-5 of its size)
  ExpectRestartEqualsUninterrupted({"samples/hub_appendage.yaml", 10.0, 37, 5e-5});
  ExpectRestartEqualsUninterrupted({"samples/four_bar.yaml", 4.0, 100, 1e-5});
}

TEST(RestartTest, BadStartsAreRefused) {
  Diagnostics diags;
  const auto model = test::CompileModelFile(test::SourcePath("samples/rigid_tumbler.yaml"), &diags);
  ASSERT_TRUE(model);
  SimulationOptions options = SimulationOptions::FromSpec(model->simulation());
  TimeHistory history;
  options.initial_state = Eigen::VectorXd::Zero(model->num_states() + 1);
  RunResult r = Simulate(model, options, &history);
  EXPECT_EQ(r.status, RunStatus::kFailed);
  EXPECT_NE(r.message.find("the initial state has"), std::string::npos) << r.message;
  options.initial_state.resize(0);
  options.t_start = options.t_end;
  r = Simulate(model, options, &history);
  EXPECT_EQ(r.status, RunStatus::kFailed);
  EXPECT_NE(r.message.find("must start before t_end"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace flexdyn::integration

namespace flexdyn::integration {
namespace {

// The same through the program: `simulate --restart FIRST.csv --at T` continues FIRST.csv.
TEST(RestartTest, CommandLineRestartContinuesTheCsv) {
  const std::string model = test::SourcePath("samples/reaction_wheel_bus.yaml");
  const std::string first = test::ScratchPath("restart_first.csv");
  const std::string second = test::ScratchPath("restart_second.csv");
  std::string output;
  ASSERT_EQ(test::RunCli("simulate " + model + " --t-end 40 --out " + first, &output), 0) << output;
  ASSERT_EQ(test::RunCli("simulate " + model + " --t-end 40 --restart " + first + " --at 20.2 --out " + second, &output), 0)
      << output;
  EXPECT_NE(output.find("continuing from t = 20"), std::string::npos) << output;
  Diagnostics diags;
  const auto a = io::ReadResultsCsv(first, &diags);
  const auto b = io::ReadResultsCsv(second, &diags);
  ASSERT_TRUE(a && b) << diags.FormatAll();
  // The row at or before 20.2 s is t = 20 s (output step 0.5 s); the continuation starts there.
  EXPECT_EQ(b->column("t").front(), 20.0);
  const int offset = a->num_rows() - b->num_rows();
  ASSERT_GT(offset, 0);
  EXPECT_EQ(a->column("t")[static_cast<size_t>(offset)], 20.0);
  const std::vector<double>& h_a = a->column("H_x");
  const std::vector<double>& h_b = b->column("H_x");
  for (int i = 0; i < b->num_rows(); ++i)
    EXPECT_NEAR(h_b[static_cast<size_t>(i)], h_a[static_cast<size_t>(i + offset)], 1e-8 * std::abs(h_a.front()) + 1e-12);
  // A CSV of another model is refused, naming it.
  const std::string other = test::ScratchPath("restart_other.csv");
  ASSERT_EQ(test::RunCli("simulate " + test::SourcePath("samples/rigid_tumbler.yaml") + " --t-end 1 --out " + other, &output), 0);
  EXPECT_EQ(test::RunCli("simulate " + model + " --restart " + other + " --out " + second, &output), 1);
  EXPECT_NE(output.find("its columns are not the outputs of"), std::string::npos) << output;
}

}  // namespace
}  // namespace flexdyn::integration
