// FlexDyn models linearized as plants (core/linear/model_linearization.h), against references
// that do not use the engine:
//  1. pendulum chain (samples/pendulum_chain.yaml) about its equilibrium: A, B and the tip-sensor
//     C against the chain's M, K written out by hand (absolute-angle rods, gravity and torsional
//     springs), eigenvalues from Eigen's generalized symmetric eigensolver on (K, M);
//  1b. four-bar linkage in gravity (samples/four_bar_pendulum.yaml), a closed loop: equilibrium
//     and frequency against the planar kinematics written by hand;
//  2. gravity-gradient satellite (samples/gravity_gradient_satellite.yaml) about its LVLH-aligned
//     equilibrium: pitch n sqrt(3 (Ix - Iz)/Iy) and the roll/yaw pair, roots of the quartic
//     s^4 + (1 + 3 k1 + k1 k3) n^2 s^2 + 4 k1 k3 n^4 = 0, k1 = (Iy - Iz)/Ix, k3 = (Iy - Ix)/Iz
//     (Hughes, "Spacecraft Attitude Dynamics", ch. 9), cross-checked with the eigenvalues of the
//     Euler equations linearized by hand in a circular orbit;
//  3. spinning cantilever (samples/spinning_beam.yaml): Southwell relations with the Rayleigh
//     coefficient of the exact clamped mode (as tests/validation/flexible/spinning_beam_test.cc);
//  4. linear (lsim, matrix exponential) vs nonlinear (core/integration/simulator) responses to a
//     small initial offset;
//  5. the report's quadratic-fit linearization vs the Richardson default;
//  plus `flexdyn-cli eig MODEL --equilibrium` end to end, and its error contract.
#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/integration/simulator.h"
#include "core/io/model_file.h"
#include "core/linear/model_linearization.h"
#include "core/linear/time_response.h"
#include "core/model/model.h"
#include "test_paths.h"
#include "unit/compile_text.h"

