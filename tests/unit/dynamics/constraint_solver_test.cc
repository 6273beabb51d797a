// ConstraintSolver (core/dynamics/constraint_solver.cc): the tip-to-base elimination of trees
// and the dense path of closed loops. Independent reference: the full symmetric system of
// CR-144020 eqs. II-1 and II-5 differentiated (II-6 before the elimination),
//   [ M   -B^T ] [U_dot ]   [ G                    ]
//   [ B    0   ] [lambda] = [ alpha_ddot - b_dot U ],
// assembled here from the workspace of one CalcStateDerivative call and solved by Eigen's
// full-pivoting LU.
#include "core/dynamics/constraint_solver.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "bench/chain_models.h"
#include "core/dynamics/multibody_kinematics.h"
#include "core/dynamics/state_derivative.h"
#include "core/io/model_file.h"
#include "core/model/model.h"
#include "test_paths.h"

namespace flexdyn {
namespace {

// A tree with a branch (links 4 and 6 hang from link 2), a two-dof hinge and flexible links.
ModelSpec BranchedTree(int modes) {
  ModelSpec s = bench::MakeRevoluteChain(6, modes);
  s.hinges[3].p.body = "link2";
  s.hinges[5].p.body = "link2";
  s.hinges[5].p.position_B = Eigen::Vector3d(0.5, 0, 0);
  if (modes > 0) s.hinges[5].p.fe_node = 2;
  s.hinges[4].coordinates[0].mode = CoordinateMode::kFree;
  s.hinges[4].coordinates[0].initial = 0.2;
  s.hinges[4].coordinates[0].rate = -0.3;
  return s;
}

// Largest relative error of the solver's lambda and U_dot against the full system.
double ErrorAgainstFullSystem(const Model& model, const dynamics::Workspace& ws) {
  std::vector<int> offset(model.num_bodies() + 1, 0);
  for (int j = 0; j < model.num_bodies(); ++j)
    offset[j + 1] = offset[j] + model.body(j).inertia.size();
  const int nu = offset.back();
  const int m = model.num_constraints();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nu + m, nu + m);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nu + m);
  for (int j = 0; j < model.num_bodies(); ++j) {
    const int n = model.body(j).inertia.size();
    K.block(offset[j], offset[j], n, n) = ws.bodies[j].m;
    rhs.segment(offset[j], n) = ws.bodies[j].G;
  }
  for (int k = 0; k < model.num_hinges(); ++k) {
    const Hinge& hinge = model.hinge(k);
    const dynamics::HingeWork& hw = ws.hinges[k];
    int row = hinge.lambda_offset;
    for (int c : hinge.constrained_coords) {
      for (int side = 0; side < 2; ++side) {
        const int body = side == 0 ? hinge.p.body : hinge.q.body;
        if (body < 0) continue;
        const Eigen::MatrixXd& b = side == 0 ? hw.coeff.b_p : hw.coeff.b_q;
        K.block(nu + row, offset[body], 1, b.cols()) += b.row(c);
        K.block(offset[body], nu + row, b.cols(), 1) -= b.row(c).transpose();
      }
      double target = hw.alpha_ddot(c);
      if (!hinge.in_tree)
        target += dynamics::kClosureStabilizationRate * dynamics::kClosureStabilizationRate *
                  hw.closure(c);
      rhs(nu + row) = target - hw.velocity_product(c);
      ++row;
    }
  }
  const Eigen::VectorXd x = K.fullPivLu().solve(rhs);
  EXPECT_LT((K * x - rhs).norm(), 1e-9 * (rhs.norm() + 1.0)) << "reference system is singular";
  Eigen::VectorXd solver(nu + m);
  for (int j = 0; j < model.num_bodies(); ++j)
    solver.segment(offset[j], offset[j + 1] - offset[j]) = ws.bodies[j].U_dot;
  solver.tail(m) = ws.lambda;
  const double e_U = (solver.head(nu) - x.head(nu)).norm() / (x.head(nu).norm() + 1e-300);
  const double e_lambda = (solver.tail(m) - x.tail(m)).norm() / (x.tail(m).norm() + 1e-300);
  return std::max(e_U, e_lambda);
}

