// Reader and writer of the model-file sections `sensors:`, `loads:` and `environment:`
// (docs/model-format.md "sensors", "loads", "environment", "wheels"), on the shared checked reads
// of core/io/yaml_section.h.
#include "core/io/model_file_environment.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <set>

#include "core/io/matrix_file.h"
#include "core/io/units.h"
#include "core/io/spec_field_parse.h"
#include "core/io/yaml_section.h"
#include "core/kinematics/rotation.h"

namespace flexdyn::io {
namespace {

constexpr Dimension kAcceleration{1, 0, -2, 0};          // m/s^2
constexpr Dimension kGravitationalParameter{3, 0, -2, 0};  // m^3/s^2


// Mode and node counts of the bodies read so far.
struct BodyInfo {
  int index = -1;
  int num_modes = 0;
  int num_nodes = 0;
  bool flexible = false;
  bool finite_element = false;
};

class EnvironmentReader : public SectionReader {
 public:
  EnvironmentReader(const std::string& file, Diagnostics* diagnostics,
                    const BodyModesByName& body_modes, ModelSpec* spec)
      : SectionReader(file, diagnostics), spec_(spec), body_modes_(body_modes) {
    for (size_t i = 0; i < spec->bodies.size(); ++i) {
      const BodySpec& b = spec->bodies[i];
      if (b.name.empty() || body_info_.count(b.name)) continue;
      BodyInfo info;
      info.index = static_cast<int>(i);
      if (b.flexible) {
        info.flexible = true;
        info.finite_element = b.flexible->source == FlexibleSpec::Source::kFiniteElement;
        info.num_modes = b.flexible->num_modes;
        info.num_nodes = static_cast<int>(b.flexible->fe.node_positions_B.rows());
      }
      body_info_[b.name] = info;
      body_names_.push_back(b.name);
    }
  }

  void ReadSensors(const Item& item);
  void ReadLoads(const Item& item);
  void ReadEnvironment(const Item& item);
  void ReadWheels(const Item& item);
  void ReadSurfaces(const Item& item);
  void ReadThermal(const Item& item);

 private:

  bool Vector3(const Item& item, const Dimension& dimension, Eigen::Vector3d* value) {
    if (item.IsNull() || !item.node.IsSequence()) {
      Error(item, "expected a list of 3 numbers, got " + DescribeNode(item.node), "write [x, y, z]");
      return false;
    }
    if (item.node.size() != 3) {
      Error(item, "expected 3 values, got " + std::to_string(item.node.size()),
            "give exactly 3 values");
      return false;
    }
    Eigen::Vector3d v;
    bool ok = true;
    for (size_t i = 0; i < 3; ++i)
      ok = Quantity(Child(item.node[i], item.field + "[" + std::to_string(i) + "]"), dimension,
                    &v(static_cast<int>(i))) && ok;
    if (ok) *value = v;
    return ok;
  }
  // A plain-number matrix inline ([[..], ..]) or from {file: path}; must be rows x cols.
  bool Matrix(const Item& item, int rows, int cols, const std::string& why, Eigen::MatrixXd* value) {
    Eigen::MatrixXd m;
    std::string origin;
    auto element = [this](const Item& e, double* x) { return Quantity(e, kDimensionless, x); };
    if (!SectionReader::Matrix(item, element, &m, &origin)) return false;
    if (m.rows() != rows || m.cols() != cols) {
      Error(item, "matrix is " + std::to_string(m.rows()) + " x " + std::to_string(m.cols()) +
                      origin + ", expected " + std::to_string(rows) + " x " +
                      std::to_string(cols) + " (" + why + ")",
            "give a " + std::to_string(rows) + " x " + std::to_string(cols) + " matrix");
      return false;
    }
    *value = m;
    return true;
  }

  void ReadSensor(const Item& item, SensorSpec* sensor);
  void ReadMisalignment(const Item& item, Eigen::Matrix3d* R_BS0);
  void ReadLoad(const Item& item, LoadSpec* load);
  void ReadComponents(const Item& item, const Dimension& dimension,
                      std::array<LoadFunctionSpec, 3>* components);
  void ReadComponent(const Item& item, const Dimension& dimension, LoadFunctionSpec* function) {
    ReadTimeFunction(item, &dimension, "load component", function);
  }
  void ReadCentralBody(const Item& item, CentralBodySpec* cb);
  void ReadOrbit(const Item& item, OrbitSpec* orbit);
  void ReadWheel(const Item& item, WheelSpec* wheel);

