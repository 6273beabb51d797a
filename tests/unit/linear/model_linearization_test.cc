// Unit tests of core/linear/model_linearization.cc: the state map of quaternion hinges, the
// equilibrium search and the operating-point requests. References (per test): Euler's equations
// of a torque-free spinning body in closed form, the pendulum's static equilibrium theta = 0,
// the constant-torque body's closed-form state w = T t / I, and a state given in memory.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "core/io/model_file.h"
#include "core/linear/model_linearization.h"
#include "core/model/model.h"
#include "test_paths.h"
#include "unit/compile_text.h"

namespace flexdyn::linear {
namespace {

using test::CompileModelText;
using test::SourcePath;

int Index(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  EXPECT_NE(it, names.end()) << name;
  return static_cast<int>(it - names.begin());
}

// Axisymmetric body (I1 = I2 = 3, I3 = 5) spinning at W = 0.8 rad/s about z, no forces.
const char* kSpinner = R"(flexdyn_model: 1
name: spinner
bodies:
  - {name: b, mass: 3 kg, inertia: {xx: 3, yy: 3, zz: 5}}
hinges:
  - name: f
    p: {body: inertial}
    q: {body: b}
    type: free
    coordinates:
      theta1: {initial: 0.3}
      theta3: {rate: 0.8}
)";

TEST(ModelLinearization, QuaternionHingeBecomesBodyFrameRotation) {
  Diagnostics d;
  OperatingPointRequest req;
  req.model = CompileModelText(kSpinner, &d, "spinner.yaml");
  ASSERT_TRUE(req.model) << d.FormatAll();
  ModelLinearizationProblem p;
  ASSERT_TRUE(MakeModelLinearizationProblem(req, &p, &d)) << d.FormatAll();
  // 13 model states (q_w..q_z, x y z, 6 speeds) -> 12 linear states.
  ASSERT_EQ(p.x0.size(), 12);
  EXPECT_EQ(p.model_state.size(), 13);
  const int r = Index(p.state_names, "hinge.f.dtheta_x");
  EXPECT_EQ(p.state_names[r + 2], "hinge.f.dtheta_z");
  EXPECT_EQ(p.x0.segment<3>(r).norm(), 0.0);
  EXPECT_EQ(p.input_names.size(), 6u);
  const StateSpace sys = Linearize(p.f, p.t, p.x0, p.u0, p.state_names, p.input_names, p.output_names);
  const int w = Index(sys.state_names, "hinge.f.w_x");
  // Kinematics about the nominal spin w0 = (0, 0, W): dtheta_dot = dw - w0 x dtheta.
  const double W = 0.8;
  Eigen::Matrix3d expected_rot;
  expected_rot << 0, W, 0, -W, 0, 0, 0, 0, 0;
  const Eigen::Matrix3d rot = sys.A.block<3, 3>(r, r);
  EXPECT_LT((rot - expected_rot).norm(), 1e-9) << sys.A;
  const Eigen::Matrix3d kin = sys.A.block<3, 3>(r, w);
  EXPECT_LT((kin - Eigen::Matrix3d::Identity()).norm(), 1e-9);
  // Euler: nutation dw_x_dot = -(I3 - I1)/I1 W dw_y, dw_y_dot = +(I3 - I1)/I1 W dw_x.
  const double k = (5.0 - 3.0) / 3.0 * W;
  Eigen::Matrix3d expected_w;
  expected_w << 0, -k, 0, k, 0, 0, 0, 0, 0;
  const Eigen::Matrix3d ww = sys.A.block<3, 3>(w, w), wr = sys.A.block<3, 3>(w, r);
  EXPECT_LT((ww - expected_w).norm(), 1e-9) << sys.A;
  EXPECT_LT(wr.norm(), 1e-9);  // no forces depend on attitude  // no forces depend on attitude
  // Inputs: torques along Q -> dw_dot = I^-1 T.
  const int tin = Index(sys.input_names, "force.hinge.f.w_x");
  EXPECT_NEAR(sys.B(w, tin), 1.0 / 3.0, 1e-9);
  EXPECT_NEAR(sys.B(w + 2, tin + 2), 0.2, 1e-9);
  // Outputs start with the linear states (C = I there).
  EXPECT_LT((sys.C.topRows(12) - Eigen::MatrixXd::Identity(12, 12)).norm(), 1e-9);
}

const char* kPendulum = R"(flexdyn_model: 1
name: pendulum
bodies:
  - {name: bob, mass: 2 kg, center_of_mass: [0, 0, -0.8], inertia: {xx: 1.38, yy: 1.38, zz: 0.02}}
hinges:
  - name: pivot
    p: {body: inertial}
    q: {body: bob}
    type: revolute
    axis: 1
    coordinates:
      theta1: {initial: 0.3}
environment:
  uniform_gravity: [0, 0, -9.81]
)";

