// Field tables of a body's flexible data and of its 3-D view shapes (docs/model-format.md
// "Flexible bodies", "geometry").
#include <cmath>

#include "core/io/spec_field_builders.h"
#include "core/io/spec_field_parse.h"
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

bool HasIntegrals(const S& s, int i) {
  return IsFlexible(s, i) && s.bodies[i].flexible->source == FlexibleSpec::Source::kModalIntegrals;
}

bool HasFe(const S& s, int i) {
  return IsFlexible(s, i) && s.bodies[i].flexible->source == FlexibleSpec::Source::kFiniteElement;
}

// N 3x3 blocks stacked into (3 N x 3), as a side file holds them; and back (same count).
Eigen::MatrixXd Stack(const std::vector<Eigen::Matrix3d>& list) {
  Eigen::MatrixXd m(3 * static_cast<Eigen::Index>(list.size()), 3);
  for (size_t k = 0; k < list.size(); ++k) m.block<3, 3>(3 * static_cast<Eigen::Index>(k), 0) = list[k];
  return m;
}

void Unstack(const Eigen::MatrixXd& m, std::vector<Eigen::Matrix3d>* list) {
  if (m.cols() != 3 || m.rows() != 3 * static_cast<Eigen::Index>(list->size())) return;
  for (size_t k = 0; k < list->size(); ++k) (*list)[k] = m.block<3, 3>(3 * static_cast<Eigen::Index>(k), 0);
}

/// A matrix of the flexible data, edited whole in a table; set() keeps the shape (a matrix of
/// another shape is ignored: the mode and node counts are fixed by the other matrices).
FieldDescriptor FlexMatrix(std::string key, std::string label, std::string help,
                           std::function<Eigen::MatrixXd(const FlexibleSpec&)> get,
                           std::function<void(FlexibleSpec*, const Eigen::MatrixXd&)> set,
                           bool (*applies)(const S&, int)) {
  FieldDescriptor f;
  f.key = std::move(key);
  f.label = std::move(label);
  f.kind = FieldKind::kMatrix;
  f.help = std::move(help);
  f.get = [get](const S& s, int i) { return FieldValue(MatrixValue{get(*s.bodies[i].flexible)}); };
  f.set = [get, set](S* s, int i, const FieldValue& v) {
    FlexibleSpec& flex = *s->bodies[i].flexible;
    const Eigen::MatrixXd& m = std::get<MatrixValue>(v).value;
    const Eigen::MatrixXd old = get(flex);
    if (m.rows() == old.rows() && m.cols() == old.cols()) set(&flex, m);
  };
  f.applies = applies;
  return f;
}

