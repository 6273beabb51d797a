#include "core/linear/frequency_response.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/linear/balance.h"
#include "core/linear/hessenberg.h"

namespace flexdyn::linear {

HessenbergFrequencyEvaluator::HessenbergFrequencyEvaluator(const StateSpace& sys) {
  ValidateStateSpace(sys, "frequency response");
  const int n = sys.num_states();
  D_ = sys.D;
  if (n == 0) {
    H_.resize(0, 0);
    Bh_.resize(0, sys.num_inputs());
    Ch_.resize(sys.num_outputs(), 0);
    return;
  }
  // Balance (a similarity T = P S), then H = Q^T A_bal Q.
  const Balancing bal = CalcBalancing(sys.A);
  Eigen::MatrixXd Bb(n, sys.num_inputs());
  Eigen::MatrixXd Cb(sys.num_outputs(), n);
  for (int i = 0; i < n; ++i) {
    const int k = bal.perm[static_cast<size_t>(i)];
    Bb.row(i) = sys.B.row(k) / bal.scale(i);
    Cb.col(i) = sys.C.col(k) * bal.scale(i);
  }
  HessenbergReduction hess = CalcHessenberg(bal.A_bal);
  H_ = std::move(hess.H);
  // Apply the reflectors to B and C^T instead of forming Q (an extra O(n^3)).
  Bh_ = Bb;
  hess.ApplyQTranspose(&Bh_);
  Eigen::MatrixXd Ct = Cb.transpose();
  hess.ApplyQTranspose(&Ct);
  Ch_ = Ct.transpose();
}

Eigen::MatrixXcd HessenbergFrequencyEvaluator::Eval(double w_rad_s) const {
  return EvalAt(std::complex<double>(0.0, w_rad_s));
}

// Solves (s I - H) x = Bh by Gaussian elimination on columns from the right (M P = U L with U
// upper triangular, L unit lower bidiagonal, P adjacent column swaps chosen for the larger pivot).
// Column j of U is only needed when it is formed, so the back substitution U w = Bh runs along with
// the elimination and the whole solve keeps two length-n vectors: O(n^2) flops, O(n) extra memory,
// and H is read once, column by column.
Eigen::MatrixXcd HessenbergFrequencyEvaluator::EvalAt(const std::complex<double>& s) const {
  const int n = static_cast<int>(H_.rows());
  const int m = static_cast<int>(Bh_.cols());
  const int p = static_cast<int>(Ch_.rows());
  Eigen::MatrixXcd G = D_.cast<std::complex<double>>();
  if (n == 0) return G;
  const double sr = s.real();
  const double si = s.imag();
  // carried column u (real/imag parts), right-hand sides r (real/imag), n x m
  Eigen::VectorXd ur = -H_.col(n - 1);
  Eigen::VectorXd ui = Eigen::VectorXd::Zero(n);
  ur(n - 1) += sr;
  ui(n - 1) += si;
  Eigen::MatrixXd rr = Bh_;
  Eigen::MatrixXd ri = Eigen::MatrixXd::Zero(n, m);
  Eigen::MatrixXd wr(n, m);
  Eigen::MatrixXd wi(n, m);
  std::vector<double> lr(static_cast<size_t>(n), 0.0);
  std::vector<double> li(static_cast<size_t>(n), 0.0);
  std::vector<char> swapped(static_cast<size_t>(n), 0);
  const double inf = std::numeric_limits<double>::infinity();
  auto singular = [&]() {
    return Eigen::MatrixXcd::Constant(p, m, std::complex<double>(inf, 0.0));
  };
  double* u_r = ur.data();
  double* u_i = ui.data();
  for (int j = n - 1; j >= 1; --j) {
    const double* h = H_.col(j - 1).data();  // column j-1 of H, rows 0..j
    const double mj = -h[j];                  // M(j, j-1), real
    const double ujr = u_r[j];
    const double uji = u_i[j];
    const double uj_abs2 = ujr * ujr + uji * uji;
    if (uj_abs2 >= mj * mj) {
      if (uj_abs2 == 0.0) return singular();
      // U(:, j) = u: w_j = r_j / u_j, r(0..j-1) -= u w_j
      for (int c = 0; c < m; ++c) {
        const double a = rr(j, c);
        const double b = ri(j, c);
        const double w_r = (a * ujr + b * uji) / uj_abs2;
        const double w_i = (b * ujr - a * uji) / uj_abs2;
        wr(j, c) = w_r;
        wi(j, c) = w_i;
        double* r_r = rr.col(c).data();
        double* r_i = ri.col(c).data();
        for (int i = 0; i < j; ++i) {
          r_r[i] -= u_r[i] * w_r - u_i[i] * w_i;
          r_i[i] -= u_r[i] * w_i + u_i[i] * w_r;
        }
      }
      // l = m_j / u_j; u <- m - l u  with m = -H(0..j-1, j-1) + s e_{j-1}
      const double l_r = mj * ujr / uj_abs2;
      const double l_i = -mj * uji / uj_abs2;
      for (int i = 0; i < j; ++i) {
        const double nr = -h[i] - (l_r * u_r[i] - l_i * u_i[i]);
        const double ni = -(l_r * u_i[i] + l_i * u_r[i]);
        u_r[i] = nr;
        u_i[i] = ni;
      }
      u_r[j - 1] += sr;
      u_i[j - 1] += si;
      lr[static_cast<size_t>(j)] = l_r;
      li[static_cast<size_t>(j)] = l_i;
    } else {
      // swap: U(:, j) = m (real except the diagonal entry s at row j-1), then u <- u - l m
      for (int c = 0; c < m; ++c) {
        const double w_r = rr(j, c) / mj;
        const double w_i = ri(j, c) / mj;
        wr(j, c) = w_r;
        wi(j, c) = w_i;
        double* r_r = rr.col(c).data();
        double* r_i = ri.col(c).data();
        for (int i = 0; i < j; ++i) {
          r_r[i] += h[i] * w_r;
          r_i[i] += h[i] * w_i;
        }
        // diagonal part s e_{j-1} of m
        r_r[j - 1] -= sr * w_r - si * w_i;
        r_i[j - 1] -= sr * w_i + si * w_r;
      }
      const double l_r = ujr / mj;
      const double l_i = uji / mj;
      for (int i = 0; i < j; ++i) {
        u_r[i] += l_r * h[i];
        u_i[i] += l_i * h[i];
      }
      // minus l * s at row j-1
      u_r[j - 1] -= l_r * sr - l_i * si;
      u_i[j - 1] -= l_r * si + l_i * sr;
      lr[static_cast<size_t>(j)] = l_r;
      li[static_cast<size_t>(j)] = l_i;
      swapped[static_cast<size_t>(j)] = 1;
    }
  }
  const double u0_abs2 = u_r[0] * u_r[0] + u_i[0] * u_i[0];
  if (u0_abs2 == 0.0) return singular();
  for (int c = 0; c < m; ++c) {
    const double a = rr(0, c);
    const double b = ri(0, c);
    wr(0, c) = (a * u_r[0] + b * u_i[0]) / u0_abs2;
    wi(0, c) = (b * u_r[0] - a * u_i[0]) / u0_abs2;
  }
  // x = P_{n-1} E_{n-1} ... P_1 E_1 w:  E_j: x_j -= l_j x_{j-1};  P_j: swap x_j, x_{j-1}
  for (int c = 0; c < m; ++c) {
    double* x_r = wr.col(c).data();
    double* x_i = wi.col(c).data();
    for (int j = 1; j < n; ++j) {
      const double l_r = lr[static_cast<size_t>(j)];
      const double l_i = li[static_cast<size_t>(j)];
      x_r[j] -= l_r * x_r[j - 1] - l_i * x_i[j - 1];
      x_i[j] -= l_r * x_i[j - 1] + l_i * x_r[j - 1];
      if (swapped[static_cast<size_t>(j)]) {
        std::swap(x_r[j], x_r[j - 1]);
        std::swap(x_i[j], x_i[j - 1]);
      }
    }
  }
  const Eigen::MatrixXd Gr = Ch_ * wr;
  const Eigen::MatrixXd Gi = Ch_ * wi;
  for (int i = 0; i < p; ++i) {
    for (int c = 0; c < m; ++c) G(i, c) += std::complex<double>(Gr(i, c), Gi(i, c));
  }
  return G;
}

double PhaseOnBranch(const std::complex<double>& g, double reference_rad) {
  if (!std::isfinite(g.real()) || !std::isfinite(g.imag()) || std::abs(g) == 0.0) {
    return reference_rad;
  }
  const double a = std::arg(g);
  return a + 2.0 * M_PI * std::round((reference_rad - a) / (2.0 * M_PI));
}

double BodeFactorArgument(const std::complex<double>& root, double w_rad_s, double axis_tolerance) {
  // (1 - j w / r) = (r - j w) conj(r) / |r|^2 = (|r|^2 - w Im r - j w Re r) / |r|^2: its imaginary
  // part keeps the sign of -Re r for all w > 0, so atan2 never meets its branch cut.
  const double re = std::abs(root.real()) <= axis_tolerance ? 0.0 : root.real();
  const double im = root.imag();
  const double x = re * re + im * im - w_rad_s * im;
  if (re != 0.0) return std::atan2(-w_rad_s * re, x);
  // On the axis: the limit Re r -> 0- of atan2(-w Re r, x).
  if (x > 0.0) return 0.0;
  return x < 0.0 ? M_PI : M_PI / 2;
}

double CalcBodePhase(const TransferFunction& tf, double w_rad_s) {
  const int n_int = tf.num_origin_poles - tf.num_origin_zeros;
  double phase = (tf.bode_gain < 0.0 ? M_PI : 0.0) - n_int * (M_PI / 2);
  for (Eigen::Index i = 0; i < tf.zeros.size(); ++i) {
    if (std::abs(tf.zeros(i)) <= tf.origin_tolerance) continue;  // in N
    phase += BodeFactorArgument(tf.zeros(i), w_rad_s, tf.origin_tolerance);
  }
  for (Eigen::Index i = 0; i < tf.poles.size(); ++i) {
    if (std::abs(tf.poles(i)) <= tf.origin_tolerance) continue;  // in N
    phase -= BodeFactorArgument(tf.poles(i), w_rad_s, tf.origin_tolerance);
  }
  return phase;
}

namespace {

void AddLogGrid(double w_lo, double w_hi, int per_decade, std::vector<double>* w) {
  const double decades = std::log10(w_hi / w_lo);
  const int count = std::max(2, static_cast<int>(std::ceil(decades * per_decade)) + 1);
  for (int i = 0; i < count; ++i) {
    w->push_back(w_lo * std::pow(10.0, decades * i / (count - 1)));
  }
}

void SortUnique(std::vector<double>* w) {
  std::sort(w->begin(), w->end());
  std::vector<double> out;
  for (double v : *w) {
    if (out.empty() || v > out.back() * (1.0 + 1e-13)) out.push_back(v);
  }
  *w = std::move(out);
}

double MagDb(const std::complex<double>& g) { return 20.0 * std::log10(std::abs(g)); }

}  // namespace

std::vector<double> MakeFrequencyGrid(const TransferFunction& tf, const FrequencyGridOptions& options) {
  std::vector<std::complex<double>> roots;
  for (Eigen::Index i = 0; i < tf.poles.size(); ++i) roots.push_back(tf.poles(i));
  for (Eigen::Index i = 0; i < tf.zeros.size(); ++i) roots.push_back(tf.zeros(i));
  double rmin = std::numeric_limits<double>::infinity();
  double rmax = 0.0;
  for (const auto& r : roots) {
    const double a = std::abs(r);
    if (a <= tf.origin_tolerance) continue;
    rmin = std::min(rmin, a);
    rmax = std::max(rmax, a);
  }
  double w_lo = options.w_min_rad_s;
  double w_hi = options.w_max_rad_s;
  if (w_lo <= 0.0) w_lo = rmax > 0.0 ? 0.1 * rmin : 0.01;
  if (w_hi <= 0.0) w_hi = rmax > 0.0 ? 10.0 * rmax : 100.0;
  if (!(w_hi > w_lo)) {
    throw std::invalid_argument("frequency grid: w_max (" + std::to_string(w_hi) +
                                ") must exceed w_min (" + std::to_string(w_lo) + ")");
  }
  std::vector<double> w;
  AddLogGrid(w_lo, w_hi, std::max(options.points_per_decade, 2), &w);
  if (options.refine_resonances) {
    // Vernier increments (CR-144020 III.D.4) around lightly damped roots: spacing 0.25 sigma over
    // +-4 sigma, then growing by 1.25 until the base grid spacing takes over.
    const double base_ratio = std::pow(10.0, 1.0 / std::max(options.points_per_decade, 2));
    for (const auto& r : roots) {
      const double wn = std::abs(r);
      if (wn <= tf.origin_tolerance) continue;
      const double zeta = -r.real() / wn;
      const double wd = std::abs(r.imag());
      if (std::abs(zeta) >= 0.5 || wd < w_lo || wd > w_hi) continue;
      const double sigma = std::max(std::abs(r.real()), 1e-12 * wn);
      for (int k = -16; k <= 16; ++k) w.push_back(wd + 0.25 * k * sigma);
      for (double d = 4.0 * sigma * 1.25; d < (base_ratio - 1.0) * wd; d *= 1.25) {
        w.push_back(wd + d);
        w.push_back(wd - d);
      }
    }
  }
  std::vector<double> kept;
  for (double v : w) {
    if (v >= w_lo && v <= w_hi) kept.push_back(v);
  }
  SortUnique(&kept);
  return kept;
}

FrequencyResponse CalcFrequencyResponse(const StateSpace& siso, const std::vector<double>& w_rad_s) {
  const TransferFunction tf = CalcTransferFunction(siso);
  const HessenbergFrequencyEvaluator eval(siso);
  FrequencyResponse fr;
  fr.input_name = tf.input_name;
  fr.output_name = tf.output_name;
  for (double w : w_rad_s) {
    if (!(w >= 0.0) || !std::isfinite(w)) {
      throw std::invalid_argument("frequency response: frequencies must be finite and >= 0, got " +
                                  std::to_string(w));
    }
    const std::complex<double> g = eval.Eval(w)(0, 0);
    fr.w_rad_s.push_back(w);
    fr.response.push_back(g);
    fr.mag_dB.push_back(MagDb(g));
    fr.phase_deg.push_back(PhaseOnBranch(g, CalcBodePhase(tf, w)) * 180.0 / M_PI);
  }
  return fr;
}

FrequencyResponse CalcFrequencyResponseAuto(const StateSpace& siso, const FrequencyGridOptions& options) {
  const TransferFunction tf = CalcTransferFunction(siso);
  const HessenbergFrequencyEvaluator eval(siso);
  std::vector<double> w = MakeFrequencyGrid(tf, options);
  auto mag = [&eval](double x) { return MagDb(eval.Eval(x)(0, 0)); };
  std::vector<double> m(w.size());
  for (size_t i = 0; i < w.size(); ++i) m[i] = mag(w[i]);
  if (options.refine_resonances) {
    // Golden-section search on every interior local maximum, in log w.
    std::vector<double> extra;
    const double gr = (std::sqrt(5.0) - 1.0) / 2.0;
    for (size_t i = 1; i + 1 < w.size(); ++i) {
      if (!(m[i] >= m[i - 1] && m[i] >= m[i + 1]) || !std::isfinite(m[i])) continue;
      double a = std::log(w[i - 1]);
      double b = std::log(w[i + 1]);
      double fa = m[i - 1];
      double fb = m[i + 1];
      double x1 = b - gr * (b - a);
      double x2 = a + gr * (b - a);
      double f1 = mag(std::exp(x1));
      double f2 = mag(std::exp(x2));
      // Stop once the whole bracket (4 samples of a smooth unimodal peak) lies within 1 % of the
      // tolerance: the maximum between them cannot be higher by more than that order.
      for (int it = 0; it < 200; ++it) {
        if (b - a < 1e-14 ||
            std::max(f1, f2) - std::min(fa, fb) < 0.01 * options.peak_tolerance_dB) {
          break;
        }
        if (f1 > f2) {
          b = x2;
          fb = f2;
          x2 = x1;
          f2 = f1;
          x1 = b - gr * (b - a);
          f1 = mag(std::exp(x1));
        } else {
          a = x1;
          fa = f1;
          x1 = x2;
          f1 = f2;
          x2 = a + gr * (b - a);
          f2 = mag(std::exp(x2));
        }
      }
      extra.push_back(std::exp(f1 > f2 ? x1 : x2));
    }
    w.insert(w.end(), extra.begin(), extra.end());
    SortUnique(&w);
  }
  FrequencyResponse fr;
  fr.input_name = tf.input_name;
  fr.output_name = tf.output_name;
  for (double x : w) {
    const std::complex<double> g = eval.Eval(x)(0, 0);
    fr.w_rad_s.push_back(x);
    fr.response.push_back(g);
    fr.mag_dB.push_back(MagDb(g));
    fr.phase_deg.push_back(PhaseOnBranch(g, CalcBodePhase(tf, x)) * 180.0 / M_PI);
  }
  return fr;
}

}  // namespace flexdyn::linear
