// flexdyn-cli validate / simulate.
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <array>
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/model_loading.h"
#include "core/integration/simulator.h"
#include "core/io/atomic_file.h"
#include "core/io/model_file.h"
#include "core/io/results_csv.h"
#include "core/io/results_mat.h"
#include "core/io/results_writer.h"
#include "core/io/state_file.h"
#include "core/io/units.h"
#include "core/model/model.h"

namespace flexdyn::cli {
namespace {

// SIGINT, SIGTERM and SIGHUP during a run stop it through the simulator's cancel path, so that
// the rows so far are written; the exit status is then 128 + the signal number (130, 143, 129).
// The handler only records the signal; StderrProgress::CancelRequested polls it.
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void RecordStopSignal(int signal_number) { g_stop_signal = signal_number; }

// Installs the handlers for its lifetime (the run and the writing of its results), then puts
// the previous ones back. Further signals while the results are written are recorded only.
class StopSignalScope {
 public:
  StopSignalScope() {
    struct sigaction action {};
    action.sa_handler = RecordStopSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = 0;  // no SA_RESTART: a blocking write returns EINTR and is retried
    for (size_t i = 0; i < kSignals.size(); ++i) sigaction(kSignals[i], &action, &previous_[i]);
  }
  ~StopSignalScope() {
    for (size_t i = 0; i < kSignals.size(); ++i) sigaction(kSignals[i], &previous_[i], nullptr);
  }
  StopSignalScope(const StopSignalScope&) = delete;
  StopSignalScope& operator=(const StopSignalScope&) = delete;

 private:
  static constexpr std::array<int, 3> kSignals = {SIGINT, SIGTERM, SIGHUP};
  std::array<struct sigaction, 3> previous_{};
};

const char* SignalName(int signal_number) {
  switch (signal_number) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "a signal";
  }
}

class StderrProgress : public integration::RunObserver {
 public:
  bool CancelRequested() override { return g_stop_signal != 0; }

  void OnProgress(double t, double t_end) override {
    const int percent = static_cast<int>(100.0 * t / t_end);
    if (percent >= next_) {
      // A terminal gets one updating line; a log file gets a line every 10 %.
      if (tty_) std::fprintf(stderr, "\rsimulate: t = %.6g s (%d%%)%s", t, percent,
                             percent >= 100 ? "\n" : "");
      else std::fprintf(stderr, "simulate: t = %.6g s (%d%%)\n", t, percent);
      std::fflush(stderr);
      next_ = percent + (tty_ ? 1 : 10);
    }
  }

 private:
  bool tty_ = isatty(fileno(stderr)) != 0;
  int next_ = 0;
};

}  // namespace

void RegisterValidateCommand(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("validate", "Check a model file; prints 'ok' or the diagnostics");
  auto path = std::make_shared<std::string>();
  cmd->add_option("MODEL", *path, "model file (.yaml)")->required();
  cmd->callback([path, exit_code] {
    const std::shared_ptr<const Model> model = LoadModel(*path, CompileOptions{}, true);
    if (!model) {
      *exit_code = 1;
      return;
    }
    std::cout << "ok\n";
  });
}

// A number option of `simulate` ("--t-end" for the setting "t_end"), read like the model
// file's value: a plain SI number or "<number> <unit>", with the reader's checks and messages.
struct SettingOption {
  SettingOption(const char* setting_name, const io::Dimension& value_dimension)
      : setting(setting_name), dimension(value_dimension) {}

  const char* setting;
  io::Dimension dimension;
  std::string text;
  CLI::Option* option = nullptr;
  double value = 0.0;

  bool given() const { return option != nullptr && option->count() > 0; }
  std::string name() const { return option->get_name(); }
  // Parses and checks the text; prints the problem and returns false if there is one.
  bool Read() {
    std::string error, hint;
    if (!io::ParseQuantity(text, dimension, &value, &error, &hint)) {
      std::cerr << "flexdyn-cli: error: " << name() << ": " << error << " (" << hint << ")\n";
      return false;
    }
    if (const auto problem = integration::CheckSimulationSetting(setting, value)) {
      std::cerr << "flexdyn-cli: error: " << name() << ": " << problem->message << " ("
                << problem->hint << ")\n";
      return false;
    }
    return true;
  }
};

