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
#include "validation/model/clamped_beam_model.h"

namespace flexdyn::test {
namespace {

constexpr double kL = 2.0, kMu = 3.0, kEIz = 400.0, kEIy = 6400.0;

std::string MakeModel(const std::string& name, const std::string& modes) {
  return WriteClampedBeamModel(name, {kL, kMu, kEIy, kEIz, 20, 6, false}, modes,
                               "      damping: {ratios: [0.01, 0.02, 0.03, 0.04, 0.05, 0.06]}\n");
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

// ---------------------------------------------------------------------------------------------
// `modes: [1, 3, 4]` on a body given by modal_integrals of 4 modes: the listed columns of a and
// d0, rows/columns of e, the blocks b_j and c_jk (index j*N+k) of those modes, and the per-mode
// entries of the flexible section given for all 4 modes. Reference: the same body written by
// hand with only the integrals of modes 1, 3, 4 and `modes: 3` (the test's own selection, from
// the formulas below): the two must read to the same spec and run to the same results.

// Entries of the 4-mode integrals, mode numbers 1-based. Small against the 10 kg body, so the
// mass matrix stays positive definite; every entry depends on its mode numbers so that a wrong
// pick shows.
double A(int r, int j) { return 0.05 * (r + 1) + 0.11 * j; }
double D0(int r, int j) { return 0.03 * (r + 2) - 0.07 * j; }
double E(int i, int j) { return i == j ? 1.0 + 0.1 * i : 0.02 * (i + j); }
double B(int j, int r, int c) { return 0.001 * (j + 3 * r + 5 * c); }
double C(int j, int k, int r, int c) { return 0.0005 * (j + 2 * k) * (r == c ? 2.0 : 0.5 + 0.1 * (r - c)); }

std::string Row(const std::vector<double>& v) {
  std::ostringstream s;
  s.precision(17);
  s << "[";
  for (size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  return s.str() + "]";
}

// The model text with the integrals of the modes `numbers` (1-based), `modes: <modes_field>`, and
// the flexible section's per-mode entries for the modes `section_numbers`.
std::string IntegralsModel(const std::string& modes_field, const std::vector<int>& numbers,
                           const std::vector<int>& section_numbers) {
  auto matrix3n = [&](double (*f)(int, int)) {
    std::string m = "[";
    for (int r = 0; r < 3; ++r) {
      std::vector<double> row;
      for (int j : numbers) row.push_back(f(r, j));
      m += (r ? ", " : "") + Row(row);
    }
    return m + "]";
  };
  auto block = [&](auto entry) {
    std::string m = "[";
    for (int r = 0; r < 3; ++r) {
      std::vector<double> row;
      for (int c = 0; c < 3; ++c) row.push_back(entry(r, c));
      m += (r ? ", " : "") + Row(row);
    }
    return m + "]";
  };
  auto nxn = [&](const std::vector<int>& ks, auto entry) {
    std::string m = "[";
    for (size_t i = 0; i < ks.size(); ++i) {
      std::vector<double> row;
      for (int k : ks) row.push_back(entry(ks[i], k));
      m += (i ? ", " : "") + Row(row);
    }
    return m + "]";
  };
  std::string e = nxn(numbers, E);
  std::string b = "[", c = "[";
  for (size_t i = 0; i < numbers.size(); ++i) {
    b += (i ? ", " : "") + block([&](int r, int cc) { return B(numbers[i], r, cc); });
    for (size_t k = 0; k < numbers.size(); ++k)
      c += (i || k ? ", " : "") + block([&](int r, int cc) { return C(numbers[i], numbers[k], r, cc); });
  }
  b += "]";
  c += "]";
  std::vector<double> k_diag, diag, xi;
  for (int k : section_numbers) {
    k_diag.push_back(5.0 * k * k + 1.0);
    diag.push_back(0.01 * k);
    xi.push_back(0.02 / k);
  }
  const std::string w_xx = nxn(section_numbers, [](int i, int k) { return i == k ? 0.3 * i : 0.01 * (i + k); });
  return "flexdyn_model: 1\nname: integrals_list\nsimulation: {t_end: 1 s, output_step: 0.05 s, rtol: 1e-10, atol: 1e-12}\n"
         "bodies:\n"
         "  - {name: hub, mass: 50 kg, inertia: {xx: 20, yy: 20, zz: 20}}\n"
         "  - name: boom\n    mass: 10 kg\n    center_of_mass: [1, 0, 0]\n"
         "    inertia: {xx: 0.1, yy: 13.3, zz: 13.3}\n"
         "    flexible:\n      modes: " + modes_field + "\n"
         "      modal_integrals:\n        a: " + matrix3n(A) + "\n        d0: " + matrix3n(D0) +
         "\n        e: " + e + "\n        b: " + b + "\n        c: " + c + "\n"
         "      stiffness: {diagonal: " + Row(k_diag) + "}\n"
         "      damping: {diagonal: " + Row(diag) + "}\n"
         "      geometric_stiffness: {W_xx: " + w_xx + "}\n"
         "      initial: {xi: " + Row(xi) + "}\n"
         "hinges:\n"
         "  - {name: spin, p: {body: inertial}, q: {body: hub}, type: revolute, axis: 3,"
         " coordinates: {theta3: {rate: 0.3}}}\n"
         "  - {name: root, p: {body: hub, position: [0.5, 0, 0]}, q: {body: boom}, type: fixed}\n";
}

std::string WriteScratch(const std::string& name, const std::string& text) {
  const std::string path = ScratchPath(name);
  std::ofstream(path) << text;
  return path;
}

TEST(ModesList, SelectsTheListedModalIntegrals) {
  const std::vector<int> all = {1, 2, 3, 4}, chosen = {1, 3, 4};
  const std::string listed = WriteScratch("integrals_list.yaml", IntegralsModel("[1, 3, 4]", all, all));
  const std::string reference = WriteScratch("integrals_ref.yaml", IntegralsModel("3", chosen, chosen));
  // the writer's form: the list, and the matrices of the listed modes only
  const std::string written = WriteScratch("integrals_written.yaml", IntegralsModel("[1, 3, 4]", chosen, chosen));
  Diagnostics d1, d2, d3;
  const ModelSpec a = io::ReadModelFile(listed, &d1);
  const ModelSpec r = io::ReadModelFile(reference, &d2);
  const ModelSpec w = io::ReadModelFile(written, &d3);
  ASSERT_FALSE(d1.has_errors()) << d1.FormatAll();
  ASSERT_FALSE(d2.has_errors()) << d2.FormatAll();
  ASSERT_FALSE(d3.has_errors()) << d3.FormatAll();
  for (const ModelSpec* spec : {&a, &w}) {
    const FlexibleSpec& f = *spec->bodies[1].flexible;
    const FlexibleSpec& g = *r.bodies[1].flexible;
    EXPECT_EQ(f.num_modes, 3);
    EXPECT_EQ(f.mode_numbers, chosen);
    EXPECT_EQ(f.integrals.a, g.integrals.a);
    EXPECT_EQ(f.integrals.d0, g.integrals.d0);
    EXPECT_EQ(f.integrals.e, g.integrals.e);
    ASSERT_EQ(f.integrals.b.size(), 3u);
    ASSERT_EQ(f.integrals.c.size(), 9u);
    for (size_t k = 0; k < 3; ++k) EXPECT_EQ(f.integrals.b[k], g.integrals.b[k]) << k;
    for (size_t k = 0; k < 9; ++k) EXPECT_EQ(f.integrals.c[k], g.integrals.c[k]) << k;
    EXPECT_EQ(f.stiffness, g.stiffness);
    EXPECT_EQ(f.damping, g.damping);
    EXPECT_EQ(f.xi0, g.xi0);
    ASSERT_FALSE(f.geometric_stiffness.cases.empty());
    EXPECT_EQ(f.geometric_stiffness.cases[0], g.geometric_stiffness.cases[0]);
  }
  // The same run, row for row (the models are identical after reading).
  std::string out_a, out_r;
  const std::string csv_a = ScratchPath("integrals_list.csv"), csv_r = ScratchPath("integrals_ref.csv");
  ASSERT_EQ(RunCli("simulate " + listed + " --out " + csv_a, &out_a), 0) << out_a;
  ASSERT_EQ(RunCli("simulate " + reference + " --out " + csv_r, &out_r), 0) << out_r;
  std::ifstream fa(csv_a), fr(csv_r);
  std::stringstream sa, sr;
  sa << fa.rdbuf();
  sr << fr.rdbuf();
  EXPECT_GT(sa.str().size(), 1000u);
  EXPECT_EQ(sa.str(), sr.str());
  ASSERT_EQ(RunCli("eig " + listed, &out_a), 0) << out_a;
  ASSERT_EQ(RunCli("eig " + reference, &out_r), 0) << out_r;
  EXPECT_EQ(out_a, out_r);
  // Written back: the list and the three modes' integrals; read again, the same.
  const std::string text = io::FormatModelText(a);
  EXPECT_NE(text.find("modes: [1, 3, 4]"), std::string::npos) << text;
  Diagnostics d4;
  const ModelSpec back = io::ReadModelText(text, listed, &d4);
  ASSERT_FALSE(d4.has_errors()) << d4.FormatAll();
  EXPECT_EQ(back.bodies[1].flexible->mode_numbers, chosen);
  EXPECT_EQ(back.bodies[1].flexible->integrals.a, r.bodies[1].flexible->integrals.a);
  EXPECT_EQ(back.bodies[1].flexible->integrals.e, r.bodies[1].flexible->integrals.e);
  // A listed mode beyond the integrals: a clear error.
  std::string out;
  EXPECT_NE(RunCli("validate " + WriteScratch("integrals_bad.yaml", IntegralsModel("[1, 5]", all, all)), &out), 0);
  EXPECT_NE(out.find("modes lists mode 5 but a has only 4 columns"), std::string::npos) << out;
}

}  // namespace
}  // namespace flexdyn::test
