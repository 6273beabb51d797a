#include "core/dynamics/constraint_solver.h"

#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace flexdyn::dynamics {
namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
template <int kN>
using Mat = Eigen::Matrix<double, kN, kN>;
template <int kN>
using Vec = Eigen::Matrix<double, kN, 1>;
using ArticulatedBody = ConstraintSolver::ArticulatedBody;
using TreeHinge = ConstraintSolver::TreeHinge;

// The tree kernels below are templates on the body size: kN = 6 for rigid bodies gives Eigen
// fixed-size (unrolled, allocation-free) code, Eigen::Dynamic serves flexible bodies. Triangular
// solves go column by column because Eigen unrolls them only for fixed-size vectors.

template <int kN>
decltype(auto) Factor(const ArticulatedBody& body) {
  if constexpr (kN == 6) {
    return (body.llt6);
  } else {
    return (body.llt);
  }
}

template <int kN>
decltype(auto) Factor(ArticulatedBody* body) {
  if constexpr (kN == 6) {
    return (body->llt6);
  } else {
    return (body->llt);
  }
}

// M = L L^T of the articulated body and G <- L^-1 G. False if M is not positive definite.
template <int kN>
bool FactorBody(ArticulatedBody* body) {
  const int n = static_cast<int>(body->M.rows());
  if constexpr (kN == 6) {
    if (!body->llt6.Compute(Eigen::Map<const Mat6>(body->M.data()))) return false;
  } else {
    body->llt.compute(body->M);
    if (body->llt.info() != Eigen::Success) return false;
  }
  Factor<kN>(*body).matrixL().solveInPlace(Eigen::Map<Vec<kN>>(body->G.data(), n));
  return true;
}

// D = L_D L_D^T as Cholesky6::Compute, for a D whose free rows and columns are those of I
// (EliminateChildSide): their columns of L_D are unit columns, set directly instead of paying
// a sqrt and a division each. The constrained columns see only exact zeros from them, so the
// factor is the same to the bit.
bool FactorHingeMatrix(const Mat6& D, const Hinge& hinge, ConstraintSolver::Cholesky6* llt) {
  bool free[6] = {false, false, false, false, false, false};
  for (int c : hinge.free_coords) free[c] = true;
  return llt->Compute(D, free);
}

// Child side of hinge `th`: Z = L^-1 B^T, D = Z^T Z, s = L_D^-1 (rhs - Z^T L^-1 G), with B the
// constrained rows of b (6 x n). False if D is not positive definite; else widens the range of
// D's pivots on constrained rows.
template <int kN>
bool EliminateChildSide(const ArticulatedBody& child, const Eigen::MatrixXd& b,
                        const Hinge& hinge, const double* rhs, TreeHinge* th, double* pivot_min,
                        double* pivot_max) {
  const int n = static_cast<int>(child.M.rows());
  Eigen::Map<Eigen::Matrix<double, kN, 6>> Z(th->Z.data(), n, 6);
  const auto L = Factor<kN>(child).matrixL();
  Vec6 r = Vec6::Zero();
  for (size_t i = 0; i < hinge.constrained_coords.size(); ++i) {
    const int c = hinge.constrained_coords[i];
    Z.col(c) = b.row(c).transpose();
    L.solveInPlace(Z.col(c));
    r(c) = rhs[i];
  }
  for (int c : hinge.free_coords) Z.col(c).setZero();
  // Lower triangle only (Cholesky6 reads no more). Only the constrained pairs need products:
  // the free columns of Z are zero, so their rows of D are those of I (the dots would be 0).
  Mat6 D = Mat6::Identity();
  const std::vector<int>& cc = hinge.constrained_coords;  // ascending
  for (size_t jj = 0; jj < cc.size(); ++jj)
    for (size_t ii = jj; ii < cc.size(); ++ii)
      D(cc[ii], cc[jj]) = Z.col(cc[ii]).dot(Z.col(cc[jj]));
  r.noalias() -= Z.transpose() * Eigen::Map<const Vec<kN>>(child.G.data(), n);
  if (!FactorHingeMatrix(D, hinge, &th->D_llt)) return false;
  th->s = r;
  th->D_llt.matrixL().solveInPlace(th->s);
  for (int c : hinge.constrained_coords) {
    const double d = th->D_llt.L(c, c) * th->D_llt.L(c, c);
    *pivot_min = std::min(*pivot_min, d);
    *pivot_max = std::max(*pivot_max, d);
  }
  return true;
}

