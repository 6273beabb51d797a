#include "core/linear/linearize.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace flexdyn::linear {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

class Evaluator {
 public:
  Evaluator(const DynamicsFunction& f, double t, int n, int m, int p)
      : f_(f), t_(t), n_(n), m_(m), p_(p) {}
  // w = [x_dot; y] at v = [x; u]
  Eigen::VectorXd operator()(const Eigen::VectorXd& v) {
    ++count_;
    Eigen::VectorXd x_dot = Eigen::VectorXd::Zero(n_);
    Eigen::VectorXd y = Eigen::VectorXd::Zero(p_);
    f_(t_, v.head(n_), v.tail(m_), &x_dot, &y);
    if (x_dot.size() != n_ || y.size() != p_) {
      throw std::invalid_argument("Linearize: the model function returned " +
                                  std::to_string(x_dot.size()) + " derivatives and " +
                                  std::to_string(y.size()) + " outputs, expected " +
                                  std::to_string(n_) + " and " + std::to_string(p_));
    }
    Eigen::VectorXd w(n_ + p_);
    w << x_dot, y;
    for (Eigen::Index i = 0; i < w.size(); ++i) {
      if (!std::isfinite(w(i))) {
        throw std::invalid_argument("Linearize: the model function returned a non-finite value "
                                    "(entry " + std::to_string(i + 1) + ")");
      }
    }
    return w;
  }
  int count() const { return count_; }

 private:
  const DynamicsFunction& f_;
  double t_;
  int n_, m_, p_;
  int count_ = 0;
};

// Halvings whose estimates can be chosen: below 2^-kUsefulHalvings of the first step (1.5e-10 |q|
// for the 1 % start) the difference f(1/2) - f(0) keeps fewer than 6 digits of a function
// evaluated to ~1e-16 relative, and an engine's iterations (loop closure to 1e-14) make f
// piecewise there. The report halves on (to max_halvings) for its convergence test only.
constexpr int kUsefulHalvings = 26;

// CR-144020 eqs. III-14 to III-17 with the halving strategy of section III.A.
Eigen::VectorXd ReportColumn(Evaluator& F, const Eigen::VectorXd& v0, const Eigen::VectorXd& f0,
                             int j, const LinearizationOptions& o, int* halvings, double* step,
                             Eigen::VectorXd* error, bool* converged) {
  const double q0 = v0(j);
  // A value whose 1 % step would be below 1e-3 of the zero step (a coordinate that round-off left
  // at 1e-18 after a nonlinear run) is perturbed as 0 is: such a step leaves only round-off in f.
  const double relative_step = o.relative_perturbation * std::abs(q0);
  double delta = relative_step >= 1e-3 * o.zero_perturbation ? relative_step : o.zero_perturbation;
  auto at = [&](double eta) {
    Eigen::VectorXd v = v0;
    v(j) = q0 + eta * delta;
    return F(v);
  };
  Eigen::VectorXd f1 = at(1.0);
  Eigen::VectorXd fh = at(0.5);
  // e = -3 f(0) + 4 f(1/2) - f(1) as differences: exactly 0 where f does not change (-3 f(0)
  // alone rounds, 4e-4 after a 1e-5 step for an orbit radius of 7e6 m).
  auto estimate = [&]() -> Eigen::VectorXd { return (4.0 * (fh - f0) - (f1 - f0)) / delta; };
  Eigen::VectorXd prev = estimate();
  const double rel = 0.5 * std::pow(10.0, 1 - o.significant_digits);
  *converged = false;
  *halvings = 0;
  // Each element that has agreed (met the test below) is its own estimate: from the halving where
  // it first agrees it follows its estimates while their change shrinks and stops at the first
  // one that does not (the truncation/round-off crossover, as in Ridders' tableau). The halvings
  // go on until the column's slowest element agrees, and past its crossover an element only gains
  // round-off, 3 ulp(f) / delta: an output row of large magnitude (the angular momentum H_z ~ 1e3
  // N m s of a spinning beam) is noise at the step a small, noisy A entry of the same column
  // still asks for. An element still dominated by truncation keeps the last estimate, the
  // report's own answer. Without convergence the column's estimate is that of the halving whose
  // change was least over the column, not the last one (halving on past the crossover only adds
  // round-off), for every element that had not agreed by then: at steps near the resolution of
  // an engine's iterations (a loop closure solved to 1e-14) f is piecewise, and an element can
  // "agree" on the slope of a piece.
  const Eigen::Index rows = prev.size();
  Eigen::VectorXd own = prev, own_change = Eigen::VectorXd::Zero(rows);
  std::vector<char> frozen(static_cast<size_t>(rows), 0);
  std::vector<int> agreed_at(static_cast<size_t>(rows), 0);  // 0: not yet
  Eigen::VectorXd est = prev;
  Eigen::VectorXd column_best = est, column_best_prev = prev;
  double column_best_change = std::numeric_limits<double>::infinity();
  int column_best_h = 0;
  for (int h = 1; h <= o.max_halvings; ++h) {
    delta *= 0.5;
    f1 = fh;       // old eta = 1/2 is the new eta = 1
    fh = at(0.5);  // the single new evaluation
    est = estimate();
    *halvings = h;
    bool all = true;
    for (Eigen::Index i = 0; i < rows; ++i) {
      const size_t k = static_cast<size_t>(i);
      const double change = std::abs(est(i) - prev(i));
      // agreement to N significant digits, with a floor at the round-off level of the difference
      const double noise = 100.0 * kEps * (std::abs(f0(i)) + std::abs(fh(i)) + std::abs(f1(i))) / delta;
      const bool agrees = change <= rel * std::abs(est(i)) + noise;
      all = all && agrees;  // the report's test: every element at the same halving
      if (h > kUsefulHalvings) continue;  // the estimates below are chosen from the steps above
      if (agreed_at[k] > 0) {
        if (!frozen[k] && change < own_change(i)) {
          own(i) = est(i);
          own_change(i) = change;
        } else {
          frozen[k] = 1;
        }
      } else if (agrees) {
        agreed_at[k] = h;
        own(i) = est(i);
        own_change(i) = change;
      }
    }
    if (all) {  // (beyond kUsefulHalvings: the values come from the steps above, below)
      *converged = true;
      break;
    }
    const double change = (est - prev).lpNorm<Eigen::Infinity>();
    if (h <= kUsefulHalvings && change < column_best_change) {
      column_best_change = change;
      column_best = est;
      column_best_prev = prev;
      column_best_h = h;
    }
    prev = est;
  }
  *step = delta;
  Eigen::VectorXd best = est;
  *error = Eigen::VectorXd::Zero(rows);  // max_halvings = 0: the first estimate, unchecked
  for (Eigen::Index i = 0; i < rows; ++i) {
    const int at = agreed_at[static_cast<size_t>(i)];
    if (at > 0 && ((*converged && *halvings <= kUsefulHalvings) || at <= column_best_h)) {
      best(i) = own(i);
      (*error)(i) = own_change(i) / 3.0;  // O(delta^2) error: the last change / (4 - 1)
    } else if (*halvings > 0) {
      best(i) = column_best(i);
      (*error)(i) = std::abs(column_best(i) - column_best_prev(i)) / 3.0;
    }
  }
  return best;
}

