// Tests core/linear/transfer_function.cc. References: dense evaluation C (sI - A)^-1 B + D
// against the factored form, closed-form Bode gains, and hand-derived phase branches.

#include "core/linear/transfer_function.h"

#include <gtest/gtest.h>

#include "core/linear/polynomial_realization.h"
#include "unit/linear/linear_test_util.h"

namespace flexdyn::linear {
namespace {

using test::cd;

TEST(TransferFunction, FactorsReproduceTheStateSpaceResponse) {
  for (unsigned seed = 11; seed < 21; ++seed) {
    StateSpace sys = test::MakeRandomSystem(6, 1, 1, seed);
    sys.D(0, 0) = seed % 2 == 0 ? 0.0 : 0.7;
    const TransferFunction tf = CalcTransferFunction(sys);
    for (const cd s : {cd(0.3, 1.1), cd(-2.0, 0.5), cd(0.0, 7.0)}) {
      const cd ref = test::EvalDense(sys, s);
      EXPECT_LT(std::abs(EvalFactors(tf, s) - ref), 1e-9 * std::abs(ref)) << "seed " << seed;
    }
    EXPECT_EQ(tf.relative_degree, sys.D(0, 0) != 0.0 ? 0 : 1);
  }
}

TEST(TransferFunction, BodeGainAndTypeOfRigidSpacecraft) {
  // angle/torque, collocated: G = 1/(J s^2) + phi^2 / (s^2 + 2 zeta w s + w^2)
  // = ((1 + J phi^2) s^2 + 2 zeta w s + w^2) / (J s^2 (s^2 + 2 zeta w s + w^2)):
  // k_R = (1 + J phi^2)/J, two origin poles, k_B = lim s^2 G = 1/J.
  const double J = 4.0, w = 3.0, zeta = 0.01, phi = 0.5;
  const StateSpace sc = test::MakeFlexibleSpacecraft(J, w, zeta, phi, phi);
  const TransferFunction tf = CalcTransferFunction(SelectChannel(sc, 0, 0));
  EXPECT_EQ(tf.num_origin_poles, 2);
  EXPECT_EQ(tf.num_origin_zeros, 0);
  EXPECT_EQ(tf.relative_degree, 2);
  EXPECT_NEAR(tf.root_gain, (1 + J * phi * phi) / J, 1e-14);
  EXPECT_NEAR(tf.bode_gain, 1.0 / J, 1e-14);
  EXPECT_LT(test::RootSetDistance(tf.zeros, test::QuadraticRoots(1 + J * phi * phi, 2 * zeta * w, w * w)), 1e-13);
  // phase: starts at -180 (double integrator), is -180 again after the pole/zero pair
  EXPECT_NEAR(CalcFactorPhase(tf, 1e-6) * 180 / M_PI, -180.0, 1e-4);
  EXPECT_NEAR(CalcFactorPhase(tf, 1e3) * 180 / M_PI, -180.0, 5e-3);
  // between the collocated zero (lower) and the pole the phase is near 0 (lead of +180)
  const double wz = w / std::sqrt(1 + J * phi * phi);
  EXPECT_NEAR(CalcFactorPhase(tf, std::sqrt(wz * w)) * 180 / M_PI, 0.0, 10.0);
}

TEST(TransferFunction, PhaseBranchOfRightHalfPlaneZero) {
  // G = (1 - s)/(1 + s): |G| = 1, phase = -2 atan(w), continuous from 0 to -180 deg;
  // in factor form k_R = -1 (arg -pi), zero +1 (arg on (pi/2, 3pi/2)), pole -1.
  Eigen::MatrixXd A = Eigen::MatrixXd::Constant(1, 1, -1.0);
  const StateSpace sys = MakeStateSpace(A, Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Constant(1, 1, 2.0),
                                        Eigen::MatrixXd::Constant(1, 1, -1.0));
  const TransferFunction tf = CalcTransferFunction(sys);
  ASSERT_EQ(tf.zeros.size(), 1);
  EXPECT_NEAR(tf.zeros(0).real(), 1.0, 1e-15);
  for (double w : {1e-3, 0.5, 1.0, 3.0, 100.0}) {
    EXPECT_NEAR(CalcFactorPhase(tf, w), -2.0 * std::atan(w), 1e-12) << w;
  }
  EXPECT_NEAR(tf.bode_gain, 1.0, 1e-15);  // G(0) = 1
}

TEST(TransferFunction, UndampedPoleIsTheLimitOfLightDamping) {
  // 1/(s^2 + 1): phase 0 below w = 1, -180 above (as with zeta -> 0+).
  Eigen::MatrixXd A(2, 2);
  A << 0, 1, -1, 0;
  Eigen::MatrixXd B(2, 1);
  B << 0, 1;
  Eigen::MatrixXd C(1, 2);
  C << 1, 0;
  const TransferFunction tf = CalcTransferFunction(MakeStateSpace(A, B, C, Eigen::MatrixXd::Zero(1, 1)));
  EXPECT_NEAR(CalcFactorPhase(tf, 0.5), 0.0, 1e-12);
  EXPECT_NEAR(CalcFactorPhase(tf, 2.0), -M_PI, 1e-12);
}

TEST(TransferFunction, RejectsMimoSelection) {
  const StateSpace sys = test::MakeRandomSystem(3, 2, 1, 5);
  EXPECT_THROW(CalcTransferFunction(sys), std::invalid_argument);
}

TEST(TransferFunction, BodeFormFactorsOfAKnownTransferFunction) {
  // G = 10 (s + 2)(s - 4) / (s (s + 5)(s^2 + 2 s + 100)), by hand in the form of CR-144020 III-69:
  //   K = 10 (2)(-4) / (5 * 100) = -0.16,  one integrator,
  //   numerator (1 + 0.5 s)(1 - 0.25 s), denominator (1 + 0.2 s)(1 + 2 (0.1) s/10 + s^2/100).
  const StateSpace sys = RealizePolynomialTransferFunction({-80, -20, 10}, {0, 500, 110, 7, 1});
  const BodeForm form = CalcBodeForm(CalcTransferFunction(sys));
  EXPECT_NEAR(form.gain, -0.16, 1e-13);
  EXPECT_EQ(form.num_origin_poles, 1);
  EXPECT_EQ(form.num_origin_zeros, 0);
  ASSERT_EQ(form.numerator.size(), 2u);
  EXPECT_EQ(form.numerator[0].order, 1);
  EXPECT_NEAR(form.numerator[0].tau_s, 0.5, 1e-12);
  EXPECT_NEAR(form.numerator[0].corner_rad_s, 2.0, 1e-12);
  EXPECT_EQ(form.numerator[1].order, 1);
  EXPECT_NEAR(form.numerator[1].tau_s, -0.25, 1e-12);  // right-half-plane zero
  ASSERT_EQ(form.denominator.size(), 2u);
  EXPECT_EQ(form.denominator[0].order, 1);
  EXPECT_NEAR(form.denominator[0].tau_s, 0.2, 1e-12);
  EXPECT_EQ(form.denominator[1].order, 2);
  EXPECT_NEAR(form.denominator[1].wn_rad_s, 10.0, 1e-12);
  EXPECT_NEAR(form.denominator[1].zeta, 0.1, 1e-12);
  EXPECT_GT(form.denominator[1].root.imag(), 0.0);
  EXPECT_EQ(FormatBodeForm(form), "-0.16 (1 + 0.5 s)(1 - 0.25 s) / (s(1 + 0.2 s)(1 + 0.02 s + s^2/100))");
  // the product of the factors is G
  for (const cd s : {cd(0.3, 1.1), cd(0.0, 9.0)}) {
    cd g = form.gain / s;
    for (const BodeFactor& f : form.numerator) g *= 1.0 + f.tau_s * s;
    g /= 1.0 + form.denominator[0].tau_s * s;
    const BodeFactor& q = form.denominator[1];
    g /= 1.0 + 2.0 * q.zeta * s / q.wn_rad_s + s * s / (q.wn_rad_s * q.wn_rad_s);
    const cd ref = test::EvalDense(sys, s);
    EXPECT_LT(std::abs(g - ref), 1e-12 * std::abs(ref));
  }
}

}  // namespace
}  // namespace flexdyn::linear
