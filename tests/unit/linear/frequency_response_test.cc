// Tests core/linear/frequency_response.cc. References: dense complex LU solve of
// (jwI - A) x = B (independent of the Hessenberg column elimination), the closed-form peak of a
// lightly damped second-order resonance, and textbook phase values: the Bode-form phase
// arg(k_B) - 90 N + sum arg(1 - jw/z) - sum arg(1 - jw/p) written out by hand per system.

#include "core/linear/frequency_response.h"

#include <gtest/gtest.h>

#include "core/linear/margins.h"
#include "unit/linear/linear_test_util.h"

namespace flexdyn::linear {
namespace {

using test::cd;

constexpr double kDeg = 180.0 / M_PI;

// Single-input single-output system in controllable canonical form:
// (num[0] s^(n-1) + ... + num[n-1]) / (s^n + den[0] s^(n-1) + ... + den[n-1]) + d.
StateSpace Companion(const std::vector<double>& num, const std::vector<double>& den, double d = 0.0) {
  const int n = static_cast<int>(den.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i + 1 < n; ++i) A(i, i + 1) = 1.0;
  for (int j = 0; j < n; ++j) A(n - 1, j) = -den[static_cast<size_t>(n - 1 - j)];
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, 1);
  if (n > 0) B(n - 1, 0) = 1.0;
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(1, n);
  const int nn = static_cast<int>(num.size());
  for (int j = 0; j < nn; ++j) C(0, j) = num[static_cast<size_t>(nn - 1 - j)];
  return MakeStateSpace(A, B, C, Eigen::MatrixXd::Constant(1, 1, d));
}

// u -> first -> second.
StateSpace Series(const StateSpace& first, const StateSpace& second) {
  const int n1 = first.num_states(), n2 = second.num_states();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n1 + n2, n1 + n2);
  A.topLeftCorner(n1, n1) = first.A;
  A.bottomLeftCorner(n2, n1) = second.B * first.C;
  A.bottomRightCorner(n2, n2) = second.A;
  Eigen::MatrixXd B(n1 + n2, 1);
  B << first.B, second.B * first.D;
  Eigen::MatrixXd C(1, n1 + n2);
  C << second.D * first.C, second.C;
  return MakeStateSpace(A, B, C, second.D * first.D);
}

// The 40-state plant of tests/validation/peer/bode_phase_reference.m: 20 sections with pole pairs
// w_k = 0.3 (50/0.3)^(k/19), zeta 0.02; sections 0..3 have a right-half-plane zero pair at 1.3 w_k
// (zeta_z = -0.1), 4..7 a left-half-plane pair at 0.8 w_k (zeta_z = 0.05), the rest none. Every
// section has DC gain 1 (k_B = 1); `rigid` replaces section 8 by 1/s^2 (N = 2).
StateSpace Plant40(bool rigid) {
  StateSpace sys = MakeStateSpace(Eigen::MatrixXd::Zero(0, 0), Eigen::MatrixXd::Zero(0, 1),
                                  Eigen::MatrixXd::Zero(1, 0), Eigen::MatrixXd::Ones(1, 1));
  for (int k = 0; k < 20; ++k) {
    const double wp = 0.3 * std::pow(50.0 / 0.3, k / 19.0);
    const std::vector<double> den = {2 * 0.02 * wp, wp * wp};
    StateSpace sec;
    if (k < 8) {
      const double wz = (k < 4 ? 1.3 : 0.8) * wp;
      const double zz = k < 4 ? -0.1 : 0.05;
      const double g = wp * wp / (wz * wz);
      // g (s^2 + 2 zz wz s + wz^2)/(s^2 + a1 s + a0) = g + (g (2 zz wz - a1) s + g (wz^2 - a0))/(...)
      sec = Companion({g * (2 * zz * wz - den[0]), g * (wz * wz - den[1])}, den, g);
    } else if (k == 8 && rigid) {
      sec = Companion({1.0}, {0.0, 0.0});
    } else {
      sec = Companion({wp * wp}, den);
    }
    sys = Series(sys, sec);
  }
  return sys;
}

// Phase of the state-space response on the Bode branch, degrees.
double PhaseDeg(const StateSpace& sys, double w) { return CalcFrequencyResponse(sys, {w}).phase_deg[0]; }

