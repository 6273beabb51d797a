#pragma once
// Frequency response G(j w) = C (j w I - A)^-1 B + D for Bode, Nichols and Nyquist displays
// (CR-144020 section III.D.4). The state matrix is balanced and reduced once to upper Hessenberg
// form H = Q^T A Q (Laub 1981; blocked reduction in hessenberg.h); each frequency then costs one O(n^2) Hessenberg solve that keeps
// only two vectors in memory (see HessenbergFrequencyEvaluator). The magnitude comes from this
// state-space solve; the phase is put on the 360-degree branch given by the Bode-form factors
// (CalcBodePhase: the low-frequency phase is arg(k_B) - 90 N deg, in (-180, 180] - 90 N)
// so that it never depends on how densely the curve was sampled.
//
// The automatic grid covers the poles and zeros, adds the report's "vernier" points around every
// lightly damped pole and zero (spacing <= 0.25 zeta w_n near w_n) and finally locates every local
// magnitude maximum by golden-section search, so no resonance peak is missed by more than
// `peak_tolerance_dB` (default 0.1 dB).

#include <Eigen/Core>
#include <complex>
#include <string>
#include <vector>

#include "core/linear/state_space.h"
#include "core/linear/transfer_function.h"

namespace flexdyn::linear {

/// Evaluates G(j w) for all inputs and outputs of `sys` after one Hessenberg reduction.
/// Thread-safe for concurrent Eval calls (no mutable state).
class HessenbergFrequencyEvaluator {
 public:
  explicit HessenbergFrequencyEvaluator(const StateSpace& sys);
  /// (p x m) response at s = j w_rad_s (w may be 0). Entries are +inf when j w is an eigenvalue.
  Eigen::MatrixXcd Eval(double w_rad_s) const;
  /// The same at a general complex s.
  Eigen::MatrixXcd EvalAt(const std::complex<double>& s) const;
  int num_states() const { return static_cast<int>(H_.rows()); }

 private:
  Eigen::MatrixXd H_;   ///< (n x n) upper Hessenberg
  Eigen::MatrixXd Bh_;  ///< (n x m) Q^T T^-1 B
  Eigen::MatrixXd Ch_;  ///< (p x n) C T Q
  Eigen::MatrixXd D_;   ///< (p x m)
};

struct FrequencyGridOptions {
  double w_min_rad_s = 0.0;       ///< 0 = automatic (a decade below the smallest pole/zero)
  double w_max_rad_s = 0.0;       ///< 0 = automatic (a decade above the largest pole/zero)
  int points_per_decade = 50;     ///< base logarithmic density
  bool refine_resonances = true;  ///< vernier points near lightly damped roots + peak search
  double peak_tolerance_dB = 0.1; ///< accuracy of every local maximum of |G|
};

/// One SISO frequency response.
struct FrequencyResponse {
  std::string input_name;
  std::string output_name;
  std::vector<double> w_rad_s;                 ///< increasing, > 0 (or >= 0 on a user grid)
  std::vector<std::complex<double>> response;  ///< G(j w)
  std::vector<double> mag_dB;                  ///< 20 log10 |G|
  std::vector<double> phase_deg;               ///< on the Bode-form branch (see CalcBodePhase)
};

/// The automatic grid for `tf` (before the peak search, which needs the response).
std::vector<double> MakeFrequencyGrid(const TransferFunction& tf, const FrequencyGridOptions& options);

/// Response of a 1-input 1-output system on a given grid (rad/s, any order, >= 0).
FrequencyResponse CalcFrequencyResponse(const StateSpace& siso, const std::vector<double>& w_rad_s);

/// Response on the automatic grid, refined so that every local maximum of |G| is located within
/// options.peak_tolerance_dB.
FrequencyResponse CalcFrequencyResponseAuto(const StateSpace& siso,
                                            const FrequencyGridOptions& options = {});

/// Phase (radians) of value g put on the branch nearest to `reference_rad` (both at one w).
double PhaseOnBranch(const std::complex<double>& g, double reference_rad);

/// Phase of G(j w), radians, w >= 0, on the branch of the Bode form (CR-144020 III-69)
///   G(s) = k_B s^-N prod_i (1 - s/z_i) / prod_j (1 - s/p_j)   (roots away from the origin),
///   phase(w) = arg(k_B) - N pi/2 + sum_i BodeFactorArgument(z_i, w) - sum_j BodeFactorArgument(p_j, w)
/// with N = num_origin_poles - num_origin_zeros (net integrators) and arg(k_B) = 0 for k_B > 0,
/// pi for k_B < 0. Every factor starts at 0 at w = 0 and is continuous in w, so the phase starts
/// at arg(k_B) - N pi/2, in (-pi, pi] - N pi/2: (s-1)(s-2)/(s+1)^3 (k_B = 2) starts at 0, not at
/// 360 deg; 1/s at -90 deg; -1/(s+1) at +180 deg. Roots with |Re| <= tf.origin_tolerance count as
/// on the imaginary axis and are taken as the limit of light damping (see BodeFactorArgument).
/// Differs from CalcFactorPhase (the margins' branch) by a multiple of 2 pi, constant in w except
/// past an imaginary-axis root whose round-off real part is positive (there the factor branch
/// takes the right-half-plane limit).
double CalcBodePhase(const TransferFunction& tf, double w_rad_s);

/// arg(1 - j w / r), radians, continuous in w >= 0 from 0 at w = 0, for a root r != 0 (rad/s):
///   atan2(-w Re r, |r|^2 - w Im r),
/// in [0, pi) for Re r < 0 (left half plane), in (-pi, 0] for Re r > 0 (right half plane).
/// A root with |Re r| <= axis_tolerance is on the imaginary axis and is taken as the limit
/// Re r -> 0- (light damping): for Im r > 0 the factor is 0 below w = Im r, pi/2 at it and pi
/// above (a conjugate pair of undamped poles drops the phase by 180 deg at its frequency, a pair
/// of undamped zeros raises it by 180 deg); for Im r < 0 it stays 0.
double BodeFactorArgument(const std::complex<double>& root, double w_rad_s, double axis_tolerance = 0.0);

}  // namespace flexdyn::linear
