// samples/cmg_scissored_slew.yaml through the real CLI: a scissored pair of control moment gyros
// under an attitude loop and gimbal rate servos.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

// References: (1) conservation of H (all torques internal; the two 50 N m s rotors cancel, so
// H = 0). (2) Momentum bookkeeping in the bus frame: with H = 0 the bus carries what the pair
// gives up, I_yy w_y = -2 h sin(delta1) at every instant, with I_yy of bus and gimbals about y
// through the system's mass centre (the free system turns about it, L = 0):
// 1000 + 2 (0.3 + 20 * 0.6^2) - (2 * 20 * 0.6)^2 / 1540 = 1014.626 kg m^2 (the gimbals' relative
// spin about z cancels between the pair; the delta-dependence of the gimbal inertia, 0.1
// delta^2, is below 1e-5 relative).
// (3) The pair keeps its scissor symmetry delta2 = -delta1, and the slew ends at 5 deg about y
// with the bus at rest and the gimbals back at zero.
TEST(CmgSlew, ScissoredPairSlewsBusWithMomentumBookkeeping) {
  const io::ResultsTable r = SimulateSample("samples/cmg_scissored_slew.yaml", "cmg_scissored_slew");
  ASSERT_GT(r.num_rows(), 400);
  const double h = 50.0, I_yy = 1015.0 - (2.0 * 20.0 * 0.6) * (2.0 * 20.0 * 0.6) / 1540.0;
  const double h_drift = MaxComponentDrift(r, "H_x", "H_y", "H_z");
  const auto& d1 = r.column("hinge.axis1.theta3");
  const auto& d2 = r.column("hinge.axis2.theta3");
  const auto& w_y = r.column("sensor.st.w_y");
  double bookkeeping = 0.0, peak_rate = 0.0, asymmetry = 0.0;
  for (int i = 0; i < r.num_rows(); ++i) {
    bookkeeping = std::max(bookkeeping, std::abs(w_y[i] + 2.0 * h * std::sin(d1[i]) / I_yy));
    peak_rate = std::max(peak_rate, std::abs(w_y[i]));
    asymmetry = std::max(asymmetry, std::abs(d1[i] + d2[i]));
  }
  const double final_error = 2.0 * r.column("sensor.st.q_y").back() - 2.0 * std::sin(2.5 * M_PI / 180.0);
  std::printf("CMG pair: H drift %.3e N m s; |w_y + 2 h sin(delta)/I| <= %.3e (peak w_y %.3e "
              "rad/s); scissor asymmetry %.1e rad; final error %.2e rad, gimbal %.1e rad\n",
              h_drift, bookkeeping, peak_rate, asymmetry, final_error, d1.back());
  EXPECT_LT(h_drift, 1e-9 * h);
  EXPECT_LT(bookkeeping, 1e-5 * peak_rate);
  EXPECT_LT(asymmetry, 1e-9);
  EXPECT_LT(std::abs(final_error), 2e-4);
  EXPECT_LT(std::abs(d1.back()), 1e-3);
  EXPECT_LT(std::abs(w_y.back()), 1e-5);
}

}  // namespace
}  // namespace flexdyn::test