TEST(HessenbergEvaluator, MatchesDenseSolveOnRandomMimoSystems) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const StateSpace sys = test::MakeRandomSystem(30, 2, 3, seed, /*stable=*/false);
    const HessenbergFrequencyEvaluator eval(sys);
    for (double w : {0.0, 0.01, 0.7, 3.3, 50.0}) {
      const Eigen::MatrixXcd G = eval.Eval(w);
      const Eigen::MatrixXcd M = cd(0.0, w) * Eigen::MatrixXcd::Identity(30, 30) - sys.A.cast<cd>();
      const Eigen::MatrixXcd ref = sys.C.cast<cd>() * M.partialPivLu().solve(sys.B.cast<cd>()) + sys.D.cast<cd>();
      EXPECT_LT((G - ref).norm(), 1e-10 * ref.norm()) << "seed " << seed << " w " << w;
    }
  }
}

TEST(HessenbergEvaluator, GeneralComplexPoint) {
  const StateSpace sys = test::MakeRandomSystem(12, 1, 1, 9);
  const HessenbergFrequencyEvaluator eval(sys);
  const cd s(-0.4, 2.2);
  EXPECT_LT(std::abs(eval.EvalAt(s)(0, 0) - test::EvalDense(sys, s)), 1e-11 * std::abs(test::EvalDense(sys, s)));
}

TEST(FrequencyResponse, DoubleIntegratorPhaseAndMagnitude) {
  // 1/(J s^2): -40 dB/decade through -20 log10 J at 1 rad/s, phase exactly -180.
  const StateSpace sc = test::MakeFlexibleSpacecraft(10.0, 5.0, 0.02, 0.0, 0.0);
  const FrequencyResponse fr = CalcFrequencyResponse(SelectChannel(sc, 0, 0), {0.01, 1.0, 100.0});
  EXPECT_NEAR(fr.mag_dB[1], -20.0, 1e-12);
  EXPECT_NEAR(fr.mag_dB[0], -20.0 + 80.0, 1e-10);
  for (double p : fr.phase_deg) EXPECT_NEAR(p, -180.0, 1e-12);
}

TEST(FrequencyResponse, PhaseBranchIsIndependentOfSampling) {
  // G = 1/((s+1)^6): phase -6 atan(w) reaches -540 deg; with only three samples (no unwrapping
  // possible) the branch must still be right.
  const int n = 6;
  Eigen::MatrixXd A = -Eigen::MatrixXd::Identity(n, n);
  for (int i = 0; i + 1 < n; ++i) A(i + 1, i) = 1.0;
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, 1);
  B(0, 0) = 1.0;
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(1, n);
  C(0, n - 1) = 1.0;
  const StateSpace sys = MakeStateSpace(A, B, C, Eigen::MatrixXd::Zero(1, 1));
  const FrequencyResponse fr = CalcFrequencyResponse(sys, {100.0, 0.1, 10.0});
  const double w[] = {100.0, 0.1, 10.0};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(fr.phase_deg[i], -6.0 * std::atan(w[i]) * 180 / M_PI, 1e-6) << w[i];
    EXPECT_NEAR(fr.mag_dB[i], -60.0 * std::log10(1 + w[i] * w[i]), 1e-9);
  }
}

