// Validation: the report's two-mass spring-dashpot example (CR-144020 p. III-17), all eight
// force-to-state channels against the closed form
//   Delta(s) = s^2 (m1 m2 s^2 + c (m1 + m2) s + k (m1 + m2))
//   X1/F1 = (m2 s^2 + c s + k)/Delta   X2/F1 = X1/F2 = (c s + k)/Delta   X2/F2 = (m1 s^2 + c s + k)/Delta
//   velocities: one more factor s in the numerator.
// The null-pivot channel X1/F1 is also run through the report's augmented determinant, and the
// committed file tests/validation/linear/data/two_mass_* through the real CLI.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <sstream>

#include "core/linear/augmented_determinant.h"
#include "core/linear/transfer_function.h"
#include "test_paths.h"
#include "unit/linear/linear_test_util.h"

namespace flexdyn::linear {
namespace {

using test::cd;

const double m1 = 2.0, m2 = 1.0, c = 0.4, k = 3.0;  // as in data/two_mass_*.txt

struct Expected {
  int input, output;           // 0-based: inputs F1, F2; outputs x1_dot, x2_dot, x1, x2
  Eigen::VectorXcd zeros;
  double root_gain;
  int relative_degree;
};

std::vector<Expected> ClosedForm() {
  const Eigen::VectorXcd z11 = test::QuadraticRoots(m2, c, k);
  const Eigen::VectorXcd z22 = test::QuadraticRoots(m1, c, k);
  const Eigen::VectorXcd z12 = test::Roots({-k / c});
  auto with_origin = [](const Eigen::VectorXcd& z) {
    Eigen::VectorXcd v(z.size() + 1);
    v << 0.0, z;
    return v;
  };
  return {
      {0, 2, z11, 1 / m1, 2},               {0, 0, with_origin(z11), 1 / m1, 1},
      {0, 3, z12, c / (m1 * m2), 3},        {0, 1, with_origin(z12), c / (m1 * m2), 2},
      {1, 2, z12, c / (m1 * m2), 3},        {1, 0, with_origin(z12), c / (m1 * m2), 2},
      {1, 3, z22, 1 / m2, 2},               {1, 1, with_origin(z22), 1 / m2, 1},
  };
}

TEST(TwoMass, PolesZerosGainsClosedForm) {
  const StateSpace sys = test::MakeTwoMass(m1, m2, c, k);
  const Eigen::VectorXcd p_flex = test::QuadraticRoots(m1 * m2, c * (m1 + m2), k * (m1 + m2));
  const Eigen::VectorXcd poles = test::Roots({0.0, 0.0, p_flex(0), p_flex(1)});
  for (const Expected& e : ClosedForm()) {
    const TransferFunction tf = CalcTransferFunction(SelectChannel(sys, e.input, e.output));
    const std::string ch = sys.output_names[static_cast<size_t>(e.output)] + "/" + sys.input_names[static_cast<size_t>(e.input)];
    // the free-free rigid-body pair is not structurally isolated here: |p| ~ 1e-16, not exact
    EXPECT_LT(test::RootSetDistance(tf.poles, poles), 1e-14) << ch;
    EXPECT_LT(test::RootSetDistance(tf.zeros, e.zeros), 1e-13) << ch;
    EXPECT_NEAR(tf.root_gain, e.root_gain, 1e-14 * e.root_gain) << ch;
    EXPECT_EQ(tf.relative_degree, e.relative_degree) << ch;
    EXPECT_EQ(tf.num_origin_poles, 2) << ch;
  }
}

TEST(TwoMass, ReportAugmentedDeterminantNullPivotX1F1) {
  // p. III-17: x1/F1 has the null pivot (b_3 = 0), x1_dot/F1 the pivot 1/m1; both through
  // III-39..III-48 against the closed form.
  // Relative degree 3 (x2/F1, x1/F2) leaves a double root p = 0 in III-42, which round-off splits
  // to ~sqrt(eps) = 1.5e-8: the infinite-root threshold must then be 1e-6, not the default 1e-9
  // (the weakness that keeps this method out of production, see zeros.h).
  const StateSpace sys = test::MakeTwoMass(m1, m2, c, k);
  for (const Expected& e : ClosedForm()) {
    const AugmentedDeterminantZeros ad =
        CalcAugmentedDeterminantZeros(sys.A, sys.B.col(e.input), e.output, 0.0, 1e-6);
    EXPECT_EQ(ad.null_pivot, sys.B(e.output, e.input) == 0.0);
    EXPECT_LT(test::RootSetDistance(ad.zeros, e.zeros), 1e-12) << e.output << "/" << e.input;
    EXPECT_NEAR(ad.root_gain, e.root_gain, 1e-12 * e.root_gain);
  }
}

TEST(TwoMass, CliOnCommittedFiles) {
  std::string out;
  const std::string prefix = test::SourcePath("tests/validation/linear/data/two_mass");
  ASSERT_EQ(test::RunCli("tf --ss " + prefix + " --input F1 --output x1", &out), 0) << out;
  const YAML::Node j = YAML::Load(out);
  EXPECT_EQ(j["relative_degree"].as<int>(), 2);
  EXPECT_NEAR(j["root_gain"].as<double>(), 1 / m1, 1e-15);
  EXPECT_NEAR(j["bode_gain"].as<double>(), (1 / m1) * (k / m2) / (k * (m1 + m2) / (m1 * m2)), 1e-14);
  ASSERT_EQ(j["zeros"].size(), 2u);
  Eigen::VectorXcd z(2);
  for (int i = 0; i < 2; ++i) z(i) = cd(j["zeros"][i]["re"].as<double>(), j["zeros"][i]["im"].as<double>());
  EXPECT_LT(test::RootSetDistance(z, test::QuadraticRoots(m2, c, k)), 1e-13);
  // by 1-based index, same answer
  std::string out2;
  ASSERT_EQ(test::RunCli("tf --ss " + prefix + " --input 1 --output 3", &out2), 0) << out2;
  EXPECT_EQ(YAML::Load(out2)["root_gain"].as<double>(), j["root_gain"].as<double>());
  // eig: rigid-body pair and the flexible pair, CSV re,im,wn_rad_s,freq_Hz,zeta,tau_s
  ASSERT_EQ(test::RunCli("eig --ss " + prefix, &out), 0) << out;
  EXPECT_EQ(out.substr(0, out.find('\n')), "re,im,wn_rad_s,freq_Hz,zeta,tau_s");
  const Eigen::VectorXcd pf = test::QuadraticRoots(m1 * m2, c * (m1 + m2), k * (m1 + m2));
  std::istringstream csv(out);
  std::string line;
  std::getline(csv, line);
  int rows = 0, flexible = 0;
  while (std::getline(csv, line)) {
    double re, im, wn, hz, zeta;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf", &re, &im, &wn, &hz, &zeta), 5) << line;
    ++rows;
    if (wn > 1e-6) {
      ++flexible;
      EXPECT_NEAR(wn, std::abs(pf(0)), 1e-14);
      EXPECT_NEAR(zeta, -pf(0).real() / std::abs(pf(0)), 1e-14);
      EXPECT_NEAR(hz, wn / (2 * M_PI), 1e-15);
    }
  }
  EXPECT_EQ(rows, 4);
  EXPECT_EQ(flexible, 2);
}

}  // namespace
}  // namespace flexdyn::linear