TEST(ConstraintSolverTest, TreeEliminationMatchesFullSystem) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uni(-0.4, 0.4);
  double worst = 0.0;
  for (const bool branched : {false, true}) {
    for (const int modes : {0, 3}) {
      SCOPED_TRACE(std::string(branched ? "branched" : "chain") + " modes " +
                   std::to_string(modes));
      Diagnostics diags;
      const ModelSpec spec = branched ? BranchedTree(modes) : bench::MakeRevoluteChain(8, modes);
      const auto model = Compile(spec, CompileOptions{}, &diags);
      ASSERT_TRUE(model) << diags.FormatAll();
      ASSERT_FALSE(model->has_loops());
      dynamics::Workspace ws(*model);
      for (int trial = 0; trial < 3; ++trial) {
        Eigen::VectorXd y = model->initial_state();
        for (int i = 0; i < y.size(); ++i) y(i) += uni(rng);
        Eigen::VectorXd ydot;
        const dynamics::EvalStatus status =
            dynamics::CalcStateDerivative(*model, 0.3 * trial, y, &ws, &ydot);
        ASSERT_TRUE(status.ok) << status.message;
        const double e = ErrorAgainstFullSystem(*model, ws);
        EXPECT_LT(e, 1e-10);
        worst = std::max(worst, e);
      }
    }
  }
  std::printf("[worst] tree elimination vs full-system LU: %.2e\n", worst);
}

// The closed, redundant four-bar goes through the dense path with minimum-norm multipliers:
// the accelerations still satisfy the full system (which is singular, so lambda is compared
// through its residual only).
TEST(ConstraintSolverTest, RedundantLoopSatisfiesFullSystem) {
  Diagnostics diags;
  const ModelSpec spec = io::ReadModelFile(test::SourcePath("samples/four_bar.yaml"), &diags);
  const auto model = Compile(spec, CompileOptions{}, &diags);
  ASSERT_TRUE(model) << diags.FormatAll();
  ASSERT_TRUE(model->has_loops());
  dynamics::Workspace ws(*model);
  Eigen::VectorXd ydot;
  const dynamics::EvalStatus status =
      dynamics::CalcStateDerivative(*model, 0.0, model->initial_state(), &ws, &ydot);
  ASSERT_TRUE(status.ok) << status.message;
  EXPECT_TRUE(ws.redundant_constraints_seen);
  // II-1 per body with the solver's lambda, and the acceleration-level constraints.
  double e_dyn = 0.0, e_con = 0.0;
  for (int j = 0; j < model->num_bodies(); ++j) {
    Eigen::VectorXd f = ws.bodies[j].G;
    for (const dynamics::ConstraintIncidence& inc : ws.body_constraints[j]) {
      const Hinge& hinge = model->hinge(inc.hinge);
      const Eigen::MatrixXd& b =
          inc.p_side ? ws.hinges[inc.hinge].coeff.b_p : ws.hinges[inc.hinge].coeff.b_q;
      int row = hinge.lambda_offset;
      for (int c : hinge.constrained_coords) f += b.row(c).transpose() * ws.lambda(row++);
    }
    e_dyn = std::max(e_dyn, (ws.bodies[j].m * ws.bodies[j].U_dot - f).norm() / (f.norm() + 1.0));
  }
  for (int k = 0; k < model->num_hinges(); ++k) {
    const Hinge& hinge = model->hinge(k);
    const dynamics::HingeWork& hw = ws.hinges[k];
    Eigen::Matrix<double, 6, 1> a =
        hw.velocity_product + hw.coeff.b_q * ws.bodies[hinge.q.body].U_dot;
    if (hinge.p.body >= 0) a += hw.coeff.b_p * ws.bodies[hinge.p.body].U_dot;
    for (int c : hinge.constrained_coords) {
      double target = hw.alpha_ddot(c);
      if (!hinge.in_tree)
        target += dynamics::kClosureStabilizationRate * dynamics::kClosureStabilizationRate *
                  hw.closure(c);
      e_con = std::max(e_con, std::abs(a(c) - target));
    }
  }
  EXPECT_LT(e_dyn, 1e-10);
  EXPECT_LT(e_con, 1e-8);
  std::printf("[worst] four-bar: II-1 residual %.2e, constraint acceleration residual %.2e\n",
              e_dyn, e_con);
}

}  // namespace
}  // namespace flexdyn
