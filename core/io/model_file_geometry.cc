// Reader and writer of the display-only model-file parts `bodies[i].geometry` and `layout:`
// (docs/model-format.md "geometry", "layout"), on the shared checked reads of
// core/io/yaml_section.h.
#include "core/io/model_file_geometry.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "core/io/matrix_file.h"
#include "core/io/units.h"

namespace flexdyn::io {
namespace {

using Type = GeometrySpec::Type;

struct TypeInfo {
  Type type;
  const char* name;
  std::vector<std::string> keys;  // besides `type`
};

const std::vector<TypeInfo>& Types() {
  static const std::vector<TypeInfo> kTypes = {
      {Type::kBox, "box", {"size", "position", "orientation", "color", "opacity"}},
      {Type::kCylinder,
       "cylinder",
       {"radius", "length", "axis", "position", "orientation", "color", "opacity"}},
      {Type::kSphere, "sphere", {"radius", "position", "orientation", "color", "opacity"}},
      {Type::kCone,
       "cone",
       {"radius", "length", "axis", "position", "orientation", "color", "opacity"}},
      {Type::kMesh, "mesh", {"file", "scale", "position", "orientation", "color", "opacity"}},
      {Type::kFeMesh, "fe_mesh", {"triangles", "color", "opacity"}},
  };
  return kTypes;
}

const TypeInfo& InfoOf(Type type) {
  for (const TypeInfo& t : Types())
    if (t.type == type) return t;
  return Types().front();
}

const char* const kAxisNames[3] = {"x", "y", "z"};

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// "#rrggbb" -> components in [0, 1]; false if `text` is not of that form.
bool ParseHexColor(const std::string& text, Eigen::Vector3d* rgb) {
  if (text.size() != 7 || text[0] != '#') return false;
  for (int k = 0; k < 3; ++k) {
    int value = 0;
    for (int j = 0; j < 2; ++j) {
      const unsigned char raw = static_cast<unsigned char>(text[1 + 2 * k + j]);
      const char c = static_cast<char>(std::tolower(raw));
      int digit = 0;
      if (c >= '0' && c <= '9') digit = c - '0';
      else if (c >= 'a' && c <= 'f') digit = 10 + (c - 'a');
      else return false;
      value = 16 * value + digit;
    }
    (*rgb)(k) = value / 255.0;
  }
  return true;
}

// The "#rrggbb" text of `rgb` if every component is exactly k / 255, else "".
std::string HexColor(const Eigen::Vector3d& rgb) {
  static const char kDigits[] = "0123456789abcdef";
  std::string text = "#";
  for (int k = 0; k < 3; ++k) {
    const double scaled = std::round(rgb(k) * 255.0);
    if (!(scaled >= 0.0 && scaled <= 255.0) || scaled / 255.0 != rgb(k)) return "";
    const int value = static_cast<int>(scaled);
    text += kDigits[value / 16];
    text += kDigits[value % 16];
  }
  return text;
}

class GeometryReader : public SectionReader {
 public:
  using SectionReader::SectionReader;

  void ReadShape(const Item& item, const BodySpec& body, GeometrySpec* shape);
  void ReadLayout(const Item& item, const ModelSpec& spec, LayoutSpec* layout);

