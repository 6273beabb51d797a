// Linear-analysis options against closed forms:
//  * eig --conventional on the spinning cantilever (samples/spinning_beam.yaml, hub at 3 rad/s):
//    with geometric stiffening the chordwise frequency follows Southwell, w^2 = w0^2 +
//    (alpha - 1) Omega^2 (alpha = 1.1933, the Rayleigh coefficient of the exact first mode; see
//    tests/validation/flexible/spinning_beam_test.cc), flapwise w^2 = w0^2 + alpha Omega^2; without
//    it (--conventional) only spin softening remains, chordwise w^2 = w0^2 - Omega^2, flapwise w0
//    (Kane, Ryan & Banerjee 1987). w0 = (1.8751)^2 sqrt(EI / mu L^4).
//  * eig's zeta and tau_s columns: for the two-mass file tau = -1/Re(s) of the flexible pair.
//  * tf's Bode form (CR-144020 III-69) of the two-mass channels, factored by hand:
//    x1/F1 = (m2 s^2 + c s + k) / (s^2 (m1 m2 s^2 + c (m1+m2) s + k (m1+m2)))
//          = 1/(m1+m2) (1 + 2 zeta_z s/wz + s^2/wz^2) / (s^2 (1 + 2 zeta_p s/wp + s^2/wp^2)),
//      wz^2 = k/m2, 2 zeta_z wz = c/m2, wp^2 = k (m1+m2)/(m1 m2), 2 zeta_p wp = c (m1+m2)/(m1 m2);
//    x2/F1 = (c s + k)/(...) = same K (1 + (c/k) s) / (...): a first-order lead, tau = c/k.
//  * lsim --x0 on a damped oscillator x'' + 2 zeta w x' + w^2 x = 0: the free response
//    x = e^(-sigma t) (x0 cos wd t + (v0 + sigma x0)/wd sin wd t), sigma = zeta w.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "test_paths.h"

namespace flexdyn::test {
namespace {

// Rows of a CSV (header skipped); empty cells become NaN.
std::vector<std::vector<double>> CsvRows(const std::string& text, std::string* header = nullptr) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    if (first) {
      first = false;
      if (header) *header = line;
      continue;
    }
    if (line.empty() || !(std::isdigit(static_cast<unsigned char>(line[0])) || line[0] == '-')) continue;
    std::vector<double> v;
    std::string cell;
    std::stringstream cells(line + ",");
    while (std::getline(cells, cell, ','))
      v.push_back(cell.empty() ? std::nan("") : std::strtod(cell.c_str(), nullptr));
    rows.push_back(v);
  }
  return rows;
}

// Positive imaginary parts of eig's roots, ascending.
std::vector<double> OscillatoryFrequencies(const std::string& args) {
  const std::string csv = ScratchPath("linear_options_eig.csv");
  std::string out;
  EXPECT_EQ(RunCli("eig " + args + " --out " + csv, &out), 0) << out;
  std::ifstream f(csv);
  std::stringstream s;
  s << f.rdbuf();
  std::vector<double> w;
  for (const std::vector<double>& r : CsvRows(s.str()))
    if (r.size() >= 3 && r[1] > 1e-6) w.push_back(r[2]);
  std::sort(w.begin(), w.end());
  return w;
}

TEST(LinearOptions, EigConventionalDropsGeometricStiffeningOfSpinningBeam) {
  constexpr double kL = 10.0, kMu = 1.2, kEIz = 14000.0, kEIy = 56000.0, kOmega = 3.0, kAlpha = 1.1933;
  const double b2 = 1.8751040687 * 1.8751040687;
  const double w0c = b2 * std::sqrt(kEIz / (kMu * std::pow(kL, 4)));
  const double w0f = b2 * std::sqrt(kEIy / (kMu * std::pow(kL, 4)));
  const std::string model = SourcePath("samples/spinning_beam.yaml");
  const std::vector<double> stiff = OscillatoryFrequencies(model);
  const std::vector<double> conv = OscillatoryFrequencies(model + " --conventional");
  ASSERT_EQ(stiff.size(), 4u);
  ASSERT_EQ(conv.size(), 4u);
  const double chord_s = std::sqrt(w0c * w0c + (kAlpha - 1) * kOmega * kOmega);
  const double flap_s = std::sqrt(w0f * w0f + kAlpha * kOmega * kOmega);
  const double chord_c = std::sqrt(w0c * w0c - kOmega * kOmega);
  std::printf("eig stiffened: chord %.6f (Southwell %.6f), flap %.6f (%.6f); --conventional: chord "
              "%.6f (%.6f), flap %.6f (%.6f) rad/s\n",
              stiff[0], chord_s, stiff[1], flap_s, conv[0], chord_c, conv[1], w0f);
  EXPECT_NEAR(stiff[0] / chord_s, 1.0, 5e-3);  // 2-mode Ritz vs exact alpha, as spinning_beam_test
  EXPECT_NEAR(stiff[1] / flap_s, 1.0, 5e-3);
  EXPECT_NEAR(conv[0] / chord_c, 1.0, 1e-3);
  EXPECT_NEAR(conv[1] / w0f, 1.0, 1e-3);
  EXPECT_GT(stiff[0], conv[0] * 1.5);  // the two formulations really differ
  // --conventional is a MODEL option
  std::string out;
  EXPECT_EQ(RunCli("eig --ss " + SourcePath("tests/validation/linear/data/two_mass") + " --conventional", &out), 1);
  EXPECT_NE(out.find("--conventional"), std::string::npos) << out;
}

