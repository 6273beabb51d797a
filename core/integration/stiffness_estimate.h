#pragma once
// A cheap estimate, before a run, of how fast the fastest motion of a model is: the spectral
// radius max |lambda| of the state Jacobian J = df/dy at (t, y). A non-stiff method (Adams with
// fixed-point iteration) cannot take steps much longer than ~1/max |lambda| whatever the accuracy
// asked for, so the estimate predicts a run that would need far too many steps (Simulate refuses
// it at the start, suggesting BDF, instead of grinding until its progress guard stops it).
//
// Power iteration on J^2 with finite-difference products J v = (f(y + e v) - f(y)) / e: a
// conjugate pair +-i w (an undamped oscillation) is the single eigenvalue -w^2 of J^2, so the
// iteration settles on it where plain power iteration on J would oscillate; and J^2 removes the
// position/speed unit mismatch that makes |J v| / |v| of the first-order form meaningless. The
// cost is bounded whatever the model size: 2 kSpectralRadiusIterations + 4 evaluations of f.

#include <Eigen/Core>
#include <vector>

#include "core/model/model.h"

namespace flexdyn::integration {

/// J^2 products of the power iteration (each costs two evaluations of the state derivative).
inline constexpr int kSpectralRadiusIterations = 10;

struct SpectralRadiusEstimate {
  /// False when an evaluation failed or was not finite, or f is not smooth along the dominant
  /// direction (the last product with e and e/8 disagree: a jump such as Coulomb friction at rest,
  /// an on/off controller at its switching point, or round-off noise): then use nothing here.
  bool valid = false;
  /// Estimate of max |lambda(J)|, 1/s: from below for a normal J with a well-separated radius
  /// (the usual power-iteration convergence); the first-order form of a damped model is not
  /// normal, and ten iterations may then overshoot by a few per cent (samples/hub_appendage.yaml:
  /// +4 %), which the tenfold margin of Simulate's check absorbs.
  double radius_per_s = 0.0;
  /// States (Model::state_names() indices) with the largest shares of the dominant vector, at most
  /// three, each at least 0.3 x the largest, largest first: the motion that is fast (a mode's
  /// largest coordinate need not be the stiff spring's own, so more than one is named).
  std::vector<int> dominant_states;
  int num_evaluations = 0;  ///< evaluations of the state derivative spent
};

/// Estimates the spectral radius of df/dy at (t, y) for `model`. `ydot` = f(t, y) (the caller has
/// it from its evaluation there); `control_discrete` the held discrete controller states at t
/// (Workspace::control_discrete; empty without controllers). Uses its own workspace: the caller's
/// is untouched. y.size() must be model.num_states() > 0, else std::invalid_argument.
SpectralRadiusEstimate EstimateSpectralRadius(const Model& model, double t, const Eigen::VectorXd& y,
                                              const Eigen::VectorXd& ydot,
                                              const Eigen::VectorXd& control_discrete);

}  // namespace flexdyn::integration
