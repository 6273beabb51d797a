// Validates the continuation of linear::CalcRootLocus (Newton on 1 + k L(s) in pole/zero form,
// core/linear/locus_continuation.h) against brute force: at sampled gains the locus must be the
// eigenvalues of the dense A - k/(1 + kD) B C (Eigen::EigenSolver on the unreduced matrix, an
// algorithm independent of the Hessenberg path), matched one to one, every pole within 1e-8
// relative; consecutive samples of a branch must not jump to another branch. Loops: the issue-12
// 200-state loop (100 modes, zeta 0.001..0.02, seed 12) and a dense non-normal one.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <complex>
#include <limits>
#include <random>
#include <vector>

#include "core/linear/root_locus.h"
#include "core/linear/transfer_function.h"

namespace flexdyn::linear {
namespace {

using cd = std::complex<double>;

// Same construction as tests/bench/analysis_root_locus_bench.cc.
StateSpace LightlyDampedLoop(int num_modes, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> log_wn(std::log(0.1), std::log(100.0));
  std::uniform_real_distribution<double> zeta(0.001, 0.02);
  std::normal_distribution<double> gain(0.0, 1.0);
  const int n = 2 * num_modes;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n), B(n, 1), C(1, n), D = Eigen::MatrixXd::Zero(1, 1);
  for (int i = 0; i < num_modes; ++i) {
    const double wn = std::exp(log_wn(rng)), z = zeta(rng);
    A(2 * i, 2 * i + 1) = 1.0;
    A(2 * i + 1, 2 * i) = -wn * wn;
    A(2 * i + 1, 2 * i + 1) = -2.0 * z * wn;
    B(2 * i, 0) = 0.0;
    B(2 * i + 1, 0) = gain(rng);
    C(0, 2 * i) = gain(rng);
    C(0, 2 * i + 1) = 0.3 * gain(rng);
  }
  return MakeStateSpace(A, B, C, D);
}

// Modes plus a dense random coupling (as tests/bench/linear_bench.cc), and a feedthrough.
StateSpace DenseLoop(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> N(0.0, 1.0);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < n / 2; ++k) {
    const double w = 0.1 * std::pow(1000.0, static_cast<double>(k) / std::max(1, n / 2 - 1));
    A(2 * k, 2 * k + 1) = 1.0;
    A(2 * k + 1, 2 * k) = -w * w;
    A(2 * k + 1, 2 * k + 1) = -2 * 0.005 * w;
  }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) A(i, j) += 1e-3 * N(gen);
  Eigen::MatrixXd B(n, 1), C(1, n);
  for (int i = 0; i < n; ++i) {
    B(i, 0) = N(gen);
    C(0, i) = N(gen);
  }
  return MakeStateSpace(A, B, C, Eigen::MatrixXd::Constant(1, 1, 0.01));
}

// Largest |a_i - b_pi(i)| / |b_pi(i)| over a one-to-one greedy matching by increasing distance.
double WorstRelativeMatch(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  const Eigen::Index n = a.size();
  std::vector<std::pair<double, std::pair<Eigen::Index, Eigen::Index>>> pairs;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) pairs.push_back({std::abs(a(i) - b(j)), {i, j}});
  std::sort(pairs.begin(), pairs.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<char> ua(static_cast<size_t>(n), 0), ub(static_cast<size_t>(n), 0);
  double worst = 0.0;
  for (const auto& p : pairs) {
    const Eigen::Index i = p.second.first, j = p.second.second;
    if (ua[static_cast<size_t>(i)] || ub[static_cast<size_t>(j)]) continue;
    ua[static_cast<size_t>(i)] = ub[static_cast<size_t>(j)] = 1;
    worst = std::max(worst, p.first / std::abs(b(j)));
  }
  return worst;
}

