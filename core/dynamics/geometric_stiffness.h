#pragma once
// Geometric (load) stiffness of FE beam elements under the body-frame inertial loading of a
// moving flexible body (beyond CR-144020; the approach of Banerjee & Dickens, "Dynamics of an
// arbitrary flexible body in large rotation and translation", J. Guidance 13(2), 1990).
//
// For each load case c of kGeometricLoadCases (model_spec.h) a body force per unit mass acts:
//   W cases (c = 0..5):  f(rho) = -E_c rho with E_xx, E_yy, E_zz, E_xy + E_yx, E_xz + E_zx,
//                        E_yz + E_zy (E_ab = unit matrix with a single 1 at (a, b));
//   a cases (c = 6..8):  f = -e_x, -e_y, -e_z;
//   w_dot cases (c = 9..11): f(rho) = -e_x x rho, -e_y x rho, -e_z x rho (E = skew(e_i),
//                        antisymmetric: the angular acceleration's tangential field).
// The axial force in each beam element follows by statics on the beam tree rooted at
// fe.root_node (outboard nodal inertia loads projected on the element axis); the element
// geometric stiffness is the consistent Euler-Bernoulli P/(30 L) matrix in both bending planes.
// Axial and torsional geometric terms are neglected (small for slender beams). The root node's
// own load goes to the support. Spin softening is NOT part of this: it comes from the inertial
// integrals of the mass matrix (CR-144020 eq. II-97).

#include <Eigen/Core>
#include <vector>

#include "core/model/model_spec.h"

namespace flexdyn::dynamics {

/// Axial force in each element of fe.beam_elements (N, tension positive), same order, for the
/// body force per unit mass f(rho) = -E_B * rho - a_B (E_B in 1/s^2, a_B in m/s^2, frame B).
/// Nodal loads are F_i = sum_l M_tt(i, l) f(r_l) with M_tt the 3x3 translational blocks of
/// fe.mass_matrix (lumped or consistent). Throws std::invalid_argument if the elements do not
/// form a tree connected to fe.root_node or an element has zero length.
Eigen::VectorXd CalcBeamAxialForces(const FiniteElementSpec& fe, const Eigen::Matrix3d& E_B,
                                    const Eigen::Vector3d& a_B);

/// Consistent geometric stiffness (12 x 12) of a beam element with axis along local x, length
/// `length` (m), axial force `axial_force` (N, tension positive); DOFs (u,v,w,rx,ry,rz) x 2.
Eigen::MatrixXd CalcBeamElementGeometricStiffness(double axial_force, double length);

/// Assembled geometric stiffness (6 n_nodes x 6 n_nodes, body frame, node-by-node DOFs) for
/// the given element axial forces (N, one per fe.beam_elements entry).
Eigen::MatrixXd AssembleGeometricStiffness(const FiniteElementSpec& fe,
                                           const Eigen::VectorXd& axial_forces);

/// The 12 modal geometric stiffness matrices (N x N each, symmetric, per unit load coefficient)
/// in kGeometricLoadCases order: K_c = Phi^T K_geo,c Phi. The generalized elastic force is
/// -sum_c load_c K_c xi (see GeometricStiffnessSpec). Throws if fe has no beam elements.
std::vector<Eigen::MatrixXd> CalcGeometricStiffnessFromBeams(const FiniteElementSpec& fe);

}  // namespace flexdyn::dynamics
