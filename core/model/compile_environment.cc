// Compile stage of the model-file sections `sensors:`, `loads:` and `environment:`
// (docs/model-format.md). Called from Compile() once the bodies are compiled.
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "core/dynamics/reference_orbit.h"
#include "core/model/model.h"

namespace flexdyn {
namespace {

bool IsRotation(const Eigen::Matrix3d& R) {
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6 &&
         R.determinant() > 0.0;
}

}  // namespace

void CompileEnvironment(const ModelSpec& spec, Model* model, Diagnostics* diags) {
  Model& M = *model;
  std::map<std::string, int> body_index;
  for (int b = 0; b < M.num_bodies(); ++b) body_index[M.body(b).name] = b;

  // ---- Sensors (CR-144020 section II.C.1) ----------------------------------------------------
  std::map<std::string, int> sensor_index;
  for (const SensorSpec& ss : spec.sensors) {
    const std::string field = "sensors[" + ss.name + "]";
    if (ss.name.empty()) {
      diags->Error(ss.loc, field + ".name", "sensor has no name");
      continue;
    }
    if (sensor_index.count(ss.name)) {
      diags->Error(ss.loc, field + ".name", "duplicate sensor name '" + ss.name + "'",
                   "sensor names must be unique (they name result columns)");
      continue;
    }
    auto it = body_index.find(ss.point.body);
    if (it == body_index.end()) {
      diags->Error(ss.point.loc, field + ".body",
                   ss.point.body == kInertialBodyName
                       ? std::string("a sensor must be on a body, not on the inertial frame")
                       : "unknown body '" + ss.point.body + "'",
                   "use the name of a body in 'bodies'");
      continue;
    }
    if (!IsRotation(ss.point.R_BP0)) {
      diags->Error(ss.point.loc, field + ".misalignment", "misalignment is not a rotation matrix");
      continue;
    }
    Sensor sensor;
    sensor.name = ss.name;
    sensor.euler_output = ss.euler_sequence.has_value();
    if (ss.euler_sequence) sensor.sequence = *ss.euler_sequence;
    CompileBodyPoint(spec, M, it->second, ss.point, field, &sensor.point, diags);
    sensor_index[ss.name] = static_cast<int>(M.sensors_.size());
    M.sensors_.push_back(sensor);
  }

  // Reference sensors of relative outputs (line of sight, pointing error).
  for (const SensorSpec& ss : spec.sensors) {
    auto self = sensor_index.find(ss.name);
    if (ss.relative_to.empty() || self == sensor_index.end()) continue;
    const std::string field = "sensors[" + ss.name + "].relative_to";
    auto it = sensor_index.find(ss.relative_to);
    if (it == sensor_index.end()) {
      diags->Error(ss.loc, field, "unknown sensor '" + ss.relative_to + "'",
                   "name another sensor of the 'sensors' section");
      continue;
    }
    if (it->second == self->second) {
      diags->Error(ss.loc, field, "a sensor cannot be relative to itself");
      continue;
    }
    if (!(ss.boresight_R.norm() > 0.0)) {
      diags->Error(ss.loc, "sensors[" + ss.name + "].boresight", "boresight must not be zero");
      continue;
    }
    Sensor& sensor = M.sensors_[self->second];
    sensor.relative_to = it->second;
    sensor.boresight_R = ss.boresight_R.normalized();
  }

  // ---- Applied loads (CR-144020 eqs. II-73, II-74) ---------------------------------------------
  std::map<std::string, int> load_names;
  for (const LoadSpec& ls : spec.loads) {
    const std::string field = "loads[" + ls.name + "]";
    if (load_names.count(ls.name)) {
      diags->Error(ls.loc, field + ".name", "duplicate load name '" + ls.name + "'");
      continue;
    }
    load_names[ls.name] = 1;
    AppliedLoad load;
    load.name = ls.name;
    load.inertial_frame = ls.frame == LoadSpec::Frame::kInertial;
    auto it = sensor_index.find(ls.sensor);
    if (it == sensor_index.end()) {
      diags->Error(ls.loc, field + ".sensor", "unknown sensor '" + ls.sensor + "'",
                   "loads act at sensor points: name a sensor of the 'sensors' section");
      continue;
    }
    load.sensor = it->second;
    bool ok = true;
    for (int c = 0; c < 3; ++c) {
      static const char* kAxis[3] = {"x", "y", "z"};
      try {
        load.force[c] = LoadFunction(ls.force[c]);
      } catch (const std::exception& e) {
        diags->Error(ls.force[c].loc, field + ".force[" + kAxis[c] + "]", e.what());
        ok = false;
      }
      try {
        load.torque[c] = LoadFunction(ls.torque[c]);
      } catch (const std::exception& e) {
        diags->Error(ls.torque[c].loc, field + ".torque[" + kAxis[c] + "]", e.what());
        ok = false;
      }
    }
    if (ok) M.loads_.push_back(load);
  }

  // ---- Environment (CR-144020 section II.E.2) -----------------------------------------------
  const EnvironmentSpec& es = spec.environment;
  Environment& env = M.environment_;
  if (es.uniform_gravity_N && es.central_body) {
    diags->Error(es.loc, "environment",
                 "give either uniform_gravity or central_body, not both",
                 "uniform gravity is the field near a surface, central_body the field in orbit");
  }
  if (es.uniform_gravity_N) {
    env.uniform_gravity = true;
    env.g_N = *es.uniform_gravity_N;
  }
  if (es.central_body) {
    const CentralBodySpec& cb = *es.central_body;
    const OrbitSpec& o = cb.orbit;
    const bool circular = o.type == OrbitSpec::Type::kCircular;
    const double a = circular ? o.radius : o.semi_major_axis;
    if (!(cb.mu > 0.0))
      diags->Error(cb.loc, "environment.central_body.mu", "mu must be positive");
    if (!(a > 0.0))
      diags->Error(o.loc, circular ? "environment.central_body.orbit.radius"
                                   : "environment.central_body.orbit.semi_major_axis",
                   "the orbit size must be positive");
    const double e = circular ? 0.0 : o.eccentricity;
    if (!(e >= 0.0 && e < 1.0))
      diags->Error(o.loc, "environment.central_body.orbit.eccentricity",
                   "the eccentricity must be in [0, 1)");
    else if (a > 0.0 && a * (1.0 - e) <= cb.radius)
      diags->Warning(o.loc, "environment.central_body.orbit",
                     "the periapsis is inside the central body (radius " +
                         std::to_string(cb.radius) + " m)");
    if (cb.mu > 0.0 && a > 0.0 && e >= 0.0 && e < 1.0) {
      env.central_body = true;
      env.mu = cb.mu;
      env.body_radius = cb.radius;
      env.semi_major_axis = a;
      env.eccentricity = e;
      env.inclination = o.inclination;
      env.raan = o.raan;
      env.arg_periapsis = circular ? 0.0 : o.arg_periapsis;
      env.mean_anomaly0 =
          circular ? o.arg_latitude0 : dynamics::MeanAnomalyFromTrue(o.true_anomaly0, e);
      env.mean_motion = std::sqrt(cb.mu / (a * a * a));
    }
  }
  if (es.solar_pressure) {
    const SolarPressureSpec& sp = *es.solar_pressure;
    if (!(sp.sun_direction_N.norm() > 0.0) || sp.pressure < 0.0) {
      diags->Error(sp.loc, "environment.solar_pressure",
                   "the sun direction must not be zero and the pressure not negative");
    } else {
      env.solar_pressure = true;
      env.sun_N = sp.sun_direction_N.normalized();
      env.solar_pressure_N_m2 = sp.pressure;
      env.sun_distance = sp.sun_distance;
      using Shadow = SolarPressureSpec::Shadow;
      switch (sp.shadow) {
        case Shadow::kDefault:
          env.shadow = env.central_body ? Environment::Shadow::kConical : Environment::Shadow::kNone;
          break;
        case Shadow::kNone: env.shadow = Environment::Shadow::kNone; break;
        case Shadow::kCylindrical: env.shadow = Environment::Shadow::kCylindrical; break;
        case Shadow::kConical: env.shadow = Environment::Shadow::kConical; break;
      }
      if (env.shadow != Environment::Shadow::kNone && !env.central_body) {
        diags->Warning(sp.loc, "environment.solar_pressure.shadow",
                       "no central_body casts a shadow: the model is always in sunlight");
        env.shadow = Environment::Shadow::kNone;
      }
    }
  }
  if (es.atmosphere) {
    const AtmosphereSpec& a = *es.atmosphere;
    if (a.density0 < 0.0 || a.scale_height < 0.0) {
      diags->Error(a.loc, "environment.atmosphere",
                   "density and scale height must not be negative");
    } else {
      env.atmosphere = true;
      env.density0 = a.density0;
      env.reference_altitude = a.reference_altitude;
      env.scale_height = a.scale_height;
      if (a.scale_height > 0.0 && !env.central_body)
        diags->Warning(a.loc, "environment.atmosphere.scale_height",
                       "without a central body the density is constant (density0)");
    }
  }

  // ---- Surfaces: flat plates for solar pressure and drag ------------------------------------
  std::map<std::string, int> surface_names;
  for (const SurfaceSpec& ss : spec.surfaces) {
    const std::string field = "surfaces[" + ss.name + "]";
    if (!surface_names.emplace(ss.name, 1).second) {
      diags->Error(ss.loc, field + ".name", "duplicate surface name '" + ss.name + "'");
      continue;
    }
    auto it = sensor_index.find(ss.sensor);
    if (it == sensor_index.end()) {
      diags->Error(ss.loc, field + ".sensor", "unknown sensor '" + ss.sensor + "'",
                   "a surface sits at a sensor point: name a sensor of the 'sensors' section");
      continue;
    }
    if (!(ss.area > 0.0) || ss.specular < 0.0 || ss.diffuse < 0.0 ||
        ss.specular + ss.diffuse > 1.0 || ss.drag_coefficient < 0.0) {
      diags->Error(ss.loc, field, "area must be positive, reflectivities in [0, 1] with "
                   "specular + diffuse <= 1, drag coefficient not negative");
      continue;
    }
    if (!es.solar_pressure && !es.atmosphere)
      diags->Warning(ss.loc, field, "no solar_pressure or atmosphere in 'environment': the "
                     "surface feels nothing");
    Surface surface;
    surface.name = ss.name;
    surface.sensor = it->second;
    surface.normal_S = Eigen::Vector3d::Unit(ss.normal_axis);
    surface.area = ss.area;
    surface.specular = ss.specular;
    surface.diffuse = ss.diffuse;
    surface.drag_coefficient = ss.drag_coefficient;
    M.surfaces_.push_back(surface);
  }

  // ---- Thermal deformation (CR-144020 section II.E) ------------------------------------------
  for (size_t i = 0; i < spec.thermal.size(); ++i) {
    const ThermalSpec& ts = spec.thermal[i];
    const std::string field = "thermal[" + std::to_string(i) + "]";
    auto body = body_index.find(ts.body);
    auto sensor = sensor_index.find(ts.sensor);
    if (body == body_index.end() || M.body(body->second).num_modes == 0) {
      diags->Error(ts.loc, field + ".body", "'" + ts.body + "' is not a flexible body",
                   "thermal deformation acts on the modal coordinates of a flexible body");
      continue;
    }
    if (ts.law == ThermalSpec::Law::kCommand) {
      bool duplicate = false;
      for (const ThermalDeformation& other : M.thermal_)
        duplicate = duplicate || (other.commanded && other.body == body->second);
      if (duplicate) {
        diags->Error(ts.loc, field + ".body", "a second commanded thermal model on '" + ts.body + "'",
                     "one 'model: command' per body: its commands thermal." + ts.body +
                         ".xi1 .. xiN carry the whole thermal deformation");
        continue;
      }
      ThermalDeformation th;
      th.body = body->second;
      th.commanded = true;
      th.xi_sun = Eigen::VectorXd::Zero(M.body(body->second).num_modes);
      M.thermal_.push_back(th);  // command_index: CompileControllers
      continue;
    }
    if (sensor == sensor_index.end()) {
      diags->Error(ts.loc, field + ".sensor", "unknown sensor '" + ts.sensor + "'");
      continue;
    }
    const int n = M.body(body->second).num_modes;
    if (ts.xi_sun.size() != n) {
      diags->Error(ts.loc, field + ".xi_sun", "must have " + std::to_string(n) + " entries (the "
                   "modes of '" + ts.body + "'), got " + std::to_string(ts.xi_sun.size()));
      continue;
    }
    if (!es.solar_pressure) {
      diags->Error(ts.loc, field, "thermal deformation needs the sun direction",
                   "add 'solar_pressure: {sun_direction: [...]}' to 'environment' (pressure: 0 "
                   "for heating without pressure)");
      continue;
    }
    ThermalDeformation th;
    th.body = body->second;
    th.sensor = sensor->second;
    th.normal_S = Eigen::Vector3d::Unit(ts.normal_axis);
    th.xi_sun = ts.xi_sun;
    M.thermal_.push_back(th);
  }
}

}  // namespace flexdyn
