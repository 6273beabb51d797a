#pragma once
// Momentum wheels embedded in bodies (CR-144020 section II.E.1, eqs. II-98 to II-112).
//
// A wheel w sits at sensor point s of body n and spins about the unit axis a = {P_w} of the
// sensor triad at the relative rate theta_dot (II-101). Its angular momentum is
// h = J_w (w_s + a theta_dot) with J_w = J_T (I - a a^T) + J_s a a^T (II-102), w_s = b^ U the
// sensor triad's angular velocity, b^ the rotation rows of [b_s] (II-106). The body's mass data
// hold the locked wheel (the report's practice, p. II-98), so the wheel adds only its relative
// spin. The spin-axis component of dh/dt = T (II-103) is
//     J_s (a^T w_s_dot + theta_ddot) = T_s                                 (II-108)
// (w_s x J_w w_s has no component along a for an axisymmetric rotor), with T_s the net shaft
// torque (motor minus friction). II-109 extends U with theta_dot; we eliminate it instead:
// substituting theta_ddot into the body's share -(a J_s theta_ddot + w_s x a J_s theta_dot) gives
//     [m_eom] = [m] - J_s c c^T,          c = b^^T a = [a_B; 0; Jsigma^T a_B]
//     {G}    -= b^^T ( a T_s - J_s a a^T (b^_dot U) + J_s theta_dot w_s x a )
// with b^_dot U = w_B x (Jsigma xi_dot) + J_dot sigma xi_dot along B (II-107 plus the
// second-order rate of the rotation Jacobian, kept for exact energy), and afterwards
//     theta_ddot = T_s / J_s - c^T U_dot - a^T (b^_dot U).
// The same equations as II-109 (the Schur complement of its wheel rows), with one fewer
// unknown per wheel in the constraint solve. A constant-speed wheel keeps theta_dot fixed (its
// torque equation is deleted, p. II-99): no [m] change and {G} -= b^^T (J_s theta_dot w_s x a).
//
// Beyond the report: torque and speed limits, viscous and (tanh-smoothed) Coulomb friction, and
// static/dynamic imbalance as rotating force U_s theta_dot^2 and torque U_d theta_dot^2 at the
// point (the usual "simple jitter" forcing model, valid for small imbalance).

#include <Eigen/Core>

#include "core/dynamics/workspace.h"
#include "core/model/model.h"

namespace flexdyn::dynamics {

/// Reads the wheel states from y, forms each wheel's pose terms and its shaft torque at time t.
/// Needs the body positions and velocities of *ws (after CalcAllSpeeds).
void UpdateWheels(const Model& model, double t, const Eigen::VectorXd& y, Workspace* ws);

/// [m_eom] = [m] - sum J_s c c^T over the variable-speed wheels on body b, at deformation xi.
void CalcWheelMassMatrix(const Model& model, int b, const Eigen::VectorXd& xi,
                         const Eigen::MatrixXd& m, Eigen::MatrixXd* m_eom);

/// Adds the wheels' share to {G} of their bodies (file comment), imbalance forcing included.
void AddWheelForces(const Model& model, Workspace* ws);

/// Spin angle and rate derivatives into *ydot once the body accelerations U_dot are known.
void CalcWheelRates(const Model& model, const Workspace& ws, Eigen::VectorXd* ydot);

/// The wheels' relative-spin share of the system angular momentum (about No, along N, N m s)
/// and kinetic energy (J): H += R_NB a_B J_s theta_dot, T += J_s theta_dot a.w_s + J_s theta_dot^2/2.
void AddWheelMomentumAndEnergy(const Model& model, const Workspace& ws, Eigen::Vector3d* H_N,
                               double* kinetic);

/// Result columns of the wheels: wheel.<name>.torque (motor torque after the limits, N m),
/// wheel.<name>.momentum (absolute spin momentum J_s (a.w_s + theta_dot), N m s).
std::vector<std::string> WheelOutputColumns(const Model& model);
void CalcWheelOutputs(const Model& model, const Workspace& ws, Eigen::VectorXd* out);

}  // namespace flexdyn::dynamics
