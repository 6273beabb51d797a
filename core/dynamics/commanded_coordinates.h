#pragma once
// Commanded hinge coordinates (docs/theory.md 5.6, docs/model-format.md "Commanded coordinates"):
// a coordinate in mode kCommanded is a constrained coordinate (a row of CR-144020 eq. II-5, like
// a prescribed one) whose target value alpha and rate alpha_dot are two auxiliary states, and
// whose target acceleration alpha_ddot follows from a controller command u:
//   rate servo:    alpha_ddot = (clamp(u, -r_max, r_max) - alpha_dot) / tau
//   acceleration:  alpha_ddot = clamp(u, (-r_max - alpha_dot) / tau, (r_max - alpha_dot) / tau)
// then clamped to [-a_max, a_max] (tau = servo_time_constant, r_max = rate_limit, a_max =
// acceleration_limit; a limit of 0 is none). Both rate rules are the same window on alpha_ddot;
// the clamps keep the right-hand side continuous in the state (kinks, no jumps) for CVODE.
// The hinge torque that enforces the motion is the multiplier lambda of the row.

#include <Eigen/Core>

#include "core/dynamics/workspace.h"
#include "core/model/model.h"

namespace flexdyn::dynamics {

/// Copies each commanded coordinate's target value and rate from the state y (num_states()) into
/// ws->hinges[k].commanded_value / commanded_rate, read by UpdatePositions and UpdateVelocities.
void SetCommandedTargets(const Model& model, const Eigen::VectorXd& y, Workspace* ws);

/// Target accelerations alpha_ddot of the commanded coordinates (file comment) from the commands
/// ws->control_commands (0 when empty) into ws->hinges[k].alpha_ddot. Call after the controllers
/// and before the multipliers (II-6).
void CalcCommandedAccelerations(const Model& model, Workspace* ws);

/// The servo law alone: target acceleration for command u at target rate `rate` (SI units of the
/// coordinate per s^2).
double CalcCommandedAcceleration(const CommandedSpec& law, double u, double rate);

/// d/dt [alpha; alpha_dot] of the commanded coordinates into their rows of *ydot.
void CalcCommandedStateRates(const Model& model, const Workspace& ws, Eigen::VectorXd* ydot);

}  // namespace flexdyn::dynamics
