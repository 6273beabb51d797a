#include "core/kinematics/hinge_kinematics.h"

#include <unsupported/Eigen/AutoDiff>

namespace flexdyn::kinematics {
namespace {

// A 3x3 block of [b] and its time derivative along the motion. Products follow the product rule,
// so every block's rate is formed next to its value (forward-mode differentiation at the level
// of 3x3 blocks: fixed-size and allocation-free, unlike dual-number matrices of dynamic size).
// `constant` marks a block whose rate is zero, whose rate terms are then skipped; `identity` one
// that is exactly I (a point triad aligned with its body axes), whose products are skipped.
struct Rated3 {
  Eigen::Matrix3d value;
  Eigen::Matrix3d rate;
  bool constant = true;
  bool identity = false;
  bool zero = false;  ///< value and rate exactly 0 (a point at its body's origin, delta = 0)
};

Rated3 Constant(const Eigen::Matrix3d& value) { return {value, Eigen::Matrix3d::Zero(), true}; }

Rated3 Zero3() {
  Rated3 r{Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero(), true};
  r.zero = true;
  return r;
}

Rated3 operator*(const Rated3& a, const Rated3& b) {
  if (a.zero || b.zero) return Zero3();
  if (a.identity) return b;
  if (b.identity) return a;
  Rated3 r;
  r.value.noalias() = a.value * b.value;
  r.constant = a.constant && b.constant;
  if (r.constant) {
    r.rate.setZero();
  } else if (a.constant) {
    r.rate.noalias() = a.value * b.rate;
  } else {
    r.rate.noalias() = a.rate * b.value;
    if (!b.constant) r.rate.noalias() += a.value * b.rate;
  }
  return r;
}

Rated3 operator+(const Rated3& a, const Rated3& b) {
  if (a.zero) return b;
  if (b.zero) return a;
  return {a.value + b.value, a.rate + b.rate, a.constant && b.constant};
}

Rated3 operator-(const Rated3& a) {
  Rated3 r{-a.value, -a.rate, a.constant};
  r.zero = a.zero;
  return r;
}

Rated3 Transpose(const Rated3& a) {
  if (a.identity) return a;
  return {a.value.transpose(), a.rate.transpose(), a.constant, a.identity};
}

Rated3 SkewRated(const Eigen::Vector3d& v, const Eigen::Vector3d& v_dot, bool constant) {
  if (v.isZero(0.0) && (constant || v_dot.isZero(0.0))) return Zero3();
  return {Skew<double>(v), Skew<double>(v_dot), constant};
}

using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;

Dual MakeDual(double value, double rate) {
  Dual x;
  x.value() = value;
  x.derivatives() = Eigen::Matrix<double, 1, 1>(rate);
  return x;
}

Rated3 Split(const Mat3<Dual>& m) {
  Rated3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      r.value(i, j) = m(i, j).value();
      r.rate(i, j) = m(i, j).derivatives()(0);
    }
  r.constant = false;
  return r;
}

// Point triad and position on a body at deformation xi (II-75, II-76) with their rates along
// xi_dot, and the elastic rotation-rate Jacobian J(sigma xi): w_BP_B = J sigma xi_dot.
struct RatedPoint {
  Rated3 R_BP;
  Eigen::Vector3d rho = Eigen::Vector3d::Zero(), rho_dot = Eigen::Vector3d::Zero();
  Rated3 J;  ///< only for points on flexible bodies
};

RatedPoint PointPoseRated(const HingePoint& point, const Eigen::VectorXd& xi,
                          const Eigen::VectorXd& xi_dot, bool with_rates) {
  RatedPoint out;
  if (xi.size() == 0) {
    out.R_BP = Constant(point.R_BP0);
    out.R_BP.identity = point.R_BP0 == Eigen::Matrix3d::Identity();
    out.rho = point.r_B;
    return out;
  }
  const Eigen::Vector3d phi = point.sigma * xi;
  out.rho.noalias() = point.h * xi;
  out.rho += point.r_B;
  if (!with_rates || xi_dot.size() == 0) {
    out.R_BP = Constant(RotationFromVector<double>(phi) * point.R_BP0);
    out.J = Constant(RotationVectorJacobian<double>(phi));
    return out;
  }
  // The rotation-vector maps are differentiated with dual numbers (3-vectors only).
  const Eigen::Vector3d phi_dot = point.sigma * xi_dot;
  out.rho_dot.noalias() = point.h * xi_dot;
  Vec3<Dual> phi_d;
  for (int i = 0; i < 3; ++i) phi_d(i) = MakeDual(phi(i), phi_dot(i));
  out.R_BP = Split(RotationFromVector<Dual>(phi_d)) * Constant(point.R_BP0);
  out.J = Split(RotationVectorJacobian<Dual>(phi_d));
  return out;
}

// ElementaryRotation with a shortcut for a zero angle (a locked coordinate at its usual initial
// value): cos 0 = 1 and sin 0 = 0 exactly, so the result is the same I, without the sincos call
// that profiling showed at ~8 % of a rigid-chain evaluation (two of a revolute's three angles).
struct Elementary {
  Eigen::Matrix3d R;
  bool identity;
};
Elementary ElementaryRotationOrIdentity(int axis, double angle) {
  if (angle == 0.0) return {Eigen::Matrix3d::Identity(), true};
  return {ElementaryRotation<double>(axis, angle), false};
}

// R1 R2 R3 as CalcRotationMatrix forms it ((R1 R2) R3), skipping the products with exact
// identities, which do not change a bit of the result.
Eigen::Matrix3d Product3(const Elementary& E1, const Elementary& E2, const Elementary& E3) {
  Eigen::Matrix3d R12;
  if (E1.identity) {
    R12 = E2.R;
  } else if (E2.identity) {
    R12 = E1.R;
  } else {
    R12.noalias() = E1.R * E2.R;
  }
  if (E3.identity) return R12;
  if (E1.identity && E2.identity) return E3.R;
  Eigen::Matrix3d R;
  R.noalias() = R12 * E3.R;
  return R;
}

// Rate of the elementary rotation E = ElementaryRotation(axis, angle) for angle rate `rate`,
// formed from E's own entries: dE/dangle is E with (c, s) replaced by (-s, c), axis row/column 0.
Rated3 ElementaryRotationRated(int axis, const Eigen::Matrix3d& E, double rate) {
  Rated3 r = Constant(E);
  const int i = (axis + 1) % 3;
  const int j = (axis + 2) % 3;
  const double c = E(i, i) * rate;
  const double s = E(j, i) * rate;
  r.rate(i, i) = -s;
  r.rate(i, j) = -c;
  r.rate(j, i) = c;
  r.rate(j, j) = -s;
  r.constant = false;
  return r;
}

// [pi_dot] (C-16) of an Euler hinge: the rate of [pi]'s columns (R2 R3)^T e_a1, R3^T e_a2, e_a3.
Eigen::Matrix3d CalcPiDot(const Hinge& hinge, const HingeRotationTerms& rotation,
                          const Eigen::Vector3d& theta_dot) {
  const std::array<int, 3> a = SequenceAxes(hinge.sequence);
  const Eigen::Matrix3d& R2 = rotation.R2;
  const Eigen::Matrix3d& R3 = rotation.R3;
  const Eigen::Matrix3d E2_rate = ElementaryRotationRated(a[1], R2, theta_dot(1)).rate;
  const Eigen::Matrix3d E3_rate = ElementaryRotationRated(a[2], R3, theta_dot(2)).rate;
  Eigen::Matrix3d pi_dot;
  pi_dot.col(0) = (E2_rate.row(a[0]) * R3 + R2.row(a[0]) * E3_rate).transpose();
  pi_dot.col(1) = E3_rate.row(a[1]).transpose();
  pi_dot.col(2).setZero();
  return pi_dot;
}

// R_PQ (B-6, or the quaternion's rotation) with its rate R_PQ Skew(w_PQ_Q), and the
// rotational-rate map M = pi^-1 of II-82 (B-14; I for quaternion hinges) with its rate
// -pi^-1 pi_dot pi^-1 (C-16), from the rotation terms of CalcHingeRotationTerms.
void HingeRotationAndRateMap(const Hinge& hinge, const HingeRotationTerms& rotation,
                             const HingeRates& rates, bool with_rates, Rated3* R_PQ, Rated3* M) {
  *R_PQ = Constant(rotation.R_PQ);
  if (hinge.quaternion) {
    if (with_rates) {
      R_PQ->rate.noalias() = R_PQ->value * Skew<double>(rates.rot);  // rot = w_PQ_Q
      R_PQ->constant = false;
    }
    *M = Constant(Eigen::Matrix3d::Identity());
    return;
  }
  *M = Constant(rotation.pi_inv);
  if (!with_rates) return;
  const Eigen::Vector3d& theta_dot = rates.rot;
  R_PQ->rate.noalias() = R_PQ->value * Skew<double>(rotation.pi * theta_dot);  // w_PQ_Q
  R_PQ->constant = false;
  M->rate.noalias() = -M->value * CalcPiDot(hinge, rotation, theta_dot) * M->value;
  M->constant = false;
}

// Writes m (or -m) as a 3x3 block of [b] (and of [b_dot] when b_dot != nullptr) at (row, col).
void SetBlock(const Rated3& m, int row, int col, Eigen::MatrixXd* b, Eigen::MatrixXd* b_dot,
              bool negate = false) {
  if (negate) {
    b->block<3, 3>(row, col) = -m.value;
    if (b_dot != nullptr) b_dot->block<3, 3>(row, col) = -m.rate;
  } else {
    b->block<3, 3>(row, col) = m.value;
    if (b_dot != nullptr) b_dot->block<3, 3>(row, col) = m.rate;
  }
}

void SetZeroBlock(int row, int col, Eigen::MatrixXd* b, Eigen::MatrixXd* b_dot) {
  b->block<3, 3>(row, col).setZero();
  if (b_dot != nullptr) b_dot->block<3, 3>(row, col).setZero();
}

// Writes the modal columns of three rows: m1 K1 (+ m2 K2), K constant 3 x N shape matrices.
void SetModalBlock(int row, const Rated3& m1, const Eigen::MatrixXd& K1, const Rated3* m2,
                   const Eigen::MatrixXd* K2, Eigen::MatrixXd* b, Eigen::MatrixXd* b_dot) {
  const int n = static_cast<int>(K1.cols());
  if (n == 0) return;
  auto b_rows = b->block(row, 6, 3, n);
  b_rows.noalias() = m1.value * K1;
  if (m2 != nullptr) b_rows.noalias() += m2->value * *K2;
  if (b_dot == nullptr) return;
  auto d_rows = b_dot->block(row, 6, 3, n);
  d_rows.noalias() = m1.rate * K1;
  if (m2 != nullptr) d_rows.noalias() += m2->rate * *K2;
}

// A * B without the product when either factor is exactly I (a point triad aligned with its
// body): the same values, bit for bit.
Eigen::Matrix3d ProductOrCopy(const Eigen::Matrix3d& a, bool a_identity, const Eigen::Matrix3d& b,
                              bool b_identity) {
  if (a_identity) return b;
  if (b_identity) return a;
  return a * b;
}

// The blocks of Coefficients (below) for two rigid bodies (or the inertial frame on the p side)
// without rates: constant point triads and positions, plain 3 x 3 products.
void RigidCoefficients(const Hinge& hinge, const HingeCoordinates& coords,
                       const HingeRotationTerms& rotation, HingeCoefficients* out) {
  out->b_p.resize(6, 6);
  out->b_q.resize(6, 6);
  const Eigen::Matrix3d& R_PQ = rotation.R_PQ;
  const Eigen::Matrix3d R_QB = hinge.q.R_BP0.transpose();
  const bool q_aligned = hinge.q.R_BP0 == Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d C = ProductOrCopy(R_PQ, false, R_QB, q_aligned);
  if (hinge.quaternion) {
    out->b_q.block<3, 3>(0, 0) = R_QB;
  } else {
    out->b_q.block<3, 3>(0, 0) = ProductOrCopy(rotation.pi_inv, false, R_QB, q_aligned);
  }
  out->b_q.block<3, 3>(0, 3).setZero();
  if (hinge.q.r_B.isZero(0.0)) {
    out->b_q.block<3, 3>(3, 0).setZero();
  } else {
    out->b_q.block<3, 3>(3, 0).noalias() = -(C * Skew<double>(hinge.q.r_B));
  }
  out->b_q.block<3, 3>(3, 3) = C;
  if (hinge.p.body < 0) {  // the inertial frame does not move
    out->b_p.setZero();
    return;
  }
  const Eigen::Matrix3d R_PB = hinge.p.R_BP0.transpose();
  const bool p_aligned = hinge.p.R_BP0 == Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d R_QP_R_PB = ProductOrCopy(R_PQ.transpose(), false, R_PB, p_aligned);
  if (hinge.quaternion) {
    out->b_p.block<3, 3>(0, 0) = -R_QP_R_PB;
  } else {
    out->b_p.block<3, 3>(0, 0).noalias() = -(rotation.pi_inv * R_QP_R_PB);
  }
  out->b_p.block<3, 3>(0, 3).setZero();
  Eigen::Matrix3d trans_rot = Eigen::Matrix3d::Zero();
  if (!hinge.p.r_B.isZero(0.0))
    trans_rot = ProductOrCopy(R_PB, p_aligned, Skew<double>(hinge.p.r_B), false);
  if (!coords.delta.isZero(0.0))
    trans_rot += ProductOrCopy(Skew<double>(coords.delta), false, R_PB, p_aligned);
  out->b_p.block<3, 3>(3, 0) = trans_rot;
  out->b_p.block<3, 3>(3, 3) = -R_PB;
}

// [b_p], [b_q] of II-81 to II-83 and, when b_dot_* are given, their rates (appendix C). The
// blocks (U = [w, v, xi_dot] of each body):
//   b_q = [ M R_QB          0      M R_QB J_q sigma_q ]     M = pi^-1 (I for quaternion hinges)
//         [ -C Skew(rho_q)  C      C h_q              ]     C = R_PQ R_QB
//   b_p = [ A               0      A J_p sigma_p      ]     A = -M R_QP R_PB
//         [ R_PB Skew(rho_p) + Skew(delta) R_PB  -R_PB  -R_PB h_p + Skew(delta) R_PB J_p sigma_p ]
void Coefficients(const Hinge& hinge, const HingeCoordinates& coords,
                  const HingeRotationTerms& rotation, const HingeRates& rates,
                  const Eigen::VectorXd& xi_p, const Eigen::VectorXd& xi_dot_p,
                  const Eigen::VectorXd& xi_q, const Eigen::VectorXd& xi_dot_q,
                  bool with_rates, HingeCoefficients* out) {
  const int np = static_cast<int>(xi_p.size());
  const int nq = static_cast<int>(xi_q.size());
  if (!with_rates && np == 0 && nq == 0) {
    RigidCoefficients(hinge, coords, rotation, out);
    return;
  }
  Eigen::MatrixXd* b_dot_p = with_rates ? &out->b_dot_p : nullptr;
  Eigen::MatrixXd* b_dot_q = with_rates ? &out->b_dot_q : nullptr;
  out->b_p.resize(6, 6 + np);
  out->b_q.resize(6, 6 + nq);
  if (with_rates) {
    out->b_dot_p.resize(6, 6 + np);
    out->b_dot_q.resize(6, 6 + nq);
  }
  Rated3 R_PQ, M;
  HingeRotationAndRateMap(hinge, rotation, rates, with_rates, &R_PQ, &M);

  const RatedPoint Q = PointPoseRated(hinge.q, xi_q, xi_dot_q, with_rates);
  const Rated3 R_QB = Transpose(Q.R_BP);
  const Rated3 MR = M * R_QB;
  const Rated3 C = R_PQ * R_QB;
  SetBlock(MR, 0, 0, &out->b_q, b_dot_q);
  SetZeroBlock(0, 3, &out->b_q, b_dot_q);
  SetBlock(C * SkewRated(Q.rho, Q.rho_dot, !with_rates || nq == 0), 3, 0, &out->b_q, b_dot_q,
           true);
  SetBlock(C, 3, 3, &out->b_q, b_dot_q);
  if (nq > 0) {
    SetModalBlock(0, MR * Q.J, hinge.q.sigma, nullptr, nullptr, &out->b_q, b_dot_q);
    SetModalBlock(3, C, hinge.q.h, nullptr, nullptr, &out->b_q, b_dot_q);
  }

  if (hinge.p.body < 0) {  // the inertial frame does not move
    out->b_p.setZero();
    if (with_rates) out->b_dot_p.setZero();
    return;
  }
  const RatedPoint P = PointPoseRated(hinge.p, xi_p, xi_dot_p, with_rates);
  const Rated3 R_PB = Transpose(P.R_BP);
  const Rated3 A = -(M * (Transpose(R_PQ) * R_PB));
  const Rated3 DR = SkewRated(coords.delta, rates.delta_dot, !with_rates) * R_PB;
  SetBlock(A, 0, 0, &out->b_p, b_dot_p);
  SetZeroBlock(0, 3, &out->b_p, b_dot_p);
  SetBlock(R_PB * SkewRated(P.rho, P.rho_dot, !with_rates || np == 0) + DR, 3, 0, &out->b_p,
           b_dot_p);
  SetBlock(R_PB, 3, 3, &out->b_p, b_dot_p, true);
  if (np > 0) {
    SetModalBlock(0, A * P.J, hinge.p.sigma, nullptr, nullptr, &out->b_p, b_dot_p);
    const Rated3 DRJ = DR * P.J;
    const Rated3 minus_R_PB = -R_PB;
    SetModalBlock(3, minus_R_PB, hinge.p.h, &DRJ, &hinge.p.sigma, &out->b_p, b_dot_p);
  }
}

}  // namespace

