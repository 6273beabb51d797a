#include "core/linear/locus_continuation.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <utility>

namespace flexdyn::linear {
namespace {

using cd = std::complex<double>;

// Relative distance below which a zero cancels a pole exactly (both come from eigenvalue
// problems on the same balanced data; a true lightly damped pair is many orders wider).
constexpr double kCancelRelative = 64.0 * std::numeric_limits<double>::epsilon();

// For the na points s = (sr, si): w *= (s - p)/(s - z) and lambda += (z - p)/((s - z)(s - p)),
// with dzp = z - p. Plain arrays with __restrict so that the loop vectorizes.
void AccumulatePair(double pr, double pi, double dr, double di, size_t na,
                    const double* __restrict sr, const double* __restrict si,
                    double* __restrict wr, double* __restrict wi, double* __restrict lr,
                    double* __restrict li) {
  for (size_t a = 0; a < na; ++a) {
    const double br = sr[a] - pr, bi = si[a] - pi;  // s - p
    const double ar = br - dr, ai = bi - di;        // s - z
    const double abr = ar * br - ai * bi, abi = ar * bi + ai * br;
    const double inv = 1.0 / (abr * abr + abi * abi);
    const double qr = abr * inv, qi = -abi * inv;                   // 1/((s - z)(s - p))
    const double iar = br * qr - bi * qi, iai = br * qi + bi * qr;  // 1/(s - z)
    const double rr = 1.0 + (dr * iar - di * iai), ri = dr * iai + di * iar;  // (s-p)/(s-z)
    const double w_re = wr[a], w_im = wi[a];
    wr[a] = w_re * rr - w_im * ri;
    wi[a] = w_re * ri + w_im * rr;
    lr[a] += dr * qr - di * qi;
    li[a] += dr * qi + di * qr;
  }
}

// w *= (s - p) and lambda -= 1/(s - p) for a pole without a zero.
void AccumulateLonePole(double pr, double pi, size_t na, const double* __restrict sr,
                        const double* __restrict si, double* __restrict wr, double* __restrict wi,
                        double* __restrict lr, double* __restrict li) {
  for (size_t a = 0; a < na; ++a) {
    const double br = sr[a] - pr, bi = si[a] - pi;
    const double inv = 1.0 / (br * br + bi * bi);
    const double w_re = wr[a], w_im = wi[a];
    wr[a] = w_re * br - w_im * bi;
    wi[a] = w_re * bi + w_im * br;
    lr[a] -= br * inv;
    li[a] += bi * inv;
  }
}

}  // namespace

LocusCorrector::LocusCorrector(const Eigen::VectorXcd& poles, const Eigen::VectorXcd& zeros,
                               double root_gain)
    : root_gain_(root_gain) {
  const Eigen::Index n = poles.size();
  const Eigen::Index m = zeros.size();
  usable_ = n > 0 && m <= n && root_gain != 0.0 && std::isfinite(root_gain) &&
            poles.allFinite() && zeros.allFinite();
  if (!usable_) return;
  radius_ = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) radius_ = std::max(radius_, std::abs(poles(i)));
  for (Eigen::Index i = 0; i < m; ++i) radius_ = std::max(radius_, std::abs(zeros(i)));
  if (radius_ == 0.0) radius_ = 1.0;

