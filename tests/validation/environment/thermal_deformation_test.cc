// Thermal deformation (CR-144020 section II.E, core/dynamics/thermal_deformation.h) through the
// real CLI, against the closed-form step response of each mode.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

// Reference: the FE boom of samples/hub_appendage.yaml clamped to the ground (no rigid motion, so
// the mass-normalized modes decouple: xi'' + 2 zeta w xi' + w^2 xi = w^2 xi_thermal), heated by a
// sun 60 deg off the root triad's normal: xi_thermal = xi_sun cos 60 deg, switched on at t = 0.
// Each mode follows xi_th [1 - exp(-zeta w t) (cos wd t + zeta w / wd sin wd t)]; the measured
// root triad does not tilt, so the sun angle stays fixed.
TEST(ThermalDeformation, ClampedBoomStepResponseMatchesClosedForm) {
  const double zeta = 0.02;
  const double xi_sun[2] = {0.01, -0.004};
  const io::ResultsTable r = SimulateText("thermal_boom", R"(flexdyn_model: 1
name: thermal_boom
simulation: {t_end: 20 s, output_step: 0.02 s, rtol: 1e-11, atol: 1e-14, method: bdf}
bodies:
  - name: boom
)" + AppendageBoomFlexible() + R"(      damping: {ratios: [0.02, 0.02, 0.02, 0.02, 0.02, 0.02]}
hinges:
  - {name: clamp, p: {body: inertial}, q: {body: boom, fe_node: 0}, type: fixed}
sensors:
  - {name: root, body: boom, fe_node: 0}
thermal:
  - {body: boom, sensor: root, normal: n, xi_sun: [0.01, -0.004, 0, 0, 0, 0]}
environment:
  solar_pressure: {sun_direction: [0, 0.8660254037844386, 0.5], pressure: 0}
)");
  ASSERT_GT(r.num_rows(), 900);
  std::ifstream in(SourcePath("samples/data/appendage_boom/frequencies.txt"));
  std::vector<double> w;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') w.push_back(std::stod(line));
  ASSERT_GE(w.size(), 2u);
  const auto& t = r.column("t");
  double worst = 0.0;
  for (int k = 0; k < 2; ++k) {
    const double th = xi_sun[k] * 0.5, wd = w[k] * std::sqrt(1.0 - zeta * zeta);
    const auto& xi = r.column("body.boom.xi" + std::to_string(k + 1));
    for (int i = 0; i < r.num_rows(); ++i) {
      const double ref = th * (1.0 - std::exp(-zeta * w[k] * t[i]) *
                                         (std::cos(wd * t[i]) + zeta * w[k] / wd * std::sin(wd * t[i])));
      worst = std::max(worst, std::abs(xi[i] - ref) / std::abs(th));
    }
  }
  const double others = std::abs(r.column("body.boom.xi3").back());
  std::printf("thermal boom: max relative error %.3e (modes 1, 2), |xi3| = %.1e\n", worst, others);
  EXPECT_LT(worst, 1e-7);
  EXPECT_LT(others, 1e-12);
}

}  // namespace
}  // namespace flexdyn::test
