#pragma once
// ControlSystem: the compiled, immutable form of the model's `controllers:` (CR-144020 auxiliary
// equations II-4). It knows nothing about the multibody engine: it reads a vector of named input
// signals (sensor outputs, "time") and writes a vector of named commands (wheel torques, load
// components, ...). Two threads may evaluate one ControlSystem at once (all scratch is local).
//
// State. x_c (num_continuous_states) holds the continuous block states delta that join the
// integrator's state vector; x_d (num_discrete_states) holds the states of sampled blocks (their
// internal state, the zero-order-hold output, the PWM pulse end, the relay mode). x_d is constant
// between sample hits and is NOT integrated.
//
// What the integrator does (the lead's simulator loop):
//   x_c = InitialContinuousState();  x_d = InitialDiscreteState();
//   if (HasSampleHit(t0)) { UpdateDiscrete(t0, x_c, x_d, signals(t0), &x_d_next); x_d = x_d_next; }
//   loop:
//     t_stop = min(t_end, NextEventTime(t, x_d));      // sample hits and PWM pulse ends
//     integrate x_c (with the plant) from t to t_stop, x_d held constant; the right-hand side is
//       signals = engine sensor signals at (t, plant state)   (must not depend on commands)
//       CalcOutputsAndDerivatives(t, x_c, x_d, signals, &commands, &x_c_dot)
//       commands drive the plant; x_c_dot joins the state derivative
//     at t_stop: UpdateDiscrete(t_stop, x_c, x_d, signals(t_stop), &x_d_next); x_d = x_d_next;
//       re-initialize the integrator (commands may jump), continue.
// UpdateDiscrete handles both kinds of event: sample hits, and the end of a PWM pulse (the pulse
// level in x_d drops to 0). Calling it at a time where nothing is due just copies x_d. Between
// events every sampled output is a function of x_d alone (piecewise constant).
//
// Discontinuities. saturation, deadband, PID limits and anti-windup, rate_limit's clamp, the
// memoryless on_off relay and plugins may make the right-hand side non-smooth in the state. A
// variable-step integrator (CVODE) handles that by step-size control; keep max_step below the
// shortest time scale of interest. Sampled blocks jump only at the points above.
//
// Evaluation order: a topological sort of the direct-feedthrough dependencies over all blocks of
// all controllers. A block has direct feedthrough when its output reads its current input
// (gain, sum, saturation, deadband, PID with kp or kd, TF/SS with D != 0, memoryless on_off,
// plugins that say so) or when its sampled output does at a hit (discrete blocks with D != 0,
// discrete PID with kp or kd, sampled on_off, pwm). A cycle of such blocks is an algebraic loop
// and a compile error.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/control/controller_spec.h"
#include "core/model/diagnostics.h"

namespace flexdyn::control {

struct SampleTime {
  double period = 0.0;  ///< s
  double offset = 0.0;  ///< s; hits at offset + k period, k = 0, 1, ...
};

/// The report's partition (CR-144020 eqs. III-29, III-30) of one controller, resolved to indices.
struct ControllerRoles {
  std::string controller;
  std::vector<int> sensor_signals;   ///< X_ss: indices into signal_names()
  std::vector<int> control_outputs;  ///< B: indices into command_names()
  std::vector<int> plant_inputs;     ///< R_T: indices into exogenous_input_names()
  std::vector<int> sensor_noise;     ///< R_s: indices into exogenous_input_names()
};

class ControlSystem {
 public:
  /// Compiles `controllers` against the engine's available input signals and commands (exact
  /// names; "time" is always available, whether listed or not). Errors and warnings go to
  /// *diagnostics with the SourceLoc of the offending block or key: unknown signal/command/block,
  /// algebraic loop (with the cycle), improper transfer function, matrix size mismatch, bad
  /// parameter, plugin load failure. Returns nullptr when there was an error.
  static std::shared_ptr<const ControlSystem> Compile(
      const std::vector<ControllerSpec>& controllers, const std::vector<std::string>& signal_names,
      const std::vector<std::string>& command_names, Diagnostics* diagnostics);

  ~ControlSystem();
  ControlSystem(const ControlSystem&) = delete;
  ControlSystem& operator=(const ControlSystem&) = delete;

