#include "core/integration/stiffness_estimate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

#include "core/dynamics/state_derivative.h"
#include "core/dynamics/workspace.h"

namespace flexdyn::integration {

SpectralRadiusEstimate EstimateSpectralRadius(const Model& model, double t, const Eigen::VectorXd& y,
                                              const Eigen::VectorXd& ydot,
                                              const Eigen::VectorXd& control_discrete) {
  const Eigen::Index n = model.num_states();
  if (n == 0 || y.size() != n || ydot.size() != n) {
    throw std::invalid_argument("EstimateSpectralRadius: needs " + std::to_string(n) +
                                " > 0 states and their derivatives");
  }
  SpectralRadiusEstimate estimate;
  dynamics::Workspace ws(model);
  if (control_discrete.size() == ws.control_discrete.size()) ws.control_discrete = control_discrete;
  // The usual difference increment (sqrt of the unit round-off, relative to the state's size)
  // along a unit direction.
  const double e0 = std::sqrt(std::numeric_limits<double>::epsilon()) * (1.0 + y.lpNorm<Eigen::Infinity>());
  Eigen::VectorXd y_plus(n), f_plus(n);
  // J v for a unit v by a forward difference with increment e; false if f fails or is not finite.
  auto jacobian_times = [&](const Eigen::VectorXd& v, double e, Eigen::VectorXd* Jv) {
    y_plus = y + e * v;
    ++estimate.num_evaluations;
    if (!dynamics::CalcStateDerivative(model, t, y_plus, &ws, &f_plus).ok || !f_plus.allFinite()) return false;
    *Jv = (f_plus - ydot) / e;
    return Jv->allFinite();
  };
  // J^2 v for a unit v (*J2v) with increment e; *Jv gets the intermediate J v.
  auto jacobian_squared_times = [&](const Eigen::VectorXd& v, double e, Eigen::VectorXd* Jv, Eigen::VectorXd* J2v) {
    if (!jacobian_times(v, e, Jv)) return false;
    const double norm = Jv->norm();
    if (norm == 0.0) {
      J2v->setZero(n);
      return true;
    }
    if (!jacobian_times(*Jv / norm, e, J2v)) return false;
    *J2v *= norm;
    return true;
  };
  // A fixed pseudo-random start (reproducible runs), with a share of every state.
  std::mt19937 random(20261220u);
  std::uniform_real_distribution<double> uniform(0.5, 1.5);
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v(i) = (i % 2 ? -1.0 : 1.0) * uniform(random);
  v.normalize();
  Eigen::VectorXd Jv(n), J2v(n);
  double radius_squared = 0.0;
  for (int k = 0; k < kSpectralRadiusIterations; ++k) {
    if (!jacobian_squared_times(v, e0, &Jv, &J2v)) return estimate;
    radius_squared = J2v.norm();  // |J^2 v| / |v|, |v| = 1
    if (radius_squared == 0.0) break;
    v = J2v / radius_squared;
  }
  // The dominant direction once more with e0/8: a smooth f gives the same product (to the
  // difference's truncation error); a jump or round-off noise gives one ~8 times larger.
  if (radius_squared > 0.0) {
    Eigen::VectorXd Jv_fine(n), J2v_fine(n);
    if (!jacobian_squared_times(v, e0, &Jv, &J2v) || !jacobian_squared_times(v, e0 / 8.0, &Jv_fine, &J2v_fine)) {
      return estimate;
    }
    if ((J2v_fine - J2v).norm() > 0.25 * J2v.norm()) return estimate;
    radius_squared = J2v.norm();
  }
  estimate.valid = true;
  estimate.radius_per_s = std::sqrt(radius_squared);
  std::vector<int> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  const size_t shown = std::min<size_t>(3, order.size());
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(shown), order.end(),
                    [&](int a, int b) { return std::abs(v(a)) > std::abs(v(b)); });
  for (size_t i = 0; i < shown; ++i) {
    if (i == 0 || std::abs(v(order[i])) >= 0.3 * std::abs(v(order[0]))) estimate.dominant_states.push_back(order[i]);
  }
  return estimate;
}

}  // namespace flexdyn::integration
