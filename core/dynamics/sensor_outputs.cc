#include "core/dynamics/sensor_outputs.h"

#include <Eigen/Geometry>
#include <cmath>

#include "core/dynamics/eclipse.h"
#include "core/dynamics/environment.h"
#include "core/kinematics/rotation.h"
#include "core/kinematics/sensor_kinematics.h"

namespace flexdyn::dynamics {

std::vector<std::string> SensorOutputColumns(const Model& model) {
  static const char* kColumns[] = {"pos_x", "pos_y", "pos_z", "vel_x", "vel_y", "vel_z",
                                   "q_w",   "q_x",   "q_y",   "q_z",   "w_x",   "w_y",   "w_z"};
  static const char* kRelative[] = {"los_x",      "los_y",      "los_z",      "range",
                                    "rel_theta1", "rel_theta2", "rel_theta3", "pointing_error"};
  const bool orbit = model.environment().central_body;
  std::vector<std::string> cols;
  for (const Sensor& s : model.sensors()) {
    for (const char* c : kColumns) cols.push_back("sensor." + s.name + "." + c);
    if (s.euler_output)
      for (const char* c : {"theta1", "theta2", "theta3"}) cols.push_back("sensor." + s.name + "." + c);
    if (orbit)
      for (const char* c : {"lvlh_theta1", "lvlh_theta2", "lvlh_theta3", "lvlh_w_x", "lvlh_w_y",
                            "lvlh_w_z"})
        cols.push_back("sensor." + s.name + "." + c);
    if (s.relative_to >= 0)
      for (const char* c : kRelative) cols.push_back("sensor." + s.name + "." + c);
  }
  if (orbit)
    for (const char* c : {"orbit.r_x", "orbit.r_y", "orbit.r_z"}) cols.push_back(c);
  if (orbit && model.environment().shadow != Environment::Shadow::kNone)
    cols.push_back("orbit.sunlit");
  return cols;
}

void CalcSensorOutputs(const Model& model, double t, const Workspace& ws, Eigen::VectorXd* out,
                       const std::vector<bool>* wanted) {
  const bool has_orbit = model.environment().central_body;
  const bool has_shadow = has_orbit && model.environment().shadow != Environment::Shadow::kNone;
  OrbitState orbit;
  if (has_orbit) orbit = CalcReferenceOrbit(model.environment(), t);
  std::vector<kinematics::SensorState> states(model.num_sensors());
  int size = (has_orbit ? 3 : 0) + (has_shadow ? 1 : 0);
  // Sensors whose state is needed: the wanted ones and the references of wanted relative ones.
  std::vector<bool> needed(model.num_sensors(), wanted == nullptr);
  for (int i = 0; i < model.num_sensors() && wanted != nullptr; ++i) {
    if (!(*wanted)[i]) continue;
    needed[i] = true;
    if (model.sensor(i).relative_to >= 0) needed[model.sensor(i).relative_to] = true;
  }
  std::vector<int> width(model.num_sensors());
  for (int i = 0; i < model.num_sensors(); ++i) {
    const Sensor& s = model.sensor(i);
    if (needed[i]) {
      const BodyWork& bw = ws.bodies[s.point.body];
      kinematics::CalcSensorState(s.point, bw.R_NB, bw.p_NB_N, bw.xi, bw.U, &states[i]);
    }
    width[i] = 13 + (s.euler_output ? 3 : 0) + (has_orbit ? 6 : 0) + (s.relative_to >= 0 ? 8 : 0);
    size += width[i];
  }
  out->setZero(size);
  int c = 0;
  for (int i = 0; i < model.num_sensors(); ++i) {
    const Sensor& s = model.sensor(i);
    if (wanted != nullptr && !(*wanted)[i]) {
      c += width[i];
      continue;
    }
    const kinematics::SensorState& st = states[i];
    out->segment<3>(c) = st.p_NS_N;
    out->segment<3>(c + 3) = st.v_NS_N;
    Eigen::Quaterniond q(st.R_NS);
    if (q.w() < 0.0) q.coeffs() = -q.coeffs();
    out->segment<4>(c + 6) << q.w(), q.x(), q.y(), q.z();
    out->segment<3>(c + 10) = st.w_NS_S;
    c += 13;
    if (s.euler_output) {
      out->segment<3>(c) = kinematics::CalcEulerAngles(s.sequence, st.R_NS);
      c += 3;
    }
    if (has_orbit) {
      const Eigen::Matrix3d R_LS = orbit.R_NL.transpose() * st.R_NS;
      out->segment<3>(c) = kinematics::CalcEulerAngles(s.sequence, R_LS);
      out->segment<3>(c + 3) = st.w_NS_S - st.R_NS.transpose() * orbit.w_NL_N;  // w_LS_S
      c += 6;
    }
    if (s.relative_to >= 0) {
      // Seen from the reference sensor R: line of sight to this point, range, relative attitude
      // R_RS (sequence 123) and the angle between R's boresight and the line of sight.
      const kinematics::SensorState& ref = states[s.relative_to];
      const Eigen::Vector3d d_R = ref.R_NS.transpose() * (st.p_NS_N - ref.p_NS_N);
      const double range = d_R.norm();
      const Eigen::Vector3d los = range > 0.0 ? Eigen::Vector3d(d_R / range) : Eigen::Vector3d::Zero();
      const Eigen::Matrix3d R_RS = ref.R_NS.transpose() * st.R_NS;
      out->segment<3>(c) = los;
      (*out)(c + 3) = range;
      out->segment<3>(c + 4) = kinematics::CalcEulerAngles(s.sequence, R_RS);
      (*out)(c + 7) = std::atan2(s.boresight_R.cross(los).norm(), s.boresight_R.dot(los));
      c += 8;
    }
  }
  if (has_orbit) out->segment<3>(c) = orbit.r_N;
  if (has_shadow) (*out)(c + 3) = CalcSunlitFraction(model.environment(), orbit.r_N);
}

}  // namespace flexdyn::dynamics
