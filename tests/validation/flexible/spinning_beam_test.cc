// Geometric stiffening of a spinning cantilever, run through the CLI.
// References:
//  * Southwell relations for a rotating uniform cantilever at zero hub radius:
//    chordwise w^2 = w0^2 + (alpha - 1) Omega^2, flapwise w^2 = w0^2 + alpha Omega^2, with alpha
//    the Rayleigh quotient of the centrifugal tension T(x) = mu Omega^2 (L^2 - x^2)/2 over the
//    exact Euler-Bernoulli first mode (evaluated here by quadrature, independent of the FE code);
//    the 2-mode-per-plane Ritz model must lie between the exact alpha (~1.173, lower) and the
//    1-mode Rayleigh value, so the tolerance is 0.5%.
//  * Without stiffening (--conventional) only spin softening remains: chordwise
//    w^2 = w0^2 - Omega^2, flapwise w = w0 (Kane, Ryan & Banerjee 1987).
//  * Spin-up past the first bending frequency (Kane, Ryan & Banerjee 1987): bounded with
//    stiffening, divergent in the conventional formulation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

constexpr double kL = 10.0, kMu = 1.2, kEIz = 14000.0, kEIy = 56000.0, kOmega = 3.0;
constexpr double kBetaL = 1.8751040687;  // first root of cos x cosh x = -1

// Exact first clamped mode shape and its slope.
double Mode(double x, double* slope) {
  const double b = kBetaL / kL;
  const double s = (std::cosh(kBetaL) + std::cos(kBetaL)) / (std::sinh(kBetaL) + std::sin(kBetaL));
  *slope = b * (std::sinh(b * x) + std::sin(b * x) - s * (std::cosh(b * x) - std::cos(b * x)));
  return std::cosh(b * x) - std::cos(b * x) - s * (std::sinh(b * x) - std::sin(b * x));
}

double RayleighAlpha() {
  double num = 0.0, den = 0.0;
  const int n = 4000;
  for (int i = 0; i <= n; ++i) {  // Simpson's rule
    const double x = kL * i / n;
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    double slope;
    const double phi = Mode(x, &slope);
    num += w * 0.5 * kMu * (kL * kL - x * x) * slope * slope;
    den += w * kMu * phi * phi;
  }
  return num / den;
}

const double kW0Chord = kBetaL * kBetaL * std::sqrt(kEIz / (kMu * std::pow(kL, 4)));
const double kW0Flap = kBetaL * kBetaL * std::sqrt(kEIy / (kMu * std::pow(kL, 4)));

TEST(SpinningBeam, StiffenedFrequenciesFollowSouthwell) {
  const io::ResultsTable r = SimulateSample("samples/spinning_beam.yaml", "spinning_beam");
  ASSERT_GT(r.num_rows(), 1000);
  const double alpha = RayleighAlpha();
  const double chord = MeasuredFrequency(r.column("t"), r.column("body.beam.xi1"));
  const double flap = MeasuredFrequency(r.column("t"), r.column("body.beam.xi2"));
  const double chord_ref = std::sqrt(kW0Chord * kW0Chord + (alpha - 1) * kOmega * kOmega);
  const double flap_ref = std::sqrt(kW0Flap * kW0Flap + alpha * kOmega * kOmega);
  std::printf("spinning beam (stiffened): alpha(Rayleigh) = %.4f; chordwise %.5f vs %.5f rad/s, "
              "flapwise %.5f vs %.5f rad/s\n", alpha, chord, chord_ref, flap, flap_ref);
  EXPECT_NEAR(alpha, 1.1933, 5e-4);
  EXPECT_NEAR(chord / chord_ref, 1.0, 5e-3);
  EXPECT_NEAR(flap / flap_ref, 1.0, 5e-3);
  EXPECT_GT(chord, std::sqrt(kW0Chord * kW0Chord + 0.15 * kOmega * kOmega));  // clearly stiffened
}

TEST(SpinningBeam, ConventionalFormulationShowsOnlySpinSoftening) {
  const io::ResultsTable r =
      SimulateSample("samples/spinning_beam.yaml", "spinning_beam_conv", "--conventional");
  ASSERT_GT(r.num_rows(), 1000);
  const double chord = MeasuredFrequency(r.column("t"), r.column("body.beam.xi1"));
  const double flap = MeasuredFrequency(r.column("t"), r.column("body.beam.xi2"));
  const double chord_ref = std::sqrt(kW0Chord * kW0Chord - kOmega * kOmega);
  std::printf("spinning beam (conventional): chordwise %.5f vs %.5f, flapwise %.5f vs %.5f rad/s\n",
              chord, chord_ref, flap, kW0Flap);
  EXPECT_NEAR(chord / chord_ref, 1.0, 1e-3);
  EXPECT_NEAR(flap / kW0Flap, 1.0, 1e-3);
}

TEST(SpinUpBeam, BoundedWithStiffeningDivergentWithout) {
  const io::ResultsTable stiff = SimulateSample("samples/spin_up_beam.yaml", "spin_up");
  ASSERT_EQ(stiff.column("t").back(), 30.0);
  const std::vector<double>& xi1 = stiff.column("body.beam.xi1");
  const double peak = MaxAbs(xi1);
  double late = 0.0;  // residual vibration after the spin-up (t > 20 s)
  for (int i = 0; i < stiff.num_rows(); ++i)
    if (stiff.column("t")[i] > 20.0) late = std::max(late, std::abs(xi1[i]));
  // Conventional: the run diverges (it may stop with a numerical failure: exit status 1).
  std::string output;
  const std::string csv = ScratchPath("spin_up_conv.csv");
  RunCli("simulate " + SourcePath("samples/spin_up_beam.yaml") + " --conventional --out " + csv,
         &output);
  Diagnostics diags;
  const auto conv = io::ReadResultsCsv(csv, &diags);
  ASSERT_TRUE(conv) << diags.FormatAll();
  const double conv_peak = MaxAbs(conv->column("body.beam.xi1"));
  std::printf("spin-up beam: stiffened peak |xi1| = %.3f, after spin-up %.4f; conventional peak "
              "%.3f (reached t = %.2f s)\n", peak, late, conv_peak, conv->column("t").back());
  EXPECT_LT(peak, 1.5);
  EXPECT_LT(late, 0.02);
  EXPECT_GT(conv_peak, 10.0 * peak);
}

}  // namespace
}  // namespace flexdyn::test
