// `flexdyn-cli inspect` against closed forms.
//  * Uniform clamped-free Euler-Bernoulli beam (make-beam, consistent mass): the effective modal
//    masses of its first three bending modes, (int phi)^2 / (L int phi^2) of the exact mode shapes
//    (quadrature here; 0.6131, 0.1883, 0.0647 of the beam mass, e.g. Chopra, Dynamics of
//    Structures), and the rotational ones about the clamp, (int x phi)^2 / (int phi^2 L^3/3) of
//    J = mu L^3/3. With every mode of the FE model kept the sums tend to m from below (m minus
//    the mass the consistent matrix condenses onto the clamped node, O(m/n)): between 0.98 m and
//    m for 20 elements.
//  * Two rigid bodies joined by a revolute hinge at 90 deg: system mass, mass centre and inertia
//    by the parallel-axis theorem, computed by hand below.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>

#include "test_paths.h"
#include "validation/model/clamped_beam_model.h"

namespace flexdyn::test {
namespace {

constexpr double kL = 2.0, kMu = 3.0, kEIz = 400.0, kEIy = 6400.0;
constexpr int kElements = 20, kModes = 120;  // 20 elements: 40 + 40 bending, 20 axial, 20 torsion

// Exact clamped-free mode r of beta_r L and Simpson's rule over [0, L] of f(x, phi(x)).
double Integral(double betaL, const std::function<double(double, double)>& f) {
  const double b = betaL / kL;
  const double s = (std::cosh(betaL) + std::cos(betaL)) / (std::sinh(betaL) + std::sin(betaL));
  const int n = 20000;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double x = kL * i / n;
    const double phi = std::cosh(b * x) - std::cos(b * x) - s * (std::sinh(b * x) - std::sin(b * x));
    sum += ((i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0)) * f(x, phi);
  }
  return sum * kL / (3.0 * n);
}

YAML::Node Inspect(const std::string& model, const std::string& name) {
  const std::string json = ScratchPath(name + "_inspect.json");
  std::string out;
  EXPECT_EQ(RunCli("inspect " + model + " --json --out " + json, &out), 0) << out;
  return YAML::LoadFile(json);
}

// make-beam with `modes` modes (lumped or consistent mass) and a model clamping it to N.
std::string MakeBeamModel(const std::string& name, int modes, bool lumped = false) {
  return WriteClampedBeamModel(name, {kL, kMu, kEIy, kEIz, kElements, modes, lumped},
                               std::to_string(modes));
}

TEST(Inspect, CantileverEffectiveModalMassesMatchEulerBernoulli) {
  const YAML::Node j = Inspect(MakeBeamModel("inspect_beam", kModes, false), "inspect_beam");
  const YAML::Node b = j["bodies"][0];
  const double m = kMu * kL;
  EXPECT_NEAR(b["mass_kg"].as<double>(), m, 1e-12 * m);
  EXPECT_NEAR(b["I_Bo_B_kg_m2"][2][2].as<double>(), m * kL * kL / 3.0, 1e-10 * m * kL * kL);
  ASSERT_EQ(b["clamped_modes"].size(), static_cast<size_t>(kModes));
  // The first three y-bending modes (EI_z, displacement along y): v_y dominates.
  const double betaL[3] = {1.8751040687, 4.6940911330, 7.8547574382};
  const double literature[3] = {0.6131, 0.1883, 0.0647};
  int k = 0;
  for (size_t r = 0; r < b["clamped_modes"].size() && k < 3; ++r) {
    const YAML::Node mode = b["clamped_modes"][r];
    const double vy = mode["effective_mass"][1].as<double>();
    if (vy > 10.0 * (mode["effective_mass"][0].as<double>() + mode["effective_mass"][2].as<double>()) && vy > 1e-6 * m) {
      const double i1 = Integral(betaL[k], [](double, double p) { return p; });
      const double i2 = Integral(betaL[k], [](double, double p) { return p * p; });
      const double ix = Integral(betaL[k], [](double x, double p) { return x * p; });
      const double fraction = i1 * i1 / (kL * i2);
      const double rot_fraction = ix * ix / (i2 * kL * kL * kL / 3.0);
      const double wz = mode["effective_mass"][5].as<double>() / (m * kL * kL / 3.0);
      const double w_exact = betaL[k] * betaL[k] * std::sqrt(kEIz / (kMu * std::pow(kL, 4)));
      std::printf("bending mode %d: omega %.8f (exact %.8f), m_eff/m %.7f (closed form %.7f, "
                  "literature %.4f), J_eff/J %.7f (closed form %.7f)\n",
                  k + 1, mode["omega_rad_s"].as<double>(), w_exact, vy / m, fraction, literature[k], wz,
                  rot_fraction);
      EXPECT_NEAR(vy / m / fraction, 1.0, 1e-4) << k;
      EXPECT_NEAR(fraction, literature[k], 6e-5) << k;
      EXPECT_NEAR(wz / rot_fraction, 1.0, 1e-4) << k;
      EXPECT_NEAR(mode["omega_rad_s"].as<double>() / w_exact, 1.0, 1e-4) << k;
      EXPECT_NEAR(mode["freq_Hz"].as<double>(), mode["omega_rad_s"].as<double>() / (2 * M_PI), 1e-12);
      ++k;
    }
  }
  EXPECT_EQ(k, 3);
  // All modes kept, consistent mass: the sums approach m from below.
  for (int d = 0; d < 3; ++d) {
    EXPECT_GT(b["effective_mass_fraction"][d].as<double>(), 0.98) << d;
    EXPECT_LT(b["effective_mass_fraction"][d].as<double>(), 1.0) << d;
  }
  std::printf("sums/m over all %d modes: v_x %.9f, v_y %.9f, v_z %.9f\n", kModes,
              b["effective_mass_fraction"][0].as<double>(), b["effective_mass_fraction"][1].as<double>(),
              b["effective_mass_fraction"][2].as<double>());
  // Rigid mass properties of the uniform beam along +x from Bo.
  EXPECT_NEAR(b["p_BoBcm_B_m"][0].as<double>(), kL / 2, 1e-12);
  EXPECT_NEAR(b["I_Bcm_B_kg_m2"][2][2].as<double>(), m * kL * kL / 12.0, 1e-10 * m * kL * kL);
}

TEST(Inspect, RigidTwoBodySystemByParallelAxis) {
  const std::string model = ScratchPath("inspect_two_body.yaml");
  std::ofstream(model) << R"(flexdyn_model: 1
name: inspect_two_body
bodies:
  - name: bus
    mass: 100 kg
    center_of_mass: [0.1, 0, 0]
    inertia: {xx: 50, yy: 60, zz: 70, xy: -2}
  - name: arm
    mass: 20 kg
    center_of_mass: [1, 0, 0]
    inertia: {xx: 1, yy: 25, zz: 25}
hinges:
  - name: h1
    p: {body: inertial}
    q: {body: bus}
    type: free
  - name: h2
    p: {body: bus, position: [2, 0, 0]}
    q: {body: arm}
    type: revolute
    axis: 3
    coordinates:
      theta3: {initial: 90 deg}
)";
  const YAML::Node j = Inspect(model, "inspect_two_body");
  // By hand. Bus: B = N, mass centre (0.1, 0, 0); about it I1 = J1 - 100 diag(0, 0.01, 0.01).
  // Arm: at (2, 0, 0) turned 90 deg about z, mass centre (2, 1, 0) in N; about it, in its own
  // frame diag(1, 25 - 20, 25 - 20) = diag(1, 5, 5), along N (x <-> y) diag(5, 1, 5).
  Eigen::Matrix3d I1;
  I1 << 50, -2, 0, -2, 59, 0, 0, 0, 69;
  const Eigen::Matrix3d I2 = Eigen::Vector3d(5, 1, 5).asDiagonal();
  const Eigen::Vector3d c1(0.1, 0, 0), c2(2, 1, 0);
  const Eigen::Vector3d c = (100 * c1 + 20 * c2) / 120;  // (5/12, 1/6, 0)
  auto shift = [](double mass, const Eigen::Vector3d& d) {
    return Eigen::Matrix3d(mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  const Eigen::Matrix3d I = I1 + I2 + shift(100, c1 - c) + shift(20, c2 - c);
  const YAML::Node s = j["system"];
  EXPECT_NEAR(s["mass_kg"].as<double>(), 120.0, 1e-12);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s["p_NoScm_N_m"][i].as<double>(), c(i), 1e-12) << i;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(s["I_Scm_N_kg_m2"][r][k].as<double>(), I(r, k), 1e-10) << r << k;
  // the products by hand: I_xy = -2 (bus) - [100 (-19/60)(-1/6) + 20 (19/12)(5/6)] = -2 - 31.6667
  EXPECT_NEAR(I(0, 1), -2.0 - (100.0 * (-19.0 / 60) * (-1.0 / 6) + 20.0 * (19.0 / 12) * (5.0 / 6)), 1e-12);
  // per body: the arm's inertia about its mass centre, in its frame
  const YAML::Node arm = j["bodies"][1];
  EXPECT_EQ(arm["name"].as<std::string>(), "arm");
  EXPECT_EQ(arm["num_modes"].as<int>(), 0);
  EXPECT_NEAR(arm["I_Bcm_B_kg_m2"][1][1].as<double>(), 5.0, 1e-12);
  EXPECT_NEAR(arm["I_Bcm_B_kg_m2"][0][0].as<double>(), 1.0, 1e-12);
  // text output names the same numbers
  std::string text;
  ASSERT_EQ(RunCli("inspect " + model, &text), 0) << text;
  EXPECT_NE(text.find("system (initial configuration)"), std::string::npos) << text;
  EXPECT_NE(text.find("mass                 120 kg"), std::string::npos) << text;
}

}  // namespace
}  // namespace flexdyn::test
