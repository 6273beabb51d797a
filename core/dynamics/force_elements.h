#pragma once
// Force elements between points of two bodies (model-file `force_elements:`, docs/model-format.md;
// docs/theory.md "Force elements") and the rotational spring of quaternion hinges. Beyond
// CR-144020, whose only springs act on single hinge coordinates (eq. D-11).
//
// Point-to-point spring (a spring, damper or tether): points A (`from`) and B (`to`), d = p_B - p_A
// in N, length l = |d|, unit u = d / l, rate l_dot = u . (v_B - v_A). Tension
//   T = T_el(l) + c l_dot,   T_el = preload + k (l - l0)   or the table T_el(l),
// tension_only: T = max(T, 0). Forces -T u on B at B and +T u on A at A, mapped to generalized
// forces through each point's partials [b_s]^T (applied_forces.h AddPointForceAndTorque), so the
// modes of flexible bodies are loaded too. Potential energy V = integral from l0 to l of T_el
// (of max(T_el, 0) for tension_only).
//
// Bushing between triads A and B: relative rotation R_AB = R_NA^T R_NB with rotation vector phi
// (R_AB = exp(Skew(phi))), translation d_A = R_NA^T (p_B - p_A); e = [phi; d_A] (rad, m). With the
// relative rates v = [w_AB_A; d_A_dot] (w_AB_A = R_NA^T (w_NB - w_NA), d_A_dot the rate of d_A's
// components along A) and g = K e, the wrench on B is
//   m_A = J(phi)^-T g_rot + (C v)_rot,  f_A = g_trans + (C v)_trans,
//   torque -R_NA m_A, force -R_NA f_A at B;  torque R_NA (m_A + d_A x f_A), force R_NA f_A at A,
// with J the left Jacobian of SO(3) (phi_dot = J^-1 w_AB_A), so that the stiffness part is the
// exact gradient of V = 1/2 e^T K e (energy is conserved without damping; K ~ the small-angle
// stiffness of the 6 x 6 matrix) and the damping power is -v^T C v.
//
// Quaternion hinge spring: a hinge with three free rotations whose theta1..3 carry springs gets
// K = diag(k1, k2, k3), C = diag(c1, c2, c3) on the rotation vector phi of R_PQ:
//   tau_Q = -J(phi)^-1 K phi - C w_PQ_Q   (conjugate to the speeds w_PQ_Q),
// V = 1/2 phi^T K phi. For isotropic K, J^-1 K phi = k phi exactly.

#include "core/dynamics/workspace.h"
#include "core/model/model.h"

namespace flexdyn::dynamics {

/// One force element at the positions and velocities of a Workspace, as AddForceElementForces
/// applies its loads: the triads A (`from`) and B (`to`) of its points in N (deformed), and the
/// length l = |p_B - p_A|, its rate and, for a spring, the tension T (after tension_only).
struct ForceElementState {
  Eigen::Matrix3d R_NA = Eigen::Matrix3d::Identity(), R_NB = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_NA_N = Eigen::Vector3d::Zero(), p_NB_N = Eigen::Vector3d::Zero();  ///< m
  double length = 0.0;       ///< m
  double length_rate = 0.0;  ///< m/s (0 for coincident points)
  double tension = 0.0;      ///< N, positive in tension; 0 for bushings and coincident points
};

/// State of `element` at the positions and velocities of ws (after the position and velocity
/// passes of CalcStateDerivative).
ForceElementState CalcForceElementState(const ForceElement& element, const Workspace& ws);

/// Elastic tension T_el (N) of a point-to-point spring at length l (m).
double CalcSpringElasticTension(const ForceElement& element, double l);

/// Potential energy (J) of a point-to-point spring at length l (m), zero at the free length.
double CalcSpringPotential(const ForceElement& element, double l);

/// Adds the generalized forces of every force element and quaternion-hinge spring to {G} of
/// their bodies. Needs the positions and velocities of *ws (after CalcHingeTerms: uses [b_p],
/// [b_q] of the hinges).
void AddForceElementForces(const Model& model, Workspace* ws);

/// Potential energy (J) of every force element and quaternion-hinge spring at the positions of
/// ws (the energy monitor's part for them).
double CalcForceElementPotential(const Model& model, const Workspace& ws);

}  // namespace flexdyn::dynamics
