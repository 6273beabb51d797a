// Rotating components of issue 4's samples (dual spin with a nutation damper, a gimballed
// antenna, a control moment gyro) through the real CLI, each against conservation laws and a
// momentum-bookkeeping estimate worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

// Reference: with the damper the only energy sink, H is conserved and the energy never rises;
// the energy-sink argument for a despun platform (Iorillo 1965, Likins 1967) predicts that the
// nutation of this prolate dual spinner decays, where a single prolate spinner would tumble.
TEST(RotatingComponents, DualSpinNutationDamperDecays) {
  const io::ResultsTable r = SimulateSample("samples/dual_spin_damper.yaml", "dual_spin_damper");
  ASSERT_GT(r.num_rows(), 1000);
  const double H0 = std::hypot(r.column("H_x").front(), r.column("H_y").front(), r.column("H_z").front());
  const double h_drift = MaxComponentDrift(r, "H_x", "H_y", "H_z") / H0;
  const auto& e = r.column("energy");
  double rise = -1e300;
  for (size_t i = 1; i < e.size(); ++i) rise = std::max(rise, e[i] - e[i - 1]);
  const auto& wx = r.column("hinge.float.w_x");
  const auto& wy = r.column("hinge.float.w_y");
  const int n = r.num_rows();
  double late = 0.0;  // transverse rate over the last 10 % of the run
  for (int i = n - n / 10; i < n; ++i) late = std::max(late, std::hypot(wx[i], wy[i]));
  const double early = std::hypot(wx[0], wy[0]);
  std::printf("dual spin: H drift %.3e, largest energy step %+.3e J, energy %.4f -> %.4f J, "
              "transverse rate %.4f -> %.2e rad/s\n", h_drift, rise, e.front(), e.back(), early, late);
  EXPECT_LT(h_drift, 1e-9);
  EXPECT_LT(rise, 1e-9);
  EXPECT_LT(e.back(), e.front() - 0.1);  // the damper took the nutation energy
  EXPECT_LT(late, 0.01 * early);
}

