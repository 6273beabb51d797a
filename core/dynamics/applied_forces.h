#pragma once
// External generalized forces {G_ex} (CR-144020 eqs. II-73, II-74 and section II.E.2): forces and
// torques applied at sensor points (model-file `loads:`) and the environment (uniform gravity,
// central-body gravity gradient, core/dynamics/environment.h).

#include "core/dynamics/workspace.h"
#include "core/model/model.h"

namespace flexdyn::dynamics {

/// Adds {G_ex} at time t (s) to the force vector G of every body in *ws:
///   {G_ex} += [b_s]^T [T_S ; f_S]      per load, II-74 (T, f along the sensor triad S),
/// with [b_s] of core/kinematics/sensor_kinematics.h, so flexible bodies receive the modal
/// generalized forces sigma_s^T T + h_s^T f; then the environment forces. Needs the positions,
/// velocities and mass matrices of *ws (after step 4 of CalcStateDerivative).
void AddAppliedForces(const Model& model, double t, Workspace* ws);

/// Adds [b_s]^T [T; f] (CR-144020 eq. II-74) for a force f_B (N, acting at the point) and a torque
/// T_B (N m), both along B, at a point of body bw at rho_B with elastic rotation Jacobian Jsigma
/// and modal translation point.h: w rows T + rho x f, v rows f, modal rows Jsigma^T T + h^T f.
void AddPointForceAndTorque(const HingePoint& point, const Eigen::Vector3d& rho_B,
                            const Eigen::MatrixXd& Jsigma, const Eigen::Vector3d& f_B,
                            const Eigen::Vector3d& T_B, BodyWork* bw);

/// The first time after t (s) at which a load component or a wheel's motor torque command
/// jumps (LoadFunction::NextJumpTime), or +infinity.
double CalcNextLoadJumpTime(const Model& model, double t);

/// Force f_S (N) and torque T_S (N m) of one load at time t, along the sensor triad S whose
/// attitude is R_NS (inertial-frame loads are turned into S).
void CalcLoadInSensorFrame(const AppliedLoad& load, double t, const Eigen::Matrix3d& R_NS,
                           Eigen::Vector3d* f_S, Eigen::Vector3d* T_S);

}  // namespace flexdyn::dynamics
