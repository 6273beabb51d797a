#pragma once
// Thermal deformation (CR-144020 section II.E): the restoring force of a flexible body becomes
// -[k](xi - xi_thermal), i.e. {G} gains [k] xi_thermal on the modal rows. Built-in model: the
// deformation follows the sun angle of a surface, xi_thermal = xi_sun max(0, n . s), with n an
// axis of a sensor triad (turning with the body) and s the environment's sun direction, times the
// sunlit fraction of the solar disc in an eclipse (eclipse.h). Quasi-static heating: no thermal
// lag. User code (`model: command`): xi_thermal is the controller commands thermal.<body>.xi1..N,
// e.g. from a C plugin with its own thermal states (samples/plugins/).

#include "core/dynamics/workspace.h"
#include "core/model/model.h"

namespace flexdyn::dynamics {

/// xi_thermal of model.thermal()[i] at time t for the current attitude in *ws.
Eigen::VectorXd CalcThermalDeformation(const Model& model, double t, int i, const Workspace& ws);

/// Adds [k] xi_thermal of every thermal model to {G} of its body.
void AddThermalForces(const Model& model, double t, Workspace* ws);

}  // namespace flexdyn::dynamics
