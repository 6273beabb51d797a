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
// modal_translation h and modal_rotation sigma of the tip point on the boom (row r, mode j)
double H(int r, int j) { return 0.01 * (r + 1) * j - 0.004 * j * j; }
double S(int r, int j) { return 0.003 * (2 - r) + 0.002 * j; }

std::string Row(const std::vector<double>& v) {
  std::ostringstream s;
  s.precision(17);
  s << "[";
  for (size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  return s.str() + "]";
}

// The model text with the integrals of the modes `numbers` (1-based), `modes: <modes_field>`, and
// the flexible section's per-mode entries for the modes `section_numbers`. With `point_numbers`
// a tip mass is fixed to the boom at [2, 0, 0], its hinge point p on the boom given
// modal_translation and modal_rotation for those modes (columns).
std::string IntegralsModel(const std::string& modes_field, const std::vector<int>& numbers,
                           const std::vector<int>& section_numbers,
                           const std::vector<int>& point_numbers = {}) {
  auto columns = [&](const std::vector<int>& ks, double (*f)(int, int)) {
    std::string m = "[";
    for (int r = 0; r < 3; ++r) {
      std::vector<double> row;
      for (int j : ks) row.push_back(f(r, j));
      m += (r ? ", " : "") + Row(row);
    }
    return m + "]";
  };
  auto matrix3n = [&](double (*f)(int, int)) { return columns(numbers, f); };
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
         "      initial: {xi: " + Row(xi) + "}\n" +
         (point_numbers.empty() ? "" : "  - {name: tip, mass: 1 kg, inertia: {xx: 0.01, yy: 0.01, zz: 0.01}}\n") +
         "hinges:\n"
         "  - {name: spin, p: {body: inertial}, q: {body: hub}, type: revolute, axis: 3,"
         " coordinates: {theta3: {rate: 0.3}}}\n"
         "  - {name: root, p: {body: hub, position: [0.5, 0, 0]}, q: {body: boom}, type: fixed}\n" +
         (point_numbers.empty()
              ? std::string()
              : "  - name: tip_joint\n    p:\n      body: boom\n      position: [2, 0, 0]\n"
                "      modal_translation: " + columns(point_numbers, H) + "\n"
                "      modal_rotation: " + columns(point_numbers, S) + "\n"
                "    q: {body: tip}\n    type: fixed\n");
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

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A point on the modal_integrals body with `modes: [1, 3, 4]` (the tip hinge point's
// modal_translation and modal_rotation) may be given for every mode, 3 x 4, as the integrals:
// the listed columns are taken. Reference: the same point given 3 x 3 for the listed modes, and
// the hand-written model of the three modes only; all three read to the same spec and run to the
// same results, bit for bit.
TEST(ModesList, PointsOnTheBodyTakeTheListedColumns) {
  const std::vector<int> all = {1, 2, 3, 4}, chosen = {1, 3, 4};
  const std::string point_all =
      WriteScratch("integrals_point_all.yaml", IntegralsModel("[1, 3, 4]", all, all, all));
  const std::string point_listed =
      WriteScratch("integrals_point_listed.yaml", IntegralsModel("[1, 3, 4]", all, all, chosen));
  const std::string reference =
      WriteScratch("integrals_point_ref.yaml", IntegralsModel("3", chosen, chosen, chosen));
  Diagnostics d1, d2, d3;
  const ModelSpec a = io::ReadModelFile(point_all, &d1);
  const ModelSpec l = io::ReadModelFile(point_listed, &d2);
  const ModelSpec r = io::ReadModelFile(reference, &d3);
  ASSERT_FALSE(d1.has_errors()) << d1.FormatAll();
  ASSERT_FALSE(d2.has_errors()) << d2.FormatAll();
  ASSERT_FALSE(d3.has_errors()) << d3.FormatAll();
  ASSERT_EQ(r.hinges.size(), 3u);
  const HingePointSpec& ref_p = r.hinges[2].p;
  ASSERT_EQ(ref_p.modal_translation.cols(), 3);
  for (int row = 0; row < 3; ++row)
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(ref_p.modal_translation(row, j), H(row, chosen[static_cast<size_t>(j)]));
      EXPECT_EQ(ref_p.modal_rotation(row, j), S(row, chosen[static_cast<size_t>(j)]));
    }
  for (const ModelSpec* spec : {&a, &l}) {
    ASSERT_EQ(spec->hinges.size(), 3u);
    EXPECT_EQ(spec->hinges[2].p.modal_translation, ref_p.modal_translation);
    EXPECT_EQ(spec->hinges[2].p.modal_rotation, ref_p.modal_rotation);
  }
  // Simulated and linearized: the same numbers.
  std::string out_a, out_l, out_r;
  const std::string csv_a = ScratchPath("integrals_point_all.csv");
  const std::string csv_l = ScratchPath("integrals_point_listed.csv");
  const std::string csv_r = ScratchPath("integrals_point_ref.csv");
  ASSERT_EQ(RunCli("simulate " + point_all + " --out " + csv_a, &out_a), 0) << out_a;
  ASSERT_EQ(RunCli("simulate " + point_listed + " --out " + csv_l, &out_l), 0) << out_l;
  ASSERT_EQ(RunCli("simulate " + reference + " --out " + csv_r, &out_r), 0) << out_r;
  const std::string text_a = ReadAll(csv_a);
  EXPECT_GT(text_a.size(), 1000u);
  EXPECT_EQ(text_a, ReadAll(csv_l));
  EXPECT_EQ(text_a, ReadAll(csv_r));
  ASSERT_EQ(RunCli("eig " + point_listed, &out_l), 0) << out_l;
  ASSERT_EQ(RunCli("eig " + reference, &out_r), 0) << out_r;
  ASSERT_EQ(RunCli("eig " + point_all, &out_a), 0) << out_a;
  EXPECT_EQ(out_a, out_l);
  EXPECT_EQ(out_a, out_r);
  // Written back: the point holds the listed modes' columns only (as the integrals), and reads
  // back to the same.
  const std::string text = io::FormatModelText(a);
  EXPECT_NE(text.find("modes: [1, 3, 4]"), std::string::npos) << text;
  Diagnostics d4;
  const ModelSpec back = io::ReadModelText(text, point_all, &d4);
  ASSERT_FALSE(d4.has_errors()) << d4.FormatAll();
  ASSERT_EQ(back.hinges.size(), 3u);
  EXPECT_EQ(back.hinges[2].p.modal_translation, ref_p.modal_translation);
  EXPECT_EQ(back.hinges[2].p.modal_rotation, ref_p.modal_rotation);

  // Neither 3 x N for the listed modes nor 3 x every mode: an error at the field, naming both.
  const std::string bad =
      WriteScratch("integrals_point_bad.yaml", IntegralsModel("[1, 3, 4]", all, all, {1, 2}));
  Diagnostics d5;
  io::ReadModelFile(bad, &d5);
  ASSERT_TRUE(d5.has_errors());
  // the line of `modal_translation:` in the file
  const std::string bad_text = ReadAll(bad);
  const size_t at = bad_text.find("modal_translation:");
  ASSERT_NE(at, std::string::npos);
  const int line = 1 + static_cast<int>(std::count(bad_text.begin(), bad_text.begin() + static_cast<long>(at), '\n'));
  const std::string where = bad + ":" + std::to_string(line) + ":";
  const std::string all_errors = d5.FormatAll();
  std::printf("%s", all_errors.c_str());
  EXPECT_NE(all_errors.find(where), std::string::npos) << all_errors;
  EXPECT_NE(all_errors.find("hinges[tip_joint].p.modal_translation: matrix is 3 x 2, expected 3 x 3 or 3 x 4 "
                            "(3 x N for the listed modes, or 3 x every mode"),
            std::string::npos)
      << all_errors;
  EXPECT_NE(all_errors.find("hinges[tip_joint].p.modal_rotation: matrix is 3 x 2"), std::string::npos)
      << all_errors;
  std::string out;
  EXPECT_NE(RunCli("validate " + bad, &out), 0);
  EXPECT_NE(out.find(where), std::string::npos) << out;
  EXPECT_NE(out.find("3 x N for the listed modes, or 3 x every mode"), std::string::npos) << out;
}

// Sensors and force-element points on the modal_integrals body with `modes: [1, 3, 4]`: the same
// choice as hinge points, 3 x N for the listed modes or 3 x every mode (the listed columns taken).
// h and sigma of the sensor (at the boom tip) and of the spring's end on the boom (row r, mode j).
double Hs(int r, int j) { return 0.02 * (r + 1) - 0.006 * j * (r - 1); }
double Ss(int r, int j) { return 0.004 * j - 0.001 * (r + 1) * j * j; }
double Hf(int r, int j) { return 0.015 * j * (r == 1 ? 1.0 : 0.3) + 0.002 * r; }
double Sf(int r, int j) { return 0.002 * (r + 1) - 0.0015 * j; }

// A 3 x |ks| matrix of f for the modes ks (1-based), entry (0, mode `bumped`) plus 0.01.
std::string Columns(const std::vector<int>& ks, double (*f)(int, int), int bumped = 0) {
  std::string m = "[";
  for (int r = 0; r < 3; ++r) {
    std::vector<double> row;
    for (int j : ks) row.push_back(f(r, j) + (r == 0 && j == bumped ? 0.01 : 0.0));
    m += (r ? ", " : "") + Row(row);
  }
  return m + "]";
}

// `text` (IntegralsModel) with a sensor at the boom tip and a spring from the ground to the boom,
// their modal_translation / modal_rotation given for the modes `sensor_numbers` and
// `spring_numbers` (the translation entry of mode `*_bump` in row 0 plus 0.01).
std::string WithSensorAndSpring(const std::string& text, const std::vector<int>& sensor_numbers,
                                const std::vector<int>& spring_numbers, int sensor_bump = 0,
                                int spring_bump = 0) {
  return text +
         "sensors:\n"
         "  - name: tip_sensor\n    body: boom\n    position: [2, 0, 0]\n"
         "    modal_translation: " + Columns(sensor_numbers, Hs, sensor_bump) + "\n"
         "    modal_rotation: " + Columns(sensor_numbers, Ss) + "\n"
         "force_elements:\n"
         "  - name: strut\n    type: spring\n    from: {body: inertial, position: [2.5, 0.3, 0.2]}\n"
         "    to:\n      body: boom\n      position: [1.5, 0, 0]\n"
         "      modal_translation: " + Columns(spring_numbers, Hf, spring_bump) + "\n"
         "      modal_rotation: " + Columns(spring_numbers, Sf) + "\n"
         "    stiffness: 20 N/m\n    damping: 0.5 N s/m\n    free_length: 0.5 m\n";
}

// The line of the first `key` after `after` in the file at `path`, as "path:line:".
std::string LineOf(const std::string& path, const std::string& after, const std::string& key) {
  const std::string text = ReadAll(path);
  const size_t at = text.find(key, text.find(after));
  EXPECT_NE(at, std::string::npos) << key;
  if (at == std::string::npos) return path + ":?:";
  return path + ":" + std::to_string(1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n')) + ":";
}

TEST(ModesList, SensorsAndForceElementPointsTakeTheListedColumns) {
  const std::vector<int> all = {1, 2, 3, 4}, chosen = {1, 3, 4};
  const std::string listed_body = IntegralsModel("[1, 3, 4]", all, all);
  const std::string by_all = WriteScratch("integrals_sensor_all.yaml", WithSensorAndSpring(listed_body, all, all));
  const std::string by_listed =
      WriteScratch("integrals_sensor_listed.yaml", WithSensorAndSpring(listed_body, chosen, chosen));
  const std::string reference = WriteScratch(
      "integrals_sensor_ref.yaml", WithSensorAndSpring(IntegralsModel("3", chosen, chosen), chosen, chosen));
  Diagnostics d1, d2, d3;
  const ModelSpec a = io::ReadModelFile(by_all, &d1);
  const ModelSpec l = io::ReadModelFile(by_listed, &d2);
  const ModelSpec r = io::ReadModelFile(reference, &d3);
  ASSERT_FALSE(d1.has_errors()) << d1.FormatAll();
  ASSERT_FALSE(d2.has_errors()) << d2.FormatAll();
  ASSERT_FALSE(d3.has_errors()) << d3.FormatAll();
  ASSERT_EQ(r.sensors.size(), 1u);
  ASSERT_EQ(r.force_elements.size(), 1u);
  const HingePointSpec& ref_s = r.sensors[0].point;
  const HingePointSpec& ref_f = r.force_elements[0].to;
  ASSERT_EQ(ref_s.modal_translation.cols(), 3);
  ASSERT_EQ(ref_f.modal_translation.cols(), 3);
  for (int row = 0; row < 3; ++row)
    for (int j = 0; j < 3; ++j) {
      const int k = chosen[static_cast<size_t>(j)];
      EXPECT_EQ(ref_s.modal_translation(row, j), Hs(row, k));
      EXPECT_EQ(ref_s.modal_rotation(row, j), Ss(row, k));
      EXPECT_EQ(ref_f.modal_translation(row, j), Hf(row, k));
      EXPECT_EQ(ref_f.modal_rotation(row, j), Sf(row, k));
    }
  for (const ModelSpec* spec : {&a, &l}) {
    ASSERT_EQ(spec->sensors.size(), 1u);
    ASSERT_EQ(spec->force_elements.size(), 1u);
    EXPECT_EQ(spec->sensors[0].point.modal_translation, ref_s.modal_translation);
    EXPECT_EQ(spec->sensors[0].point.modal_rotation, ref_s.modal_rotation);
    EXPECT_EQ(spec->force_elements[0].to.modal_translation, ref_f.modal_translation);
    EXPECT_EQ(spec->force_elements[0].to.modal_rotation, ref_f.modal_rotation);
  }
  // Simulated and linearized: the same numbers, bit for bit.
  auto simulate = [](const std::string& model, const std::string& csv) {
    std::string out;
    EXPECT_EQ(RunCli("simulate " + model + " --out " + ScratchPath(csv), &out), 0) << out;
    return ReadAll(ScratchPath(csv));
  };
  auto eig = [](const std::string& model) {
    std::string out;
    EXPECT_EQ(RunCli("eig " + model, &out), 0) << out;
    return out;
  };
  const std::string csv_a = simulate(by_all, "integrals_sensor_all.csv");
  EXPECT_GT(csv_a.size(), 1000u);
  EXPECT_NE(csv_a.find("tip_sensor"), std::string::npos);
  EXPECT_EQ(csv_a, simulate(by_listed, "integrals_sensor_listed.csv"));
  EXPECT_EQ(csv_a, simulate(reference, "integrals_sensor_ref.csv"));
  const std::string eig_a = eig(by_all);
  EXPECT_EQ(eig_a, eig(by_listed));
  EXPECT_EQ(eig_a, eig(reference));
  // The comparison sees the columns: an entry of the unlisted mode 2 changes nothing, one of a
  // listed mode changes the results (the sensor's: its columns; the spring's: also eig).
  EXPECT_EQ(csv_a, simulate(WriteScratch("integrals_sensor_bump2.yaml", WithSensorAndSpring(listed_body, all, all, 2, 2)),
                            "integrals_sensor_bump2.csv"));
  EXPECT_NE(csv_a, simulate(WriteScratch("integrals_sensor_bump3.yaml", WithSensorAndSpring(listed_body, all, all, 3)),
                            "integrals_sensor_bump3.csv"));
  const std::string spring_bumped =
      WriteScratch("integrals_spring_bump3.yaml", WithSensorAndSpring(listed_body, all, all, 0, 3));
  EXPECT_NE(csv_a, simulate(spring_bumped, "integrals_spring_bump3.csv"));
  EXPECT_NE(eig_a, eig(spring_bumped));
  // Written back: the listed modes' columns only; read again, the same.
  const std::string text = io::FormatModelText(a);
  Diagnostics d4;
  const ModelSpec back = io::ReadModelText(text, by_all, &d4);
  ASSERT_FALSE(d4.has_errors()) << d4.FormatAll();
  ASSERT_EQ(back.sensors.size(), 1u);
  ASSERT_EQ(back.force_elements.size(), 1u);
  EXPECT_EQ(back.sensors[0].point.modal_translation, ref_s.modal_translation);
  EXPECT_EQ(back.sensors[0].point.modal_rotation, ref_s.modal_rotation);
  EXPECT_EQ(back.force_elements[0].to.modal_translation, ref_f.modal_translation);
  EXPECT_EQ(back.force_elements[0].to.modal_rotation, ref_f.modal_rotation);

  // Neither width: an error at the field, naming both.
  const std::string expected = "matrix is 3 x 2, expected 3 x 3 or 3 x 4 (3 x N for the listed modes, or 3 x every "
                               "mode; body 'boom' lists 3 of 4 modes)";
  const std::string bad_sensor =
      WriteScratch("integrals_sensor_bad.yaml", WithSensorAndSpring(listed_body, {1, 2}, chosen));
  const std::string bad_spring =
      WriteScratch("integrals_spring_bad.yaml", WithSensorAndSpring(listed_body, all, {1, 2}));
  struct Case {
    std::string model, after, field;
  };
  for (const Case& c : {Case{bad_sensor, "sensors:", "sensors[tip_sensor].modal_translation"},
                        Case{bad_spring, "force_elements:", "force_elements[strut].to.modal_translation"}}) {
    Diagnostics d;
    io::ReadModelFile(c.model, &d);
    ASSERT_TRUE(d.has_errors()) << c.field;
    const std::string errors = d.FormatAll();
    std::printf("%s", errors.c_str());
    const std::string where = LineOf(c.model, c.after, "modal_translation:");
    EXPECT_NE(errors.find(where), std::string::npos) << where << "\n" << errors;
    EXPECT_NE(errors.find(c.field + ": " + expected), std::string::npos) << errors;
    std::string out;
    EXPECT_NE(RunCli("validate " + c.model, &out), 0);
    EXPECT_NE(out.find(where), std::string::npos) << out;
    EXPECT_NE(out.find(c.field + ": " + expected), std::string::npos) << out;
  }
}

// A point on a finite_element body with `modes: [1, 3, 4]` given modal_translation and
// modal_rotation explicitly: 3 x every mode-shape column (the listed ones taken) or 3 x N. Both
// equal the fe_node rows of the chosen mode shapes.
TEST(ModesList, ExplicitPointOnFiniteElementBody) {
  const std::string base = MakeModel("modes_list_point", "[1, 3, 4]");
  // node 20 (the tip, 20 elements) rows of the make-beam mode shapes, all 6 columns
  std::vector<std::vector<double>> shapes;
  {
    std::istringstream in(ReadAll(ScratchPath("modes_list_point") + "/modes.txt"));
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream row(line);
      std::vector<double> v;
      double x;
      while (row >> x) v.push_back(x);
      shapes.push_back(v);
    }
  }
  ASSERT_EQ(shapes.size(), 126u);
  auto rows = [&](int first, const std::vector<int>& ks) {
    std::string m = "[";
    for (int r = 0; r < 3; ++r) {
      std::vector<double> v;
      for (int k : ks) v.push_back(shapes[static_cast<size_t>(first + r)][static_cast<size_t>(k - 1)]);
      m += (r ? ", " : "") + Row(v);
    }
    return m + "]";
  };
  auto with_tip = [&](const std::string& name, const std::string& point) {
    std::string text = ReadAll(base);
    const size_t hinges = text.find("hinges:\n");
    text.insert(hinges, "  - {name: tip, mass: 0.5 kg, inertia: {xx: 0.001, yy: 0.001, zz: 0.001}}\n");
    text += "  - name: tip_joint\n    p: {body: beam, " + point + "}\n    q: {body: tip}\n    type: fixed\n";
    return WriteScratch(name, text);
  };
  const std::vector<int> every = {1, 2, 3, 4, 5, 6}, chosen = {1, 3, 4};
  const std::string by_node = with_tip("modes_list_point_node.yaml", "fe_node: 20");
  const std::string by_all = with_tip("modes_list_point_all.yaml",
                                      "position: [2, 0, 0], modal_translation: " + rows(120, every) +
                                          ", modal_rotation: " + rows(123, every));
  const std::string by_listed = with_tip("modes_list_point_listed.yaml",
                                         "position: [2, 0, 0], modal_translation: " + rows(120, chosen) +
                                             ", modal_rotation: " + rows(123, chosen));
  Diagnostics d1, d2, d3;
  const ModelSpec n = io::ReadModelFile(by_node, &d1);
  const ModelSpec a = io::ReadModelFile(by_all, &d2);
  const ModelSpec l = io::ReadModelFile(by_listed, &d3);
  ASSERT_FALSE(d1.has_errors()) << d1.FormatAll();
  ASSERT_FALSE(d2.has_errors()) << d2.FormatAll();
  ASSERT_FALSE(d3.has_errors()) << d3.FormatAll();
  ASSERT_EQ(n.hinges.size(), 2u);
  ASSERT_EQ(n.hinges[1].p.modal_translation.cols(), 3);
  for (const ModelSpec* spec : {&a, &l}) {
    ASSERT_EQ(spec->hinges.size(), 2u);
    EXPECT_EQ(spec->hinges[1].p.modal_translation, n.hinges[1].p.modal_translation);
    EXPECT_EQ(spec->hinges[1].p.modal_rotation, n.hinges[1].p.modal_rotation);
  }
  // 3 x 5: neither
  const std::string bad = with_tip("modes_list_point_bad.yaml",
                                   "modal_translation: " + rows(120, {1, 2, 3, 4, 5}));
  std::string out;
  EXPECT_NE(RunCli("validate " + bad, &out), 0);
  EXPECT_NE(out.find("hinges[tip_joint].p.modal_translation: matrix is 3 x 5, expected 3 x 3 or 3 x 6"),
            std::string::npos)
      << out;
}

}  // namespace
}  // namespace flexdyn::test
