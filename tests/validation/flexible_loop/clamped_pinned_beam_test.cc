// A closed loop through a flexible body (samples/clamped_pinned_beam.yaml): an FE cantilever
// clamped to N at its root (tree hinge) whose tip is pinned back to N by a loop hinge that locks
// only the tip's z translation, i.e. a clamped-pinned beam in the x-z plane, run end to end
// through `flexdyn-cli make-beam`, `eig` and `simulate`.
// References:
//  * Euler-Bernoulli clamped-pinned closed form w_1 = (3.92660231)^2 sqrt(EI/(mu L^4))
//    (Blevins 1979, table 8-1). The engine's model is N clamped-free modes with one constraint,
//    whose first frequency converges to it from above as N^-3 (the truncated residual
//    flexibility of the tip, sum_{k>N} 1/w_k^2). Checked two ways: (a) against the same
//    constrained Ritz problem built in this test from the exact Euler-Bernoulli clamped-free
//    frequencies (beta_k of cos b cosh b = -1; mass-normalized modes all have tip value
//    2/sqrt(mu L), so the frequency equation is sum_{k<=N} 1/(w_k^2 - w^2) = 0), which differs
//    from the engine only by the 24-element FE discretization; (b) the errors fall with N and
//    their p = 3 Richardson extrapolation from N = 10, 16 lands on the closed form.
//  * The constrained modal problem solved here with Eigen from the make-beam side files
//    (null space of the tip row h_z: Z^T Omega^2 Z) -- the engine's own N-mode model, reached by
//    the engine through numerical linearization and dependent-speed elimination.
//  * Nonlinear runs: energy conservation without damping, energy never rising with modal
//    damping, the tip's z staying on the pin, the mid-span point oscillating at the linear
//    frequency (zero crossings), and the engine's projection of an inconsistent start onto the
//    loop vs the minimum-norm projection xi - h (h.xi)/(h.h) computed here.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/matrix_file.h"
#include "validation/environment/zero_crossings.h"
#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

// Beam of samples/clamped_pinned_beam.yaml: L = 2 m, mu = 1 kg/m, EI_y = 16 N m^2 (bending in
// x-z), so sqrt(EI/(mu L^4)) = 1 rad/s; the other stiffnesses keep y bending, torsion and axial
// modes above the 16 lowest x-z bending modes.
constexpr char kBeamArgs[] =
    "--length 2 --mass-per-length 1 --EA 4e7 --EI-y 16 --EI-z 2e7 --GJ 4e3 --polar-inertia 1e-4 "
    "--elements 24";
constexpr int kTipNode = 24, kMidNode = 12;
const double kClosedForm = std::pow(3.92660231, 2);  // rad/s, clamped-pinned, Blevins 8-1

// Runs make-beam with N modes into the scratch directory; returns the directory.
std::string MakeBeamData(int num_modes) {
  const std::string dir = ScratchPath("clamped_pinned_beam_" + std::to_string(num_modes));
  std::filesystem::remove_all(dir);
  std::string out;
  EXPECT_EQ(RunCli(std::string("make-beam ") + kBeamArgs + " --modes " +
                       std::to_string(num_modes) + " --out-dir " + dir,
                   &out),
            0)
      << out;
  return dir;
}

Eigen::MatrixXd ReadSide(const std::string& dir, const std::string& name) {
  Diagnostics diags;
  const Eigen::MatrixXd m =
      io::ReadMatrixFile(dir + "/" + name, &diags, SourceLoc{"clamped_pinned_beam_test"}, name);
  EXPECT_FALSE(diags.has_errors()) << diags.FormatAll();
  return m;
}