Eigen::Matrix3d CalcHingeRotation(const Hinge& hinge, const HingeCoordinates& coords) {
  if (hinge.quaternion) return coords.q_PQ.normalized().toRotationMatrix();
  // = CalcRotationMatrix<double>(hinge.sequence, coords.theta), without sincos of zero angles.
  const std::array<int, 3> a = SequenceAxes(hinge.sequence);
  return Product3(ElementaryRotationOrIdentity(a[0], coords.theta(0)),
                  ElementaryRotationOrIdentity(a[1], coords.theta(1)),
                  ElementaryRotationOrIdentity(a[2], coords.theta(2)));
}

void CalcPointPose(const HingePoint& point, const Eigen::VectorXd& xi, Eigen::Matrix3d* R_BP,
                   Eigen::Vector3d* rho_B, Eigen::MatrixXd* Jsigma) {
  const int n = static_cast<int>(xi.size());
  if (n == 0) {
    *R_BP = point.R_BP0;
    *rho_B = point.r_B;
    Jsigma->resize(3, 0);
    return;
  }
  // II-75, II-76: R_BP = exp(Skew(sigma xi)) R_BP0, rho = r + h xi; w_BP_B = J(phi) sigma xi_dot.
  const Eigen::Vector3d phi = point.sigma * xi;
  *R_BP = RotationFromVector<double>(phi) * point.R_BP0;
  rho_B->noalias() = point.h * xi;
  *rho_B += point.r_B;
  Jsigma->resize(3, n);
  Jsigma->noalias() = RotationVectorJacobian<double>(phi) * point.sigma;
}

