// samples/three_axis_slew.yaml through the real CLI: four reaction wheels, two FE solar arrays,
// gravity gradient and a PID slew controller together.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

// Reference: conservation of angular momentum. Without the gravity gradient every torque is
// internal (wheel motors, array root forces), so H must stay at its initial value while the
// controller moves momentum from the wheels into the slewing bus and arrays and back.
TEST(ThreeAxisSlew, WithoutGravityGradientMomentumIsConserved) {
  std::ifstream in(SourcePath("samples/three_axis_slew.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t env = text.find("environment:");
  ASSERT_NE(env, std::string::npos);
  text.erase(env);
  // The arrays' side files are relative to the sample.
  for (size_t p = text.find("data/solar_array"); p != std::string::npos;
       p = text.find("data/solar_array", p + 40))
    text.replace(p, 16, SourcePath("samples/data/solar_array"));
  const io::ResultsTable r = SimulateText("three_axis_slew_no_gg", text);
  ASSERT_GT(r.num_rows(), 700);
  const double drift = MaxComponentDrift(r, "H_x", "H_y", "H_z");
  double exchanged = 0.0;  // spin momentum that went through the wheels
  for (const char* c : {"wheel.rw1.momentum", "wheel.rw2.momentum", "wheel.rw3.momentum",
                        "wheel.rw4.momentum"}) {
    const std::vector<double>& h = r.column(c);
    for (double v : h) exchanged = std::max(exchanged, std::abs(v - h.front()));
  }
  std::printf("three-axis slew without gravity gradient: H drift %.3e N m s, wheel momentum "
              "exchanged up to %.3f N m s\n", drift, exchanged);
  EXPECT_GT(exchanged, 0.5);
  EXPECT_LT(drift, 1e-8 * exchanged);
}

// The slew itself (a performance check of the sample, not an independent reference): the bus
// reaches 10 deg about z (2 q_z -> 2 sin 5 deg) with bounded overshoot and little cross-axis
// motion, and the wheels respect their 0.2 N m limit.
TEST(ThreeAxisSlew, SlewsTenDegreesAndSettles) {
  const io::ResultsTable r = SimulateSample("samples/three_axis_slew.yaml", "three_axis_slew");
  ASSERT_GT(r.num_rows(), 700);
  const double target = 2.0 * std::sin(5.0 * M_PI / 180.0);
  const std::vector<double>& qz = r.column("sensor.st.q_z");
  double peak = 0.0;
  for (double q : qz) peak = std::max(peak, 2.0 * q);
  const double final_error = 2.0 * qz.back() - target;
  const double cross = 2.0 * std::max(std::abs(r.column("sensor.st.q_x").back()),
                                      std::abs(r.column("sensor.st.q_y").back()));
  double torque = 0.0;
  for (const char* c : {"wheel.rw1.torque", "wheel.rw2.torque", "wheel.rw3.torque", "wheel.rw4.torque"})
    torque = std::max(torque, MaxAbs(r.column(c)));
  std::printf("three-axis slew: overshoot %.1f %%, final error %.2e rad, cross-axis %.2e rad, "
              "peak wheel torque %.3f N m\n", 100.0 * (peak / target - 1.0), final_error, cross, torque);
  EXPECT_LT(std::abs(final_error), 1e-3);
  EXPECT_LT(peak, 1.2 * target);
  EXPECT_LT(cross, 5e-4);
  EXPECT_LE(torque, 0.2 + 1e-12);
}

}  // namespace
}  // namespace flexdyn::test
