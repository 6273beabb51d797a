// Thermal deformation (CR-144020 section II.E, core/dynamics/thermal_deformation.h) through the
// real CLI, against the closed-form step response of each mode.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

// The FE boom of samples/hub_appendage.yaml clamped to the ground at its root sensor, 2 % modal
// damping, with the given `thermal:` entries and further sections.
std::string ClampedBoomModel(const std::string& name, const std::string& sections) {
  return "flexdyn_model: 1\nname: " + name + R"(
simulation: {t_end: 20 s, output_step: 0.02 s, rtol: 1e-11, atol: 1e-14, method: bdf}
bodies:
  - name: boom
)" + AppendageBoomFlexible() + R"(      damping: {ratios: [0.02, 0.02, 0.02, 0.02, 0.02, 0.02]}
hinges:
  - {name: clamp, p: {body: inertial}, q: {body: boom, fe_node: 0}, type: fixed}
sensors:
  - {name: root, body: boom, fe_node: 0}
)" + sections;
}

// The boom's clamped natural frequencies, rad/s (make-beam's frequencies.txt).
std::vector<double> BoomFrequencies() {
  std::ifstream in(SourcePath("samples/data/appendage_boom/frequencies.txt"));
  std::vector<double> w;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') w.push_back(std::stod(line));
  return w;
}

// Reference: the clamped boom (ClampedBoomModel: no rigid motion, so
// the mass-normalized modes decouple: xi'' + 2 zeta w xi' + w^2 xi = w^2 xi_thermal), heated by a
// sun 60 deg off the root triad's normal: xi_thermal = xi_sun cos 60 deg, switched on at t = 0.
// Each mode follows xi_th [1 - exp(-zeta w t) (cos wd t + zeta w / wd sin wd t)]; the measured
// root triad does not tilt, so the sun angle stays fixed.
TEST(ThermalDeformation, ClampedBoomStepResponseMatchesClosedForm) {
  const double zeta = 0.02;
  const double xi_sun[2] = {0.01, -0.004};
  const io::ResultsTable r = SimulateText("thermal_boom", ClampedBoomModel("thermal_boom", R"(thermal:
  - {body: boom, sensor: root, normal: n, xi_sun: [0.01, -0.004, 0, 0, 0, 0]}
environment:
  solar_pressure: {sun_direction: [0, 0.8660254037844386, 0.5], pressure: 0}
)"));
  ASSERT_GT(r.num_rows(), 900);
  const std::vector<double> w = BoomFrequencies();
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

// User code: the same boom with `thermal: {body: boom, model: command}` and the example plugin
// samples/plugins/thermal_lag.c writing thermal.boom.xi1..2, a thermal lag of time constant tau on
// the same sun-angle law: xi_th(t) = A (1 - exp(-t/tau)), A = xi_sun cos 60 deg. Reference: the
// closed-form response of xi'' + 2 zeta w xi' + w^2 xi = w^2 xi_th from rest,
//   xi = A + C exp(-t/tau) + exp(-zeta w t) (c1 cos wd t + c2 sin wd t),
//   C = -w^2 A / (w^2 - 2 zeta w / tau + 1/tau^2),  c1 = -A - C,  c2 = (C/tau + zeta w c1) / wd.
TEST(ThermalDeformation, PluginThermalLagMatchesClosedForm) {
  const double zeta = 0.02, tau = 1.5;
  const double xi_sun[2] = {0.01, -0.004};
  const std::string library = std::string(FLEXDYN_BINARY_DIR) + "/plugins/libflexdyn_thermal_lag.so";
  const io::ResultsTable r =
      SimulateText("thermal_plugin_boom", ClampedBoomModel("thermal_plugin_boom", R"(thermal:
  - {body: boom, model: command}
controllers:
  - name: thermal_model
    blocks:
      - name: lag
        type: plugin
        library: )" + library + R"(
        parameters: {tau: 1.5, sun_x: 0, sun_y: 0.8660254037844386, sun_z: 0.5, axis: 2,
                     xi_sun1: 0.01, xi_sun2: -0.004}
        input: {q_w: sensor.root.q_w, q_x: sensor.root.q_x, q_y: sensor.root.q_y, q_z: sensor.root.q_z}
    outputs:
      thermal.boom.xi1: "lag[xi1]"
      thermal.boom.xi2: "lag[xi2]"
)"));
  ASSERT_GT(r.num_rows(), 900);
  const std::vector<double> w = BoomFrequencies();
  ASSERT_GE(w.size(), 2u);
  const auto& t = r.column("t");
  double worst = 0.0;
  for (int k = 0; k < 2; ++k) {
    const double A = xi_sun[k] * 0.5, wd = w[k] * std::sqrt(1.0 - zeta * zeta);
    const double C = -w[k] * w[k] * A / (w[k] * w[k] - 2.0 * zeta * w[k] / tau + 1.0 / (tau * tau));
    const double c1 = -A - C, c2 = (C / tau + zeta * w[k] * c1) / wd;
    const auto& xi = r.column("body.boom.xi" + std::to_string(k + 1));
    for (int i = 0; i < r.num_rows(); ++i) {
      const double ref = A + C * std::exp(-t[i] / tau) +
                         std::exp(-zeta * w[k] * t[i]) * (c1 * std::cos(wd * t[i]) + c2 * std::sin(wd * t[i]));
      worst = std::max(worst, std::abs(xi[i] - ref) / std::abs(A));
    }
  }
  std::printf("thermal plugin boom: max relative error %.3e (modes 1, 2, lag %.1f s)\n", worst, tau);
  EXPECT_LT(worst, 1e-7);
  EXPECT_LT(std::abs(r.column("body.boom.xi3").back()), 1e-12);
}

}  // namespace
}  // namespace flexdyn::test
