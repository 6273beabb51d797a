// Reader and writer of the model-file section `force_elements:` (docs/model-format.md
// "force_elements"), on the shared checked reads of core/io/yaml_section.h.
#include "core/io/model_file_forces.h"

#include <cmath>
#include <map>

#include "core/io/units.h"
#include "core/io/yaml_section.h"

namespace flexdyn::io {
namespace {

constexpr const char* kSection = "force_elements";

struct BodyInfo {
  int index = -1;
  int num_nodes = 0;
  int num_modes = 0;
  bool flexible = false;
  bool finite_element = false;
};

class ForceElementReader : public SectionReader {
 public:
  ForceElementReader(const std::string& file, Diagnostics* diagnostics,
                     const BodyModesByName& body_modes, const ModelSpec& spec)
      : SectionReader(file, diagnostics), spec_(spec), body_modes_(body_modes) {
    for (size_t i = 0; i < spec.bodies.size(); ++i) {
      const BodySpec& b = spec.bodies[i];
      BodyInfo info;
      info.index = static_cast<int>(i);
      if (b.flexible) {
        info.flexible = true;
        info.num_modes = b.flexible->num_modes;
      }
      if (b.flexible && b.flexible->source == FlexibleSpec::Source::kFiniteElement) {
        info.finite_element = true;
        info.num_nodes = static_cast<int>(b.flexible->fe.node_positions_B.rows());
      }
      bodies_[b.name] = info;
      body_names_.push_back(b.name);
    }
  }

  void ReadSection(const Item& item, std::vector<ForceElementSpec>* elements);

 private:
  void ReadElement(const Item& item, ForceElementSpec* element);
  void ReadPoint(const Item& item, HingePointSpec* point);
  bool Table(const Item& item, std::vector<double>* x, std::vector<double>* y);
  bool Matrix6(const Item& item, const std::string& what, Eigen::Matrix<double, 6, 6>* value);

