#include "core/dynamics/surface_forces.h"

#include <cmath>

#include "core/dynamics/applied_forces.h"
#include "core/dynamics/eclipse.h"
#include "core/dynamics/environment.h"
#include "core/kinematics/hinge_kinematics.h"
#include "core/kinematics/sensor_kinematics.h"

namespace flexdyn::dynamics {

double CalcAtmosphereDensity(const Model& model, double t, const Eigen::Vector3d& p_N) {
  const Environment& env = model.environment();
  if (!env.atmosphere) return 0.0;
  if (!env.central_body || env.scale_height == 0.0) return env.density0;
  const double altitude = (CalcReferenceOrbit(env, t).r_N + p_N).norm() - env.body_radius;
  return env.density0 * std::exp(-(altitude - env.reference_altitude) / env.scale_height);
}

void AddSurfaceForces(const Model& model, double t, Workspace* ws) {
  const Environment& env = model.environment();
  if (model.surfaces().empty() || (!env.solar_pressure && !env.atmosphere)) return;
  const Eigen::Vector3d v_orbit_N =
      env.central_body ? CalcReferenceOrbit(env, t).v_N : Eigen::Vector3d::Zero();
  kinematics::SensorState state;
  Eigen::Matrix3d R_BS;
  Eigen::Vector3d rho_B;
  Eigen::MatrixXd Jsigma;
  for (const Surface& s : model.surfaces()) {
    const HingePoint& point = model.sensor(s.sensor).point;
    BodyWork& bw = ws->bodies[point.body];
    kinematics::CalcSensorState(point, bw.R_NB, bw.p_NB_N, bw.xi, bw.U, &state);
    const Eigen::Vector3d n_N = state.R_NS * s.normal_S;
    Eigen::Vector3d F_N = Eigen::Vector3d::Zero();
    if (env.solar_pressure) {
      const double cos_theta = n_N.dot(env.sun_N);
      const double sunlit =
          cos_theta > 0.0 ? CalcSunlitFractionAt(env, t, state.p_NS_N) : 0.0;
      if (sunlit > 0.0)
        F_N -= sunlit * env.solar_pressure_N_m2 * s.area * cos_theta *
               ((1.0 - s.specular) * env.sun_N +
                2.0 * (s.specular * cos_theta + s.diffuse / 3.0) * n_N);
    }
    if (env.atmosphere) {
      const Eigen::Vector3d v_N = state.v_NS_N + v_orbit_N;
      const double speed = v_N.norm();
      const double cos_alpha = speed > 0.0 ? n_N.dot(v_N) / speed : 0.0;
      if (cos_alpha > 0.0)
        F_N -= 0.5 * CalcAtmosphereDensity(model, t, state.p_NS_N) * s.drag_coefficient * s.area *
               speed * cos_alpha * v_N;
    }
    if (F_N.isZero(0.0)) continue;
    kinematics::CalcPointPose(point, bw.xi, &R_BS, &rho_B, &Jsigma);
    AddPointForceAndTorque(point, rho_B, Jsigma, bw.R_NB.transpose() * F_N, Eigen::Vector3d::Zero(),
                           &bw);
  }
}

}  // namespace flexdyn::dynamics
