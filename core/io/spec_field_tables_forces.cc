// Field tables of `force_elements:` (docs/model-format.md "force_elements"): the property panel
// of a point-to-point spring or a bushing.
#include "core/io/spec_field_builders.h"
#include "core/io/spec_field_tables.h"

namespace flexdyn::io {
namespace {

using namespace fields;
using S = ModelSpec;
using F = ForceElementSpec;

bool IsSpring(const S& s, int i) { return s.force_elements[i].type == F::Type::kSpring; }
bool IsBushing(const S& s, int i) { return !IsSpring(s, i); }

std::vector<FieldDescriptor> PointFields(bool from) {
  const std::string side = from ? "from" : "to";
  std::vector<FieldDescriptor> fields;
  fields.push_back(NameRef(side + ".body", "Body", SpecSection::kBody, true,
                           from ? RefFn<std::string>([](S& s, int i) -> std::string& { return s.force_elements[i].from.body; })
                                : RefFn<std::string>([](S& s, int i) -> std::string& { return s.force_elements[i].to.body; }),
                           "a body name or inertial"));
  fields.push_back(Vector(side + ".position", "Position", kLength,
                          from ? RefFn<Eigen::Vector3d>([](S& s, int i) -> Eigen::Vector3d& { return s.force_elements[i].from.position_B; })
                               : RefFn<Eigen::Vector3d>([](S& s, int i) -> Eigen::Vector3d& { return s.force_elements[i].to.position_B; }),
                          "position of the point from the body reference point, in B"));
  FieldDescriptor orientation =
      Misalignment(side + ".orientation",
                   from ? RefFn<Eigen::Matrix3d>([](S& s, int i) -> Eigen::Matrix3d& { return s.force_elements[i].from.R_BP0; })
                        : RefFn<Eigen::Matrix3d>([](S& s, int i) -> Eigen::Matrix3d& { return s.force_elements[i].to.R_BP0; }));
  orientation.label = "Orientation (123)";
  orientation.applies = IsBushing;
  fields.push_back(orientation);
  for (FieldDescriptor& f : fields) f.group = side + " point";
  return fields;
}

FieldDescriptor SpringNumber(const std::string& key, const std::string& label, Dimension dim,
                             double F::*member, const std::string& help, bool non_negative) {
  FieldDescriptor f = Quantity(key, label, dim, nullptr, help);
  f.get = [member](const S& s, int i) { return FieldValue(s.force_elements[i].*member); };
  f.set = [member](S* s, int i, const FieldValue& v) { s->force_elements[i].*member = std::get<double>(v); };
  if (non_negative) f.min = 0.0;
  f.applies = IsSpring;
  f.group = "spring";
  return f;
}

FieldDescriptor BushingMatrix(const std::string& key, const std::string& label,
                              Eigen::Matrix<double, 6, 6> F::*member, const std::string& help) {
  FieldDescriptor f;
  f.key = key;
  f.label = label;
  f.kind = FieldKind::kMatrix;
  f.help = help;
  f.get = [member](const S& s, int i) {
    return FieldValue(MatrixValue{Eigen::MatrixXd(s.force_elements[i].*member)});
  };
  f.set = [member](S* s, int i, const FieldValue& v) {
    const Eigen::MatrixXd& m = std::get<MatrixValue>(v).value;
    if (m.rows() == 6 && m.cols() == 6) s->force_elements[i].*member = m;
  };
  f.applies = IsBushing;
  f.group = "bushing";
  return f;
}

}  // namespace

std::vector<FieldDescriptor> MakeForceElementFields() {
  std::vector<FieldDescriptor> fields = {
      Text("name", "Name", [](S& s, int i) -> std::string& { return s.force_elements[i].name; },
           "unique force element name"),
      Choice("type", "Type", {"spring", "bushing"},
             [](const S& s, int i) { return static_cast<int>(s.force_elements[i].type); },
             [](S* s, int i, int k) { s->force_elements[i].type = F::Type(k); },
             "spring: point-to-point spring-damper or tether; bushing: 6 x 6 stiffness and damping "
             "between two triads"),
  };
  for (bool from : {true, false})
    for (FieldDescriptor& f : PointFields(from)) fields.push_back(f);
  fields.push_back(SpringNumber("stiffness", "Stiffness", kTranslationalStiffness, &F::stiffness,
                                "k of T = preload + k (l - l0) + c l_dot (ignored with a table)", true));
  fields.push_back(SpringNumber("damping", "Damping", kTranslationalDamping, &F::damping,
                                "c on the length rate", true));
  fields.push_back(SpringNumber("free_length", "Free length", kLength, &F::free_length,
                                "l0: no elastic tension (with a table: the zero of the energy)", true));
  fields.push_back(SpringNumber("preload", "Preload", kForce, &F::preload,
                                "tension added at every length", false));
  FieldDescriptor tension_only = Flag("tension_only", "Tension only",
                                      [](S& s, int i) -> bool& { return s.force_elements[i].tension_only; },
                                      "a tether: no force when slack");
  tension_only.applies = IsSpring;
  tension_only.group = "spring";
  fields.push_back(tension_only);
  fields.push_back(BushingMatrix("stiffness", "Stiffness (6 x 6)", &F::stiffness6,
                                 "K on [rx, ry, rz, x, y, z] of the to triad relative to from, along "
                                 "from; symmetric; N m/rad, N/m"));
  fields.push_back(BushingMatrix("damping", "Damping (6 x 6)", &F::damping6,
                                 "C on the relative rates [w; d_dot]; N m s/rad, N s/m"));
  return fields;
}

}  // namespace flexdyn::io
