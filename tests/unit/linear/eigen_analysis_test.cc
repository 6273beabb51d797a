// Tests core/linear/balance.cc and core/linear/eigen_analysis.cc. References: closed-form
// eigenvalues (rigid body + damped oscillator), the defining relation A v = lambda v, and
// invariance of the spectrum under the balancing similarity.

#include "core/linear/eigen_analysis.h"

#include <gtest/gtest.h>

#include "core/linear/balance.h"
#include "unit/linear/linear_test_util.h"

namespace flexdyn::linear {
namespace {

using test::cd;

TEST(Balance, RigidBodyPolesAreExactlyZero) {
  // theta has an all-zero column, theta_dot an all-zero row: both are isolated by the permutation
  // step and come out as exact zeros (an unbalanced QR would give +-1e-8 for the Jordan pair).
  const StateSpace sc = test::MakeFlexibleSpacecraft(3.0, 2.0, 0.005, 0.7, -0.4);
  const Eigen::VectorXcd ev = CalcEigenvalues(sc.A);
  int exact = 0;
  for (Eigen::Index i = 0; i < ev.size(); ++i) exact += ev(i) == cd(0.0, 0.0) ? 1 : 0;
  EXPECT_EQ(exact, 2);
  // flexible pair: -zeta w +- j w sqrt(1 - zeta^2)
  const Eigen::VectorXcd expected = test::Roots(
      {0.0, 0.0, cd(-0.01, 2.0 * std::sqrt(1 - 0.005 * 0.005)), cd(-0.01, -2.0 * std::sqrt(1 - 0.005 * 0.005))});
  EXPECT_LT(test::RootSetDistance(ev, expected), 1e-14);
}

TEST(Balance, SimilarityPreservesSpectrumOfBadlyScaledMatrix) {
  // D A D^-1 with D spanning 1e-8..1e8 has the eigenvalues of A.
  const StateSpace sys = test::MakeRandomSystem(8, 1, 1, 3);
  Eigen::VectorXd d(8);
  for (int i = 0; i < 8; ++i) d(i) = std::pow(10.0, -8.0 + 16.0 * i / 7.0);
  const Eigen::MatrixXd scaled = d.asDiagonal() * sys.A * d.cwiseInverse().asDiagonal();
  const Balancing bal = CalcBalancing(scaled);
  // the balanced matrix is the balancing similarity of the input
  Eigen::MatrixXd back(8, 8);
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      back(bal.perm[i], bal.perm[j]) = bal.A_bal(i, j) * bal.scale(i) / bal.scale(j);
  EXPECT_LT((back - scaled).norm(), 1e-14 * scaled.norm());
  EXPECT_LT(bal.A_bal.norm(), 1e-3 * scaled.norm());
  EXPECT_LT(test::RootSetDistance(CalcEigenvalues(scaled), sys.A.eigenvalues()), 1e-10);
}

TEST(Modes, DerivedQuantitiesAndEigenvectors) {
  const StateSpace sc = test::MakeFlexibleSpacecraft(3.0, 2.0, 0.05, 0.7, -0.4);
  const std::vector<Mode> modes = CalcModes(sc);
  ASSERT_EQ(modes.size(), 4u);
  // rigid-body modes first (wn = 0: zeta and the time constant undefined, NaN)
  EXPECT_EQ(modes[0].wn_rad_s, 0.0);
  EXPECT_TRUE(std::isnan(modes[0].zeta));
  EXPECT_TRUE(std::isnan(modes[0].time_constant_s));
  const Mode& flex = modes[3];
  EXPECT_NEAR(flex.wn_rad_s, 2.0, 1e-14);
  EXPECT_NEAR(flex.zeta, 0.05, 1e-14);
  EXPECT_NEAR(flex.freq_Hz, 2.0 / (2 * M_PI), 1e-14);
  EXPECT_NEAR(flex.time_constant_s, 1.0 / (0.05 * 2.0), 1e-12);
  for (const Mode& m : modes) {
    const Eigen::VectorXcd r = sc.A.cast<cd>() * m.eigenvector - m.eigenvalue * m.eigenvector;
    EXPECT_LT(r.norm(), 1e-12);
    EXPECT_NEAR(m.eigenvector.norm(), 1.0, 1e-14);
  }
  // the flexible mode lives on eta, eta_dot only
  const std::vector<ModeComponent> shape = CalcModeShape(flex, sc.state_names, 1e-12);
  ASSERT_EQ(shape.size(), 2u);
  EXPECT_EQ(shape[0].state_name, "eta_dot");  // |eta_dot| = w |eta| > |eta|
  EXPECT_EQ(shape[1].state_name, "eta");
  EXPECT_NEAR(shape[0].magnitude / shape[1].magnitude, 2.0, 1e-12);
}

}  // namespace
}  // namespace flexdyn::linear

namespace flexdyn::linear {
namespace {

TEST(DescribeModeOwnerTest, NamesTheBodyOrHingeOfTheDominantState) {
  Mode mode;
  mode.eigenvector = Eigen::VectorXcd::Zero(4);
  const std::vector<std::string> names = {"hinge.spin.theta3", "body.boom.xi2", "body.boom.xi2_dot",
                                          "control.acs.pid.x[0]"};
  mode.eigenvector(2) = {0.3, 0.9};  // largest: the rate of boom mode 2
  mode.eigenvector(1) = 0.5;
  EXPECT_EQ(DescribeModeOwner(mode, names), "boom mode 2");
  mode.eigenvector.setZero();
  mode.eigenvector(0) = 1.0;
  EXPECT_EQ(DescribeModeOwner(mode, names), "hinge spin theta3");
  mode.eigenvector.setZero();
  mode.eigenvector(3) = -1.0;
  EXPECT_EQ(DescribeModeOwner(mode, names), "controller acs");
  EXPECT_EQ(DescribeModeOwner(mode, {"x1", "x2", "x3", "x4"}), "x4");
  EXPECT_EQ(DescribeModeOwner(mode, {"x1"}), "");  // no eigenvector of that size
}

TEST(Modes, TimeConstantOnlyForDecayingModesAndZetaUndefinedAtZero) {
  const Mode stable = MakeMode({-2.0, 0.0});
  EXPECT_EQ(stable.time_constant_s, 0.5);
  EXPECT_EQ(stable.zeta, 1.0);
  const Mode pair = MakeMode({-0.3, 4.0});
  EXPECT_NEAR(pair.time_constant_s, 1.0 / 0.3, 1e-15);
  EXPECT_NEAR(pair.zeta, 0.3 / std::abs(std::complex<double>(-0.3, 4.0)), 1e-15);
  const Mode unstable = MakeMode({0.5, 0.0});
  EXPECT_TRUE(std::isnan(unstable.time_constant_s));
  EXPECT_EQ(unstable.zeta, -1.0);
  const Mode undamped = MakeMode({0.0, 3.0});
  EXPECT_TRUE(std::isnan(undamped.time_constant_s));
  EXPECT_EQ(undamped.zeta, 0.0);
  const Mode zero = MakeMode({0.0, 0.0});
  EXPECT_TRUE(std::isnan(zero.zeta));
  EXPECT_TRUE(std::isnan(zero.time_constant_s));
}

}  // namespace
}  // namespace flexdyn::linear
