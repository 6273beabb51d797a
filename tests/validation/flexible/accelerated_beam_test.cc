// Geometric stiffening by the reference point's acceleration v_dot (docs/theory.md 5.3): a
// cantilever FE beam along x clamped to a base whose translation along the beam axis is
// prescribed, x = a t^2 / 2. In the base frame every point carries the body force -a e_x per
// unit mass: the axial force is T(x) = -mu a (L - x), tension for a < 0 (like a beam hanging
// under gravity), compression for a > 0. Run end to end through the CLI (make-beam, simulate,
// eig). References:
//  * the modal generalized eigenproblem (K_modal + a K_a) q = omega^2 q, mass-normalized modes,
//    solved here with Eigen; K_a = Phi^T K_geo Phi assembled in this test from the element
//    matrix P/(30 L) with the element forces of hand statics, P_e = -mu a (L - x_mid,e) (exact
//    for the consistent load of a uniform field) -- not through CalcBeamAxialForces;
//  * the full FE eigenproblem (K + K_geo) x = omega^2 M x on the clamped DOFs (no modal
//    truncation), to show the 2-modes-per-plane model is converged (1e-3);
//  * closed-form bounds for the uniform cantilever under the uniform axial body force (tension):
//    Southwell's lower bound omega^2 >= omega_0^2 + omega_chain^2 with the hanging chain's
//    omega_chain^2 = (j_0,1 / 2)^2 |a| / L (j_0,1 = 2.404826, the first zero of J_0), and
//    Rayleigh's upper bound omega^2 <= omega_0^2 + gamma |a| with the quotient
//    gamma = int (L - x) phi'^2 dx / int phi^2 dx of the exact first Euler-Bernoulli mode
//    (quadrature here), omega_0 = 1.87510^2 sqrt(EI / (mu L^4)) (Blevins 1979, table 8-1).
//  * --conventional: the unstressed omega_0 of the FE model (its first modal frequency).
// The second test hangs the beam from a fixed base under uniform gravity (equivalence principle).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/dynamics/beam_fe.h"
#include "core/dynamics/geometric_stiffness.h"
#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

constexpr double kL = 4.0, kMu = 2.0, kEIz = 50.0, kEIy = 400.0, kEA = 1e7, kGJ = 1e3;
constexpr double kPolar = 1e-3;
constexpr int kElements = 16, kModes = 4;
constexpr double kBetaL = 1.8751040687119611;  // first root of cos x cosh x = -1
constexpr double kJ01 = 2.404825557695773;     // first zero of the Bessel function J_0

dynamics::BeamFeModel Beam() {
  dynamics::BeamSection s;
  s.length = kL;
  s.mass_per_length = kMu;
  s.EA = kEA;
  s.EI_y = kEIy;
  s.EI_z = kEIz;
  s.GJ = kGJ;
  s.polar_inertia_per_length = kPolar;
  s.num_elements = kElements;
  dynamics::BeamFeOptions o;
  o.num_modes = kModes;
  return dynamics::MakeCantileverBeam({s}, o);
}

// Geometric stiffness (6 n_nodes square) of the chain along x for the body force -a e_x.
Eigen::MatrixXd HandGeometricStiffness(double a) {
  const int n_nodes = kElements + 1;
  const double h = kL / kElements;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(6 * n_nodes, 6 * n_nodes);
  for (int e = 0; e < kElements; ++e) {
    const double P = -kMu * a * (kL - (e + 0.5) * h);
    K.block(6 * e, 6 * e, 12, 12) += dynamics::CalcBeamElementGeometricStiffness(P, h);
  }
  return K;
}

// Eigenvalues omega^2 of the 4-mode model under acceleration a; *first: its first eigenvector.
Eigen::VectorXd ModalReference(const dynamics::BeamFeModel& beam, double a,
                               Eigen::VectorXd* first) {
  const Eigen::MatrixXd& Phi = beam.fe.mode_shapes;
  Eigen::MatrixXd K = beam.modal_stiffness + Phi.transpose() * HandGeometricStiffness(a) * Phi;
  K = 0.5 * (K + K.transpose()).eval();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(K);
  if (first != nullptr) *first = es.eigenvectors().col(0);
  return es.eigenvalues();
}