  // Greedy pairing over all (zero, pole) candidates by increasing distance, so a tight lightly
  // damped pair is never split by a looser one.
  std::vector<std::pair<double, std::pair<Eigen::Index, Eigen::Index>>> candidates;
  candidates.reserve(static_cast<size_t>(n * m));
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) candidates.push_back({std::norm(zeros(i) - poles(j)), {i, j}});
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<char> pole_used(static_cast<size_t>(n), 0);
  std::vector<char> zero_used(static_cast<size_t>(m), 0);
  std::vector<cd> cancelled;
  for (const auto& candidate : candidates) {
    const Eigen::Index bi = candidate.second.first;
    const Eigen::Index bj = candidate.second.second;
    if (zero_used[static_cast<size_t>(bi)] || pole_used[static_cast<size_t>(bj)]) continue;
    zero_used[static_cast<size_t>(bi)] = 1;
    pole_used[static_cast<size_t>(bj)] = 1;
    const cd p = poles(bj);
    const cd dzp = zeros(bi) - p;
    if (std::abs(dzp) <= kCancelRelative * std::max(std::abs(p), std::abs(zeros(bi)))) {
      cancelled.push_back(p);
      continue;
    }
    pair_p_re_.push_back(p.real());
    pair_p_im_.push_back(p.imag());
    pair_dzp_re_.push_back(dzp.real());
    pair_dzp_im_.push_back(dzp.imag());
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    if (pole_used[static_cast<size_t>(j)]) continue;
    lone_p_re_.push_back(poles(j).real());
    lone_p_im_.push_back(poles(j).imag());
  }
  cancelled_poles_.resize(static_cast<Eigen::Index>(cancelled.size()));
  for (size_t i = 0; i < cancelled.size(); ++i) cancelled_poles_(static_cast<Eigen::Index>(i)) = cancelled[i];
}