void CalcHingeRotationTerms(const Hinge& hinge, const HingeCoordinates& coords,
                            HingeRotationTerms* out) {
  if (hinge.quaternion) {
    *out = HingeRotationTerms();
    out->R_PQ = CalcHingeRotation(hinge, coords);
    return;
  }
  // R_PQ = R1 R2 R3 exactly as CalcRotationMatrix forms it; [pi] has the columns
  // (R2 R3)^T e_a1, R3^T e_a2, e_a3 (B-12).
  const std::array<int, 3> a = SequenceAxes(hinge.sequence);
  const Eigen::Vector3d& theta = coords.theta;
  const Elementary rot1 = ElementaryRotationOrIdentity(a[0], theta(0));
  const Elementary rot2 = ElementaryRotationOrIdentity(a[1], theta(1));
  const Elementary rot3 = ElementaryRotationOrIdentity(a[2], theta(2));
  out->R_PQ = Product3(rot1, rot2, rot3);
  out->R2 = rot2.R;
  out->R3 = rot3.R;
  if (rot2.identity) {  // e_a1^T R3 exactly
    out->pi.col(0) = rot3.R.row(a[0]).transpose();
  } else {
    out->pi.col(0) = (rot2.R.row(a[0]) * rot3.R).transpose();
  }
  out->pi.col(1) = rot3.R.row(a[1]).transpose();
  out->pi.col(2) = Eigen::Vector3d::Unit(a[2]);
  out->pi_inv = out->pi.inverse();
}

