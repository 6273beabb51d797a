#include "core/model/time_function.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace flexdyn {

TimeFunction::TimeFunction(const TimeFunctionSpec& spec) : spec_(spec) {
  using Kind = TimeFunctionSpec::Kind;
  if (spec.kind == Kind::kSpinUp && !(spec.duration > 0.0))
    throw std::invalid_argument("spin_up: duration must be positive");
  if (spec.kind == Kind::kTable) {
    const std::vector<double>& t = spec.table_time;
    const std::vector<double>& y = spec.table_value;
    const size_t n = t.size();
    if (n < 2 || y.size() != n) throw std::invalid_argument("table: need >= 2 (time, value) pairs");
    for (size_t i = 1; i < n; ++i)
      if (!(t[i] > t[i - 1])) throw std::invalid_argument("table: times must increase");
    // Natural cubic spline (tridiagonal solve); hand-written: a few lines, no library needed.
    spline_m_.assign(n, 0.0);
    if (n > 2) {
      std::vector<double> c(n, 0.0), d(n, 0.0);
      for (size_t i = 1; i + 1 < n; ++i) {
        const double h0 = t[i] - t[i - 1];
        const double h1 = t[i + 1] - t[i];
        const double rhs = 6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
        const double diag = 2.0 * (h0 + h1) - h0 * c[i - 1];
        c[i] = h1 / diag;
        d[i] = (rhs - h0 * d[i - 1]) / diag;
      }
      for (size_t i = n - 2; i >= 1; --i) {
        spline_m_[i] = d[i] - c[i] * spline_m_[i + 1];
        if (i == 1) break;
      }
    }
  }
}

double TimeFunction::Value(double t) const {
  double v, r, a;
  Eval(t, &v, &r, &a);
  return v;
}

double TimeFunction::ValidUntil() const {
  if (spec_.kind == TimeFunctionSpec::Kind::kTable &&
      spec_.after_end == TimeFunctionSpec::AfterEnd::kError)
    return spec_.table_time.back();
  return std::numeric_limits<double>::infinity();
}

void TimeFunction::Eval(double t, double* value, double* rate, double* acceleration) const {
  using Kind = TimeFunctionSpec::Kind;
  double v = 0.0, r = 0.0, a = 0.0;
  switch (spec_.kind) {
    case Kind::kConstantRate:
      v = spec_.value0 + spec_.rate * t;
      r = spec_.rate;
      break;
    case Kind::kPolynomial: {
      // Horner for value and both derivatives.
      for (auto it = spec_.coefficients.rbegin(); it != spec_.coefficients.rend(); ++it) {
        a = a * t + 2.0 * r;
        r = r * t + v;
        v = v * t + *it;
      }
      break;
    }
    case Kind::kSinusoid: {
      const double w = spec_.frequency;
      const double phase = w * t + spec_.phase;
      v = spec_.offset + spec_.amplitude * std::sin(phase);
      r = spec_.amplitude * w * std::cos(phase);
      a = -spec_.amplitude * w * w * std::sin(phase);
      break;
    }
    case Kind::kSpinUp: {
      // Kane, Ryan & Banerjee (1987) smooth spin-up: rate rises as
      // W/T * (t - T/(2 pi) sin(2 pi t / T)) for t < T, then stays at W.
      const double W = spec_.final_rate;
      const double T = spec_.duration;
      const double k = 2.0 * M_PI / T;
      if (t < T) {
        v = spec_.value0 + W / T * (0.5 * t * t + (std::cos(k * t) - 1.0) / (k * k));
        r = W / T * (t - std::sin(k * t) / k);
        a = W / T * (1.0 - std::cos(k * t));
      } else {
        v = spec_.value0 + W * (t - 0.5 * T);
        r = W;
      }
      break;
    }
    case Kind::kTable: {
      const std::vector<double>& ts = spec_.table_time;
      const std::vector<double>& ys = spec_.table_value;
      const size_t n = ts.size();
      if (t >= ts.back() && spec_.after_end == TimeFunctionSpec::AfterEnd::kHoldRate) {
        // On along the end tangent; the natural spline's end curvature is 0, so the
        // acceleration stays continuous.
        const double h = ts[n - 1] - ts[n - 2];
        const double slope = (ys[n - 1] - ys[n - 2]) / h + h * spline_m_[n - 2] / 6.0;
        v = ys.back() + slope * (t - ts.back());
        r = slope;
        break;
      }
      if (t <= ts.front() || t >= ts.back()) {  // hold the end values, with the end slope zero
        v = t <= ts.front() ? ys.front() : ys.back();
        break;
      }
      const size_t i = static_cast<size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin()) - 1;
      const double h = ts[i + 1] - ts[i];
      const double A = (ts[i + 1] - t) / h;
      const double B = (t - ts[i]) / h;
      const double m0 = spline_m_[i], m1 = spline_m_[std::min(i + 1, n - 1)];
      v = A * ys[i] + B * ys[i + 1] + ((A * A * A - A) * m0 + (B * B * B - B) * m1) * h * h / 6.0;
      r = (ys[i + 1] - ys[i]) / h - (3.0 * A * A - 1.0) / 6.0 * h * m0 +
          (3.0 * B * B - 1.0) / 6.0 * h * m1;
      a = A * m0 + B * m1;
      break;
    }
  }
  *value = v;
  *rate = r;
  *acceleration = a;
}

}  // namespace flexdyn