// Parent side: T = L_D^-1 B_parent; the parent's articulated matrix and force gain T^T T and
// T^T s (what remains of the child branch once its multipliers are eliminated).
template <int kN>
void AddToParent(const Eigen::MatrixXd& b, const Hinge& hinge, TreeHinge* th,
                 ArticulatedBody* parent) {
  const int n = static_cast<int>(parent->M.rows());
  Eigen::Map<Eigen::Matrix<double, 6, kN>> T(th->T.data(), 6, n);
  T.setZero();
  for (int c : hinge.constrained_coords) T.row(c) = b.row(c);
  const auto L_D = th->D_llt.matrixL();
  for (int j = 0; j < n; ++j) L_D.solveInPlace(T.col(j));
  Eigen::Map<Mat<kN>> M(parent->M.data(), n, n);
  if constexpr (kN == 6) {
    for (int j = 0; j < 6; ++j)  // lower triangle only: Cholesky6 reads no more
      for (int i = j; i < 6; ++i) M(i, j) += T.col(i).dot(T.col(j));
  } else {
    M.noalias() += T.transpose().lazyProduct(T);  // small: no GEMM packing
  }
  Eigen::Map<Vec<kN>>(parent->G.data(), n).noalias() += T.transpose() * th->s;
}

// Base to tip: the hinge's multipliers from its parent's acceleration, then the child's.
template <int kN>
void SubtractParentAcceleration(const TreeHinge& th, const Eigen::VectorXd& U_dot_parent,
                                Vec6* x) {
  const int n = static_cast<int>(U_dot_parent.size());
  x->noalias() -= Eigen::Map<const Eigen::Matrix<double, 6, kN>>(th.T.data(), 6, n) *
                  Eigen::Map<const Vec<kN>>(U_dot_parent.data(), n);
}

template <int kN>
void CalcChildAcceleration(const ArticulatedBody& child, const TreeHinge& th, bool constrained,
                           const Vec6& lambda6, Eigen::VectorXd* U_dot) {
  const int n = static_cast<int>(child.M.rows());
  Eigen::Map<Vec<kN>> a(U_dot->data(), n);
  a = Eigen::Map<const Vec<kN>>(child.G.data(), n);
  if (constrained)
    a.noalias() += Eigen::Map<const Eigen::Matrix<double, kN, 6>>(th.Z.data(), n, 6) * lambda6;
  Factor<kN>(child).matrixU().solveInPlace(a);
}

// A rigid child's [b] is block lower triangular (CalcHingeCoefficients: the rotation rows
// have no v columns); the joint-space elimination relies on it.
[[maybe_unused]] bool IsBlockLowerTriangular(const Eigen::MatrixXd& b) {  // asserts only
  return b.cols() == 6 && b.block<3, 3>(0, 3).isZero(0.0);
}

// Inverse of a 3 x 3 block by cofactors; false if it is numerically singular.
bool Invert3(const Eigen::Matrix3d& a, Eigen::Matrix3d* inv) {
  const double scale = a.cwiseAbs().maxCoeff();
  double det = 0.0;
  bool invertible = false;
  a.computeInverseAndDetWithCheck(*inv, det, invertible, 1e-12 * scale * scale * scale);
  return invertible;
}

