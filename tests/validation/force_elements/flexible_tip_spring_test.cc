// A point-to-point spring on a flexible body: the FE cantilever of samples/clamped_pinned_beam.yaml
// (L = 2 m, mu = 1 kg/m, EI = 16 N m^2 in x-z, ten clamped-free modes) with a linear spring k
// from its tip (fe_node 24) to an inertial point 1 m below it, along z, run through the CLI.
// References:
//  * Euler-Bernoulli cantilever with a translational tip spring, derived here from
//    w = A (cos bx - cosh bx) + B (sin bx - sinh bx) with w''(L) = 0, EI w'''(L) = k w(L):
//    (bL)^3 (1 + cos bL cosh bL) + K (sin bL cosh bL - cos bL sinh bL) = 0, K = k L^3 / EI
//    (K = 0: the cantilever's cos cosh = -1; K -> inf: clamped-pinned tan = tanh), w = (bL)^2
//    sqrt(EI / (mu L^4)). The engine's ten-mode model converges to it from above.
//  * The ten-mode Ritz model of the continuous beam: exact clamped-free w_j = b_j^2, all with tip
//    value sqrt(2) mass-normalized, plus k phi phi^T: first root of 1 + 2 k sum 1/(w_j^2 - w^2)
//    = 0. It differs from the engine only by the 24-element FE discretization.
//  * Nonlinear run from a tip deflection: energy (kinetic + elastic + the spring's potential,
//    docs/model-format.md "force_elements") conserved without damping.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

constexpr double kLength = 2.0, kEI = 16.0;  // m, N m^2; sqrt(EI/(mu L^4)) = 1 rad/s
constexpr double kSpring = 20.0;             // N/m: K = k L^3 / EI = 10

std::string ModelText(const std::string& initial_xi) {
  const std::string dir = SourcePath("samples/data/clamped_pinned_beam");
  std::ostringstream s;
  s << "flexdyn_model: 1\nname: tip_spring_beam\n"
    << "simulation: {t_end: 3, output_step: 0.002, rtol: 1e-10, atol: 1e-12, method: adams}\n"
    << "bodies:\n  - name: beam\n    flexible:\n      modes: 10\n"
    << "      finite_element:\n"
    << "        nodes: {file: " << dir << "/nodes.txt}\n"
    << "        mass_matrix: {file: " << dir << "/mass.txt}\n"
    << "        mode_shapes: {file: " << dir << "/modes.txt}\n"
    << "      stiffness: {matrix: {file: " << dir << "/stiffness.txt}}\n"
    << initial_xi
    << "hinges:\n  - {name: root, p: {body: inertial}, q: {body: beam, fe_node: 0}, type: fixed}\n"
    << "force_elements:\n  - name: tip_spring\n    type: spring\n"
    << "    from: {body: inertial, position: [2, 0, -1]}\n"
    << "    to: {body: beam, fe_node: 24}\n"
    << "    stiffness: " << kSpring << "\n    free_length: 1\n"
    << "sensors:\n  - {name: tip, body: beam, fe_node: 24}\n";
  return s.str();
}

// First root bL of the tip-spring frequency equation, divided by cosh for scale, by bisection
// between the cantilever's 1.8751 and the clamped-pinned 3.9266.
double TipSpringBeta(double K) {
  auto f = [K](double b) {
    return b * b * b * (1.0 / std::cosh(b) + std::cos(b)) + K * (std::sin(b) - std::cos(b) * std::tanh(b));
  };
  double lo = 1.8751, hi = 3.9266;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// k-th root of cos b cosh b = -1, Newton on cos b + 1/cosh b = 0.
double ClampedFreeBeta(int k) {
  double b = k == 1 ? 1.8751 : k == 2 ? 4.6941 : (2 * k - 1) * M_PI / 2;
  for (int it = 0; it < 50; ++it)
    b -= (std::cos(b) + 1.0 / std::cosh(b)) / (-std::sin(b) - std::tanh(b) / std::cosh(b));
  return b;
}

// First root of 1 + 2 k sum_{j<=N} 1/(w_j^2 - w^2) = 0 (w_j = b_j^2), between w_1 and w_2.
double RitzFrequency(int num_modes, double k) {
  std::vector<double> w2;
  for (int j = 1; j <= num_modes; ++j) w2.push_back(std::pow(ClampedFreeBeta(j), 4));
  auto g = [&](double s) {
    double sum = 0.0;
    for (double v : w2) sum += 1.0 / (v - s);
    return 1.0 + 2.0 * k * sum;
  };
  double lo = w2[0] * (1 + 1e-15), hi = w2[1] * (1 - 1e-15);
  for (int it = 0; it < 300; ++it) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) < 0.0 ? lo : hi) = mid;
  }
  return std::sqrt(0.5 * (lo + hi));
}

TEST(FlexibleTipSpring, FirstFrequencyMatchesEulerBernoulliWithTipSpring) {
  const std::string model = ScratchPath("tip_spring_beam.yaml");
  std::ofstream(model) << ModelText("");
  std::vector<double> wn;
  for (const EigRoot& root : RunEigOscillatory(model)) wn.push_back(root.wn);
  ASSERT_EQ(wn.size(), 10u);
  const double K = kSpring * std::pow(kLength, 3) / kEI;
  const double closed_form = std::pow(TipSpringBeta(K), 2);
  const double ritz = RitzFrequency(10, kSpring);
  const double cantilever = std::pow(ClampedFreeBeta(1), 2);
  std::printf("beam with tip spring K = %.0f: eig w1 = %.9f rad/s, Euler-Bernoulli %.9f (error "
              "%.2e), ten-mode Ritz %.9f (engine vs Ritz %.2e); cantilever alone %.6f\n",
              K, wn[0], closed_form, wn[0] / closed_form - 1.0, ritz, wn[0] / ritz - 1.0, cantilever);
  EXPECT_GT(wn[0], 1.5 * cantilever);  // the spring matters: w1 = 7.0 vs 3.5 rad/s
  EXPECT_NEAR(wn[0] / ritz, 1.0, 2e-6);  // measured 4.3e-7 (24 elements)
  EXPECT_NEAR(wn[0] / closed_form, 1.0, 1e-4);  // measured 4.5e-5 (ten modes)
  EXPECT_GE(wn[0], closed_form * (1.0 - 1e-9));  // a Ritz model is stiffer than the beam
}

TEST(FlexibleTipSpring, EnergyWithTheSpringsPotentialIsConserved) {
  const std::string model = ScratchPath("tip_spring_beam_run.yaml");
  std::ofstream(model) << ModelText("      initial: {xi: [0.02, 0, 0, 0, 0, 0, 0, 0, 0, 0]}\n");
  const io::ResultsTable r = SimulateFile(model, "tip_spring_beam_run");
  ASSERT_GT(r.num_rows(), 1000);
  const auto& tip_z = r.column("sensor.tip.pos_z");
  double tip_min = 0.0, tip_max = 0.0;
  for (double z : tip_z) {
    tip_min = std::min(tip_min, z);
    tip_max = std::max(tip_max, z);
  }
  const double drift = MaxRelativeDrift(r.column("energy"));
  std::printf("beam with tip spring, free vibration: tip z in [%.4f, %.4f] m, energy drift %.2e\n",
              tip_min, tip_max, drift);
  EXPECT_GT(tip_max - tip_min, 0.01);  // it does vibrate, through the spring's range
  EXPECT_LT(drift, 1e-8);
}

}  // namespace
}  // namespace flexdyn::test
