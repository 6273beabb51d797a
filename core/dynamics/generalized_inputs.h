#pragma once
// Generalized input forces along the system speeds: a torque/force along a free hinge
// coordinate (acting between the hinge's two bodies, action and reaction), a torque in the Q
// triad for quaternion hinges, or a modal force on a body's xi_k. They are the plant inputs R_T
// of linear analysis (CR-144020 eq. III-28), and the way the controllers' generalized-force
// actuators (hinge.<h>.<coord>.torque, body.<b>.xiK.force; Model::actuators()) act.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/dynamics/workspace.h"
#include "core/model/model.h"

namespace flexdyn::dynamics {

/// Names of the inputs, one per entry of the full speed vector: "force." + speed name without a
/// trailing "_dot" (e.g. "force.hinge.h1.theta3", "force.hinge.orbit.w_x", "force.body.boom.xi1").
std::vector<std::string> GeneralizedInputNames(const Model& model);

/// Adds f (num_speeds) to the body force vectors {G} through the transposed kinematic
/// coefficients (virtual power f_i * u_i, CR-144020 eq. II-73). Needs the hinge coefficients of
/// the current evaluation in *ws.
void AddGeneralizedInputForces(const Model& model, const Eigen::VectorXd& f, Workspace* ws);

/// The generalized-force actuators (Model::actuators()) at (t, y): the applied forces into
/// ws->actuator_forces (num_speeds; saturated commands ws->control_commands, or the slew-limited
/// actuator states of y), added to {G} by AddGeneralizedInputForces. Call after the controllers
/// and after the hinge coefficients of the evaluation are in *ws.
void AddActuatorForces(const Model& model, const Eigen::VectorXd& y, Workspace* ws);

/// Rates of the slew-limited actuator states into *ydot (num_states):
/// F' = clamp((clamp(u, +-max) - F) / time_constant, +-slew_rate). After AddActuatorForces.
void CalcActuatorStateRates(const Model& model, const Workspace& ws, Eigen::VectorXd* ydot);

}  // namespace flexdyn::dynamics
