// Field tables of the environmental forces (docs/model-format.md "environment", "surfaces") and
// of the sensors' relative-measurement and FE fields ("sensors").
#include "core/io/spec_field_builders.h"
#include "core/io/spec_field_tables.h"

namespace flexdyn::io {
namespace {

using namespace fields;
using S = ModelSpec;

/// An optional section shown as a check box: get = present, set = create with defaults / remove.
template <typename T>
FieldDescriptor Presence(std::string key, std::string label, std::optional<T> EnvironmentSpec::*member,
                         std::string help) {
  FieldDescriptor f = Flag(std::move(key), std::move(label), nullptr, std::move(help));
  f.get = [member](const S& s, int) { return FieldValue((s.environment.*member).has_value()); };
  f.set = [member](S* s, int, const FieldValue& v) {
    if (!std::get<bool>(v)) (s->environment.*member).reset();
    else if (!(s->environment.*member)) (s->environment.*member) = T{};
  };
  return f;
}

SolarPressureSpec& Solar(S& s) { return *s.environment.solar_pressure; }
AtmosphereSpec& Atmosphere(S& s) { return *s.environment.atmosphere; }

}  // namespace

void AppendEnvironmentForceFields(std::vector<FieldDescriptor>* fields) {
  auto solar = [](FieldDescriptor f) {
    f.group = "solar pressure";
    f.applies = [](const S& s, int) { return s.environment.solar_pressure.has_value(); };
    return f;
  };
  auto air = [](FieldDescriptor f) {
    f.group = "atmosphere";
    f.applies = [](const S& s, int) { return s.environment.atmosphere.has_value(); };
    return f;
  };
  fields->push_back(Presence("solar_pressure", "Solar pressure", &EnvironmentSpec::solar_pressure,
                             "solar radiation pressure on the model's surfaces"));
  fields->push_back(solar(Vector("solar_pressure.sun_direction", "Sun direction (N)", kDimensionless,
                                 [](S& s, int) -> Eigen::Vector3d& { return Solar(s).sun_direction_N; },
                                 "direction from the central body toward the sun, in N (any length)")));
  fields->push_back(solar(Min(Quantity("solar_pressure.pressure", "Pressure", kForce / kLength.Pow(2),
                                       [](S& s, int) -> double& { return Solar(s).pressure; },
                                       "solar flux / c (1 AU)"), 0.0, false)));
  fields->push_back(solar(Choice("solar_pressure.shadow", "Shadow", {"default", "none", "cylindrical", "conical"},
                                 [](const S& s, int) { return static_cast<int>(s.environment.solar_pressure->shadow); },
                                 [](S* s, int, int k) { Solar(*s).shadow = SolarPressureSpec::Shadow(k); },
                                 "eclipses by the central body (default: conical with a central body)")));
  fields->push_back(solar(Min(Quantity("solar_pressure.sun_distance", "Sun distance", kLength,
                                       [](S& s, int) -> double& { return Solar(s).sun_distance; },
                                       "distance of the sun from the central body"), 0.0, true)));
  fields->push_back(Presence("atmosphere", "Atmosphere", &EnvironmentSpec::atmosphere,
                             "an exponential atmosphere for aerodynamic drag on the surfaces"));
  fields->push_back(air(Min(Quantity("atmosphere.density", "Density", kMass / kLength.Pow(3),
                                     [](S& s, int) -> double& { return Atmosphere(s).density0; },
                                     "density rho0 at reference_altitude"), 0.0, false)));
  fields->push_back(air(Quantity("atmosphere.reference_altitude", "Reference altitude", kLength,
                                 [](S& s, int) -> double& { return Atmosphere(s).reference_altitude; }, "h0")));
  fields->push_back(air(Min(Quantity("atmosphere.scale_height", "Scale height", kLength,
                                     [](S& s, int) -> double& { return Atmosphere(s).scale_height; },
                                     "H of rho = rho0 exp(-(h - h0)/H); 0: constant rho0"), 0.0, false)));
}

void AppendSensorPointFields(std::vector<FieldDescriptor>* fields) {
  FieldDescriptor relative = NameRef("relative_to", "Relative to", SpecSection::kSensor, false,
                                     [](S& s, int i) -> std::string& { return s.sensors[i].relative_to; },
                                     "a reference sensor R: adds line of sight, range, relative attitude");
  relative.choices_include_none = true;
  fields->push_back(relative);
  FieldDescriptor boresight = Vector("boresight", "Boresight (in R)", kDimensionless,
                                     [](S& s, int i) -> Eigen::Vector3d& { return s.sensors[i].boresight_R; },
                                     "with relative_to: R's pointing axis, for pointing_error");
  boresight.applies = [](const S& s, int i) { return !s.sensors[i].relative_to.empty(); };
  fields->push_back(boresight);
  std::vector<std::string> sequences = {"none"};
  for (const std::string& name : SequenceNames()) sequences.push_back(name);
  fields->push_back(Choice("euler_sequence", "Euler angles", sequences,
                           [](const S& s, int i) {
                             const auto& q = s.sensors[i].euler_sequence;
                             return q ? static_cast<int>(*q) : 0;
                           },
                           [](S* s, int i, int k) {
                             if (k == 0) s->sensors[i].euler_sequence.reset();
                             else s->sensors[i].euler_sequence = kinematics::EulerSequence(k);
                           },
                           "adds the columns theta1..3: the Euler angles of R_NS in that sequence"));
}

std::vector<FieldDescriptor> MakeSurfaceFields() {
  using F = SurfaceSpec;
  auto num = [](const std::string& key, const std::string& label, Dimension dim, double F::*m,
                const std::string& help) {
    FieldDescriptor f = Quantity(key, label, dim, nullptr, help);
    f.get = [m](const S& s, int i) { return FieldValue(s.surfaces[i].*m); };
    f.set = [m](S* s, int i, const FieldValue& v) { s->surfaces[i].*m = std::get<double>(v); };
    f.min = 0.0;
    return f;
  };
  std::vector<FieldDescriptor> fields = {
      Text("name", "Name", [](S& s, int i) -> std::string& { return s.surfaces[i].name; }, "unique surface name"),
      NameRef("sensor", "Sensor", SpecSection::kSensor, false,
              [](S& s, int i) -> std::string& { return s.surfaces[i].sensor; }, "the plate's centre of pressure"),
      Choice("normal", "Normal", {"l", "m", "n"}, [](const S& s, int i) { return s.surfaces[i].normal_axis; },
             [](S* s, int i, int k) { s->surfaces[i].normal_axis = k; },
             "the axis of the sensor triad that is the outward normal"),
      num("area", "Area", kLength.Pow(2), &F::area, "plate area, > 0"),
      num("specular", "Specular", kDimensionless, &F::specular, "reflectivity rho_s"),
      num("diffuse", "Diffuse", kDimensionless, &F::diffuse, "reflectivity rho_d (absorbed 1 - rho_s - rho_d)"),
      num("drag_coefficient", "Drag coefficient", kDimensionless, &F::drag_coefficient, "C_D"),
  };
  fields[3].min_exclusive = true;
  fields[4].max = fields[5].max = 1.0;
  return fields;
}

}  // namespace flexdyn::io