// Child side of a joint-space hinge (ConstraintSolver::JointSpaceHinge): B_inv, S, c, U, D^-1
// and A. False if b_child or S^T M S is singular.
bool EliminateJointSpaceChild(const ArticulatedBody& child, const Eigen::MatrixXd& b_child,
                              const Hinge& hinge, const double* rhs, TreeHinge* th, Mat6* A) {
  ConstraintSolver::JointSpaceHinge& js = th->js;
  const Eigen::Map<const Mat6> b(b_child.data());
  assert(IsBlockLowerTriangular(b_child));
  Eigen::Matrix3d a_inv;
  if (!Invert3(b.topLeftCorner<3, 3>(), &a_inv)) return false;
  // d is orthogonal (R_PQ R_QB, or -R_PB for a child on the p side): d^-1 = d^T.
  const Eigen::Matrix3d d_inv = b.bottomRightCorner<3, 3>().transpose();
  // [a 0; c d]^-1 = [a^-1 0; -d^-1 c a^-1 d^-1].
  Eigen::Matrix3d ca_inv;
  ca_inv.noalias() = b.bottomLeftCorner<3, 3>() * a_inv;
  js.B_inv.topLeftCorner<3, 3>() = a_inv;
  js.B_inv.topRightCorner<3, 3>().setZero();
  js.B_inv.bottomLeftCorner<3, 3>().noalias() = -d_inv * ca_inv;
  js.B_inv.bottomRightCorner<3, 3>() = d_inv;
  Vec6 r = Vec6::Zero();
  for (size_t i = 0; i < hinge.constrained_coords.size(); ++i)
    r(hinge.constrained_coords[i]) = rhs[i];
  js.c.head<3>().noalias() = a_inv * r.head<3>();
  js.c.tail<3>().noalias() = js.B_inv.bottomLeftCorner<3, 3>() * r.head<3>();
  js.c.tail<3>().noalias() += d_inv * r.tail<3>();
  js.M = Eigen::Map<const Mat6>(child.M.data()).selfadjointView<Eigen::Lower>();
  const int nf = static_cast<int>(hinge.free_coords.size());
  js.S.resize(6, nf);
  for (int i = 0; i < nf; ++i) js.S.col(i) = js.B_inv.col(hinge.free_coords[i]);
  js.U.resize(6, nf);
  const double m_scale = js.M.diagonal().cwiseAbs().maxCoeff();
  js.D_inv.resize(nf, nf);
  if (nf == 1) {  // fixed-size: a revolute or a slider
    const Vec6 s1 = js.S.col(0);
    const Vec6 u1 = js.M * s1;
    js.U.col(0) = u1;
    const double d = s1.dot(u1);
    if (!(d > 1e-12 * m_scale * s1.squaredNorm())) return false;
    js.D_inv(0, 0) = 1.0 / d;
    const Vec6 u1_scaled = u1 * js.D_inv(0, 0);
    A->noalias() = js.M - u1_scaled * u1.transpose();
  } else {
    js.U.noalias() = js.M * js.S;
    const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6> D =
        js.S.transpose() * js.U;
    Eigen::LLT<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>> llt(D);
    if (llt.info() != Eigen::Success) return false;
    for (int i = 0; i < nf; ++i) {
      const double l = llt.matrixLLT()(i, i);
      if (!(l * l > 1e-12 * m_scale * js.S.col(i).squaredNorm())) return false;
    }
    js.D_inv.setIdentity();
    llt.solveInPlace(js.D_inv);
    A->noalias() = js.M - js.U * js.D_inv * js.U.transpose();
  }
  return true;
}

// G_p += X^T (A c - G + U D^-1 S^T G), the force part of the joint-space elimination (G: the
// child's articulated force).
template <typename XType>
void AddJointSpaceForce(const ArticulatedBody& child, const Mat6& A, const TreeHinge& th,
                        const XType& X, ArticulatedBody* parent) {
  const ConstraintSolver::JointSpaceHinge& js = th.js;
  const Eigen::Map<const Vec6> G(child.G.data());
  Vec6 f = A * js.c - G;
  if (js.S.cols() == 1) {
    f += Vec6(js.U.col(0)) * (js.D_inv(0, 0) * Vec6(js.S.col(0)).dot(G));
  } else {
    f.noalias() += js.U * (js.D_inv * (js.S.transpose() * G));
  }
  const int n = static_cast<int>(X.cols());
  Eigen::Map<Vec<XType::ColsAtCompileTime>>(parent->G.data(), n).noalias() += X.transpose() * f;
}