bool LocusCorrector::Correct(double k, Eigen::VectorXcd* s, Eigen::VectorXcd* ds_dk,
                             int max_iterations) const {
  if (!usable_ || k == 0.0 || !std::isfinite(k)) return false;
  const Eigen::Index n = s->size();
  ds_dk->setZero(n);
  // The root nearest each cancelled pole stays where it is.
  std::vector<char> fixed(static_cast<size_t>(n), 0);
  for (Eigen::Index c = 0; c < cancelled_poles_.size(); ++c) {
    Eigen::Index best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < n; ++i) {
      const double d = std::norm((*s)(i) - cancelled_poles_(c));
      if (!fixed[static_cast<size_t>(i)] && d < best_d) {
        best_d = d;
        best = i;
      }
    }
    if (best >= 0) fixed[static_cast<size_t>(best)] = 1;
  }
  // Conjugate symmetry (real loop): roots with Im = 0 exactly stay real, and of each conjugate
  // pair only the upper root is iterated and mirrored; without a clean pairing all are iterated.
  std::vector<Eigen::Index> lower, upper;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (fixed[static_cast<size_t>(i)]) continue;
    if ((*s)(i).imag() < 0.0) lower.push_back(i);
    if ((*s)(i).imag() > 0.0) upper.push_back(i);
  }
  std::vector<Eigen::Index> mirror_of(static_cast<size_t>(n), -1);  // lower root -> upper root
  bool symmetric = lower.size() == upper.size();
  if (symmetric) {
    std::vector<char> taken(upper.size(), 0);
    for (const Eigen::Index i : lower) {
      size_t best = upper.size();
      double best_d = std::numeric_limits<double>::infinity();
      for (size_t u = 0; u < upper.size(); ++u) {
        const double d = std::norm(std::conj((*s)(i)) - (*s)(upper[u]));
        if (!taken[u] && d < best_d) {
          best_d = d;
          best = u;
        }
      }
      if (best == upper.size()) {
        symmetric = false;
        break;
      }
      taken[best] = 1;
      mirror_of[static_cast<size_t>(i)] = upper[best];
    }
  }
  // Active roots in structure-of-arrays form, so the inner loops over roots vectorize.
  std::vector<Eigen::Index> index;
  std::vector<char> real_root;
  std::vector<double> sr, si;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (fixed[static_cast<size_t>(i)]) continue;
    if (symmetric && mirror_of[static_cast<size_t>(i)] >= 0) continue;
    index.push_back(i);
    real_root.push_back(symmetric && (*s)(i).imag() == 0.0);
    sr.push_back((*s)(i).real());
    si.push_back((*s)(i).imag());
  }
  // Current iterates of all roots (fixed ones excluded from the deflation below).
  Eigen::VectorXcd current = *s;
  std::vector<Eigen::Index> mirror_partner(static_cast<size_t>(n), -1);  // upper root -> lower root
  if (symmetric) {
    for (Eigen::Index i = 0; i < n; ++i) {
      if (mirror_of[static_cast<size_t>(i)] >= 0) mirror_partner[static_cast<size_t>(mirror_of[static_cast<size_t>(i)])] = i;
    }
  }
  const double inv_kkr = 1.0 / (k * root_gain_);
  const size_t num_pairs = pair_p_re_.size();
  const size_t num_lone = lone_p_re_.size();
  std::vector<double> wr, wi, lr, li;
  std::vector<int> we;
  for (int iteration = 0; iteration < max_iterations && !index.empty(); ++iteration) {
    const size_t na = index.size();
    wr.assign(na, 1.0);
    wi.assign(na, 0.0);
    lr.assign(na, 0.0);
    li.assign(na, 0.0);
    we.assign(na, 0);
    for (size_t j = 0; j < num_pairs; ++j) {
      AccumulatePair(pair_p_re_[j], pair_p_im_[j], pair_dzp_re_[j], pair_dzp_im_[j], na, sr.data(),
                     si.data(), wr.data(), wi.data(), lr.data(), li.data());
      if ((j & 15u) == 15u) {
        for (size_t a = 0; a < na; ++a) {
          const double mag = std::max(std::abs(wr[a]), std::abs(wi[a]));
          if (mag > 1e100 || (mag < 1e-100 && mag > 0.0)) {
            int e = 0;
            std::frexp(mag, &e);
            wr[a] = std::ldexp(wr[a], -e);
            wi[a] = std::ldexp(wi[a], -e);
            we[a] += e;
          }
        }
      }
    }
    for (size_t j = 0; j < num_lone; ++j) {
      AccumulateLonePole(lone_p_re_[j], lone_p_im_[j], na, sr.data(), si.data(), wr.data(),
                         wi.data(), lr.data(), li.data());
    }
    // Newton steps; converged roots leave the active set.
    size_t kept = 0;
    for (size_t a = 0; a < na; ++a) {
      const cd w(std::ldexp(wr[a] * inv_kkr, we[a]), std::ldexp(wi[a] * inv_kkr, we[a]));
      const cd lambda(lr[a], li[a]);
      cd delta = (w + 1.0) / lambda;
      const cd s_old(sr[a], si[a]);
      // Roots still moving after two steps are usually half of a close pair (near a break-away
      // point), where Newton converges only linearly: deflate the other roots (Aberth 1973,
      // Ehrlich 1967): delta <- N / (1 - N sum_j 1/(s - s_j)), cubic for simple roots.
      if (iteration >= 2) {
        cd sum = 0.0;
        for (Eigen::Index j = 0; j < n; ++j) {
          if (j == index[a] || fixed[static_cast<size_t>(j)]) continue;
          sum += 1.0 / (s_old - current(j));
        }
        delta = delta / (1.0 - delta * sum);
      }
      if (real_root[a]) delta.imag(0.0);
      const cd s_new = s_old - delta;
      if (!std::isfinite(s_new.real()) || !std::isfinite(s_new.imag())) return false;
      const double tolerance = 1e-12 * (std::abs(s_new) + 1e-6 * radius_);
      // A small step alone is not enough: next to an open-loop pole (w -> 0) or zero (w -> inf)
      // Newton also takes small steps; at a root w = -1.
      if (std::abs(delta) <= tolerance && std::abs(w + 1.0) <= 0.5) {
        cd tangent = -1.0 / (k * lambda);
        if (real_root[a]) tangent.imag(0.0);
        (*s)(index[a]) = s_new;
        (*ds_dk)(index[a]) = tangent;
        continue;
      }
      current(index[a]) = s_new;
      const Eigen::Index partner = mirror_partner[static_cast<size_t>(index[a])];
      if (partner >= 0) current(partner) = std::conj(s_new);
      index[kept] = index[a];
      real_root[kept] = real_root[a];
      sr[kept] = s_new.real();
      si[kept] = s_new.imag();
      ++kept;
    }
    index.resize(kept);
    real_root.resize(kept);
    sr.resize(kept);
    si.resize(kept);
  }
  if (!index.empty()) return false;
  if (symmetric) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Index u = mirror_of[static_cast<size_t>(i)];
      if (u < 0) continue;
      if ((*s)(u).imag() <= 0.0) return false;  // the pair reached the real axis: not a pair
      (*s)(i) = std::conj((*s)(u));
      (*ds_dk)(i) = std::conj((*ds_dk)(u));
    }
  }
  return true;
}

}  // namespace flexdyn::linear