namespace flexdyn::test {
namespace {

using cd = std::complex<double>;

linear::StateSpace LinearizeSample(const std::string& path, linear::OperatingPointRequest::Kind kind,
                                   const linear::LinearizationOptions* options = nullptr,
                                   linear::LinearizationReport* report = nullptr) {
  Diagnostics d;
  linear::OperatingPointRequest req;
  req.model = CompileModelFile(path, &d);
  EXPECT_TRUE(req.model) << d.FormatAll();
  if (!req.model) return {};
  req.kind = kind;
  linear::StateSpace sys;
  linear::LinearizationReport local;
  EXPECT_TRUE(linear::LinearizeModel(req, options, &sys, report ? report : &local, &d)) << d.FormatAll();
  return sys;
}

int Index(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  EXPECT_NE(it, names.end()) << name;
  return static_cast<int>(it - names.begin());
}

// The eigenvalue of A nearest to s.
cd Nearest(const Eigen::VectorXcd& eig, const cd& s) {
  cd best = eig(0);
  for (Eigen::Index i = 1; i < eig.size(); ++i)
    if (std::abs(eig(i) - s) < std::abs(best - s)) best = eig(i);
  return best;
}

// ---- 1. Pendulum chain --------------------------------------------------------------------
constexpr int kLinks = 3;
constexpr double kG = 9.81, kM = 1.0, kL = 1.0;
const double kSpring[kLinks] = {30.0, 20.0, 10.0};

// M and K in the hinge (relative) angles theta: absolute angles phi = T theta (T lower
// triangular ones); rods: M_phi = sum_k m a_k a_k^T + diag(m l^2/12) with a_k the lever of link
// k's mass centre; gravity V = -sum m g x_cm, x_cm_k = sum_{j<k} l cos phi_j + l/2 cos phi_k.
void ChainMatrices(Eigen::MatrixXd* M, Eigen::MatrixXd* K) {
  Eigen::MatrixXd Mp = Eigen::MatrixXd::Zero(kLinks, kLinks), Kp = Mp;
  for (int k = 0; k < kLinks; ++k) {
    Eigen::VectorXd a = Eigen::VectorXd::Zero(kLinks);
    for (int j = 0; j < k; ++j) a(j) = kL;
    a(k) = kL / 2;
    Mp += kM * a * a.transpose();
    Mp(k, k) += kM * kL * kL / 12.0;
    Kp(k, k) = kM * kG * (kL / 2 + kL * (kLinks - 1 - k));
  }
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(kLinks, kLinks);
  for (int i = 0; i < kLinks; ++i)
    for (int j = 0; j <= i; ++j) T(i, j) = 1.0;
  *M = T.transpose() * Mp * T;
  *K = T.transpose() * Kp * T;
  for (int k = 0; k < kLinks; ++k) (*K)(k, k) += kSpring[k];
}

TEST(ModelPlant, PendulumChainMatchesHandWrittenChain) {
  const linear::StateSpace sys = LinearizeSample(SourcePath("samples/pendulum_chain.yaml"),
                                                 linear::OperatingPointRequest::Kind::kEquilibrium);
  ASSERT_EQ(sys.num_states(), 2 * kLinks);
  ASSERT_EQ(sys.num_inputs(), kLinks);
  Eigen::MatrixXd M, K;
  ChainMatrices(&M, &K);
  const Eigen::MatrixXd Minv = M.inverse();
  // A = [0 I; -M^-1 K 0], B = [0; M^-1] (hinge torques), relative to the largest entry.
  const Eigen::MatrixXd A21 = sys.A.bottomLeftCorner(kLinks, kLinks);
  const Eigen::MatrixXd B2 = sys.B.bottomRows(kLinks);
  EXPECT_LT((A21 + Minv * K).norm() / (Minv * K).norm(), 1e-8) << sys.A;
  EXPECT_LT((sys.A.topRightCorner(kLinks, kLinks) - Eigen::MatrixXd::Identity(kLinks, kLinks)).norm(), 1e-12);
  EXPECT_LT(sys.A.topLeftCorner(kLinks, kLinks).norm() + sys.A.bottomRightCorner(kLinks, kLinks).norm(), 1e-8);
  EXPECT_LT((B2 - Minv).norm() / Minv.norm(), 1e-8);
  EXPECT_LT(sys.B.topRows(kLinks).norm(), 1e-14);
  // III-20: the tip sensor y = l sum_k sin(phi_k) -> dy/dtheta = l (3, 2, 1).
  const int ry = Index(sys.output_names, "sensor.tip.pos_y");
  for (int k = 0; k < kLinks; ++k) EXPECT_NEAR(sys.C(ry, k), kL * (kLinks - k), 1e-8);
  // Eigenvalues +-i w, w^2 from (K, M).
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ge(K, M);
  const Eigen::VectorXcd eig = sys.A.eigenvalues();
  for (int k = 0; k < kLinks; ++k) {
    const double w = std::sqrt(ge.eigenvalues()(k));
    const cd s = Nearest(eig, cd(0.0, w));
    std::printf("pendulum chain mode %d: linearized %.12g %+.3g i  reference w = %.12g rad/s\n", k,
                s.imag(), s.real(), w);
    EXPECT_LT(std::abs(s - cd(0.0, w)) / w, 1e-7);
  }
}

// ---- 1b. Four-bar pendulum: a closed loop ----------------------------------------------------
// samples/four_bar_pendulum.yaml: crank a, coupler b, rocker c on ground d, slender rods, gravity
// along -y. Reference: planar four-bar kinematics by hand: the lower assembly branch by circle
// intersection, velocity ratios from the loop-closure derivative a w1 e^(i p1) + b w2 e^(i p2) =
// c w3 e^(i p3), potential V = g sum m y_cm; at a static equilibrium V'(p1) = 0 the linearized
// one-degree-of-freedom motion has w^2 = V''/M_eff.
constexpr double kA = 1, kB = 3, kC = 2, kD = 3, kG4 = 9.81;
constexpr double kM1 = 1, kM2 = 3, kM3 = 2;

struct FourBarPose {
  double p1, p2, p3;  // absolute angles of crank, coupler, rocker (rad)
  double k2, k3;      // w2 / w1, w3 / w1
};

FourBarPose Pose(double p1) {
  const Eigen::Vector2d B(kA * std::cos(p1), kA * std::sin(p1)), D(kD, 0);
  const double dist = (D - B).norm();
  const Eigen::Vector2d u = (D - B) / dist, perp(-u(1), u(0));
  const double along = (kB * kB - kC * kC + dist * dist) / (2 * dist);
  const Eigen::Vector2d C = B + along * u - std::sqrt(kB * kB - along * along) * perp;  // lower branch
  FourBarPose q;
  q.p1 = p1;
  q.p2 = std::atan2(C(1) - B(1), C(0) - B(0));
  q.p3 = std::atan2(C(1) - D(1), C(0) - D(0));
  q.k2 = kA * std::sin(q.p1 - q.p3) / (kB * std::sin(q.p3 - q.p2));
  q.k3 = kA * std::sin(q.p1 - q.p2) / (kC * std::sin(q.p3 - q.p2));
  return q;
}

double PotentialSlope(double p1) {  // dV/dp1, y_cm: 0.5 sin p1, a sin p1 + 1.5 sin p2, 1.0 sin p3
  const FourBarPose q = Pose(p1);
  return kG4 * (kM1 * 0.5 * std::cos(p1) + kM2 * (kA * std::cos(p1) + 1.5 * std::cos(q.p2) * q.k2) +
                kM3 * 1.0 * std::cos(q.p3) * q.k3);
}

double EffectiveInertia(double p1) {  // crank and rocker about their pivots, coupler about its cm
  const FourBarPose q = Pose(p1);
  const Eigen::Vector2d v_cm = kA * Eigen::Vector2d(-std::sin(p1), std::cos(p1)) +
                               1.5 * q.k2 * Eigen::Vector2d(-std::sin(q.p2), std::cos(q.p2));
  return 1.0 / 3.0 + kM2 * v_cm.squaredNorm() + (9.0 - kM2 * 1.5 * 1.5) * q.k2 * q.k2 +
         (8.0 / 3.0) * q.k3 * q.k3;
}

TEST(ModelPlant, FourBarPendulumClosedLoop) {
  const std::string path = SourcePath("samples/four_bar_pendulum.yaml");
  Diagnostics d;
  linear::OperatingPointRequest req;
  req.model = CompileModelFile(path, &d);
  ASSERT_TRUE(req.model) << d.FormatAll();
  req.kind = linear::OperatingPointRequest::Kind::kEquilibrium;
  linear::ModelLinearizationProblem problem;
  ASSERT_TRUE(linear::MakeModelLinearizationProblem(req, &problem, &d)) << d.FormatAll();
  const linear::StateSpace sys = linear::Linearize(problem.f, problem.t, problem.x0, problem.u0,
                                                   problem.state_names, problem.input_names,
                                                   problem.output_names);
  // One degree of freedom: the dependent positions are eliminated through the loop closure (no
  // closure-stabilization eigenvalues near -10 1/s).
  ASSERT_EQ(sys.num_states(), 2) << sys.A;
  // Reference equilibrium: Newton on V'(p1) = 0 from the sample's -80 deg.
  double p1 = -80.0 * M_PI / 180.0, h = 1e-5;
  for (int i = 0; i < 50; ++i) {
    const double v2 = (PotentialSlope(p1 + h) - PotentialSlope(p1 - h)) / (2 * h);
    p1 -= PotentialSlope(p1) / v2;
  }
  const double v2 = (PotentialSlope(p1 + h) - PotentialSlope(p1 - h)) / (2 * h);
  const double w_ref = std::sqrt(v2 / EffectiveInertia(p1));
  const FourBarPose q = Pose(p1);
  // The engine's equilibrium in its tree coordinates (crank_pivot, crank_coupler, coupler_rocker).
  const Eigen::VectorXd& y = problem.model_state;
  EXPECT_NEAR(y(0), q.p1, 1e-9);
  EXPECT_NEAR(y(0) + y(1), q.p2, 1e-9);
  EXPECT_NEAR(y(0) + y(1) + y(2), q.p3, 1e-9);
  const Eigen::VectorXcd eig = sys.A.eigenvalues();
  const cd s = Nearest(eig, cd(0, w_ref));
  std::printf("four-bar pendulum: equilibrium crank %.10f rad (ref %.10f), w = %.12g %+.2g i "
              "(reference %.12g rad/s)\n", y(0), q.p1, s.imag(), s.real(), w_ref);
  EXPECT_LT(std::abs(s - cd(0, w_ref)) / w_ref, 1e-7);
}

// ---- 2. Gravity-gradient satellite ----------------------------------------------------------
TEST(ModelPlant, GravityGradientLibrationFrequencies) {
  const std::string path = SourcePath("samples/gravity_gradient_satellite.yaml");
  const linear::StateSpace sys = LinearizeSample(path, linear::OperatingPointRequest::Kind::kEquilibrium);
  const double Ix = 1000, Iy = 1200, Iz = 400;  // the sample's roll, pitch, yaw inertias
  const double n = std::sqrt(3.986004418e14 / std::pow(7.0e6, 3));
  // Hughes ch. 9: pitch and the roll/yaw quartic.
  const double w_pitch = n * std::sqrt(3 * (Ix - Iz) / Iy);
  const double k1 = (Iy - Iz) / Ix, k3 = (Iy - Ix) / Iz;
  const double b = 1 + 3 * k1 + k1 * k3, c = 4 * k1 * k3;
  const double w_ry1 = n * std::sqrt((b - std::sqrt(b * b - 4 * c)) / 2);
  const double w_ry2 = n * std::sqrt((b + std::sqrt(b * b - 4 * c)) / 2);
  // Cross-check of the quartic: body-frame errors dtheta about LVLH, w0 = (0, -n, 0):
  // dtheta_dot = dw - w0 x dtheta, I dw_dot = -w0 x I dw + (I w0) x dw + 3 n^2 diag(Iz-Iy, Iz-Ix, 0) dtheta.
  auto cross = [](const Eigen::Vector3d& a) {
    Eigen::Matrix3d m;
    m << 0, -a(2), a(1), a(2), 0, -a(0), -a(1), a(0), 0;
    return m;
  };
  const Eigen::Matrix3d I = Eigen::Vector3d(Ix, Iy, Iz).asDiagonal();
  const Eigen::Vector3d w0(0, -n, 0);
  Eigen::MatrixXd Ah(6, 6);
  Ah << -cross(w0), Eigen::Matrix3d::Identity(),
      I.inverse() * Eigen::Vector3d(3 * n * n * (Iz - Iy), 3 * n * n * (Iz - Ix), 0).asDiagonal(),
      I.inverse() * (-cross(w0) * I + cross(I * w0));
  const Eigen::VectorXcd eh = Ah.eigenvalues();
  for (double w : {w_pitch, w_ry1, w_ry2}) EXPECT_LT(std::abs(Nearest(eh, cd(0, w)) - cd(0, w)) / w, 1e-12);
  // The linearized model: the attitude block is 6 x 6 of the 12 states; compare the full A.
  ASSERT_EQ(sys.num_states(), 12);
  Index(sys.state_names, "hinge.orbit.dtheta_y");
  const Eigen::VectorXcd eig = sys.A.eigenvalues();
  const char* label[3] = {"pitch", "roll/yaw 1", "roll/yaw 2"};
  int i = 0;
  for (double w : {w_pitch, w_ry1, w_ry2}) {
    const cd s = Nearest(eig, cd(0, w));
    std::printf("gravity gradient %s: linearized %.12g n %+.2g i, reference %.12g n\n", label[i++],
                s.imag() / n, s.real() / n, w / n);
    EXPECT_LT(std::abs(s - cd(0, w)) / w, 1e-6);
  }
}

// ---- 3. Spinning cantilever ---------------------------------------------------------------
constexpr double kBL = 10.0, kMu = 1.2, kEIz = 14000.0, kEIy = 56000.0, kOmega = 3.0;
constexpr double kBetaL = 1.8751040687;  // first root of cos x cosh x = -1

double RayleighAlpha() {  // Rayleigh quotient of T(x) = mu Omega^2 (L^2 - x^2)/2 over the exact mode
  const double bb = kBetaL / kBL;
  const double s = (std::cosh(kBetaL) + std::cos(kBetaL)) / (std::sinh(kBetaL) + std::sin(kBetaL));
  double num = 0.0, den = 0.0;
  const int n = 4000;
  for (int i = 0; i <= n; ++i) {  // Simpson's rule
    const double x = kBL * i / n, w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    const double slope = bb * (std::sinh(bb * x) + std::sin(bb * x) - s * (std::cosh(bb * x) - std::cos(bb * x)));
    const double phi = std::cosh(bb * x) - std::cos(bb * x) - s * (std::sinh(bb * x) - std::sin(bb * x));
    num += w * 0.5 * kMu * (kBL * kBL - x * x) * slope * slope;
    den += w * kMu * phi * phi;
  }
  return num / den;
}

TEST(ModelPlant, SpinningBeamFollowsSouthwell) {
  const linear::StateSpace sys = LinearizeSample(SourcePath("samples/spinning_beam.yaml"),
                                                 linear::OperatingPointRequest::Kind::kEquilibrium);
  ASSERT_EQ(sys.num_states(), 8);
  const Eigen::VectorXcd eig = sys.A.eigenvalues();
  std::vector<double> w;
  for (Eigen::Index i = 0; i < eig.size(); ++i) {
    EXPECT_LT(std::abs(eig(i).real()), 1e-6 * std::abs(eig(i)));  // undamped, stable
    if (eig(i).imag() > 0) w.push_back(eig(i).imag());
  }
  ASSERT_EQ(w.size(), 4u);
  std::sort(w.begin(), w.end());
  const double alpha = RayleighAlpha();
  const double w0c = kBetaL * kBetaL * std::sqrt(kEIz / (kMu * std::pow(kBL, 4)));
  const double w0f = kBetaL * kBetaL * std::sqrt(kEIy / (kMu * std::pow(kBL, 4)));
  const double chord = std::sqrt(w0c * w0c + (alpha - 1) * kOmega * kOmega);
  const double flap = std::sqrt(w0f * w0f + alpha * kOmega * kOmega);
  std::printf("spinning beam: chordwise %.6f vs Southwell %.6f, flapwise %.6f vs %.6f rad/s (alpha %.4f)\n",
              w[0], chord, w[1], flap, alpha);
  // 0.5 %: the 2-mode-per-plane Ritz model of the FE beam lies between the exact alpha and the
  // 1-mode Rayleigh value (same bound as the nonlinear-run test of this sample).
  EXPECT_NEAR(w[0] / chord, 1.0, 5e-3);
  EXPECT_NEAR(w[1] / flap, 1.0, 5e-3);
  // Clearly stiffened (without stiffening the chordwise w would be sqrt(w0^2 - Omega^2)).
  EXPECT_GT(w[0], std::sqrt(w0c * w0c + 0.15 * kOmega * kOmega));
}

// ---- 4. Linear vs nonlinear ---------------------------------------------------------------
// Nonlinear run from the model's initial state vs lsim from the same offset about the
// equilibrium; `columns` are compared (nonlinear result column, linear output name).
// Returns the largest difference relative to the column's largest deviation from the operating
// point, which must stay below `relative_tolerance` (absolute 1e-12 for columns that do not move).
double CompareLinearNonlinear(const std::string& path, double t_end, double dt,
                              const std::vector<std::pair<std::string, std::string>>& columns,
                              double relative_tolerance) {
  Diagnostics d;
  const ModelSpec spec = io::ReadModelFile(path, &d);
  const std::shared_ptr<const Model> model = Compile(spec, CompileOptions{}, &d);
  EXPECT_TRUE(model) << d.FormatAll();
  if (!model) return 1.0;
  integration::SimulationOptions so = integration::SimulationOptions::FromSpec(model->simulation());
  so.t_end = t_end;
  so.output_step = dt;
  integration::TimeHistory history;
  EXPECT_EQ(integration::Simulate(model, so, &history).status, integration::RunStatus::kCompleted);

  linear::OperatingPointRequest req;
  req.model = model;  // the model of the nonlinear run
  req.kind = linear::OperatingPointRequest::Kind::kEquilibrium;
  linear::ModelLinearizationProblem problem;
  EXPECT_TRUE(linear::MakeModelLinearizationProblem(req, &problem, &d)) << d.FormatAll();
  if (!problem.f) return 1.0;
  const linear::StateSpace sys = linear::Linearize(problem.f, problem.t, problem.x0, problem.u0,
                                                   problem.state_names, problem.input_names,
                                                   problem.output_names);
  // Initial perturbation in the linear states: z(initial state) - z(equilibrium). Rotation
  // entries: 2 vec(q_eq^-1 q_0).
  Eigen::VectorXd z0 = Eigen::VectorXd::Zero(sys.num_states());
  const std::vector<std::string> names = model->state_names();
  const Eigen::VectorXd& y_init = model->initial_state();
  for (int i = 0; i < model->num_states(); ++i) {
    const auto it = std::find(sys.state_names.begin(), sys.state_names.end(), names[i]);
    if (it != sys.state_names.end()) z0(it - sys.state_names.begin()) = y_init(i) - problem.model_state(i);
  }
  for (int k : model->tree_order()) {
    const Hinge& h = model->hinge(k);
    if (!h.quaternion) continue;
    const int o = h.q_offset;
    const Eigen::Quaterniond qe(problem.model_state(o), problem.model_state(o + 1),
                                problem.model_state(o + 2), problem.model_state(o + 3));
    const Eigen::Quaterniond q0(y_init(o), y_init(o + 1), y_init(o + 2), y_init(o + 3));
    Eigen::Quaterniond dq = qe.conjugate() * q0;
    if (dq.w() < 0) dq.coeffs() *= -1.0;
    z0.segment<3>(Index(sys.state_names, "hinge." + h.name + ".dtheta_x")) = 2.0 * dq.vec();
  }
  linear::TimeResponseOptions to;
  to.t_final_s = t_end;
  to.dt_s = dt;
  to.x0 = z0;
  linear::InputSignal none;
  none.amplitude = 0.0;
  const linear::TimeResponse lin = linear::CalcTimeResponse(sys, {0}, none, to);
  const Eigen::MatrixXd nl = history.Snapshot();
  EXPECT_EQ(nl.rows(), static_cast<Eigen::Index>(lin.t_s.size()));
  if (nl.rows() != static_cast<Eigen::Index>(lin.t_s.size())) return 1.0;
  double worst = 0.0;
  for (const auto& [nl_col, lin_out] : columns) {
    const int cn = history.ColumnIndex(nl_col);
    EXPECT_GE(cn, 0) << nl_col;
    if (cn < 0) return 1.0;
    const int cl = Index(sys.output_names, lin_out);
    // Operating-point value of the output (the linear outputs are y(x0) + C dz).
    double y_op = 0.0;
    {
      Eigen::VectorXd xd, yy;
      problem.f(problem.t, problem.x0, problem.u0, &xd, &yy);
      y_op = yy(cl);
    }
    double err = 0.0, amplitude = 0.0;
    for (Eigen::Index r = 0; r < nl.rows(); ++r) {
      err = std::max(err, std::abs(nl(r, cn) - (y_op + lin.y(r, cl))));
      amplitude = std::max(amplitude, std::abs(nl(r, cn) - y_op));
    }
    std::printf("linear vs nonlinear, %s: max |difference| = %.3g, amplitude %.3g (relative %.3g)\n",
                nl_col.c_str(), err, amplitude, amplitude > 0 ? err / amplitude : 0.0);
    EXPECT_LT(err, relative_tolerance * amplitude + 1e-12) << nl_col;
    if (amplitude > 0) worst = std::max(worst, err / amplitude);
  }
  return worst;
}

// The pendulum chain from offsets of amplitude a along a mix of modes.
std::string SmallOffsetChain(double a, const std::string& name) {
  std::ifstream in(SourcePath("samples/pendulum_chain.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  char buf[3][64];
  std::snprintf(buf[0], 64, "initial: %.17g", a);
  std::snprintf(buf[1], 64, "initial: %.17g", -0.6 * a);
  std::snprintf(buf[2], 64, "initial: %.17g", 0.4 * a);
  const char* from[3] = {"initial: 0.05", "initial: -0.03", "initial: 0.02"};
  for (int i = 0; i < 3; ++i) {
    const size_t p = yaml.find(from[i]);
    EXPECT_NE(p, std::string::npos) << from[i];
    if (p != std::string::npos) yaml.replace(p, std::string(from[i]).size(), buf[i]);
  }
  const std::string path = ScratchPath(name + ".yaml");
  std::ofstream(path) << yaml;
  return path;
}

TEST(ModelPlant, LinearMatchesNonlinearPendulumChain) {
  // Offsets a = 1e-3 rad: the neglected terms are O(a^2) relative (cos/sin of the angles in the
  // kinetic coupling and gravity), and over 5 s the fastest mode turns 110 rad, so the phase
  // drift is ~110 a^2 = 1e-4 of the amplitude; 5e-4 leaves a margin, while a wrong A gives O(1).
  // Halving a must cut the relative difference ~4x (it is a nonlinear effect, not an error of A).
  const std::vector<std::pair<std::string, std::string>> cols = {
      {"hinge.h1.theta3", "hinge.h1.theta3"},
      {"hinge.h3.theta3_dot", "hinge.h3.theta3_dot"},
      {"sensor.tip.pos_y", "sensor.tip.pos_y"}};
  const double rel1 = CompareLinearNonlinear(SmallOffsetChain(1e-3, "chain_a1"), 5.0, 0.01, cols, 5e-4);
  const double rel2 = CompareLinearNonlinear(SmallOffsetChain(5e-4, "chain_a2"), 5.0, 0.01, cols, 5e-4);
  std::printf("pendulum chain: relative difference %.3g at a = 1e-3, %.3g at a = 5e-4 (ratio %.2f)\n",
              rel1, rel2, rel1 / rel2);
  EXPECT_GT(rel1 / rel2, 3.0);
  EXPECT_LT(rel1 / rel2, 5.0);
}

TEST(ModelPlant, LinearMatchesNonlinearGravityGradient) {
  // The sample's 0.002 rad pitch offset, one libration period (4759 s): the linear model lives in
  // the LVLH-turning body frame, the nonlinear run in N. The pitch equation has sin(2 theta)/2:
  // frequency shift ~ a^2/3 = 1.3e-6 relative, a phase drift ~ 1e-5 rad over a period, i.e.
  // ~1e-5 of the amplitude; 1e-4 leaves a margin. Roll must stay exactly 0 in both.
  CompareLinearNonlinear(SourcePath("samples/gravity_gradient_satellite.yaml"), 4800.0, 10.0,
                         {{"sensor.attitude.lvlh_theta2", "sensor.attitude.lvlh_theta2"},
                          {"sensor.attitude.lvlh_theta1", "sensor.attitude.lvlh_theta1"}},
                         1e-4);
}

// ---- 5. Report method vs Richardson -------------------------------------------------------
// Worst difference between the two linearizations, per column of [A B; C D] relative to that
// column's largest Richardson entry.
double CompareMethods(const std::string& path, linear::StateSpace* rich_out,
                      bool report_converges = true) {
  linear::LinearizationOptions rep_opt;
  rep_opt.method = linear::LinearizationOptions::Method::kReportQuadratic;
  rep_opt.significant_digits = 5;
  linear::LinearizationReport rep_report, rich_report;
  const auto kind = linear::OperatingPointRequest::Kind::kEquilibrium;
  const linear::StateSpace rep = LinearizeSample(path, kind, &rep_opt, &rep_report);
  const linear::StateSpace rich = LinearizeSample(path, kind, nullptr, &rich_report);
  EXPECT_EQ(rep_report.converged, report_converges) << path;
  EXPECT_TRUE(rich_report.converged) << path;
  Eigen::MatrixXd P(rep.num_states() + rep.num_outputs(), rep.num_states() + rep.num_inputs());
  Eigen::MatrixXd Q(rich.num_states() + rich.num_outputs(), rich.num_states() + rich.num_inputs());
  if (P.rows() != Q.rows() || P.cols() != Q.cols()) return 1.0;
  P << rep.A, rep.B, rep.C, rep.D;
  Q << rich.A, rich.B, rich.C, rich.D;
  double worst = 0.0;
  for (Eigen::Index j = 0; j < P.cols(); ++j) {
    const double scale = Q.col(j).cwiseAbs().maxCoeff();
    if (scale == 0.0) continue;
    worst = std::max(worst, (P.col(j) - Q.col(j)).cwiseAbs().maxCoeff() / scale);
  }
  std::printf("report vs Richardson on %s: worst column-relative difference %.3g (%d vs %d "
              "evaluations)\n", path.c_str(), worst, rep_report.num_evaluations,
              rich_report.num_evaluations);
  *rich_out = rich;
  return worst;
}

TEST(ModelPlant, ReportMethodAgreesWithRichardson) {
  // CR-144020 III-6..III-17 with 5 significant digits vs Ridders/Richardson (~10 digits): each
  // element of [A B; C D] must agree to 5 digits of its column's scale (halving stops when two
  // successive estimates agree to 5 digits, so the report method's own error is below ~1e-5).
  // Independent check of the Richardson result: the hand-written chain (test 1).
  linear::StateSpace rich;
  EXPECT_LT(CompareMethods(SourcePath("samples/pendulum_chain.yaml"), &rich), 1e-5);
  Eigen::MatrixXd M, K;
  ChainMatrices(&M, &K);
  const Eigen::MatrixXd A21 = rich.A.bottomLeftCorner(kLinks, kLinks);
  EXPECT_LT((A21 + M.inverse() * K).norm() / (M.inverse() * K).norm(), 1e-8);
  EXPECT_LT(CompareMethods(SourcePath("samples/gravity_gradient_satellite.yaml"), &rich), 1e-5);
  // The spinning beam's modal rows carry entries that are zero up to truncation error: the
  // per-element test never settles on them, so the report method does not converge there; it
  // must then return its least-changing estimate (not the last one, at round-off), which still
  // agrees to ~5 digits. Before that fix its bending frequencies were 70.7 and 80.2 rad/s
  // instead of 24.8 and 48.2.
  EXPECT_LT(CompareMethods(SourcePath("samples/spinning_beam.yaml"), &rich, false), 1e-5);
}

// ---- CLI end to end -------------------------------------------------------------------------
TEST(ModelPlant, CliEigOnModelAtEquilibrium) {
  std::string out;
  ASSERT_EQ(RunCli("eig " + SourcePath("samples/pendulum_chain.yaml") + " --equilibrium", &out), 0) << out;
  std::istringstream in(out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "re,im,wn_rad_s,freq_Hz,zeta,tau_s") << out;
  std::vector<double> wn;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<double> v;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) v.push_back(std::strtod(cell.c_str(), nullptr));
    if (v.size() >= 3 && v[1] > 0) wn.push_back(v[2]);
  }
  Eigen::MatrixXd M, K;
  ChainMatrices(&M, &K);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ge(K, M);
  ASSERT_EQ(wn.size(), 3u) << out;
  std::sort(wn.begin(), wn.end());
  for (int k = 0; k < kLinks; ++k) EXPECT_NEAR(wn[k] / std::sqrt(ge.eigenvalues()(k)), 1.0, 1e-7) << out;
  // Gravity-gradient satellite: the pitch libration n sqrt(3 (Ix - Iz)/Iy) is among the rows.
  ASSERT_EQ(RunCli("eig " + SourcePath("samples/gravity_gradient_satellite.yaml") + " --equilibrium", &out), 0) << out;
  const double n = std::sqrt(3.986004418e14 / std::pow(7.0e6, 3)), w_pitch = n * std::sqrt(1.5);
  EXPECT_NE(out.find(",0.0013202842951"), std::string::npos) << out << " pitch " << w_pitch;
  EXPECT_NEAR(w_pitch, 0.0013202842951, 1e-13);
}

TEST(ModelPlant, CliReportsMissingEquilibriumAndBadStateFile) {
  std::string out;
  // Constant loads on free bodies: no steady state; the message names the residual rate.
  EXPECT_EQ(RunCli("eig " + SourcePath("samples/torqued_rigid_bodies.yaml") + " --equilibrium", &out), 1);
  EXPECT_NE(out.find("no equilibrium found"), std::string::npos) << out;
  EXPECT_NE(out.find("of 'hinge.b"), std::string::npos) << out;  // a speed of box_free/ball_free
  const std::string bad = ScratchPath("bad_state.txt");
  std::ofstream(bad) << "0 0 0\n";
  EXPECT_EQ(RunCli("eig " + SourcePath("samples/pendulum_chain.yaml") + " --state " + bad, &out), 1);
  EXPECT_NE(out.find("needs one row or column of 6 values"), std::string::npos) << out;
  EXPECT_EQ(RunCli("eig " + SourcePath("samples/pendulum_chain.yaml") + " --equilibrium --at-time 1", &out), 1);
  EXPECT_NE(out.find("at most one of"), std::string::npos) << out;
}


// Reference: momentum wheels in the linear plant. (1) A bus free to turn about z only (I_z = 10
// kg m^2 incl. the locked wheel, J_s = 0.5) linearized with the wheel's motor torque as an input:
// (I_z - J_s) w_dot = -T and theta_ddot = T I_z / (J_s (I_z - J_s)) (momentum_wheel_test's closed
// form) give the two B entries. (2) The gyrostat of momentum_wheel_test (I = 400, 300, 200,
// spin 0.5 rad/s about the intermediate axis): linearized about its steady spin, the nutation
// eigenvalues are +-i wn (stable, h = 2 h_crit) or +-sigma (unstable, h = h_crit / 2) with
// wn^2 = -sigma^2 = (I2 W + h - I3 W)(I2 W + h - I1 W) / (I1 I3).
TEST(ModelPlant, MomentumWheelTorqueInputAndGyrostatNutation) {
  const std::string single = ScratchPath("plant_single_axis_wheel.yaml");
  std::ofstream(single) << R"(flexdyn_model: 1
name: plant_single_axis_wheel
bodies:
  - {name: bus, mass: 50 kg, inertia: {xx: 12, yy: 11, zz: 10}}
hinges:
  - {name: pivot, p: {body: inertial}, q: {body: bus}, type: revolute, axis: 3}
sensors:
  - {name: mount, body: bus, position: [0.3, 0.1, 0]}
wheels:
  - {name: rw, sensor: mount, spin_axis: n, spin_inertia: 0.5, transverse_inertia: 0.3, initial_speed: 20}
)";
  const linear::StateSpace sys =
      LinearizeSample(single, linear::OperatingPointRequest::Kind::kInitialState);
  const int u = Index(sys.input_names, "wheel.rw.torque");
  EXPECT_NEAR(sys.B(Index(sys.state_names, "hinge.pivot.theta3_dot"), u), -1.0 / 9.5, 1e-9);
  EXPECT_NEAR(sys.B(Index(sys.state_names, "wheel.rw.speed"), u), 10.0 / (0.5 * 9.5), 1e-9);

