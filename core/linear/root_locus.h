#pragma once
// Root locus of a SISO loop L(s) under negative feedback u = -k y (CR-144020 section III.D.5,
// eqs. III-71 to III-74): the closed-loop poles are the eigenvalues of
//   A_cl(k) = A - k / (1 + k D) B C        (never roots of polynomial coefficients P + k Q),
// for k from 0 to +inf (or to -inf, the complementary locus).
// Eigensolves use the controller-Hessenberg form (Q^T B = beta e_1, Q^T A Q upper Hessenberg) so
// that A_cl(k) stays upper Hessenberg and each costs only the Hessenberg QR iteration.
// Adaptive gains are stepped so that no root moves more than a fraction of its distance to the
// nearest other root per step. Between steps the roots are continued, not re-solved: each is
// predicted along its tangent and refined by Newton on 1 + k L(s) = 0 with L in its factored
// pole/zero form (locus_continuation.h; O(n) per root instead of O(n^3) per gain, and the same
// roots as the eigensolve to ~1e-13 relative on the 200-state validation loop). The step bound
// keeps every refined root the continuation of its own branch. The first step, forced (minimal)
// steps and any gain where Newton fails fall back to the eigensolve, its roots matched to the
// prediction. User gains (RootLocusOptions::gains) are always eigensolved.

#include <Eigen/Core>
#include <complex>
#include <functional>
#include <vector>

#include "core/linear/state_space.h"

namespace flexdyn::linear {

struct RootLocusOptions {
  /// Largest |k|; 0 = automatic: 100 R^r / |k_R| with R the radius of the open-loop poles and
  /// zeros and r the relative degree (the asymptotic branches |s| ~ (|k k_R|)^(1/r) then lie
  /// beyond the finite roots), or 100 / |D| for r = 0.
  double k_max = 0.0;
  bool negative_gains = false;  ///< the complementary locus k <= 0
  std::vector<double> gains;    ///< user gains (used as given, sorted by |k|); empty = adaptive
  int max_steps = 4000;         ///< adaptive steps limit
  /// Largest root displacement per step as a fraction of the distance to its nearest neighbour
  /// (or of the root radius for isolated roots).
  double max_relative_move = 0.1;
  /// Polled before every gain step (and before the break-away points); returning true stops the
  /// computation and returns the gains done so far with RootLocus::cancelled set. Empty = never.
  /// Called on the computing thread.
  std::function<bool()> cancel_requested;
  /// Called after every accepted gain with the fraction done in [0, 1] (log |k| over the adaptive
  /// range, or the share of user gains). Empty = none. Called on the computing thread.
  std::function<void(double fraction)> progress;
};

struct BreakawayPoint {
  std::complex<double> s;  ///< point where branches meet/leave, rad/s
  double k = 0.0;          ///< gain there (k = -1/L(s))
};

struct RootLocus {
  std::vector<double> gains;  ///< k values, increasing |k|, starting at 0 (adaptive)
  Eigen::MatrixXcd roots;     ///< (num_gains x n) closed-loop poles; column = one branch
  Eigen::VectorXcd open_loop_poles;
  Eigen::VectorXcd open_loop_zeros;
  int relative_degree = 0;
  double root_gain = 0.0;           ///< k_R of L
  double centroid = 0.0;            ///< asymptote centroid (sum p - sum z) / r, rad/s
  std::vector<double> asymptote_angles_deg;  ///< r angles for this sign of k
  std::vector<BreakawayPoint> breakaway_points;  ///< on this locus (k of the requested sign)
  /// True when RootLocusOptions::cancel_requested stopped the computation: gains/roots hold the
  /// samples done so far (possibly only k = 0) and breakaway_points is empty.
  bool cancelled = false;
  int num_eigensolves = 0;  ///< gains solved by the dense eigensolver (diagnostic)
};

/// Root locus of the 1-input 1-output loop `loop`.
RootLocus CalcRootLocus(const StateSpace& loop, const RootLocusOptions& options = {});

/// Closed-loop poles at one gain k (eigenvalues of A - k/(1 + kD) B C).
Eigen::VectorXcd CalcClosedLoopPoles(const StateSpace& loop, double k);

/// The closed loop of `loop` (1 input, 1 output) under the gain k (1 + k L = 0, the root
/// locus's convention): A - k/(1 + kD) B C, B/(1 + kD), C/(1 + kD), D/(1 + kD), same names.
/// Its eigenvectors are the closed-loop mode shapes. Throws std::invalid_argument for a loop
/// that is not SISO or when 1 + k D = 0 (algebraic loop).
StateSpace MakeClosedLoop(const StateSpace& loop, double k);

/// The gain that puts a closed-loop pole at s: k = -1/L(s). For s on the locus k is real; off the
/// locus `angle_error_deg` says how far arg(-1/L(s)) is from 0 (k > 0) or 180 deg (k < 0).
struct LocusPoint {
  std::complex<double> s;
  std::complex<double> k_complex;  ///< -1/L(s)
  double k = 0.0;                  ///< real part of k_complex
  double angle_error_deg = 0.0;    ///< arg(k_complex) distance to the nearest of 0 / 180 deg
  double wn_rad_s = 0.0;           ///< |s|
  double zeta = 0.0;               ///< -Re(s)/|s|; NaN for s = 0 exactly (undefined)
};
LocusPoint CalcGainAtPoint(const StateSpace& loop, const std::complex<double>& s);

}  // namespace flexdyn::linear