const double m1 = 2.0, m2 = 1.0, c = 0.4, k = 3.0;  // tests/validation/linear/data/two_mass_*

TEST(LinearOptions, EigTimeConstantAndDampingColumns) {
  std::string out;
  ASSERT_EQ(RunCli("eig --ss " + SourcePath("tests/validation/linear/data/two_mass"), &out), 0) << out;
  std::string header;
  const std::vector<std::vector<double>> rows = CsvRows(out, &header);
  EXPECT_EQ(header, "re,im,wn_rad_s,freq_Hz,zeta,tau_s");
  // flexible pair: s^2 + 2 zeta wp s + wp^2, Re(s) = -zeta wp = -c (m1+m2)/(2 m1 m2)
  const double sigma = c * (m1 + m2) / (2 * m1 * m2);
  const double wp = std::sqrt(k * (m1 + m2) / (m1 * m2));
  int flexible = 0;
  for (const std::vector<double>& r : rows) {
    ASSERT_EQ(r.size(), 6u);
    if (std::abs(r[1]) < 1e-6) continue;
    ++flexible;
    EXPECT_NEAR(r[5], 1.0 / sigma, 1e-13);
    EXPECT_NEAR(r[4], sigma / wp, 1e-14);
  }
  EXPECT_EQ(flexible, 2);
  // An exactly zero eigenvalue: zeta and tau empty, not -1 / inf. A = [[0, 1], [0, -2]].
  const std::string p = ScratchPath("linear_options_zero");
  std::ofstream(p + "_A.txt") << "0 1\n0 -2\n";
  std::ofstream(p + "_B.txt") << "0\n1\n";
  std::ofstream(p + "_C.txt") << "1 0\n";
  ASSERT_EQ(RunCli("eig --ss " + p, &out), 0) << out;
  const std::vector<std::vector<double>> zr = CsvRows(out);
  ASSERT_EQ(zr.size(), 2u) << out;
  EXPECT_EQ(zr[0][2], 0.0) << out;  // exactly isolated (a zero column of A)
  EXPECT_TRUE(std::isnan(zr[0][4]) && std::isnan(zr[0][5])) << out;
  EXPECT_NEAR(zr[1][0], -2.0, 1e-15);
  EXPECT_NEAR(zr[1][4], 1.0, 1e-15);
  EXPECT_NEAR(zr[1][5], 0.5, 1e-15);
}