TEST(BodePhase, RightHalfPlaneZerosStartAtTheSignOfTheDcGain) {
  // G = (s - 1)(s - 2)/(s + 1)^3 = 2 (1 - s)(1 - s/2)/(1 + s)^3: k_B = G(0) = +2, N = 0, so
  // phase(w) = -atan(w) - atan(w/2) - 3 atan(w), from 0 at w = 0 down to -90 - 90 - 270 = -450 deg
  // (G ~ 1/s: -90 mod 360). At w = 1e-3: -(4 atan(1e-3) + atan(5e-4)) = -0.2578309 deg, at w =
  // 0.01: -2.578231 deg. (The factor branch that the margins use puts each right-half-plane zero
  // on (90, 270) deg, i.e. 360 deg higher: +359.74 at w = 1e-3.)
  const StateSpace sys = Companion({1.0, -3.0, 2.0}, {3.0, 3.0, 1.0});
  const TransferFunction tf = CalcTransferFunction(sys);
  ASSERT_NEAR(tf.bode_gain, 2.0, 1e-14);
  auto exact = [](double w) { return -(4 * std::atan(w) + std::atan(w / 2)) * kDeg; };
  EXPECT_NEAR(exact(1e-3), -0.2578309290, 1e-9);
  EXPECT_NEAR(exact(1e-2), -2.5782313010, 1e-9);
  const std::vector<double> w = {1e-3, 1e-2, 0.5, 1.0, 1.5, 2.0, 10.0, 1e3, 1e6};
  const FrequencyResponse fr = CalcFrequencyResponse(sys, w);
  for (size_t i = 0; i < w.size(); ++i) {
    EXPECT_NEAR(fr.phase_deg[i], exact(w[i]), 1e-9) << w[i];
    EXPECT_NEAR(CalcBodePhase(tf, w[i]) * kDeg, exact(w[i]), 1e-9) << w[i];
    EXPECT_NEAR((CalcFactorPhase(tf, w[i]) - CalcBodePhase(tf, w[i])) * kDeg, 360.0, 1e-9) << w[i];
  }
  EXPECT_EQ(CalcBodePhase(tf, 0.0), 0.0);
  EXPECT_NEAR(CalcBodePhase(tf, 1e12) * kDeg, -450.0, 1e-6);
}

TEST(BodePhase, IntegratorsAndDifferentiatorsGiveMinus90PerNetOriginPole) {
  const std::vector<double> w = {1e-4, 0.1, 1.0, 7.0, 1e4};
  // 1/s: -90; 1/s^3: -270 (N = 3, not +90)
  for (double x : w) EXPECT_NEAR(PhaseDeg(Companion({1.0}, {0.0}), x), -90.0, 1e-12) << x;
  for (double x : w) EXPECT_NEAR(PhaseDeg(Companion({1.0}, {0.0, 0.0, 0.0}), x), -270.0, 1e-12) << x;
  // (s + 1)/s^2: -180 + atan(w), from -180 up to -90
  for (double x : w) EXPECT_NEAR(PhaseDeg(Companion({1.0, 1.0}, {0.0, 0.0}), x), -180.0 + std::atan(x) * kDeg, 1e-9) << x;
  // (s - 1)/s^2 = -(1 - s)/s^2: k_B = -1 (180) and N = 2 (-180): starts at 0 (G ~ +1/w^2), then -atan(w)
  for (double x : w) EXPECT_NEAR(PhaseDeg(Companion({1.0, -1.0}, {0.0, 0.0}), x), -std::atan(x) * kDeg, 1e-9) << x;
  // s/(s + 1) = 1 - 1/(s + 1): a differentiator, N = -1: +90 - atan(w)
  for (double x : w) EXPECT_NEAR(PhaseDeg(Companion({-1.0}, {1.0}, 1.0), x), 90.0 - std::atan(x) * kDeg, 1e-9) << x;
  // the double integrator of a rigid spacecraft with a collocated mode is exactly -180 at w -> 0
  const TransferFunction sc = CalcTransferFunction(SelectChannel(test::MakeFlexibleSpacecraft(4.0, 3.0, 0.01, 0.5, 0.5), 0, 0));
  EXPECT_EQ(CalcBodePhase(sc, 0.0) * kDeg, -180.0);
  EXPECT_NEAR(CalcBodePhase(sc, 1e3) * kDeg, -180.0, 5e-3);
}

TEST(BodePhase, NegativeDcGainStartsAtPlus180AndPureGains) {
  // -1/(s + 1): k_B = -1, arg in (-180, 180] is +180; 180 - atan(w) down to +90
  const StateSpace neg = Companion({-1.0}, {1.0});
  for (double x : {1e-4, 0.3, 1.0, 1e4}) EXPECT_NEAR(PhaseDeg(neg, x), 180.0 - std::atan(x) * kDeg, 1e-9) << x;
  EXPECT_EQ(CalcBodePhase(CalcTransferFunction(neg), 0.0) * kDeg, 180.0);
  // pure gains: -2 -> 180, 3 -> 0, and a zero gain 0
  auto gain = [](double d) {
    return MakeStateSpace(Eigen::MatrixXd::Zero(0, 0), Eigen::MatrixXd::Zero(0, 1), Eigen::MatrixXd::Zero(1, 0),
                          Eigen::MatrixXd::Constant(1, 1, d));
  };
  EXPECT_EQ(PhaseDeg(gain(-2.0), 1.0), 180.0);
  EXPECT_EQ(PhaseDeg(gain(3.0), 1.0), 0.0);
  EXPECT_EQ(PhaseDeg(gain(0.0), 1.0), 0.0);
  // a pure gain with a state that does not reach the output: D = -2, pole at -1 cancelled by its zero
  EXPECT_NEAR(PhaseDeg(Companion({0.0}, {1.0}, -2.0), 5.0), 180.0, 1e-12);
}