  const double I1 = 400.0, I2 = 300.0, I3 = 200.0, W = 0.5, J_s = 0.5;
  for (const double factor : {2.0, 0.5}) {
    const double h = factor * (I1 - I2) * W;
    // The bus spinning about its intermediate axis with a wheel along it: constant speed, or
    // free (variable-speed, torque-free) about the equilibrium the program finds, whose spin
    // rate is a speed and must be held (to first order the criterion is the same, h entering
    // the nutation equations only at second order).
    auto write_gyrostat = [&](const std::string& name, const std::string& wheel_mode) {
      const std::string path = ScratchPath(name + ".yaml");
      std::ofstream(path) << "flexdyn_model: 1\nname: " << name << R"(
bodies:
  - {name: bus, mass: 500 kg, inertia: {xx: 400, yy: 300, zz: 200}}
hinges:
  - {name: float, p: {body: inertial}, q: {body: bus}, type: free, coordinates: {theta2: {rate: 0.5}}}
sensors:
  - {name: mount, body: bus, position: [0, 0, 0]}
wheels:
  - {name: rw, sensor: mount, spin_axis: m, spin_inertia: 0.5, transverse_inertia: 0.3,
     )" << wheel_mode << "initial_speed: " << h / J_s << "}\n";
      return path;
    };
    const linear::StateSpace g = LinearizeSample(write_gyrostat("plant_gyrostat", "constant_speed: true, "),
                                                 linear::OperatingPointRequest::Kind::kInitialState);
    const std::string free_path = write_gyrostat("plant_gyrostat_free_wheel", "");
    const linear::StateSpace gf = LinearizeSample(free_path, linear::OperatingPointRequest::Kind::kEquilibrium);
    const double lambda2 = -(I2 * W + h - I3 * W) * (I2 * W + h - I1 * W) / (I1 * I3);
    const cd expected = lambda2 < 0.0 ? cd(0.0, std::sqrt(-lambda2)) : cd(std::sqrt(lambda2), 0.0);
    for (const linear::StateSpace* sys_g : {&g, &gf}) {
      const Eigen::VectorXcd eig = sys_g->A.eigenvalues();
      double nearest = 1e300;
      for (Eigen::Index i = 0; i < eig.size(); ++i) nearest = std::min(nearest, std::abs(eig(i) - expected));
      std::printf("gyrostat h = %.1f h_crit (%s wheel): nutation eigenvalue %s, nearest computed at %.2e\n",
                  factor, sys_g == &g ? "constant-speed" : "free", lambda2 < 0.0 ? "imaginary" : "real",
                  nearest);
      EXPECT_LT(nearest, 1e-6 * std::abs(expected));
    }
  }
}

}  // namespace
}  // namespace flexdyn::test
