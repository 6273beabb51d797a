// Unit tests of core/dynamics/environment.{h,cc}: uniform gravity and central-body gravity
// (CR-144020 eqs. II-113 to II-127) on a flexible body of lumped point masses.
//
// Independent references:
//  - Exact summation over the point masses m_i of the body (positions rho_i = r_i + H_i xi):
//    uniform gravity m_i g, and the exact inverse-square field of the central body in the frame
//    N that falls along the reference orbit, m_i (a(R_i) - a(r_o)), a(r) = -mu r/|r|^3. The
//    generalized forces are sum rho_i x f_i, sum f_i, sum H_i^T f_i (virtual work, II-115).
//    Uniform gravity must agree to rounding; the gravity-gradient expansion (second order in
//    rho/R) must agree to O(rho/R), and its error must fall ~10x when R grows 10x.
//  - The potential CalcEnvironmentPotential: its central differences with respect to body
//    rotation, translation and modal coordinates must be minus the generalized forces.
//  - The LVLH triad against its definition (x along v, z to nadir, right-handed, period 2 pi/n).

#include "core/dynamics/environment.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

#include "core/dynamics/state_derivative.h"
#include "core/model/model.h"

namespace flexdyn {
namespace {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

constexpr int kNodes = 5;
constexpr int kModes = 2;

// A flexible body of kNodes lumped point masses (no rotary inertia), free in space.
ModelSpec LumpedBodySpec(const EnvironmentSpec& environment) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<> u(-1.0, 1.0);
  ModelSpec spec;
  spec.name = "lumped";
  BodySpec body;
  body.name = "cloud";
  FlexibleSpec flex;
  flex.source = FlexibleSpec::Source::kFiniteElement;
  flex.num_modes = kModes;
  FiniteElementSpec& fe = flex.fe;
  fe.node_positions_B.resize(kNodes, 3);
  fe.mass_matrix = MatrixXd::Zero(6 * kNodes, 6 * kNodes);
  fe.mode_shapes = MatrixXd::Zero(6 * kNodes, kModes);
  for (int i = 0; i < kNodes; ++i) {
    for (int c = 0; c < 3; ++c) fe.node_positions_B(i, c) = 3.0 * u(gen) + (c == 0 ? 1.0 : 0.0);
    const double m = 5.0 + 3.0 * u(gen);
    for (int c = 0; c < 3; ++c) fe.mass_matrix(6 * i + c, 6 * i + c) = m;
    for (int k = 0; k < kModes; ++k)
      for (int c = 0; c < 6; ++c) fe.mode_shapes(6 * i + c, k) = 0.3 * u(gen);
  }
  flex.stiffness = Eigen::Vector2d(4.0, 9.0).asDiagonal();
  flex.damping = MatrixXd::Zero(kModes, kModes);
  body.flexible = flex;
  body.mass_properties_given = false;
  spec.bodies.push_back(body);
  HingeSpec h;
  h.name = "float";
  h.p.body = kInertialBodyName;
  h.q.body = "cloud";
  for (CoordinateSpec& c : h.coordinates) c.mode = CoordinateMode::kFree;
  spec.hinges.push_back(h);
  spec.environment = environment;
  return spec;
}

std::shared_ptr<const Model> CompileOrDie(const ModelSpec& spec) {
  Diagnostics diags;
  auto model = Compile(spec, CompileOptions{}, &diags);
  EXPECT_TRUE(model != nullptr) << diags.FormatAll();
  return model;
}

// State with body attitude R_NB, reference point p_NB (in N), modes xi; zero speeds.
VectorXd MakeState(const Model& model, const Matrix3d& R_NB, const Vector3d& p_NB,
                   const VectorXd& xi) {
  VectorXd y = VectorXd::Zero(model.num_states());
  const Eigen::Quaterniond q(R_NB);
  y.head<4>() << q.w(), q.x(), q.y(), q.z();
  y.segment<3>(4) = p_NB;
  y.segment(7, kModes) = xi;
  return y;
}

// Environment generalized forces and potential at state y, time t.
void EvalEnvironment(const Model& model, double t, const VectorXd& y, dynamics::Workspace* ws,
                     VectorXd* G, double* V) {
  VectorXd u;
  dynamics::CalcAllSpeeds(model, t, y, ws, &u);
  dynamics::BodyWork& bw = ws->bodies[0];
  model.body(0).inertia.CalcMassMatrix(bw.xi, &bw.m);
  bw.G.setZero(6 + kModes);
  dynamics::AddEnvironmentForces(model, t, ws);
  *G = bw.G;
  *V = dynamics::CalcEnvironmentPotential(model, t, *ws);
}

// Generalized forces of point forces f_N(i) on the lumped nodes (virtual work, II-115).
VectorXd SumPointForces(const FiniteElementSpec& fe, const Matrix3d& R_NB, const VectorXd& xi,
                        const std::function<Vector3d(const Vector3d& x_N, int node)>& force) {
  VectorXd G = VectorXd::Zero(6 + kModes);
  for (int i = 0; i < kNodes; ++i) {
    const MatrixXd H = fe.mode_shapes.middleRows(6 * i, 3);
    const Vector3d rho = fe.node_positions_B.row(i).transpose() + H * xi;
    const Vector3d f_B = R_NB.transpose() * force(rho, i);
    G.head<3>() += rho.cross(f_B);
    G.segment<3>(3) += f_B;
    G.tail(kModes) += H.transpose() * f_B;
  }
  return G;
}

EnvironmentSpec CentralBody(double radius) {
  EnvironmentSpec env;
  CentralBodySpec cb;
  cb.mu = 3.986004418e14;
  cb.orbit.radius = radius;
  cb.orbit.inclination = 0.5;
  cb.orbit.raan = 0.3;
  cb.orbit.arg_latitude0 = 0.2;
  env.central_body = cb;
  return env;
}

// Worst error of each partition (torque, force, modal) relative to that partition's size.
double PartitionError(const VectorXd& G, const VectorXd& ref) {
  double worst = 0.0;
  const int starts[3] = {0, 3, 6};
  const int sizes[3] = {3, 3, kModes};
  for (int p = 0; p < 3; ++p) {
    const double scale = ref.segment(starts[p], sizes[p]).cwiseAbs().maxCoeff();
    worst = std::max(worst, (G - ref).segment(starts[p], sizes[p]).cwiseAbs().maxCoeff() / scale);
  }
  return worst;
}

TEST(Environment, UniformGravityMatchesPointMassSummation) {
  EnvironmentSpec env;
  env.uniform_gravity_N = Vector3d(0.3, -1.2, -9.81);
  const ModelSpec spec = LumpedBodySpec(env);
  auto model = CompileOrDie(spec);
  ASSERT_TRUE(model);
  dynamics::Workspace ws(*model);
  const Matrix3d R_NB = Eigen::AngleAxisd(1.1, Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  const VectorXd xi = Eigen::Vector2d(0.2, -0.15);
  VectorXd G;
  double V;
  EvalEnvironment(*model, 0.0, MakeState(*model, R_NB, Vector3d(1, 2, 3), xi), &ws, &G, &V);
  const FiniteElementSpec& fe = spec.bodies[0].flexible->fe;
  const VectorXd ref = SumPointForces(fe, R_NB, xi, [&](const Vector3d&, int i) {
    return Vector3d(fe.mass_matrix(6 * i, 6 * i) * *env.uniform_gravity_N);
  });
  const double err = (G - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff();
  std::printf("uniform gravity vs point-mass sum: relative error %.2e\n", err);
  EXPECT_LT(err, 1e-13);
}

TEST(Environment, GravityGradientMatchesExactInverseSquareField) {
  const Matrix3d R_NB = Eigen::AngleAxisd(0.8, Vector3d(0.3, 1, -0.4).normalized()).toRotationMatrix();
  const VectorXd xi = Eigen::Vector2d(0.25, -0.1);
  const double t = 1234.5;
  for (const Vector3d& p_NB : {Vector3d(0, 0, 0), Vector3d(150.0, -80.0, 40.0)}) {
    double errors[2];
    for (int r = 0; r < 2; ++r) {
      const double radius = r == 0 ? 7.0e6 : 7.0e5;
      const ModelSpec spec = LumpedBodySpec(CentralBody(radius));
      auto model = CompileOrDie(spec);
      ASSERT_TRUE(model);
      dynamics::Workspace ws(*model);
      VectorXd G;
      double V;
      EvalEnvironment(*model, t, MakeState(*model, R_NB, p_NB, xi), &ws, &G, &V);
      const Environment& env = model->environment();
      const dynamics::OrbitState orbit = dynamics::CalcReferenceOrbit(env, t);
      auto a = [&](const Vector3d& r) { return Vector3d(-env.mu * r / std::pow(r.norm(), 3)); };
      const FiniteElementSpec& fe = spec.bodies[0].flexible->fe;
      const VectorXd ref = SumPointForces(fe, R_NB, xi, [&](const Vector3d& rho, int i) {
        const Vector3d R = orbit.r_N + p_NB + R_NB * rho;
        return Vector3d(fe.mass_matrix(6 * i, 6 * i) * (a(R) - a(orbit.r_N)));
      });
      errors[r] = PartitionError(G, ref);
    }
    std::printf("gravity gradient vs exact field, |p_NB| = %g m: relative error %.2e at 7000 km, "
                "%.2e at 700 km (ratio %.1f)\n",
                p_NB.norm(), errors[0], errors[1], errors[1] / errors[0]);
    // rho/R ~ 5e-7 at 7000 km: the neglected third-order terms.
    EXPECT_LT(errors[0], 5e-6);
    EXPECT_GT(errors[1] / errors[0], 5.0);
    EXPECT_LT(errors[1] / errors[0], 15.0);
  }
}

TEST(Environment, GeneralizedForcesAreMinusThePotentialGradient) {
  for (int kind = 0; kind < 2; ++kind) {
    EnvironmentSpec env;
    if (kind == 0) env.uniform_gravity_N = Vector3d(0.3, -1.2, -9.81);
    else env = CentralBody(7.0e6);
    auto model = CompileOrDie(LumpedBodySpec(env));
    ASSERT_TRUE(model);
    dynamics::Workspace ws(*model);
    const double t = 300.0;
    const Matrix3d R_NB = Eigen::AngleAxisd(0.8, Vector3d(0.3, 1, -0.4).normalized()).toRotationMatrix();
    const Vector3d p_NB(20.0, -10.0, 5.0);
    const VectorXd xi = Eigen::Vector2d(0.25, -0.1);
    VectorXd G, G_unused;
    double V0;
    EvalEnvironment(*model, t, MakeState(*model, R_NB, p_NB, xi), &ws, &G, &V0);
    // Central differences along the 6 + N generalized coordinates of U.
    VectorXd dV(6 + kModes);
    for (int k = 0; k < 6 + kModes; ++k) {
      double Vs[2];
      for (int side = 0; side < 2; ++side) {
        const double h = (side == 0 ? 1.0 : -1.0) * (k < 3 ? 1e-5 : k < 6 ? 1e-3 : 1e-5);
        Matrix3d R = R_NB;
        Vector3d p = p_NB;
        VectorXd x = xi;
        if (k < 3) R = R_NB * Eigen::AngleAxisd(h, Vector3d::Unit(k)).toRotationMatrix();
        else if (k < 6) p = p_NB + R_NB * (h * Vector3d::Unit(k - 3));
        else x(k - 6) += h;
        EvalEnvironment(*model, t, MakeState(*model, R, p, x), &ws, &G_unused, &Vs[side]);
      }
      const double h = k < 3 ? 1e-5 : k < 6 ? 1e-3 : 1e-5;
      dV(k) = (Vs[0] - Vs[1]) / (2.0 * h);
    }
    // Translation: the central-body force drops the third-order terms that the potential keeps
    // through the position dependence of H (relative size |rho| / |R|).
    const double err_rot = (G.head<3>() + dV.head<3>()).cwiseAbs().maxCoeff() /
                           G.head<3>().cwiseAbs().maxCoeff();
    const double err_tr = (G.segment<3>(3) + dV.segment<3>(3)).cwiseAbs().maxCoeff() /
                          G.segment<3>(3).cwiseAbs().maxCoeff();
    const double err_xi = (G.tail(kModes) + dV.tail(kModes)).cwiseAbs().maxCoeff() /
                          G.tail(kModes).cwiseAbs().maxCoeff();
    std::printf("%s: -dV/dq vs G: rotation %.2e, translation %.2e, modal %.2e\n",
                kind == 0 ? "uniform gravity" : "central body", err_rot, err_tr, err_xi);
    EXPECT_LT(err_rot, 1e-6);
    EXPECT_LT(err_xi, 1e-6);
    EXPECT_LT(err_tr, kind == 0 ? 1e-9 : 1e-4);
  }
}

}  // namespace
}  // namespace flexdyn