TEST(BodePhase, UndampedRootsAreTheLimitOfLightDamping) {
  // Factor arguments on the imaginary axis: arg(1 - jw/(j b)) = arg(1 - w/b) taken as Re -> 0-.
  EXPECT_EQ(BodeFactorArgument(cd(0.0, 2.0), 1.0), 0.0);
  EXPECT_EQ(BodeFactorArgument(cd(0.0, 2.0), 2.0), M_PI / 2);
  EXPECT_EQ(BodeFactorArgument(cd(0.0, 2.0), 3.0), M_PI);
  EXPECT_EQ(BodeFactorArgument(cd(0.0, -2.0), 3.0), 0.0);
  EXPECT_EQ(BodeFactorArgument(cd(1e-12, 2.0), 3.0, 1e-9), M_PI);   // within the axis tolerance
  EXPECT_NEAR(BodeFactorArgument(cd(1e-6, 2.0), 3.0, 1e-9), -M_PI, 1e-5);  // right half plane
  // off the axis: arg(1 - jw/r) continuous from 0, [0, 180) on the left, (-180, 0] on the right
  EXPECT_NEAR(BodeFactorArgument(cd(-1.0, 0.0), 1.0), M_PI / 4, 1e-15);
  EXPECT_NEAR(BodeFactorArgument(cd(1.0, 0.0), 1.0), -M_PI / 4, 1e-15);
  // 1/((s^2 + 1.5^2)(s + 1)): -atan(w) below 1.5, -180 - atan(w) above; the same with
  // zeta = 1e-9 agrees away from 1.5.
  const double wn = 1.5;
  const StateSpace undamped = Companion({1.0}, {1.0, wn * wn, wn * wn});
  const StateSpace light = Companion({1.0}, {1.0 + 2e-9 * wn, wn * wn + 2e-9 * wn, wn * wn});
  const TransferFunction tf = CalcTransferFunction(undamped);
  for (double x : {0.1, 1.0, 1.4, 1.6, 3.0, 100.0}) {
    const double ref = -std::atan(x) * kDeg - (x > wn ? 180.0 : 0.0);
    EXPECT_NEAR(PhaseDeg(undamped, x), ref, 1e-9) << x;
    EXPECT_NEAR(PhaseDeg(light, x), ref, 1e-5) << x;
  }
  // an undamped zero pair raises the phase: (s^2 + 4)/(s + 1)^2 = -2 atan(w) + 180 above w = 2
  const StateSpace notch = Companion({-2.0, 3.0}, {2.0, 1.0}, 1.0);
  for (double x : {0.5, 1.9, 2.1, 50.0}) {
    EXPECT_NEAR(PhaseDeg(notch, x), -2 * std::atan(x) * kDeg + (x > 2.0 ? 180.0 : 0.0), 1e-9) << x;
  }
}