// The model of the sample on the side files in `dir` (absolute paths), N modes, with the given
// extra lines of the `flexible:` section and the simulation span.
std::string ModelText(const std::string& dir, int num_modes, const std::string& flexible_extra,
                      double t_end) {
  std::ostringstream s;
  s << "flexdyn_model: 1\nname: clamped_pinned_beam_" << num_modes << "\n"
    << "simulation: {t_end: " << t_end
    << ", output_step: 0.002, rtol: 1e-10, atol: 1e-12, method: adams}\n"
    << "bodies:\n  - name: beam\n    flexible:\n      modes: " << num_modes << "\n"
    << "      finite_element:\n"
    << "        nodes: {file: " << dir << "/nodes.txt}\n"
    << "        mass_matrix: {file: " << dir << "/mass.txt}\n"
    << "        mode_shapes: {file: " << dir << "/modes.txt}\n"
    << "      stiffness: {matrix: {file: " << dir << "/stiffness.txt}}\n"
    << flexible_extra << "hinges:\n"
    << "  - {name: root, p: {body: inertial}, q: {body: beam, fe_node: 0}, type: fixed}\n"
    << "  - name: tip_pin\n    p: {body: inertial, position: [2, 0, 0]}\n"
    << "    q: {body: beam, fe_node: " << kTipNode << "}\n    type: spherical\n"
    << "    coordinates: {x: {mode: free}, y: {mode: free}}\n"
    << "sensors:\n  - {name: tip, body: beam, fe_node: " << kTipNode << "}\n"
    << "  - {name: mid, body: beam, fe_node: " << kMidNode << "}\n";
  return s.str();
}

std::string VectorText(const Eigen::VectorXd& v) {
  std::ostringstream s;
  s.precision(17);
  s << "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v(i);
  s << "]";
  return s.str();
}

// k-th root of cos b cosh b = -1 (clamped-free Euler-Bernoulli beta_k L), by Newton on the
// well-scaled form cos b + 1/cosh b = 0.
double ClampedFreeBeta(int k) {
  double b = k == 1 ? 1.8751 : k == 2 ? 4.6941 : (2 * k - 1) * M_PI / 2;
  for (int it = 0; it < 50; ++it) {
    const double f = std::cos(b) + 1.0 / std::cosh(b);
    const double fp = -std::sin(b) - std::tanh(b) / std::cosh(b);
    b -= f / fp;
  }
  return b;
}

// First root of sum_{k<=N} 1/(w_k^2 - w^2) = 0 with the exact clamped-free w_k = beta_k^2
// (sqrt(EI/(mu L^4)) = 1): the N-mode constrained Ritz frequency of the continuous beam.
double ExactModeRitzFrequency(int num_modes) {
  std::vector<double> w2;
  for (int k = 1; k <= num_modes; ++k) w2.push_back(std::pow(ClampedFreeBeta(k), 4));
  auto f = [&](double x) {
    double s = 0.0;
    for (double v : w2) s += 1.0 / (v - x);
    return s;
  };
  double lo = w2[0] * (1 + 1e-14), hi = w2[1] * (1 - 1e-14);  // f rises from -inf to +inf
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0.0 ? hi : lo) = mid;
  }
  return std::sqrt(0.5 * (lo + hi));
}

// Tip z-translation per unit xi (N), the pin's constraint row: h.xi = 0.
Eigen::VectorXd TipRow(const Eigen::MatrixXd& modes) {
  return modes.row(6 * kTipNode + 2).transpose();
}

// Orthonormal basis Z (N x N-1) of the modal motions that keep the tip on the pin.
Eigen::MatrixXd PinNullSpace(const Eigen::MatrixXd& modes) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(TipRow(modes).transpose(), Eigen::ComputeFullV);
  return svd.matrixV().rightCols(modes.cols() - 1);
}

// The engine's N-mode constrained model from the side files: modal coordinates with
// e = I, k = diag(w^2), constraint h.xi = 0. Returns the frequencies (ascending) and, in
// *mode1, the first constrained mode (null-space basis times its eigenvector).
Eigen::VectorXd ConstrainedFrequencies(const Eigen::MatrixXd& modes, const Eigen::VectorXd& w,
                                       Eigen::VectorXd* mode1 = nullptr) {
  const Eigen::MatrixXd Z = PinNullSpace(modes);
  const Eigen::MatrixXd K = Z.transpose() * w.array().square().matrix().asDiagonal() * Z;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(K);
  if (mode1) *mode1 = Z * es.eigenvectors().col(0);
  return es.eigenvalues().cwiseSqrt();
}

