#include "core/io/spec_fields.h"

#include <cmath>
#include <sstream>

#include "core/io/function_fields.h"
#include "core/io/spec_field_tables.h"

namespace flexdyn::io {

std::pair<int, int> GeometryShapeOf(const ModelSpec& spec, int flat_index) {
  int k = flat_index;
  for (size_t b = 0; b < spec.bodies.size() && k >= 0; ++b) {
    const int n = static_cast<int>(spec.bodies[b].geometry.size());
    if (k < n) return {static_cast<int>(b), k};
    k -= n;
  }
  return {-1, -1};
}

int GeometryIndex(const ModelSpec& spec, int body, int shape) {
  int k = 0;
  for (int b = 0; b < body; ++b) k += static_cast<int>(spec.bodies[b].geometry.size());
  return k + shape;
}

std::pair<int, int> ControllerBlockOf(const ModelSpec& spec, int flat_index) {
  int k = flat_index;
  for (size_t c = 0; c < spec.controllers.size() && k >= 0; ++c) {
    const int n = static_cast<int>(spec.controllers[c].blocks.size());
    if (k < n) return {static_cast<int>(c), k};
    k -= n;
  }
  return {-1, -1};
}

int ControllerBlockIndex(const ModelSpec& spec, int controller, int block) {
  int k = 0;
  for (int c = 0; c < controller; ++c) k += static_cast<int>(spec.controllers[c].blocks.size());
  return k + block;
}

std::string SectionKey(SpecSection section) {
  switch (section) {
    case SpecSection::kModel: return "model";
    case SpecSection::kSimulation: return "simulation";
    case SpecSection::kEnvironment: return "environment";
    case SpecSection::kBody: return "bodies";
    case SpecSection::kHinge: return "hinges";
    case SpecSection::kSensor: return "sensors";
    case SpecSection::kWheel: return "wheels";
    case SpecSection::kLoad: return "loads";
    case SpecSection::kController: return "controllers";
    case SpecSection::kGeometry: return "geometry";
    case SpecSection::kSurface: return "surfaces";
    case SpecSection::kControllerBlock: return "blocks";
    case SpecSection::kThermal: return "thermal";
    case SpecSection::kForceElement: return "force_elements";
  }
  return "";
}

int SectionSize(const ModelSpec& spec, SpecSection section) {
  switch (section) {
    case SpecSection::kBody: return static_cast<int>(spec.bodies.size());
    case SpecSection::kHinge: return static_cast<int>(spec.hinges.size());
    case SpecSection::kSensor: return static_cast<int>(spec.sensors.size());
    case SpecSection::kWheel: return static_cast<int>(spec.wheels.size());
    case SpecSection::kLoad: return static_cast<int>(spec.loads.size());
    case SpecSection::kController: return static_cast<int>(spec.controllers.size());
    case SpecSection::kSurface: return static_cast<int>(spec.surfaces.size());
    case SpecSection::kThermal: return static_cast<int>(spec.thermal.size());
    case SpecSection::kForceElement: return static_cast<int>(spec.force_elements.size());
    case SpecSection::kControllerBlock: {
      int n = 0;
      for (const control::ControllerSpec& c : spec.controllers) n += static_cast<int>(c.blocks.size());
      return n;
    }
    case SpecSection::kGeometry: {
      int n = 0;
      for (const BodySpec& b : spec.bodies) n += static_cast<int>(b.geometry.size());
      return n;
    }
    default: return 1;
  }
}

std::string ItemName(const ModelSpec& spec, const SpecItem& item) {
  const int i = item.index;
  if (i < 0 || i >= SectionSize(spec, item.section)) return SectionKey(item.section);
  switch (item.section) {
    case SpecSection::kBody: return spec.bodies[i].name;
    case SpecSection::kHinge: return spec.hinges[i].name;
    case SpecSection::kSensor: return spec.sensors[i].name;
    case SpecSection::kWheel: return spec.wheels[i].name;
    case SpecSection::kLoad: return spec.loads[i].name;
    case SpecSection::kController: return spec.controllers[i].name;
    case SpecSection::kSurface: return spec.surfaces[i].name;
    case SpecSection::kThermal: return "";  // unnamed: ItemPath numbers it
    case SpecSection::kForceElement: return spec.force_elements[i].name;
    case SpecSection::kControllerBlock: {
      const auto [c, b] = ControllerBlockOf(spec, i);
      return spec.controllers[c].blocks[b].name;
    }
    default: return SectionKey(item.section);
  }
}

std::string ItemPath(const ModelSpec& spec, const SpecItem& item) {
  if (item.index < 0) return SectionKey(item.section);
  if (item.section == SpecSection::kGeometry) {
    const auto [body, shape] = GeometryShapeOf(spec, item.index);
    if (body < 0) return "geometry";
    return ItemPath(spec, {SpecSection::kBody, body}) + ".geometry[" + std::to_string(shape) + "]";
  }
  if (item.section == SpecSection::kControllerBlock) {
    const auto [c, b] = ControllerBlockOf(spec, item.index);
    if (c < 0) return "blocks";
    const std::string name = spec.controllers[c].blocks[b].name;
    return ItemPath(spec, {SpecSection::kController, c}) + ".blocks[" +
           (name.empty() ? std::to_string(b) : name) + "]";
  }
  const std::string name = ItemName(spec, item);
  return SectionKey(item.section) + "[" + (name.empty() ? std::to_string(item.index) : name) + "]";
}

bool ResolveFieldPath(const ModelSpec& spec, const std::string& path, SpecItem* item,
                      std::string* key) {
  static const SpecSection kSections[] = {
      SpecSection::kSimulation, SpecSection::kEnvironment, SpecSection::kBody,
      SpecSection::kHinge, SpecSection::kSensor, SpecSection::kWheel, SpecSection::kLoad,
      SpecSection::kController, SpecSection::kSurface, SpecSection::kThermal,
      SpecSection::kForceElement};
  for (SpecSection section : kSections) {
    const std::string head = SectionKey(section);
    if (path.compare(0, head.size(), head) != 0) continue;
    std::string rest = path.substr(head.size());
    int index = -1;
    if (section != SpecSection::kSimulation && section != SpecSection::kEnvironment) {
      if (rest.empty() || rest[0] != '[') return false;
      const size_t close = rest.find(']');
      if (close == std::string::npos) return false;
      const std::string name = rest.substr(1, close - 1);
      rest = rest.substr(close + 1);
      const int n = SectionSize(spec, section);
      for (int i = 0; i < n && index < 0; ++i)
        if (ItemName(spec, {section, i}) == name) index = i;
      if (index < 0 && !name.empty() && name.find_first_not_of("0123456789") == std::string::npos)
        index = std::stoi(name);
      if (index < 0 || index >= n) return false;
    } else if (!rest.empty() && rest[0] != '.') {
      continue;
    }
    *item = {section, index};
    *key = !rest.empty() && rest[0] == '.' ? rest.substr(1) : rest;
    // "bodies[hub].geometry[1].radius" names a shape.
    const std::string geometry = "geometry[";
    if (section == SpecSection::kBody && key->compare(0, geometry.size(), geometry) == 0) {
      const size_t close = key->find(']');
      const std::string number = key->substr(geometry.size(), close - geometry.size());
      if (close != std::string::npos && !number.empty() &&
          number.find_first_not_of("0123456789") == std::string::npos &&
          std::stoi(number) < static_cast<int>(spec.bodies[index].geometry.size())) {
        *item = {SpecSection::kGeometry, GeometryIndex(spec, index, std::stoi(number))};
        *key = key->size() > close + 1 ? key->substr(close + 2) : "";
      }
    }
    // "controllers[acs].blocks[pid].kp" (or blocks[3]) names a block.
    const std::string blocks = "blocks[";
    if (section == SpecSection::kController && key->compare(0, blocks.size(), blocks) == 0) {
      const size_t close = key->find(']');
      const std::string name = close == std::string::npos ? "" : key->substr(blocks.size(), close - blocks.size());
      const std::vector<control::BlockSpec>& list = spec.controllers[index].blocks;
      int block = -1;
      for (size_t b = 0; b < list.size() && block < 0; ++b)
        if (list[b].name == name) block = static_cast<int>(b);
      if (block < 0 && !name.empty() && name.find_first_not_of("0123456789") == std::string::npos &&
          std::stoi(name) < static_cast<int>(list.size()))
        block = std::stoi(name);
      if (block >= 0) {
        *item = {SpecSection::kControllerBlock, ControllerBlockIndex(spec, index, block)};
        *key = key->size() > close + 1 ? key->substr(close + 2) : "";
      }
    }
    return true;
  }
  return false;
}

const std::vector<FieldDescriptor>& SectionFields(SpecSection section) {
  static const std::vector<FieldDescriptor> kModel = MakeModelFields();
  static const std::vector<FieldDescriptor> kSimulation = MakeSimulationFields();
  static const std::vector<FieldDescriptor> kEnvironment = MakeEnvironmentFields();
  static const std::vector<FieldDescriptor> kBody = MakeBodyFields();
  static const std::vector<FieldDescriptor> kHinge = MakeHingeFields();
  static const std::vector<FieldDescriptor> kSensor = MakeSensorFields();
  static const std::vector<FieldDescriptor> kWheel = MakeWheelFields();
  static const std::vector<FieldDescriptor> kLoad = MakeLoadFields();
  static const std::vector<FieldDescriptor> kController = MakeControllerFields();
  static const std::vector<FieldDescriptor> kGeometry = MakeGeometryFields();
  static const std::vector<FieldDescriptor> kSurface = MakeSurfaceFields();
  static const std::vector<FieldDescriptor> kBlock = MakeControllerBlockFields();
  static const std::vector<FieldDescriptor> kThermal = MakeThermalFields();
  static const std::vector<FieldDescriptor> kForceElement = MakeForceElementFields();
  switch (section) {
    case SpecSection::kModel: return kModel;
    case SpecSection::kSimulation: return kSimulation;
    case SpecSection::kEnvironment: return kEnvironment;
    case SpecSection::kBody: return kBody;
    case SpecSection::kHinge: return kHinge;
    case SpecSection::kSensor: return kSensor;
    case SpecSection::kWheel: return kWheel;
    case SpecSection::kLoad: return kLoad;
    case SpecSection::kController: return kController;
    case SpecSection::kGeometry: return kGeometry;
    case SpecSection::kSurface: return kSurface;
    case SpecSection::kControllerBlock: return kBlock;
    case SpecSection::kThermal: return kThermal;
    case SpecSection::kForceElement: return kForceElement;
  }
  return kModel;
}

const FieldDescriptor* FindField(SpecSection section, const std::string& key) {
  for (const FieldDescriptor& f : SectionFields(section))
    if (f.key == key) return &f;
  return nullptr;
}

std::vector<std::string> FieldChoices(const FieldDescriptor& field, const ModelSpec& spec) {
  if (!field.choices_from) return field.choices;
  std::vector<std::string> names;
  if (field.choices_include_none) names.push_back("");
  if (field.choices_include_inertial) names.push_back(kInertialBodyName);
  const int n = SectionSize(spec, *field.choices_from);
  for (int i = 0; i < n; ++i) names.push_back(ItemName(spec, {*field.choices_from, i}));
  return names;
}

namespace {

std::string FormatNumber(double v) {
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os.precision(12);
  os << v;
  return os.str();
}

std::string WithUnit(const std::string& number, const Dimension& dimension) {
  const std::string unit = SiUnitString(dimension);
  return unit.empty() ? number : number + " " + unit;
}

}  // namespace

bool CheckFieldRange(const FieldDescriptor& field, double v, std::string* error) {
  const std::string unit = SiUnitString(field.dimension);
  auto bound = [&](double b) { return WithUnit(FormatNumber(b), field.dimension); };
  if (field.min && (field.min_exclusive ? !(v > *field.min) : !(v >= *field.min))) {
    *error = "must be " + std::string(field.min_exclusive ? "> " : ">= ") + bound(*field.min) +
             ", got " + WithUnit(FormatNumber(v), field.dimension);
    return false;
  }
  if (field.max && !(v <= *field.max)) {
    *error = "must be <= " + bound(*field.max) + ", got " + WithUnit(FormatNumber(v), field.dimension);
    return false;
  }
  return true;
}

bool ParseFieldText(const FieldDescriptor& field, const std::string& text, FieldValue* value,
                    std::string* error, std::string* hint) {
  return ParseItemFieldText(field, nullptr, -1, text, value, error, hint);
}

bool ParseItemFieldText(const FieldDescriptor& field, const ModelSpec* spec, int index,
                        const std::string& text, FieldValue* value, std::string* error,
                        std::string* hint) {
  hint->clear();
  if (field.parse) {
    if (!field.parse(spec, index, text, value, error, hint)) return false;
    if (const double* d = std::get_if<double>(value)) return CheckFieldRange(field, *d, error);
    return true;
  }
  switch (field.kind) {
    case FieldKind::kQuantity:
    case FieldKind::kNumber:
    case FieldKind::kInteger: {
      double v = 0.0;
      if (!ParseQuantity(text, field.dimension, &v, error, hint)) return false;
      if (field.kind == FieldKind::kInteger && v != std::floor(v)) {
        *error = "must be an integer, got " + text;
        return false;
      }
      if (!CheckFieldRange(field, v, error)) return false;
      *value = v;
      return true;
    }
    case FieldKind::kBool:
      if (text == "true" || text == "false") {
        *value = text == "true";
        return true;
      }
      *error = "must be true or false, got '" + text + "'";
      return false;
    case FieldKind::kText:
      *value = text;
      return true;
    case FieldKind::kChoice:
      for (const std::string& c : field.choices)
        if (c == text) {
          *value = text;
          return true;
        }
      if (field.choices_from) {  // names are checked by the compiler against the current spec
        *value = text;
        return true;
      }
      *error = "must be one of " + ListWords(field.choices) + ", got '" + text + "'";
      return false;
    case FieldKind::kVector3:
      *error = "a vector is edited component by component";
      return false;
    case FieldKind::kLoadFunction:
    case FieldKind::kTimeFunction:
      *error = "a function of time is edited by its type and parameters";
      return false;
    case FieldKind::kMatrix:
      *error = "a matrix is edited in its table or loaded from a side file";
      return false;
  }
  return false;
}

std::string FormatFieldValue(const FieldDescriptor& field, const FieldValue& value) {
  if (const double* d = std::get_if<double>(&value)) {
    return field.kind == FieldKind::kQuantity ? WithUnit(FormatNumber(*d), field.dimension)
                                              : FormatNumber(*d);
  }
  if (const bool* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  if (const std::string* s = std::get_if<std::string>(&value)) return *s;
  if (std::holds_alternative<LoadFunctionSpec>(value) || std::holds_alternative<TimeFunctionSpec>(value))
    return FormatFunctionText(value);
  if (const MatrixValue* m = std::get_if<MatrixValue>(&value))
    return "(" + std::to_string(m->value.rows()) + " x " + std::to_string(m->value.cols()) + ")";
  const Eigen::Vector3d& v = std::get<Eigen::Vector3d>(value);
  return WithUnit("[" + FormatNumber(v.x()) + ", " + FormatNumber(v.y()) + ", " +
                      FormatNumber(v.z()) + "]",
                  field.dimension);
}

// ---- Hinge types (the file's `type` shorthand, docs/model-format.md "type shorthand") ----

namespace {

int RevoluteAngle(kinematics::EulerSequence sequence, int axis0) {
  const std::array<int, 3> axes = kinematics::SequenceAxes(sequence);
  for (int i = 0; i < 3; ++i)
    if (axes[i] == axis0) return i;
  return -1;
}

}  // namespace

std::vector<std::string> HingeTypeNames() {
  return {"fixed",       "free",        "spherical",   "revolute 1",    "revolute 2",
          "revolute 3",  "prismatic x", "prismatic y", "prismatic z",   "cylindrical 1",
          "cylindrical 2", "cylindrical 3"};
}

bool SetHingeType(HingeSpec* hinge, const std::string& type) {
  std::array<bool, 6> free{};
  const std::string kind = type.substr(0, type.find(' '));
  const std::string arg = type.find(' ') == std::string::npos ? "" : type.substr(type.find(' ') + 1);
  if (kind == "free") free.fill(true);
  else if (kind == "spherical") free = {true, true, true, false, false, false};
  else if (kind == "fixed") {
  } else if (kind == "prismatic" && arg.size() == 1 && arg[0] >= 'x' && arg[0] <= 'z') {
    free[3 + (arg[0] - 'x')] = true;
  } else if ((kind == "revolute" || kind == "cylindrical") && arg.size() == 1 && arg[0] >= '1' &&
             arg[0] <= '3') {
    const int axis0 = arg[0] - '1';
    const int angle = RevoluteAngle(hinge->sequence, axis0);
    if (angle < 0) return false;
    free[angle] = true;
    if (kind == "cylindrical") free[3 + axis0] = true;
  } else {
    return false;
  }
  for (int i = 0; i < 6; ++i) {
    CoordinateSpec& c = hinge->coordinates[i];
    c.mode = free[i] ? CoordinateMode::kFree : CoordinateMode::kLocked;
  }
  return true;
}

std::string HingeTypeName(const HingeSpec& hinge) {
  for (const std::string& type : HingeTypeNames()) {
    HingeSpec probe = hinge;
    if (!SetHingeType(&probe, type)) continue;
    bool same = true;
    for (int i = 0; i < 6; ++i) same = same && probe.coordinates[i].mode == hinge.coordinates[i].mode;
    if (same) return type;
  }
  for (const CoordinateSpec& c : hinge.coordinates) {
    if (c.mode == CoordinateMode::kPrescribed) return "prescribed";
    if (c.mode == CoordinateMode::kCommanded) return "commanded";
  }
  return "custom";
}

}  // namespace flexdyn::io
