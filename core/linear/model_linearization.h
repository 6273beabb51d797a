#pragma once
// FlexDyn models as linear-analysis plants: how `flexdyn-cli linearize/eig/tf/... MODEL
// [--at-time T | --state FILE | --equilibrium]` turns a compiled model into a state space
// (docs/linear-analysis.md "FlexDyn models as plants"). No file is read here.
//
//  * States z: the model state (model.num_states(), auxiliary states included, names as in
//    `flexdyn-cli simulate`) except that each quaternion hinge's q_w..q_z is replaced by
//    "hinge.<name>.dtheta_x/y/z", a small rotation of Q from its nominal attitude, along Q (rad).
//    The nominal attitude turns at the operating point's w_PQ_Q, so a steady spin or an
//    LVLH-aligned orbiting body linearizes to a time-invariant A. In closed loops the positions
//    of the dependent speeds are dropped and recomputed by closing the loops.
//  * Inputs u: generalized forces along all speeds (core/dynamics/generalized_inputs.h), N or N m,
//    then the controller commands (Model::control_command_names()) except the hinge/modal
//    actuators that no controller drives and the model does not declare (same as the forces).
//  * Outputs: z itself, then the sensor signals of core/dynamics/sensor_outputs.h (III-20), then
//    the state signals that are not in z (dependent rates and positions; of quaternion hinges the
//    components q_w..q_z, Euler angles theta1..3 unless the operating point is within 1e-2 of
//    their gimbal lock, rotation vector phi_x..z; the monitors H_x..H_z, L_x..L_z, energy, not
//    closure_error).
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/linear/linearize.h"
#include "core/linear/plant_controller.h"
#include "core/linear/state_space.h"
#include "core/model/diagnostics.h"
#include "core/model/model.h"

namespace flexdyn::linear {

/// A compiled model and where to linearize it (the MODEL form of `flexdyn-cli linearize/eig/tf/...`).
/// Everything is in memory: the applications read the model file (io::ReadModelFile + Compile)
/// and the state file (io::ReadStateFile) themselves.
struct OperatingPointRequest {
  enum class Kind {
    kInitialState,  ///< the model's initial state (no option)
    kAtTime,        ///< the state of a nonlinear run of `model` at `at_time_s` (--at-time)
    kGivenState,    ///< the model state `state` at state_time_s (--state FILE: t = 0)
    kEquilibrium,   ///< a static equilibrium or steady spin found by the engine (--equilibrium)
  };
  std::shared_ptr<const Model> model;  ///< required
  Kind kind = Kind::kInitialState;
  double at_time_s = 0.0;  ///< kAtTime: end of the run (model->simulation() settings), s, >= 0
  /// kGivenState: (model->num_states()) a model state in the order of the `flexdyn-cli simulate`
  /// columns after t (SI, rad; quaternions as q_w..q_z, normalized here).
  Eigen::VectorXd state;
  /// kGivenState: the time of that state, s (a row of a run: time-varying loads and commands are
  /// evaluated there). 0 for a state file.
  double state_time_s = 0.0;
  /// Names the model in diagnostics (the model file's path in the CLI; "" shows as "<model>").
  std::string source_name;
};

/// The nonlinear problem at the operating point: x_dot = f(t, x, u), y = g(t, x, u) with
/// x the independent states (n), u the actuator inputs (m), y the sensor signals and control
/// outputs (p, CR-144020 eq. III-20).
struct ModelLinearizationProblem {
  DynamicsFunction f;
  double t = 0.0;
  Eigen::VectorXd x0;
  Eigen::VectorXd u0;
  std::vector<std::string> state_names;
  std::vector<std::string> input_names;
  std::vector<std::string> output_names;
  LinearizationOptions options;  ///< engine-preferred options (e.g. variable_scale)
  Eigen::VectorXd model_state;   ///< the operating point as a model state (num_states)
};

/// Outcome of the steady-state search.
struct EquilibriumReport {
  int iterations = 0;
  double initial_residual = 0.0;  ///< largest |rate| of the residual entries at the start
  double final_residual = 0.0;
  std::string message;  ///< why it failed (names the worst residual entry)
};

/// Static equilibrium or steady motion near *y (model state, num_states) at time t: all speeds
/// held at their values in *y; unknowns are the positions and auxiliary states at rest (|rate| <=
/// 1e-10) and every quaternion attitude (through a 3-parameter rotation, so |q| stays 1); residual
/// is every independent-speed rate and the rates of the auxiliary states at rest. Gauss-Newton
/// with a central-difference Jacobian, minimum-norm steps (complete orthogonal decomposition) and
/// backtracking. Returns false (and *y unchanged) when the residual cannot be brought below
/// the largest of 1e-12 of the initial one, what a 1e-12 displacement gives and the round-off
/// floor 1e-14 max|y_dot|; report->message says which rate is left. Throws std::runtime_error if the model cannot be evaluated at *y.
bool FindModelEquilibrium(const Model& model, double t, Eigen::VectorXd* y,
                          EquilibriumReport* report = nullptr);

/// Finds the operating point of request.model and builds the problem. Problems with the request
/// (negative at_time_s, a state of the wrong size), the nonlinear run or the equilibrium search go
/// to *diagnostics at SourceLoc{request.source_name}; returns false on error. Throws
/// std::invalid_argument if request.model is null. The returned f holds the model and throws
/// std::runtime_error if the engine fails at a perturbed state.
bool MakeModelLinearizationProblem(const OperatingPointRequest& request,
                                   ModelLinearizationProblem* problem, Diagnostics* diagnostics);

/// MakeModelLinearizationProblem + Linearize into *sys (A n x n, B n x m, C p x n, D p x m, named).
/// `options` (nullptr: problem.options) replaces the engine's options; an empty
/// options->variable_scale takes the engine's. *report is optional.
bool LinearizeModel(const OperatingPointRequest& request, const LinearizationOptions* options,
                    StateSpace* sys, LinearizationReport* report, Diagnostics* diagnostics);

/// The report's plant/controller partition (CR-144020 III-29, III-30) of a model with
/// `controllers:`, from the controllers' roles (declared, or the defaults of
/// control::ControllerRolesSpec), all controllers together: X_ss = the union of their
/// sensor_signals, B = the union of their control_outputs. Two linearizations about the same
/// operating point (docs/linear-analysis.md "Plant/controller partition of a model"):
///  * plant: the model with the controllers' commands replaced by inputs (controller states
///    removed from the linear state, held at the operating point), inputs = the loop commands
///    (B, then the other commands the controllers drive, as deviations from their operating-point
///    values), outputs = Model::control_signal_names() (X_ss, then the other signals the
///    controllers read, then the rest of the linear outputs' signals, as for LinearizeModel);
///  * controller: ControlSystem evaluated alone, states = its continuous states, inputs = the
///    loop signals (X_ss first), outputs = the loop commands (B first); sampled blocks are held at
///    their values (no continuous equivalent; a warning).
/// `options` as for LinearizeModel (nullptr: the engine's defaults). *report (optional) gets the
/// combined outcome (converged, evaluations, messages prefixed "plant: "/"controller: ").
/// Returns false with *diagnostics on error (no controllers, operating-point problems), at
/// SourceLoc{request.source_name}. Throws std::invalid_argument if request.model is null.
bool LinearizeModelPlantController(const OperatingPointRequest& request,
                                   const LinearizationOptions* options, PlantControllerLoop* loop,
                                   LinearizationReport* report, Diagnostics* diagnostics);

}  // namespace flexdyn::linear
