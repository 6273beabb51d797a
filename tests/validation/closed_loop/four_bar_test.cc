// Redundant rigid closed loop (samples/four_bar.yaml), run through the CLI. Independent
// reference: hand-written planar four-bar kinematics (loop-closure solution and velocity
// ratios) giving the one-degree-of-freedom kinetic energy T(phi, phi_dot); with no forces
// T is constant, so the simulated crank rate must follow phi_dot = sqrt(2 E / I_eff(phi)).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

constexpr double a = 1.0, b = 3.0, c = 2.0, d = 3.0;   // crank, coupler, rocker, ground (m)
constexpr double m_b = 3.0;                            // coupler mass (kg)
constexpr double I_crank = 1.0 / 3.0;                  // about its pivot (kg m^2)
constexpr double I_coupler_cm = 3.0 * 9.0 / 12.0;      // slender rod about its centre
constexpr double I_rocker = 2.0 * 4.0 / 3.0;           // about its pivot

// Effective inertia I_eff(phi) = 2 T / phi_dot^2 from planar velocity analysis, given the
// coupler (gamma) and rocker (psi) absolute angles of the current configuration.
double EffectiveInertia(double phi, double gamma, double psi) {
  // d/dt of C + b e(gamma) = D + c e(psi): rates of gamma and psi per unit phi_dot.
  Eigen::Matrix2d M;
  M << -b * std::sin(gamma), c * std::sin(psi), b * std::cos(gamma), -c * std::cos(psi);
  const Eigen::Vector2d rhs(a * std::sin(phi), -a * std::cos(phi));
  const Eigen::Vector2d rates = M.partialPivLu().solve(rhs);  // [gamma_dot, psi_dot] / phi_dot
  const Eigen::Vector2d v_C(-a * std::sin(phi), a * std::cos(phi));
  const Eigen::Vector2d v_cm = v_C + 0.5 * b * rates(0) * Eigen::Vector2d(-std::sin(gamma), std::cos(gamma));
  return I_crank + m_b * v_cm.squaredNorm() + I_coupler_cm * rates(0) * rates(0) +
         I_rocker * rates(1) * rates(1);
}

TEST(FourBar, RedundantLoopRunsAndFollowsPlanarEnergyRelation) {
  std::string output;
  const io::ResultsTable r = SimulateSample("samples/four_bar.yaml", "four_bar");
  ASSERT_GT(r.num_rows(), 900);
  const auto& phi = r.column("hinge.crank_pivot.theta3");
  const auto& rel2 = r.column("hinge.crank_coupler.theta3");
  const auto& rel3 = r.column("hinge.coupler_rocker.theta3");
  const auto& phi_dot = r.column("hinge.crank_pivot.theta3_dot");
  const auto& energy = r.column("energy");
  const auto& closure = r.column("closure_error");
  double worst_rate = 0.0, worst_loop = 0.0, worst_closure = 0.0;
  for (int i = 0; i < r.num_rows(); i += 10) {
    const double gamma = phi[i] + rel2[i];
    const double psi = gamma + rel3[i];
    // Loop closure in the plane, from the simulated angles alone.
    const Eigen::Vector2d C(a * std::cos(phi[i]), a * std::sin(phi[i]));
    const Eigen::Vector2d R = C + b * Eigen::Vector2d(std::cos(gamma), std::sin(gamma));
    const Eigen::Vector2d R2 = Eigen::Vector2d(d, 0) + c * Eigen::Vector2d(std::cos(psi), std::sin(psi));
    worst_loop = std::max(worst_loop, (R - R2).norm());
    const double expected = std::sqrt(2.0 * energy[0] / EffectiveInertia(phi[i], gamma, psi));
    worst_rate = std::max(worst_rate, std::abs(phi_dot[i] - expected) / expected);
    worst_closure = std::max(worst_closure, closure[i]);
  }
  std::printf("four-bar: crank passed %.2f turns; worst rate error vs planar energy relation "
              "%.2e, planar loop gap %.2e m, closure_error %.2e, energy drift %.2e\n",
              (phi.back() - phi.front()) / (2 * M_PI), worst_rate, worst_loop, worst_closure,
              MaxRelativeDrift(energy));
  EXPECT_GT(phi.back() - phi.front(), 4 * M_PI);  // the crank turns over (Grashof crank-rocker)
  EXPECT_LT(worst_rate, 1e-6);
  EXPECT_LT(worst_loop, 1e-8);
  EXPECT_LT(worst_closure, 1e-8);
  EXPECT_LT(MaxRelativeDrift(energy), 1e-6);
}

// Peer energy drift of the same linkage as a two-state ODE (tests/validation/peer/
// four_bar_reduced.py, SciPy): `method` at `rtol`, from scipy/four_bar_energy_drift.txt.
double PeerEnergyDrift(const std::string& method, double rtol) {
  std::ifstream in(SourcePath("tests/validation/peer/scipy/four_bar_energy_drift.txt"));
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string name;
    double peer_rtol = 0.0, drift = 0.0;
    long evaluations = 0;
    fields >> name >> peer_rtol >> evaluations >> drift;
    if (fields && name == method && std::abs(peer_rtol / rtol - 1.0) < 1e-9) return drift;
  }
  ADD_FAILURE() << "no peer drift for " << method << " at rtol " << rtol;
  return NAN;
}