 private:
  bool Positive(const Item& item, const Dimension& dimension, const std::string& what,
                double* value);
  void ReadColor(const Item& item, GeometrySpec* shape);
  void ReadMeshFile(const Item& item, GeometrySpec* shape);
  void ReadTriangles(const Item& item, const BodySpec& body, GeometrySpec* shape);
};

bool GeometryReader::Positive(const Item& item, const Dimension& dimension,
                              const std::string& what, double* value) {
  double x = 0.0;
  if (!Quantity(item, dimension, &x)) return false;
  if (!(x > 0.0)) {
    Error(item, what + " must be positive, got " + Quote(item.node.Scalar()),
          "give a value > 0");
    return false;
  }
  *value = x;
  return true;
}

void GeometryReader::ReadShape(const Item& item, const BodySpec& body, GeometrySpec* shape) {
  shape->loc = item.loc;
  if (!item.node.IsMap()) {
    Error(item, "expected a shape (a map with type, ...), got " + DescribeNode(item.node),
          "write e.g. '- {type: box, size: [1, 1, 1]}'");
    return;
  }
  std::vector<std::string> all = {"type"};
  for (const TypeInfo& t : Types())
    for (const std::string& key : t.keys)
      if (std::find(all.begin(), all.end(), key) == all.end()) all.push_back(key);
  Fields f;
  std::vector<std::string> order;
  if (!MapEntries(item, all, "a geometry shape", &f, &order)) return;
  std::vector<std::string> type_names;
  for (const TypeInfo& t : Types()) type_names.push_back(t.name);
  const Item* type = Find(f, "type");
  if (type == nullptr) {
    Error(item, "shape has no type", "add 'type:' " + ListWords(type_names));
    return;
  }
  if (!ExpectScalar(*type, "a shape type")) return;
  const TypeInfo* info = nullptr;
  for (const TypeInfo& t : Types())
    if (type->node.Scalar() == t.name) info = &t;
  if (info == nullptr) {
    const std::string guess = ClosestMatch(type->node.Scalar(), type_names);
    Error(*type, "unknown geometry type " + Quote(type->node.Scalar()) + "; expected one of " +
                     ListWords(type_names),
          guess.empty() ? "" : "did you mean '" + guess + "'?");
    return;
  }
  shape->type = info->type;
  const std::string kind = info->name;
  for (const std::string& key : order) {
    if (key == "type" || std::find(info->keys.begin(), info->keys.end(), key) != info->keys.end())
      continue;
    Error(*Find(f, key), "key '" + key + "' is not used by type " + kind,
          "keys of " + kind + ": " + ListWords(info->keys));
  }
  auto require = [&](const char* key) {
    if (Find(f, key)) return true;
    Error(item, "type " + kind + " needs '" + key + "'", "keys of " + kind + ": " +
                                                             ListWords(info->keys));
    return false;
  };
  auto used = [&](const char* key) -> const Item* {
    const Item* v = Find(f, key);
    if (v == nullptr) return nullptr;
    return std::find(info->keys.begin(), info->keys.end(), key) != info->keys.end() ? v : nullptr;
  };

  if (shape->type == Type::kBox && require("size")) {
    const Item& size = *Find(f, "size");
    if (FixedVector(size, kLength, 3, shape->size.data())) {
      for (int k = 0; k < 3; ++k) {
        if (shape->size(k) > 0.0) continue;
        const Item element = Child(size.node[static_cast<size_t>(k)],
                                   size.field + "[" + std::to_string(k) + "]");
        Error(element, "box size must be positive, got " + Quote(element.node.Scalar()),
              "give the edge lengths lx, ly, lz along the shape's x, y, z, each > 0");
      }
    }
  }
  if (shape->type == Type::kCylinder || shape->type == Type::kSphere ||
      shape->type == Type::kCone) {
    if (require("radius")) Positive(*Find(f, "radius"), kLength, "radius", &shape->radius);
  }
  if (shape->type == Type::kCylinder || shape->type == Type::kCone) {
    if (require("length")) Positive(*Find(f, "length"), kLength, "length", &shape->length);
    if (const Item* axis = used("axis")) {
      std::string name;
      if (Choice(*axis, {"x", "y", "z"}, &name)) shape->axis = name[0] - 'x';
    }
  }
  if (shape->type == Type::kMesh) {
    if (require("file")) ReadMeshFile(*Find(f, "file"), shape);
    if (const Item* scale = used("scale"))
      Positive(*scale, kLength, "scale", &shape->mesh_scale);
  }
  const bool fe_body =
      body.flexible && body.flexible->source == FlexibleSpec::Source::kFiniteElement;
  if (shape->type == Type::kFeMesh && !fe_body) {
    Error(*type, "type fe_mesh needs a finite_element body; " + Quote(body.name) + " is " +
                     (body.flexible ? "given by modal_integrals" : "rigid"),
          "draw the body with box, cylinder, sphere, cone or mesh shapes");
  }
  if (const Item* triangles = used("triangles")) ReadTriangles(*triangles, body, shape);
  if (const Item* position = used("position"))
    FixedVector(*position, kLength, 3, shape->position_B.data());
  if (const Item* orientation = used("orientation"))
    Rotation(*orientation, "orientation", &shape->R_BG);
  if (const Item* color = used("color")) ReadColor(*color, shape);
  if (const Item* opacity = used("opacity")) {
    double x = 0.0;
    if (Quantity(*opacity, kDimensionless, &x)) {
      if (x < 0.0 || x > 1.0) {
        Error(*opacity, "opacity must be between 0 and 1, got " + Quote(opacity->node.Scalar()),
              "0 is invisible, 1 is opaque");
      } else {
        shape->opacity = x;
      }
    }
  }
}

void GeometryReader::ReadColor(const Item& item, GeometrySpec* shape) {
  const std::string hint =
      "write [red, green, blue] with each in 0..1, or \"#rrggbb\" in quotes (an unquoted # "
      "starts a YAML comment)";
  if (item.IsNull()) {
    Error(item, "value missing: expected a colour", hint);
    return;
  }
  if (item.node.IsScalar()) {
    Eigen::Vector3d rgb;
    if (!ParseHexColor(item.node.Scalar(), &rgb)) {
      Error(item, "expected a colour [r, g, b] or \"#rrggbb\", got " + Quote(item.node.Scalar()),
            hint);
      return;
    }
    shape->color = rgb;
    return;
  }
  Eigen::Vector3d rgb;
  if (!FixedVector(item, kDimensionless, 3, rgb.data())) return;
  bool ok = true;
  for (int k = 0; k < 3; ++k) {
    if (rgb(k) >= 0.0 && rgb(k) <= 1.0) continue;
    const Item element =
        Child(item.node[static_cast<size_t>(k)], item.field + "[" + std::to_string(k) + "]");
    Error(element, "colour component must be between 0 and 1, got " + Quote(element.node.Scalar()),
          hint);
    ok = false;
  }
  if (ok) shape->color = rgb;
}

void GeometryReader::ReadMeshFile(const Item& item, GeometrySpec* shape) {
  if (!ExpectScalar(item, "a mesh file name (.stl or .obj)")) return;
  const std::string file = item.node.Scalar();
  const std::string extension = Lower(std::filesystem::path(file).extension().string());
  if (extension != ".stl" && extension != ".obj") {
    Error(item, "mesh file " + Quote(file) + " is not an STL or OBJ file",
          "give a file ending in .stl or .obj");
    return;
  }
  std::error_code ec;
  std::string resolved = ResolveSidePath(file, file_);
  if (const std::filesystem::path absolute = std::filesystem::absolute(resolved, ec); !ec)
    resolved = absolute.lexically_normal().string();
  const std::filesystem::file_status status = std::filesystem::status(resolved, ec);
  if (!std::filesystem::exists(status)) {
    // Full paths, not Quote()'s shortened form: the message must name the file.
    Error(item, "mesh file '" + file + "' not found (looked for '" + resolved + "')",
          "a relative mesh path is relative to the directory of the model file");
    return;
  }
  if (!std::filesystem::is_regular_file(status)) {
    Error(item, "mesh file '" + resolved + "' is not a regular file");
    return;
  }
  shape->mesh_file = file;
}

void GeometryReader::ReadTriangles(const Item& item, const BodySpec& body, GeometrySpec* shape) {
  const bool fe_body =
      body.flexible && body.flexible->source == FlexibleSpec::Source::kFiniteElement;
  if (!fe_body) {
    Error(item, "triangles need a finite_element body; " + Quote(body.name) + " has no FE nodes",
          "triangles are 0-based node triples of a finite_element body's 'nodes'");
    return;
  }
  const int num_nodes = static_cast<int>(body.flexible->fe.node_positions_B.rows());
  // Inline entries are read as integers at their own location; side-file values are checked
  // after reading.
  auto element = [this](const Item& e, double* x) {
    int k = 0;
    if (!Integer(e, &k)) return false;
    *x = k;
    return true;
  };
  Eigen::MatrixXd m;
  std::string origin;
  if (!Matrix(item, element, &m, &origin)) return;
  if (m.size() == 0) return;
  if (m.cols() != 3) {
    Error(item, "triangles have " + std::to_string(m.cols()) + " entries per row" + origin +
                    ", expected 3",
          "give one [node_a, node_b, node_c] triple per triangle");
    return;
  }
  const bool inline_list = item.node.IsSequence();
  const std::string nodes_hint =
      num_nodes > 0 ? "node indices are 0-based rows of 'nodes', here 0 to " +
                          std::to_string(num_nodes - 1)
                    : "node indices are 0-based rows of 'nodes'";
  bool ok = true;
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    const std::string row_field = item.field + "[" + std::to_string(r) + "]";
    const Item row = inline_list ? Child(item.node[static_cast<size_t>(r)], row_field)
                                 : Item{item.node, item.loc, item.field};
    bool row_ok = true;
    for (Eigen::Index c = 0; c < 3; ++c) {
      const double x = m(r, c);
      const bool integral = x == std::floor(x);
      if (integral && x >= 0 && (num_nodes <= 0 || x < num_nodes)) continue;
      const Item where = inline_list ? Child(row.node[static_cast<size_t>(c)],
                                             row_field + "[" + std::to_string(c) + "]")
                                     : row;
      Error(where, "triangle " + std::to_string(r) + ": " + FormatNumber(x) + origin +
                       " is not a node of " + Quote(body.name),
            nodes_hint);
      row_ok = false;
    }
    if (row_ok && (m(r, 0) == m(r, 1) || m(r, 1) == m(r, 2) || m(r, 0) == m(r, 2))) {
      Error(row, "triangle " + std::to_string(r) + " [" + FormatNumber(m(r, 0)) + ", " +
                     FormatNumber(m(r, 1)) + ", " + FormatNumber(m(r, 2)) + "]" + origin +
                     " does not join three different nodes");
      row_ok = false;
    }
    ok = ok && row_ok;
  }
  if (!ok) return;
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    shape->triangles.push_back(
        {static_cast<int>(m(r, 0)), static_cast<int>(m(r, 1)), static_cast<int>(m(r, 2))});
}

void GeometryReader::ReadLayout(const Item& item, const ModelSpec& spec, LayoutSpec* layout) {
  layout->loc = item.loc;
  Fields f;
  if (!MapEntries(item, {"nodes"}, "layout", &f)) return;
  const Item* nodes = Find(f, "nodes");
  if (nodes == nullptr) return;
  Fields entries;
  std::vector<std::string> order;
  if (!MapEntries(*nodes, {}, "layout nodes (a map of node name: [x, y])", &entries, &order))
    return;
  std::vector<std::string> names;
  for (const BodySpec& b : spec.bodies) names.push_back(b.name);
  names.push_back(kInertialBodyName);
  for (const std::string& name : order) {
    const Item& entry = entries.at(name);
    Eigen::Vector2d xy;
    if (!FixedVector(entry, kDimensionless, 2, xy.data())) continue;
    layout->node_positions[name] = xy;
    if (std::find(names.begin(), names.end(), name) != names.end()) continue;
    const std::string guess = ClosestMatch(name, names);
    Warning(entry, "layout of unknown node " + Quote(name) +
                       ": it is neither a body nor 'inertial' (kept, but not drawn)",
            guess.empty() ? "known nodes: " + ListWords(names) : "did you mean '" + guess + "'?");
  }
}

}  // namespace