TEST(ClampedPinnedBeam, EigConvergesToClosedFormWithModeCount) {
  const int counts[] = {6, 10, 16};
  std::vector<double> w_engine;
  for (int n : counts) {
    const std::string dir = MakeBeamData(n);
    const Eigen::MatrixXd modes = ReadSide(dir, "modes.txt");
    const Eigen::VectorXd w = ReadSide(dir, "frequencies.txt").col(0);
    ASSERT_EQ(modes.cols(), n);
    // All N modes are x-z bending with a tip amplitude ~2/sqrt(mu L) (the mode count is the
    // number of in-plane modes), none moves the tip along y.
    for (int k = 0; k < n; ++k) {
      EXPECT_NEAR(std::abs(modes(6 * kTipNode + 2, k)), std::sqrt(2.0), 0.05) << "mode " << k + 1;
      EXPECT_LT(std::abs(modes(6 * kTipNode + 1, k)), 1e-9) << "mode " << k + 1;
    }
    const std::string model = ScratchPath("clamped_pinned_beam_eig_" + std::to_string(n) + ".yaml");
    std::ofstream(model) << ModelText(dir, n, "", 1.0);
    const std::vector<EigRoot> eig = RunEigOscillatory(model);
    ASSERT_EQ(eig.size(), static_cast<size_t>(n - 1)) << "one constraint removes one mode";
    const Eigen::VectorXd w_modal = ConstrainedFrequencies(modes, w);
    double worst_modal = 0.0;
    for (int k = 0; k < n - 1; ++k) {
      worst_modal = std::max(worst_modal, std::abs(eig[k].wn / w_modal(k) - 1.0));
      EXPECT_LT(std::abs(eig[k].re), 1e-8 * eig[k].wn) << "undamped";
    }
    const double ritz = ExactModeRitzFrequency(n);
    std::printf("clamped-pinned beam, N = %2d: eig w1 = %.9f rad/s, error vs closed form %.3e "
                "(exact-mode Ritz %.3e, engine/Ritz - 1 = %.1e); all %d roots vs the "
                "constrained modal problem: %.1e\n",
                n, eig[0].wn, eig[0].wn / kClosedForm - 1.0, ritz / kClosedForm - 1.0,
                eig[0].wn / ritz - 1.0, n - 1, worst_modal);
    EXPECT_LT(worst_modal, 1e-7);
    EXPECT_NEAR(eig[0].wn / ritz, 1.0, 2e-5);
    EXPECT_GT(eig[0].wn, kClosedForm);  // a constrained Ritz model is stiffer than the beam
    w_engine.push_back(eig[0].wn);
    if (n == 10) {  // the committed sample data are this make-beam run (its header's command)
      const Eigen::VectorXd w_sample =
          ReadSide(SourcePath("samples/data/clamped_pinned_beam"), "frequencies.txt").col(0);
      ASSERT_EQ(w_sample.size(), n);
      EXPECT_LT((w_sample - w).norm(), 1e-12 * w.norm());
    }
  }
  // Convergence toward the closed form: monotone, ~N^-3, and the p = 3 Richardson
  // extrapolation from N = 10 and 16 removes it.
  EXPECT_LT(w_engine[1] - kClosedForm, 0.3 * (w_engine[0] - kClosedForm));
  EXPECT_LT(w_engine[2] - kClosedForm, 0.3 * (w_engine[1] - kClosedForm));
  EXPECT_LT(w_engine[2] / kClosedForm - 1.0, 6e-5);
  const double extrapolated = (4096.0 * w_engine[2] - 1000.0 * w_engine[1]) / 3096.0;
  std::printf("clamped-pinned beam: N^-3 extrapolation from N = 10, 16: %.9f rad/s, error %.2e\n",
              extrapolated, extrapolated / kClosedForm - 1.0);
  EXPECT_NEAR(extrapolated / kClosedForm, 1.0, 1e-5);  // left: the FE discretization, ~3e-6
}

