// Tests of core/dynamics/geometric_stiffening_load.cc: the fixed-point iteration on the load of
// the rigid accelerations (v_dot, w_dot) of a flexible body with geometric stiffness.
// Independent reference: for a free-flying body at rest (w = v = 0: the known load is zero) the
// converged accelerations solve the unsymmetric linear system
//   ([m] + [0 0; P 0]) U_dot = {G},   P = [K_wdot,i xi | K_a,i xi]   (N x 6)
// which is solved here directly by LU (Eigen), with [m] and {G} of the conventional evaluation.
#include "core/dynamics/geometric_stiffening_load.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "core/dynamics/beam_fe.h"
#include "core/dynamics/geometric_stiffness.h"
#include "core/dynamics/state_derivative.h"
#include "core/model/model.h"

namespace flexdyn::dynamics {
namespace {

constexpr int kModes = 4;

// A free-flying FE cantilever whose root is offset from the body origin (so that the angular
// acceleration cases load it axially), deformed by xi0, at rest.
ModelSpec FreeBeam(const Eigen::Vector4d& xi0) {
  BeamSection s;
  s.length = 3.0;
  s.mass_per_length = 2.0;
  s.EA = 1e7;
  s.EI_y = 300.0;
  s.EI_z = 200.0;
  s.GJ = 500.0;
  s.polar_inertia_per_length = 0.01;
  s.num_elements = 10;
  BeamFeOptions o;
  o.num_modes = kModes;
  o.root_position_B = Eigen::Vector3d(0.2, 0.5, -0.3);
  const BeamFeModel beam = MakeCantileverBeam({s}, o);
  ModelSpec spec;
  spec.name = "free_beam";
  BodySpec body;
  body.name = "beam";
  FlexibleSpec flex;
  flex.source = FlexibleSpec::Source::kFiniteElement;
  flex.num_modes = kModes;
  flex.fe = beam.fe;
  flex.stiffness = beam.modal_stiffness;
  flex.damping = Eigen::MatrixXd::Zero(kModes, kModes);
  flex.geometric_stiffness.present = true;
  flex.geometric_stiffness.from_fe = true;
  flex.xi0 = xi0;
  flex.xi_dot0 = Eigen::Vector4d::Zero();
  body.flexible = flex;
  spec.bodies.push_back(body);
  HingeSpec h;
  h.name = "float";
  h.p.body = kInertialBodyName;
  h.q.body = "beam";
  for (CoordinateSpec& c : h.coordinates) c.mode = CoordinateMode::kFree;
  spec.hinges.push_back(h);
  return spec;
}

std::shared_ptr<const Model> CompileOrFail(const ModelSpec& spec, bool stiffening) {
  Diagnostics diags;
  CompileOptions options;
  options.geometric_stiffening = stiffening;
  auto model = Compile(spec, options, &diags);
  EXPECT_TRUE(model) << diags.FormatAll();
  return model;
}

TEST(GeometricStiffeningLoadTest, ConvergesToTheDirectUnsymmetricSolve) {
  const ModelSpec spec = FreeBeam(Eigen::Vector4d(0.08, -0.05, 0.03, 0.02));
  const auto on = CompileOrFail(spec, true);
  const auto off = CompileOrFail(spec, false);
  ASSERT_TRUE(on && off);
  ASSERT_TRUE(HasGeometricStiffening(*on));
  ASSERT_FALSE(HasGeometricStiffening(*off));
  Workspace ws_on(*on), ws_off(*off);
  Eigen::VectorXd ydot_on, ydot_off;
  const EvalStatus s_on = CalcStateDerivative(*on, 0.0, on->initial_state(), &ws_on, &ydot_on);
  const EvalStatus s_off =
      CalcStateDerivative(*off, 0.0, off->initial_state(), &ws_off, &ydot_off);
  ASSERT_TRUE(s_on.ok) << s_on.message;
  ASSERT_TRUE(s_off.ok) << s_off.message;

  const Body& body = on->body(0);
  const BodyWork& bw = ws_off.bodies[0];
  ASSERT_EQ(body.geometric_stiffness.size(), 12u);
  Eigen::MatrixXd A = bw.m_eom;
  for (int i = 0; i < 3; ++i) {
    A.block(6, i, kModes, 1) += body.geometric_stiffness[9 + i] * bw.xi;      // w_dot_i
    A.block(6, 3 + i, kModes, 1) += body.geometric_stiffness[6 + i] * bw.xi;  // v_dot_i
  }
  const Eigen::VectorXd U_dot_ref = A.partialPivLu().solve(bw.G);
  const Eigen::VectorXd& U_dot = ws_on.bodies[0].U_dot;
  const Eigen::VectorXd& U_dot_conv = ws_off.bodies[0].U_dot;
  const double diff = (U_dot - U_dot_ref).norm() / U_dot_ref.norm();
  const double effect = (U_dot_conv - U_dot_ref).norm() / U_dot_ref.norm();
  std::printf("free beam: |U_dot - direct| / |U_dot| = %.2e; the load's effect %.2e\n", diff,
              effect);
  EXPECT_LT(diff, 1e-12);
  EXPECT_GT(effect, 1e-5);  // the coupling matters at this deformation
  // Both the angular and the translational accelerations couple here.
  EXPECT_GT(U_dot_ref.head<3>().norm(), 1e-3);
  EXPECT_GT(U_dot_ref.segment<3>(3).norm(), 1e-3);
}

TEST(GeometricStiffeningLoadTest, NineCaseSpecsCompileWithZeroAngularCases) {
  // Specs of the older 9-case form (no wdot_*) stay valid: the angular cases are zero.
  ModelSpec spec = FreeBeam(Eigen::Vector4d(0.08, -0.05, 0.03, 0.02));
  GeometricStiffnessSpec& g = spec.bodies[0].flexible->geometric_stiffness;
  g.from_fe = false;
  g.cases = CalcGeometricStiffnessFromBeams(spec.bodies[0].flexible->fe);
  ASSERT_EQ(g.cases.size(), 12u);
  EXPECT_GT(g.cases[11].norm(), 1e-3);  // the offset root loads the beam under w_dot_z
  g.cases.resize(9);
  const auto model = CompileOrFail(spec, true);
  ASSERT_TRUE(model);
  const std::vector<Eigen::MatrixXd>& K = model->body(0).geometric_stiffness;
  ASSERT_EQ(K.size(), 12u);
  for (int c = 9; c < 12; ++c) EXPECT_TRUE(K[c].isZero(0.0));
  g.cases.resize(7);
  Diagnostics diags;
  EXPECT_FALSE(Compile(spec, CompileOptions{}, &diags));
  EXPECT_NE(diags.FormatAll().find("load cases"), std::string::npos) << diags.FormatAll();
}

TEST(GeometricStiffeningLoadTest, ResultDependsOnTheStateOnly) {
  const auto model = CompileOrFail(FreeBeam(Eigen::Vector4d(0.08, -0.05, 0.03, 0.02)), true);
  ASSERT_TRUE(model);
  Workspace ws(*model);
  const Eigen::VectorXd y1 = model->initial_state();
  Eigen::VectorXd y2 = y1;
  y2.segment(model->body(0).xi_offset, kModes) *= -0.5;  // another deformation
  y2.tail(y2.size() - model->num_positions()).setConstant(0.2);  // and motion
  Eigen::VectorXd d1, d2, d1_again;
  ASSERT_TRUE(CalcStateDerivative(*model, 0.0, y1, &ws, &d1).ok);
  ASSERT_TRUE(CalcStateDerivative(*model, 0.0, y2, &ws, &d2).ok);
  ASSERT_TRUE(CalcStateDerivative(*model, 0.0, y1, &ws, &d1_again).ok);
  EXPECT_NE(d1, d2);
  EXPECT_EQ(d1, d1_again);  // bit for bit: no memory of the previous evaluation
}

TEST(GeometricStiffeningLoadTest, UndeformedBodyNeedsNoIteration) {
  // xi = 0: P = 0, the accelerations are those of the conventional evaluation, bit for bit.
  const ModelSpec spec = FreeBeam(Eigen::Vector4d::Zero());
  const auto on = CompileOrFail(spec, true);
  const auto off = CompileOrFail(spec, false);
  ASSERT_TRUE(on && off);
  Workspace ws_on(*on), ws_off(*off);
  Eigen::VectorXd y = on->initial_state(), d_on, d_off;
  y.tail(y.size() - on->num_positions()).setConstant(0.3);  // spinning, moving: known load
  ASSERT_TRUE(CalcStateDerivative(*on, 0.0, y, &ws_on, &d_on).ok);
  ASSERT_TRUE(CalcStateDerivative(*off, 0.0, y, &ws_off, &d_off).ok);
  EXPECT_EQ(d_on, d_off);
}

TEST(GeometricStiffeningLoadTest, FailsWithTheBodyNameWhenItDoesNotConverge) {
  // Deformations of the order of the body size make |P m^-1| > 1.
  const auto model = CompileOrFail(FreeBeam(Eigen::Vector4d(0.08, -0.05, 0.03, 0.02)), true);
  ASSERT_TRUE(model);
  Workspace ws(*model);
  Eigen::VectorXd y = model->initial_state(), ydot;
  double scale = 1.0;
  EvalStatus status;
  for (int k = 0; k < 40 && status.ok; ++k) {
    scale *= 1.5;
    Eigen::VectorXd yk = y;
    yk.segment(model->body(0).xi_offset, kModes) *= scale;
    status = CalcStateDerivative(*model, 0.0, yk, &ws, &ydot);
  }
  std::printf("first failure at xi scaled by %.1f: %s\n", scale, status.message.c_str());
  ASSERT_FALSE(status.ok);
  EXPECT_NE(status.message.find("body 'beam': the geometric stiffening load"),
            std::string::npos)
      << status.message;
  EXPECT_NE(status.message.find("did not converge"), std::string::npos) << status.message;
}

}  // namespace
}  // namespace flexdyn::dynamics
