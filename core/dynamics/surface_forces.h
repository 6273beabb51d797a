#pragma once
// Solar radiation pressure and aerodynamic drag on one-sided flat plates (model-file `surfaces:`,
// docs/model-format.md; beyond CR-144020, which leaves environmental forces to the user, II.E).
//
// A plate of area A at a sensor point, outward normal n (an axis of the sensor triad), lit by the
// sun along s (unit, toward the sun) with cos(theta) = n.s > 0:
//   F_srp = -P A cos(theta) [ (1 - rho_s) s + 2 (rho_s cos(theta) + rho_d / 3) n ]
// (absorbed, specularly and diffusely reflected parts; Wie, Space Vehicle Dynamics and Control,
// sec. 11.3). Moving at v relative to the atmosphere (the point's velocity in N plus the
// reference orbit's) with cos(alpha) = n.v/|v| > 0:
//   F_drag = -1/2 rho C_D A |v|^2 cos(alpha) v/|v|,
// rho exponential in the altitude above the central body. Both act at the point, so they also
// torque the body and load its modes through [b_s]^T (II-74). In an eclipse by the central body
// F_srp is scaled by the sunlit fraction of the solar disc (eclipse.h). No shadowing between
// plates.

#include "core/dynamics/workspace.h"
#include "core/model/model.h"

namespace flexdyn::dynamics {

/// Density of the model's atmosphere at p_N (m, from No, along N) at time t, kg/m^3.
double CalcAtmosphereDensity(const Model& model, double t, const Eigen::Vector3d& p_N);

/// Adds the solar pressure and drag of every surface to {G} of its body. Needs the positions and
/// velocities of *ws.
void AddSurfaceForces(const Model& model, double t, Workspace* ws);

}  // namespace flexdyn::dynamics
