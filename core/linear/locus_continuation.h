#pragma once
// Newton corrector for root-locus continuation. For a SISO loop in pole/zero/gain form
//   L(s) = k_R prod_i (s - z_i) / prod_j (s - p_j)          (transfer_function.h)
// the closed-loop poles at gain k are the roots of h(s) = 1 + k L(s) (the eigenvalues of
// A - k/(1 + kD) B C: det(sI - A_cl) = det(sI - A)(1 + k L(s)) / (1 + k D)). Given good starting
// values (the previous gain's poles moved along their tangents), each pole is refined by Newton
//   s <- s - h/h' = s - (w + 1) / Lambda,   w = 1/(k L(s)),   Lambda = L'/L = sum 1/(s - z) - sum 1/(s - p),
// at O(n) per pole and iteration instead of an O(n^3) eigensolve per gain.
// Hand-written: Eigen (and its unsupported PolynomialSolver, a companion-matrix eigensolve) has no
// root refinement on a factored rational function.
// Accuracy: each zero is paired with its nearest pole and a pair is evaluated as
//   (s - p)/(s - z) = 1 + (z - p)/(s - z),   1/(s - z) - 1/(s - p) = (z - p)/((s - z)(s - p)),
// so a lightly damped pole/zero pair closer than the roots' spacing loses no digits; products are
// rescaled by powers of two against over/underflow. Pairs with z = p (to rounding) are exact
// cancellations (decoupled modes): their closed-loop pole stays at p and is not iterated.

#include <Eigen/Core>
#include <vector>

namespace flexdyn::linear {

class LocusCorrector {
 public:
  /// poles (n), zeros (m <= n), root_gain k_R of L (rad/s; see TransferFunction).
  LocusCorrector(const Eigen::VectorXcd& poles, const Eigen::VectorXcd& zeros, double root_gain);

  /// False when the factor form cannot be used (k_R = 0 or not finite, no poles).
  bool usable() const { return usable_; }

  /// Refines the n roots `*s` of 1 + k L(s) = 0 in place (each to |ds| <= 1e-12 (|s| + 1e-6 R),
  /// R the radius of the poles and zeros) and writes their tangents ds/dk = -1/(k Lambda) to
  /// `*ds_dk` (n; 0 for the poles of cancelled pairs). The root nearest each cancelled pole is
  /// kept as given. Returns false when some root did not converge in `max_iterations` or left the
  /// finite numbers; *s is then unspecified.
  bool Correct(double k, Eigen::VectorXcd* s, Eigen::VectorXcd* ds_dk, int max_iterations = 12) const;

 private:
  bool usable_ = false;
  double root_gain_ = 0.0;
  double radius_ = 1.0;
  // Pairs (z_i, p_i): real/imaginary parts of p and of z - p, (num pairs).
  std::vector<double> pair_p_re_, pair_p_im_, pair_dzp_re_, pair_dzp_im_;
  // Poles without a zero, (n - m - cancelled).
  std::vector<double> lone_p_re_, lone_p_im_;
  Eigen::VectorXcd cancelled_poles_;
};

}  // namespace flexdyn::linear