TEST(LinearOptions, TfBodeFormFactorsOfTwoMass) {
  const std::string prefix = SourcePath("tests/validation/linear/data/two_mass");
  const std::string json = ScratchPath("linear_options_tf.json");
  std::string out;
  ASSERT_EQ(RunCli("tf --ss " + prefix + " --input F1 --output x1 --out " + json, &out), 0) << out;
  YAML::Node j = YAML::LoadFile(json)["bode_form"];
  const double K = 1.0 / (m1 + m2);
  const double wz = std::sqrt(k / m2), zz = c / m2 / (2 * wz);
  const double wp = std::sqrt(k * (m1 + m2) / (m1 * m2)), zp = c * (m1 + m2) / (m1 * m2) / (2 * wp);
  std::printf("x1/F1: K %.15g (%.15g), zeros wn %.15g zeta %.15g (%.15g %.15g), poles wn %.15g zeta "
              "%.15g (%.15g %.15g); %s\n",
              j["gain"].as<double>(), K, j["numerator"][0]["wn_rad_s"].as<double>(),
              j["numerator"][0]["zeta"].as<double>(), wz, zz, j["denominator"][0]["wn_rad_s"].as<double>(),
              j["denominator"][0]["zeta"].as<double>(), wp, zp, j["text"].as<std::string>().c_str());
  EXPECT_NEAR(j["gain"].as<double>(), K, 1e-14);
  EXPECT_EQ(j["origin_poles"].as<int>(), 2);
  EXPECT_EQ(j["origin_zeros"].as<int>(), 0);
  ASSERT_EQ(j["numerator"].size(), 1u);
  ASSERT_EQ(j["denominator"].size(), 1u);
  EXPECT_EQ(j["numerator"][0]["order"].as<int>(), 2);
  EXPECT_NEAR(j["numerator"][0]["wn_rad_s"].as<double>(), wz, 1e-13);
  EXPECT_NEAR(j["numerator"][0]["zeta"].as<double>(), zz, 1e-13);
  EXPECT_EQ(j["denominator"][0]["order"].as<int>(), 2);
  EXPECT_NEAR(j["denominator"][0]["wn_rad_s"].as<double>(), wp, 1e-13);
  EXPECT_NEAR(j["denominator"][0]["zeta"].as<double>(), zp, 1e-13);
  // x2/F1: first-order lead (1 + (c/k) s)
  ASSERT_EQ(RunCli("tf --ss " + prefix + " --input F1 --output x2 --out " + json, &out), 0) << out;
  j = YAML::LoadFile(json)["bode_form"];
  EXPECT_NEAR(j["gain"].as<double>(), K, 1e-14);
  ASSERT_EQ(j["numerator"].size(), 1u);
  EXPECT_EQ(j["numerator"][0]["order"].as<int>(), 1);
  EXPECT_NEAR(j["numerator"][0]["tau_s"].as<double>(), c / k, 1e-14);
  EXPECT_NEAR(j["numerator"][0]["corner_rad_s"].as<double>(), k / c, 1e-12);
  // x2_dot/F1 = s (c s + k)/Delta: the differentiator is counted, not listed as a factor
  ASSERT_EQ(RunCli("tf --ss " + prefix + " --input F1 --output x2_dot --out " + json, &out), 0) << out;
  j = YAML::LoadFile(json)["bode_form"];
  EXPECT_EQ(j["origin_zeros"].as<int>(), 1);
  EXPECT_EQ(j["origin_poles"].as<int>(), 2);
}

TEST(LinearOptions, LsimInitialPerturbationFreeResponse) {
  const double w = 2.0, zeta = 0.1, x0 = 1.0, v0 = 0.5;
  const std::string p = ScratchPath("linear_options_osc");
  std::ofstream(p + "_A.txt") << "0 1\n" << -w * w << " " << -2 * zeta * w << "\n";
  std::ofstream(p + "_B.txt") << "0\n1\n";
  std::ofstream(p + "_C.txt") << "1 0\n";
  const double sigma = zeta * w, wd = w * std::sqrt(1 - zeta * zeta);
  auto check = [&](const std::string& x0_file, double a, double b, const char* what) {
    std::string out;
    ASSERT_EQ(RunCli("lsim --ss " + p + " --amplitude 0 --t-final 5 --dt 0.01 --x0 " + x0_file, &out), 0) << out;
    double worst = 0.0;
    int n = 0;
    for (const std::vector<double>& r : CsvRows(out)) {
      const double t = r[0];
      const double y = std::exp(-sigma * t) * (a * std::cos(wd * t) + (b + sigma * a) / wd * std::sin(wd * t));
      worst = std::max(worst, std::abs(r[2] - y));
      ++n;
    }
    std::printf("lsim --x0 (%s): %d samples, max |y - closed form| = %.3g\n", what, n, worst);
    EXPECT_EQ(n, 501);
    EXPECT_LT(worst, 1e-12);
  };
  std::ofstream(p + "_x0.txt") << "# x1 x2\n" << x0 << "\n" << v0 << "\n";
  check(p + "_x0.txt", x0, v0, "list");
  std::ofstream(p + "_x0_named.csv") << "x2\n" << v0 << "\n";
  check(p + "_x0_named.csv", 0.0, v0, "named");
  // wrong length, unknown name: clear errors
  std::string out;
  std::ofstream(p + "_x0_bad.txt") << "1 2 3\n";
  EXPECT_EQ(RunCli("lsim --ss " + p + " --x0 " + p + "_x0_bad.txt", &out), 1);
  EXPECT_NE(out.find("has 3 numbers; the linear system has 2 states (x1, x2)"), std::string::npos) << out;
  std::ofstream(p + "_x0_bad.csv") << "x1,speed\n1,2\n";
  EXPECT_EQ(RunCli("lsim --ss " + p + " --x0 " + p + "_x0_bad.csv", &out), 1);
  EXPECT_NE(out.find("'speed' is not a state"), std::string::npos) << out;
}

}  // namespace
}  // namespace flexdyn::test
