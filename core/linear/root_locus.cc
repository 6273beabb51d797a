#include "core/linear/root_locus.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "core/linear/balance.h"
#include "core/linear/frequency_response.h"
#include "core/linear/hessenberg.h"
#include "core/linear/locus_continuation.h"
#include "core/linear/transfer_function.h"
#include "core/linear/zeros.h"

namespace flexdyn::linear {
namespace {

// Controller-Hessenberg form of (A, b, c): Q^T b = beta e_1, H = Q^T A Q upper Hessenberg, so
// A - g b c becomes H - g beta e_1 (c Q): only the first row changes and H stays Hessenberg.
struct ControllerHessenberg {
  Eigen::MatrixXd H;
  double beta = 0.0;
  Eigen::RowVectorXd c;
  double d = 0.0;
};

ControllerHessenberg MakeControllerHessenberg(const StateSpace& loop) {
  const int n = loop.num_states();
  ControllerHessenberg ch;
  ch.d = loop.D(0, 0);
  if (n == 0) return ch;
  const Balancing bal = CalcBalancing(loop.A);
  Eigen::VectorXd b(n);
  Eigen::RowVectorXd c(n);
  for (int i = 0; i < n; ++i) {
    const int k = bal.perm[static_cast<size_t>(i)];
    b(i) = loop.B(k, 0) / bal.scale(i);
    c(i) = loop.C(0, k) * bal.scale(i);
  }
  Eigen::MatrixXd A = bal.A_bal;
  const double bn = b.norm();
  if (bn == 0.0) {
    ch.H = A;
    ch.c = c;
    return ch;
  }
  // Householder P0 with P0 b = beta e_1.
  Eigen::VectorXd u = b;
  ch.beta = b(0) >= 0.0 ? -bn : bn;
  u(0) -= ch.beta;
  const double uu = u.squaredNorm();
  if (uu > 0.0) {
    const double t = 2.0 / uu;
    const Eigen::RowVectorXd uTA = u.transpose() * A;
    A.noalias() -= t * u * uTA;
    const Eigen::VectorXd Au = A * u;
    A.noalias() -= t * Au * u.transpose();
    c -= (t * c.dot(u)) * u.transpose();
  }
  // Hessenberg reflectors act on indices >= 1 and leave e_1 alone.
  HessenbergReduction hess = CalcHessenberg(A);
  ch.H = std::move(hess.H);
  Eigen::MatrixXd ct = c.transpose();
  hess.ApplyQTranspose(&ct);
  ch.c = ct.transpose();
  return ch;
}

// Eigenvalues of an upper Hessenberg matrix (no Hessenberg reduction).
Eigen::VectorXcd HessenbergEigenvalues(const Eigen::MatrixXd& H) {
  const Eigen::Index n = H.rows();
  Eigen::VectorXcd ev(n);
  if (n == 0) return ev;
  Eigen::RealSchur<Eigen::MatrixXd> schur(n);
  schur.computeFromHessenberg(H, H, /*computeU=*/false);
  if (schur.info() != Eigen::Success) {
    throw std::runtime_error("root locus: the QR algorithm did not converge");
  }
  const Eigen::MatrixXd& T = schur.matrixT();
  for (Eigen::Index i = 0; i < n;) {
    if (i == n - 1 || T(i + 1, i) == 0.0) {
      ev(i) = T(i, i);
      ++i;
    } else {
      // 2 x 2 block with a complex pair (as Eigen's EigenSolver reads it)
      const double p = 0.5 * (T(i, i) - T(i + 1, i + 1));
      double t0 = T(i + 1, i);
      double t1 = T(i, i + 1);
      const double maxval = std::max({std::abs(p), std::abs(t0), std::abs(t1)});
      t0 /= maxval;
      t1 /= maxval;
      const double p0 = p / maxval;
      const double z = maxval * std::sqrt(std::abs(p0 * p0 + t0 * t1));
      ev(i) = std::complex<double>(T(i + 1, i + 1) + p, z);
      ev(i + 1) = std::complex<double>(T(i + 1, i + 1) + p, -z);
      i += 2;
    }
  }
  return ev;
}

Eigen::VectorXcd PolesAt(const ControllerHessenberg& ch, double k) {
  const double denom = 1.0 + k * ch.d;
  if (denom == 0.0) {
    return Eigen::VectorXcd::Constant(ch.H.rows(), std::complex<double>(std::numeric_limits<double>::infinity(), 0.0));
  }
  const double g = k / denom;
  Eigen::MatrixXd Hk = ch.H;
  if (Hk.rows() > 0) Hk.row(0) -= (g * ch.beta) * ch.c;
  return HessenbergEigenvalues(Hk);
}

// Greedy matching of `next` to `reference` by increasing distance: returns next permuted so that
// entry i continues branch i.
Eigen::VectorXcd MatchRoots(const Eigen::VectorXcd& reference, const Eigen::VectorXcd& next) {
  const Eigen::Index n = reference.size();
  std::vector<std::pair<double, std::pair<int, int>>> pairs;
  pairs.reserve(static_cast<size_t>(n * n));
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      pairs.push_back({std::abs(reference(i) - next(j)), {static_cast<int>(i), static_cast<int>(j)}});
    }
  }
  std::sort(pairs.begin(), pairs.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<char> used_i(static_cast<size_t>(n), 0);
  std::vector<char> used_j(static_cast<size_t>(n), 0);
  Eigen::VectorXcd out(n);
  Eigen::Index assigned = 0;
  for (const auto& pr : pairs) {
    const int i = pr.second.first;
    const int j = pr.second.second;
    if (used_i[static_cast<size_t>(i)] || used_j[static_cast<size_t>(j)]) continue;
    used_i[static_cast<size_t>(i)] = 1;
    used_j[static_cast<size_t>(j)] = 1;
    out(i) = next(j);
    if (++assigned == n) break;
  }
  return out;
}

double RootRadius(const Eigen::VectorXcd& p, const Eigen::VectorXcd& z) {
  double r = 0.0;
  for (Eigen::Index i = 0; i < p.size(); ++i) r = std::max(r, std::abs(p(i)));
  for (Eigen::Index i = 0; i < z.size(); ++i) r = std::max(r, std::abs(z(i)));
  return r > 0.0 ? r : 1.0;
}

// Distance from each root to its nearest other root, (n); infinity for a single root.
Eigen::VectorXd NearestOtherRoot(const Eigen::VectorXcd& r) {
  const Eigen::Index n = r.size();
  Eigen::VectorXd d2 = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const double d = std::norm(r(i) - r(j));
      d2(i) = std::min(d2(i), d);
      d2(j) = std::min(d2(j), d);
    }
  }
  return d2.cwiseSqrt();
}

}  // namespace

