#pragma once
// Nonlinear time-domain simulation over SUNDIALS CVODE (Adams for non-stiff, BDF for stiff
// flexible models), with dense output at the output step, progress, cancel and a failure
// status that says when and why -- never an abort.

#include <memory>
#include <string>

#include "core/integration/time_history.h"
#include "core/model/model.h"

namespace flexdyn::integration {

struct SimulationOptions {
  double t_end = 10.0;
  double output_step = 0.01;
  double rtol = 1e-8;
  double atol = 1e-10;
  double max_step = 0.0;  ///< 0 = unlimited
  IntegrationMethod method = IntegrationMethod::kAdams;
  long max_num_steps = 10000000;

  static SimulationOptions FromSpec(const SimulationSpec& spec);
};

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
  double t_reached = 0.0;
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
RunResult Simulate(const std::shared_ptr<const Model>& model, const SimulationOptions& options,
                   TimeHistory* history, RunObserver* observer = nullptr);

}  // namespace flexdyn::integration
