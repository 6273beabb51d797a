#pragma once
// The acceleration-dependent part of the geometric stiffening load (beyond CR-144020;
// docs/theory.md 5.3). A body with geometric stiffness gets the generalized elastic force
// -sum_c load_c K_c xi (GeometricStiffnessSpec). The load of the centripetal cases (w) and the
// known part w x v - g_B of the a cases (g_B: uniform gravity along B, body force g_B - A(rho))
// are known before the constraint solve and enter {G} in CalcBodyForces; the reference point's
// v_dot (a cases) and w_dot (wdot cases) are unknowns of
// the same solve:
//   -sum_c load_c(U_dot) K_c xi = -P(xi) [w_dot; v_dot],   P = [K_wdot,i xi | K_a,i xi]  (N x 6)
// an unsymmetric addition to [m] that the symmetric constraint solver cannot take. It is solved
// by fixed-point iteration: U_dot^0 from the known load, then {G}_tail -= P U_dot^k and re-solve,
// until max |U_dot^(k+1) - U_dot^k| <= 1e-13 max |U_dot^(k+1)| over the accelerations (rigid and
// modal) of the coupled bodies, or the load P U_dot changes the modal forces by less than
// 1e-13 of their size (the next solve could move U_dot only by round-off), or the change stops
// shrinking below 1e-10 (the round-off floor). It converges when
// the spectral radius r of the map, ~ |P| |m^-1|, is below 1 (modal amplitudes small against
// the body size), geometrically at that rate; on a prescribed base two solves suffice. After
// the cap of 50 solves the evaluation fails with a message naming the body.
// Every evaluation starts from the known load, so the result is a function of (t, y) only.

#include <functional>

#include "core/dynamics/state_derivative.h"
#include "core/dynamics/workspace.h"
#include "core/model/model.h"

namespace flexdyn::dynamics {

/// Iteration cap of CalcAccelerationDependentStiffening.
inline constexpr int kGeometricLoadMaxIterations = 50;
/// Relative change of the coupled bodies' accelerations at which the iteration stops.
inline constexpr double kGeometricLoadTolerance = 1e-13;

/// True if geometric stiffening is on (model.options()) and some body has geometric stiffness.
bool HasGeometricStiffening(const Model& model);

/// Called after the constraint solve of the known load (ws->bodies[j].G, .U_dot filled):
/// subtracts P_j U_dot_j from the modal rows of each coupled body's {G} and calls `solve`
/// (which must rebuild the constraint right-hand side and solve II-6, II-1 again from the bodies'
/// current G into their U_dot) until converged. Returns true at once (without calling `solve`)
/// when no body couples (xi = 0, or only the 9 older cases with zero a matrices). On
/// non-convergence returns false with status->message naming the body; a false from `solve`
/// is passed on (its status is the caller's).
bool CalcAccelerationDependentStiffening(const Model& model, double t,
                                         const std::function<bool()>& solve, Workspace* ws,
                                         EvalStatus* status);

}  // namespace flexdyn::dynamics
