// Runs that cannot proceed must end, quickly, with a message saying when and why, the rows so
// far kept and exit status 1 -- never NaN/inf rows or a run that does not end (the SIMULATE class
// of /work/shared/reproducers; bad_input/README.md). The models are legal, with extreme values:
// a 1e23 N m/rad spring (stiff), a wheel at 1e308 rad/s (overflow at t = 0), a 1e300 N m motor
// torque from t = 1 s (overflow mid-run), a max_step far below the output step.
// Every CLI run is bounded by `timeout` (a regression fails the test instead of hanging ctest).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/integration/simulator.h"
#include "core/io/model_file.h"
#include "core/io/results_csv.h"
#include "core/model/model.h"
#include "test_paths.h"

namespace flexdyn::integration {
namespace {

constexpr int kWallLimitSeconds = 60;  // far above the ~0.3 s each run takes

std::string DataPath(const std::string& name) {
  return test::SourcePath("tests/validation/bad_input/data/" + name);
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct CliRun {
  int status = -1;  // 124: killed by the timeout
  std::string output;
  double seconds = 0.0;
};

// flexdyn-cli <args> under `timeout`, with its wall time.
CliRun RunCliBounded(const std::string& args) {
  CliRun run;
  const std::string command = "timeout -k 5 " + std::to_string(kWallLimitSeconds) + " " +
                              test::CliPath() + " " + args + " 2>&1";
  const auto start = std::chrono::steady_clock::now();
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer{};
  size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    run.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

// simulate MODEL --out <scratch>/<name>.csv <extra>; the CSV read back into *table.
CliRun SimulateBounded(const std::string& model, const std::string& name, const std::string& extra,
                       io::ResultsTable* table) {
  const std::string csv = test::ScratchPath(name + ".csv");
  std::remove(csv.c_str());
  const CliRun run = RunCliBounded("simulate '" + model + "' --out '" + csv + "' " + extra);
  Diagnostics diags;
  std::optional<io::ResultsTable> read = io::ReadResultsCsv(csv, &diags);
  EXPECT_TRUE(read.has_value()) << diags.FormatAll() << run.output;
  if (read) *table = *read;
  return run;
}

// Every value of the table is finite.
void ExpectAllFinite(const io::ResultsTable& table) {
  for (int j = 0; j < table.num_columns(); ++j)
    for (int i = 0; i < table.num_rows(); ++i)
      ASSERT_TRUE(std::isfinite(table.column(j)[static_cast<size_t>(i)]))
          << "row " << i << " column " << table.names()[static_cast<size_t>(j)];
}

std::shared_ptr<const Model> CompileText(const std::string& text, const std::string& path) {
  Diagnostics diags;
  const ModelSpec spec = io::ReadModelText(text, path, &diags);
  std::shared_ptr<const Model> model;
  if (!diags.has_errors()) model = Compile(spec, CompileOptions{}, &diags);
  EXPECT_FALSE(diags.has_errors()) << diags.FormatAll();
  return model;
}

// ---------------------------------------------------------------------------------------------
// A very stiff spring

TEST(BadInputRunTest, StiffSpringUnderAdamsIsRefusedAtTheStartAndSuggestsBdf) {
  // The stiffness check before the first step (core/integration/stiffness_estimate.h): the
  // Jacobian's fastest eigenvalue, ~1e12 1/s (the spring's pair +-i sqrt(1e23 / I_eff)), keeps
  // Adams' steps below ~1e-11 s: > 1e9 steps to the first output at 0.01 s, over the 1e7 limit.
  io::ResultsTable table;
  const CliRun run =
      SimulateBounded(DataPath("stiff_spring_1e23.yaml"), "bad_input_stiff_adams", "", &table);
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_LT(run.seconds, kWallLimitSeconds / 2) << run.output;
  EXPECT_NE(run.output.find("flexdyn-cli: error: the model is too stiff for the Adams method: at "
                            "t = 0 s the state Jacobian has an eigenvalue of magnitude about 1e+12 1/s"),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("reaching the next output time 0.01 s would take more than"),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("(0 steps, 0 evaluations)"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("try the BDF method (--method bdf"), std::string::npos) << run.output;
  // Stopped inside the first output interval: the initial row is kept, and it is finite.
  EXPECT_EQ(table.num_rows(), 1);
  ExpectAllFinite(table);
}

TEST(BadInputRunTest, StiffSpringUnderBdfStopsWithoutSuggestingBdf) {
  io::ResultsTable table;
  const CliRun run = SimulateBounded(DataPath("stiff_spring_1e23.yaml"), "bad_input_stiff_bdf",
                                     "--method bdf", &table);
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_LT(run.seconds, kWallLimitSeconds / 2) << run.output;
  EXPECT_NE(run.output.find("the integration is too slow at t = "), std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("soften or damp it"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("--method bdf"), std::string::npos) << run.output;
  ExpectAllFinite(table);
}

TEST(BadInputRunTest, StiffSpringStopsAfterFewStepsThroughTheApi) {
  const std::string path = DataPath("stiff_spring_1e23.yaml");
  const std::shared_ptr<const Model> model = CompileText(ReadText(path), path);
  ASSERT_NE(model, nullptr);
  const SimulationOptions options = SimulationOptions::FromSpec(model->simulation());
  TimeHistory history;
  const RunResult result = Simulate(model, options, &history);
  EXPECT_EQ(result.status, RunStatus::kFailed);
  // Refused by the stiffness check before the first step (before it: the progress guard, which
  // looks every 1000 steps and believes a projection after 20 looks in a row, at <= 25000).
  EXPECT_EQ(result.num_steps, 0) << result.message;
  EXPECT_LT(result.t_reached, 1e-6) << result.message;
  EXPECT_EQ(history.num_rows(), 1);
}

// ---------------------------------------------------------------------------------------------
// Overflow

TEST(BadInputRunTest, WheelAt1e308StopsAtTheStartNamingTheOutputAndTheState) {
  io::ResultsTable table;
  const CliRun run =
      SimulateBounded(DataPath("wheel_speed_1e308.yaml"), "bad_input_wheel_1e308", "", &table);
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_LT(run.seconds, kWallLimitSeconds / 2) << run.output;
  // Energy 0.5 * 0.08 kg m^2 * (1e308 rad/s)^2 overflows.
  EXPECT_NE(run.output.find("flexdyn-cli: error: output 'energy' is inf at t = 0 s (largest state: "
                            "'wheel.rw1.speed' = 1e+308)"),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("holds the header row only"), std::string::npos) << run.output;
  EXPECT_EQ(table.num_rows(), 0);
  EXPECT_GT(table.num_columns(), 0);
}

// The same bus with rw1 at rest and a 1e300 N m motor torque from t = 1 s: the rows before the
// overflow are kept (t = 0, 0.5, 1 s) and finite; the message says when and why.
TEST(BadInputRunTest, OverflowMidRunKeepsTheRowsSoFar) {
  std::string text = ReadText(DataPath("wheel_speed_1e308.yaml"));
  auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace("initial_speed: 1e308 rad/s", "initial_speed: 0");
  replace("torque: {type: step, time: 10 s, before: 0, after: 0.05 N m}",
          "torque: {type: step, time: 1 s, before: 0, after: 1e300 N m}");
  const std::string model = test::ScratchPath("bad_input_overflow_mid.yaml");
  std::ofstream(model) << text;
  io::ResultsTable table;
  const CliRun run = SimulateBounded(model, "bad_input_overflow_mid", "--t-end 5", &table);
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_LT(run.seconds, kWallLimitSeconds / 2) << run.output;
  EXPECT_NE(run.output.find("flexdyn-cli: error: "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find(" at t = 1"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("(results up to t = 1 s kept in"), std::string::npos) << run.output;
  ASSERT_EQ(table.num_rows(), 3) << run.output;
  EXPECT_EQ(table.column("t")[2], 1.0);
  ExpectAllFinite(table);
}

// ---------------------------------------------------------------------------------------------
// Steps

TEST(BadInputRunTest, TinyMaxStepStopsNamingMaxStep) {
  // Representable (above the 2.2e-13 s resolution of t_end = 10 s) but 1e10 steps per 1 s output.
  const std::string path = test::SourcePath("samples/rigid_tumbler.yaml");
  const std::shared_ptr<const Model> model = CompileText(ReadText(path), path);
  ASSERT_NE(model, nullptr);
  SimulationOptions options = SimulationOptions::FromSpec(model->simulation());
  options.t_end = 10.0;
  options.output_step = 1.0;
  options.max_step = 1e-10;
  TimeHistory history;
  const auto start = std::chrono::steady_clock::now();
  const RunResult result = Simulate(model, options, &history);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(result.status, RunStatus::kFailed);
  EXPECT_LT(seconds, kWallLimitSeconds / 2);
  EXPECT_NE(result.message.find("the step is limited by max_step = 1e-10 s"), std::string::npos)
      << result.message;
  EXPECT_EQ(history.num_rows(), 1);
}

TEST(BadInputRunTest, StepBudgetPerOutputIntervalIsKept) {
  // The tumbler needs ~500 steps for its 60 s; one 60 s output interval with a budget of 100.
  const std::string path = test::SourcePath("samples/rigid_tumbler.yaml");
  const std::shared_ptr<const Model> model = CompileText(ReadText(path), path);
  ASSERT_NE(model, nullptr);
  SimulationOptions options = SimulationOptions::FromSpec(model->simulation());
  options.output_step = 60.0;
  options.max_num_steps = 100;
  TimeHistory history;
  const RunResult limited = Simulate(model, options, &history);
  EXPECT_EQ(limited.status, RunStatus::kFailed);
  EXPECT_NE(limited.message.find("limit 100 per output interval"), std::string::npos)
      << limited.message;
  EXPECT_LE(limited.num_steps, 100);
  options.max_num_steps = 100000;
  const RunResult enough = Simulate(model, options, &history);
  EXPECT_EQ(enough.status, RunStatus::kCompleted) << enough.message;
  EXPECT_EQ(history.num_rows(), 2);  // t = 0 and 60 s
}

TEST(BadInputRunTest, SimulateRefusesOptionsTheReaderRefuses) {
  // What the reader and the command line check is checked again by Simulate (GUI forms, API).
  const std::string path = test::SourcePath("samples/rigid_tumbler.yaml");
  const std::shared_ptr<const Model> model = CompileText(ReadText(path), path);
  ASSERT_NE(model, nullptr);
  SimulationOptions options = SimulationOptions::FromSpec(model->simulation());
  options.max_step = 1e-300;
  TimeHistory history;
  const RunResult result = Simulate(model, options, &history);
  EXPECT_EQ(result.status, RunStatus::kFailed);
  EXPECT_NE(result.message.find("invalid simulation settings: max_step 1e-300 s is below the time "
                                "resolution at t_end = 60 s"),
            std::string::npos)
      << result.message;
  EXPECT_EQ(history.num_rows(), 0);
  options = SimulationOptions::FromSpec(model->simulation());
  options.output_step = std::nan("");
  EXPECT_EQ(Simulate(model, options, &history).status, RunStatus::kFailed);
}

TEST(BadInputRunTest, OutputStepLongerThanTEndStillReachesTEnd) {
  // 1e-20 s of a 0.1 s output step: the one output is at t_end (once: no output at all).
  io::ResultsTable table;
  const CliRun run = SimulateBounded(test::SourcePath("samples/rigid_tumbler.yaml"),
                                     "bad_input_short_t_end", "--t-end 1e-20", &table);
  EXPECT_EQ(run.status, 0) << run.output;
  ASSERT_EQ(table.num_rows(), 2) << run.output;
  EXPECT_EQ(table.column("t")[1], 1e-20);
}

// ---------------------------------------------------------------------------------------------
// The model-file reproducers, verbatim (data/): an error at file:line:column naming the field,
// exit status 1 for `validate` and `simulate`, before any run (no rows, no output file, no .part).

TEST(BadInputRunTest, ReproducerModelFilesAreErrorsAtFileAndLine) {
  struct Case {
    std::string file;
    std::string where;  // after the path: ":line:column: error: field: message"
  };
  const std::vector<Case> cases = {
      {"two_documents.yaml", ":29:1: error: a second YAML document starts here"},
      {"output_step_overflow.yaml",
       ":13:16: error: simulation.output_step: output_step 1e-30 s is below the time resolution"},
      {"max_step_1e-300.yaml",
       ":12:13: error: simulation.max_step: max_step 1e-300 s is below the time resolution"},
      {"empty_side_file.yaml",
       ":15:28: error: bodies[bus].center_of_mass: side file 'empty.txt' (" + DataPath("empty.txt") +
           "): side file holds no numbers"},
  };
  for (const Case& c : cases) {
    const std::string model = DataPath(c.file);
    const std::string csv = test::ScratchPath("bad_input_reproducer_" + c.file + ".csv");
    std::remove(csv.c_str());
    for (const std::string& args :
         {"validate '" + model + "'", "simulate '" + model + "' --out '" + csv + "'"}) {
      const CliRun run = RunCliBounded(args);
      EXPECT_EQ(run.status, 1) << args << "\n" << run.output;
      EXPECT_NE(run.output.find(model + c.where), std::string::npos) << args << "\n" << run.output;
      EXPECT_EQ(run.output.find("rows written"), std::string::npos) << args << "\n" << run.output;
    }
    std::ifstream written(csv);
    EXPECT_FALSE(written.good()) << csv << " was written";
  }
}

}  // namespace
}  // namespace flexdyn::integration
