#include "core/model/function_samples.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/model/load_function.h"
#include "core/model/time_function.h"

namespace flexdyn {
namespace {

std::vector<double> EvenTimes(double t0, double t1, int n) {
  if (!(t1 > t0) || n < 2) {
    throw std::invalid_argument("function samples: need t0 < t1 and n >= 2, got [" +
                                std::to_string(t0) + ", " + std::to_string(t1) + "], n = " +
                                std::to_string(n));
  }
  std::vector<double> t(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) t[i] = i + 1 == n ? t1 : t0 + (t1 - t0) * i / (n - 1);
  return t;
}

}  // namespace

FunctionSamples SampleLoadFunction(const LoadFunctionSpec& spec, double t0, double t1, int n) {
  FunctionSamples s;
  s.t = EvenTimes(t0, t1, n);
  LoadFunction f;
  try {
    f = LoadFunction(spec);
  } catch (const std::invalid_argument& e) {
    s.t.clear();
    s.error = e.what();
    return s;
  }
  // Both sides of each jump inside the span.
  constexpr double kBelow = -std::numeric_limits<double>::infinity();
  const size_t max_jumps = 2 * static_cast<size_t>(n);
  std::vector<double> jumps;
  for (double tj = f.NextJumpTime(t0); tj <= t1 && jumps.size() < 2 * max_jumps;
       tj = f.NextJumpTime(tj)) {
    jumps.push_back(std::nextafter(tj, kBelow));
    jumps.push_back(tj);
  }
  s.t.insert(s.t.end(), jumps.begin(), jumps.end());
  std::sort(s.t.begin(), s.t.end());
  s.t.erase(std::unique(s.t.begin(), s.t.end()), s.t.end());
  s.value.reserve(s.t.size());
  for (double t : s.t) s.value.push_back(f.Value(t));
  return s;
}

FunctionSamples SampleTimeFunction(const TimeFunctionSpec& spec, double t0, double t1, int n) {
  FunctionSamples s;
  s.t = EvenTimes(t0, t1, n);
  TimeFunction f;
  try {
    f = TimeFunction(spec);
  } catch (const std::invalid_argument& e) {
    s.t.clear();
    s.error = e.what();
    return s;
  }
  s.value.reserve(s.t.size());
  for (double t : s.t) s.value.push_back(f.Value(t));
  return s;
}

}  // namespace flexdyn
