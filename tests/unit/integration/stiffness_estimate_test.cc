// Tests core/integration/stiffness_estimate.cc and the check at the start of Simulate built on
// it. Reference: the eigenvalues of the model's linearization (linear::LinearizeModel, Eigen's
// EigenSolver) -- a second algorithm for the same spectral radius.

#include "core/integration/stiffness_estimate.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/dynamics/state_derivative.h"
#include "core/dynamics/workspace.h"
#include "core/integration/simulator.h"
#include "core/linear/model_linearization.h"
#include "test_paths.h"
#include "unit/compile_text.h"

namespace flexdyn::integration {
namespace {

std::shared_ptr<const Model> Load(const std::string& relative) {
  Diagnostics diagnostics;
  std::shared_ptr<const Model> model = test::CompileModelFile(test::SourcePath(relative), &diagnostics);
  EXPECT_NE(model, nullptr) << diagnostics.FormatAll();
  return model;
}

// max |lambda| of the state matrix A of the model's linearization at its initial state
// (linear::LinearizeModel: Richardson-extrapolated central differences with their own step
// control), from Eigen's dense eigensolver. A plain fixed-step dense Jacobian is no reference
// for the stiff model: the last-bit round-off of its ~1e22 accelerations over a speed increment
// gives spurious entries of the size of the eigenvalue sought.
double ReferenceSpectralRadius(const std::shared_ptr<const Model>& model) {
  linear::OperatingPointRequest request;
  request.model = model;
  linear::StateSpace sys;
  Diagnostics diagnostics;
  EXPECT_TRUE(linear::LinearizeModel(request, nullptr, &sys, nullptr, &diagnostics)) << diagnostics.FormatAll();
  return Eigen::EigenSolver<Eigen::MatrixXd>(sys.A, false).eigenvalues().cwiseAbs().maxCoeff();
}

// The same for an undamped model at rest (speeds 0, q_dot = u): J = [0 I; A_qq 0] exactly (the
// velocity terms are quadratic in the speeds), so lambda^2 = eig(A_qq), A_qq = d u_dot / d q by
// central differences over the positions only -- large, accurate differences for a stiff spring.
double RadiusOfUndampedModelAtRest(const Model& model) {
  const Eigen::VectorXd y = model.initial_state();
  const int nq = model.num_positions();
  EXPECT_EQ(y.size(), 2 * nq);
  EXPECT_EQ(y.tail(nq).norm(), 0.0);
  dynamics::Workspace ws(model);
  Eigen::MatrixXd A(nq, nq);
  Eigen::VectorXd f_plus, f_minus;
  for (int j = 0; j < nq; ++j) {
    const double h = 1e-7 * (1.0 + std::abs(y(j)));
    Eigen::VectorXd yp = y, ym = y;
    yp(j) += h;
    ym(j) -= h;
    EXPECT_TRUE(dynamics::CalcStateDerivative(model, 0.0, yp, &ws, &f_plus).ok);
    EXPECT_TRUE(dynamics::CalcStateDerivative(model, 0.0, ym, &ws, &f_minus).ok);
    A.col(j) = (f_plus - f_minus).tail(nq) / (2.0 * h);
  }
  return std::sqrt(Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues().cwiseAbs().maxCoeff());
}

SpectralRadiusEstimate EstimateAtStart(const Model& model) {
  const Eigen::VectorXd y = model.initial_state();
  dynamics::Workspace ws(model);
  Eigen::VectorXd ydot;
  EXPECT_TRUE(dynamics::CalcStateDerivative(model, 0.0, y, &ws, &ydot).ok);
  return EstimateSpectralRadius(model, 0.0, y, ydot, ws.control_discrete);
}

const char* kStiffSpring = "tests/validation/bad_input/data/stiff_spring_1e23.yaml";

TEST(StiffnessEstimate, FindsTheStiffSpringMode) {
  // The 1e23 N m/rad spring: one conjugate pair +-i w, w = sqrt(1e23 (M^-1)_22) = 1.0e12 rad/s,
  // far above the others, found to round-off.
  const std::shared_ptr<const Model> model = Load(kStiffSpring);
  ASSERT_NE(model, nullptr);
  const double exact = RadiusOfUndampedModelAtRest(*model);
  EXPECT_GT(exact, 1e11);
  const SpectralRadiusEstimate estimate = EstimateAtStart(*model);
  ASSERT_TRUE(estimate.valid);
  EXPECT_NEAR(estimate.radius_per_s, exact, 1e-6 * exact);
  EXPECT_EQ(estimate.num_evaluations, 2 * kSpectralRadiusIterations + 4);
  // The mode is M^-1 e_h2 in the hinge angles: h2's own angle and its neighbours' are named.
  ASSERT_FALSE(estimate.dominant_states.empty());
  bool names_h2 = false;
  for (int i : estimate.dominant_states)
    names_h2 |= model->state_names()[static_cast<size_t>(i)].find("h2") != std::string::npos;
  EXPECT_TRUE(names_h2);
}

TEST(StiffnessEstimate, StaysBelowTheRadiusOfAnOrdinaryModel) {
  // samples/pendulum_chain.yaml: three pendulum modes a few rad/s apart. Ten J^2 iterations need
  // not converge, but the estimate must not exceed the radius (no false alarm) and is close.
  const std::shared_ptr<const Model> model = Load("samples/pendulum_chain.yaml");
  ASSERT_NE(model, nullptr);
  const double exact = ReferenceSpectralRadius(model);
  const SpectralRadiusEstimate estimate = EstimateAtStart(*model);
  ASSERT_TRUE(estimate.valid);
  EXPECT_LE(estimate.radius_per_s, exact * (1.0 + 1e-6));
  EXPECT_GE(estimate.radius_per_s, 0.5 * exact);
}

TEST(StiffnessEstimate, CostIsBoundedForAFlexibleModel) {
  // An FE appendage (samples/hub_appendage.yaml, damped modes): the same few evaluations
  // whatever the size. Its first-order Jacobian is not normal: ten iterations may overshoot the
  // radius a little (+4 % here), far inside the tenfold margin of Simulate's check.
  const std::shared_ptr<const Model> model = Load("samples/hub_appendage.yaml");
  ASSERT_NE(model, nullptr);
  const SpectralRadiusEstimate estimate = EstimateAtStart(*model);
  EXPECT_EQ(estimate.num_evaluations, 2 * kSpectralRadiusIterations + 4);
  ASSERT_TRUE(estimate.valid);
  const double exact = ReferenceSpectralRadius(model);
  EXPECT_LE(estimate.radius_per_s, 1.1 * exact);
  EXPECT_GE(estimate.radius_per_s, 0.5 * exact);
}

TEST(StiffnessEstimate, SimulateRefusesTheStiffModelUnderAdamsBeforeTheFirstStep) {
  const std::shared_ptr<const Model> model = Load(kStiffSpring);
  ASSERT_NE(model, nullptr);
  SimulationOptions options = SimulationOptions::FromSpec(model->simulation());
  ASSERT_EQ(options.method, IntegrationMethod::kAdams);
  TimeHistory history;
  const RunResult result = Simulate(model, options, &history);
  EXPECT_EQ(result.status, RunStatus::kFailed);
  EXPECT_EQ(result.num_steps, 0) << result.message;
  EXPECT_EQ(history.num_rows(), 1);  // the initial row is kept
  EXPECT_NE(result.message.find("too stiff for the Adams method"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("--method bdf"), std::string::npos) << result.message;
  // BDF is not refused at the start (its own progress guard judges it).
  options.method = IntegrationMethod::kBdf;
  options.t_end = 1e-9;
  options.output_step = 1e-9;
  const RunResult bdf = Simulate(model, options, &history);
  EXPECT_EQ(bdf.message.find("too stiff for the Adams method"), std::string::npos) << bdf.message;
  EXPECT_GT(bdf.num_steps, 0);
}

TEST(StiffnessEstimate, SimulateRunsAnOrdinaryModelUnderAdams) {
  const std::shared_ptr<const Model> model = Load("samples/pendulum_chain.yaml");
  ASSERT_NE(model, nullptr);
  SimulationOptions options = SimulationOptions::FromSpec(model->simulation());
  options.method = IntegrationMethod::kAdams;
  options.t_end = 0.1;
  TimeHistory history;
  const RunResult result = Simulate(model, options, &history);
  EXPECT_EQ(result.status, RunStatus::kCompleted) << result.message;
}

}  // namespace
}  // namespace flexdyn::integration