TEST(ClampedPinnedBeam, SampleOscillatesInFirstConstrainedMode) {
  const std::string sample = SourcePath("samples/clamped_pinned_beam.yaml");
  const std::string data = SourcePath("samples/data/clamped_pinned_beam");
  const Eigen::MatrixXd modes = ReadSide(data, "modes.txt");
  const Eigen::VectorXd w = ReadSide(data, "frequencies.txt").col(0);
  Eigen::VectorXd mode1;
  const Eigen::VectorXd w_modal = ConstrainedFrequencies(modes, w, &mode1);
  const std::vector<EigRoot> eig = RunEigOscillatory(sample);
  ASSERT_GE(eig.size(), 1u);
  EXPECT_NEAR(eig[0].wn / w_modal(0), 1.0, 1e-7);

  const io::ResultsTable r = SimulateSample("samples/clamped_pinned_beam.yaml", "clamped_pinned_beam");
  ASSERT_GT(r.num_rows(), 1900);
  // The sample starts in the first constrained mode (so the mid-span motion is one harmonic).
  Eigen::VectorXd xi0(w.size());
  for (int k = 0; k < w.size(); ++k) xi0(k) = r.column("body.beam.xi" + std::to_string(k + 1))[0];
  const double along = mode1.dot(xi0);
  EXPECT_LT((xi0 - along * mode1).norm(), 1e-9 * xi0.norm()) << "initial xi is not mode 1";

  const std::vector<double>& t = r.column("t");
  const std::vector<double>& mid = r.column("sensor.mid.pos_z");
  const std::vector<double> crossings = ZeroCrossings(t, mid);
  ASSERT_GE(crossings.size(), 15u);
  const double w_sim = M_PI * 2.0 / PeriodFromCrossings(crossings);
  // Cosine from rest: the first crossing is a quarter period in.
  const double phase_error = crossings.front() - M_PI / (2.0 * eig[0].wn);
  const double tip = MaxAbs(r.column("sensor.tip.pos_z"));
  const double tip_v = MaxAbs(r.column("sensor.tip.vel_z"));
  const double closure = MaxAbs(r.column("closure_error"));
  const double drift = MaxRelativeDrift(r.column("energy"));
  // Pin force: in the constrained mode (Omega^2 - w^2) xi = h lambda (the tip force's modal
  // load is h lambda), so the force amplitude is h.(Omega^2 - w^2) xi0 / h.h.
  const Eigen::VectorXd h = TipRow(modes);
  const Eigen::VectorXd load =
      (w.array().square() - w_modal(0) * w_modal(0)).matrix().asDiagonal() * xi0;
  const double force = std::abs(h.dot(load)) / h.squaredNorm();
  const double force_0 = std::abs(r.column("lambda.tip_pin.z")[0]);
  const double force_max = MaxAbs(r.column("lambda.tip_pin.z"));
  std::printf("clamped-pinned sample: pin force %.10f N at t = 0, largest %.10f N, vs %.10f N "
              "from the modal equation (%.1e, %.1e)\n",
              force_0, force_max, force, force_0 / force - 1.0, force_max / force - 1.0);
  EXPECT_NEAR(force_0 / force, 1.0, 1e-8);
  // Later peaks carry the integrator's error in the stiff modes, amplified by w_k^2 in the
  // modal load (measured 2.6e-7).
  EXPECT_NEAR(force_max / force, 1.0, 1e-5);
  std::printf("clamped-pinned sample: mid-span w = %.9f rad/s from %zu zero crossings vs eig "
              "%.9f (%.1e), first crossing off by %.1e s; mid amplitude %.6f m; max |tip z| "
              "%.1e m, |tip vz| %.1e m/s, closure %.1e, energy drift %.1e\n",
              w_sim, crossings.size(), eig[0].wn, w_sim / eig[0].wn - 1.0, phase_error,
              MaxAbs(mid), tip, tip_v, closure, drift);
  EXPECT_NEAR(w_sim / eig[0].wn, 1.0, 1e-6);
  EXPECT_LT(std::abs(phase_error), 1e-6);
  EXPECT_NEAR(MaxAbs(mid), 0.01, 1e-6);
  EXPECT_LT(tip, 1e-9);
  EXPECT_LT(tip_v, 1e-8);
  EXPECT_LT(closure, 1e-9);
  EXPECT_LT(drift, 1e-7);  // integration error at the sample's rtol 1e-10 (measured 2.4e-8)
}

// A user start that violates the pin (a clamped-free mode-1 deflection and a mode-2 rate): the
// engine projects it onto the loop and the run stays on it.
std::string InconsistentStart(int n) {
  Eigen::VectorXd xi = Eigen::VectorXd::Zero(n), xi_dot = Eigen::VectorXd::Zero(n);
  xi(0) = 0.02;
  xi_dot(1) = 0.5;
  return "      initial: {xi: " + VectorText(xi) + ", xi_dot: " + VectorText(xi_dot) + "}\n";
}

