#pragma once
// Lagrange multipliers of CR-144020 eq. II-6 and the body accelerations of eq. II-1:
//   (sum_j [b]_j [m]_j^-1 [b]_j^T) {lambda} = {alpha_ddot} - sum_j ([b_dot]_j {U}_j + [b]_j [m]_j^-1 {G}_j)
//   [m]_j {U_dot}_j = {G}_j + sum [b]_j^T {lambda}
// Trees: the two equations together are one symmetric system in (U_dot, lambda) whose bodies
// and hinges form the tree. Eliminating them tip to base (a body, then its parent hinge, whose
// remainder adds to the parent body's matrix: the constraint-space form of the articulated-body
// recursion) creates no fill-in and costs O(number of bodies), against O(bodies^3) for a dense S
// and the symbolic overhead of a general sparse LDL^T. Closed loops: S is assembled densely
// (S_ac = Z_a^T Z_c, Z = L^-1 B^T, [m] = L L^T) and factored by LDL^T; redundant constraints
// (rigid closed loops) make S singular, and a rank-revealing complete orthogonal decomposition
// then gives the minimum-norm multipliers.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/dynamics/workspace.h"
#include "core/model/model.h"

namespace flexdyn::dynamics {

class ConstraintSolver {
 public:
  /// body_constraints: per body, the constrained hinges acting on it (Workspace::body_constraints).
  ConstraintSolver(const Model& model,
                   const std::vector<std::vector<ConstraintIncidence>>& body_constraints);

  /// Solves II-6 for lambda and II-1 for every body's U_dot (into ws->bodies), given the
  /// bodies' mass matrices, their factors m_llt and force vectors G and the hinges'
  /// coefficients in *ws. `rhs` holds alpha_ddot - b_dot U per constraint row on entry and is
  /// scratch afterwards. Returns false (and a reason) when the constraints are inconsistent.
  bool Solve(const Model& model, Eigen::VectorXd* rhs, Workspace* ws, Eigen::VectorXd* lambda,
             std::string* reason);

  /// A = L L^T of a symmetric positive definite 6 x 6 matrix (lower triangle of A read).
  /// Hand-written: Eigen's LLT works on dynamic-size blocks even for fixed sizes and took
  /// ~700 instructions per 6 x 6 factor (callgrind), these unrolled loops ~220; the tree
  /// elimination factors two per body. Solves use Eigen's (unrolled) triangular views.
  struct Cholesky6 {
    Eigen::Matrix<double, 6, 6> L = Eigen::Matrix<double, 6, 6>::Zero();  ///< lower triangular
    /// False if not positive definite. `unit_rows` (6 flags, optional): rows whose row and
    /// column of A are those of I (free hinge coordinates) get a unit column without a sqrt.
    bool Compute(const Eigen::Matrix<double, 6, 6>& A, const bool* unit_rows = nullptr);
    auto matrixL() const { return L.triangularView<Eigen::Lower>(); }
    auto matrixU() const { return L.transpose().triangularView<Eigen::Upper>(); }
  };
  /// Articulated body of the tree elimination: [m] plus the terms its children's hinges add.
  struct ArticulatedBody {
    Eigen::MatrixXd M;                ///< (6+N)^2; of rigid bodies only the lower triangle
    Eigen::VectorXd G;                ///< (6+N) force, then L^-1 of it
    Cholesky6 llt6;                   ///< M = L L^T, rigid bodies
    Eigen::LLT<Eigen::MatrixXd> llt;  ///< M = L L^T, flexible bodies
  };
  /// Joint-space elimination of a tree hinge whose child is rigid, whose [b_child] (6 x 6) is
  /// then invertible (block lower triangular: rotation rates do not depend on v). With
  /// X = b_c^-1 b_p, S = the free columns of b_c^-1, c = b_c^-1 r (r: the II-6 right-hand side
  /// on constrained rows, 0 on free rows) the child's motion is U_dot_c = c - X U_dot_p +
  /// S beta_ddot_f; its free rows carry no multiplier (S^T (M U_dot_c - G) = 0), so
  ///   beta_ddot_f = D^-1 (S^T G - U^T (c - X U_dot_p)),  U = M S,  D = S^T M S,
  ///   parent:  M_p += X^T A X,  G_p += X^T (A c - G + U D^-1 S^T G),  A = M - U D^-1 U^T,
  ///   lambda = b_c^-T (M U_dot_c - G)   (its free entries vanish).
  /// The same equations as the constraint-space form (A = b_c^T D_cc^-1 b_c in its terms), but
  /// only D (nf x nf, one scalar for a revolute) is inverted and M needs no factor: the
  /// articulated-body recursion, with [b] in place of spatial transforms.
  struct JointSpaceHinge {
    Eigen::Matrix<double, 6, 6> B_inv;                    ///< b_child^-1
    Eigen::Matrix<double, 6, Eigen::Dynamic> X;           ///< b_child^-1 b_parent
    Eigen::Matrix<double, 6, Eigen::Dynamic> AX;          ///< scratch: A X
    Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6> S;  ///< free columns of b_child^-1
    Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6> U;  ///< M S
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6> D_inv;  ///< (S^T M S)^-1
    Eigen::Matrix<double, 6, 6> M;  ///< the child's articulated matrix, both triangles
    Eigen::Matrix<double, 6, 1> c;  ///< b_child^-1 r
  };
  /// A tree hinge joining `parent` (-1: inertial) to `child`. Its six coordinates are kept in
  /// place; the rows of free coordinates are zero in B and identity in D, so their multipliers
  /// are zero and every block is a fixed 6 x 6.
  struct TreeHinge {
    int hinge = -1, child = -1, parent = -1;
    bool child_on_q = true;
    Eigen::Matrix<double, Eigen::Dynamic, 6> Z;  ///< (6+N_child) x 6: L^-1 B_child^T
    Eigen::Matrix<double, 6, Eigen::Dynamic> T;  ///< 6 x (6+N_parent): L_D^-1 B_parent
    Cholesky6 D_llt;  ///< D = B_child M^-1 B_child^T = L_D L_D^T
    Eigen::Matrix<double, 6, 1> s;               ///< L_D^-1 (rhs - B_child M^-1 G)
    /// Rigid child: eliminated in joint space instead (see JointSpaceHinge).
    bool joint_space = false;  ///< eligible (rigid child, constrained rows)
    bool joint_space_used = false;  ///< in the current evaluation
    JointSpaceHinge js;
  };

 private:
  bool SolveTree(const Model& model, const Eigen::VectorXd& rhs, Workspace* ws,
                 Eigen::VectorXd* lambda);
  bool SolveDense(const Model& model, Eigen::VectorXd* rhs, Workspace* ws,
                  Eigen::VectorXd* lambda, std::string* reason);

  bool use_dense_ = false;
  // Tree elimination.
  std::vector<TreeHinge> tree_;  ///< in tree order (base to tip)
  std::vector<ArticulatedBody> articulated_;
  // Dense S.
  std::vector<std::vector<Eigen::MatrixXd>> Z_;  ///< per body and incidence: L^-1 B^T
  std::vector<Eigen::VectorXd> g_;               ///< per body: L^-1 G
  Eigen::MatrixXd S_dense_;
  Eigen::LDLT<Eigen::MatrixXd> dense_ldlt_;
};

}  // namespace flexdyn::dynamics
