#pragma once
// Nonlinear time-domain simulation over SUNDIALS CVODE (Adams for non-stiff, BDF for stiff
// flexible models), with dense output at the output step, progress, cancel and a failure
// status that says when and why -- never an abort.

#include <memory>
#include <optional>
#include <string>

#include "core/integration/time_history.h"
#include "core/model/model.h"

namespace flexdyn::integration {

struct SimulationOptions {
  double t_end = 10.0;        ///< s
  double output_step = 0.01;  ///< s
  double rtol = 1e-8;
  double atol = 1e-10;
  double max_step = 0.0;  ///< s; 0 = unlimited
  IntegrationMethod method = IntegrationMethod::kAdams;
  /// Integrator steps allowed per output interval. A run whose step size would need more than
  /// this to reach the next output time is stopped early, with a message (see Simulate).
  long max_num_steps = 10000000;
  /// Start of the run, s (restart: the time of the row continued from). Output rows are on the
  /// grid t_start, then the multiples of output_step after it (as the run from 0 had them).
  double t_start = 0.0;
  /// The state at t_start (Model::num_states(), the order of the results columns after t), or
  /// empty for the model's consistent initial state. Loop models: the dependent speeds follow.
  /// Discrete controller states are re-sampled at t_start when it is a sample hit (a restart
  /// there continues the run exactly); between hits they start from their initial values.
  Eigen::VectorXd initial_state;

  static SimulationOptions FromSpec(const SimulationSpec& spec);
};

/// The time resolution near t_end, s: 100 x the double unit round-off x t_end (CVODE's lower
/// bound for a step, 100 * uround * |t|). A step below it is lost in round-off there
/// (t + h == t, or nearly): output steps and max_step must not be smaller.
double TimeResolution(double t_end);

/// What is wrong with a simulation setting, worded alike for the model-file reader and the
/// command line (docs/model-format.md "simulation").
struct SettingProblem {
  std::string message;  ///< e.g. "t_end must be positive, got -5 s"
  std::string hint;     ///< what to give instead
};

/// Most output rows a run may have: t_end / output_step <= 1e8. More cannot be meant: at 8 bytes
/// a value that is 8 GB per 10 columns in memory (and some 20 GB of CSV).
inline constexpr double kMaxOutputRows = 1e8;

/// Checks one setting on its own; `name` is "t_end", "output_step", "rtol", "atol" or
/// "max_step", `value` in SI (s for the times). t_end and output_step: finite and > 0; rtol:
/// 0 < rtol < 1; atol: finite and > 0; max_step: finite and >= 0 (0 = no limit). Nothing if
/// the value is acceptable. Throws std::invalid_argument for an unknown name.
/// `label` (default: `name`) is what the message calls the value, for other values that take a
/// setting's checks (lsim's "--t-final" is a t_end, its "--dt" an output_step).
std::optional<SettingProblem> CheckSimulationSetting(const std::string& name, double value,
                                                     const std::string& label = "");

/// Checks a step (`name` "output_step" or "max_step", s) against TimeResolution(t_end) -- a
/// max_step of 0 (no limit) passes -- and an output_step against kMaxOutputRows. Nothing if the
/// step is acceptable. `label`, `t_end_label`: what the message calls the two (default: the
/// setting names).
std::optional<SettingProblem> CheckStepResolution(const std::string& name, double step,
                                                  double t_end, const std::string& label = "",
                                                  const std::string& t_end_label = "");

/// Every check above on `options` (and max_num_steps > 0), one line "message (hint)" per
/// problem; empty if Simulate accepts the options.
std::string CheckSimulationOptions(const SimulationOptions& options);

/// Progress/cancel interface used by the CLI and GUI workers. Called from the running thread.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void OnProgress(double t, double t_end) {}
  /// Polled often; returning true stops the run with status kCancelled.
  virtual bool CancelRequested() { return false; }
};

enum class RunStatus { kCompleted, kCancelled, kFailed };

struct RunResult {
  RunStatus status = RunStatus::kCompleted;
  double t_reached = 0.0;  ///< time the integrator reached, s (the last row may be earlier)
  std::string message;  ///< reason for failure/cancel
  long num_steps = 0;
  long num_rhs_evaluations = 0;
  bool redundant_constraints = false;  ///< minimum-norm multipliers were used
};

/// Output columns of a run of `model`: t, the states (wheel and controller states included),
/// Euler angles of quaternion hinges, dependent speeds, H_x H_y H_z L_x L_y L_z energy
/// closure_error, lambda.<hinge>.<coord>, the sensor signals, wheel.<name>.torque/.momentum.
std::vector<std::string> OutputColumns(const Model& model);

/// Integrates from the model's consistent initial state. Rows are appended to *history as the
/// run goes (it may be read concurrently). *history's columns are set to OutputColumns(model).
/// Fails (status kFailed, the rows so far kept, a message saying when and why) on options that
/// CheckSimulationOptions rejects, a state or derivative that is not finite (named), an output
/// value that is not finite (named; the row is not appended), an integrator error, time that
/// stops advancing, or a step size so small, for long enough, that the next output time would
/// take more than options.max_num_steps steps (Adams: the hint suggests BDF for stiff models).
RunResult Simulate(const std::shared_ptr<const Model>& model, const SimulationOptions& options,
                   TimeHistory* history, RunObserver* observer = nullptr);

}  // namespace flexdyn::integration