TEST(BodePhase, SameValueAsTheFactorBranchModulo360AndOnTheStateSpaceResponse) {
  // On random (also unstable) systems the Bode phase differs from the factor branch by one
  // constant multiple of 360 deg (both are arguments of one G, continuous in w), and the reported
  // phase is arg G(jw) of the state-space solve on that branch.
  for (unsigned seed = 31; seed < 41; ++seed) {
    const StateSpace sys = test::MakeRandomSystem(8, 1, 1, seed, /*stable=*/seed % 2 == 0);
    const TransferFunction tf = CalcTransferFunction(sys);
    const std::vector<double> w = {1e-3, 0.05, 0.4, 1.0, 2.5, 9.0, 80.0, 1e4};
    const FrequencyResponse fr = CalcFrequencyResponse(sys, w);
    const double k0 = (CalcFactorPhase(tf, w[0]) - CalcBodePhase(tf, w[0])) / (2 * M_PI);
    EXPECT_NEAR(k0, std::round(k0), 1e-9) << "seed " << seed;
    for (size_t i = 0; i < w.size(); ++i) {
      const double bode = CalcBodePhase(tf, w[i]);
      EXPECT_NEAR((CalcFactorPhase(tf, w[i]) - bode) / (2 * M_PI), std::round(k0), 1e-9) << "seed " << seed;
      EXPECT_NEAR(fr.phase_deg[i], bode * kDeg, 1e-6) << "seed " << seed << " w " << w[i];
      const double d = std::remainder(fr.phase_deg[i] / kDeg - std::arg(test::EvalDense(sys, cd(0, w[i]))), 2 * M_PI);
      EXPECT_LT(std::abs(d), 1e-9) << "seed " << seed << " w " << w[i];
    }
    // low-frequency value in (-180, 180] - 90 N
    const int n_int = tf.num_origin_poles - tf.num_origin_zeros;
    const double p0 = CalcBodePhase(tf, 0.0) * kDeg + 90.0 * n_int;
    EXPECT_TRUE(p0 == 0.0 || p0 == 180.0) << "seed " << seed << " " << p0;
  }
}

TEST(BodePhase, FortyStatesWithFourRightHalfPlaneZeroPairs) {
  // k_B = 1, N = 0: the phase starts in (-180, 180] (at 0), not at 8 x 180 = 1440 deg; above all
  // roots it tends to -180 per pole pair (20) - 180 per RHP zero pair (4) + 180 per LHP zero pair
  // (4): -3600 deg. With a rigid-body section (N = 2, 19 pole pairs) it starts at -180 and ends
  // at -180 - 3420 = -3600 as well. (At 1e3 rad/s |G| is 1e-47: the state-space value is round-off
  // there, so the limit is checked on the factors.)
  for (const bool rigid : {false, true}) {
    const StateSpace sys = Plant40(rigid);
    ASSERT_EQ(sys.num_states(), 40);
    const TransferFunction tf = CalcTransferFunction(sys);
    int rhp = 0;
    for (Eigen::Index i = 0; i < tf.zeros.size(); ++i) rhp += tf.zeros(i).real() > 0.0 ? 1 : 0;
    EXPECT_EQ(rhp, 8);
    EXPECT_EQ(tf.num_origin_poles, rigid ? 2 : 0);
    EXPECT_NEAR(tf.bode_gain, 1.0, 1e-9);
    const double n90 = rigid ? 180.0 : 0.0;
    EXPECT_EQ(CalcBodePhase(tf, 0.0) * kDeg, -n90);
    const FrequencyResponse fr = CalcFrequencyResponse(sys, {1e-4, 1e-3, 10.0});
    EXPECT_GT(fr.phase_deg[0] + n90, -180.0);
    EXPECT_LE(fr.phase_deg[0] + n90, 180.0);
    EXPECT_NEAR(fr.phase_deg[0], -n90, 0.01);
    EXPECT_NEAR(fr.phase_deg[1], -n90, 0.1);
    EXPECT_NEAR(CalcFactorPhase(tf, 1e-4) * kDeg, 1440.0 - n90, 0.01);  // the old branch
    EXPECT_NEAR(fr.phase_deg[2], CalcBodePhase(tf, 10.0) * kDeg, 1e-6);
    EXPECT_NEAR(CalcBodePhase(tf, 1e9) * kDeg, -3600.0, 1e-3);
  }
}

