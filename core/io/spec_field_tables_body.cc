// Field tables of a body's flexible data and of its 3-D view shapes (docs/model-format.md
// "Flexible bodies", "geometry").
#include <cmath>

#include "core/io/spec_field_builders.h"
#include "core/io/spec_field_tables.h"

namespace flexdyn::io {
namespace {

using namespace fields;
using S = ModelSpec;

bool IsFlexible(const S& s, int i) { return s.bodies[i].flexible.has_value(); }

bool HasNormalModes(const S& s, int i) {
  if (!IsFlexible(s, i)) return false;
  const Eigen::MatrixXd& k = s.bodies[i].flexible->stiffness;
  return k.rows() > 0 && k.isDiagonal(0.0) && k.diagonal().minCoeff() > 0.0;
}

GeometrySpec& Shape(S& s, int flat) {
  const auto [body, shape] = GeometryShapeOf(s, flat);
  return s.bodies.at(body).geometry.at(shape);
}

const GeometrySpec& Shape(const S& s, int flat) { return Shape(const_cast<S&>(s), flat); }

/// A geometry field that applies to the listed shape types only.
FieldDescriptor For(FieldDescriptor f, std::vector<GeometrySpec::Type> types) {
  f.applies = [types](const S& s, int i) {
    for (GeometrySpec::Type t : types)
      if (Shape(s, i).type == t) return true;
    return false;
  };
  return f;
}

}  // namespace

void AppendFlexibleBodyFields(std::vector<FieldDescriptor>* fields) {
  FieldDescriptor modes = Quantity("flexible.modes", "Modes", kDimensionless, nullptr,
                                   "N, the number of modes (from the matrices)");
  modes.kind = FieldKind::kInteger;
  modes.get = [](const S& s, int i) { return FieldValue(double(s.bodies[i].flexible->num_modes)); };
  modes.set = nullptr;  // read-only: the modal matrices fix it
  modes.applies = IsFlexible;
  fields->push_back(Group(modes, "flexible"));

  // The file's damping: {ratios: [...]}, one ratio for every mode: [C] = diag(2 zeta omega_k)
  // (normal modes with unit modal mass, as the reader converts ratios).
  FieldDescriptor zeta = Quantity("flexible.damping", "Damping ratio (all modes)", kDimensionless,
                                  nullptr, "modal damping [C] = diag(2 zeta omega_k): the ratio of every mode");
  zeta.min = 0.0;
  zeta.get = [](const S& s, int i) {
    const FlexibleSpec& f = *s.bodies[i].flexible;
    if (f.damping.rows() == 0) return FieldValue(0.0);
    return FieldValue(f.damping(0, 0) / (2.0 * std::sqrt(f.stiffness(0, 0))));
  };
  zeta.set = [](S* s, int i, const FieldValue& v) {
    FlexibleSpec& f = *s->bodies[i].flexible;
    f.damping = (2.0 * std::get<double>(v) * f.stiffness.diagonal().cwiseSqrt()).asDiagonal();
  };
  zeta.applies = HasNormalModes;
  fields->push_back(Group(zeta, "flexible"));

  FieldDescriptor stiffening = Flag("flexible.geometric_stiffness", "Geometric stiffening", nullptr,
                                    "load-dependent stiffness from the FE beam elements (from_fe)");
  stiffening.get = [](const S& s, int i) {
    return FieldValue(s.bodies[i].flexible->geometric_stiffness.present);
  };
  stiffening.set = [](S* s, int i, const FieldValue& v) {
    GeometricStiffnessSpec& g = s->bodies[i].flexible->geometric_stiffness;
    g.present = std::get<bool>(v);
    g.from_fe = g.present;
    g.cases.clear();
  };
  stiffening.applies = [](const S& s, int i) {
    return IsFlexible(s, i) && s.bodies[i].flexible->source == FlexibleSpec::Source::kFiniteElement &&
           !s.bodies[i].flexible->fe.beam_elements.empty();
  };
  fields->push_back(Group(stiffening, "flexible"));
}

std::vector<FieldDescriptor> MakeGeometryFields() {
  using T = GeometrySpec::Type;
  std::vector<FieldDescriptor> fields;
  fields.push_back(Choice("type", "Shape", {"box", "cylinder", "sphere", "cone", "mesh", "fe_mesh"},
                          [](const S& s, int i) { return static_cast<int>(Shape(s, i).type); },
                          [](S* s, int i, int k) { Shape(*s, i).type = T(k); },
                          "box, cylinder, sphere, cone, mesh (STL/OBJ file) or fe_mesh (the FE nodes)"));
  fields.push_back(For(Vector("size", "Size", kLength,
                              [](S& s, int i) -> Eigen::Vector3d& { return Shape(s, i).size; },
                              "box edge lengths along the shape's x, y, z"),
                       {T::kBox}));
  fields.push_back(For(Min(Quantity("radius", "Radius", kLength,
                                    [](S& s, int i) -> double& { return Shape(s, i).radius; },
                                    "cylinder, sphere, cone radius, > 0"), 0.0, true),
                       {T::kCylinder, T::kSphere, T::kCone}));
  fields.push_back(For(Min(Quantity("length", "Length", kLength,
                                    [](S& s, int i) -> double& { return Shape(s, i).length; },
                                    "cylinder, cone length along the axis, > 0"), 0.0, true),
                       {T::kCylinder, T::kCone}));
  fields.push_back(For(Choice("axis", "Axis", {"x", "y", "z"},
                              [](const S& s, int i) { return Shape(s, i).axis; },
                              [](S* s, int i, int k) { Shape(*s, i).axis = k; },
                              "cylinder, cone: the axis of the shape frame"),
                       {T::kCylinder, T::kCone}));
  fields.push_back(For(Text("file", "Mesh file", [](S& s, int i) -> std::string& { return Shape(s, i).mesh_file; },
                            "STL or OBJ file, relative to the model file"),
                       {T::kMesh}));
  fields.push_back(For(Min(Quantity("scale", "Scale", kLength,
                                    [](S& s, int i) -> double& { return Shape(s, i).mesh_scale; },
                                    "metres per file unit (1 mm for a file in mm)"), 0.0, true),
                       {T::kMesh}));
  const std::vector<T> placed = {T::kBox, T::kCylinder, T::kSphere, T::kCone, T::kMesh};
  fields.push_back(For(Vector("position", "Position", kLength,
                              [](S& s, int i) -> Eigen::Vector3d& { return Shape(s, i).position_B; },
                              "origin of the shape frame in B"),
                       placed));
  fields.push_back(For(Misalignment("orientation", [](S& s, int i) -> Eigen::Matrix3d& { return Shape(s, i).R_BG; }),
                       placed));
  FieldDescriptor color = Vector("color", "Colour (r, g, b)", kDimensionless, nullptr,
                                 "red, green, blue in [0, 1]");
  color.get = [](const S& s, int i) {
    return FieldValue(Shape(s, i).color.value_or(Eigen::Vector3d(0.7, 0.7, 0.7)));
  };
  color.set = [](S* s, int i, const FieldValue& v) {
    Shape(*s, i).color = std::get<Eigen::Vector3d>(v).cwiseMax(0.0).cwiseMin(1.0);
  };
  fields.push_back(color);
  fields.push_back(Range(Quantity("opacity", "Opacity", kDimensionless,
                                  [](S& s, int i) -> double& { return Shape(s, i).opacity; },
                                  "0 = invisible, 1 = opaque"), 0.0, 1.0));
  return fields;
}

}  // namespace flexdyn::io
