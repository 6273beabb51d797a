#pragma once
// Position and velocity passes over the tree (CR-144020 eqs. II-3, II-5 for a tree): body poses
// from hinge coordinates, body velocities U from the independent speeds, closure of loop hinges.

#include <Eigen/Core>

#include "core/dynamics/workspace.h"
#include "core/model/model.h"

namespace flexdyn::dynamics {

/// Unpacks positions q at time t: hinge coordinates (locked, prescribed, commanded, free), modal
/// coordinates, point frames, body poses (base to tip), and the coordinates and closure error of
/// loop hinges. Loop-hinge Euler angles are taken on the branch nearest their previous value.
/// Commanded coordinates take their targets from *ws (SetCommandedTargets,
/// core/dynamics/commanded_coordinates.h), since q holds no auxiliary states.
void UpdatePositions(const Model& model, double t, const Eigen::VectorXd& q, Workspace* ws);

/// Body velocities U from all speeds u (tree recursion). When `homogeneous`, prescribed and
/// commanded rates are taken as zero (used to form the loop-constraint matrix column by column).
void UpdateVelocities(const Model& model, double t, const Eigen::VectorXd& u, bool homogeneous,
                      Workspace* ws);

/// Loop-hinge constraint residual b_loop U - (alpha_dot - kappa * closure) over the constrained
/// coordinates of all loop hinges, at the current positions and velocities.
Eigen::VectorXd CalcLoopVelocityResidual(const Model& model, bool homogeneous, Workspace* ws);

/// Fills the dependent entries of u so that the loop constraints hold (least squares, minimum
/// norm, with closure-error stabilization). Requires UpdatePositions. Returns the residual norm.
double SolveDependentSpeeds(const Model& model, double t, Eigen::VectorXd* u, Workspace* ws);

/// Closes the loops at position level (coordinate partitioning; beyond CR-144020, which only
/// stabilizes, II-5): Newton steps on the positions of the dependent speeds with the others
/// held, minimum-norm where loop constraints are redundant, from the pose of the last
/// UpdatePositions(q). On success *ws holds the closed pose and ws->q_closed its positions
/// (ws->loops_closed); otherwise *ws is returned to the pose of q. Returns the closure error
/// left (max norm of the loop-hinge closure, m and rad).
double CloseLoopPositions(const Model& model, double t, const Eigen::VectorXd& q, Workspace* ws);

/// Position-level closure stabilization rate kappa (1/s) used by SolveDependentSpeeds.
inline constexpr double kClosureStabilizationRate = 10.0;

}  // namespace flexdyn::dynamics
