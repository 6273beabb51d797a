// Compile stage of the model-file section `wheels:` (docs/model-format.md "wheels"): momentum
// wheels at sensor points, CR-144020 section II.E.1. Called from Compile() after the sensors.
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "core/model/model.h"

namespace flexdyn {
namespace {

std::string Field(const WheelSpec& ws) { return "wheels[" + ws.name + "]"; }

const SensorSpec* FindSensor(const ModelSpec& spec, const std::string& name) {
  for (const SensorSpec& s : spec.sensors)
    if (s.name == name) return &s;
  return nullptr;
}

}  // namespace

ModelSpec AddWheelMassToBodies(const ModelSpec& user_spec, Diagnostics* diags) {
  ModelSpec spec = user_spec;
  for (const WheelSpec& w : user_spec.wheels) {
    if (w.inertia_in_body) continue;
    const SensorSpec* sensor = FindSensor(user_spec, w.sensor);
    if (sensor == nullptr) continue;  // reported by CompileWheels
    BodySpec* body = nullptr;
    for (BodySpec& b : spec.bodies)
      if (b.name == sensor->point.body) body = &b;
    if (body == nullptr) continue;  // reported by CompileEnvironment
    if (body->flexible) {
      diags->Error(w.loc, Field(w) + ".inertia_in_body",
                   "a wheel on flexible body '" + body->name + "' must be part of its mass data",
                   "add the wheel to the FE mass matrix (lumped mass and rotary inertia at its "
                   "node) and set 'inertia_in_body: true'");
      continue;
    }
    // Locked wheel: point mass at r plus the rotor inertia J_w about its centre, turned into B
    // (J_w = J_T I + (J_s - J_T) a a^T along the sensor triad, II-102), parallel-axis shifted.
    const Eigen::Vector3d r = sensor->point.position_B;
    const Eigen::Vector3d a_B = sensor->point.R_BP0.col(w.spin_axis);
    const Eigen::Matrix3d J_B = w.transverse_inertia * Eigen::Matrix3d::Identity() +
                                (w.spin_inertia - w.transverse_inertia) * a_B * a_B.transpose();
    body->mass += w.mass;
    body->first_moment_B += w.mass * r;
    body->inertia_B += J_B + w.mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() -
                                       r * r.transpose());
  }
  return spec;
}

void CompileWheels(const ModelSpec& spec, Model* model, Diagnostics* diags) {
  Model& M = *model;
  M.wheels_on_body_.assign(M.num_bodies(), {});
  std::map<std::string, int> sensor_index;
  for (int i = 0; i < M.num_sensors(); ++i) sensor_index[M.sensor(i).name] = i;
  std::map<std::string, int> names;
  Eigen::VectorXd initial(2 * static_cast<int>(spec.wheels.size()));
  int n_aux = 0;
  for (const WheelSpec& ws : spec.wheels) {
    const std::string field = Field(ws);
    if (!names.emplace(ws.name, 1).second) {
      diags->Error(ws.loc, field + ".name", "duplicate wheel name '" + ws.name + "'",
                   "wheel names must be unique (they name states and result columns)");
      continue;
    }
    auto it = sensor_index.find(ws.sensor);
    if (it == sensor_index.end()) {
      diags->Error(ws.loc, field + ".sensor", "unknown sensor '" + ws.sensor + "'",
                   "a wheel sits at a sensor point: name a sensor of the 'sensors' section");
      continue;
    }
    if (!(ws.spin_inertia > 0.0)) {
      diags->Error(ws.loc, field + ".spin_inertia", "spin inertia must be positive");
      continue;
    }
    if (ws.transverse_inertia < 0.0 || ws.mass < 0.0 || ws.max_torque < 0.0 ||
        ws.max_speed < 0.0 || ws.viscous_friction < 0.0 || ws.coulomb_friction < 0.0 ||
        !(ws.coulomb_speed > 0.0)) {
      diags->Error(ws.loc, field, "inertias, mass, limits and friction must not be negative "
                   "(coulomb_speed positive)");
      continue;
    }
    // An axisymmetric rotor has 2 J_T >= J_s (triangle inequality of principal moments).
    if (!ws.inertia_in_body && 2.0 * ws.transverse_inertia < ws.spin_inertia * (1.0 - 1e-12))
      diags->Warning(ws.loc, field + ".transverse_inertia",
                     "2 J_T < J_s: no physical axisymmetric rotor has these inertias");
    MomentumWheel w;
    w.name = ws.name;
    w.sensor = it->second;
    w.body = M.sensor(w.sensor).point.body;
    w.axis_S = Eigen::Vector3d::Unit(ws.spin_axis);
    w.J_s = ws.spin_inertia;
    w.J_t = ws.transverse_inertia;
    w.constant_speed = ws.constant_speed;
    w.speed0 = ws.initial_speed;
    w.angle0 = ws.initial_angle;
    try {
      w.torque = LoadFunction(ws.torque);
    } catch (const std::invalid_argument& e) {
      diags->Error(ws.torque.loc, field + ".torque", e.what());
      continue;
    }
    if (ws.constant_speed && !w.torque.IsZero())
      diags->Warning(ws.loc, field + ".torque",
                     "a constant-speed wheel ignores its torque command",
                     "remove 'torque' or set 'constant_speed: false'");
    w.max_torque = ws.max_torque;
    w.max_speed = ws.max_speed;
    w.viscous_friction = ws.viscous_friction;
    w.coulomb_friction = ws.coulomb_friction;
    w.coulomb_speed = ws.coulomb_speed;
    w.static_imbalance = ws.static_imbalance;
    w.dynamic_imbalance = ws.dynamic_imbalance;
    w.aux_index = n_aux;
    M.aux_state_names_.push_back("wheel." + w.name + ".angle");
    M.aux_state_is_speed_.push_back(false);
    initial(n_aux++) = w.angle0;
    if (!w.constant_speed) {
      M.aux_state_names_.push_back("wheel." + w.name + ".speed");
      M.aux_state_is_speed_.push_back(true);
      initial(n_aux++) = w.speed0;
    }
    M.wheels_on_body_[w.body].push_back(M.num_wheels());
    M.wheels_.push_back(std::move(w));
  }
  M.aux_initial_state_ = initial.head(n_aux);
  M.num_wheel_states_ = n_aux;
}

}  // namespace flexdyn
