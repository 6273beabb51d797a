#include "core/linear/eigen_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/linear/balance.h"

namespace flexdyn::linear {

Mode MakeMode(const std::complex<double>& eigenvalue) {
  Mode m;
  m.eigenvalue = eigenvalue;
  m.wn_rad_s = std::abs(eigenvalue);
  m.freq_Hz = m.wn_rad_s / (2.0 * M_PI);
  // zeta = -cos(arg lambda) is undefined at lambda = 0 (no direction): NaN, not MATLAB's -1.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  m.zeta = m.wn_rad_s > 0.0 ? -eigenvalue.real() / m.wn_rad_s : nan;
  // A time constant describes a decay: only for Re(lambda) < 0.
  m.time_constant_s = eigenvalue.real() < 0.0 ? -1.0 / eigenvalue.real() : nan;
  return m;
}

std::vector<Mode> CalcModes(const StateSpace& sys, bool with_vectors) {
  const int n = sys.num_states();
  Eigen::VectorXcd lambda;
  Eigen::MatrixXcd V;
  if (with_vectors) {
    CalcEigenvectors(sys.A, &lambda, &V);
  } else {
    lambda = CalcEigenvalues(sys.A);
  }
  std::vector<int> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&lambda](int a, int b) {
    const double ma = std::abs(lambda(a));
    const double mb = std::abs(lambda(b));
    if (ma != mb) return ma < mb;
    if (lambda(a).real() != lambda(b).real()) return lambda(a).real() < lambda(b).real();
    return lambda(a).imag() < lambda(b).imag();
  });
  std::vector<Mode> modes;
  modes.reserve(static_cast<size_t>(n));
  for (int k : order) {
    Mode m = MakeMode(lambda(k));
    if (with_vectors) m.eigenvector = V.col(k);
    modes.push_back(std::move(m));
  }
  return modes;
}

std::vector<ModeComponent> CalcModeShape(const Mode& mode,
                                         const std::vector<std::string>& state_names,
                                         double relative_threshold) {
  std::vector<ModeComponent> comps;
  const Eigen::Index n = mode.eigenvector.size();
  if (n == 0) return comps;
  const double vmax = mode.eigenvector.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::complex<double> v = mode.eigenvector(i);
    if (std::abs(v) < relative_threshold * vmax) continue;
    ModeComponent c;
    c.state = static_cast<int>(i);
    c.state_name = i < static_cast<Eigen::Index>(state_names.size())
                       ? state_names[static_cast<size_t>(i)]
                       : "x" + std::to_string(i + 1);
    c.value = v;
    c.magnitude = std::abs(v);
    c.phase_deg = std::arg(v) * 180.0 / M_PI;
    comps.push_back(c);
  }
  std::stable_sort(comps.begin(), comps.end(),
                   [](const ModeComponent& a, const ModeComponent& b) {
                     return a.magnitude > b.magnitude;
                   });
  return comps;
}

std::string DescribeModeOwner(const Mode& mode, const std::vector<std::string>& state_names) {
  if (mode.eigenvector.size() != static_cast<Eigen::Index>(state_names.size()) || state_names.empty())
    return std::string();
  Eigen::Index dominant = 0;
  mode.eigenvector.cwiseAbs().maxCoeff(&dominant);
  std::string name = state_names[static_cast<size_t>(dominant)];
  auto strip_suffix = [](std::string* s, const std::string& suffix) {
    if (s->size() > suffix.size() && s->compare(s->size() - suffix.size(), suffix.size(), suffix) == 0)
      s->resize(s->size() - suffix.size());
  };
  strip_suffix(&name, "_dot");
  // <kind>.<item>.<coordinate>
  const size_t first = name.find('.');
  const size_t second = first == std::string::npos ? std::string::npos : name.find('.', first + 1);
  if (second == std::string::npos) return name;
  const std::string kind = name.substr(0, first);
  const std::string item = name.substr(first + 1, second - first - 1);
  const std::string coordinate = name.substr(second + 1);
  if (kind == "body" && coordinate.rfind("xi", 0) == 0) return item + " mode " + coordinate.substr(2);
  if (kind == "hinge") return "hinge " + item + " " + coordinate;
  if (kind == "wheel") return "wheel " + item;
  if (kind == "control") return "controller " + item;
  return name;
}

}  // namespace flexdyn::linear