const std::vector<std::string>& GeometrySectionKeys() {
  static const std::vector<std::string> kKeys = {"layout"};
  return kKeys;
}

void ReadBodyGeometry(const Item& item, const BodySpec& body, const std::string& path,
                      Diagnostics* diagnostics, std::vector<GeometrySpec>* geometry) {
  if (item.IsNull()) return;
  GeometryReader reader(path, diagnostics);
  if (!item.node.IsSequence()) {
    reader.Error(item, "expected a list of shapes, got " + DescribeNode(item.node),
                 "write each shape as an item '- {type: box, size: [1, 1, 1]}'");
    return;
  }
  for (size_t i = 0; i < item.node.size(); ++i) {
    GeometrySpec shape;
    reader.ReadShape(reader.Child(item.node[i], item.field + "[" + std::to_string(i) + "]"), body,
                     &shape);
    geometry->push_back(std::move(shape));
  }
}

void ReadLayoutSection(const Item& item, const ModelSpec& spec, const std::string& path,
                       Diagnostics* diagnostics, LayoutSpec* layout) {
  GeometryReader reader(path, diagnostics);
  reader.ReadLayout(item, spec, layout);
}

void EmitBodyGeometry(const std::vector<GeometrySpec>& geometry,
                      const std::function<std::string(const std::string&)>& mesh_path,
                      YAML::Emitter* out_ptr) {
  if (geometry.empty()) return;
  YAML::Emitter& out = *out_ptr;
  out << YAML::Key << "geometry" << YAML::Value << YAML::BeginSeq;
  for (const GeometrySpec& g : geometry) {
    const bool block = g.R_BG != Eigen::Matrix3d::Identity() || !g.triangles.empty();
    out << (block ? YAML::Block : YAML::Flow) << YAML::BeginMap;
    out << YAML::Key << "type" << YAML::Value << InfoOf(g.type).name;
    switch (g.type) {
      case Type::kBox:
        out << YAML::Key << "size" << YAML::Value;
        EmitVector(out, g.size);
        break;
      case Type::kSphere:
        EmitNumber(out, "radius", g.radius);
        break;
      case Type::kCylinder:
      case Type::kCone:
        EmitNumber(out, "radius", g.radius);
        EmitNumber(out, "length", g.length);
        out << YAML::Key << "axis" << YAML::Value << kAxisNames[std::clamp(g.axis, 0, 2)];
        break;
      case Type::kMesh:
        out << YAML::Key << "file" << YAML::Value
            << (mesh_path ? mesh_path(g.mesh_file) : g.mesh_file);
        if (g.mesh_scale != 1.0) EmitNumber(out, "scale", g.mesh_scale);
        break;
      case Type::kFeMesh:
        if (!g.triangles.empty()) {
          out << YAML::Key << "triangles" << YAML::Value << YAML::Flow << YAML::BeginSeq;
          for (const std::array<int, 3>& t : g.triangles)
            out << YAML::Flow << YAML::BeginSeq << t[0] << t[1] << t[2] << YAML::EndSeq;
          out << YAML::EndSeq;
        }
        break;
    }
    if (g.type != Type::kFeMesh) {
      if (!g.position_B.isZero(0.0)) {
        out << YAML::Key << "position" << YAML::Value;
        EmitVector(out, g.position_B);
      }
      if (g.R_BG != Eigen::Matrix3d::Identity()) {
        out << YAML::Key << "orientation" << YAML::Value << YAML::Flow << YAML::BeginMap
            << YAML::Key << "matrix" << YAML::Value;
        EmitMatrix(out, g.R_BG);
        out << YAML::EndMap;
      }
    }
    if (g.color) {
      const std::string hex = HexColor(*g.color);
      out << YAML::Key << "color" << YAML::Value;
      if (hex.empty()) EmitVector(out, *g.color);
      else out << YAML::DoubleQuoted << hex;
    }
    if (g.opacity != 1.0) EmitNumber(out, "opacity", g.opacity);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

void EmitLayoutSection(const LayoutSpec& layout, YAML::Emitter* out_ptr) {
  if (layout.node_positions.empty()) return;
  YAML::Emitter& out = *out_ptr;
  out << YAML::Key << "layout" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "nodes" << YAML::Value << YAML::BeginMap;
  for (const auto& [name, xy] : layout.node_positions) {
    out << YAML::Key << name << YAML::Value;
    EmitVector(out, xy);
  }
  out << YAML::EndMap;
  out << YAML::EndMap;
}

std::string RebaseRelativePath(const std::string& file, const std::string& from_model,
                               const std::string& to_model) {
  namespace fs = std::filesystem;
  const fs::path p(file);
  if (file.empty() || p.is_absolute() || from_model.empty() || to_model.empty()) return file;
  std::error_code ec;
  const fs::path from = fs::absolute(fs::path(from_model), ec);
  if (ec) return file;
  const fs::path to = fs::absolute(fs::path(to_model), ec);
  if (ec) return file;
  const fs::path from_dir = from.parent_path().lexically_normal();
  const fs::path to_dir = to.parent_path().lexically_normal();
  if (from_dir == to_dir) return file;
  const fs::path target = (from_dir / p).lexically_normal();
  const fs::path relative = target.lexically_relative(to_dir);
  return relative.empty() ? target.generic_string() : relative.generic_string();
}

}  // namespace flexdyn::io
