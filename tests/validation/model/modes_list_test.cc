// `modes: [k1, k2, ...]` on a finite-element body: exactly the listed clamped modes are kept.
// Reference: the Euler-Bernoulli clamped-free frequencies beta_r^2 sqrt(EI / mu L^4),
// beta_r L = 1.8751, 4.6941, 7.8548 (Blevins table 8-1), of a uniform beam whose bending about z
// (EI_z, motion along y) is 4x softer than about y, so that make-beam's modes 1, 3, 4 are the first
// three y-bending modes and 2, 5 the z-bending ones. The stiffness matrix and the damping ratios
// are given for all 6 mode-shape columns; eig must see the ratios of the chosen modes only. The
// spec written back (FormatModelText) keeps the list and reads back to the same modes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/io/model_file.h"
#include "test_paths.h"

namespace flexdyn::test {
namespace {

constexpr double kL = 2.0, kMu = 3.0, kEIz = 400.0, kEIy = 6400.0;

std::string MakeModel(const std::string& name, const std::string& modes) {
  const std::string dir = ScratchPath(name);
  std::string out;
  char args[512];
  std::snprintf(args, sizeof(args),
                "make-beam --length %g --mass-per-length %g --EA 1e9 --EI-y %g --EI-z %g --GJ 1e4 "
                "--polar-inertia 1e-3 --elements 20 --modes 6 --out-dir %s",
                kL, kMu, kEIy, kEIz, dir.c_str());
  EXPECT_EQ(RunCli(args, &out), 0) << out;
  const std::string model = ScratchPath(name + ".yaml");
  std::ofstream(model) << "flexdyn_model: 1\nname: " << name << "\nbodies:\n  - name: beam\n    flexible:\n"
                       << "      modes: " << modes << "\n      finite_element:\n"
                       << "        nodes: {file: " << dir << "/nodes.txt}\n"
                       << "        mass_matrix: {file: " << dir << "/mass.txt}\n"
                       << "        mode_shapes: {file: " << dir << "/modes.txt}\n"
                       << "        dof_order: node\n        root_node: 0\n"
                       << "      stiffness: {matrix: {file: " << dir << "/stiffness.txt}}\n"
                       << "      damping: {ratios: [0.01, 0.02, 0.03, 0.04, 0.05, 0.06]}\n"
                       << "hinges:\n  - name: root\n    p: {body: inertial}\n    q: {body: beam, fe_node: 0}\n"
                       << "    type: fixed\n";
  return model;
}

struct Root {
  double wn, zeta;
};

std::vector<Root> Eig(const std::string& model) {
  std::string out;
  EXPECT_EQ(RunCli("eig " + model, &out), 0) << out;
  std::vector<Root> roots;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    double re, im, wn, hz, zeta;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf", &re, &im, &wn, &hz, &zeta) == 5 && im > 0)
      roots.push_back({wn, zeta});
  }
  std::sort(roots.begin(), roots.end(), [](const Root& a, const Root& b) { return a.wn < b.wn; });
  return roots;
}

TEST(ModesList, KeepsExactlyTheListedModes) {
  const std::string model = MakeModel("modes_list", "[1, 3, 4]");
  const std::vector<Root> roots = Eig(model);
  ASSERT_EQ(roots.size(), 3u);
  const double betaL[3] = {1.8751040687, 4.6940911330, 7.8547574382};
  const double zeta[3] = {0.01, 0.03, 0.04};
  for (int k = 0; k < 3; ++k) {
    const double exact = betaL[k] * betaL[k] * std::sqrt(kEIz / (kMu * std::pow(kL, 4)));
    std::printf("modes [1, 3, 4]: root %d wn %.8f rad/s (Euler-Bernoulli %.8f), zeta %.6f (%.2f)\n", k + 1,
                roots[static_cast<size_t>(k)].wn, exact, roots[static_cast<size_t>(k)].zeta, zeta[k]);
    EXPECT_NEAR(roots[static_cast<size_t>(k)].wn / exact, 1.0, 1e-4) << k;
    EXPECT_NEAR(roots[static_cast<size_t>(k)].zeta, zeta[k], 1e-9) << k;
  }
  // the z-bending mode 2 (4x stiffer: twice the frequency of y-bending 1) is gone
  const double z1 = betaL[0] * betaL[0] * std::sqrt(kEIy / (kMu * std::pow(kL, 4)));
  for (const Root& r : roots) EXPECT_GT(std::abs(r.wn / z1 - 1.0), 0.05);

  // written back with the list; read again: the same three modes
  Diagnostics diags;
  const ModelSpec spec = io::ReadModelFile(model, &diags);
  ASSERT_FALSE(diags.has_errors()) << diags.FormatAll();
  ASSERT_TRUE(spec.bodies[0].flexible.has_value());
  EXPECT_EQ(spec.bodies[0].flexible->mode_numbers, (std::vector<int>{1, 3, 4}));
  EXPECT_EQ(spec.bodies[0].flexible->fe.mode_shapes.cols(), 3);
  const std::string text = io::FormatModelText(spec);
  EXPECT_NE(text.find("modes: [1, 3, 4]"), std::string::npos);
  Diagnostics diags2;
  const ModelSpec back = io::ReadModelText(text, model, &diags2);
  ASSERT_FALSE(diags2.has_errors()) << diags2.FormatAll();
  EXPECT_EQ(back.bodies[0].flexible->mode_numbers, (std::vector<int>{1, 3, 4}));
  EXPECT_EQ(back.bodies[0].flexible->fe.mode_shapes, spec.bodies[0].flexible->fe.mode_shapes);
  EXPECT_EQ(back.bodies[0].flexible->stiffness, spec.bodies[0].flexible->stiffness);
  EXPECT_EQ(back.bodies[0].flexible->damping, spec.bodies[0].flexible->damping);

  // bad lists: clear errors
  std::string out;
  EXPECT_NE(RunCli("validate " + MakeModel("modes_list_bad", "[1, 7]"), &out), 0);
  EXPECT_NE(out.find("modes lists mode 7 but mode_shapes has only 6 columns"), std::string::npos) << out;
  EXPECT_NE(RunCli("validate " + MakeModel("modes_list_order", "[3, 1]"), &out), 0);
  EXPECT_NE(out.find("1-based and increasing"), std::string::npos) << out;
}

}  // namespace
}  // namespace flexdyn::test