TEST(BodePhase, MarginsReadTheSameCrossingsOnEitherBranch) {
  // The margins keep the factor branch (their JSON is unchanged); their crossings do not depend on
  // it: every phase crossover is where the Bode phase crosses -180 mod 360, and every phase margin
  // is the Bode phase + 180 reduced to (-180, 180]. L = 0.3 (s - 1)(s - 2)/(s + 1)^3 and the PD loop
  // on the 40-state plant with right-half-plane zeros.
  for (int which = 0; which < 2; ++which) {
    StateSpace loop = which == 0 ? Companion({0.3, -0.9, 0.6}, {3.0, 3.0, 1.0}) : Plant40(true);
    if (which == 1) loop.C *= 0.05;
    const TransferFunction tf = CalcTransferFunction(loop);
    const Margins m = CalcMargins(loop);
    ASSERT_FALSE(m.phase_crossovers.empty()) << which;
    for (const PhaseCrossover& pc : m.phase_crossovers) {
      if (pc.asymptotic || !std::isfinite(pc.w_rad_s) || pc.w_rad_s == 0.0) continue;
      const double bode = PhaseDeg(loop, pc.w_rad_s);
      EXPECT_LT(std::abs(std::remainder(bode + 180.0, 360.0)), 1e-6) << which << " w " << pc.w_rad_s;
      EXPECT_LT(std::abs(std::remainder(bode - pc.phase_deg, 360.0)), 1e-6) << which;
    }
    for (const GainCrossover& gc : m.gain_crossovers) {
      const double bode = PhaseDeg(loop, gc.w_rad_s);
      EXPECT_LT(std::abs(std::remainder(bode + 180.0 - gc.phase_margin_deg, 360.0)), 1e-9) << which;
      EXPECT_NEAR(CalcFactorPhase(tf, gc.w_rad_s) * kDeg, gc.phase_deg, 1e-6) << which;
    }
  }
}

TEST(FrequencyResponse, AutomaticGridFindsLightlyDampedPeaksWithin0p1dB) {
  // Collocated spacecraft with three flexible modes, zeta = 1e-4: the resonance peaks (near the
  // closed-form w sqrt(1 - 2 zeta^2) of each isolated mode) are found within 0.1 dB; the reference
  // peak value is a dense golden-section maximization of the dense-solve magnitude.
  const double zeta = 1e-4;
  const double J = 1.0;
  const std::vector<double> wf = {2.0, 7.3, 31.0};
  const std::vector<double> phi = {0.3, 0.2, 0.1};
  const int n = 2 + 2 * static_cast<int>(wf.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, 1);
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(1, n);
  A(0, 1) = 1.0;
  B(1, 0) = 1.0 / J;
  C(0, 1) = 1.0;  // rate sensor: no integrator roll-off hides the peaks
  for (size_t k = 0; k < wf.size(); ++k) {
    const int i = 2 + 2 * static_cast<int>(k);
    A(i, i + 1) = 1.0;
    A(i + 1, i) = -wf[k] * wf[k];
    A(i + 1, i + 1) = -2 * zeta * wf[k];
    B(i + 1, 0) = phi[k];
    C(0, i + 1) = phi[k];
  }
  const StateSpace sys = MakeStateSpace(A, B, C, Eigen::MatrixXd::Zero(1, 1));
  const FrequencyResponse fr = CalcFrequencyResponseAuto(sys);
  for (double w : wf) {
    // reference peak: golden section on the dense response in [0.99 w, 1.01 w]
    double a = 0.99 * w, b = 1.01 * w;
    auto mag = [&](double x) { return 20 * std::log10(std::abs(test::EvalDense(sys, cd(0, x)))); };
    for (int it = 0; it < 200; ++it) {
      const double x1 = b - 0.618 * (b - a), x2 = a + 0.618 * (b - a);
      if (mag(x1) > mag(x2)) b = x2; else a = x1;
    }
    const double peak = mag(0.5 * (a + b));
    double best = -1e300;
    for (size_t i = 0; i < fr.w_rad_s.size(); ++i) {
      if (std::abs(fr.w_rad_s[i] - w) < 0.01 * w) best = std::max(best, fr.mag_dB[i]);
    }
    EXPECT_GT(best, peak - 0.1) << "mode at " << w;
    EXPECT_LT(best, peak + 1e-6) << "mode at " << w;
  }
  // increasing, positive grid
  for (size_t i = 1; i < fr.w_rad_s.size(); ++i) EXPECT_GT(fr.w_rad_s[i], fr.w_rad_s[i - 1]);
}

TEST(FrequencyResponse, RejectsNegativeFrequency) {
  const StateSpace sys = test::MakeRandomSystem(3, 1, 1, 2);
  EXPECT_THROW(CalcFrequencyResponse(sys, {-1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace flexdyn::linear