TEST(ClampedPinnedBeam, InconsistentStartIsProjectedOntoTheLoop) {
  const std::string data = SourcePath("samples/data/clamped_pinned_beam");
  const Eigen::MatrixXd modes = ReadSide(data, "modes.txt");
  const int n = static_cast<int>(modes.cols());
  const std::string model = ScratchPath("clamped_pinned_beam_projected.yaml");
  std::ofstream(model) << ModelText(data, n, InconsistentStart(n), 2.0);
  std::string out;
  ASSERT_EQ(RunCli("validate " + model, &out), 0) << out;
  EXPECT_NE(out.find("to close the loop"), std::string::npos) << out;
  EXPECT_NE(out.find("dependent rate"), std::string::npos) << out;
  // All ten modes are excited (892 rad/s at the top): the energy drift is the integrator's
  // (2.2e-7, 2.3e-8, 2.7e-9 at rtol 1e-10, 1e-11, 1e-12; the same start without the pin drifts
  // more), so this run uses rtol 1e-12.
  const io::ResultsTable r =
      SimulateFile(model, "clamped_pinned_beam_projected", "--rtol 1e-12 --atol 1e-14");
  ASSERT_GT(r.num_rows(), 900);

  // Minimum-norm projection of the positions onto h.xi = 0 (the constraint is linear in xi).
  const Eigen::VectorXd h = TipRow(modes);
  Eigen::VectorXd xi_user = Eigen::VectorXd::Zero(n), xi0(n), xi_dot0(n);
  xi_user(0) = 0.02;
  for (int k = 0; k < n; ++k) {
    xi0(k) = r.column("body.beam.xi" + std::to_string(k + 1))[0];
    xi_dot0(k) = r.column("body.beam.xi" + std::to_string(k + 1) + "_dot")[0];
  }
  const Eigen::VectorXd projected = xi_user - h * h.dot(xi_user) / h.squaredNorm();
  // Rates: one dependent modal rate is replaced, the others keep the user's values.
  int changed = 0;
  for (int k = 0; k < n; ++k) changed += std::abs(xi_dot0(k) - (k == 1 ? 0.5 : 0.0)) > 1e-12;
  const double tip = MaxAbs(r.column("sensor.tip.pos_z"));
  const double mid = MaxAbs(r.column("sensor.mid.pos_z"));
  const double closure = MaxAbs(r.column("closure_error"));
  const double drift = MaxRelativeDrift(r.column("energy"));
  std::printf("clamped-pinned, projected start: |xi0 - minimum-norm projection| = %.1e, h.xi_dot0 "
              "= %.1e (%d rate replaced); max |tip z| %.1e m (mid-span %.4f m), closure %.1e, "
              "energy drift %.1e, max |lambda.tip_pin.z| %.3f N\n",
              (xi0 - projected).norm(), h.dot(xi_dot0), changed, tip, mid, closure, drift,
              MaxAbs(r.column("lambda.tip_pin.z")));
  EXPECT_LT((xi0 - projected).norm(), 1e-10);
  EXPECT_LT(std::abs(h.dot(xi_dot0)), 1e-10);
  EXPECT_EQ(changed, 1);
  EXPECT_GT(mid, 5e-3);
  EXPECT_LT(tip, 1e-9);
  EXPECT_LT(closure, 1e-9);
  EXPECT_LT(drift, 2e-8);
  EXPECT_GT(MaxAbs(r.column("lambda.tip_pin.z")), 0.1);  // the pin carries load
}

