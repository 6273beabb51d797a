// Mode shapes of a linearized FE cantilever mapped back onto its nodes (core/linear/mode_deformation.cc).
//
// Reference: the Euler-Bernoulli clamped-free beam (Blevins, Formulas for Natural Frequency and
// Mode Shape, 1979, table 8-1): omega_1 = (beta_1 L)^2 sqrt(EI / (mu L^4)), beta_1 L = 1.87510407,
//   phi(x) = cosh(b x) - cos(b x) - s (sinh(b x) - sin(b x)),
//   s = (cosh(b L) + cos(b L)) / (sinh(b L) + sin(b L)),
// for the boom of samples/data/appendage_boom (L = 3 m, mu = 0.8 kg/m, EI_y = 300 N m^2: bending
// along z is the softest). The 12 cubic elements reproduce the first mode shape at the nodes to
// ~1e-9 of the tip deflection (the frequency to 4e-7); tolerances 1e-7 (shape) and 1e-6 (slope).
// Components other than w and r_y come only from the round-off of the linearization (~1e-10).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>

#include "core/io/model_file.h"
#include "core/linear/eigen_analysis.h"
#include "core/linear/mode_deformation.h"
#include "core/linear/model_linearization.h"
#include "core/model/model.h"
#include "unit/compile_text.h"
#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

TEST(ModeDeformation, ClampedBoomFirstModeIsTheEulerBernoulliShape) {
  const std::string path = ScratchPath("clamped_boom_modes.yaml");
  std::ofstream(path) << "flexdyn_model: 1\nname: clamped_boom\nbodies:\n  - name: boom\n"
                      << AppendageBoomFlexible()
                      << "hinges:\n  - {name: root, p: {body: inertial}, q: {body: boom}, type: fixed}\n";
  // The side files are named relative to the model file, so the text goes through a file.
  Diagnostics diags;
  const std::shared_ptr<const Model> model = CompileModelFile(path, &diags);
  ASSERT_TRUE(model) << diags.FormatAll();
  linear::OperatingPointRequest request;
  request.model = model;
  linear::StateSpace sys;
  ASSERT_TRUE(linear::LinearizeModel(request, nullptr, &sys, nullptr, &diags)) << diags.FormatAll();

  const std::vector<linear::Mode> modes = linear::CalcModes(sys);
  ASSERT_EQ(modes.size(), 12u);  // six modes, undamped: +-j omega
  const linear::Mode& first = modes.front();
  const double L = 3.0, beta = 1.87510407 / L;
  const double omega_ref = std::pow(1.87510407, 2) * std::sqrt(300.0 / (0.8 * std::pow(L, 4)));
  std::printf("mode deformation: first bending mode %.8f rad/s (Euler-Bernoulli %.8f)\n",
              std::abs(first.eigenvalue), omega_ref);
  EXPECT_NEAR(std::abs(first.eigenvalue), omega_ref, 1e-5 * omega_ref);

  const std::vector<linear::BodyModeDeformation> shapes =
      linear::CalcModeDeformations(*model, first, sys.state_names);
  ASSERT_EQ(shapes.size(), 1u);
  const linear::BodyModeDeformation& boom = shapes[0];
  EXPECT_EQ(boom.body_name, "boom");
  ASSERT_EQ(boom.node_displacements.rows(), 13);
  ASSERT_EQ(boom.node_positions_B.rows(), 13);
  const int tip = 12;
  const std::complex<double> w_tip = boom.node_displacements(tip, 2);
  ASSERT_GT(std::abs(w_tip), 0.0);
  auto phi = [&](double x) {
    const double s = (std::cosh(beta * L) + std::cos(beta * L)) / (std::sinh(beta * L) + std::sin(beta * L));
    return std::cosh(beta * x) - std::cos(beta * x) - s * (std::sinh(beta * x) - std::sin(beta * x));
  };
  auto phi_slope = [&](double x) {
    const double s = (std::cosh(beta * L) + std::cos(beta * L)) / (std::sinh(beta * L) + std::sin(beta * L));
    return beta * (std::sinh(beta * x) + std::sin(beta * x) - s * (std::cosh(beta * x) - std::cos(beta * x)));
  };
  double worst_w = 0.0, worst_slope = 0.0, worst_other = 0.0;
  for (int node = 0; node < 13; ++node) {
    const double x = boom.node_positions_B(node, 0);
    const std::complex<double> ratio = boom.node_displacements(node, 2) / w_tip;
    worst_w = std::max(worst_w, std::abs(ratio - phi(x) / phi(L)));
    // Bending along z turns the section about -y: r_y = -dw/dx.
    const std::complex<double> slope = boom.node_displacements(node, 4) / w_tip;
    worst_slope = std::max(worst_slope, std::abs(slope + phi_slope(x) / phi(L)) * L);
    for (int c : {0, 1, 3, 5})
      worst_other = std::max(worst_other, std::abs(boom.node_displacements(node, c) / w_tip));
  }
  std::printf("mode deformation: node shape vs Euler-Bernoulli %.2e, slope %.2e, other "
              "components %.2e (of the tip deflection)\n", worst_w, worst_slope, worst_other);
  EXPECT_LT(worst_w, 1e-7);
  EXPECT_LT(worst_slope, 1e-6);
  EXPECT_LT(worst_other, 1e-8);
  // The modal amplitudes are the eigenvector's entries on body.boom.xi1..6.
  EXPECT_EQ(boom.xi.size(), 6);

  // The CLI writes the same shape: `eig MODEL --deformations FILE`, row (mode 1, tip node, z).
  const std::string csv = ScratchPath("clamped_boom_deformations.csv");
  std::string output;
  ASSERT_EQ(RunCli("eig " + path + " --deformations " + csv, &output), 0) << output;
  std::ifstream in(csv);
  std::string line, header;
  std::getline(in, header);
  EXPECT_EQ(header, "mode,body,node,x_m,y_m,z_m,component,re,im");
  int rows = 0;
  bool found_tip = false;
  while (std::getline(in, line)) {
    ++rows;
    if (line.rfind("1,boom,12,3,0,0,z,", 0) == 0) {
      found_tip = true;
      const std::string values = line.substr(std::string("1,boom,12,3,0,0,z,").size());
      const double re = std::stod(values.substr(0, values.find(',')));
      const double im = std::stod(values.substr(values.find(',') + 1));
      EXPECT_NEAR(re, w_tip.real(), 1e-12 + 1e-9 * std::abs(w_tip));
      EXPECT_NEAR(im, w_tip.imag(), 1e-12 + 1e-9 * std::abs(w_tip));
    }
  }
  EXPECT_TRUE(found_tip);
  EXPECT_EQ(rows, 12 * (6 + 13 * 6));  // per mode: 6 modal rows and 13 nodes x 6 components
}

}  // namespace
}  // namespace flexdyn::test