// Central differences with Richardson extrapolation (Ridders 1982), element-wise best estimate.
Eigen::VectorXd RichardsonColumn(Evaluator& F, const Eigen::VectorXd& v0, const Eigen::VectorXd& f0,
                                 int j, double h0, int ntab, double* step, Eigen::VectorXd* error,
                                 bool* converged) {
  const double con = 1.4;
  const double con2 = con * con;
  const double safe = 2.0;
  const Eigen::Index r = f0.size();
  std::vector<std::vector<Eigen::VectorXd>> a(static_cast<size_t>(ntab),
                                              std::vector<Eigen::VectorXd>(static_cast<size_t>(ntab)));
  double h = h0;
  auto central = [&](double hh) {
    Eigen::VectorXd vp = v0;
    Eigen::VectorXd vm = v0;
    vp(j) += hh;
    vm(j) -= hh;
    const double actual = vp(j) - vm(j);  // the representable step
    return Eigen::VectorXd((F(vp) - F(vm)) / actual);
  };
  a[0][0] = central(h);
  Eigen::VectorXd ans = a[0][0];
  Eigen::VectorXd err = Eigen::VectorXd::Constant(r, std::numeric_limits<double>::infinity());
  std::vector<char> done(static_cast<size_t>(r), 0);
  for (int i = 1; i < ntab; ++i) {
    h /= con;
    a[0][static_cast<size_t>(i)] = central(h);
    double fac = con2;
    for (int k = 1; k <= i; ++k) {
      a[static_cast<size_t>(k)][static_cast<size_t>(i)] =
          (a[static_cast<size_t>(k - 1)][static_cast<size_t>(i)] * fac -
           a[static_cast<size_t>(k - 1)][static_cast<size_t>(i - 1)]) / (fac - 1.0);
      fac *= con2;
      for (Eigen::Index e = 0; e < r; ++e) {
        if (done[static_cast<size_t>(e)]) continue;
        const double v = a[static_cast<size_t>(k)][static_cast<size_t>(i)](e);
        const double errt =
            std::max(std::abs(v - a[static_cast<size_t>(k - 1)][static_cast<size_t>(i)](e)),
                     std::abs(v - a[static_cast<size_t>(k - 1)][static_cast<size_t>(i - 1)](e)));
        if (errt <= err(e)) {
          err(e) = errt;
          ans(e) = v;
        }
      }
    }
    bool all_done = true;
    for (Eigen::Index e = 0; e < r; ++e) {
      if (done[static_cast<size_t>(e)]) continue;
      // quit when the higher order is worse by a significant factor
      if (std::abs(a[static_cast<size_t>(i)][static_cast<size_t>(i)](e) -
                   a[static_cast<size_t>(i - 1)][static_cast<size_t>(i - 1)](e)) >= safe * err(e)) {
        done[static_cast<size_t>(e)] = 1;
      } else {
        all_done = false;
      }
    }
    if (all_done) break;
  }
  *step = h;
  *error = err;
  *converged = true;
  for (Eigen::Index e = 0; e < r; ++e) {
    const double noise = 1e3 * kEps * (1.0 + std::abs(f0(e))) / h0;
    if (err(e) > 1e-7 * std::abs(ans(e)) + noise) *converged = false;
  }
  return ans;
}

