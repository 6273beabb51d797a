#include "widgets/analysis/locus_interpolation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace flexdyn::widgets {

LocusInterpolation::LocusInterpolation(std::shared_ptr<const linear::RootLocus> locus)
    : locus_(std::move(locus)) {
  if (!locus_) throw std::invalid_argument("LocusInterpolation: no root locus");
  if (static_cast<Eigen::Index>(locus_->gains.size()) != locus_->roots.rows()) {
    throw std::invalid_argument("LocusInterpolation: gains and roots rows differ");
  }
  double lo = HUGE_VAL, hi = 0.0;
  for (double k : locus_->gains) {
    if (k != 0.0) lo = std::min(lo, std::abs(k));
    hi = std::max(hi, std::abs(k));
  }
  if (hi > 0.0) {
    abs_k_min_ = lo;
    abs_k_max_ = hi;
  }
}

Eigen::VectorXcd LocusInterpolation::PolesAtGain(double k) const {
  const std::vector<double>& gains = locus_->gains;
  const Eigen::MatrixXcd& roots = locus_->roots;
  if (gains.empty()) return Eigen::VectorXcd();
  const double abs_k = std::abs(k);
  // gains are sorted by increasing |k|.
  const auto upper = std::upper_bound(gains.begin(), gains.end(), abs_k,
                                      [](double a, double g) { return a < std::abs(g); });
  if (upper == gains.begin()) return roots.row(0).transpose();
  if (upper == gains.end()) return roots.row(roots.rows() - 1).transpose();
  const Eigen::Index i1 = upper - gains.begin();
  const Eigen::Index i0 = i1 - 1;
  const double k0 = std::abs(gains[static_cast<size_t>(i0)]);
  const double k1 = std::abs(gains[static_cast<size_t>(i1)]);
  const double t = k1 > k0 ? (abs_k - k0) / (k1 - k0) : 0.0;
  Eigen::VectorXcd poles(roots.cols());
  for (Eigen::Index b = 0; b < roots.cols(); ++b) {
    const std::complex<double> a = roots(i0, b), c = roots(i1, b);
    // A root that runs off to infinity (1 + k D = 0) keeps its last finite position.
    if (!std::isfinite(c.real()) || !std::isfinite(c.imag())) {
      poles(b) = a;
    } else {
      poles(b) = a + t * (c - a);
    }
  }
  return poles;
}

LocusBranchPoint LocusInterpolation::NearestOnBranch(int branch, const std::complex<double>& s,
                                                     double scale_x, double scale_y) const {
  LocusBranchPoint best;
  best.distance = std::numeric_limits<double>::infinity();
  const Eigen::MatrixXcd& roots = locus_->roots;
  if (branch < 0 || branch >= roots.cols() || roots.rows() == 0) return best;
  const double px = s.real() * scale_x, py = s.imag() * scale_y;
  auto consider = [&](Eigen::Index i, double t, const std::complex<double>& p) {
    const double d = std::hypot(p.real() * scale_x - px, p.imag() * scale_y - py);
    if (d < best.distance) {
      best.distance = d;
      best.branch = branch;
      best.sample = static_cast<int>(i);
      best.t = t;
      best.s = p;
    }
  };
  consider(0, 0.0, roots(0, branch));
  for (Eigen::Index i = 0; i + 1 < roots.rows(); ++i) {
    const std::complex<double> a = roots(i, branch), c = roots(i + 1, branch);
    if (!std::isfinite(std::abs(a)) || !std::isfinite(std::abs(c))) continue;
    // Projection of the query point on the segment, in the weighted metric.
    const double ax = a.real() * scale_x, ay = a.imag() * scale_y;
    const double dx = c.real() * scale_x - ax, dy = c.imag() * scale_y - ay;
    const double len2 = dx * dx + dy * dy;
    const double t = len2 > 0.0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / len2, 0.0, 1.0) : 0.0;
    consider(i, t, a + t * (c - a));
  }
  const std::vector<double>& gains = locus_->gains;
  const size_t i0 = static_cast<size_t>(best.sample);
  const double k0 = gains[i0];
  const double k1 = i0 + 1 < gains.size() ? gains[i0 + 1] : k0;
  best.k = k0 + best.t * (k1 - k0);
  return best;
}

LocusBranchPoint LocusInterpolation::NearestOnAnyBranch(const std::complex<double>& s, double scale_x,
                                                        double scale_y) const {
  LocusBranchPoint best;
  best.distance = std::numeric_limits<double>::infinity();
  for (int b = 0; b < numBranches(); ++b) {
    const LocusBranchPoint p = NearestOnBranch(b, s, scale_x, scale_y);
    if (p.distance < best.distance) best = p;
  }
  return best;
}

Eigen::VectorXcd MatchPolesToReference(const Eigen::VectorXcd& reference, const Eigen::VectorXcd& poles) {
  const Eigen::Index n = reference.size();
  if (poles.size() != n) return poles;
  std::vector<std::pair<double, std::pair<int, int>>> pairs;
  pairs.reserve(static_cast<size_t>(n * n));
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      double d = std::abs(reference(i) - poles(j));
      if (!std::isfinite(d)) d = std::numeric_limits<double>::max();
      pairs.push_back({d, {static_cast<int>(i), static_cast<int>(j)}});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<char> used_i(static_cast<size_t>(n), 0), used_j(static_cast<size_t>(n), 0);
  Eigen::VectorXcd out(n);
  Eigen::Index assigned = 0;
  for (const auto& pr : pairs) {
    const int i = pr.second.first, j = pr.second.second;
    if (used_i[static_cast<size_t>(i)] || used_j[static_cast<size_t>(j)]) continue;
    used_i[static_cast<size_t>(i)] = used_j[static_cast<size_t>(j)] = 1;
    out(i) = poles(j);
    if (++assigned == n) break;
  }
  return out;
}

}  // namespace flexdyn::widgets