TEST(ModelLinearization, EquilibriumOfPendulumIsHangingDown) {
  Diagnostics d;
  const ModelSpec spec = io::ReadModelText(kPendulum, "pendulum.yaml", &d);
  const auto model = Compile(spec, CompileOptions{}, &d);
  ASSERT_TRUE(model) << d.FormatAll();
  Eigen::VectorXd y = model->initial_state();
  EquilibriumReport rep;
  ASSERT_TRUE(FindModelEquilibrium(*model, 0.0, &y, &rep)) << rep.message;
  EXPECT_NEAR(y(0), 0.0, 1e-12);
  EXPECT_GT(rep.iterations, 1);
  EXPECT_LT(rep.final_residual, 1e-10);
  // Linearized: theta_ddot = -m g l / I theta (reference: the compound pendulum).
  OperatingPointRequest req;
  req.model = model;
  req.kind = OperatingPointRequest::Kind::kEquilibrium;
  StateSpace sys;
  ASSERT_TRUE(LinearizeModel(req, nullptr, &sys, nullptr, &d)) << d.FormatAll();
  EXPECT_NEAR(sys.A(1, 0) / (-2 * 9.81 * 0.8 / 1.38), 1.0, 1e-9);
}

TEST(ModelLinearization, EquilibriumKeepsSmallNonzeroValues) {
  // A torsional spring with neutral 0.03 rad (no gravity): Newton lands on 0.03 in one step; the
  // round-off clean-up must not take it for zero. Reference: f = -k (q - neutral) = 0.
  const std::string yaml = R"(flexdyn_model: 1
name: spring
bodies:
  - {name: b, mass: 1 kg, center_of_mass: [0.5, 0, 0], inertia: {xx: 1e-4, yy: 0.3333333333333333, zz: 0.3333333333333333}}
hinges:
  - name: h
    p: {body: inertial}
    q: {body: b}
    type: revolute
    axis: 3
    coordinates:
      theta3: {initial: 0.1, spring: {stiffness: 10, neutral: 0.03}}
)";
  Diagnostics d;
  const auto model = Compile(io::ReadModelText(yaml, "spring.yaml", &d), CompileOptions{}, &d);
  ASSERT_TRUE(model) << d.FormatAll();
  Eigen::VectorXd y = model->initial_state();
  EquilibriumReport rep;
  ASSERT_TRUE(FindModelEquilibrium(*model, 0.0, &y, &rep)) << rep.message;
  EXPECT_NEAR(y(0), 0.03, 1e-14);
}

TEST(ModelLinearization, NoEquilibriumUnderConstantTorque) {
  Diagnostics d;
  const auto model = Compile(io::ReadModelFile(SourcePath("samples/torqued_rigid_bodies.yaml"), &d),
                             CompileOptions{}, &d);
  ASSERT_TRUE(model) << d.FormatAll();
  Eigen::VectorXd y = model->initial_state();
  const Eigen::VectorXd y_before = y;
  EquilibriumReport rep;
  EXPECT_FALSE(FindModelEquilibrium(*model, 0.0, &y, &rep));
  EXPECT_NE(rep.message.find("no equilibrium found"), std::string::npos) << rep.message;
  EXPECT_NE(rep.message.find("hinge.ball_free."), std::string::npos) << rep.message;  // F/m = 0.2 is largest
  EXPECT_EQ(y, y_before);
}