Eigen::Matrix<double, 6, 1> CalcRigidHingeVelocityProduct(
    const Hinge& hinge, const HingeRotationTerms& rotation, const HingeRates& rates,
    const Eigen::VectorXd* U_p, const Eigen::VectorXd& U_q) {
  // Rigid points: R_BP = R_BP0, rho = r (II-75, II-76 at xi = 0), both constant.
  const Eigen::Matrix3d& R_PQ = rotation.R_PQ;
  const Eigen::Vector3d w_PQ_Q =
      hinge.quaternion ? rates.rot : Eigen::Vector3d(rotation.pi * rates.rot);
  // M_dot x = -M pi_dot M x; zero for quaternion hinges.
  const Eigen::Matrix3d pi_dot =
      hinge.quaternion ? Eigen::Matrix3d::Zero() : CalcPiDot(hinge, rotation, rates.rot);
  const auto apply_M = [&](const Eigen::Vector3d& x) -> Eigen::Vector3d {
    return hinge.quaternion ? x : Eigen::Vector3d(rotation.pi_inv * x);
  };
  const Eigen::Vector3d w_q = U_q.head<3>();
  const Eigen::Vector3d v_q = U_q.segment<3>(3);
  const Eigen::Matrix3d& R_BQ = hinge.q.R_BP0;
  Eigen::Vector3d rot_arg = R_BQ.transpose() * w_q;  // R_QB w_q - z
  Eigen::Vector3d rot = Eigen::Vector3d::Zero();
  Eigen::Vector3d trans =
      R_PQ * w_PQ_Q.cross(R_BQ.transpose() * (v_q - hinge.q.r_B.cross(w_q)));
  if (U_p != nullptr && hinge.p.body >= 0) {
    const Eigen::Vector3d R_PB_w_p = hinge.p.R_BP0.transpose() * U_p->head<3>();
    const Eigen::Vector3d z = R_PQ.transpose() * R_PB_w_p;
    rot_arg -= z;
    rot = apply_M(w_PQ_Q.cross(z));
    trans += rates.delta_dot.cross(R_PB_w_p);
  }
  if (!hinge.quaternion) rot -= apply_M(pi_dot * apply_M(rot_arg));
  Eigen::Matrix<double, 6, 1> out;
  out << rot, trans;
  return out;
}

void CalcHingeCoefficients(const Hinge& hinge, const HingeCoordinates& coords,
                           const HingeRates& rates, const Eigen::VectorXd& xi_p,
                           const Eigen::VectorXd& xi_dot_p, const Eigen::VectorXd& xi_q,
                           const Eigen::VectorXd& xi_dot_q, bool with_derivatives,
                           HingeCoefficients* out) {
  HingeRotationTerms rotation;
  CalcHingeRotationTerms(hinge, coords, &rotation);
  Coefficients(hinge, coords, rotation, rates, xi_p, xi_dot_p, xi_q, xi_dot_q, with_derivatives,
               out);
}

void CalcHingeCoefficients(const Hinge& hinge, const HingeCoordinates& coords,
                           const HingeRotationTerms& rotation, const HingeRates& rates,
                           const Eigen::VectorXd& xi_p, const Eigen::VectorXd& xi_dot_p,
                           const Eigen::VectorXd& xi_q, const Eigen::VectorXd& xi_dot_q,
                           bool with_derivatives, HingeCoefficients* out) {
  Coefficients(hinge, coords, rotation, rates, xi_p, xi_dot_p, xi_q, xi_dot_q, with_derivatives,
               out);
}

}  // namespace flexdyn::kinematics