/// An FE matrix that can also be loaded from a side file, checked by the reader's code against
/// the body's node and mode counts.
FieldDescriptor FeMatrix(std::string key, std::string label, std::string help,
                         Eigen::MatrixXd FiniteElementSpec::*member,
                         std::function<std::pair<Eigen::Index, Eigen::Index>(const FlexibleSpec&)> shape,
                         std::function<std::string(const FlexibleSpec&)> why) {
  FieldDescriptor f = FlexMatrix(
      std::move(key), std::move(label), std::move(help),
      [member](const FlexibleSpec& x) { return x.fe.*member; },
      [member](FlexibleSpec* x, const Eigen::MatrixXd& m) { x->fe.*member = m; }, HasFe);
  f.load_file = [shape, why](const S& s, int i, const std::string& path, FieldValue* value,
                             std::string* error, std::string* hint) {
    const FlexibleSpec& flex = *s.bodies.at(i).flexible;
    const auto [rows, cols] = shape(flex);
    Eigen::MatrixXd m;
    if (!ReadSideFileMatrix(path, s.source_file, rows, cols, why(flex), &m, error, hint)) return false;
    *value = MatrixValue{m};
    return true;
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

  // modes: [k1, k2, ...]: which mode-shape columns (finite_element) or modes of the given modal
  // integrals were chosen.
  FieldDescriptor numbers = Text("flexible.mode_numbers", "Mode numbers", nullptr,
                                 "the modes chosen by 'modes: [k1, k2, ...]' (empty: the first N)");
  numbers.get = [](const S& s, int i) {
    std::string text;
    for (int k : s.bodies[i].flexible->mode_numbers) text += (text.empty() ? "" : ", ") + std::to_string(k);
    return FieldValue(text.empty() ? text : "[" + text + "]");
  };
  numbers.set = nullptr;  // read-only: the modal matrices hold only the chosen modes
  numbers.applies = IsFlexible;
  fields->push_back(Group(numbers, "flexible"));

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

  // Initial modal state (flexible.initial: {xi, xi_dot}): N numbers, the reader's size check.
  for (const bool rate : {false, true}) {
    FieldDescriptor f = Text(rate ? "flexible.initial.xi_dot" : "flexible.initial.xi",
                             rate ? "xi_dot(0)" : "xi(0)", nullptr,
                             rate ? "initial modal rates [xi_dot1, ...], N values"
                                  : "initial modal coordinates [xi1, ...], N values");
    f.get = [rate](const S& s, int i) {
      const FlexibleSpec& x = *s.bodies[i].flexible;
      return FieldValue(FormatVectorText(rate ? x.xi_dot0 : x.xi0));
    };
    f.set = [rate](S* s, int i, const FieldValue& v) {
      FlexibleSpec& x = *s->bodies[i].flexible;
      Eigen::VectorXd parsed;
      std::string error, hint;
      if (ParseVectorText(std::get<std::string>(v), kDimensionless, x.num_modes, &parsed, &error, &hint))
        (rate ? x.xi_dot0 : x.xi0) = parsed;
    };
    f.parse = [](const S* s, int i, const std::string& text, FieldValue* value, std::string* error,
                 std::string* hint) {
      const bool known = s != nullptr && i >= 0 && i < static_cast<int>(s->bodies.size()) &&
                         s->bodies[i].flexible.has_value();
      Eigen::VectorXd parsed;
      if (!ParseVectorText(text, kDimensionless, known ? s->bodies[i].flexible->num_modes : -1, &parsed,
                           error, hint))
        return false;
      *value = FormatVectorText(parsed);
      return true;
    };
    f.applies = IsFlexible;
    fields->push_back(Group(f, "initial modal state"));
  }

  // The modal data as matrices (a summary in the form, edited whole in a table).
  const std::string integrals = "modal integrals (CR-144020 eqs. II-30 to II-37)";
  fields->push_back(Group(FlexMatrix("flexible.modal_integrals.a", "a (3 x N)", "a_k = integral phi_k dm (II-33)",
                                     [](const FlexibleSpec& x) { return x.integrals.a; },
                                     [](FlexibleSpec* x, const Eigen::MatrixXd& m) { x->integrals.a = m; },
                                     HasIntegrals), integrals));
  fields->push_back(Group(FlexMatrix("flexible.modal_integrals.e", "e (N x N)", "e_jk = integral phi_j . phi_k dm (II-34)",
                                     [](const FlexibleSpec& x) { return x.integrals.e; },
                                     [](FlexibleSpec* x, const Eigen::MatrixXd& m) { x->integrals.e = m; },
                                     HasIntegrals), integrals));
  fields->push_back(Group(FlexMatrix("flexible.modal_integrals.d0", "d0 (3 x N)", "d_k = integral rho0 x phi_k dm (II-36)",
                                     [](const FlexibleSpec& x) { return x.integrals.d0; },
                                     [](FlexibleSpec* x, const Eigen::MatrixXd& m) { x->integrals.d0 = m; },
                                     HasIntegrals), integrals));
  fields->push_back(Group(FlexMatrix("flexible.modal_integrals.b", "b (3N x 3)", "b_j = integral rho0 phi_j^T dm (II-32): N 3x3 blocks stacked",
                                     [](const FlexibleSpec& x) { return Stack(x.integrals.b); },
                                     [](FlexibleSpec* x, const Eigen::MatrixXd& m) { Unstack(m, &x->integrals.b); },
                                     HasIntegrals), integrals));
  fields->push_back(Group(FlexMatrix("flexible.modal_integrals.c", "c (3N^2 x 3)", "c_jk = integral phi_j phi_k^T dm (II-32): N*N 3x3 blocks stacked, [j*N+k]",
                                     [](const FlexibleSpec& x) { return Stack(x.integrals.c); },
                                     [](FlexibleSpec* x, const Eigen::MatrixXd& m) { Unstack(m, &x->integrals.c); },
                                     HasIntegrals), integrals));
  fields->push_back(Group(FlexMatrix("flexible.stiffness", "Stiffness [k] (N x N)", "modal stiffness; omega_k^2 on the diagonal for normal modes",
                                     [](const FlexibleSpec& x) { return x.stiffness; },
                                     [](FlexibleSpec* x, const Eigen::MatrixXd& m) { x->stiffness = m; },
                                     IsFlexible), "modal matrices"));
  fields->push_back(Group(FlexMatrix("flexible.damping.matrix", "Damping [C] (N x N)", "modal damping matrix",
                                     [](const FlexibleSpec& x) { return x.damping; },
                                     [](FlexibleSpec* x, const Eigen::MatrixXd& m) { x->damping = m; },
                                     IsFlexible), "modal matrices"));

  // FE data (finite_element: nodes, mass_matrix, mode_shapes), also from side files.
  const std::string fe = "finite-element data (side files: plain SI numbers, DOFs node by node)";
  auto n = [](const FlexibleSpec& x) { return x.fe.node_positions_B.rows(); };
  fields->push_back(Group(FeMatrix("flexible.finite_element.nodes", "Nodes (n x 3)", "node positions in B, m",
                                   &FiniteElementSpec::node_positions_B,
                                   [n](const FlexibleSpec& x) { return std::make_pair(n(x), Eigen::Index(3)); },
                                   [](const FlexibleSpec&) { return std::string("one row x, y, z per node"); }), fe));
  auto dofs = [n](const FlexibleSpec& x) {
    return "6 DOFs per node, " + std::to_string(n(x)) + " nodes";
  };
  fields->push_back(Group(FeMatrix("flexible.finite_element.mass_matrix", "Mass matrix (6n x 6n)",
                                   "FE mass matrix, lumped or consistent, symmetric",
                                   &FiniteElementSpec::mass_matrix,
                                   [n](const FlexibleSpec& x) { return std::make_pair(6 * n(x), 6 * n(x)); }, dofs), fe));
  fields->push_back(Group(FeMatrix("flexible.finite_element.mode_shapes", "Mode shapes (6n x N)",
                                   "mode shapes, one column per mode (the mode count is kept)",
                                   &FiniteElementSpec::mode_shapes,
                                   [n](const FlexibleSpec& x) {
                                     return std::make_pair(6 * n(x), Eigen::Index(x.num_modes));
                                   },
                                   [dofs](const FlexibleSpec& x) {
                                     return "rows = " + dofs(x) + ", one column per mode";
                                   }), fe));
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