  ModelSpec* spec_;
  const BodyModesByName& body_modes_;  // modes lists: 3 x N or 3 x every mode (ModalColumns)
  std::map<std::string, BodyInfo> body_info_;
  std::vector<std::string> body_names_;
  std::map<std::string, int> sensor_lines_;
  std::vector<std::pair<std::string, Item>> relative_refs_;  // sensor name, its relative_to
};

// ---------------------------------------------------------------------------------------------
// sensors:

void EnvironmentReader::ReadSensors(const Item& item) {
  if (item.IsNull()) return;
  if (!item.node.IsSequence()) {
    Error(item, "expected a list of sensors, got " + DescribeNode(item.node),
          "write each sensor as an item '- name: ...'");
    return;
  }
  for (size_t i = 0; i < item.node.size(); ++i) {
    SensorSpec sensor;
    ReadSensor(Child(item.node[i], "sensors[" + std::to_string(i) + "]"), &sensor);
    spec_->sensors.push_back(std::move(sensor));
  }
  // Reference sensors may come later in the list: checked once all names are known.
  for (const auto& [sensor, ref] : relative_refs_) {
    if (sensor_lines_.count(ref.node.Scalar())) {
      if (ref.node.Scalar() == sensor)
        Error(ref, "a sensor cannot be relative to itself", "name another sensor");
      continue;
    }
    std::vector<std::string> names;
    for (const auto& [n, line] : sensor_lines_) names.push_back(n);
    const std::string guess = ClosestMatch(ref.node.Scalar(), names);
    Error(ref, "unknown sensor " + Quote(ref.node.Scalar()),
          guess.empty() ? "known sensors: " + ListWords(names) : "did you mean '" + guess + "'?");
  }
}

void EnvironmentReader::ReadSensor(const Item& raw_item, SensorSpec* sensor) {
  Item item = raw_item;
  sensor->loc = item.loc;
  sensor->point.loc = item.loc;
  if (!item.node.IsMap()) {
    Error(item, "expected a sensor (a map with name, body, position, ...), got " +
                    DescribeNode(item.node));
    return;
  }
  const YAML::Node name_node = item.node["name"];
  if (name_node.IsDefined() && name_node.IsScalar() && IsValidName(name_node.Scalar()))
    item.field = "sensors[" + name_node.Scalar() + "]";
  Fields f;
  if (!MapEntries(item,
                  {"name", "body", "position", "misalignment", "modal_translation",
                   "modal_rotation", "fe_node", "relative_to", "boresight", "euler_sequence"},
                  "a sensor", &f))
    return;
  if (const Item* seq = Find(f, "euler_sequence")) {
    kinematics::EulerSequence sequence;
    if (Sequence(*seq, &sequence)) sensor->euler_sequence = sequence;
  }
  if (const Item* ref = Find(f, "relative_to")) {
    if (ExpectScalar(*ref, "a sensor name")) {
      sensor->relative_to = ref->node.Scalar();
      relative_refs_.emplace_back(name_node.IsScalar() ? name_node.Scalar() : "", *ref);
    }
  }
  if (const Item* b = Find(f, "boresight")) {
    Eigen::Vector3d axis;
    if (Vector3(*b, kDimensionless, &axis)) {
      if (!(axis.norm() > 0.0)) Error(*b, "boresight must not be zero", "e.g. [0, 0, 1]");
      else sensor->boresight_R = axis;  // normalized when compiled
    }
    if (!Find(f, "relative_to"))
      Error(*b, "boresight is used only with relative_to", "add 'relative_to: <sensor>'");
  }
  HingePointSpec& point = sensor->point;
  if (const Item* name = Find(f, "name")) {
    if (Name(*name, "sensor", &sensor->name)) {
      auto [it, inserted] = sensor_lines_.emplace(sensor->name, name->loc.line);
      if (!inserted)
        Error(*name, "duplicate sensor name " + Quote(sensor->name) + " (first used at line " +
                         std::to_string(it->second) + ")",
              "give every sensor a different name");
    }
  } else {
    Error(item, "sensor has no name", "add 'name: <sensor name>'");
  }
  const BodyInfo* info = nullptr;
  if (const Item* body = Find(f, "body")) {
    if (ExpectScalar(*body, "a body name")) {
      point.body = body->node.Scalar();
      auto it = body_info_.find(point.body);
      if (it != body_info_.end()) {
        info = &it->second;
      } else if (point.body == kInertialBodyName) {
        Error(*body, "a sensor must be on a body, not on the inertial frame",
              "put the sensor on a body of 'bodies'");
      } else {
        const std::string guess = ClosestMatch(point.body, body_names_);
        Error(*body, "unknown body " + Quote(point.body),
              guess.empty() ? "known bodies: " + ListWords(body_names_)
                            : "did you mean '" + guess + "'?");
      }
    }
  } else {
    Error(item, "sensor has no body", "add 'body: <body name>'");
  }
  const Item* position = Find(f, "position");
  if (position != nullptr) Vector3(*position, kLength, &point.position_B);
  if (const Item* m = Find(f, "misalignment")) ReadMisalignment(*m, &point.R_BP0);

  const Item* translation = Find(f, "modal_translation");
  const Item* rotation = Find(f, "modal_rotation");
  const Item* fe_node = Find(f, "fe_node");
  if (info == nullptr) return;
  if (!info->flexible) {
    for (const Item* v : {translation, rotation, fe_node})
      if (v != nullptr)
        Error(*v, "body " + Quote(point.body) + " is not flexible",
              "modal_translation, modal_rotation and fe_node belong to sensors on flexible bodies");
    return;
  }
  const int n = info->num_modes;
  if (n <= 0) return;  // the body's modes could not be read; reported there
  if (fe_node != nullptr) {
    if (!info->finite_element) {
      Error(*fe_node, "fe_node needs a finite_element body; " + Quote(point.body) +
                          " is given by modal_integrals",
            "give modal_translation and modal_rotation instead");
      return;
    }
    if (translation != nullptr || rotation != nullptr) {
      Error(*fe_node, "give either fe_node or modal_translation/modal_rotation, not both");
      return;
    }
    if (!Integer(*fe_node, &point.fe_node)) return;
    if (point.fe_node < 0 || point.fe_node >= info->num_nodes) {
      Error(*fe_node, "fe_node " + std::to_string(point.fe_node) + " is not a node of " +
                          Quote(point.body) + " (0 to " + std::to_string(info->num_nodes - 1) + ")",
            "node indices are 0-based rows of 'nodes'");
      point.fe_node = -1;
      return;
    }
    const FiniteElementSpec& fe = spec_->bodies[info->index].flexible->fe;
    if (fe.mode_shapes.rows() == 6 * info->num_nodes && fe.mode_shapes.cols() == n) {
      point.modal_translation = fe.mode_shapes.middleRows(6 * point.fe_node, 3);
      point.modal_rotation = fe.mode_shapes.middleRows(6 * point.fe_node + 3, 3);
    }
    if (position == nullptr) point.position_B = fe.node_positions_B.row(point.fe_node).transpose();
    return;
  }
  point.modal_translation = Eigen::MatrixXd::Zero(3, n);
  point.modal_rotation = Eigen::MatrixXd::Zero(3, n);
  // With a modes list: 3 x N for the listed modes, or 3 x every mode (the listed columns taken),
  // as hinge points (docs/model-format.md "modes").
  BodyModes modes;
  if (auto it = body_modes_.find(point.body); it != body_modes_.end()) modes = it->second;
  modes.num_modes = n;
  if (translation != nullptr) ModalColumns(*translation, point.body, modes, &point.modal_translation);
  if (rotation != nullptr) ModalColumns(*rotation, point.body, modes, &point.modal_rotation);
}

void EnvironmentReader::ReadMisalignment(const Item& item, Eigen::Matrix3d* R_BS0) {
  Fields f;
  if (!MapEntries(item, {"sequence", "angles", "matrix"}, "misalignment", &f)) return;
  if (const Item* m = Find(f, "matrix")) {
    if (Find(f, "sequence") || Find(f, "angles")) {
      Error(*m, "give either matrix or sequence/angles, not both");
      return;
    }
    Eigen::MatrixXd R;
    if (!Matrix(*m, 3, 3, "a rotation matrix", &R)) return;
    const double orthogonality =
        (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (orthogonality > 1e-6 || R.determinant() < 0.0) {
      Error(*m, "matrix is not a rotation (R^T R - I is " + std::to_string(orthogonality) +
                    ", det " + std::to_string(R.determinant()) + ")",
            "give an orthonormal matrix with determinant +1, or sequence and angles");
      return;
    }
    *R_BS0 = R;
    return;
  }
  kinematics::EulerSequence sequence = kinematics::EulerSequence::k123;
  if (const Item* s = Find(f, "sequence")) {
    if (!ExpectScalar(*s, "an Euler sequence such as \"123\"")) return;
    const std::optional<kinematics::EulerSequence> seq =
        kinematics::ParseEulerSequence(s->node.Scalar());
    if (!seq) {
      Error(*s, "unknown Euler sequence " + Quote(s->node.Scalar()),
            "use one of 123, 121, 131, 132, 231, 232, 212, 213, 312, 313, 323, 321");
      return;
    }
    sequence = *seq;
  }
  const Item* angles = Find(f, "angles");
  if (angles == nullptr) {
    Error(item, "misalignment has neither angles nor matrix",
          "add 'angles: [a1, a2, a3]' (with 'sequence', default 123) or 'matrix:'");
    return;
  }
  Eigen::Vector3d theta;
  if (!Vector3(*angles, kAngle, &theta)) return;
  *R_BS0 = kinematics::CalcRotationMatrix<double>(sequence, theta);
}

// ---------------------------------------------------------------------------------------------
// loads:

void EnvironmentReader::ReadLoads(const Item& item) {
  if (item.IsNull()) return;
  if (!item.node.IsSequence()) {
    Error(item, "expected a list of loads, got " + DescribeNode(item.node),
          "write each load as an item '- name: ...'");
    return;
  }
  std::map<std::string, int> lines;
  for (size_t i = 0; i < item.node.size(); ++i) {
    LoadSpec load;
    ReadLoad(Child(item.node[i], "loads[" + std::to_string(i) + "]"), &load);
    if (!load.name.empty()) {
      auto [it, inserted] = lines.emplace(load.name, load.loc.line);
      if (!inserted)
        diags_->Error(load.loc, "loads[" + load.name + "].name",
                      "duplicate load name " + Quote(load.name) + " (first used at line " +
                          std::to_string(it->second) + ")",
                      "give every load a different name");
    }
    spec_->loads.push_back(std::move(load));
  }
}

void EnvironmentReader::ReadLoad(const Item& raw_item, LoadSpec* load) {
  Item item = raw_item;
  load->loc = item.loc;
  for (LoadFunctionSpec& c : load->force) c.loc = item.loc;
  for (LoadFunctionSpec& c : load->torque) c.loc = item.loc;
  if (!item.node.IsMap()) {
    Error(item, "expected a load (a map with name, sensor, force, torque), got " +
                    DescribeNode(item.node));
    return;
  }
  const YAML::Node name_node = item.node["name"];
  if (name_node.IsDefined() && name_node.IsScalar() && IsValidName(name_node.Scalar()))
    item.field = "loads[" + name_node.Scalar() + "]";
  Fields f;
  if (!MapEntries(item, {"name", "sensor", "frame", "force", "torque"}, "a load", &f)) return;
  if (const Item* name = Find(f, "name")) {
    Name(*name, "load", &load->name);
  } else {
    Error(item, "load has no name", "add 'name: <load name>'");
  }
  if (const Item* sensor = Find(f, "sensor")) {
    if (ExpectScalar(*sensor, "a sensor name")) {
      load->sensor = sensor->node.Scalar();
      if (!sensor_lines_.count(load->sensor)) {
        std::vector<std::string> names;
        for (const auto& [n, line] : sensor_lines_) names.push_back(n);
        const std::string guess = ClosestMatch(load->sensor, names);
        Error(*sensor, "unknown sensor " + Quote(load->sensor),
              names.empty() ? "loads act at sensor points: add the point to 'sensors'"
              : guess.empty() ? "known sensors: " + ListWords(names)
                              : "did you mean '" + guess + "'?");
      }
    }
  } else {
    Error(item, "load has no sensor", "add 'sensor: <sensor name>' (loads act at sensor points)");
  }
  if (const Item* frame = Find(f, "frame")) {
    std::string value;
    if (Choice(*frame, {"body", "inertial"}, &value))
      load->frame = value == "inertial" ? LoadSpec::Frame::kInertial : LoadSpec::Frame::kBody;
  }
  const Item* force = Find(f, "force");
  const Item* torque = Find(f, "torque");
  if (force != nullptr) ReadComponents(*force, kForce, &load->force);
  if (torque != nullptr) ReadComponents(*torque, kTorque, &load->torque);
}

void EnvironmentReader::ReadComponents(const Item& item, const Dimension& dimension,
                                       std::array<LoadFunctionSpec, 3>* components) {
  if (item.IsNull() || !item.node.IsSequence() || item.node.size() != 3) {
    Error(item, "expected a list of 3 components, got " + DescribeNode(item.node) +
                    (item.node.IsSequence() ? " of " + std::to_string(item.node.size()) : ""),
          "write [x, y, z]; each a value or {type: step|pulse_train|ramp|polynomial|sinusoid|table, ...}");
    return;
  }
  for (size_t i = 0; i < 3; ++i)
    ReadComponent(Child(item.node[i], item.field + "[" + std::to_string(i) + "]"), dimension,
                  &(*components)[i]);
}

// ---------------------------------------------------------------------------------------------
// environment:

void EnvironmentReader::ReadEnvironment(const Item& item) {
  EnvironmentSpec& env = spec_->environment;
  env.loc = item.loc;
  Fields f;
  if (!MapEntries(item, {"uniform_gravity", "central_body", "solar_pressure", "atmosphere"},
                  "environment", &f))
    return;
  if (const Item* sp = Find(f, "solar_pressure")) {
    SolarPressureSpec solar;
    solar.loc = sp->loc;
    Fields fs;
    if (MapEntries(*sp, {"sun_direction", "pressure", "shadow", "sun_distance"}, "solar_pressure",
                   &fs)) {
      if (const Item* d = Find(fs, "sun_direction")) Vector3(*d, kDimensionless, &solar.sun_direction_N);
      else Error(*sp, "solar_pressure has no sun_direction", "add 'sun_direction: [1, 0, 0]' (toward the sun, in N)");
      if (const Item* p = Find(fs, "pressure")) Quantity(*p, kForce / kLength.Pow(2), &solar.pressure);
      if (const Item* v = Find(fs, "shadow")) {
        std::string shadow;
        if (Choice(*v, {"none", "cylindrical", "conical"}, &shadow))
          solar.shadow = shadow == "none"          ? SolarPressureSpec::Shadow::kNone
                         : shadow == "cylindrical" ? SolarPressureSpec::Shadow::kCylindrical
                                                   : SolarPressureSpec::Shadow::kConical;
      }
      if (const Item* v = Find(fs, "sun_distance"))
        if (Quantity(*v, kLength, &solar.sun_distance) && !(solar.sun_distance > 0.0))
          Error(*v, "sun_distance must be positive", "1 AU = 1.495978707e11 m");
    }
    env.solar_pressure = solar;
  }
  if (const Item* at = Find(f, "atmosphere")) {
    AtmosphereSpec atmosphere;
    atmosphere.loc = at->loc;
    Fields fa;
    if (MapEntries(*at, {"density", "reference_altitude", "scale_height", "body_radius"},
                   "atmosphere", &fa)) {
      if (const Item* v = Find(fa, "body_radius"))
        Error(*v, "atmosphere.body_radius has moved to central_body.radius",
              "write 'central_body: {radius: 6378.137 km, ...}' (default: Earth)");
      if (const Item* v = Find(fa, "density")) Quantity(*v, kMass / kLength.Pow(3), &atmosphere.density0);
      else Error(*at, "atmosphere has no density", "add 'density: 1e-12 kg/m^3' (at reference_altitude)");
      if (const Item* v = Find(fa, "reference_altitude")) Quantity(*v, kLength, &atmosphere.reference_altitude);
      if (const Item* v = Find(fa, "scale_height")) Quantity(*v, kLength, &atmosphere.scale_height);
    }
    env.atmosphere = atmosphere;
  }
  if (const Item* g = Find(f, "uniform_gravity")) {
    Eigen::Vector3d g_N;
    if (Vector3(*g, kAcceleration, &g_N)) env.uniform_gravity_N = g_N;
  }
  if (const Item* cb = Find(f, "central_body")) {
    CentralBodySpec central;
    ReadCentralBody(*cb, &central);
    env.central_body = central;
  }
  if (Find(f, "uniform_gravity") && Find(f, "central_body"))
    Error(item, "give either uniform_gravity or central_body, not both",
          "uniform gravity is the field near a surface, central_body the field in orbit");
}

void EnvironmentReader::ReadCentralBody(const Item& item, CentralBodySpec* cb) {
  cb->loc = item.loc;
  cb->orbit.loc = item.loc;
  Fields f;
  if (!MapEntries(item, {"mu", "radius", "orbit"}, "central_body", &f)) return;
  if (const Item* mu = Find(f, "mu"))
    if (Quantity(*mu, kGravitationalParameter, &cb->mu) && !(cb->mu > 0.0))
      Error(*mu, "mu must be positive", "Earth: 3.986004418e14 m^3/s^2");
  if (const Item* r = Find(f, "radius"))
    if (Quantity(*r, kLength, &cb->radius) && !(cb->radius > 0.0))
      Error(*r, "radius must be positive", "Earth's equatorial radius: 6378.137 km");
  const Item* orbit = Find(f, "orbit");
  if (orbit == nullptr) {
    Error(item, "central_body has no orbit",
          "add 'orbit: {type: circular, radius: 7000 km, inclination: 0}'");
    return;
  }
  ReadOrbit(*orbit, &cb->orbit);
}

void EnvironmentReader::ReadOrbit(const Item& item, OrbitSpec* orbit) {
  orbit->loc = item.loc;
  Fields f;
  if (!MapEntries(item, {"type", "radius", "semi_major_axis", "eccentricity", "inclination", "raan",
                         "arg_periapsis", "arg_latitude", "true_anomaly"},
                  "orbit", &f))
    return;
  std::string kind = "circular";
  if (const Item* type = Find(f, "type")) {
    if (!Choice(*type, {"circular", "keplerian"}, &kind)) kind = "circular";  // read on
  } else {
    Error(item, "orbit has no type", "add 'type: circular' or 'type: keplerian'");
  }
  const bool circular = kind == "circular";
  orbit->type = circular ? OrbitSpec::Type::kCircular : OrbitSpec::Type::kKeplerian;
  // Keys that belong to the other orbit type.
  for (const char* key : circular ? std::vector<const char*>{"semi_major_axis", "eccentricity",
                                                             "arg_periapsis", "true_anomaly"}
                                  : std::vector<const char*>{"radius", "arg_latitude"})
    if (const Item* wrong = Find(f, key))
      Error(*wrong, std::string(key) + " does not belong to a " + kind + " orbit",
            circular ? "use 'type: keplerian' for an ellipse, or give radius and arg_latitude"
                     : "give semi_major_axis and true_anomaly (a circle is eccentricity: 0)");
  const char* size_key = circular ? "radius" : "semi_major_axis";
  double* size = circular ? &orbit->radius : &orbit->semi_major_axis;
  if (const Item* r = Find(f, size_key)) {
    if (Quantity(*r, kLength, size) && !(*size > 0.0))
      Error(*r, std::string(size_key) + " must be positive", "e.g. 7000 km");
  } else {
    Error(item, std::string("orbit has no ") + size_key, std::string("add '") + size_key + ": 7000 km'");
  }
  if (const Item* v = Find(f, "eccentricity"))
    if (Quantity(*v, kDimensionless, &orbit->eccentricity) &&
        !(orbit->eccentricity >= 0.0 && orbit->eccentricity < 1.0))
      Error(*v, "eccentricity must be in [0, 1)", "only closed (elliptic) orbits are supported");
  if (const Item* v = Find(f, "inclination")) Quantity(*v, kAngle, &orbit->inclination);
  if (const Item* v = Find(f, "raan")) Quantity(*v, kAngle, &orbit->raan);
  if (const Item* v = Find(f, "arg_periapsis")) Quantity(*v, kAngle, &orbit->arg_periapsis);
  if (const Item* v = Find(f, "arg_latitude")) Quantity(*v, kAngle, &orbit->arg_latitude0);
  if (const Item* v = Find(f, "true_anomaly")) Quantity(*v, kAngle, &orbit->true_anomaly0);
}

// ---------------------------------------------------------------------------------------------
// wheels: (CR-144020 section II.E.1)

void EnvironmentReader::ReadWheels(const Item& item) {
  if (item.IsNull()) return;
  if (!item.node.IsSequence()) {
    Error(item, "expected a list of wheels, got " + DescribeNode(item.node),
          "write each wheel as an item '- name: ...'");
    return;
  }
  std::map<std::string, int> lines;
  for (size_t i = 0; i < item.node.size(); ++i) {
    WheelSpec wheel;
    ReadWheel(Child(item.node[i], "wheels[" + std::to_string(i) + "]"), &wheel);
    if (!wheel.name.empty()) {
      auto [it, inserted] = lines.emplace(wheel.name, wheel.loc.line);
      if (!inserted)
        diags_->Error(wheel.loc, "wheels[" + wheel.name + "].name",
                      "duplicate wheel name " + Quote(wheel.name) + " (first used at line " +
                          std::to_string(it->second) + ")",
                      "give every wheel a different name");
    }
    spec_->wheels.push_back(std::move(wheel));
  }
}

void EnvironmentReader::ReadWheel(const Item& raw_item, WheelSpec* wheel) {
  Item item = raw_item;
  wheel->loc = item.loc;
  wheel->torque.loc = item.loc;
  if (!item.node.IsMap()) {
    Error(item, "expected a wheel (a map with name, sensor, spin_axis, spin_inertia, ...), got " +
                    DescribeNode(item.node));
    return;
  }
  const YAML::Node name_node = item.node["name"];
  if (name_node.IsDefined() && name_node.IsScalar() && IsValidName(name_node.Scalar()))
    item.field = "wheels[" + name_node.Scalar() + "]";
  Fields f;
  if (!MapEntries(item,
                  {"name", "sensor", "spin_axis", "spin_inertia", "transverse_inertia", "mass",
                   "inertia_in_body", "constant_speed", "initial_speed", "initial_angle", "torque",
                   "max_torque", "max_speed", "viscous_friction", "coulomb_friction",
                   "coulomb_speed", "static_imbalance", "dynamic_imbalance"},
                  "a wheel", &f))
    return;
  if (const Item* name = Find(f, "name")) {
    Name(*name, "wheel", &wheel->name);
  } else {
    Error(item, "wheel has no name", "add 'name: <wheel name>'");
  }
  if (const Item* sensor = Find(f, "sensor")) {
    if (ExpectScalar(*sensor, "a sensor name")) {
      wheel->sensor = sensor->node.Scalar();
      if (!sensor_lines_.count(wheel->sensor)) {
        std::vector<std::string> names;
        for (const auto& [n, line] : sensor_lines_) names.push_back(n);
        const std::string guess = ClosestMatch(wheel->sensor, names);
        Error(*sensor, "unknown sensor " + Quote(wheel->sensor),
              names.empty() ? "a wheel sits at a sensor point: add the point to 'sensors'"
              : guess.empty() ? "known sensors: " + ListWords(names)
                              : "did you mean '" + guess + "'?");
      }
    }
  } else {
    Error(item, "wheel has no sensor", "add 'sensor: <sensor name>' (the wheel's mounting point)");
  }
  if (const Item* axis = Find(f, "spin_axis")) {
    std::string value;
    if (Choice(*axis, {"l", "m", "n"}, &value)) wheel->spin_axis = value == "l" ? 0 : value == "m" ? 1 : 2;
  }
  auto quantity = [&](const char* key, const Dimension& d, double* value) {
    if (const Item* v = Find(f, key)) Quantity(*v, d, value);
  };
  if (!Find(f, "spin_inertia")) Error(item, "wheel has no spin_inertia", "add 'spin_inertia: 0.05 kg m^2'");
  quantity("spin_inertia", kInertia, &wheel->spin_inertia);
  quantity("transverse_inertia", kInertia, &wheel->transverse_inertia);
  quantity("mass", kMass, &wheel->mass);
  if (const Item* v = Find(f, "inertia_in_body")) Boolean(*v, &wheel->inertia_in_body);
  if (const Item* v = Find(f, "constant_speed")) Boolean(*v, &wheel->constant_speed);
  quantity("initial_speed", kAngularRate, &wheel->initial_speed);
  quantity("initial_angle", kAngle, &wheel->initial_angle);
  if (const Item* torque = Find(f, "torque")) ReadComponent(*torque, kTorque, &wheel->torque);
  quantity("max_torque", kTorque, &wheel->max_torque);
  quantity("max_speed", kAngularRate, &wheel->max_speed);
  quantity("viscous_friction", kRotationalDamping, &wheel->viscous_friction);
  quantity("coulomb_friction", kTorque, &wheel->coulomb_friction);
  quantity("coulomb_speed", kAngularRate, &wheel->coulomb_speed);
  quantity("static_imbalance", kFirstMoment, &wheel->static_imbalance);
  quantity("dynamic_imbalance", kInertia, &wheel->dynamic_imbalance);
  if (!wheel->inertia_in_body && !Find(f, "transverse_inertia"))
    Error(item, "a wheel added to its body (inertia_in_body: false) needs transverse_inertia",
          "add 'transverse_inertia: <J_T>' (and 'mass')");
}

// ---------------------------------------------------------------------------------------------
// surfaces: flat plates for solar pressure and drag

void EnvironmentReader::ReadSurfaces(const Item& item) {
  if (item.IsNull()) return;
  if (!item.node.IsSequence()) {
    Error(item, "expected a list of surfaces, got " + DescribeNode(item.node),
          "write each surface as an item '- name: ...'");
    return;
  }
  for (size_t i = 0; i < item.node.size(); ++i) {
    Item s = Child(item.node[i], "surfaces[" + std::to_string(i) + "]");
    SurfaceSpec surface;
    surface.loc = s.loc;
    const YAML::Node name_node = s.node.IsMap() ? s.node["name"] : YAML::Node();
    if (name_node.IsDefined() && name_node.IsScalar() && IsValidName(name_node.Scalar()))
      s.field = "surfaces[" + name_node.Scalar() + "]";
    Fields f;
    if (!MapEntries(s, {"name", "sensor", "normal", "area", "specular", "diffuse", "drag_coefficient"},
                    "a surface", &f)) {
      spec_->surfaces.push_back(surface);
      continue;
    }
    if (const Item* v = Find(f, "name")) Name(*v, "surface", &surface.name);
    else Error(s, "surface has no name", "add 'name: <surface name>'");
    if (const Item* v = Find(f, "sensor")) {
      if (ExpectScalar(*v, "a sensor name")) {
        surface.sensor = v->node.Scalar();
        if (!sensor_lines_.count(surface.sensor)) {
          std::vector<std::string> names;
          for (const auto& [n, line] : sensor_lines_) names.push_back(n);
          const std::string guess = ClosestMatch(surface.sensor, names);
          Error(*v, "unknown sensor " + Quote(surface.sensor),
                guess.empty() ? "a surface sits at a sensor point: add the point to 'sensors'"
                              : "did you mean '" + guess + "'?");
        }
      }
    } else {
      Error(s, "surface has no sensor", "add 'sensor: <sensor name>' (the plate's centre of pressure)");
    }
    if (const Item* v = Find(f, "normal")) {
      std::string axis;
      if (Choice(*v, {"l", "m", "n"}, &axis)) surface.normal_axis = axis == "l" ? 0 : axis == "m" ? 1 : 2;
    }
    if (const Item* v = Find(f, "area")) Quantity(*v, kLength.Pow(2), &surface.area);
    else Error(s, "surface has no area", "add 'area: 2 m^2'");
    if (const Item* v = Find(f, "specular")) Quantity(*v, kDimensionless, &surface.specular);
    if (const Item* v = Find(f, "diffuse")) Quantity(*v, kDimensionless, &surface.diffuse);
    if (const Item* v = Find(f, "drag_coefficient")) Quantity(*v, kDimensionless, &surface.drag_coefficient);
    spec_->surfaces.push_back(surface);
  }
}

// ---------------------------------------------------------------------------------------------
// thermal: thermal deformation of flexible bodies

namespace {

// A thermal model's xi_sun: a list of modal amplitudes (also the editor's parser).
void ReadXiSun(SectionReader* r, const Item& v, Eigen::VectorXd* xi_sun) {
  if (v.IsNull() || !v.node.IsSequence()) {
    r->Error(v, "expected a list of modal amplitudes, got " + DescribeNode(v.node));
    return;
  }
  xi_sun->resize(static_cast<Eigen::Index>(v.node.size()));
  for (size_t k = 0; k < v.node.size(); ++k)
    r->Quantity(r->Child(v.node[k], v.field + "[" + std::to_string(k) + "]"), kDimensionless,
                &(*xi_sun)(static_cast<Eigen::Index>(k)));
}

}  // namespace

void EnvironmentReader::ReadThermal(const Item& item) {
  if (item.IsNull()) return;
  if (!item.node.IsSequence()) {
    Error(item, "expected a list of thermal models, got " + DescribeNode(item.node),
          "write each as an item '- body: ...'");
    return;
  }
  for (size_t i = 0; i < item.node.size(); ++i) {
    const Item t = Child(item.node[i], "thermal[" + std::to_string(i) + "]");
    ThermalSpec thermal;
    thermal.loc = t.loc;
    Fields f;
    if (MapEntries(t, {"body", "model", "sensor", "normal", "xi_sun"}, "a thermal model", &f)) {
      if (const Item* v = Find(f, "model")) {
        std::string law;
        if (Choice(*v, {"sun_angle", "command"}, &law))
          thermal.law = law == "command" ? ThermalSpec::Law::kCommand : ThermalSpec::Law::kSunAngle;
      }
      const bool sun_angle = thermal.law == ThermalSpec::Law::kSunAngle;
      if (const Item* v = Find(f, "body")) {
        if (ExpectScalar(*v, "a body name")) thermal.body = v->node.Scalar();
      } else {
        Error(t, "thermal model has no body", "add 'body: <flexible body>'");
      }
      if (!sun_angle) {
        for (const char* key : {"sensor", "normal", "xi_sun"})
          if (const Item* v = Find(f, key))
            Error(*v, std::string(key) + " belongs to 'model: sun_angle'",
                  "with 'model: command' a controller writes thermal." + thermal.body +
                      ".xi1 .. xiN; remove '" + key + "'");
      } else {
        if (const Item* v = Find(f, "sensor")) {
          if (ExpectScalar(*v, "a sensor name")) thermal.sensor = v->node.Scalar();
        } else {
          Error(t, "thermal model has no sensor", "add 'sensor: <sensor>' (its triad faces the sun)");
        }
        if (const Item* v = Find(f, "normal")) {
          std::string axis;
          if (Choice(*v, {"l", "m", "n"}, &axis)) thermal.normal_axis = axis == "l" ? 0 : axis == "m" ? 1 : 2;
        }
        if (const Item* v = Find(f, "xi_sun")) {
          ReadXiSun(this, *v, &thermal.xi_sun);
        } else {
          Error(t, "thermal model has no xi_sun", "add 'xi_sun: [xi1, xi2, ...]'");
        }
      }
    }
    spec_->thermal.push_back(thermal);
  }
}

// ---------------------------------------------------------------------------------------------
// Writer

void EmitComponents(YAML::Emitter& out, const char* key,
                    const std::array<LoadFunctionSpec, 3>& components) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const LoadFunctionSpec& c : components) EmitTimeFunction(out, c);
  out << YAML::EndSeq;
}

}  // namespace