// Parent side of a joint-space hinge with a flexible parent: X = b_c^-1 b_p (6 x (6+N)),
// M_p += X^T A X and the force part.
void AddJointSpaceToFlexibleParent(const Eigen::MatrixXd& b_parent, const Mat6& A,
                                   const ArticulatedBody& child, TreeHinge* th,
                                   ArticulatedBody* parent) {
  ConstraintSolver::JointSpaceHinge& js = th->js;
  js.X.noalias() = js.B_inv * b_parent;
  js.AX.noalias() = A * js.X;
  parent->M.noalias() += js.X.transpose().lazyProduct(js.AX);  // small: no GEMM packing
  AddJointSpaceForce(child, A, *th, js.X, parent);
}

// Skew(r) m for a 3 x 3 m, column by column r x m_j (18 instead of 27 multiplications).
inline Eigen::Matrix3d SkewTimes(const Eigen::Vector3d& r, const Eigen::Matrix3d& m) {
  Eigen::Matrix3d out;
  for (int j = 0; j < 3; ++j) {
    out(0, j) = r(1) * m(2, j) - r(2) * m(1, j);
    out(1, j) = r(2) * m(0, j) - r(0) * m(2, j);
    out(2, j) = r(0) * m(1, j) - r(1) * m(0, j);
  }
  return out;
}

// m Skew(r) = -(Skew(r) m^T)^T, row by row.
inline Eigen::Matrix3d TimesSkew(const Eigen::Matrix3d& m, const Eigen::Vector3d& r) {
  Eigen::Matrix3d out;
  for (int i = 0; i < 3; ++i) {
    out(i, 0) = m(i, 1) * r(2) - m(i, 2) * r(1);
    out(i, 1) = m(i, 2) * r(0) - m(i, 0) * r(2);
    out(i, 2) = m(i, 0) * r(1) - m(i, 1) * r(0);
  }
  return out;
}

// Parent side of a joint-space hinge between two rigid bodies. With no relative rate the child
// moves with the parent, U_c = -X U_p, so X is minus a rigid-body transform:
// X = [E 0; -E Skew(r) E], E = -R_cp orthogonal, r the offset of the reference points. Then
// X^T A X = T^T (R^T A R) T with R = diag(E, E), T = [I 0; -Skew(r) I]: six 3 x 3 products
// and three cross-product sweeps instead of the fourteen 3 x 3 products of the block form
// (the articulated-inertia transform of Featherstone, Rigid Body Dynamics Algorithms, 2.8).
// Writes the lower triangle of M_p (Cholesky6 and the joint-space child read no more).
void AddJointSpaceToRigidParent(const Eigen::MatrixXd& b_parent, const Mat6& A,
                                const ArticulatedBody& child, TreeHinge* th,
                                ArticulatedBody* parent) {
  using Mat3 = Eigen::Matrix3d;
  ConstraintSolver::JointSpaceHinge& js = th->js;
  const Eigen::Map<const Mat6> bp(b_parent.data());
  Eigen::Map<Mat6> X(js.X.data());
  const auto Bi11 = js.B_inv.topLeftCorner<3, 3>();
  Mat3 E, F;
  E.noalias() = Bi11 * bp.topLeftCorner<3, 3>();
  F.noalias() = js.B_inv.bottomLeftCorner<3, 3>() * bp.topLeftCorner<3, 3>();
  F.noalias() += js.B_inv.bottomRightCorner<3, 3>() * bp.bottomLeftCorner<3, 3>();
  X.topLeftCorner<3, 3>() = E;
  X.topRightCorner<3, 3>().setZero();
  X.bottomLeftCorner<3, 3>() = F;
  X.bottomRightCorner<3, 3>() = E;
  // Skew(r) = -E^T F (E^T E = I); its antisymmetric part gives r.
  Mat3 r_skew;
  r_skew.noalias() = -E.transpose() * F;
  const Eigen::Vector3d r(0.5 * (r_skew(2, 1) - r_skew(1, 2)), 0.5 * (r_skew(0, 2) - r_skew(2, 0)),
                          0.5 * (r_skew(1, 0) - r_skew(0, 1)));
  // B = R^T A R.
  Mat3 AE, B11, B21, B22;
  AE.noalias() = A.topLeftCorner<3, 3>() * E;
  B11.noalias() = E.transpose() * AE;
  AE.noalias() = A.bottomLeftCorner<3, 3>() * E;
  B21.noalias() = E.transpose() * AE;
  AE.noalias() = A.bottomRightCorner<3, 3>() * E;
  B22.noalias() = E.transpose() * AE;
  // T^T B T = [B11 + Q + Q^T - Skew(r) P, .; B21 - P, B22], P = B22 Skew(r), Q = Skew(r) B21.
  const Mat3 P = TimesSkew(B22, r);
  const Mat3 Q = SkewTimes(r, B21);
  Eigen::Map<Mat6> M(parent->M.data());
  M.topLeftCorner<3, 3>() += B11 + Q + Q.transpose() - SkewTimes(r, P);
  M.bottomLeftCorner<3, 3>() += B21 - P;
  M.bottomRightCorner<3, 3>() += B22;
  AddJointSpaceForce(child, A, *th, X, parent);
}

