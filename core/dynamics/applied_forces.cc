#include "core/dynamics/applied_forces.h"

#include <algorithm>
#include <limits>

#include "core/dynamics/environment.h"
#include "core/dynamics/surface_forces.h"
#include "core/dynamics/thermal_deformation.h"
#include "core/kinematics/hinge_kinematics.h"

namespace flexdyn::dynamics {

double CalcNextLoadJumpTime(const Model& model, double t) {
  double next = std::numeric_limits<double>::infinity();
  for (const AppliedLoad& load : model.loads()) {
    for (const LoadFunction& f : load.force) next = std::min(next, f.NextJumpTime(t));
    for (const LoadFunction& f : load.torque) next = std::min(next, f.NextJumpTime(t));
  }
  for (const MomentumWheel& wheel : model.wheels())
    next = std::min(next, wheel.torque.NextJumpTime(t));
  return next;
}

void CalcLoadInSensorFrame(const AppliedLoad& load, double t, const Eigen::Matrix3d& R_NS,
                           Eigen::Vector3d* f_S, Eigen::Vector3d* T_S) {
  for (int c = 0; c < 3; ++c) {
    (*f_S)(c) = load.force[c].Value(t);
    (*T_S)(c) = load.torque[c].Value(t);
  }
  if (load.inertial_frame) {
    *f_S = R_NS.transpose() * *f_S;
    *T_S = R_NS.transpose() * *T_S;
  }
}

void AddAppliedForces(const Model& model, double t, Workspace* ws) {
  Eigen::Matrix3d R_BS;
  Eigen::Vector3d rho_B;
  Eigen::MatrixXd Jsigma;  // (3 x N); stays empty (no allocation) on rigid bodies
  for (const AppliedLoad& load : model.loads()) {
    const Sensor& sensor = model.sensor(load.sensor);
    BodyWork& bw = ws->bodies[sensor.point.body];
    kinematics::CalcPointPose(sensor.point, bw.xi, &R_BS, &rho_B, &Jsigma);
    Eigen::Vector3d f_S, T_S;
    CalcLoadInSensorFrame(load, t, bw.R_NB * R_BS, &f_S, &T_S);
    if (ws->control_commands.size() > 0) {  // commanded components, same frame as the load's
      const Eigen::Matrix<double, 6, 1> c = ws->control_commands.segment<6>(load.command_index);
      const Eigen::Matrix3d R_SN = (bw.R_NB * R_BS).transpose();
      f_S += load.inertial_frame ? Eigen::Vector3d(R_SN * c.head<3>()) : Eigen::Vector3d(c.head<3>());
      T_S += load.inertial_frame ? Eigen::Vector3d(R_SN * c.tail<3>()) : Eigen::Vector3d(c.tail<3>());
    }
    if (f_S.isZero(0.0) && T_S.isZero(0.0)) continue;
    AddPointForceAndTorque(sensor.point, rho_B, Jsigma, R_BS * f_S, R_BS * T_S, &bw);
  }
  AddEnvironmentForces(model, t, ws);
  AddSurfaceForces(model, t, ws);
  AddThermalForces(model, t, ws);
}

void AddPointForceAndTorque(const HingePoint& point, const Eigen::Vector3d& rho_B,
                            const Eigen::MatrixXd& Jsigma, const Eigen::Vector3d& f_B,
                            const Eigen::Vector3d& T_B, BodyWork* bw) {
  // [b_s] of eq. II-78 written out (kinematics::CalcSensorCoefficients forms the same matrix).
  bw->G.head<3>() += T_B + rho_B.cross(f_B);
  bw->G.segment<3>(3) += f_B;
  const int n = static_cast<int>(bw->xi.size());
  if (n > 0) bw->G.tail(n).noalias() += Jsigma.transpose() * T_B + point.h.transpose() * f_B;
}

}  // namespace flexdyn::dynamics