TEST(ModelLinearization, NoEquilibriumWhenNothingIsAtRest) {
  // four_bar: the crank turns at its given rate, every position moves -> nothing to adjust.
  Diagnostics d;
  const auto model = Compile(io::ReadModelFile(SourcePath("samples/four_bar.yaml"), &d), CompileOptions{}, &d);
  ASSERT_TRUE(model) << d.FormatAll();
  Eigen::VectorXd y = model->initial_state();
  EquilibriumReport rep;
  EXPECT_FALSE(FindModelEquilibrium(*model, 0.0, &y, &rep));
  EXPECT_NE(rep.message.find("no position is at rest"), std::string::npos) << rep.message;
}

TEST(ModelLinearization, SteadySpinIsAnEquilibriumDespiteRoundOff) {
  // Torque-free spin about a principal axis: w x J w = 0 up to round-off.
  Diagnostics d;
  const auto model = Compile(io::ReadModelText(kSpinner, "spinner.yaml", &d), CompileOptions{}, &d);
  ASSERT_TRUE(model) << d.FormatAll();
  Eigen::VectorXd y = model->initial_state();
  EquilibriumReport rep;
  EXPECT_TRUE(FindModelEquilibrium(*model, 0.0, &y, &rep)) << rep.message;
  EXPECT_LT((y - model->initial_state()).norm(), 1e-12);
}

TEST(ModelLinearization, AtTimeUsesTheNonlinearRun) {
  // box: w_z = 0.3 t / 8 (torqued_rigid_bodies.yaml header).
  Diagnostics d;
  OperatingPointRequest req;
  req.model = test::CompileModelFile(SourcePath("samples/torqued_rigid_bodies.yaml"), &d);
  ASSERT_TRUE(req.model) << d.FormatAll();
  req.kind = OperatingPointRequest::Kind::kAtTime;
  req.at_time_s = 2.0;
  ModelLinearizationProblem p;
  ASSERT_TRUE(MakeModelLinearizationProblem(req, &p, &d)) << d.FormatAll();
  EXPECT_DOUBLE_EQ(p.t, 2.0);
  EXPECT_NEAR(p.x0(Index(p.state_names, "hinge.box_free.w_z")), 0.3 * 2.0 / 8.0, 1e-9);
}

TEST(ModelLinearization, GivenStateAndRequestErrors) {
  Diagnostics d;
  OperatingPointRequest req;
  req.model = test::CompileModelFile(SourcePath("samples/pendulum_chain.yaml"), &d);
  ASSERT_TRUE(req.model) << d.FormatAll();
  req.kind = OperatingPointRequest::Kind::kGivenState;
  req.state.resize(6);
  req.state << 0.01, 0.02, 0.03, 0.1, 0.2, 0.3;
  ModelLinearizationProblem p;
  ASSERT_TRUE(MakeModelLinearizationProblem(req, &p, &d)) << d.FormatAll();
  EXPECT_EQ(p.x0, req.state);
  EXPECT_DOUBLE_EQ(p.t, 0.0);
  // A state of the wrong size is an error at the request's source name.
  req.state = Eigen::VectorXd::Zero(3);
  req.source_name = "chain.yaml";
  Diagnostics d2;
  EXPECT_FALSE(MakeModelLinearizationProblem(req, &p, &d2));
  EXPECT_NE(d2.FormatAll().find("chain.yaml: error: state: needs 6 values"), std::string::npos)
      << d2.FormatAll();
  EXPECT_NE(d2.FormatAll().find("got 3"), std::string::npos) << d2.FormatAll();
  req.kind = OperatingPointRequest::Kind::kAtTime;
  req.at_time_s = -1.0;
  Diagnostics d3;
  EXPECT_FALSE(MakeModelLinearizationProblem(req, &p, &d3));
  EXPECT_NE(d3.FormatAll().find("chain.yaml: error: --at-time: the time must be >= 0 s"),
            std::string::npos) << d3.FormatAll();
  // No model: API misuse.
  OperatingPointRequest empty;
  StateSpace sys;
  EXPECT_THROW(LinearizeModel(empty, nullptr, &sys, nullptr, &d3), std::invalid_argument);
}

}  // namespace
}  // namespace flexdyn::linear
