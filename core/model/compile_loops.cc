// Compile stage of closed loops (docs/theory.md 5.2): the consistent initial state of a model
// with loop hinges -- the dependent speeds (column-pivoted QR of the loop constraint matrix,
// CR-144020 II-5), the initial positions closed with the independent hinge coordinates held,
// and the dependent rates. Called from Compile() once the tree and its initial values are set.
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/dynamics/multibody_kinematics.h"
#include "core/dynamics/workspace.h"
#include "core/model/model.h"

namespace flexdyn {

bool CompileLoopInitialState(const ModelSpec& spec, Model* model, Eigen::VectorXd* q_initial,
                             Eigen::VectorXd* u_initial, Diagnostics* diags) {
  Model& M = *model;
  Eigen::VectorXd& q0 = *q_initial;
  Eigen::VectorXd& u0 = *u_initial;
  dynamics::Workspace ws(M);
  // Closure error of the loop hinges' constrained coordinates at positions q.
  auto closure = [&](const Eigen::VectorXd& q) {
    dynamics::UpdatePositions(M, 0.0, q, &ws);
    std::vector<double> e;
    for (int k : M.loop_hinges_)
      for (int c : M.hinges_[k].constrained_coords) e.push_back(ws.hinges[k].closure(c));
    return Eigen::VectorXd(Eigen::Map<Eigen::VectorXd>(e.data(), static_cast<int>(e.size())));
  };
  // Velocity constraints of the loops: C u = rhs. Column-pivoted QR picks the dependent
  // speeds (the report's pivot idea, II-5): the first rank(C) pivot columns.
  auto pick_dependent_speeds = [&](const Eigen::VectorXd& q, std::vector<int>* dependent) {
    dynamics::UpdatePositions(M, 0.0, q, &ws);
    Eigen::MatrixXd C;
    Eigen::VectorXd unit = Eigen::VectorXd::Zero(M.num_u_);
    std::vector<Eigen::VectorXd> cols;
    for (int i = 0; i < M.num_u_; ++i) {
      unit.setZero();
      unit(i) = 1.0;
      dynamics::UpdateVelocities(M, 0.0, unit, true, &ws);
      cols.push_back(dynamics::CalcLoopVelocityResidual(M, true, &ws));
    }
    C.resize(cols.empty() ? 0 : cols[0].size(), M.num_u_);
    for (int i = 0; i < M.num_u_; ++i) C.col(i) = cols[i];
    dependent->clear();
    if (C.size() == 0) return 0L;
    // The rates the user gave (non-zero) are kept: their columns are scaled down so that the
    // pivoting picks them as dependent only when the loop leaves no other choice.
    Eigen::MatrixXd C_pick = C;
    for (int i = 0; i < M.num_u_; ++i)
      if (u0(i) != 0.0) C_pick.col(i) *= 1e-6;
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(C_pick);
    qr.setThreshold(1e-9);
    const long rank = qr.rank();
    for (long i = 0; i < rank; ++i) dependent->push_back(qr.colsPermutation().indices()(i));
    std::sort(dependent->begin(), dependent->end());
    return static_cast<long>(C.rows()) - rank;  // redundant constraints
  };
  // Gauss-Newton with minimum-norm steps on the positions marked movable.
  auto project = [&](const std::vector<bool>& movable, Eigen::VectorXd* q) {
    Eigen::VectorXd e = closure(*q);
    std::vector<int> cols;
    for (int i = 0; i < q->size(); ++i)
      if (movable[static_cast<size_t>(i)]) cols.push_back(i);
    for (int iter = 0; iter < 30 && e.norm() > 1e-12 && !cols.empty(); ++iter) {
      Eigen::MatrixXd J(e.size(), static_cast<Eigen::Index>(cols.size()));
      for (size_t j = 0; j < cols.size(); ++j) {
        Eigen::VectorXd qp = *q, qm = *q;
        qp(cols[j]) += 1e-7;
        qm(cols[j]) -= 1e-7;
        J.col(static_cast<Eigen::Index>(j)) = (closure(qp) - closure(qm)) / 2e-7;
      }
      const Eigen::VectorXd dq = J.completeOrthogonalDecomposition().solve(e);
      for (size_t j = 0; j < cols.size(); ++j) (*q)(cols[j]) -= dq(static_cast<Eigen::Index>(j));
      for (int k : M.tree_order_)
        if (M.hinges_[k].quaternion) q->segment<4>(M.hinges_[k].q_offset).normalize();
      e = closure(*q);
    }
    return e;
  };
  const Eigen::VectorXd q_user = q0;
  std::vector<int> dependent;
  long num_redundant = pick_dependent_speeds(q0, &dependent);
  // Hinge coordinates that stay independent -- the crank the user placed, a spacecraft's
  // attitude -- are held, as every evaluation holds them (CloseLoopPositions); the dependent
  // hinge coordinates and all modal coordinates (the smallest change of shape) move.
  std::vector<bool> movable(static_cast<size_t>(M.num_q_), true);
  for (int k : M.tree_order_) {
    const Hinge& h = M.hinges_[k];
    auto independent = [&](int u) {
      return !std::binary_search(dependent.begin(), dependent.end(), u);
    };
    int qs = h.q_offset, us = h.u_offset;
    if (h.quaternion) {
      const bool held = independent(us) && independent(us + 1) && independent(us + 2);
      for (int i = 0; i < 4; ++i) movable[static_cast<size_t>(qs + i)] = !held;
      qs += 4;
      us += 3;
    }
    for (; us < h.u_offset + h.num_u; ++us, ++qs) movable[static_cast<size_t>(qs)] = !independent(us);
  }
  Eigen::VectorXd e = project(movable, &q0);
  if (e.norm() > 1e-12) {
    // The held coordinates leave the loop open (a crank placed where the linkage cannot go):
    // minimum-norm steps on all positions, from the user's pose.
    q0 = q_user;
    e = project(std::vector<bool>(static_cast<size_t>(M.num_q_), true), &q0);
  }
  if (e.norm() > 1e-8) {
    const Hinge& h = M.hinges_[M.loop_hinges_.front()];
    diags->Error(spec.hinges[M.loop_hinges_.front()].loc, "hinges[" + h.name + "]",
                 "closed-loop constraints contradict each other: closure error " +
                     MessageNumber(e.norm()) + " remains after projecting the initial positions",
                 "the kinematic equations are not determinate (CR-144020 p. II-6): free more "
                 "hinge coordinates, add flexible modes, or correct the loop geometry");
    return false;
  }
  for (int i = 0; i < q0.size(); ++i)
    if (std::abs(q0(i) - q_user(i)) > 1e-9)
      diags->Note(SourceLoc{spec.source_file}, M.position_names_[i],
                  "initial value " + MessageNumber(q_user(i)) + " replaced by " + MessageNumber(q0(i)) +
                      " to close the loop(s)");
  // The run's dependent speeds, picked again at the closed pose (normally the same set).
  num_redundant = pick_dependent_speeds(q0, &dependent);
  dynamics::UpdatePositions(M, 0.0, q0, &ws);
  M.dependent_speeds_ = dependent;
  M.independent_speeds_.clear();
  for (int i = 0; i < M.num_u_; ++i)
    if (!std::binary_search(dependent.begin(), dependent.end(), i)) M.independent_speeds_.push_back(i);
  if (num_redundant > 0)
    diags->Warning(SourceLoc{spec.source_file}, "hinges",
                   std::to_string(num_redundant) + " of " +
                       std::to_string(num_redundant + static_cast<long>(dependent.size())) +
                       " closed-loop constraints are redundant (e.g. a planar loop of 3-D "
                       "hinges); the run uses minimum-norm multipliers");
  const Eigen::VectorXd u_user = u0;
  const double residual = dynamics::SolveDependentSpeeds(M, 0.0, &u0, &ws);
  if (residual > 1e-8 * (1.0 + u0.norm())) {
    diags->Error(SourceLoc{spec.source_file}, "hinges",
                 "closed-loop velocity constraints cannot be satisfied (residual " +
                     MessageNumber(residual) + ")",
                 "check prescribed rates in the loop");
    return false;
  }
  for (int i : dependent) {
    if (std::abs(u0(i) - u_user(i)) <= 1e-9 * (1.0 + std::abs(u_user(i)))) continue;  // round-off
    if (u_user(i) != 0.0)
      diags->Warning(SourceLoc{spec.source_file}, M.speed_names_[i],
                     "the given rate " + MessageNumber(u_user(i)) + " contradicts the other given rates "
                         "of the closed loop; replaced by the consistent " + MessageNumber(u0(i)),
                     "give rates only to as many coordinates as the loop has degrees of freedom");
    else
      diags->Note(SourceLoc{spec.source_file}, M.speed_names_[i],
                  "dependent rate set to " + MessageNumber(u0(i)) + " by the closed loop");
  }
  return true;
}

}  // namespace flexdyn