// Reference: the linearized model (flexdyn-cli eig about the steady dual spin, i.e. the sample with
// no transverse rate). The nonlinear nutation envelope, |w_t| ~ exp(-sigma t) once the damper's
// own mode has died out (t > 50 s), decays at the real part of the least damped eigenvalue near
// the platform-frame nutation frequency h/I_t = 2.57 rad/s; the 0.05 rad/s nutation is small
// enough (nutation angle ~0.02 rad) for linear theory to hold to well under 1 %.
TEST(RotatingComponents, DualSpinDecayRateMatchesLinearizedEigenvalue) {
  std::ifstream in(SourcePath("samples/dual_spin_damper.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string perturbed = "      theta1: {rate: 0.05}";
  ASSERT_NE(text.find(perturbed), std::string::npos);
  text.replace(text.find(perturbed), perturbed.size(), "      theta1: {rate: 0}");
  const std::string steady = ScratchPath("dual_spin_steady.yaml");
  std::ofstream(steady) << text;
  std::string out;
  ASSERT_EQ(RunCli("eig " + steady, &out), 0) << out;
  double sigma_linear = 0.0;  // least damped mode with wn in (2.4, 2.7) rad/s
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    double re = 0, im = 0, wn = 0;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf", &re, &im, &wn) != 3) continue;
    if (wn > 2.4 && wn < 2.7 && (sigma_linear == 0.0 || -re < sigma_linear)) sigma_linear = -re;
  }
  ASSERT_GT(sigma_linear, 0.0) << out;

  const io::ResultsTable r = SimulateSample("samples/dual_spin_damper.yaml", "dual_spin_decay");
  ASSERT_GT(r.num_rows(), 1000);
  const auto& t = r.column("t");
  const auto& wx = r.column("hinge.float.w_x");
  const auto& wy = r.column("hinge.float.w_y");
  double st = 0, sl = 0, stt = 0, stl = 0;  // least-squares slope of ln|w_t| on [50, 250] s
  int n = 0;
  for (int i = 0; i < r.num_rows(); ++i) {
    if (t[i] < 50.0 || t[i] > 250.0) continue;
    const double l = std::log(std::hypot(wx[i], wy[i]));
    st += t[i];
    sl += l;
    stt += t[i] * t[i];
    stl += t[i] * l;
    ++n;
  }
  const double sigma_sim = -(n * stl - st * sl) / (n * stt - st * st);
  std::printf("dual spin: nutation decay rate %.6f 1/s (simulation) vs %.6f 1/s (linearized)\n",
              sigma_sim, sigma_linear);
  EXPECT_NEAR(sigma_sim, sigma_linear, 0.01 * sigma_linear);
}

// Reference: the gimbal torques are internal, so H stays at its initial value (zero) while the
// bus is pushed around by the slewing dish.
TEST(RotatingComponents, GimballedAntennaDisturbsBusButConservesMomentum) {
  const io::ResultsTable r = SimulateSample("samples/gimballed_antenna.yaml", "gimballed_antenna");
  ASSERT_GT(r.num_rows(), 100);
  const double h_drift = MaxComponentDrift(r, "H_x", "H_y", "H_z");
  const double l_drift = MaxComponentDrift(r, "L_x", "L_y", "L_z");
  double bus_rate = 0.0;
  for (const char* c : {"sensor.star_tracker.w_x", "sensor.star_tracker.w_y", "sensor.star_tracker.w_z"})
    for (double v : r.column(c)) bus_rate = std::max(bus_rate, std::abs(v));
  std::printf("gimballed antenna: H drift %.3e N m s, L drift %.3e N s, peak bus rate %.3e rad/s\n",
              h_drift, l_drift, bus_rate);
  // Against the momentum moved between bus and dish, ~I_bus * peak rate = 7 N m s (rtol 1e-10).
  const double exchanged = 900.0 * bus_rate;
  EXPECT_LT(h_drift, 1e-8 * exchanged);
  EXPECT_LT(l_drift, 1e-8 * exchanged);
  EXPECT_GT(bus_rate, 1e-3);
}

// Reference: momentum bookkeeping of the CMG. H = h e_x (rotor, h = J_s theta_dot = 50 N m s)
// is conserved. While the bus has hardly turned, its rate is what the turned rotor leaves:
// I_yy w_y = -h sin(delta) with I_yy of bus plus gimbal about the bus origin (1000 + 0.3 +
// 20 * 0.6^2 = 1007.5 kg m^2); checked at t = 2 s (delta = 0.84 deg, bus angle ~ 5e-4 rad, so
// the neglected terms are ~1e-3 relative).
TEST(RotatingComponents, CmgExchangesMomentumWithTheBus) {
  const io::ResultsTable r = SimulateSample("samples/cmg_slew.yaml", "cmg_slew");
  ASSERT_GT(r.num_rows(), 100);
  const double h = 50.0;
  const double h_drift = MaxComponentDrift(r, "H_x", "H_y", "H_z");
  EXPECT_NEAR(r.column("H_x").front(), h, 1e-9);
  const auto& t = r.column("t");
  int i2 = 0;
  while (t[i2] < 2.0 - 1e-9) ++i2;
  // The prescribed gimbal angle (samples/cmg_slew.yaml): delta = 30 deg (3 s^2 - 2 s^3), s = t/20 s.
  auto delta_at = [](double time) {
    const double s = time / 20.0;
    return M_PI / 6.0 * (3.0 * s * s - 2.0 * s * s * s);
  };
  const double delta = delta_at(t[i2]);
  const double w_y = r.column("sensor.star_tracker.w_y")[i2];
  const double w_y_ref = -h * std::sin(delta) / 1007.5;
  // End of the slew: delta = 30 deg, the output torque h delta_dot has turned the bus.
  const double angle_end = 2.0 * std::acos(std::min(1.0, std::abs(r.column("sensor.star_tracker.q_w").back())));
  std::printf("CMG: H drift %.3e N m s; at t = 2 s w_y = %.6e rad/s (estimate %.6e); bus turned "
              "%.2f deg by the end\n", h_drift, w_y, w_y_ref, angle_end * 180.0 / M_PI);
  EXPECT_LT(h_drift, 1e-9 * h);
  EXPECT_NEAR(w_y, w_y_ref, 3e-3 * std::abs(w_y_ref));
  EXPECT_GT(angle_end, 5.0 * M_PI / 180.0);
}

}  // namespace
}  // namespace flexdyn::test