Eigen::VectorXcd CalcClosedLoopPoles(const StateSpace& loop, double k) {
  ValidateStateSpace(loop, "root locus");
  if (loop.num_inputs() != 1 || loop.num_outputs() != 1) {
    throw std::invalid_argument("root locus: select one input and one output");
  }
  return PolesAt(MakeControllerHessenberg(loop), k);
}

StateSpace MakeClosedLoop(const StateSpace& loop, double k) {
  if (loop.num_inputs() != 1 || loop.num_outputs() != 1)
    throw std::invalid_argument("closed loop: the loop must have one input and one output");
  const double denom = 1.0 + k * loop.D(0, 0);
  if (denom == 0.0) throw std::invalid_argument("closed loop: 1 + k D = 0 (algebraic loop)");
  StateSpace cl = loop;
  cl.A = loop.A - (k / denom) * loop.B * loop.C;
  cl.B = loop.B / denom;
  cl.C = loop.C / denom;
  cl.D = loop.D / denom;
  return cl;
}

RootLocus CalcRootLocus(const StateSpace& loop, const RootLocusOptions& options) {
  const TransferFunction tf = CalcTransferFunction(loop);
  const int n = loop.num_states();
  RootLocus rl;
  rl.open_loop_poles = tf.poles;
  rl.open_loop_zeros = tf.zeros;
  rl.relative_degree = tf.relative_degree;
  rl.root_gain = tf.root_gain;
  const double sign = options.negative_gains ? -1.0 : 1.0;
  const ControllerHessenberg ch = MakeControllerHessenberg(loop);
  const double R = RootRadius(tf.poles, tf.zeros);

  // Asymptotes.
  if (tf.relative_degree > 0) {
    std::complex<double> sum = 0.0;
    for (Eigen::Index i = 0; i < tf.poles.size(); ++i) sum += tf.poles(i);
    for (Eigen::Index i = 0; i < tf.zeros.size(); ++i) sum -= tf.zeros(i);
    rl.centroid = sum.real() / tf.relative_degree;
    // 1 + k L = 0 with L ~ k_R / s^r: s^r = -k k_R, so arg s = (arg(-k k_R) + 2 pi q) / r.
    const bool kk_positive = sign * tf.root_gain > 0.0;
    for (int q = 0; q < tf.relative_degree; ++q) {
      const double base = kk_positive ? 180.0 : 0.0;
      double a = (base + 360.0 * q) / tf.relative_degree;
      if (a > 180.0) a -= 360.0;
      rl.asymptote_angles_deg.push_back(a);
    }
  }

  // Gains.
  double k_max = options.k_max;
  if (k_max <= 0.0) {
    if (tf.identically_zero || tf.root_gain == 0.0) {
      k_max = 1.0;
    } else if (tf.relative_degree > 0) {
      k_max = 100.0 * std::pow(R, tf.relative_degree) / std::abs(tf.root_gain);
    } else {
      k_max = 100.0 / std::abs(tf.root_gain);
    }
  }
  const auto cancel_requested = [&options]() {
    return options.cancel_requested && options.cancel_requested();
  };
  const auto report_progress = [&options](double fraction) {
    if (options.progress) options.progress(std::clamp(fraction, 0.0, 1.0));
  };
  std::vector<double> gains;
  std::vector<Eigen::VectorXcd> roots;
  // k = 0: the open-loop poles from the balanced eigenvalue problem (exact rigid-body zeros)
  Eigen::VectorXcd r0 = tf.poles;
  gains.push_back(0.0);
  roots.push_back(r0);
  if (!options.gains.empty()) {
    std::vector<double> user = options.gains;
    std::sort(user.begin(), user.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
    for (size_t i = 0; i < user.size(); ++i) {
      if (cancel_requested()) {
        rl.cancelled = true;
        break;
      }
      const double k = user[i];
      if (k == 0.0) continue;
      Eigen::VectorXcd next = PolesAt(ch, k);
      ++rl.num_eigensolves;
      roots.push_back(MatchRoots(roots.back(), next));
      gains.push_back(k);
      report_progress(static_cast<double>(i + 1) / static_cast<double>(user.size()));
    }
    // The user's 0 (if any) is the first row already; drop it when not asked for.
    if (std::find(options.gains.begin(), options.gains.end(), 0.0) == options.gains.end()) {
      gains.erase(gains.begin());
      roots.erase(roots.begin());
    }
  } else if (n > 0) {
    const LocusCorrector corrector(tf.poles, tf.zeros, tf.root_gain);
    double k = 0.0;
    double rho = 2.0;
    double k_first = 1e-8 * k_max;
    const double log_range = std::log(k_max / k_first);
    int steps = 0;
    Eigen::VectorXd nearest = NearestOtherRoot(roots.back());
    Eigen::VectorXcd tangent;    // ds/dk of the last accepted roots (Newton steps only)
    bool have_tangent = false;
    Eigen::VectorXcd next_tangent;
    while (k < k_max && steps < options.max_steps) {
      if (cancel_requested()) {
        rl.cancelled = true;
        break;
      }
      ++steps;
      const double k_try = k == 0.0 ? k_first : std::min(k * rho, k_max);
      const Eigen::VectorXcd& prev = roots.back();
      // Predictor: the tangent after a Newton step, else the secant through the last two samples.
      Eigen::VectorXcd predicted = prev;
      if (have_tangent) {
        predicted = prev + tangent * (sign * (k_try - k));
      } else if (roots.size() >= 2 && gains[gains.size() - 1] != gains[gains.size() - 2]) {
        const double frac = (k_try - k) / (gains.back() - gains[gains.size() - 2]);
        predicted = prev + (prev - roots[roots.size() - 2]) * std::min(frac, 4.0);
      }
      const bool forced = k != 0.0 && rho - 1.0 < 1e-9;
      // Corrector: Newton from the prediction. Converged roots are roots of 1 + k L; the n of
      // them are the whole set when no two coincide (a duplicate agrees to the Newton tolerance,
      // 1e-12, so anything closer than 1e-10 is handed to the eigensolve). Each root being its
      // own branch's continuation is the step bound below (a root that jumped to a neighbour's
      // place moved by more than max_relative_move of its distance).
      Eigen::VectorXcd next = predicted;
      Eigen::VectorXd next_nearest;
      bool via_newton = k != 0.0 && corrector.usable() &&
                        corrector.Correct(sign * k_try, &next, &next_tangent);
      if (via_newton) {
        next_nearest = NearestOtherRoot(next);
        for (int i = 0; i < n && via_newton; ++i) {
          via_newton = next_nearest(i) > 1e-10 * (std::abs(next(i)) + 1e-6 * R);
        }
      }
      if (!via_newton) {
        next = MatchRoots(predicted, PolesAt(ch, sign * k_try));
        next_nearest = NearestOtherRoot(next);
        ++rl.num_eigensolves;
      }
      // worst move relative to the distance to the nearest other root
      double worst = 0.0;
      for (int i = 0; i < n; ++i) {
        const double allowed = options.max_relative_move *
                               std::max({std::min(nearest(i), std::abs(prev(i)) + R), 1e-9 * R});
        const double move = std::abs(next(i) - prev(i));
        if (std::isfinite(move)) worst = std::max(worst, move / allowed);
      }
      if (worst <= 1.0 || forced || k == 0.0) {
        if (k == 0.0 && worst > 1.0) {
          k_first *= 0.1;  // start smaller
          if (k_first > 1e-300) continue;
        }
        k = k_try;
        gains.push_back(sign * k);
        roots.push_back(next);
        nearest = next_nearest;
        have_tangent = via_newton;
        if (via_newton) tangent.swap(next_tangent);
        if (worst < 0.3) rho = std::min(rho * rho, 4.0);
        report_progress(1.0 + std::log(k / k_max) / log_range);
      } else {
        rho = std::sqrt(rho);
      }
    }
  }
  rl.gains = gains;
  rl.roots.resize(static_cast<Eigen::Index>(gains.size()), n);
  for (size_t i = 0; i < roots.size(); ++i) rl.roots.row(static_cast<Eigen::Index>(i)) = roots[i].transpose();

  // Breakaway points: zeros of L'(s) = -C (sI - A)^-2 B, the transfer function of
  // ([A I; 0 A], [0; B], [-C 0]) -- roots of N'D - N D' without forming polynomials.
  if (!rl.cancelled && cancel_requested()) rl.cancelled = true;
  if (n > 0 && !tf.identically_zero && !rl.cancelled) {
    StateSpace deriv;
    deriv.A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    deriv.A.topLeftCorner(n, n) = loop.A;
    deriv.A.topRightCorner(n, n) = Eigen::MatrixXd::Identity(n, n);
    deriv.A.bottomRightCorner(n, n) = loop.A;
    deriv.B = Eigen::MatrixXd::Zero(2 * n, 1);
    deriv.B.bottomRows(n) = loop.B;
    deriv.C = Eigen::MatrixXd::Zero(1, 2 * n);
    deriv.C.leftCols(n) = -loop.C;
    deriv.D = Eigen::MatrixXd::Zero(1, 1);
    const SisoZeros dz = CalcSisoZeros(deriv);
    const HessenbergFrequencyEvaluator eval(loop);
    for (Eigen::Index i = 0; i < dz.zeros.size(); ++i) {
      const std::complex<double> s = dz.zeros(i);
      if (s.imag() < 0.0) continue;  // report the upper one of a conjugate pair
      int near_poles = 0;
      for (Eigen::Index j = 0; j < tf.poles.size(); ++j) {
        near_poles += std::abs(tf.poles(j) - s) <= 1e-6 * R ? 1 : 0;
      }
      double k = 0.0;
      if (near_poles >= 2) {
        k = 0.0;  // branches leaving a multiple pole
      } else {
        const std::complex<double> L = eval.EvalAt(s)(0, 0);
        if (!std::isfinite(L.real()) || std::abs(L) == 0.0) continue;
        const std::complex<double> K = -1.0 / L;
        if (std::abs(K.imag()) > 1e-6 * std::abs(K)) continue;
        k = K.real();
        if (sign * k < 0.0) continue;
      }
      rl.breakaway_points.push_back(BreakawayPoint{s, k});
    }
  }
  return rl;
}

LocusPoint CalcGainAtPoint(const StateSpace& loop, const std::complex<double>& s) {
  const HessenbergFrequencyEvaluator eval(loop);
  LocusPoint p;
  p.s = s;
  const std::complex<double> L = eval.EvalAt(s)(0, 0);
  p.k_complex = -1.0 / L;
  p.k = p.k_complex.real();
  const double a = std::abs(std::arg(p.k_complex)) * 180.0 / M_PI;  // in [0, 180]
  p.angle_error_deg = std::min(a, 180.0 - a);
  p.wn_rad_s = std::abs(s);
  // zeta = -cos(arg s) is undefined at s = 0 exactly: NaN, as MakeMode (eigen_analysis.h) gives
  // for an eigenvalue at 0 -- not MATLAB's -1, which reads as "unstable".
  p.zeta = p.wn_rad_s > 0.0 ? -s.real() / p.wn_rad_s : std::numeric_limits<double>::quiet_NaN();
  return p;
}

}  // namespace flexdyn::linear