const std::vector<std::string>& EnvironmentSectionKeys() {
  static const std::vector<std::string> kKeys = {"sensors", "loads", "environment", "wheels",
                                                 "surfaces", "thermal"};
  return kKeys;
}

void ReadEnvironmentSections(const YAML::Node& root, const std::string& path,
                             Diagnostics* diagnostics, const BodyModesByName& body_modes,
                             ModelSpec* spec) {
  if (!root.IsMap()) return;
  EnvironmentReader reader(path, diagnostics, body_modes, spec);
  auto item = [&](const char* key) {
    const YAML::Node node = root[key];
    SourceLoc loc{path, 0, 0};
    // The key's own position is where an empty or non-scalar section is reported.
    for (auto it = root.begin(); it != root.end(); ++it) {
      if (it->first.IsScalar() && it->first.Scalar() == key) {
        const YAML::Mark mark = it->first.Mark();
        if (!mark.is_null()) loc = SourceLoc{path, mark.line + 1, mark.column + 1};
        break;
      }
    }
    return Item{node, loc, key};
  };
  if (root["sensors"].IsDefined()) reader.ReadSensors(item("sensors"));
  if (root["loads"].IsDefined()) reader.ReadLoads(item("loads"));
  if (root["environment"].IsDefined()) reader.ReadEnvironment(item("environment"));
  if (root["wheels"].IsDefined()) reader.ReadWheels(item("wheels"));
  if (root["surfaces"].IsDefined()) reader.ReadSurfaces(item("surfaces"));
  if (root["thermal"].IsDefined()) reader.ReadThermal(item("thermal"));
}