TEST(ClampedPinnedBeam, LightModalDampingOnlyDissipates) {
  const std::string data = SourcePath("samples/data/clamped_pinned_beam");
  const Eigen::MatrixXd modes = ReadSide(data, "modes.txt");
  const Eigen::VectorXd w = ReadSide(data, "frequencies.txt").col(0);
  const int n = static_cast<int>(w.size());
  constexpr double kZeta = 0.005;
  // The damped constrained modal problem: Z^T (xi_ddot + C xi_dot + K xi) = 0 on xi = Z eta,
  // C = diag(2 zeta w_k), K = diag(w_k^2), as a first-order system. (The constrained mode 1
  // mixes clamped-free modes 1 and 2, so its own damping ratio is not 0.005.)
  Eigen::VectorXd mode1;
  ConstrainedFrequencies(modes, w, &mode1);
  const Eigen::MatrixXd Z = PinNullSpace(modes);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * (n - 1), 2 * (n - 1));
  A.topRightCorner(n - 1, n - 1).setIdentity();
  A.bottomLeftCorner(n - 1, n - 1) = -Z.transpose() * w.array().square().matrix().asDiagonal() * Z;
  A.bottomRightCorner(n - 1, n - 1) = -Z.transpose() * (2 * kZeta * w).asDiagonal() * Z;
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(A, false);
  std::vector<std::complex<double>> roots;
  for (const std::complex<double>& s : solver.eigenvalues())
    if (s.imag() > 0) roots.push_back(s);
  std::sort(roots.begin(), roots.end(),
            [](const auto& a, const auto& b) { return std::abs(a) < std::abs(b); });

  // Start in the undamped first constrained mode, 1 cm at mid-span.
  const double mid0 = modes.row(6 * kMidNode + 2).dot(mode1);
  const std::string flexible =
      "      damping: {ratios: " + VectorText(Eigen::VectorXd::Constant(n, kZeta)) + "}\n" +
      "      initial: {xi: " + VectorText(mode1 * (0.01 / mid0)) + "}\n";
  const std::string model = ScratchPath("clamped_pinned_beam_damped.yaml");
  std::ofstream(model) << ModelText(data, n, flexible, 4.0);
  const std::vector<EigRoot> eig = RunEigOscillatory(model);
  ASSERT_EQ(eig.size(), roots.size());
  double worst_root = 0.0;
  for (size_t k = 0; k < roots.size(); ++k)
    worst_root = std::max(worst_root, std::abs(std::complex<double>(eig[k].re, eig[k].im) - roots[k]) /
                                          std::abs(roots[k]));
  EXPECT_LT(worst_root, 1e-7);

  const io::ResultsTable r = SimulateFile(model, "clamped_pinned_beam_damped");
  ASSERT_GT(r.num_rows(), 1900);
  const std::vector<double>& e = r.column("energy");
  double worst_rise = -1e300;
  for (size_t i = 1; i < e.size(); ++i) worst_rise = std::max(worst_rise, e[i] - e[i - 1]);
  // Decay rate of the mid-span motion from its positive peaks (parabola through the three
  // samples around each), vs the real part of the first root.
  const std::vector<double>& t = r.column("t");
  const std::vector<double>& x = r.column("sensor.mid.pos_z");
  std::vector<double> peak_t, peak_x;
  for (size_t i = 1; i + 1 < x.size(); ++i) {
    if (!(x[i] > x[i - 1] && x[i] >= x[i + 1] && x[i] > 0)) continue;
    const double a = 0.5 * (x[i - 1] - 2 * x[i] + x[i + 1]), b = 0.5 * (x[i + 1] - x[i - 1]);
    const double s = -b / (2 * a);
    peak_t.push_back(t[i] + s * (t[i + 1] - t[i]));
    peak_x.push_back(x[i] + b * s + a * s * s);
  }
  ASSERT_GE(peak_x.size(), 8u);
  const double sigma =
      std::log(peak_x.back() / peak_x[1]) / (peak_t.back() - peak_t[1]);  // skip t = 0
  const double tip = MaxAbs(r.column("sensor.tip.pos_z"));
  std::printf("clamped-pinned, 0.5%% modal damping: eig vs damped constrained modal problem %.1e; "
              "first root %.6f %+.6fi (zeta %.5f); mid-span decay %.6f 1/s (%.1e); energy %.6e -> "
              "%.6e J, largest step change %.1e J, max |tip z| %.1e m, closure %.1e\n",
              worst_root, eig[0].re, eig[0].im, eig[0].zeta, sigma, sigma / eig[0].re - 1.0,
              e.front(), e.back(), worst_rise, tip, MaxAbs(r.column("closure_error")));
  EXPECT_NEAR(sigma / eig[0].re, 1.0, 1e-3);
  EXPECT_LE(worst_rise, 1e-12 * e.front());  // never rises (measured: falls at every step)
  EXPECT_LT(e.back(), 0.9 * e.front());
  EXPECT_LT(tip, 1e-9);
  EXPECT_LT(MaxAbs(r.column("closure_error")), 1e-9);
}

}  // namespace
}  // namespace flexdyn::test