// The crank angle and rate against the peer's reduced equation J(phi) phi_ddot + J'/2 phi_dot^2
// = 0 (Radau IIA at rtol 1e-13, its own spread vs DOP853 2.1e-12), every 0.5 s over 10 s. The
// initial closure holds the crank at its given 90 deg (the dependent angles move), so both start
// from the same state. Measured 2.9e-10 rad, 5.7e-10 rad/s at rtol 1e-12.
TEST(FourBar, CrankFollowsTheReducedEquationOfThePeer) {
  const io::ResultsTable r = SimulateSample("samples/four_bar.yaml", "four_bar_peer",
                                            "--t-end 10 --atol 1e-14 --rtol 1e-12 --output-step 0.5");
  Diagnostics diags;
  const std::optional<io::ResultsTable> peer = io::ReadResultsCsv(
      SourcePath("tests/validation/peer/scipy/four_bar_trajectory.csv"), &diags);
  ASSERT_TRUE(peer) << diags.FormatAll();
  ASSERT_EQ(r.num_rows(), peer->num_rows());
  const auto& phi = r.column("hinge.crank_pivot.theta3");
  const auto& phi_dot = r.column("hinge.crank_pivot.theta3_dot");
  EXPECT_EQ(phi[0], M_PI / 2);  // held, not moved by the initial closure
  double worst_phi = 0.0, worst_rate = 0.0;
  for (int i = 0; i < r.num_rows(); ++i) {
    EXPECT_NEAR(r.column("t")[i], peer->column("t")[i], 1e-12);
    worst_phi = std::max(worst_phi, std::abs(phi[i] - peer->column("phi")[i]));
    worst_rate = std::max(worst_rate, std::abs(phi_dot[i] - peer->column("phi_dot")[i]));
  }
  std::printf("four-bar vs reduced-ODE peer: crank angle %.2e rad, rate %.2e rad/s (%.2f turns)\n",
              worst_phi, worst_rate, (phi.back() - phi.front()) / (2 * M_PI));
  EXPECT_LT(worst_phi, 5e-9);
  EXPECT_LT(worst_rate, 5e-9);
}

// Loops closed at position level in every evaluation (CloseLoopPositions, docs/theory.md 5.2):
// the outputs lie on the loop to round-off, and the energy error left is the integrator's own:
// it falls with the tolerance and is that of a peer Adams code (ODEPACK's LSODA in SciPy) on
// the two-state equation with no loop at all, within a factor 4 (measured 3.3, 2.7, 3.0).
// Reference: the planar loop gap from the output angles by hand, T = const (no forces), the
// peer. Measured 2026-12-20, atol 1e-14, 10 s: drift 6.4e-7, 7.0e-9, 9.7e-11 at rtol 1e-8,
// 1e-10, 1e-12 (LSODA 2.0e-7, 2.6e-9, 3.2e-11; DOP853 9.9e-8, 1.4e-9, 7.5e-12).
TEST(FourBar, LoopClosedAtPositionLevelAndEnergyErrorFallsWithTolerance) {
  double drift[3];
  const double rtol_value[3] = {1e-8, 1e-10, 1e-12};
  const char* rtol[3] = {"1e-8", "1e-10", "1e-12"};
  for (int k = 0; k < 3; ++k) {
    const io::ResultsTable r = SimulateSample(
        "samples/four_bar.yaml", std::string("four_bar_rtol") + rtol[k],
        std::string("--t-end 10 --atol 1e-14 --rtol ") + rtol[k]);
    ASSERT_GT(r.num_rows(), 400);
    const auto& phi = r.column("hinge.crank_pivot.theta3");
    const auto& rel2 = r.column("hinge.crank_coupler.theta3");
    const auto& rel3 = r.column("hinge.coupler_rocker.theta3");
    const auto& closure = r.column("closure_error");
    double worst_gap = 0.0, worst_closure = 0.0;
    for (int i = 0; i < r.num_rows(); ++i) {
      const double gamma = phi[i] + rel2[i], psi = gamma + rel3[i];
      const Eigen::Vector2d R = Eigen::Vector2d(std::cos(phi[i]), std::sin(phi[i])) +
                                3.0 * Eigen::Vector2d(std::cos(gamma), std::sin(gamma));
      const Eigen::Vector2d R2 = Eigen::Vector2d(3.0, 0.0) + 2.0 * Eigen::Vector2d(std::cos(psi), std::sin(psi));
      worst_gap = std::max(worst_gap, (R - R2).norm());
      worst_closure = std::max(worst_closure, closure[i]);
    }
    drift[k] = MaxRelativeDrift(r.column("energy"));
    std::printf("four-bar rtol %s: planar loop gap %.2e m, closure_error %.2e, energy drift %.2e\n",
                rtol[k], worst_gap, worst_closure, drift[k]);
    EXPECT_LT(worst_gap, 1e-13) << rtol[k];  // on the loop whatever the tolerance
    EXPECT_LT(worst_closure, 1e-13) << rtol[k];
    const double lsoda = PeerEnergyDrift("LSODA", rtol_value[k]);
    std::printf("  vs LSODA on the two-state ODE: %.2e (ratio %.2f)\n", lsoda, drift[k] / lsoda);
    EXPECT_LT(drift[k], 4.0 * lsoda) << rtol[k];
  }
  EXPECT_LT(drift[1], 2e-8);
  EXPECT_LT(drift[2], 1e-9);
  // Proportional to the tolerance (measured ratios 92 and 76 per factor 100).
  EXPECT_GT(drift[0] / drift[1], 30.0);
  EXPECT_GT(drift[1] / drift[2], 30.0);
}

TEST(FourBar, ValidateWarnsAboutRedundancyAndReplacedRates) {
  std::string output;
  EXPECT_EQ(RunCli("validate " + SourcePath("samples/four_bar.yaml"), &output), 0);
  EXPECT_NE(output.find("redundant"), std::string::npos) << output;
  EXPECT_NE(output.find("dependent rate"), std::string::npos) << output;
  EXPECT_NE(output.find("ok"), std::string::npos) << output;
}

}  // namespace
}  // namespace flexdyn::test