  const ModelSpec& spec_;
  const BodyModesByName& body_modes_;  // modes lists: 3 x N or 3 x every mode (ModalColumns)
  std::map<std::string, BodyInfo> bodies_;
  std::vector<std::string> body_names_;
  std::map<std::string, int> name_lines_;
};

void ForceElementReader::ReadSection(const Item& item, std::vector<ForceElementSpec>* elements) {
  if (item.IsNull()) return;
  if (!item.node.IsSequence()) {
    Error(item, "expected a list of force elements, got " + DescribeNode(item.node),
          "write each element as an item '- name: ...'");
    return;
  }
  for (size_t i = 0; i < item.node.size(); ++i) {
    ForceElementSpec element;
    ReadElement(Child(item.node[i], std::string(kSection) + "[" + std::to_string(i) + "]"),
                &element);
    elements->push_back(std::move(element));
  }
}

void ForceElementReader::ReadElement(const Item& raw_item, ForceElementSpec* e) {
  Item item = raw_item;
  e->loc = item.loc;
  if (!item.node.IsMap()) {
    Error(item, "expected a force element (a map with name, type, from, to, ...), got " +
                    DescribeNode(item.node));
    return;
  }
  const YAML::Node name_node = item.node["name"];
  if (name_node.IsDefined() && name_node.IsScalar() && IsValidName(name_node.Scalar()))
    item.field = std::string(kSection) + "[" + name_node.Scalar() + "]";
  Fields f;
  if (!MapEntries(item,
                  {"name", "type", "from", "to", "stiffness", "damping", "free_length", "preload",
                   "table", "tension_only"},
                  "a force element", &f))
    return;
  if (const Item* name = Find(f, "name")) {
    if (Name(*name, "force element", &e->name)) {
      auto [it, inserted] = name_lines_.emplace(e->name, name->loc.line);
      if (!inserted)
        Error(*name, "duplicate force element name " + Quote(e->name) + " (first used at line " +
                         std::to_string(it->second) + ")",
              "give every force element a different name");
    }
  } else {
    Error(item, "force element has no name", "add 'name: <element name>'");
  }
  std::string type = "spring";
  if (const Item* t = Find(f, "type")) Choice(*t, {"spring", "bushing"}, &type);
  e->type = type == "bushing" ? ForceElementSpec::Type::kBushing : ForceElementSpec::Type::kSpring;
  for (const char* key : {"from", "to"}) {
    HingePointSpec* point = std::string(key) == "from" ? &e->from : &e->to;
    if (const Item* p = Find(f, key)) {
      ReadPoint(*p, point);
    } else {
      Error(item, std::string("force element has no '") + key + "' point",
            std::string("add '") + key + ": {body: <body or inertial>, position: [x, y, z]}'");
    }
  }
  const Item* stiffness = Find(f, "stiffness");
  const Item* damping = Find(f, "damping");
  if (e->type == ForceElementSpec::Type::kBushing) {
    for (const char* key : {"free_length", "preload", "table", "tension_only"})
      if (const Item* x = Find(f, key))
        Error(*x, std::string(key) + " belongs to a spring, not a bushing",
              "a bushing has stiffness and damping (6 x 6 matrices or 6 diagonal values)");
    if (stiffness != nullptr) Matrix6(*stiffness, "stiffness", &e->stiffness6);
    if (damping != nullptr) Matrix6(*damping, "damping", &e->damping6);
    if (stiffness == nullptr && damping == nullptr)
      Warning(item, "a bushing without stiffness or damping has no effect");
    return;
  }
  const Item* table = Find(f, "table");
  if (stiffness != nullptr && table != nullptr)
    Error(*table, "give either stiffness (linear spring) or table (tabulated), not both");
  if (stiffness != nullptr && Quantity(*stiffness, kTranslationalStiffness, &e->stiffness) &&
      e->stiffness < 0.0)
    Error(*stiffness, "stiffness must not be negative");
  if (damping != nullptr && Quantity(*damping, kTranslationalDamping, &e->damping) &&
      e->damping < 0.0)
    Error(*damping, "damping must not be negative", "negative damping adds energy");
  if (const Item* l0 = Find(f, "free_length")) {
    if (Quantity(*l0, kLength, &e->free_length) && e->free_length < 0.0)
      Error(*l0, "free_length must not be negative");
  } else if (table == nullptr && stiffness != nullptr) {
    Error(item, "a linear spring needs free_length", "add 'free_length: <m>'");
  }
  if (const Item* p = Find(f, "preload")) Quantity(*p, kForce, &e->preload);
  if (table != nullptr) Table(*table, &e->table_length, &e->table_tension);
  if (const Item* t = Find(f, "tension_only")) Boolean(*t, &e->tension_only);
}

void ForceElementReader::ReadPoint(const Item& item, HingePointSpec* point) {
  point->loc = item.loc;
  Fields f;
  if (!MapEntries(item,
                  {"body", "position", "orientation", "fe_node", "modal_translation",
                   "modal_rotation"},
                  "a force element point", &f))
    return;
  const BodyInfo* info = nullptr;
  if (const Item* body = Find(f, "body")) {
    if (ExpectScalar(*body, "a body name or 'inertial'")) {
      point->body = body->node.Scalar();
      auto it = bodies_.find(point->body);
      if (it != bodies_.end()) {
        info = &it->second;
      } else if (point->body != kInertialBodyName) {
        const std::string guess = ClosestMatch(point->body, body_names_);
        Error(*body, "unknown body " + Quote(point->body),
              guess.empty() ? "known bodies: " + ListWords(body_names_) + ", inertial"
                            : "did you mean '" + guess + "'?");
      }
    }
  } else {
    Error(item, "point has no body", "add 'body: <body name>' or 'body: inertial'");
  }
  const Item* position = Find(f, "position");
  if (position != nullptr) FixedVector(*position, kLength, 3, point->position_B.data());
  if (const Item* o = Find(f, "orientation")) Rotation(*o, "orientation", &point->R_BP0);
  const Item* fe_node = Find(f, "fe_node");
  const Item* translation = Find(f, "modal_translation");
  const Item* rotation = Find(f, "modal_rotation");
  // On a flexible body whose modes were read: 3 x N, or with a modes list also 3 x every mode
  // (the listed columns taken), as hinge points (docs/model-format.md "modes"). Elsewhere the
  // sizes are checked by Compile().
  auto matrix = [&](const Item& m, Eigen::MatrixXd* value) {
    if (info != nullptr && info->flexible && info->num_modes > 0) {
      BodyModes modes;
      if (auto it = body_modes_.find(point->body); it != body_modes_.end()) modes = it->second;
      modes.num_modes = info->num_modes;
      ModalColumns(m, point->body, modes, value);
      return;
    }
    std::string origin;
    auto element = [this](const Item& x, double* v) { return Quantity(x, kDimensionless, v); };
    SectionReader::Matrix(m, element, value, &origin);
  };
  if (translation != nullptr) matrix(*translation, &point->modal_translation);
  if (rotation != nullptr) matrix(*rotation, &point->modal_rotation);
  if (fe_node == nullptr) return;
  if (translation != nullptr || rotation != nullptr) {
    Error(*fe_node, "give either fe_node or modal_translation/modal_rotation, not both");
    return;
  }
  if (info == nullptr || !info->finite_element) {
    Error(*fe_node, "fe_node needs a point on a finite_element body");
    return;
  }
  if (!Integer(*fe_node, &point->fe_node)) return;
  if (point->fe_node < 0 || point->fe_node >= info->num_nodes) {
    Error(*fe_node, "fe_node " + std::to_string(point->fe_node) + " is not a node of " +
                        Quote(point->body) + " (0 to " + std::to_string(info->num_nodes - 1) + ")",
          "node indices are 0-based rows of 'nodes'");
    point->fe_node = -1;
    return;
  }
  if (position == nullptr)
    point->position_B =
        spec_.bodies[info->index].flexible->fe.node_positions_B.row(point->fe_node).transpose();
}

bool ForceElementReader::Table(const Item& item, std::vector<double>* x, std::vector<double>* y) {
  if (item.IsNull() || !item.node.IsSequence() || item.node.size() < 2) {
    Error(item, "expected a table of at least 2 rows [length, tension], got " +
                    DescribeNode(item.node),
          "write [[0.1 m, 0], [0.2 m, 50 N], ...]");
    return false;
  }
  std::vector<double> xs, ys;
  bool ok = true;
  for (size_t i = 0; i < item.node.size(); ++i) {
    const Item row = Child(item.node[i], item.field + "[" + std::to_string(i) + "]");
    if (!row.node.IsSequence() || row.node.size() != 2) {
      Error(row, "expected a pair [length, tension], got " + DescribeNode(row.node));
      ok = false;
      continue;
    }
    double l = 0.0, t = 0.0;
    ok = Quantity(Child(row.node[0], row.field + "[0]"), kLength, &l) && ok;
    ok = Quantity(Child(row.node[1], row.field + "[1]"), kForce, &t) && ok;
    if (!xs.empty() && !(l > xs.back())) {
      Error(row, "table lengths must increase strictly", "sort the rows by length");
      ok = false;
    }
    xs.push_back(l);
    ys.push_back(t);
  }
  if (!ok) return false;
  *x = xs;
  *y = ys;
  return true;
}

bool ForceElementReader::Matrix6(const Item& item, const std::string& what,
                                 Eigen::Matrix<double, 6, 6>* value) {
  Eigen::MatrixXd m;
  std::string origin;
  auto element = [this](const Item& x, double* v) { return Quantity(x, kDimensionless, v); };
  // Six plain numbers: the diagonal.
  if (item.node.IsSequence() && item.node.size() == 6 && item.node[0].IsScalar()) {
    Eigen::Matrix<double, 6, 1> d;
    if (!FixedVector(item, kDimensionless, 6, d.data())) return false;
    *value = d.asDiagonal();
    return true;
  }
  if (!SectionReader::Matrix(item, element, &m, &origin)) return false;
  if (m.rows() != 6 || m.cols() != 6) {
    Error(item, what + " is " + std::to_string(m.rows()) + " x " + std::to_string(m.cols()) +
                    origin + ", expected 6 x 6 (rows and columns rx, ry, rz, x, y, z)",
          "give a 6 x 6 matrix or the 6 diagonal values");
    return false;
  }
  *value = m;
  return true;
}

void EmitPoint(YAML::Emitter& out, const char* key, const HingePointSpec& p) {
  out << YAML::Key << key << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "body" << YAML::Value << p.body;
  out << YAML::Key << "position" << YAML::Value;
  EmitVector(out, p.position_B);
  if (!p.R_BP0.isIdentity(0.0)) {
    out << YAML::Key << "orientation" << YAML::Value << YAML::BeginMap << YAML::Key << "matrix"
        << YAML::Value;
    EmitMatrix(out, p.R_BP0);
    out << YAML::EndMap;
  }
  EmitModalAttachment(out, p.fe_node, p.modal_translation, p.modal_rotation);
  out << YAML::EndMap;
}

}  // namespace

const std::vector<std::string>& ForceElementSectionKeys() {
  static const std::vector<std::string> kKeys = {kSection};
  return kKeys;
}

void ReadForceElementSection(const YAML::Node& root, const std::string& path,
                             Diagnostics* diagnostics, const BodyModesByName& body_modes,
                             ModelSpec* spec) {
  const YAML::Node node = static_cast<const YAML::Node&>(root)[kSection];
  if (!node.IsDefined()) return;
  ForceElementReader reader(path, diagnostics, body_modes, *spec);
  reader.ReadSection(reader.Child(node, kSection), &spec->force_elements);
}

void EmitForceElementSection(const ModelSpec& spec, YAML::Emitter* out_ptr) {
  if (spec.force_elements.empty()) return;
  YAML::Emitter& out = *out_ptr;
  out << YAML::Key << kSection << YAML::Value << YAML::BeginSeq;
  for (const ForceElementSpec& e : spec.force_elements) {
    out << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << e.name;
    const bool bushing = e.type == ForceElementSpec::Type::kBushing;
    out << YAML::Key << "type" << YAML::Value << (bushing ? "bushing" : "spring");
    EmitPoint(out, "from", e.from);
    EmitPoint(out, "to", e.to);
    if (bushing) {
      out << YAML::Key << "stiffness" << YAML::Value;
      EmitMatrix(out, e.stiffness6);
      out << YAML::Key << "damping" << YAML::Value;
      EmitMatrix(out, e.damping6);
    } else {
      if (e.table_length.empty()) {
        EmitNumber(out, "stiffness", e.stiffness);
        EmitNumber(out, "free_length", e.free_length);
      } else {
        out << YAML::Key << "table" << YAML::Value;
        EmitTable(out, e.table_length, e.table_tension);
        if (e.free_length != 0.0) EmitNumber(out, "free_length", e.free_length);
      }
      EmitNumber(out, "damping", e.damping);
      if (e.preload != 0.0) EmitNumber(out, "preload", e.preload);
      if (e.tension_only) out << YAML::Key << "tension_only" << YAML::Value << true;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

}  // namespace flexdyn::io
