// Load pulses on the undamped hub + flexible FE appendage (samples/hub_appendage_loads.yaml),
// run through the CLI.
//
// References (momentum and work theorems, CR-144020 appendix D with external forces):
//  - a pure torque T_N on the hub for 0.5 s changes the angular momentum about the inertial
//    origin by T_N * 0.5 s = (0, 0, 1) N m s, and nothing else (L constant);
//  - a constant inertial force F_N at the boom tip for 1 s changes L by F_N * 1 s = (0, 1, 0) N s,
//    and the energy by the work F_N . (p_tip(3 s) - p_tip(2 s)), the tip displacement including
//    the boom's elastic deflection (the modal generalized forces of II-74 are what makes this
//    balance hold on the flexible body);
//  - without loads (between and after the pulses) energy, H and L are constant.
// Tolerances: the simulator lands on every pulse edge (CVODE stop times at
// LoadFunction::NextJumpTime, then a restart), so what remains is the integration error at the
// sample's rtol 1e-10: measured 7e-9 N m s on the torque impulse (bound 5e-8; without the stop
// times, edges found by step-size control alone gave 5e-8 to 1.2e-7 depending on round-off), 5e-11
// N s on the force impulse (bound 1e-9) and 8e-11 relative on the work balance (bound 1e-9). The
// windows without load start 0.1 s after an edge so that no output is interpolated across a jump.
// The work balance would fail by ~1e3 if the modal generalized forces h^T F were missing (the tip
// deflection is ~1e-4 m).
#include <gtest/gtest.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

TEST(AppliedLoads, FlexibleBodyMomentumAndWorkBalance) {
  const io::ResultsTable r =
      SimulateSample("samples/hub_appendage_loads.yaml", "hub_appendage_loads");
  ASSERT_EQ(r.num_rows(), 401);
  const std::vector<double>& t = r.column("t");
  auto row = [&](double time) {
    const int i = static_cast<int>(std::lround(time / 0.01));
    EXPECT_NEAR(t[i], time, 1e-9);
    return i;
  };
  auto vec = [&](const std::string& prefix, int i, const char* x = "x", const char* y = "y",
                 const char* z = "z") {
    return Eigen::Vector3d(r.column(prefix + x)[i], r.column(prefix + y)[i], r.column(prefix + z)[i]);
  };
  const int i0 = row(0.0), i15 = row(1.5), i2 = row(2.0), i3 = row(3.0), i35 = row(3.5);
  // Torque impulse on the hub.
  const Eigen::Vector3d dH = vec("H_", i15) - vec("H_", i0);
  const Eigen::Vector3d dL1 = vec("L_", i15) - vec("L_", i0);
  std::printf("hub torque pulse: dH = (%.3e, %.3e, %.12f) N m s (impulse 1), dL = %.2e N s\n",
              dH.x(), dH.y(), dH.z(), dL1.norm());
  EXPECT_LT((dH - Eigen::Vector3d(0, 0, 1)).norm(), 5e-8);
  EXPECT_LT(dL1.norm(), 1e-10);
  // Force impulse and work at the boom tip.
  const Eigen::Vector3d F(0, 1, 0);
  const Eigen::Vector3d dL = vec("L_", i35) - vec("L_", i15);
  const double dE = r.column("energy")[i35] - r.column("energy")[i15];
  const Eigen::Vector3d dp_tip = vec("sensor.boom_tip.pos_", i3) - vec("sensor.boom_tip.pos_", i2);
  const double work = F.dot(dp_tip);
  std::printf("tip force pulse: dL = (%.3e, %.12f, %.3e) N s (impulse 1), dE = %.12f J, work "
              "F . dp_tip = %.12f J, relative difference %.2e\n",
              dL.x(), dL.y(), dL.z(), dE, work, std::abs(dE - work) / std::abs(work));
  EXPECT_LT((dL - F).norm(), 1e-9);
  EXPECT_LT(std::abs(dE - work), 1e-9 * std::abs(work));
  // The boom was set vibrating by the pulses: its modes carry energy.
  double xi_max = 0.0;
  for (int i = i2; i <= i35; ++i) xi_max = std::max(xi_max, std::abs(r.column("body.boom.xi1")[i]));
  std::printf("tip force pulse: largest |xi1| = %.3e\n", xi_max);
  EXPECT_GT(xi_max, 1e-5);
  // No loads on [1, 2] and [3, 4]: energy constant.
  for (auto [a, b] : {std::pair<double, double>{1.1, 1.9}, {3.1, 4.0}}) {
    const double Ea = r.column("energy")[row(a)], Eb = r.column("energy")[row(b)];
    EXPECT_LT(std::abs(Eb - Ea), 1e-9 * std::abs(Ea)) << "between " << a << " and " << b << " s";
  }
}

}  // namespace
}  // namespace flexdyn::test