// Lowest omega^2 of the full FE model (root node clamped) under acceleration a.
double FullFeReference(const dynamics::BeamFeModel& beam, double a) {
  const int n = 6 * kElements;
  const Eigen::MatrixXd K =
      (beam.stiffness + HandGeometricStiffness(a)).bottomRightCorner(n, n);
  const Eigen::MatrixXd M = beam.fe.mass_matrix.bottomRightCorner(n, n);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M, Eigen::EigenvaluesOnly);
  return es.eigenvalues()(0);
}

// Rayleigh quotient int (L - x) phi'^2 / int phi^2 of the exact first clamped mode (Simpson).
double RayleighGamma() {
  const double b = kBetaL / kL;
  const double s = (std::cosh(kBetaL) + std::cos(kBetaL)) / (std::sinh(kBetaL) + std::sin(kBetaL));
  double num = 0.0, den = 0.0;
  const int n = 4000;
  for (int i = 0; i <= n; ++i) {
    const double x = kL * i / n;
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    const double phi = std::cosh(b * x) - std::cos(b * x) - s * (std::sinh(b * x) - std::sin(b * x));
    const double slope =
        b * (std::sinh(b * x) + std::sin(b * x) - s * (std::cosh(b * x) - std::cos(b * x)));
    num += w * (kL - x) * slope * slope;
    den += w * phi * phi;
  }
  return num / den;
}

// Side files by `flexdyn-cli make-beam` (the same MakeCantileverBeam as Beam()) in <scratch>/<name>.
std::string MakeBeamFiles(const std::string& name) {
  const std::string dir = ScratchPath(name);
  std::filesystem::remove_all(dir);
  std::ostringstream args;
  args.precision(17);
  args << "make-beam --length " << kL << " --mass-per-length " << kMu << " --EA " << kEA
       << " --EI-y " << kEIy << " --EI-z " << kEIz << " --GJ " << kGJ << " --polar-inertia "
       << kPolar << " --elements " << kElements << " --modes " << kModes << " --out-dir " << dir;
  std::string output;
  EXPECT_EQ(RunCli(args.str(), &output), 0) << output;
  return dir + "/";
}

// The beam of MakeBeamFiles, released from xi0, on a base hinge `hinge` (YAML lines after
// "  - name: base"), with `extra` top-level lines (environment).
std::string ModelText(const std::string& d, const Eigen::VectorXd& xi0, const std::string& hinge,
                      const std::string& extra = "") {
  std::ostringstream m;
  m.precision(17);
  m << "flexdyn_model: 1\nname: accelerated_beam\n"
    << "simulation: {t_end: 40 s, output_step: 0.01 s, rtol: 1e-10, atol: 1e-12, method: bdf}\n"
    << "bodies:\n  - name: beam\n    flexible:\n      modes: " << kModes << "\n"
    << "      finite_element:\n"
    << "        nodes: {file: " << d << "nodes.txt}\n"
    << "        mass_matrix: {file: " << d << "mass.txt}\n"
    << "        mode_shapes: {file: " << d << "modes.txt}\n"
    << "        dof_order: node\n"
    << "        beam_elements: {file: " << d << "elements.txt}\n"
    << "        root_node: 0\n"
    << "      stiffness: {matrix: {file: " << d << "stiffness.txt}}\n"
    << "      geometric_stiffness: {from_fe: true}\n"
    << "      initial: {xi: [";
  for (int i = 0; i < xi0.size(); ++i) m << (i ? ", " : "") << xi0(i);
  m << "]}\n" << extra << "hinges:\n  - name: base\n" << hinge;
  return m.str();
}

// Base translating along x as x = a t^2 / 2.
std::string ModelText(const std::string& d, double a, const Eigen::VectorXd& xi0) {
  std::ostringstream h;
  h.precision(17);
  h << "    p: {body: inertial}\n    q: {body: beam, fe_node: 0}\n"
    << "    coordinates:\n      x: {prescribed: {type: polynomial, coefficients: [0, 0, "
    << 0.5 * a << "]}}\n";
  return ModelText(d, xi0, h.str());
}