void CheckAgainstBruteForce(const StateSpace& loop, const RootLocus& rl, int stride) {
  ASSERT_FALSE(rl.cancelled);
  const Eigen::Index n = rl.roots.cols();
  double worst = 0.0;
  for (Eigen::Index i = 1; i < rl.roots.rows(); i += stride) {
    const double k = rl.gains[static_cast<size_t>(i)];
    const Eigen::MatrixXd A_cl = loop.A - (k / (1.0 + k * loop.D(0, 0))) * loop.B * loop.C;
    const Eigen::EigenSolver<Eigen::MatrixXd> es(A_cl, /*computeEigenvectors=*/false);
    const double e = WorstRelativeMatch(rl.roots.row(i).transpose(), es.eigenvalues());
    // Where a pole is ill-conditioned (near-double next to a break-away point, or small against
    // |A| ~ 1e4) the reference itself is uncertain: there the bound widens to 4x the disagreement
    // of two independent eigensolvers (dense EigenSolver vs the Hessenberg QR of
    // CalcClosedLoopPoles).
    const double reference_spread = WorstRelativeMatch(CalcClosedLoopPoles(loop, k), es.eigenvalues());
    EXPECT_LT(e, std::max(1e-8, 4.0 * reference_spread)) << "sample " << i << " k = " << k;
    worst = std::max(worst, e);
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", worst);
  ::testing::Test::RecordProperty("worst_relative_error", text);
  // Continuity: no sample of a branch lands nearer another branch's previous root than its own
  // (a jump to a neighbour), except within a near-coincident pair (a break-away point).
  const double R = std::max(rl.open_loop_poles.cwiseAbs().maxCoeff(), 1.0);
  for (Eigen::Index i = 1; i < rl.roots.rows(); ++i) {
    for (Eigen::Index b = 0; b < n; ++b) {
      const cd cur = rl.roots(i, b);
      const double own = std::abs(cur - rl.roots(i - 1, b));
      for (Eigen::Index c = 0; c < n; ++c) {
        if (c == b) continue;
        const double other = std::abs(cur - rl.roots(i - 1, c));
        if (other < own) {
          EXPECT_LT(own, 1e-6 * R) << "sample " << i << " branch " << b << " jumped towards " << c;
        }
      }
    }
  }
}

TEST(RootLocusContinuation, LightlyDamped200StatesMatchesEigensolves) {
  const StateSpace loop = LightlyDampedLoop(100, 12);
  const RootLocus rl = CalcRootLocus(loop);
  ASSERT_GT(rl.gains.size(), 100u);
  CheckAgainstBruteForce(loop, rl, 23);
  // the continuation did the work: eigensolves only to start and around break-away points
  EXPECT_LT(rl.num_eigensolves, static_cast<int>(rl.gains.size()) / 10);
}

TEST(RootLocusContinuation, DenseNonNormalWithFeedthroughMatchesEigensolves) {
  const StateSpace loop = DenseLoop(120, 5);
  const RootLocus rl = CalcRootLocus(loop);
  ASSERT_GT(rl.gains.size(), 50u);
  CheckAgainstBruteForce(loop, rl, 11);
}

TEST(RootLocusContinuation, NegativeGainsMatchEigensolves) {
  const StateSpace loop = LightlyDampedLoop(30, 3);
  RootLocusOptions o;
  o.negative_gains = true;
  const RootLocus rl = CalcRootLocus(loop, o);
  ASSERT_GT(rl.gains.size(), 20u);
  EXPECT_LT(rl.gains.back(), 0.0);
  CheckAgainstBruteForce(loop, rl, 5);
}

TEST(RootLocusContinuation, CancelReturnsPartialLocusAndProgressIsMonotone) {
  const StateSpace loop = LightlyDampedLoop(30, 3);
  std::vector<double> fractions;
  RootLocusOptions o;
  o.progress = [&fractions](double f) { fractions.push_back(f); };
  const RootLocus full = CalcRootLocus(loop, o);
  EXPECT_FALSE(full.cancelled);
  ASSERT_FALSE(fractions.empty());
  for (size_t i = 1; i < fractions.size(); ++i) EXPECT_GE(fractions[i], fractions[i - 1]);
  EXPECT_DOUBLE_EQ(fractions.back(), 1.0);

  std::atomic<int> polls{0};
  o.progress = nullptr;
  o.cancel_requested = [&polls]() { return ++polls > 20; };
  const RootLocus part = CalcRootLocus(loop, o);
  EXPECT_TRUE(part.cancelled);
  EXPECT_TRUE(part.breakaway_points.empty());
  ASSERT_GE(part.gains.size(), 1u);
  EXPECT_LT(part.gains.size(), full.gains.size());
  EXPECT_EQ(part.roots.rows(), static_cast<Eigen::Index>(part.gains.size()));
  // the samples done are those of the full locus
  for (size_t i = 0; i < part.gains.size(); ++i) {
    EXPECT_EQ(part.gains[i], full.gains[i]);
    EXPECT_LT((part.roots.row(static_cast<Eigen::Index>(i)) - full.roots.row(static_cast<Eigen::Index>(i))).cwiseAbs().maxCoeff(), 1e-12 * 100.0);
  }
  // cancelled before the first step: only k = 0
  o.cancel_requested = []() { return true; };
  const RootLocus none = CalcRootLocus(loop, o);
  EXPECT_TRUE(none.cancelled);
  EXPECT_EQ(none.gains.size(), 1u);
}

}  // namespace
}  // namespace flexdyn::linear
