#pragma once
// Thermal deformation (CR-144020 section II.E): the restoring force of a flexible body becomes
// -[k](xi - xi_thermal), i.e. {G} gains [k] xi_thermal on the modal rows. Built-in model: the
// deformation follows the sun angle of a surface, xi_thermal = xi_sun max(0, n . s), with n an
// axis of a sensor triad (turning with the body) and s the environment's sun direction. Quasi-
// static heating: no thermal lag.

#include "core/dynamics/workspace.h"
#include "core/model/model.h"

namespace flexdyn::dynamics {

/// xi_thermal of model.thermal()[i] for the current attitude in *ws.
Eigen::VectorXd CalcThermalDeformation(const Model& model, int i, const Workspace& ws);

/// Adds [k] xi_thermal of every thermal model to {G} of its body.
void AddThermalForces(const Model& model, Workspace* ws);

}  // namespace flexdyn::dynamics