// Lowest undamped natural frequency (rad/s) printed by `flexdyn-cli eig MODEL`.
double LowestEigFrequency(const std::string& model_path) {
  std::string output;
  EXPECT_EQ(RunCli("eig " + model_path, &output), 0) << output;
  std::istringstream in(output);
  std::string line;
  double lowest = 0.0;
  while (std::getline(in, line)) {
    double re, im, wn;
    char c1, c2;
    std::istringstream row(line);
    if (!(row >> re >> c1 >> im >> c2 >> wn) || c1 != ',' || c2 != ',') continue;
    if (im > 0.0 && (lowest == 0.0 || wn < lowest)) lowest = wn;
  }
  return lowest;
}

TEST(AcceleratedBeam, AxialAccelerationStiffensInTensionSoftensInCompression) {
  const dynamics::BeamFeModel beam = Beam();
  const std::string dir = MakeBeamFiles("accelerated_beam");
  const double w0 = beam.frequencies(0);
  const double w0_exact = kBetaL * kBetaL * std::sqrt(kEIz / (kMu * std::pow(kL, 4)));
  const double gamma = RayleighGamma();
  const double chain = kJ01 * kJ01 / 4.0 / kL;  // omega_chain^2 per |a|
  std::printf("accelerated beam: omega_0 FE %.6f, Euler-Bernoulli %.6f rad/s; Rayleigh gamma L = "
              "%.5f, hanging-chain (Southwell) coefficient %.5f\n",
              w0, w0_exact, gamma * kL, chain * kL);
  EXPECT_NEAR(w0 / w0_exact, 1.0, 1e-4);

  for (double a : {-3.0, 1.0}) {  // m/s^2: tension, compression (buckling at a ~ +3.06)
    Eigen::VectorXd q1;
    const Eigen::VectorXd ev = ModalReference(beam, a, &q1);
    const double w_modal = std::sqrt(ev(0));
    const double w_full = std::sqrt(FullFeReference(beam, a));
    const double w_rayleigh = std::sqrt(w0_exact * w0_exact - gamma * a);
    // Released from 1 cm along the first stiffened mode: a single-frequency response.
    const Eigen::VectorXd xi0 = 0.01 * q1 / q1.cwiseAbs().maxCoeff();
    const std::string name = a < 0 ? "accelerated_beam_tension" : "accelerated_beam_compression";
    const std::string model = ScratchPath(name + ".yaml");
    std::ofstream(model) << ModelText(dir, a, xi0);
    const io::ResultsTable r = SimulateFile(model, name);
    const io::ResultsTable c = SimulateFile(model, name + "_conv", "--conventional");
    ASSERT_GT(r.num_rows(), 3000);
    ASSERT_GT(c.num_rows(), 3000);
    const double w_sim = MeasuredFrequency(r.column("t"), r.column("body.beam.xi1"));
    const double w_conv = MeasuredFrequency(c.column("t"), c.column("body.beam.xi1"));
    const double w_eig = LowestEigFrequency(model);
    std::printf("a = %+.1f m/s^2: simulated %.8f, eig %.8f, modal reference %.8f, full FE %.6f, "
                "Rayleigh %.6f rad/s; --conventional %.8f (omega_0 %.8f)\n",
                a, w_sim, w_eig, w_modal, w_full, w_rayleigh, w_conv, w0);
    EXPECT_NEAR(w_eig / w_modal, 1.0, 1e-6);
    EXPECT_NEAR(w_sim / w_modal, 1.0, 2e-5);
    EXPECT_NEAR(w_full / w_modal, 1.0, 1e-3);
    EXPECT_NEAR(w_conv / w0, 1.0, 2e-5);
    // Rayleigh's quotient is an upper bound of the continuum value (the FE value lies slightly
    // above the continuum: +1e-4 for discretization).
    EXPECT_LT(w_modal, w_rayleigh * (1.0 + 1e-4));
    if (a < 0) {
      const double w_southwell = std::sqrt(w0_exact * w0_exact + chain * std::abs(a));
      std::printf("  tension bracket: Southwell %.6f <= %.6f <= Rayleigh %.6f\n", w_southwell,
                  w_modal, w_rayleigh);
      EXPECT_GT(w_modal, w_southwell);
      EXPECT_GT(w_sim, 1.3 * w0);  // clearly stiffened
    } else {
      EXPECT_LT(w_sim, 0.9 * w0);  // clearly softened
    }
  }
}

