#include "core/dynamics/thermal_deformation.h"

#include <algorithm>

#include "core/kinematics/hinge_kinematics.h"

namespace flexdyn::dynamics {

Eigen::VectorXd CalcThermalDeformation(const Model& model, int i, const Workspace& ws) {
  const ThermalDeformation& th = model.thermal()[i];
  const HingePoint& point = model.sensor(th.sensor).point;
  const BodyWork& bw = ws.bodies[point.body];
  Eigen::Matrix3d R_BS;
  Eigen::Vector3d rho_B;
  Eigen::MatrixXd Jsigma;
  kinematics::CalcPointPose(point, bw.xi, &R_BS, &rho_B, &Jsigma);
  const double cos_sun = (bw.R_NB * R_BS * th.normal_S).dot(model.environment().sun_N);
  return th.xi_sun * std::max(0.0, cos_sun);
}

void AddThermalForces(const Model& model, Workspace* ws) {
  for (int i = 0; i < static_cast<int>(model.thermal().size()); ++i) {
    const ThermalDeformation& th = model.thermal()[i];
    const Body& body = model.body(th.body);
    ws->bodies[th.body].G.tail(body.num_modes).noalias() +=
        body.stiffness * CalcThermalDeformation(model, i, *ws);
  }
}

}  // namespace flexdyn::dynamics
