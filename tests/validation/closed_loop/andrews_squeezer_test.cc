// Andrews' squeezing mechanism (samples/andrews_squeezer.yaml): seven rigid bodies in the plane
// with three closed loops, a spring and a constant motor torque (Hairer & Wanner, Solving ODEs
// II, sec. VII.7; problem `andrews` of the Bari/CWI Test Set for IVP Solvers), run through the
// CLI. Independent reference: the test set's published solution at t = 0.03 s (PSIDE at
// rtol = atol = 1e-14, Cray C90), subroutine andsoln of andrews.f as copied into the R package
// deTestSet: github cran/deTestSet, src/Ex_andrews.f (commit 79a7eea6; constants and initial
// values in R/ex_andrews.R). Only the values are used here.
//
// The agreement is limited by the reference itself: a long-double RK4 of the benchmark's own
// index-1 equations (h = 1.25e-7 s, a diagnostic, not committed) lands within 1.9e-11 rad and
// 7.4e-9 rad/s of FlexDyn at rtol 1e-14 (max_step 5 us), and 1.4e-9 rad (Theta) and
// 5.4e-7 rad/s (Phi_dot, Omega_dot) from the published values. Measured against the published
// values at the sample's rtol 1e-13: angles 1.5e-9 rad (Theta = -15.76 rad: 1.0e-10 of its
// value; gamma 1.2e-11 rad), rates 5.7e-7 rad/s (Phi_dot, Omega_dot: 3e-8 of their value, 5e-10
// of the crank rate). Tolerances |x - x_ref| <= abs + rel |x_ref|: angles 1e-10 rad +
// 3e-10 |x_ref|, rates 2e-6 rad/s + 1e-9 |x_ref| (the rate errors follow the position errors
// times the crank rate, 1140 rad/s, not their own size). The errors scale with the large angles,
// so a purely relative bound would be too loose on them and too tight on gamma = 0.04 rad.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

struct ReferenceAngle {
  const char* benchmark_name;  // as in Hairer & Wanner
  const char* hinge;           // tree hinge of the sample whose theta3 is that angle
  double angle;                // rad, at t = 0.03 s (andsoln y(1..7))
  double rate;                 // rad/s (andsoln y(8..14))
};

// The benchmark's order beta, Theta, gamma, Phi, delta, Omega, epsilon. Theta, Phi and Omega are
// relative angles (to beta, delta and epsilon); the sample's hinges carry them as such.
constexpr std::array<ReferenceAngle, 7> kReference = {{
    {"beta", "beta", 0.1581077119629904e+2, 0.1139920302151208e+4},
    {"Theta", "theta", -0.1575637105984298e+2, -0.1424379294994111e+4},
    {"gamma", "gamma", 0.4082224013073101e-1, 0.1103291221937134e+2},
    {"Phi", "phi", -0.5347301163226948e+0, 0.1929337464421385e+2},
    {"delta", "delta", 0.5244099658805304e+0, 0.5735699284790808e+0},
    {"Omega", "omega", 0.5347301163226948e+0, -0.1929337464421385e+2},
    {"epsilon", "epsilon", 0.1048080741042263e+1, 0.3231791658026955e+0},
}};

constexpr double kAngleAbs = 1e-10, kAngleRel = 3e-10;  // rad, -
constexpr double kRateAbs = 2e-6, kRateRel = 1e-9;      // rad/s, -
constexpr double kMotorTorque = 0.033;                  // N m on beta (mom)

TEST(AndrewsSqueezer, MatchesPublishedReferenceAtT003) {
  const io::ResultsTable r = SimulateSample("samples/andrews_squeezer.yaml", "andrews_squeezer");
  ASSERT_EQ(r.num_rows(), 101);
  const int last = r.num_rows() - 1;
  ASSERT_NEAR(r.column("t")[last], 0.03, 1e-15);
  double worst_angle = 0.0, worst_rate = 0.0, worst_angle_rel = 0.0, worst_rate_rel = 0.0;
  for (const ReferenceAngle& ref : kReference) {
    const std::string column = std::string("hinge.") + ref.hinge + ".theta3";
    const double angle = r.column(column)[last];
    const double rate = r.column(column + "_dot")[last];
    const double angle_err = std::abs(angle - ref.angle), rate_err = std::abs(rate - ref.rate);
    std::printf("andrews: %-7s %+.16f rad (ref %+.16f, %.1e)  %+.12f rad/s (ref %+.12f, %.1e)\n",
                ref.benchmark_name, angle, ref.angle, angle_err, rate, ref.rate, rate_err);
    EXPECT_LE(angle_err, kAngleAbs + kAngleRel * std::abs(ref.angle)) << ref.benchmark_name;
    EXPECT_LE(rate_err, kRateAbs + kRateRel * std::abs(ref.rate)) << ref.benchmark_name << "_dot";
    worst_angle = std::max(worst_angle, angle_err);
    worst_rate = std::max(worst_rate, rate_err);
    worst_angle_rel = std::max(worst_angle_rel, angle_err / std::abs(ref.angle));
    worst_rate_rel = std::max(worst_rate_rel, rate_err / std::abs(ref.rate));
  }
  std::printf("andrews: worst angle error %.2e rad (%.1e relative), worst rate error %.2e rad/s "
              "(%.1e relative)\n", worst_angle, worst_angle_rel, worst_rate, worst_rate_rel);
}

// Invariants of the same run: the loops stay closed, and with no damping the energy (kinetic
// plus spring) grows by exactly the motor's work mom (beta - beta0).
TEST(AndrewsSqueezer, LoopsStayClosedAndEnergyGainEqualsMotorWork) {
  const io::ResultsTable r =
      SimulateSample("samples/andrews_squeezer.yaml", "andrews_squeezer_invariants");
  ASSERT_GT(r.num_rows(), 100);
  const auto& beta = r.column("hinge.beta.theta3");
  const auto& energy = r.column("energy");
  const double work = kMotorTorque * (beta.back() - beta.front());
  double worst_balance = 0.0;
  for (int i = 0; i < r.num_rows(); ++i)
    worst_balance = std::max(worst_balance, std::abs(energy[i] - energy[0] -
                                                     kMotorTorque * (beta[i] - beta[0])));
  const double worst_closure = MaxAbs(r.column("closure_error"));
  std::printf("andrews: motor work %.6f J, worst energy balance %.2e J (%.1e of the work), "
              "closure_error %.1e m\n", work, worst_balance, worst_balance / work, worst_closure);
  EXPECT_GT(work, 0.5);  // the crank turns 2.5 times against the spring
  EXPECT_LT(worst_balance, 1e-9 * work);
  EXPECT_LT(worst_closure, 1e-12);
}

// Structure: three planar closures of 3-D revolutes keep 6 of their 15 constraint rows, leaving
// the one degree of freedom of the mechanism.
TEST(AndrewsSqueezer, ValidateReportsNineRedundantClosureRows) {
  std::string output;
  EXPECT_EQ(RunCli("validate " + SourcePath("samples/andrews_squeezer.yaml"), &output), 0);
  EXPECT_NE(output.find("9 of 15 closed-loop constraints are redundant"), std::string::npos)
      << output;
}

}  // namespace
}  // namespace flexdyn::test