std::vector<std::string> NamesOrDefault(const std::vector<std::string>& names, int count,
                                        const std::string& prefix, const std::string& kind) {
  if (names.empty()) {
    std::vector<std::string> out;
    for (int i = 0; i < count; ++i) out.push_back(prefix + std::to_string(i + 1));
    return out;
  }
  if (static_cast<int>(names.size()) != count) {
    throw std::invalid_argument("Linearize: " + std::to_string(names.size()) + " " + kind +
                                " names for " + std::to_string(count) + " " + kind + "s");
  }
  return names;
}

}  // namespace

StateSpace Linearize(const DynamicsFunction& f, double t, const Eigen::VectorXd& x0,
                     const Eigen::VectorXd& u0, const std::vector<std::string>& state_names,
                     const std::vector<std::string>& input_names,
                     const std::vector<std::string>& output_names,
                     const LinearizationOptions& options, LinearizationReport* report) {
  const int n = static_cast<int>(x0.size());
  const int m = static_cast<int>(u0.size());
  // The number of outputs is what the names say, or what the function returns at the point.
  int p = static_cast<int>(output_names.size());
  if (output_names.empty()) {
    Eigen::VectorXd xd = Eigen::VectorXd::Zero(n);
    Eigen::VectorXd y;
    f(t, x0, u0, &xd, &y);
    p = static_cast<int>(y.size());
  }
  Evaluator F(f, t, n, m, p);
  Eigen::VectorXd v0(n + m);
  v0 << x0, u0;
  const Eigen::VectorXd f0 = F(v0);
  if (options.method == LinearizationOptions::Method::kReportQuadratic &&
      (options.significant_digits < 1 || options.significant_digits > 15)) {
    throw std::invalid_argument("Linearize: significant_digits must be in 1..15");
  }
  if (options.variable_scale.size() != 0 && options.variable_scale.size() != n + m) {
    throw std::invalid_argument("Linearize: variable_scale needs n + m entries");
  }
  Eigen::MatrixXd J(n + p, n + m);
  LinearizationReport rep;
  rep.error_estimate.resize(n + p, n + m);
  for (int j = 0; j < n + m; ++j) {
    bool ok = false;
    double step = 0.0;
    Eigen::VectorXd err;
    int halvings = 0;
    if (options.method == LinearizationOptions::Method::kReportQuadratic) {
      J.col(j) = ReportColumn(F, v0, f0, j, options, &halvings, &step, &err, &ok);
    } else {
      const double scale = options.variable_scale.size() == n + m ? options.variable_scale(j) : 1.0;
      const double h0 = options.richardson_initial_step * std::max(std::abs(v0(j)), scale);
      J.col(j) = RichardsonColumn(F, v0, f0, j, h0, std::max(options.richardson_table_size, 2),
                                  &step, &err, &ok);
    }
    rep.halvings.push_back(halvings);
    rep.final_step.push_back(step);
    rep.error_estimate.col(j) = err;
    if (!ok) {
      rep.converged = false;
      const std::string var = j < n ? "state " + (j < static_cast<int>(state_names.size()) ? "'" + state_names[j] + "'" : std::to_string(j + 1))
                                    : "input " + (j - n < static_cast<int>(input_names.size()) ? "'" + input_names[j - n] + "'" : std::to_string(j - n + 1));
      char detail[96];
      std::snprintf(detail, sizeof(detail), "max error estimate %.3g, last step %.3g, %d halvings",
                    err.maxCoeff(), step, halvings);
      rep.messages.push_back("linearization column for " + var +
                             " did not reach the requested accuracy (" + detail + ")");
    }
  }
  rep.num_evaluations = F.count();
  StateSpace sys;
  sys.A = J.topLeftCorner(n, n);
  sys.B = J.topRightCorner(n, m);
  sys.C = J.bottomLeftCorner(p, n);
  sys.D = J.bottomRightCorner(p, m);
  sys.state_names = NamesOrDefault(state_names, n, "x", "state");
  sys.input_names = NamesOrDefault(input_names, m, "u", "input");
  sys.output_names = NamesOrDefault(output_names, p, "y", "output");
  if (report != nullptr) *report = std::move(rep);
  return sys;
}

}  // namespace flexdyn::linear