// Base to tip for a joint-space hinge: the child's accelerations and the hinge's multipliers.
template <int kN>
void CalcJointSpaceChild(const ArticulatedBody& child, const TreeHinge& th,
                         const Eigen::VectorXd* U_dot_parent, Vec6* lambda6,
                         Eigen::VectorXd* U_dot) {
  const ConstraintSolver::JointSpaceHinge& js = th.js;
  Vec6 a = js.c;
  if (U_dot_parent != nullptr) {
    const int n = static_cast<int>(U_dot_parent->size());
    a.noalias() -= Eigen::Map<const Eigen::Matrix<double, 6, kN>>(js.X.data(), 6, n) *
                   Eigen::Map<const Vec<kN>>(U_dot_parent->data(), n);
  }
  const Eigen::Map<const Vec6> G(child.G.data());
  if (js.S.cols() == 1) {
    const Vec6 s1 = js.S.col(0);
    const double beta_ddot = js.D_inv(0, 0) * (s1.dot(G) - Vec6(js.U.col(0)).dot(a));
    a += s1 * beta_ddot;
  } else {
    const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> beta_ddot_free =
        js.D_inv * (js.S.transpose() * G - js.U.transpose() * a);
    a.noalias() += js.S * beta_ddot_free;
  }
  Eigen::Map<Vec6>(U_dot->data()) = a;
  const Vec6 f = js.M * a - G;
  lambda6->noalias() = js.B_inv.transpose() * f;
}

bool IsRigid(const Eigen::MatrixXd& M) { return M.rows() == 6; }

}  // namespace

