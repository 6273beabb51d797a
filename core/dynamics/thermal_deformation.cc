#include "core/dynamics/thermal_deformation.h"

#include <algorithm>

#include "core/dynamics/eclipse.h"
#include "core/kinematics/hinge_kinematics.h"

namespace flexdyn::dynamics {

Eigen::VectorXd CalcThermalDeformation(const Model& model, double t, int i, const Workspace& ws) {
  const ThermalDeformation& th = model.thermal()[i];
  if (th.commanded) {  // user code: a controller's commands thermal.<body>.xi1..N
    if (ws.control_commands.size() == 0) return Eigen::VectorXd::Zero(th.xi_sun.size());
    return ws.control_commands.segment(th.command_index, th.xi_sun.size());
  }
  const HingePoint& point = model.sensor(th.sensor).point;
  const BodyWork& bw = ws.bodies[point.body];
  Eigen::Matrix3d R_BS;
  Eigen::Vector3d rho_B;
  Eigen::MatrixXd Jsigma;
  kinematics::CalcPointPose(point, bw.xi, &R_BS, &rho_B, &Jsigma);
  const double cos_sun = (bw.R_NB * R_BS * th.normal_S).dot(model.environment().sun_N);
  if (!(cos_sun > 0.0)) return Eigen::VectorXd::Zero(th.xi_sun.size());
  return th.xi_sun * (cos_sun * CalcSunlitFractionAt(model.environment(), t, bw.p_NB_N));
}

void AddThermalForces(const Model& model, double t, Workspace* ws) {
  for (int i = 0; i < static_cast<int>(model.thermal().size()); ++i) {
    const ThermalDeformation& th = model.thermal()[i];
    const Body& body = model.body(th.body);
    ws->bodies[th.body].G.tail(body.num_modes).noalias() +=
        body.stiffness * CalcThermalDeformation(model, t, i, *ws);
  }
}

}  // namespace flexdyn::dynamics
