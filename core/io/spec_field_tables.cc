// Field tables of the editable ModelSpec sections. Keys, units, ranges, defaults and help text
// follow docs/model-format.md (tests/unit/io/spec_fields_test.cc checks every key is documented).
#include <algorithm>
#include <cmath>
#include <functional>
#include <type_traits>

#include <Eigen/Geometry>
#include <cstdio>

#include "core/io/spec_field_builders.h"
#include "core/io/spec_field_parse.h"
#include "core/io/spec_field_tables.h"
#include "core/io/yaml_section.h"
#include "core/kinematics/rotation.h"

namespace flexdyn::io {
namespace {

using namespace fields;

constexpr Dimension kGravParameter{3, 0, -2, 0};
constexpr Dimension kAcceleration{1, 0, -2, 0};

// A function-of-time field (core/io/function_fields.h) read and written whole.
template <typename Spec>
FieldDescriptor Function(std::string key, std::string label, Dimension dimension,
                         std::function<Spec&(ModelSpec&, int)> ref, std::string help) {
  FieldDescriptor f;
  f.key = std::move(key);
  f.label = std::move(label);
  f.kind = std::is_same_v<Spec, TimeFunctionSpec> ? FieldKind::kTimeFunction : FieldKind::kLoadFunction;
  f.dimension = dimension;
  f.help = std::move(help);
  f.get = [ref](const ModelSpec& s, int i) { return FieldValue(ref(const_cast<ModelSpec&>(s), i)); };
  f.set = [ref](ModelSpec* s, int i, const FieldValue& v) { ref(*s, i) = std::get<Spec>(v); };
  return f;
}

}  // namespace

std::vector<FieldDescriptor> MakeModelFields() {
  return {Text("name", "Name", [](ModelSpec& s, int) -> std::string& { return s.name; },
               "model name shown in the GUI and results")};
}

std::vector<FieldDescriptor> MakeSimulationFields() {
  using S = ModelSpec;
  return {
      Min(Quantity("t_end", "End time", kTime, [](S& s, int) -> double& { return s.simulation.t_end; },
                   "end time, > 0"), 0.0, true),
      Min(Quantity("output_step", "Output step", kTime,
                   [](S& s, int) -> double& { return s.simulation.output_step; },
                   "output interval, > 0"), 0.0, true),
      Range(Quantity("rtol", "Relative tolerance", kDimensionless,
                     [](S& s, int) -> double& { return s.simulation.rtol; },
                     "relative tolerance of the integrator, 0 < rtol < 1"), 0.0, 1.0),
      Min(Quantity("atol", "Absolute tolerance", kDimensionless,
                   [](S& s, int) -> double& { return s.simulation.atol; },
                   "absolute tolerance, > 0"), 0.0, true),
      Min(Quantity("max_step", "Largest step", kTime,
                   [](S& s, int) -> double& { return s.simulation.max_step; },
                   "largest internal step, >= 0; 0 = no limit"), 0.0, false),
      Choice("method", "Method", {"bdf", "adams"},
             [](const S& s, int) { return static_cast<int>(s.simulation.method); },
             [](S* s, int, int k) { s->simulation.method = IntegrationMethod(k); },
             "CVODE method: Adams-Moulton (non-stiff) or BDF (stiff, e.g. stiff modes)"),
  };
}

std::vector<FieldDescriptor> MakeEnvironmentFields() {
  using S = ModelSpec;
  std::vector<FieldDescriptor> fields;
  FieldDescriptor has_gravity = Flag(
      "uniform_gravity", "Uniform gravity", [](S& s, int) -> bool& {
        static thread_local bool v;  // presence of the optional, read through get/set below
        v = s.environment.uniform_gravity_N.has_value();
        return v;
      }, "a uniform field g along N");
  has_gravity.set = [](S* s, int, const FieldValue& v) {
    if (!std::get<bool>(v)) s->environment.uniform_gravity_N.reset();
    else if (!s->environment.uniform_gravity_N) s->environment.uniform_gravity_N = Eigen::Vector3d(0, 0, -9.80665);
  };
  fields.push_back(has_gravity);
  FieldDescriptor g = Vector("uniform_gravity.value", "g (in N)", kAcceleration,
                             [](S& s, int) -> Eigen::Vector3d& {
                               static thread_local Eigen::Vector3d none = Eigen::Vector3d::Zero();
                               return s.environment.uniform_gravity_N ? *s.environment.uniform_gravity_N : none;
                             }, "a uniform field g along N");
  g.applies = [](const S& s, int) { return s.environment.uniform_gravity_N.has_value(); };
  fields.push_back(g);

  FieldDescriptor has_central = Flag(
      "central_body", "Central body", [](S& s, int) -> bool& {
        static thread_local bool v;
        v = s.environment.central_body.has_value();
        return v;
      }, "central-body gravity with the gravity-gradient force, torque and modal forces");
  has_central.set = [](S* s, int, const FieldValue& v) {
    if (!std::get<bool>(v)) {
      s->environment.central_body.reset();
    } else if (!s->environment.central_body) {
      s->environment.central_body = CentralBodySpec{};
      s->environment.central_body->orbit.radius = 7.0e6;
    }
  };
  fields.push_back(has_central);
  auto central = [](S& s) -> CentralBodySpec& {
    static thread_local CentralBodySpec none;
    return s.environment.central_body ? *s.environment.central_body : none;
  };
  static CentralBodySpec& (*cb)(S&) = central;
  auto on_central = [](const S& s, int) { return s.environment.central_body.has_value(); };
  std::vector<FieldDescriptor> cbf = {
      Min(Quantity("central_body.mu", "mu", kGravParameter, [](S& s, int) -> double& { return cb(s).mu; },
                   "gravitational parameter G M of the central body"), 0.0, true),
      Min(Quantity("central_body.radius", "Radius", kLength,
                   [](S& s, int) -> double& { return cb(s).radius; },
                   "radius of the central body: its shadow, and the altitude of the atmosphere"), 0.0, true),
      Choice("central_body.orbit.type", "Orbit", {"circular", "keplerian"},
             [](const S& s, int) { return static_cast<int>(cb(const_cast<S&>(s)).orbit.type); },
             [](S* s, int, int k) { cb(*s).orbit.type = OrbitSpec::Type(k); },
             "the reference orbit of the origin of N"),
      Min(Quantity("central_body.orbit.radius", "Orbit radius", kLength,
                   [](S& s, int) -> double& { return cb(s).orbit.radius; },
                   "orbit radius R0 (from the centre of the central body), > 0"), 0.0, true),
      Quantity("central_body.orbit.semi_major_axis", "Semi-major axis", kLength,
               [](S& s, int) -> double& { return cb(s).orbit.semi_major_axis; }, "a > 0"),
      Quantity("central_body.orbit.eccentricity", "Eccentricity", kDimensionless,
               [](S& s, int) -> double& { return cb(s).orbit.eccentricity; },
               "e, 0 <= e < 1 (closed orbits only)"),
      Quantity("central_body.orbit.inclination", "Inclination", kAngle,
               [](S& s, int) -> double& { return cb(s).orbit.inclination; },
               "inclination of the orbit plane to the x-y plane of N"),
      Quantity("central_body.orbit.raan", "RAAN", kAngle, [](S& s, int) -> double& { return cb(s).orbit.raan; },
               "right ascension of the ascending node, from the x axis of N"),
      Quantity("central_body.orbit.arg_latitude", "Argument of latitude", kAngle,
               [](S& s, int) -> double& { return cb(s).orbit.arg_latitude0; },
               "argument of latitude u0 of the origin at t = 0"),
      Quantity("central_body.orbit.arg_periapsis", "Argument of periapsis", kAngle,
               [](S& s, int) -> double& { return cb(s).orbit.arg_periapsis; },
               "argument of periapsis, from the ascending node"),
      Quantity("central_body.orbit.true_anomaly", "True anomaly", kAngle,
               [](S& s, int) -> double& { return cb(s).orbit.true_anomaly0; },
               "true anomaly of the origin at t = 0"),
  };
  // Each orbit type has its own elements (the writer writes only those).
  const std::vector<std::string> circular_only = {"central_body.orbit.radius", "central_body.orbit.arg_latitude"};
  const std::vector<std::string> keplerian_only = {
      "central_body.orbit.semi_major_axis", "central_body.orbit.eccentricity",
      "central_body.orbit.arg_periapsis", "central_body.orbit.true_anomaly"};
  for (FieldDescriptor& f : cbf) {
    f.group = "central body";
    f.applies = on_central;
    for (int type = 0; type < 2; ++type) {
      const auto& only = type == 0 ? circular_only : keplerian_only;
      if (std::find(only.begin(), only.end(), f.key) == only.end()) continue;
      f.applies = [type](const S& s, int) {
        return s.environment.central_body && static_cast<int>(s.environment.central_body->orbit.type) == type;
      };
    }
    fields.push_back(std::move(f));
  }
  AppendEnvironmentForceFields(&fields);
  return fields;
}

std::vector<FieldDescriptor> MakeBodyFields() {
  using S = ModelSpec;
  std::vector<FieldDescriptor> fields = {
      Text("name", "Name", [](S& s, int i) -> std::string& { return s.bodies[i].name; },
           "unique body name"),
      Min(Quantity("mass", "Mass", kMass, [](S& s, int i) -> double& { return s.bodies[i].mass; },
                   "total mass, > 0"), 0.0, true),
      Vector("first_moment", "First moment", kFirstMoment,
             [](S& s, int i) -> Eigen::Vector3d& { return s.bodies[i].first_moment_B; },
             "integral of rho dm over the body, in B (mass times the centre of mass)"),
  };
  const char* keys[6] = {"xx", "yy", "zz", "xy", "xz", "yz"};
  const int rows[6] = {0, 1, 2, 0, 0, 1}, cols[6] = {0, 1, 2, 1, 2, 2};
  for (int k = 0; k < 6; ++k) {
    FieldDescriptor f = Quantity(std::string("inertia.") + keys[k], std::string("J ") + keys[k],
                                 kInertia, nullptr,
                                 "inertia matrix entry about the reference point, in B (off-diagonal "
                                 "entries as they appear in the matrix)");
    const int r = rows[k], c = cols[k];
    f.get = [r, c](const S& s, int i) { return FieldValue(s.bodies[i].inertia_B(r, c)); };
    f.set = [r, c](S* s, int i, const FieldValue& v) {
      s->bodies[i].inertia_B(r, c) = s->bodies[i].inertia_B(c, r) = std::get<double>(v);
      s->bodies[i].mass_properties_given = true;
    };
    if (k < 3) f.min = 0.0;
    fields.push_back(Group(f, "inertia"));
  }
  AppendFlexibleBodyFields(&fields);
  return fields;
}

namespace {

bool IsFeBody(const ModelSpec& spec, const std::string& name) {
  for (const BodySpec& b : spec.bodies)
    if (b.name == name) return b.flexible && b.flexible->source == FlexibleSpec::Source::kFiniteElement;
  return false;
}

std::vector<FieldDescriptor> HingePointFields(const std::string& side) {
  using S = ModelSpec;
  const bool p = side == "p";
  std::vector<FieldDescriptor> fields;
  FieldDescriptor body = NameRef(side + ".body", "Body", SpecSection::kBody, true,
                                 p ? RefFn<std::string>([](S& s, int i) -> std::string& { return s.hinges[i].p.body; })
                                   : RefFn<std::string>([](S& s, int i) -> std::string& { return s.hinges[i].q.body; }),
                                 "a body name or inertial");
  fields.push_back(body);
  fields.push_back(Vector(side + ".position", "Position", kLength,
                          p ? RefFn<Eigen::Vector3d>([](S& s, int i) -> Eigen::Vector3d& { return s.hinges[i].p.position_B; })
                            : RefFn<Eigen::Vector3d>([](S& s, int i) -> Eigen::Vector3d& { return s.hinges[i].q.position_B; }),
                          "undeformed position of the point from the body reference point, in B"));
  fields.push_back(Misalignment(side + ".misalignment",
                                p ? RefFn<Eigen::Matrix3d>([](S& s, int i) -> Eigen::Matrix3d& { return s.hinges[i].p.R_BP0; })
                                  : RefFn<Eigen::Matrix3d>([](S& s, int i) -> Eigen::Matrix3d& { return s.hinges[i].q.R_BP0; })));
  FieldDescriptor fe_node = Quantity(side + ".fe_node", "FE node", kDimensionless, nullptr,
                                     "FE bodies: take h and sigma from that node's mode-shape rows (-1 = none)");
  fe_node.kind = FieldKind::kInteger;
  fe_node.min = -1.0;
  fe_node.get = [p](const S& s, int i) { return FieldValue(double((p ? s.hinges[i].p : s.hinges[i].q).fe_node)); };
  fe_node.set = [p](S* s, int i, const FieldValue& v) {
    (p ? s->hinges[i].p : s->hinges[i].q).fe_node = static_cast<int>(std::get<double>(v));
  };
  fe_node.applies = [p](const S& s, int i) { return IsFeBody(s, (p ? s.hinges[i].p : s.hinges[i].q).body); };
  fields.push_back(fe_node);
  for (FieldDescriptor& f : fields) f.group = side + " point";
  return fields;
}

// A hinge whose attitude is a quaternion (model.cc: three free rotations).
bool HasThreeFreeRotations(const HingeSpec& h) {
  for (int k = 0; k < 3; ++k)
    if (h.coordinates[k].mode != CoordinateMode::kFree) return false;
  return true;
}

Eigen::Vector3d ThetaInitial(const HingeSpec& h) {
  return {h.coordinates[0].initial, h.coordinates[1].initial, h.coordinates[2].initial};
}

// R_PQ at t = 0 as the compiler takes it: initial_attitude if given, else theta1..3 initial.
Eigen::Matrix3d InitialR_PQ(const HingeSpec& h) {
  if (h.initial_quaternion) {
    const Eigen::Vector4d& q = *h.initial_quaternion;  // (w, x, y, z)
    return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  }
  return kinematics::CalcRotationMatrix<double>(h.sequence, ThetaInitial(h));
}

// The quaternion text "[w, x, y, z]" as the reader checks it (model_file.cc
// ReadInitialAttitude: four numbers, a unit quaternion to 1e-6), normalized; "" = not given.
bool ParseQuaternionText(const std::string& text, Eigen::Vector4d* q, std::string* error,
                         std::string* hint) {
  Eigen::VectorXd v;
  if (!ParseVectorText(text, kDimensionless, 4, &v, error, hint)) return false;
  if (std::abs(v.norm() - 1.0) > 1e-6) {
    *error = "quaternion [w, x, y, z] has norm " + FormatNumber(v.norm()) + ", not 1";
    *hint = "give a unit quaternion (to 1e-6; it is normalized)";
    return false;
  }
  *q = v / v.norm();
  return true;
}

// initial_attitude and initial_rates of a hinge with three free rotations (docs/model-format.md
// "Initial attitude"). The quaternion is typed; R_PQ and the angles of the hinge's sequence
// are shown converted (read-only). Setting either replaces theta1..3 initial (rate), so the
// workbench applies these fields as whole-spec edits (undo restores the theta values).
std::vector<FieldDescriptor> InitialAttitudeFields() {
  using S = ModelSpec;
  auto applies = [](const S& s, int i) { return HasThreeFreeRotations(s.hinges[i]); };
  std::vector<FieldDescriptor> fields;
  FieldDescriptor q;
  q.key = "initial_attitude";
  q.label = "Quaternion [w, x, y, z]";
  q.kind = FieldKind::kText;
  q.help = "R_PQ at t = 0 as a unit quaternion [w, x, y, z] (to 1e-6, normalized); replaces "
           "theta1..3 initial. Empty: not given, the start comes from theta1..3 initial";
  q.get = [](const S& s, int i) {
    const HingeSpec& h = s.hinges[i];
    return FieldValue(h.initial_quaternion ? FormatVectorText(*h.initial_quaternion) : std::string());
  };
  q.set = [](S* s, int i, const FieldValue& v) {
    HingeSpec& h = s->hinges[i];
    const std::string& text = std::get<std::string>(v);
    Eigen::Vector4d quaternion;
    std::string error, hint;
    if (text.empty()) {  // back to Euler angles, at the same attitude
      if (!h.initial_quaternion) return;
      const Eigen::Vector3d theta = kinematics::CalcEulerAngles(h.sequence, InitialR_PQ(h));
      for (int k = 0; k < 3; ++k) h.coordinates[k].initial = theta[k];
      h.initial_quaternion.reset();
    } else if (ParseQuaternionText(text, &quaternion, &error, &hint)) {
      h.initial_quaternion = quaternion;
      for (int k = 0; k < 3; ++k) h.coordinates[k].initial = 0.0;
    }
  };
  q.parse = [](const S*, int, const std::string& text, FieldValue* value, std::string* error,
               std::string* hint) {
    if (text.empty()) {
      *value = std::string();
      return true;
    }
    Eigen::Vector4d quaternion;
    if (!ParseQuaternionText(text, &quaternion, error, hint)) return false;
    *value = FormatVectorText(quaternion);
    return true;
  };
  fields.push_back(q);
  FieldDescriptor matrix;
  matrix.key = "initial_attitude.matrix";
  matrix.label = "R_PQ (matrix)";
  matrix.kind = FieldKind::kText;
  matrix.help = "R_PQ at t = 0 (v_P = R_PQ v_Q), from the quaternion or theta1..3 initial; read-only";
  matrix.get = [](const S& s, int i) {
    const Eigen::Matrix3d R = InitialR_PQ(s.hinges[i]);
    std::string text = "[";
    char number[32];
    for (int r = 0; r < 3; ++r) {
      text += r ? ", [" : "[";
      for (int c = 0; c < 3; ++c) {
        std::snprintf(number, sizeof number, "%.6g", std::abs(R(r, c)) < 5e-16 ? 0.0 : R(r, c));
        text += (c ? ", " : "") + std::string(number);
      }
      text += "]";
    }
    return FieldValue(text + "]");
  };
  fields.push_back(matrix);
  FieldDescriptor angles;
  angles.key = "initial_attitude.angles";
  angles.label = "Angles (hinge sequence)";
  angles.kind = FieldKind::kVector3;
  angles.dimension = kAngle;
  angles.help = "R_PQ at t = 0 as angles of the hinge's Euler sequence; read-only";
  angles.get = [](const S& s, int i) {
    const HingeSpec& h = s.hinges[i];
    return FieldValue(kinematics::CalcEulerAngles(h.sequence, InitialR_PQ(h), ThetaInitial(h)));
  };
  fields.push_back(angles);
  FieldDescriptor rates;
  rates.key = "initial_rates";
  rates.label = "Rates w_PQ (along Q)";
  rates.kind = FieldKind::kVector3;
  rates.dimension = kAngularRate;
  rates.help = "w_PQ along Q at t = 0 (the results' w_x .. w_z); replaces theta1..3 rate";
  rates.get = [](const S& s, int i) {
    const HingeSpec& h = s.hinges[i];
    if (h.initial_rates_Q) return FieldValue(*h.initial_rates_Q);
    const Eigen::Vector3d rate(h.coordinates[0].rate, h.coordinates[1].rate, h.coordinates[2].rate);
    return FieldValue(Eigen::Vector3d(kinematics::CalcPi<double>(h.sequence, ThetaInitial(h)) * rate));
  };
  rates.set = [](S* s, int i, const FieldValue& v) {
    HingeSpec& h = s->hinges[i];
    const Eigen::Vector3d& w_PQ_Q = std::get<Eigen::Vector3d>(v);
    for (int k = 0; k < 3; ++k) h.coordinates[k].rate = 0.0;
    if (w_PQ_Q.isZero(0.0)) h.initial_rates_Q.reset();  // the same start; the file stays short
    else h.initial_rates_Q = w_PQ_Q;
  };
  fields.push_back(rates);
  for (FieldDescriptor& f : fields) {
    f.group = "initial attitude (quaternion)";
    f.applies = applies;
  }
  return fields;
}

std::vector<FieldDescriptor> CoordinateFields(int k) {
  using S = ModelSpec;
  const std::string name = kHingeCoordinateNames[k];
  const bool angle = k < 3;
  const Dimension value_dim = angle ? kAngle : kLength;
  const Dimension rate_dim = angle ? kAngularRate : kVelocity;
  const Dimension stiffness_dim = angle ? kRotationalStiffness : kTranslationalStiffness;
  const Dimension damping_dim = angle ? kRotationalDamping : kTranslationalDamping;
  const std::string base = "coordinates." + name + ".";
  auto coord = [k](const S& s, int i) -> const CoordinateSpec& { return s.hinges[i].coordinates[k]; };
  auto number = [&](const std::string& key, const std::string& label, Dimension dim,
                    double CoordinateSpec::*member, const std::string& help) {
    FieldDescriptor f = Quantity(base + key, label, dim, nullptr, help);
    f.get = [k, member](const S& s, int i) { return FieldValue(s.hinges[i].coordinates[k].*member); };
    f.set = [k, member](S* s, int i, const FieldValue& v) {
      s->hinges[i].coordinates[k].*member = std::get<double>(v);
    };
    return f;
  };
  auto spring = [&](const std::string& key, const std::string& label, Dimension dim,
                    double SpringSpec::*member, const std::string& help) {
    FieldDescriptor f = Quantity(base + "spring." + key, label, dim, nullptr, help);
    f.get = [k, member](const S& s, int i) {
      return FieldValue(s.hinges[i].coordinates[k].spring.*member);
    };
    f.set = [k, member](S* s, int i, const FieldValue& v) {
      SpringSpec& sp = s->hinges[i].coordinates[k].spring;
      sp.*member = std::get<double>(v);
      sp.present = sp.stiffness != 0.0 || sp.damping != 0.0 || sp.neutral != 0.0 || !sp.table_x.empty();
    };
    f.applies = [coord](const S& s, int i) { return coord(s, i).mode == CoordinateMode::kFree; };
    return f;
  };
  std::vector<FieldDescriptor> fields = {
      Choice(base + "mode", "Mode", {"free", "locked", "prescribed", "commanded"},
             [k](const S& s, int i) { return static_cast<int>(s.hinges[i].coordinates[k].mode); },
             [k](S* s, int i, int m) { s->hinges[i].coordinates[k].mode = CoordinateMode(m); },
             "free, locked, prescribed (a function of time) or commanded (by a controller)"),
      number("initial", "Initial", value_dim, &CoordinateSpec::initial,
             "free, commanded: initial value; locked: the fixed value"),
      number("rate", "Rate", rate_dim, &CoordinateSpec::rate, "free, commanded: initial rate"),
      spring("stiffness", "Spring stiffness", stiffness_dim, &SpringSpec::stiffness,
             "linear spring on the free coordinate"),
      spring("damping", "Damping", damping_dim, &SpringSpec::damping, "viscous damping"),
      spring("neutral", "Neutral", value_dim, &SpringSpec::neutral, "free length / neutral angle"),
  };
  // On a quaternion hinge given initial_attitude / initial_rates, theta1..3 initial / rate are
  // replaced (the file must not hold both): their rows go.
  fields[1].applies = [coord, k](const S& s, int i) {
    return coord(s, i).mode != CoordinateMode::kPrescribed &&
           !(k < 3 && s.hinges[i].initial_quaternion && HasThreeFreeRotations(s.hinges[i]));
  };
  fields[2].applies = [coord, k](const S& s, int i) {
    const CoordinateMode m = coord(s, i).mode;
    return (m == CoordinateMode::kFree || m == CoordinateMode::kCommanded) &&
           !(k < 3 && s.hinges[i].initial_rates_Q && HasThreeFreeRotations(s.hinges[i]));
  };
  FieldDescriptor prescribed = Function<TimeFunctionSpec>(
      base + "prescribed", "Prescribed", value_dim,
      [k](S& s, int i) -> TimeFunctionSpec& { return s.hinges[i].coordinates[k].prescribed; },
      "prescribed: the coordinate as a function of time (its rate and acceleration follow)");
  prescribed.applies = [coord](const S& s, int i) { return coord(s, i).mode == CoordinateMode::kPrescribed; };
  fields.push_back(prescribed);
  // The servo of a commanded coordinate (docs/model-format.md "Commanded coordinates").
  auto commanded = [&](const std::string& key, const std::string& label, Dimension dim,
                       double CommandedSpec::*member, const std::string& help) {
    FieldDescriptor f = Quantity(base + key, label, dim, nullptr, help);
    f.get = [k, member](const S& s, int i) { return FieldValue(s.hinges[i].coordinates[k].commanded.*member); };
    f.set = [k, member](S* s, int i, const FieldValue& v) {
      s->hinges[i].coordinates[k].commanded.*member = std::get<double>(v);
    };
    f.min = 0.0;
    f.applies = [coord](const S& s, int i) { return coord(s, i).mode == CoordinateMode::kCommanded; };
    return f;
  };
  FieldDescriptor command = Choice(base + "command", "Command", {"rate", "acceleration"},
                                   [k](const S& s, int i) { return static_cast<int>(s.hinges[i].coordinates[k].commanded.kind); },
                                   [k](S* s, int i, int m) { s->hinges[i].coordinates[k].commanded.kind = CommandedSpec::Kind(m); },
                                   "what the controller commands: the rate (through a servo) or the acceleration");
  command.applies = [coord](const S& s, int i) { return coord(s, i).mode == CoordinateMode::kCommanded; };
  fields.push_back(command);
  fields.push_back(commanded("servo_time_constant", "Servo time constant", kTime, &CommandedSpec::servo_time_constant,
                             "time constant of the rate servo"));
  fields.push_back(commanded("rate_limit", "Rate limit", rate_dim, &CommandedSpec::rate_limit,
                             "the rate command is clamped to +-rate_limit; 0 = none"));
  fields.push_back(commanded("acceleration_limit", "Acceleration limit", rate_dim / kTime,
                             &CommandedSpec::acceleration_limit, "the target acceleration is clamped; 0 = none"));
  // The torque/force actuator of a free coordinate (docs/model-format.md "Hinge actuators").
  auto actuator = [&](const std::string& key, const std::string& label, Dimension dim,
                      double ActuatorSpec::*member, const std::string& help) {
    FieldDescriptor f = Quantity(base + "actuator." + key, label, dim, nullptr, help);
    f.get = [k, member](const S& s, int i) {
      return FieldValue(s.hinges[i].coordinates[k].actuator.*member);
    };
    f.set = [k, member](S* s, int i, const FieldValue& v) {
      ActuatorSpec& a = s->hinges[i].coordinates[k].actuator;
      a.*member = std::get<double>(v);
      a.present = a.max != 0.0 || a.slew_rate != 0.0;
    };
    f.min = 0.0;
    f.applies = [coord](const S& s, int i) { return coord(s, i).mode == CoordinateMode::kFree; };
    return f;
  };
  const Dimension force_dim = angle ? kTorque : kForce;
  fields.push_back(actuator(angle ? "max_torque" : "max_force", angle ? "Max torque" : "Max force",
                            force_dim, &ActuatorSpec::max,
                            "the controller command hinge.<h>." + name + (angle ? ".torque" : ".force") +
                                " is clamped to +-max; 0 = none" +
                                (angle ? " (three free rotations: w_x, w_y, w_z.torque along Q "
                                         "for theta1, 2, 3)"
                                       : "")));
  fields.push_back(actuator("slew_rate", "Slew rate", force_dim / kTime, &ActuatorSpec::slew_rate,
                            "rate limit of the applied torque/force (a first-order actuator state); "
                            "0 = none"));
  FieldDescriptor tau = actuator("time_constant", "Actuator time constant", kTime,
                                 &ActuatorSpec::time_constant,
                                 "with a slew rate: time constant of the applied torque's tracking");
  tau.min = 0.0;
  tau.min_exclusive = true;
  tau.set = [k](S* s, int i, const FieldValue& v) {
    s->hinges[i].coordinates[k].actuator.time_constant = std::get<double>(v);
  };
  tau.applies = [coord](const S& s, int i) {
    return coord(s, i).mode == CoordinateMode::kFree && coord(s, i).actuator.slew_rate > 0.0;
  };
  fields.push_back(tau);
  for (FieldDescriptor& f : fields) f.group = name;
  return fields;
}

}  // namespace

std::vector<FieldDescriptor> MakeHingeFields() {
  using S = ModelSpec;
  std::vector<FieldDescriptor> fields = {
      Text("name", "Name", [](S& s, int i) -> std::string& { return s.hinges[i].name; },
           "unique hinge name"),
      Choice("sequence", "Euler sequence", SequenceNames(),
             [](const S& s, int i) { return static_cast<int>(s.hinges[i].sequence) - 1; },
             [](S* s, int i, int k) { s->hinges[i].sequence = kinematics::EulerSequence(k + 1); },
             "Euler sequence of the rotation coordinates"),
  };
  FieldDescriptor type;
  type.key = "type";
  type.label = "Type";
  type.kind = FieldKind::kChoice;
  type.choices = HingeTypeNames();
  type.help = "shorthand that sets the coordinate modes";
  type.get = [](const S& s, int i) { return FieldValue(HingeTypeName(s.hinges[i])); };
  type.set = [](S* s, int i, const FieldValue& v) {
    SetHingeType(&s->hinges[i], std::get<std::string>(v));
  };
  fields.push_back(type);
  for (FieldDescriptor& f : InitialAttitudeFields()) fields.push_back(std::move(f));
  for (const char* side : {"p", "q"})
    for (FieldDescriptor& f : HingePointFields(side)) fields.push_back(std::move(f));
  for (int k = 0; k < 6; ++k)
    for (FieldDescriptor& f : CoordinateFields(k)) fields.push_back(std::move(f));
  return fields;
}

std::vector<FieldDescriptor> MakeSensorFields() {
  using S = ModelSpec;
  std::vector<FieldDescriptor> fields = {
      Text("name", "Name", [](S& s, int i) -> std::string& { return s.sensors[i].name; },
           "unique sensor name (used in column names and by loads)"),
      NameRef("body", "Body", SpecSection::kBody, false,
              [](S& s, int i) -> std::string& { return s.sensors[i].point.body; }, "a body (not inertial)"),
      Vector("position", "Position", kLength,
             [](S& s, int i) -> Eigen::Vector3d& { return s.sensors[i].point.position_B; },
             "undeformed position of the point from the body reference point, in B"),
      Misalignment("misalignment", [](S& s, int i) -> Eigen::Matrix3d& { return s.sensors[i].point.R_BP0; }),
  };
  AppendSensorPointFields(&fields);
  return fields;
}

std::vector<FieldDescriptor> MakeWheelFields() {
  using S = ModelSpec;
  using W = WheelSpec;
  auto num = [](const std::string& key, const std::string& label, Dimension dim, double W::*m,
                const std::string& help) {
    FieldDescriptor f = Quantity(key, label, dim, nullptr, help);
    f.get = [m](const S& s, int i) { return FieldValue(s.wheels[i].*m); };
    f.set = [m](S* s, int i, const FieldValue& v) { s->wheels[i].*m = std::get<double>(v); };
    f.min = 0.0;
    return f;
  };
  auto flag = [](const std::string& key, const std::string& label, bool W::*m, const std::string& help) {
    FieldDescriptor f = Flag(key, label, nullptr, help);
    f.get = [m](const S& s, int i) { return FieldValue(s.wheels[i].*m); };
    f.set = [m](S* s, int i, const FieldValue& v) { s->wheels[i].*m = std::get<bool>(v); };
    return f;
  };
  std::vector<FieldDescriptor> fields = {
      Text("name", "Name", [](S& s, int i) -> std::string& { return s.wheels[i].name; },
           "unique wheel name (names states and result columns)"),
      NameRef("sensor", "Sensor", SpecSection::kSensor, false,
              [](S& s, int i) -> std::string& { return s.wheels[i].sensor; },
              "the sensor point the wheel sits at"),
      Choice("spin_axis", "Spin axis", {"l", "m", "n"},
             [](const S& s, int i) { return s.wheels[i].spin_axis; },
             [](S* s, int i, int k) { s->wheels[i].spin_axis = k; }, "spin axis along the sensor triad"),
      num("spin_inertia", "Spin inertia", kInertia, &W::spin_inertia, "J_s, about the spin axis, > 0"),
      num("transverse_inertia", "Transverse inertia", kInertia, &W::transverse_inertia,
          "J_T, about any axis through the rotor centre perpendicular to the spin axis"),
      num("mass", "Mass", kMass, &W::mass, "rotor mass (used with inertia_in_body: false)"),
      flag("inertia_in_body", "Inertia in body", &W::inertia_in_body,
           "true: the body's mass properties already include the locked wheel"),
      flag("constant_speed", "Constant speed", &W::constant_speed,
           "true: the spin rate stays at initial_speed (a gyroscopic wheel)"),
      num("initial_speed", "Initial speed", kAngularRate, &W::initial_speed,
          "spin rate at t = 0, relative to the sensor triad"),
      num("initial_angle", "Initial angle", kAngle, &W::initial_angle, "rotor angle at t = 0"),
      Function<LoadFunctionSpec>(
          "torque", "Motor torque", kTorque,
          [](S& s, int i) -> LoadFunctionSpec& { return s.wheels[i].torque; },
          "motor torque on the rotor about the spin axis (the body receives the reaction): a "
          "value or a function of time as for loads"),
      num("max_torque", "Torque limit", kTorque, &W::max_torque, "the motor torque is clipped; 0 = none"),
      num("max_speed", "Speed limit", kAngularRate, &W::max_speed,
          "the motor stops pushing the wheel faster; 0 = none"),
      num("viscous_friction", "Viscous friction", kRotationalDamping, &W::viscous_friction,
          "bearing friction c theta_dot"),
      num("coulomb_friction", "Coulomb friction", kTorque, &W::coulomb_friction,
          "bearing friction T_c tanh(theta_dot / coulomb_speed)"),
      num("coulomb_speed", "Coulomb speed", kAngularRate, &W::coulomb_speed,
          "smoothing speed of the Coulomb friction sign"),
      num("static_imbalance", "Static imbalance", kFirstMoment, &W::static_imbalance,
          "U_s: a radial force U_s theta_dot^2 at the point"),
      num("dynamic_imbalance", "Dynamic imbalance", kInertia, &W::dynamic_imbalance,
          "U_d: a transverse torque U_d theta_dot^2"),
  };
  fields[3].min_exclusive = true;  // spin_inertia > 0
  fields[8].min.reset();           // initial_speed has a sign
  fields[9].min.reset();
  return fields;
}

// The loads section (docs/model-format.md "loads"): a force and a torque at a sensor point,
// each component a value or a function of time.
std::vector<FieldDescriptor> MakeLoadFields() {
  using S = ModelSpec;
  std::vector<FieldDescriptor> fields = {
      Text("name", "Name", [](S& s, int i) -> std::string& { return s.loads[i].name; },
           "unique load name"),
      NameRef("sensor", "Sensor", SpecSection::kSensor, false,
              [](S& s, int i) -> std::string& { return s.loads[i].sensor; },
              "the sensor point the load acts at"),
      Choice("frame", "Frame", {"body", "inertial"},
             [](const S& s, int i) { return static_cast<int>(s.loads[i].frame); },
             [](S* s, int i, int k) { s->loads[i].frame = LoadSpec::Frame(k); },
             "body: the components are along the sensor triad S (they turn with the body and its "
             "elastic rotation at the point); inertial: along N"),
  };
  static const char* kAxes[3] = {"x", "y", "z"};
  for (const bool force : {true, false}) {
    const std::string key = force ? "force" : "torque";
    for (int c = 0; c < 3; ++c) {
      FieldDescriptor f = Function<LoadFunctionSpec>(
          key + "[" + kAxes[c] + "]", kAxes[c], force ? kForce : kTorque,
          [force, c](S& s, int i) -> LoadFunctionSpec& {
            return force ? s.loads[i].force[c] : s.loads[i].torque[c];
          },
          std::string(force ? "force, N" : "torque (a pure couple), N m") + ", component " +
              kAxes[c] + " in the load's frame: a value or a function of time");
      fields.push_back(Group(f, key));
    }
  }
  return fields;
}

}  // namespace flexdyn::io
