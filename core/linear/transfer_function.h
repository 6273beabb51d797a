#pragma once
// Single-input single-output transfer functions in pole/zero/gain form (CR-144020 eqs. III-33,
// III-34, III-48, III-69):
//   G(s) = k_R prod_i (s - z_i) / prod_j (s - p_j)
// with the poles the eigenvalues of A and the zeros from the orthogonal deflation in zeros.h.
// The Bode gain k_B is the low-frequency coefficient once the factors at the origin are taken out:
//   G(s) ~ k_B s^(n0z - n0p) as s -> 0,   k_B = k_R prod_{z_i != 0} (-z_i) / prod_{p_j != 0} (-p_j).

#include <Eigen/Core>
#include <complex>
#include <string>
#include <vector>

#include "core/linear/state_space.h"

namespace flexdyn::linear {

struct TransferFunctionOptions {
  /// Absolute rank threshold of the zero deflation; 0 = automatic (see CalcSisoZeros).
  double rank_tolerance = 0.0;
  /// |lambda| <= origin_tolerance counts as a pole/zero at the origin (for k_B and the type);
  /// negative = automatic: 1e-9 * max(1, max|A|).
  double origin_tolerance = -1.0;
};

struct TransferFunction {
  std::string input_name;
  std::string output_name;
  Eigen::VectorXcd poles;        ///< n eigenvalues of A, rad/s (sorted)
  Eigen::VectorXcd zeros;        ///< finite zeros, rad/s (sorted)
  double root_gain = 0.0;        ///< k_R (leading coefficient)
  double bode_gain = 0.0;        ///< k_B (see above)
  int relative_degree = -1;      ///< number of poles - number of zeros; -1 for G = 0
  int num_origin_poles = 0;      ///< poles with |p| <= origin tolerance
  int num_origin_zeros = 0;      ///< zeros with |z| <= origin tolerance
  bool identically_zero = false;
  double feedthrough = 0.0;      ///< D
  double origin_tolerance = 0.0; ///< the tolerance used
};

/// One factor of the Bode (time-constant) form of CR-144020 eq. III-69, normalized to 1 at s = 0:
///   first order  (1 + tau s),                      tau = -1/r for a real root r (corner |r|);
///   second order (1 + 2 zeta s/wn + s^2/wn^2),     wn = |r|, zeta = -Re(r)/|r| for a pair r, r*.
/// A stable pole has tau > 0 / zeta > 0; a right-half-plane root gives tau < 0 / zeta < 0.
struct BodeFactor {
  int order = 1;                 ///< 1 or 2
  std::complex<double> root;     ///< the root (second order: the member with Im > 0), rad/s
  double tau_s = 0.0;            ///< first order: time constant -1/r, s
  double corner_rad_s = 0.0;     ///< first order |r|, second order wn, rad/s
  double zeta = 0.0;             ///< second order: damping ratio
  double wn_rad_s = 0.0;         ///< second order: natural frequency, rad/s
};

/// G(s) = K s^(n0z - n0p) prod numerator factors / prod denominator factors (CR-144020 III-69),
/// K the Bode gain k_B; roots at the origin (integrators, differentiators) counted, not listed.
struct BodeForm {
  double gain = 0.0;             ///< K = k_B
  int num_origin_zeros = 0;      ///< differentiators s
  int num_origin_poles = 0;      ///< integrators 1/s
  std::vector<BodeFactor> numerator, denominator;  ///< ascending corner frequency
};

/// Poles, zeros and gains of a 1-input 1-output system.
TransferFunction CalcTransferFunction(const StateSpace& siso,
                                      const TransferFunctionOptions& options = {});

/// The Bode form of `tf`. A root is real when |Im r| <= imag_tolerance * max(1, |r|) (its real
/// part is used); complex roots pair with their conjugates (a root with Im > 0 gives the factor,
/// its partner with Im < 0 is skipped; real systems have exact conjugate pairs).
BodeForm CalcBodeForm(const TransferFunction& tf, double imag_tolerance = 1e-9);

/// "K s^n (1 + tau s)(1 + 2 zeta s/wn + s^2/wn^2) / (...)" with %.6g numbers, for reports.
std::string FormatBodeForm(const BodeForm& form);

/// G(s) evaluated from the factors (for checks; the frequency response uses the state space).
std::complex<double> EvalFactors(const TransferFunction& tf, const std::complex<double>& s);

/// Phase of G(j w), radians, w > 0, on the continuous branch defined by the factors:
/// arg(k_R) (0 or -pi) + sum arg(j w - z_i) - sum arg(j w - p_j), each factor's argument taken on
/// the branch continuous in w: (-pi/2, pi/2] for Re(z) <= 0 (imaginary-axis roots as the limit of
/// light damping) and (pi/2, 3 pi/2) for Re(z) > 0. At w -> 0+ the phase therefore starts at
/// arg(k_B) + 90 deg * (n0z - n0p), the textbook low-frequency value.
double CalcFactorPhase(const TransferFunction& tf, double w_rad_s);

/// Phase (radians) of a single factor (j w - r) on the branch described above.
double FactorArgument(const std::complex<double>& root, double w_rad_s);

}  // namespace flexdyn::linear
