#pragma once
// Environment forces (CR-144020 section II.E.2 and beyond): uniform gravity and central-body
// gravity with the gravity-gradient force, torque and modal forces (eqs. II-113 to II-127).
//
// Prescribed reference orbit (docs/theory.md "Environment"): the frame N is non-rotating and its
// origin No moves on the Keplerian reference orbit r_o(t) (reference_orbit.h). A body whose
// reference point is at p_NB_N is at R = r_o(t) + p_NB_N from the centre of the central body.
// N is in free fall, so the field per unit mass acting in N is the gravity at the particle minus the gravity
// at No (the inertial force of No's orbital acceleration):
//   f(x) = -grad Phi(x),  Phi(x) = U(r_o + x) - U(r_o) - grad U(r_o) . x,  U(r) = -mu / |r|.
// Each body's share is expanded to second order in rho / |R| about its reference point (II-114):
//   f(p + rho) = -grad Phi(p) - H rho,   H = mu / |R|^3 (I - 3 e_R e_R^T),  e_R = R / |R|,
// with the first moment s and the inertia J of the body at its current deformation.

#include <Eigen/Core>

#include "core/dynamics/reference_orbit.h"
#include "core/dynamics/workspace.h"
#include "core/model/model.h"

namespace flexdyn::dynamics {

/// Uniform gravity g (m/s^2, in N) on one body: generalized force on U = [w, v, xi_dot]
///   {G_g} = [m](xi).col(v) g_B = [s x g_B ; m g_B ; a^T g_B],   g_B = R_NB^T g_N,
/// added to bw->G. Needs bw->m, bw->R_NB.
void AddUniformGravityForce(const Eigen::Vector3d& g_N, BodyWork* bw);

/// Central-body gravity on one body (the field of the header comment): generalized forces
///   torque about Bo  T = grad Phi x s + 3 mu/|R|^3 e_R x (J e_R)                     (II-117)
///   force            F = -m grad Phi - mu/|R|^3 (s - 3 e_R (e_R . s))                 (II-118)
///   modal            G_k = -grad Phi . a_k + mu/(2|R|^3) (tr J_,k - 3 e_R^T J_,k e_R) (II-119)
/// all along B (J_,k = d J / d xi_k, a_k = integral phi_k dm), added to bw->G. For a body at the
/// origin of N (p_NB = 0) grad Phi = 0 and these are the report's gravity-gradient terms; the
/// report's uniform terms -g_c m e_R and g_c e_R x s are balanced by No's orbital acceleration.
/// Needs bw->m, bw->R_NB, bw->p_NB_N, bw->xi.
void AddCentralBodyForce(const Body& body, const Environment& env, const OrbitState& orbit,
                         BodyWork* bw);

/// All environment forces of the model at time t (adds to every body's G). Needs the mass
/// matrices of *ws (step 4 of CalcStateDerivative).
void AddEnvironmentForces(const Model& model, double t, Workspace* ws);

/// Potential energy of the environment forces, J: uniform gravity -g . (m p_cm), central body
///   V = m Phi(p) + grad Phi(p) . s_N + mu/(2|R|^3) (3 e_R^T J e_R - tr J)
/// per body (its generalized forces above are -dV/dq at fixed time; V depends on time through
/// the orbit, so energy is not conserved on an orbit). Needs mass matrices and poses of ws.
double CalcEnvironmentPotential(const Model& model, double t, const Workspace& ws);

}  // namespace flexdyn::dynamics
