// Tests core/linear/root_locus.cc. References: closed-form roots of s^2 + 2 s + k = 0 for
// L = 1/(s (s + 2)) (breakaway s = -1 at k = 1, asymptotes at -1 +- 90 deg), the closed-loop
// characteristic polynomial of a third-order loop, and the definition k = -1/L(s).

#include "core/linear/root_locus.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "unit/linear/linear_test_util.h"

namespace flexdyn::linear {
namespace {

using test::cd;

StateSpace IntegratorLag() {
  // 1 / (s (s + 2))
  Eigen::MatrixXd A(2, 2);
  A << 0, 1, 0, -2;
  Eigen::MatrixXd B(2, 1);
  B << 0, 1;
  Eigen::MatrixXd C(1, 2);
  C << 1, 0;
  return MakeStateSpace(A, B, C, Eigen::MatrixXd::Zero(1, 1));
}

TEST(RootLocus, SecondOrderClosedForm) {
  const RootLocus rl = CalcRootLocus(IntegratorLag());
  EXPECT_EQ(rl.relative_degree, 2);
  EXPECT_NEAR(rl.centroid, -1.0, 1e-14);
  ASSERT_EQ(rl.asymptote_angles_deg.size(), 2u);
  EXPECT_NEAR(std::abs(rl.asymptote_angles_deg[0]), 90.0, 1e-12);
  EXPECT_NEAR(std::abs(rl.asymptote_angles_deg[1]), 90.0, 1e-12);
  ASSERT_EQ(rl.breakaway_points.size(), 1u);
  EXPECT_NEAR(rl.breakaway_points[0].s.real(), -1.0, 1e-10);
  EXPECT_NEAR(rl.breakaway_points[0].s.imag(), 0.0, 1e-10);
  EXPECT_NEAR(rl.breakaway_points[0].k, 1.0, 1e-10);
  ASSERT_GT(rl.gains.size(), 10u);
  EXPECT_EQ(rl.gains.front(), 0.0);
  for (size_t i = 0; i < rl.gains.size(); ++i) {
    const double k = rl.gains[i];
    const Eigen::VectorXcd expected = test::QuadraticRoots(1.0, 2.0, k);
    EXPECT_LT(test::RootSetDistance(rl.roots.row(static_cast<Eigen::Index>(i)).transpose(), expected), 1e-6)
        << "k = " << k;
    if (i > 0) {
      EXPECT_GT(k, rl.gains[i - 1]);
    }
  }
  // reaches far beyond the breakaway (automatic range 100 R^r / |k_R| = 400)
  EXPECT_NEAR(rl.gains.back(), 400.0, 1e-9);
}

TEST(RootLocus, BranchesAreContinuous) {
  // Third-order loop with a lightly damped pair: no branch may jump by more than the adaptive
  // limit relative to the distance to its neighbours (here checked loosely: 0.5 of the root radius).
  Eigen::MatrixXd A(3, 3);
  A << 0, 1, 0, -4, -0.04, 1, 0, 0, -1;
  Eigen::MatrixXd B(3, 1);
  B << 0, 0, 1;
  Eigen::MatrixXd C(1, 3);
  C << 1, 0, 0;
  const StateSpace sys = MakeStateSpace(A, B, C, Eigen::MatrixXd::Zero(1, 1));
  const RootLocus rl = CalcRootLocus(sys);
  for (Eigen::Index i = 1; i < rl.roots.rows(); ++i) {
    for (Eigen::Index b = 0; b < rl.roots.cols(); ++b) {
      const cd prev = rl.roots(i - 1, b);
      const cd cur = rl.roots(i, b);
      EXPECT_LT(std::abs(cur - prev), 0.5 * std::max(1.0, std::abs(prev))) << "step " << i << " branch " << b;
    }
  }
  // closed-loop poles = roots of s (s^2 + 0.04 s + 4)(s + 1) ... checked via the
  // characteristic polynomial det(sI - A + k B C) at each computed root
  for (Eigen::Index i = 0; i < rl.roots.rows(); i += 7) {
    const double k = rl.gains[static_cast<size_t>(i)];
    const Eigen::MatrixXd Acl = A - k * B * C;
    for (Eigen::Index b = 0; b < rl.roots.cols(); ++b) {
      const cd s = rl.roots(i, b);
      const cd det = (s * Eigen::MatrixXcd::Identity(3, 3) - Acl.cast<cd>()).determinant();
      EXPECT_LT(std::abs(det), 1e-8 * std::max(1.0, std::pow(std::abs(s), 3)));
    }
  }
}

TEST(RootLocus, NegativeGainsAndUserGains) {
  const StateSpace sys = IntegratorLag();
  RootLocusOptions o;
  o.negative_gains = true;
  o.gains = {-3.0, 0.0, -0.5};
  const RootLocus rl = CalcRootLocus(sys, o);
  ASSERT_EQ(rl.gains.size(), 3u);
  EXPECT_EQ(rl.gains[0], 0.0);
  EXPECT_EQ(rl.gains[1], -0.5);
  EXPECT_EQ(rl.gains[2], -3.0);
  EXPECT_LT(test::RootSetDistance(rl.roots.row(2).transpose(), test::QuadraticRoots(1, 2, -3.0)), 1e-12);
  // complementary locus asymptotes: 0 and 180 deg
  ASSERT_EQ(rl.asymptote_angles_deg.size(), 2u);
  EXPECT_NEAR(rl.asymptote_angles_deg[0], 0.0, 1e-12);
  EXPECT_NEAR(std::abs(rl.asymptote_angles_deg[1]), 180.0, 1e-12);
  EXPECT_TRUE(rl.breakaway_points.empty());  // s = -1 has k = +1, not on this locus
}

TEST(RootLocus, GainAtPoint) {
  const StateSpace sys = IntegratorLag();
  // s = -1 + 2j is on the locus with k = |s (s + 2)| = 5
  const LocusPoint p = CalcGainAtPoint(sys, cd(-1.0, 2.0));
  EXPECT_NEAR(p.k, 5.0, 1e-13);
  EXPECT_NEAR(p.angle_error_deg, 0.0, 1e-10);
  EXPECT_NEAR(p.zeta, 1.0 / std::sqrt(5.0), 1e-15);
  const LocusPoint off = CalcGainAtPoint(sys, cd(-0.5, 2.0));
  EXPECT_GT(off.angle_error_deg, 1.0);
}

TEST(RootLocus, GainAtTheOriginHasUndefinedDamping) {
  // zeta = -Re(s)/|s| has no value at s = 0 exactly: NaN (as MakeMode for an eigenvalue at 0),
  // not -1; a point just off the origin still gets its finite zeta.
  const StateSpace sys = IntegratorLag();
  const LocusPoint p = CalcGainAtPoint(sys, cd(0.0, 0.0));
  EXPECT_EQ(p.wn_rad_s, 0.0);
  EXPECT_TRUE(std::isnan(p.zeta)) << p.zeta;
  EXPECT_NEAR(CalcGainAtPoint(sys, cd(-1e-3, 0.0)).zeta, 1.0, 1e-15);
}

TEST(RootLocus, FeedthroughIsHandled) {
  // L = D + c (sI - A)^-1 b with D = 0.5: closed loop A - k/(1 + k D) b c.
  Eigen::MatrixXd A = Eigen::MatrixXd::Constant(1, 1, -1.0);
  const StateSpace sys = MakeStateSpace(A, Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Ones(1, 1),
                                        Eigen::MatrixXd::Constant(1, 1, 0.5));
  // 1 + k (0.5 + 1/(s+1)) = 0 -> s = -1 - k / (1 + 0.5 k)
  const Eigen::VectorXcd p = CalcClosedLoopPoles(sys, 4.0);
  EXPECT_NEAR(p(0).real(), -1.0 - 4.0 / 3.0, 1e-14);
}

}  // namespace
}  // namespace flexdyn::linear
