// A controller that reads a flexible body's modal rate and commands a modal force
// (body.<b>.xiK_dot -> body.<b>.xiK.force, docs/model-format.md "controllers") through the real
// CLI: velocity feedback on mode 1 of the FE boom of samples/hub_appendage.yaml, clamped to the
// inertial frame.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/matrix_file.h"
#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

constexpr double kGain = 0.8;  // c, N s per unit modal rate
constexpr double kXi0 = 0.01;  // initial xi1

std::string BoomModel(const std::string& name) {
  return R"(
flexdyn_model: 1
name: )" + name + R"(
simulation: {t_end: 6 s, output_step: 0.005 s, rtol: 1e-11, atol: 1e-14}
bodies:
  - name: boom
)" + AppendageBoomFlexible() + R"(      initial: {xi: [0.01, 0, 0, 0, 0, 0]}
hinges:
  - {name: root, p: {body: inertial}, q: {body: boom}, type: fixed}
controllers:
  - name: damper
    blocks:
      - {name: c, type: gain, gain: -0.8, input: body.boom.xi1_dot}
    outputs: {body.boom.xi1.force: c}
)";
}

// Modal mass m = phi_1^T M phi_1 (II-34: e_11 = integral phi_1 . phi_1 dm, from the FE mass
// matrix and mode shapes) and stiffness k = K_11 of the side files; *coupling = the largest
// |e_1k| / m, k > 1 (mode 1 decouples when it is ~0).
void ModalMassAndStiffness(double* m, double* k, double* coupling) {
  Diagnostics d;
  const std::string dir = SourcePath("samples/data/appendage_boom/");
  const Eigen::MatrixXd M = io::ReadMatrixFile(dir + "mass.txt", &d, SourceLoc{}, "mass");
  const Eigen::MatrixXd Phi = io::ReadMatrixFile(dir + "modes.txt", &d, SourceLoc{}, "modes");
  const Eigen::MatrixXd K = io::ReadMatrixFile(dir + "stiffness.txt", &d, SourceLoc{}, "stiffness");
  ASSERT_EQ(d.num_errors(), 0) << d.FormatAll();
  const Eigen::MatrixXd e = Phi.transpose() * M * Phi;
  *m = e(0, 0);
  *k = K(0, 0);
  *coupling = 0.0;
  for (int j = 1; j < e.cols(); ++j) *coupling = std::max(*coupling, std::abs(e(0, j)) / *m);
  for (int j = 1; j < K.cols(); ++j) *coupling = std::max(*coupling, std::abs(K(0, j)) / *k);
}

// Reference: m xi'' + c xi' + k xi = 0 (mode 1 decoupled, the root clamped, no geometric
// stiffening), so the pole pair has wn = sqrt(k/m), zeta = c / (2 wn m), and the free response
// from xi(0) = x0 is x0 exp(-zeta wn t) (cos wd t + zeta/sqrt(1 - zeta^2) sin wd t).
TEST(ModalVelocityFeedback, AddsTheModalClosedFormDamping) {
  double m = 0.0, k = 0.0, coupling = 0.0;
  ModalMassAndStiffness(&m, &k, &coupling);
  ASSERT_LT(coupling, 1e-9);
  const double wn = std::sqrt(k / m), zeta = kGain / (2.0 * wn * m);
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  const std::string model = ScratchPath("modal_velocity_feedback.yaml");
  std::ofstream(model) << BoomModel("modal_velocity_feedback");

  // eig: the pole pair nearest wn.
  std::string out;
  ASSERT_EQ(RunCli("eig " + model, &out), 0) << out;
  std::istringstream csv(out);
  std::string line;
  std::getline(csv, line);
  double best_wn = 0.0, best_zeta = 0.0;
  while (std::getline(csv, line)) {
    double re = 0.0, im = 0.0, w = 0.0, hz = 0.0, z = 0.0;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf", &re, &im, &w, &hz, &z) != 5) continue;
    if (std::abs(w - wn) < std::abs(best_wn - wn)) {
      best_wn = w;
      best_zeta = z;
    }
  }
  std::printf("modal velocity feedback: m = %.6f, wn = %.6f rad/s, zeta closed form %.6e, eig "
              "%.6e (wn %.6f)\n",
              m, wn, zeta, best_zeta, best_wn);
  EXPECT_NEAR(best_wn, wn, 1e-8 * wn);
  EXPECT_NEAR(best_zeta, zeta, 1e-8);

  // Simulated free response against the closed form, and the decay of its peaks.
  const io::ResultsTable r = SimulateFile(model, "modal_velocity_feedback");
  ASSERT_GT(r.num_rows(), 1000);
  const auto& t = r.column("t");
  const auto& xi = r.column("body.boom.xi1");
  double e_xi = 0.0;
  std::vector<double> peak_t, peak_v;
  for (int i = 0; i < r.num_rows(); ++i) {
    const double exact = kXi0 * std::exp(-zeta * wn * t[i]) *
                         (std::cos(wd * t[i]) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t[i]));
    e_xi = std::max(e_xi, std::abs(xi[i] - exact));
    if (i > 0 && i + 1 < r.num_rows() && xi[i] > xi[i - 1] && xi[i] >= xi[i + 1] && xi[i] > 0) {
      peak_t.push_back(t[i]);
      peak_v.push_back(xi[i]);
    }
  }
  ASSERT_GE(peak_v.size(), 4u);
  // Logarithmic decrement over the peaks: delta = ln(x_0 / x_n) / n = 2 pi zeta / sqrt(1 - zeta^2).
  const size_t n = peak_v.size() - 1;
  const double delta = std::log(peak_v.front() / peak_v.back()) / static_cast<double>(n);
  const double zeta_decay = delta / std::sqrt(4.0 * M_PI * M_PI + delta * delta);
  std::printf("free response: max |xi1 - closed form| %.2e (x0 %.0e); zeta from %zu peak decays "
              "%.5e\n",
              e_xi, kXi0, n, zeta_decay);
  EXPECT_LT(e_xi, 1e-9);
  // Peaks are sampled every 5 ms (0.4 % of the period): the sampled maxima bias the decrement.
  EXPECT_NEAR(zeta_decay, zeta, 2e-3 * zeta);
}

}  // namespace
}  // namespace flexdyn::test
