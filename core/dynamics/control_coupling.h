#pragma once
// The control system in the loop (CR-144020 eq. II-4): controllers read the sensor signals of
// the current positions and velocities (and the wheel and commanded-coordinate states, the hinge
// and modal coordinates and rates, the monitors) and drive wheel torques, load components,
// commanded hinge coordinates and generalized-force actuators; their
// continuous states are part of y (after the wheel states), their discrete states are held in
// the Workspace and updated by the simulator at sample hits (core/integration/simulator.cc).

#include <Eigen/Core>

#include "core/dynamics/workspace.h"
#include "core/model/model.h"

namespace flexdyn::dynamics {

/// Model::control_signal_names() values at (t, y) into ws->control_signals. Needs the positions
/// and velocities of *ws (after CalcAllSpeeds). Only the signals the controllers read are
/// computed (the others are 0), or all of them with `all_signals` (linear analysis outputs).
/// All are functions of (t, y) alone: sensor outputs, wheel and commanded-coordinate states,
/// positions and speeds, Euler angles and rotation vectors of quaternion hinges, the monitors
/// (which form the flexible bodies' mass matrices and the wheel kinematics here when read).
void CalcControlSignals(const Model& model, double t, const Eigen::VectorXd& y, Workspace* ws,
                        bool all_signals = false);

/// Signals, then the commands (ws->control_commands) and the controller state rates
/// (ws->control_state_dot) at (t, y) with the held discrete states ws->control_discrete.
void EvaluateControllers(const Model& model, double t, const Eigen::VectorXd& y, Workspace* ws);

}  // namespace flexdyn::dynamics