bool ConstraintSolver::Cholesky6::Compute(const Eigen::Matrix<double, 6, 6>& A,
                                           const bool* unit_rows) {
#pragma GCC unroll 6
  for (int j = 0; j < 6; ++j) {
    if (unit_rows != nullptr && unit_rows[j]) {  // row and column j of A are those of I
      L.col(j).setZero();
      L(j, j) = 1.0;
      continue;
    }
    double d = A(j, j);
#pragma GCC unroll 6
    for (int k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
    if (!(d > 0.0)) return false;
    const double inv_l_jj = 1.0 / std::sqrt(d);
    L(j, j) = d * inv_l_jj;
#pragma GCC unroll 6
    for (int i = j + 1; i < 6; ++i) {
      double x = A(i, j);
#pragma GCC unroll 6
      for (int k = 0; k < j; ++k) x -= L(i, k) * L(j, k);
      L(i, j) = x * inv_l_jj;
    }
  }
  return true;
}

ConstraintSolver::ConstraintSolver(
    const Model& model, const std::vector<std::vector<ConstraintIncidence>>& body_constraints)
    : articulated_(model.num_bodies()), Z_(model.num_bodies()), g_(model.num_bodies()) {
  for (int j = 0; j < model.num_bodies(); ++j) {
    const int n = model.body(j).inertia.size();
    articulated_[j].M.setZero(n, n);
    articulated_[j].G.setZero(n);
    articulated_[j].llt = Eigen::LLT<Eigen::MatrixXd>(n);
    g_[j].setZero(n);
    for (const ConstraintIncidence& inc : body_constraints[j]) {
      const int rows = static_cast<int>(model.hinge(inc.hinge).constrained_coords.size());
      Z_[j].push_back(Eigen::MatrixXd::Zero(n, rows));
    }
  }
  tree_.resize(model.tree_order().size());
  for (size_t i = 0; i < tree_.size(); ++i) {
    const int k = model.tree_order()[i];
    const Hinge& hinge = model.hinge(k);
    TreeHinge& th = tree_[i];
    th.hinge = k;
    th.child_on_q = hinge.p_is_parent;
    th.child = hinge.p_is_parent ? hinge.q.body : hinge.p.body;
    th.parent = hinge.p_is_parent ? hinge.p.body : hinge.q.body;
    th.Z.setZero(model.body(th.child).inertia.size(), 6);
    th.T.setZero(6, th.parent >= 0 ? model.body(th.parent).inertia.size() : 0);
    th.s.setZero();
    const int n_parent = th.parent >= 0 ? model.body(th.parent).inertia.size() : 0;
    th.joint_space = model.body(th.child).inertia.size() == 6 && !hinge.constrained_coords.empty();
    th.js.X.setZero(6, n_parent);
    th.js.AX.setZero(6, n_parent);
  }
  use_dense_ = model.has_loops();
  S_dense_.setZero(model.num_constraints(), model.num_constraints());
}

bool ConstraintSolver::SolveTree(const Model& model, const Eigen::VectorXd& rhs, Workspace* ws,
                                 Eigen::VectorXd* lambda) {
  for (int j = 0; j < model.num_bodies(); ++j) {
    if (IsRigid(articulated_[j].M)) {  // fixed-size copies
      Eigen::Map<Mat6>(articulated_[j].M.data()) = Eigen::Map<const Mat6>(ws->bodies[j].m_eom.data());
      Eigen::Map<Vec6>(articulated_[j].G.data()) = Eigen::Map<const Vec6>(ws->bodies[j].G.data());
    } else {
      articulated_[j].M = ws->bodies[j].m_eom;
      articulated_[j].G = ws->bodies[j].G;
    }
  }
  // Tip to base: factor each body once all its children have been added to it.
  double pivot_min = std::numeric_limits<double>::infinity();
  double pivot_max = 0.0;
  for (auto it = tree_.rbegin(); it != tree_.rend(); ++it) {
    TreeHinge& th = *it;
    const Hinge& hinge = model.hinge(th.hinge);
    ArticulatedBody& child = articulated_[th.child];
    const kinematics::HingeCoefficients& coeff = ws->hinges[th.hinge].coeff;
    const Eigen::MatrixXd& b_child = th.child_on_q ? coeff.b_q : coeff.b_p;
    const double* rhs_rows = rhs.data() + hinge.lambda_offset;
    // A rigid child's [b] is block lower triangular by construction (IsBlockLowerTriangular).
    th.joint_space_used = th.joint_space;
    if (th.joint_space_used) {
      Mat6 A;
      if (!EliminateJointSpaceChild(child, b_child, hinge, rhs_rows, &th, &A)) return false;
      if (th.parent < 0) continue;
      ArticulatedBody& parent = articulated_[th.parent];
      const Eigen::MatrixXd& b_parent = th.child_on_q ? coeff.b_p : coeff.b_q;
      if (IsRigid(parent.M)) {
        assert(IsBlockLowerTriangular(b_parent));
        AddJointSpaceToRigidParent(b_parent, A, child, &th, &parent);
      } else {
        AddJointSpaceToFlexibleParent(b_parent, A, child, &th, &parent);
      }
      continue;
    }
    if (!(IsRigid(child.M) ? FactorBody<6>(&child) : FactorBody<Eigen::Dynamic>(&child)))
      return false;
    if (hinge.constrained_coords.empty()) continue;
    const bool ok =
        IsRigid(child.M)
            ? EliminateChildSide<6>(child, b_child, hinge, rhs_rows, &th, &pivot_min, &pivot_max)
            : EliminateChildSide<Eigen::Dynamic>(child, b_child, hinge, rhs_rows, &th,
                                                 &pivot_min, &pivot_max);
    if (!ok) return false;
    if (th.parent < 0) continue;
    ArticulatedBody& parent = articulated_[th.parent];
    const Eigen::MatrixXd& b_parent = th.child_on_q ? coeff.b_p : coeff.b_q;
    if (IsRigid(parent.M)) {
      AddToParent<6>(b_parent, hinge, &th, &parent);
    } else {
      AddToParent<Eigen::Dynamic>(b_parent, hinge, &th, &parent);
    }
  }
  // Same pivot test as a scalar LDL^T of the whole system would make.
  if (pivot_max > 0.0 && !(pivot_min > 1e-12 * pivot_max)) return false;
  // Base to tip: multipliers of each hinge, then its child's accelerations.
  for (const TreeHinge& th : tree_) {
    const Hinge& hinge = model.hinge(th.hinge);
    if (th.joint_space_used) {
      const Eigen::VectorXd* U_dot_parent =
          th.parent >= 0 ? &ws->bodies[th.parent].U_dot : nullptr;
      Vec6 lambda6;
      if (U_dot_parent == nullptr || U_dot_parent->size() == 6) {
        CalcJointSpaceChild<6>(articulated_[th.child], th, U_dot_parent, &lambda6,
                               &ws->bodies[th.child].U_dot);
      } else {
        CalcJointSpaceChild<Eigen::Dynamic>(articulated_[th.child], th, U_dot_parent, &lambda6,
                                            &ws->bodies[th.child].U_dot);
      }
      int row = hinge.lambda_offset;
      for (int c : hinge.constrained_coords) (*lambda)(row++) = lambda6(c);
      continue;
    }
    const bool constrained = !hinge.constrained_coords.empty();
    Vec6 lambda6 = Vec6::Zero();
    if (constrained) {
      lambda6 = th.s;
      if (th.parent >= 0) {
        const Eigen::VectorXd& U_dot_parent = ws->bodies[th.parent].U_dot;
        if (U_dot_parent.size() == 6) {
          SubtractParentAcceleration<6>(th, U_dot_parent, &lambda6);
        } else {
          SubtractParentAcceleration<Eigen::Dynamic>(th, U_dot_parent, &lambda6);
        }
      }
      th.D_llt.matrixU().solveInPlace(lambda6);
      int row = hinge.lambda_offset;
      for (int c : hinge.constrained_coords) (*lambda)(row++) = lambda6(c);
    }
    const ArticulatedBody& child = articulated_[th.child];
    Eigen::VectorXd* U_dot = &ws->bodies[th.child].U_dot;
    if (IsRigid(child.M)) {
      CalcChildAcceleration<6>(child, th, constrained, lambda6, U_dot);
    } else {
      CalcChildAcceleration<Eigen::Dynamic>(child, th, constrained, lambda6, U_dot);
    }
  }
  return true;
}

bool ConstraintSolver::SolveDense(const Model& model, Eigen::VectorXd* rhs, Workspace* ws,
                                  Eigen::VectorXd* lambda, std::string* reason) {
  const int m = model.num_constraints();
  S_dense_.setZero(m, m);
  for (int j = 0; j < model.num_bodies(); ++j) {
    const std::vector<ConstraintIncidence>& inc = ws->body_constraints[j];
    if (inc.empty()) continue;
    const BodyWork& bw = ws->bodies[j];
    const auto L = bw.m_llt.matrixL();
    g_[j] = bw.G;
    L.solveInPlace(g_[j]);
    for (size_t a = 0; a < inc.size(); ++a) {
      const Hinge& hinge = model.hinge(inc[a].hinge);
      const kinematics::HingeCoefficients& coeff = ws->hinges[inc[a].hinge].coeff;
      const Eigen::MatrixXd& b = inc[a].p_side ? coeff.b_p : coeff.b_q;
      Eigen::MatrixXd& Z = Z_[j][a];
      const int r = static_cast<int>(hinge.constrained_coords.size());
      for (int i = 0; i < r; ++i) Z.col(i) = b.row(hinge.constrained_coords[i]).transpose();
      L.solveInPlace(Z);
      rhs->segment(hinge.lambda_offset, r).noalias() -= Z.transpose() * g_[j];  // b m^-1 G
    }
    for (size_t a = 0; a < inc.size(); ++a) {
      const int off_a = model.hinge(inc[a].hinge).lambda_offset;
      for (size_t c = 0; c < inc.size(); ++c) {
        const int off_c = model.hinge(inc[c].hinge).lambda_offset;
        S_dense_.block(off_a, off_c, Z_[j][a].cols(), Z_[j][c].cols()).noalias() +=
            Z_[j][a].transpose() * Z_[j][c];
      }
    }
  }
  if (m > 0) dense_ldlt_.compute(S_dense_);
  if (m == 0) {
    // No constraints: the bodies move independently.
  } else if (dense_ldlt_.info() == Eigen::Success &&
             dense_ldlt_.vectorD().minCoeff() >
                 1e-10 * dense_ldlt_.vectorD().cwiseAbs().maxCoeff()) {
    *lambda = dense_ldlt_.solve(*rhs);
  } else {
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(S_dense_);
    cod.setThreshold(1e-10);
    *lambda = cod.solve(*rhs);
    ws->redundant_constraints_seen = true;
    const double residual = (S_dense_ * *lambda - *rhs).norm();
    const double scale = rhs->norm() + S_dense_.norm() * lambda->norm();
    if (residual > 1e-6 * scale + 1e-12) {
      *reason = "singular constraint matrix: the hinge constraints are inconsistent (rank " +
                std::to_string(cod.rank()) + " of " + std::to_string(m) + ", residual " +
                std::to_string(residual) + ")";
      return false;
    }
  }
  // II-1: [m] U_dot = G + sum b^T lambda over the constrained hinges on each body.
  for (int j = 0; j < model.num_bodies(); ++j) {
    BodyWork& bw = ws->bodies[j];
    bw.force = bw.G;
    for (const ConstraintIncidence& inc : ws->body_constraints[j]) {
      const Hinge& hinge = model.hinge(inc.hinge);
      const kinematics::HingeCoefficients& coeff = ws->hinges[inc.hinge].coeff;
      const Eigen::MatrixXd& b = inc.p_side ? coeff.b_p : coeff.b_q;
      int row = hinge.lambda_offset;
      for (int c : hinge.constrained_coords) bw.force += b.row(c).transpose() * (*lambda)(row++);
    }
    bw.U_dot = bw.m_llt.solve(bw.force);
  }
  return true;
}

bool ConstraintSolver::Solve(const Model& model, Eigen::VectorXd* rhs, Workspace* ws,
                             Eigen::VectorXd* lambda, std::string* reason) {
  lambda->setZero(model.num_constraints());
  if (!use_dense_) {
    if (SolveTree(model, *rhs, ws, lambda)) return true;
    // Singular: fall back to the dense rank-revealing path from now on.
    use_dense_ = true;
    lambda->setZero();
  }
  return SolveDense(model, rhs, ws, lambda, reason);
}

}  // namespace flexdyn::dynamics