void RegisterSimulateCommand(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("simulate", "Run the nonlinear simulation and write a CSV");
  struct Args {
    std::string model, out;
    SettingOption t_end{"t_end", io::kTime}, output_step{"output_step", io::kTime},
        rtol{"rtol", io::kDimensionless}, atol{"atol", io::kDimensionless},
        max_step{"max_step", io::kTime};
    std::string method;
    bool conventional = false;
    std::string initial_state, restart;
    std::string mat_version = "5";
    SettingOption at{"t_end", io::kTime};  // a time, checked like t_end (finite, > 0)
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("MODEL", args->model, "model file (.yaml)")->required();
  args->t_end.option = cmd->add_option("--t-end", args->t_end.text, "stop time, s (or '2 min')");
  args->output_step.option =
      cmd->add_option("--output-step", args->output_step.text, "output interval, s");
  args->rtol.option = cmd->add_option("--rtol", args->rtol.text, "relative tolerance");
  args->atol.option = cmd->add_option("--atol", args->atol.text, "absolute tolerance");
  args->max_step.option =
      cmd->add_option("--max-step", args->max_step.text, "maximum step, s (0 = unlimited)");
  cmd->add_option("--method", args->method, "adams (non-stiff) or bdf (stiff)")
      ->check(CLI::IsMember({"adams", "bdf"}));
  cmd->add_flag("--conventional", args->conventional,
                "report's formulation: no geometric stiffening");
  cmd->add_option("--out", args->out,
                  "results CSV, or a MAT-file when it ends in .mat (default: MODEL name + .csv)");
  cmd->add_option("--mat-version", args->mat_version,
                  "--out FILE.mat: 5 (Level 5, compressed; default) or 7.3 (HDF5)")
      ->check(CLI::IsMember({"5", "7", "7.3"}));
  cmd->add_option("--initial-state", args->initial_state,
                  "start at t = 0 from this state (one value per state, the results columns "
                  "after t; as linearize --state)");
  cmd->add_option("--restart", args->restart,
                  "continue the run in this results CSV (of this model) from its last row, or "
                  "from the row at or before --at; the output starts with that row");
  args->at.option = cmd->add_option("--at", args->at.text, "--restart: the time to continue from, s");
  cmd->callback([args, exit_code] {
    // Command-line values first: each gets the model file's checks.
    bool values_ok = true;
    for (SettingOption* o :
         {&args->t_end, &args->output_step, &args->rtol, &args->atol, &args->max_step})
      if (o->given()) values_ok = o->Read() && values_ok;
    if (!values_ok) {
      *exit_code = 2;
      return;
    }
    CompileOptions options;
    options.geometric_stiffening = !args->conventional;
    const std::shared_ptr<const Model> model = LoadModel(args->model, options, true);
    if (!model) {
      *exit_code = 1;
      return;
    }
    integration::SimulationOptions sim = integration::SimulationOptions::FromSpec(model->simulation());
    if (args->t_end.given()) sim.t_end = args->t_end.value;
    if (args->output_step.given()) sim.output_step = args->output_step.value;
    if (args->rtol.given()) sim.rtol = args->rtol.value;
    if (args->atol.given()) sim.atol = args->atol.value;
    if (args->max_step.given()) sim.max_step = args->max_step.value;
    if (!args->method.empty())
      sim.method = args->method == "bdf" ? IntegrationMethod::kBdf : IntegrationMethod::kAdams;
    // The steps against the time resolution of t_end, blamed on the option that was given (the
    // model file's values were checked by the reader).
    for (SettingOption* step : {&args->output_step, &args->max_step}) {
      const double value = step == &args->output_step ? sim.output_step : sim.max_step;
      if (step == &args->max_step && value == 0.0) continue;
      const SettingOption* blamed = step->given()         ? step
                                    : args->t_end.given() ? &args->t_end
                                                          : nullptr;
      if (blamed == nullptr) continue;
      if (const auto problem = integration::CheckStepResolution(step->setting, value, sim.t_end)) {
        std::cerr << "flexdyn-cli: error: " << blamed->name() << ": " << problem->message << " ("
                  << problem->hint << ")\n";
        values_ok = false;
      }
    }
    if (!values_ok) {
      *exit_code = 2;
      return;
    }
    std::string out = args->out;
    if (out.empty()) {
      out = args->model;
      const size_t dot = out.rfind('.');
      out = (dot == std::string::npos ? out : out.substr(0, dot)) + ".csv";
    }
    if (!args->initial_state.empty() && !args->restart.empty()) {
      std::cerr << "flexdyn-cli: error: give --initial-state or --restart, not both\n";
      *exit_code = 2;
      return;
    }
    if (args->at.given() && args->restart.empty()) {
      std::cerr << "flexdyn-cli: error: --at is the time of a --restart\n";
      *exit_code = 2;
      return;
    }
    if (!args->initial_state.empty()) {
      Diagnostics diags;
      if (!io::ReadStateFile(args->initial_state, model->num_states(), SourceLoc{args->model},
                             "--initial-state", &sim.initial_state, &diags)) {
        std::cerr << diags.FormatAll();
        *exit_code = 1;
        return;
      }
    }
    if (!args->restart.empty()) {
      if (args->at.given() && !args->at.Read()) {
        *exit_code = 2;
        return;
      }
      Diagnostics diags;
      const std::optional<io::ResultsTable> table = io::ReadResultsCsv(args->restart, &diags);
      if (!table) {
        std::cerr << diags.FormatAll();
        *exit_code = 1;
        return;
      }
      if (table->names() != integration::OutputColumns(*model)) {
        std::cerr << "flexdyn-cli: error: --restart " << args->restart << ": its columns are not "
                  << "the outputs of " << args->model << " (a results CSV of this model is needed)\n";
        *exit_code = 1;
        return;
      }
      const std::unique_ptr<integration::TimeHistory> previous = io::ToTimeHistory(*table);
      if (previous->num_rows() == 0) {
        std::cerr << "flexdyn-cli: error: --restart " << args->restart << ": no rows\n";
        *exit_code = 1;
        return;
      }
      const int row = args->at.given() ? previous->RowAtOrBefore(args->at.value) : previous->num_rows() - 1;
      const Eigen::VectorXd values = previous->Row(row);
      sim.t_start = values(0);
      sim.initial_state = values.segment(1, model->num_states());
      if (!(sim.t_start < sim.t_end)) {
        std::cerr << "flexdyn-cli: error: --restart " << args->restart << ": the run continues from t = "
                  << sim.t_start << " s, not before t_end = " << sim.t_end << " s (give a later --t-end)\n";
        *exit_code = 2;
        return;
      }
      std::cerr << "simulate: continuing from t = " << sim.t_start << " s (row " << row << " of "
                << args->restart << ")\n";
    }
    // The output is created before the run (a .part next to it), so that an unwritable --out
    // is an error now, not after the run.
    io::AtomicFile out_file;
    std::string error;
    if (!io::OpenResultsFile(out, &out_file, &error)) {
      std::cerr << "flexdyn-cli: error: " << error << "\n";
      *exit_code = 1;
      return;
    }
    StopSignalScope stop_signals;
    integration::TimeHistory history;
    StderrProgress progress;
    const integration::RunResult result = integration::Simulate(model, sim, &history, &progress);
    io::MatVersion mat_version = io::MatVersion::kV5;
    io::ParseMatVersion(args->mat_version, &mat_version);
    if (io::IsMatPath(out) ? !io::WriteResultsMat(history, out, &error, mat_version)  // --out r.mat
                           : !io::WriteResultsCsv(history, &out_file, &error)) {
      std::cerr << "flexdyn-cli: error: " << error << " (the results of the run are lost)\n";
      *exit_code = 1;
      return;
    }
    if (result.redundant_constraints)
      std::cerr << "simulate: warning: redundant constraints; minimum-norm multipliers used\n";
    std::cerr << "simulate: " << history.num_rows() << " rows written to " << out << " ("
              << result.num_steps << " steps, " << result.num_rhs_evaluations
              << " evaluations)\n";
    if (const int signal_number = g_stop_signal; signal_number != 0) {
      std::cerr << "flexdyn-cli: stopped by " << SignalName(signal_number) << " at t = "
                << result.t_reached << " s";
      if (history.num_rows() > 0)
        std::cerr << " (results up to t = " << history.Row(history.num_rows() - 1)(0)
                  << " s kept in " << out << ")";
      std::cerr << "\n";
      *exit_code = 128 + signal_number;
      return;
    }
    if (result.status != integration::RunStatus::kCompleted) {
      std::cerr << "flexdyn-cli: error: " << result.message;
      if (history.num_rows() > 0)
        std::cerr << " (results up to t = " << history.Row(history.num_rows() - 1)(0)
                  << " s kept in " << out << ")";
      else
        std::cerr << " (no results: " << out << " holds the header row only)";
      std::cerr << "\n";
      *exit_code = 1;
    }
  });
}

}  // namespace flexdyn::cli
