#pragma once
// Hinge and point kinematics (CR-144020 section II.C, eqs. II-75 to II-84; appendix C).
//
// A hinge joins point p on body m to point q on body n. Each point carries a triad whose
// orientation in its body is R_BP = exp(Skew(sigma xi)) * R_BP0 (natural misalignment R_BP0, then
// the elastic rotation sigma xi, II-75/II-76) and whose position is rho = r + h xi.
//
// The six relative rates of a hinge are beta_dot = [rot; delta_dot] where rot is the Euler-angle
// rate theta_dot (Euler hinges) or w_PQ_Q (quaternion hinges), and delta_dot is the rate of the
// P-frame components of p_PQ. They are linear in the body velocities (II-81):
//   beta_dot = b_p * U_m + b_q * U_n,     U = [w_B, v_B, xi_dot] of each body.
// The time derivatives [b_p_dot], [b_q_dot] (appendix C) are formed by the product rule block by
// block along the current motion (checked against finite differences of b in the unit tests).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/kinematics/rotation.h"
#include "core/model/model.h"

namespace flexdyn::kinematics {

/// Position-level description of one hinge's relative coordinates.
struct HingeCoordinates {
  Eigen::Vector3d theta = Eigen::Vector3d::Zero();  ///< Euler angles (Euler hinges), rad
  Eigen::Quaterniond q_PQ = Eigen::Quaterniond::Identity();  ///< attitude (quaternion hinges)
  Eigen::Vector3d delta = Eigen::Vector3d::Zero();  ///< p_PQ in P, m
};

/// Their rates, in the same layout.
struct HingeRates {
  Eigen::Vector3d rot = Eigen::Vector3d::Zero();  ///< theta_dot, or w_PQ_Q (quaternion hinges)
  Eigen::Vector3d delta_dot = Eigen::Vector3d::Zero();
};

/// R_PQ of the hinge coordinates.
Eigen::Matrix3d CalcHingeRotation(const Hinge& hinge, const HingeCoordinates& coords);

/// The position-level rotation terms of a hinge: R_PQ, [pi] (B-12) with its inverse (II-82,
/// B-14), and the elementary rotations R2, R3 that [pi_dot] (C-16) needs. Formed once per
/// evaluation and shared by the velocity update and the coefficients, so that each free angle's
/// sin/cos is evaluated once. Quaternion hinges: [pi] = I.
struct HingeRotationTerms {
  Eigen::Matrix3d R_PQ = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d pi = Eigen::Matrix3d::Identity(), pi_inv = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d R2 = Eigen::Matrix3d::Identity(), R3 = Eigen::Matrix3d::Identity();
};
void CalcHingeRotationTerms(const Hinge& hinge, const HingeCoordinates& coords,
                            HingeRotationTerms* out);

/// Pose of a point triad on its body at deformation xi: R_BP and rho_B (position in B), and the
/// elastic rate matrix Jsigma (3 x N): w_BP_B = Jsigma * xi_dot.
void CalcPointPose(const HingePoint& point, const Eigen::VectorXd& xi, Eigen::Matrix3d* R_BP,
                   Eigen::Vector3d* rho_B, Eigen::MatrixXd* Jsigma);

/// [b_p] (6 x (6+N_m)) and [b_q] (6 x (6+N_n)) of II-81 to II-83 and, when requested, their
/// time derivatives [b_dot_p], [b_dot_q] (appendix C) along the motion given by `rates` and the
/// modal rates. xi_*: modal coordinates of the bodies (size 0 for rigid bodies and the inertial
/// frame, whose b_p has 6 columns of zeros).
struct HingeCoefficients {
  Eigen::MatrixXd b_p, b_q;          ///< 6 x (6+N)
  Eigen::MatrixXd b_dot_p, b_dot_q;  ///< 6 x (6+N), filled when requested
};
void CalcHingeCoefficients(const Hinge& hinge, const HingeCoordinates& coords,
                           const HingeRates& rates, const Eigen::VectorXd& xi_p,
                           const Eigen::VectorXd& xi_dot_p, const Eigen::VectorXd& xi_q,
                           const Eigen::VectorXd& xi_dot_q, bool with_derivatives,
                           HingeCoefficients* out);

/// [b_dot_p] U_p + [b_dot_q] U_q (the velocity product of II-6) of a hinge between two rigid
/// bodies (or a rigid body and the inertial frame, U_p then ignored), formed as matrix-vector
/// products without the [b_dot] matrices (appendix C):
///   rot   = M_dot (R_QBq w_q - z) + M (w_PQ_Q x z),         z = R_QP R_PBp w_p
///   trans = R_PQ (w_PQ_Q x (R_QBq (v_q - rho_q x w_q))) + delta_dot x (R_PBp w_p)
/// with M = [pi]^-1 and M_dot = -M [pi_dot] M (I and 0 for quaternion hinges).
Eigen::Matrix<double, 6, 1> CalcRigidHingeVelocityProduct(
    const Hinge& hinge, const HingeRotationTerms& rotation, const HingeRates& rates,
    const Eigen::VectorXd* U_p, const Eigen::VectorXd& U_q);

/// The same, with the rotation terms of `coords` already formed (CalcHingeRotationTerms).
void CalcHingeCoefficients(const Hinge& hinge, const HingeCoordinates& coords,
                           const HingeRotationTerms& rotation, const HingeRates& rates,
                           const Eigen::VectorXd& xi_p, const Eigen::VectorXd& xi_dot_p,
                           const Eigen::VectorXd& xi_q, const Eigen::VectorXd& xi_dot_q,
                           bool with_derivatives, HingeCoefficients* out);

}  // namespace flexdyn::kinematics