// Equivalence principle: the same beam clamped to a fixed base (all hinge coordinates locked)
// under `environment: uniform_gravity` hangs in the body force g_B per unit mass, the field of
// the base accelerating with a = -g_B in free space: it must stiffen exactly like the
// accelerated beam with a = -3 (tension). Reference: the same modal eigenproblem
// (K_modal + a K_a) q = omega^2 q with a = -3 (hand statics, Eigen) as the test above, and that
// test's simulated accelerated beam. Two poses: beam along +x_N with g = +3 e_x, and beam turned
// by 180 deg about z (along -x_N) with g = -3 e_x, where g_B = R_NB^T g = +3 e_x only if gravity
// is taken along B (g_N along B would compress the beam at a = +3, next to buckling).
// --conventional: the unstressed omega_0.
TEST(AcceleratedBeam, HangingBeamUnderUniformGravityStiffensLikeAcceleratedBase) {
  const dynamics::BeamFeModel beam = Beam();
  const std::string dir = MakeBeamFiles("hanging_beam");
  const double w0 = beam.frequencies(0);
  constexpr double kG = 3.0;  // m/s^2
  Eigen::VectorXd q1;
  const double w_modal = std::sqrt(ModalReference(beam, -kG, &q1)(0));
  const Eigen::VectorXd xi0 = 0.01 * q1 / q1.cwiseAbs().maxCoeff();

  // The accelerated base, a = -3 (the existing test's tension case).
  const std::string accel_model = ScratchPath("hanging_beam_accelerated.yaml");
  std::ofstream(accel_model) << ModelText(dir, -kG, xi0);
  const io::ResultsTable ra = SimulateFile(accel_model, "hanging_beam_accelerated");
  ASSERT_GT(ra.num_rows(), 3000);
  const double w_accel = MeasuredFrequency(ra.column("t"), ra.column("body.beam.xi1"));

  const std::string fixed = "    p: {body: inertial}\n    q: {body: beam, fe_node: 0}\n";
  const std::string hanging_model = ScratchPath("hanging_beam.yaml");
  std::ofstream(hanging_model) << ModelText(dir, xi0, fixed,
                                            "environment: {uniform_gravity: [3, 0, 0]}\n");
  const io::ResultsTable r = SimulateFile(hanging_model, "hanging_beam");
  const io::ResultsTable c = SimulateFile(hanging_model, "hanging_beam_conv", "--conventional");
  ASSERT_GT(r.num_rows(), 3000);
  ASSERT_GT(c.num_rows(), 3000);
  const double w_sim = MeasuredFrequency(r.column("t"), r.column("body.beam.xi1"));
  const double w_conv = MeasuredFrequency(c.column("t"), c.column("body.beam.xi1"));
  const double w_eig = LowestEigFrequency(hanging_model);

  const std::string turned = "    p: {body: inertial, misalignment: {sequence: \"123\", angles: "
                             "[0, 0, 180 deg]}}\n    q: {body: beam, fe_node: 0}\n";
  const std::string turned_model = ScratchPath("hanging_beam_turned.yaml");
  std::ofstream(turned_model) << ModelText(dir, xi0, turned,
                                           "environment: {uniform_gravity: [-3, 0, 0]}\n");
  const double w_eig_turned = LowestEigFrequency(turned_model);
  std::printf("hanging beam, g = %.1f m/s^2: simulated %.8f, eig %.8f, eig turned %.8f; "
              "accelerated base a = -%.1f simulated %.8f; modal reference %.8f rad/s; "
              "--conventional %.8f (omega_0 %.8f)\n",
              kG, w_sim, w_eig, w_eig_turned, kG, w_accel, w_modal, w_conv, w0);
  EXPECT_NEAR(w_eig / w_modal, 1.0, 1e-6);
  EXPECT_NEAR(w_eig_turned / w_modal, 1.0, 1e-6);
  EXPECT_NEAR(w_sim / w_modal, 1.0, 2e-5);
  EXPECT_NEAR(w_sim / w_accel, 1.0, 2e-5);
  EXPECT_NEAR(w_conv / w0, 1.0, 2e-5);
  EXPECT_GT(w_sim, 1.3 * w0);  // clearly stiffened
}

}  // namespace
}  // namespace flexdyn::test