  // --- Signals and commands -------------------------------------------------------------------
  /// The `signal_names` given to Compile; `signals` arguments below have this size and order.
  const std::vector<std::string>& signal_names() const;
  /// Indices of the signals any block reads (the engine need compute only these).
  const std::vector<int>& used_signals() const;
  /// The `command_names` given to Compile; `commands` arguments have this size and order.
  const std::vector<std::string>& command_names() const;
  /// Indices of the commands some controller writes. Other entries of *commands are left as
  /// they are by CalcOutputs (preset them, e.g. to 0).
  const std::vector<int>& driven_commands() const;

  // --- States ---------------------------------------------------------------------------------
  int num_continuous_states() const;
  /// "control.<controller>.<block>.x1", ".integral", ".filter", ".y", or plugin state names.
  const std::vector<std::string>& continuous_state_names() const;
  Eigen::VectorXd InitialContinuousState() const;
  int num_discrete_states() const;
  /// "control.<controller>.<block>.xk1" (state), ".hold1" (ZOH output), ".integral",
  /// ".e_prev", ".d_prev", ".started", ".mode", ".pulse_end", ".pulse_level".
  const std::vector<std::string>& discrete_state_names() const;
  Eigen::VectorXd InitialDiscreteState() const;

  // --- Sample times ---------------------------------------------------------------------------
  /// Distinct sample times of the sampled blocks (empty for a purely continuous system).
  const std::vector<SampleTime>& sample_times() const;
  /// True if some block has a sample hit at t (within 1e-9 of its period).
  bool HasSampleHit(double t) const;
  /// The first sample hit strictly after t (+inf if none).
  double NextSampleTime(double t) const;
  /// min(NextSampleTime(t), the end of any PWM pulse in x_d later than t).
  double NextEventTime(double t, const Eigen::VectorXd& x_d) const;

  // --- Exogenous inputs R_T, R_s (for linearization) ------------------------------------------
  /// "R_T:<command>" then "R_s:<signal>" entries over all controllers, in controller order.
  const std::vector<std::string>& exogenous_input_names() const;
  const std::vector<ControllerRoles>& roles() const;

  // --- Block outputs (for logging) ------------------------------------------------------------
  /// "control.<controller>.<block>" (width 1) or "control.<controller>.<block>[k]".
  const std::vector<std::string>& block_output_names() const;

  // --- Evaluation. Sizes: x_c (num_continuous_states), x_d (num_discrete_states), signals
  // (signal_names().size()), commands (command_names().size()), exogenous (empty or
  // exogenous_input_names().size()). Outputs are resized when their size is wrong.
  // Plugin failures throw std::runtime_error naming the block.

  /// Commands at (t, x_c, x_d): sampled blocks give their held outputs. R_T is subtracted
  /// from its commands, R_s added to its signals (eq. III-30). *block_outputs (optional) gets all
  /// block outputs in block_output_names() order.
  void CalcOutputs(double t, const Eigen::VectorXd& x_c, const Eigen::VectorXd& x_d,
                   const Eigen::VectorXd& signals, Eigen::VectorXd* commands,
                   const Eigen::VectorXd* exogenous = nullptr,
                   Eigen::VectorXd* block_outputs = nullptr) const;
  /// d x_c / dt at (t, x_c, x_d).
  void CalcDerivatives(double t, const Eigen::VectorXd& x_c, const Eigen::VectorXd& x_d,
                       const Eigen::VectorXd& signals, Eigen::VectorXd* x_c_dot,
                       const Eigen::VectorXd* exogenous = nullptr) const;
  /// Both in one pass (what the right-hand side should call).
  void CalcOutputsAndDerivatives(double t, const Eigen::VectorXd& x_c, const Eigen::VectorXd& x_d,
                                 const Eigen::VectorXd& signals, Eigen::VectorXd* commands,
                                 Eigen::VectorXd* x_c_dot,
                                 const Eigen::VectorXd* exogenous = nullptr) const;
  /// The discrete update at an event time t (see the loop above): ends PWM pulses due at t, and
  /// for every block with a sample hit at t, in evaluation
  /// order, samples its input u(t) (computed with the already updated outputs of upstream
  /// sampled blocks), sets its held output y[k] = C x[k] + D u[k] and its next state
  /// x[k+1] = A x[k] + B u[k] (likewise for PID, on_off, pwm). Blocks without a hit copy their
  /// x_d entries. Call it once per hit time, after integrating up to t.
  void UpdateDiscrete(double t, const Eigen::VectorXd& x_c, const Eigen::VectorXd& x_d,
                      const Eigen::VectorXd& signals, Eigen::VectorXd* x_d_next,
                      const Eigen::VectorXd* exogenous = nullptr) const;

  struct Impl;

 private:
  explicit ControlSystem(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace flexdyn::control