void EmitEnvironmentSections(const ModelSpec& spec, YAML::Emitter* out_ptr) {
  YAML::Emitter& out = *out_ptr;
  if (!spec.sensors.empty()) {
    out << YAML::Key << "sensors" << YAML::Value << YAML::BeginSeq;
    for (const SensorSpec& s : spec.sensors) {
      const HingePointSpec& p = s.point;
      out << YAML::BeginMap;
      out << YAML::Key << "name" << YAML::Value << s.name;
      out << YAML::Key << "body" << YAML::Value << p.body;
      out << YAML::Key << "position" << YAML::Value;
      EmitVector(out, p.position_B);
      if (p.R_BP0 != Eigen::Matrix3d::Identity()) {
        out << YAML::Key << "misalignment" << YAML::Value << YAML::Flow << YAML::BeginMap
            << YAML::Key << "matrix" << YAML::Value;
        EmitMatrix(out, p.R_BP0);
        out << YAML::EndMap;
      }
      if (!s.relative_to.empty()) {
        out << YAML::Key << "relative_to" << YAML::Value << s.relative_to;
        out << YAML::Key << "boresight" << YAML::Value;
        EmitVector(out, s.boresight_R);
      }
      if (s.euler_sequence)
        out << YAML::Key << "euler_sequence" << YAML::Value << YAML::DoubleQuoted
            << kinematics::ToString(*s.euler_sequence);
      EmitModalAttachment(out, p.fe_node, p.modal_translation, p.modal_rotation);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  if (!spec.loads.empty()) {
    out << YAML::Key << "loads" << YAML::Value << YAML::BeginSeq;
    for (const LoadSpec& l : spec.loads) {
      out << YAML::BeginMap;
      out << YAML::Key << "name" << YAML::Value << l.name;
      out << YAML::Key << "sensor" << YAML::Value << l.sensor;
      out << YAML::Key << "frame" << YAML::Value
          << (l.frame == LoadSpec::Frame::kInertial ? "inertial" : "body");
      EmitComponents(out, "force", l.force);
      EmitComponents(out, "torque", l.torque);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  if (!spec.wheels.empty()) {
    out << YAML::Key << "wheels" << YAML::Value << YAML::BeginSeq;
    for (const WheelSpec& w : spec.wheels) {
      const WheelSpec d;  // defaults are not written
      auto emit_if_set = [&](const char* key, double value, double default_value) {
        if (value != default_value) EmitNumber(out, key, value);
      };
      out << YAML::BeginMap;
      out << YAML::Key << "name" << YAML::Value << w.name;
      out << YAML::Key << "sensor" << YAML::Value << w.sensor;
      out << YAML::Key << "spin_axis" << YAML::Value << (w.spin_axis == 0 ? "l" : w.spin_axis == 1 ? "m" : "n");
      EmitNumber(out, "spin_inertia", w.spin_inertia);
      EmitNumber(out, "transverse_inertia", w.transverse_inertia);
      emit_if_set("mass", w.mass, d.mass);
      out << YAML::Key << "inertia_in_body" << YAML::Value << (w.inertia_in_body ? "true" : "false");
      out << YAML::Key << "constant_speed" << YAML::Value << (w.constant_speed ? "true" : "false");
      EmitNumber(out, "initial_speed", w.initial_speed);
      emit_if_set("initial_angle", w.initial_angle, d.initial_angle);
      out << YAML::Key << "torque" << YAML::Value;
      EmitTimeFunction(out, w.torque);
      emit_if_set("max_torque", w.max_torque, d.max_torque);
      emit_if_set("max_speed", w.max_speed, d.max_speed);
      emit_if_set("viscous_friction", w.viscous_friction, d.viscous_friction);
      emit_if_set("coulomb_friction", w.coulomb_friction, d.coulomb_friction);
      emit_if_set("coulomb_speed", w.coulomb_speed, d.coulomb_speed);
      emit_if_set("static_imbalance", w.static_imbalance, d.static_imbalance);
      emit_if_set("dynamic_imbalance", w.dynamic_imbalance, d.dynamic_imbalance);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  if (!spec.surfaces.empty()) {
    out << YAML::Key << "surfaces" << YAML::Value << YAML::BeginSeq;
    for (const SurfaceSpec& sf : spec.surfaces) {
      out << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "name" << YAML::Value << sf.name;
      out << YAML::Key << "sensor" << YAML::Value << sf.sensor;
      out << YAML::Key << "normal" << YAML::Value << (sf.normal_axis == 0 ? "l" : sf.normal_axis == 1 ? "m" : "n");
      EmitNumber(out, "area", sf.area);
      EmitNumber(out, "specular", sf.specular);
      EmitNumber(out, "diffuse", sf.diffuse);
      EmitNumber(out, "drag_coefficient", sf.drag_coefficient);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  if (!spec.thermal.empty()) {
    out << YAML::Key << "thermal" << YAML::Value << YAML::BeginSeq;
    for (const ThermalSpec& th : spec.thermal) {
      out << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "body" << YAML::Value << th.body;
      if (th.law == ThermalSpec::Law::kCommand) {
        out << YAML::Key << "model" << YAML::Value << "command" << YAML::EndMap;
        continue;
      }
      out << YAML::Key << "sensor" << YAML::Value << th.sensor;
      out << YAML::Key << "normal" << YAML::Value << (th.normal_axis == 0 ? "l" : th.normal_axis == 1 ? "m" : "n");
      out << YAML::Key << "xi_sun" << YAML::Value;
      EmitVector(out, th.xi_sun);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  const EnvironmentSpec& env = spec.environment;
  if (env.uniform_gravity_N || env.central_body || env.solar_pressure || env.atmosphere) {
    out << YAML::Key << "environment" << YAML::Value << YAML::BeginMap;
    if (env.uniform_gravity_N) {
      out << YAML::Key << "uniform_gravity" << YAML::Value;
      EmitVector(out, *env.uniform_gravity_N);
    }
    if (env.central_body) {
      const CentralBodySpec& cb = *env.central_body;
      out << YAML::Key << "central_body" << YAML::Value << YAML::BeginMap;
      EmitNumber(out, "mu", cb.mu);
      EmitNumber(out, "radius", cb.radius);
      const OrbitSpec& o = cb.orbit;
      const bool circular = o.type == OrbitSpec::Type::kCircular;
      out << YAML::Key << "orbit" << YAML::Value << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "type" << YAML::Value << (circular ? "circular" : "keplerian");
      if (circular) {
        EmitNumber(out, "radius", o.radius);
      } else {
        EmitNumber(out, "semi_major_axis", o.semi_major_axis);
        EmitNumber(out, "eccentricity", o.eccentricity);
      }
      EmitNumber(out, "inclination", o.inclination);
      EmitNumber(out, "raan", o.raan);
      if (circular) {
        EmitNumber(out, "arg_latitude", o.arg_latitude0);
      } else {
        EmitNumber(out, "arg_periapsis", o.arg_periapsis);
        EmitNumber(out, "true_anomaly", o.true_anomaly0);
      }
      out << YAML::EndMap;
      out << YAML::EndMap;
    }
    if (env.solar_pressure) {
      out << YAML::Key << "solar_pressure" << YAML::Value << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "sun_direction" << YAML::Value;
      EmitVector(out, env.solar_pressure->sun_direction_N);
      EmitNumber(out, "pressure", env.solar_pressure->pressure);
      using Shadow = SolarPressureSpec::Shadow;
      const Shadow shadow = env.solar_pressure->shadow;
      if (shadow != Shadow::kDefault)
        out << YAML::Key << "shadow" << YAML::Value
            << (shadow == Shadow::kNone ? "none" : shadow == Shadow::kCylindrical ? "cylindrical" : "conical");
      EmitNumber(out, "sun_distance", env.solar_pressure->sun_distance);
      out << YAML::EndMap;
    }
    if (env.atmosphere) {
      const AtmosphereSpec& a = *env.atmosphere;
      out << YAML::Key << "atmosphere" << YAML::Value << YAML::Flow << YAML::BeginMap;
      EmitNumber(out, "density", a.density0);
      EmitNumber(out, "reference_altitude", a.reference_altitude);
      EmitNumber(out, "scale_height", a.scale_height);
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
}

bool ParseThermalXiSunText(const std::string& text, Eigen::VectorXd* value, std::string* error,
                           std::string* hint) {
  hint->clear();
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    *error = "YAML syntax error: " + e.msg;
    return false;
  }
  Diagnostics d;
  SectionReader r("", &d);
  Eigen::VectorXd v;
  ReadXiSun(&r, Item{node, SourceLoc{}, "xi_sun"}, &v);
  for (const Diagnostic& x : d.items())
    if (x.severity == Severity::kError) {
      *error = x.message;
      *hint = x.hint;
      return false;
    }
  *value = v;
  return true;
}

}  // namespace flexdyn::io
