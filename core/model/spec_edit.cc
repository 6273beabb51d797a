#include "core/model/spec_edit.h"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace flexdyn {

using io::SpecItem;
using io::SpecSection;

int FindBody(const ModelSpec& spec, const std::string& name) {
  for (size_t i = 0; i < spec.bodies.size(); ++i)
    if (spec.bodies[i].name == name) return static_cast<int>(i);
  return -1;
}

namespace {

bool NameTaken(const ModelSpec& spec, SpecSection section, const std::string& name) {
  if (section == SpecSection::kBody && name == kInertialBodyName) return true;
  const int n = io::SectionSize(spec, section);
  for (int i = 0; i < n; ++i)
    if (io::ItemName(spec, {section, i}) == name) return true;
  return false;
}

std::string* NameOf(ModelSpec* spec, const SpecItem& item) {
  const int i = item.index;
  if (i < 0 || i >= io::SectionSize(*spec, item.section)) return nullptr;
  switch (item.section) {
    case SpecSection::kBody: return &spec->bodies[i].name;
    case SpecSection::kHinge: return &spec->hinges[i].name;
    case SpecSection::kSensor: return &spec->sensors[i].name;
    case SpecSection::kWheel: return &spec->wheels[i].name;
    case SpecSection::kLoad: return &spec->loads[i].name;
    case SpecSection::kController: return &spec->controllers[i].name;
    case SpecSection::kSurface: return &spec->surfaces[i].name;
    case SpecSection::kForceElement: return &spec->force_elements[i].name;
    case SpecSection::kControllerBlock: {
      const auto [c, b] = io::ControllerBlockOf(*spec, i);
      return &spec->controllers[c].blocks[b].name;
    }
    default: return nullptr;
  }
}

template <typename T>
void EraseIndices(std::vector<T>* items, const std::set<int>& indices) {
  for (auto it = indices.rbegin(); it != indices.rend(); ++it) items->erase(items->begin() + *it);
}

}  // namespace

std::string UniqueItemName(const ModelSpec& spec, SpecSection section, const std::string& base) {
  if (!NameTaken(spec, section, base)) return base;
  for (int k = 2;; ++k) {
    const std::string name = base + std::to_string(k);
    if (!NameTaken(spec, section, name)) return name;
  }
}

int AddRigidBody(ModelSpec* spec, const std::string& name) {
  BodySpec body;
  body.name = name;
  body.mass = 1.0;
  body.inertia_B = Eigen::Matrix3d::Identity() * 0.1;
  body.mass_properties_given = true;
  spec->bodies.push_back(body);
  return static_cast<int>(spec->bodies.size()) - 1;
}

int AddHinge(ModelSpec* spec, const std::string& name, const std::string& p_body,
             const std::string& q_body) {
  HingeSpec hinge;
  hinge.name = name;
  hinge.p.body = p_body;
  hinge.q.body = q_body;
  io::SetHingeType(&hinge, p_body == kInertialBodyName ? "free" : "revolute 3");
  spec->hinges.push_back(hinge);
  return static_cast<int>(spec->hinges.size()) - 1;
}

int AddSensor(ModelSpec* spec, const std::string& name, const std::string& body) {
  SensorSpec sensor;
  sensor.name = name;
  sensor.point.body = body;
  spec->sensors.push_back(sensor);
  return static_cast<int>(spec->sensors.size()) - 1;
}

int AddWheel(ModelSpec* spec, const std::string& name, const std::string& body) {
  const int s = AddSensor(spec, UniqueItemName(*spec, SpecSection::kSensor, name + "_mount"), body);
  WheelSpec wheel;
  wheel.name = name;
  wheel.sensor = spec->sensors[s].name;
  wheel.spin_axis = 2;
  wheel.spin_inertia = 0.1;
  wheel.transverse_inertia = 0.05;
  spec->wheels.push_back(wheel);
  return static_cast<int>(spec->wheels.size()) - 1;
}

int AddGeometryShape(ModelSpec* spec, int body) {
  BodySpec& b = spec->bodies.at(body);
  GeometrySpec shape;
  const bool fe = b.flexible && b.flexible->source == FlexibleSpec::Source::kFiniteElement;
  shape.type = fe ? GeometrySpec::Type::kFeMesh : GeometrySpec::Type::kBox;
  shape.size = Eigen::Vector3d::Constant(0.2);
  b.geometry.push_back(shape);
  return io::GeometryIndex(*spec, body, static_cast<int>(b.geometry.size()) - 1);
}

int AddController(ModelSpec* spec, const std::string& name) {
  control::ControllerSpec controller;
  controller.name = name;
  spec->controllers.push_back(controller);
  return static_cast<int>(spec->controllers.size()) - 1;
}

std::string UniqueBlockName(const ModelSpec& spec, int controller, const std::string& base) {
  const std::vector<control::BlockSpec>& blocks = spec.controllers.at(controller).blocks;
  auto taken = [&](const std::string& name) {
    return std::any_of(blocks.begin(), blocks.end(), [&](const control::BlockSpec& b) { return b.name == name; });
  };
  if (!taken(base)) return base;
  for (int k = 2;; ++k) {
    const std::string name = base + std::to_string(k);
    if (!taken(name)) return name;
  }
}

void ResetBlockParameters(control::BlockSpec* block, control::BlockType type) {
  using control::BlockType;
  control::BlockSpec fresh;  // the reader's defaults for every key
  fresh.name = block->name;
  fresh.loc = block->loc;
  fresh.type = type;
  if (type != BlockType::kConstant && type != BlockType::kFunction) fresh.inputs = block->inputs;
  if (type != BlockType::kPlugin)
    for (control::SignalRef& r : fresh.inputs) r.port.clear();
  const Eigen::MatrixXd one = Eigen::MatrixXd::Constant(1, 1, 1.0);
  constexpr double kSamplePeriod = 0.1;  // s
  switch (type) {
    case BlockType::kConstant: fresh.value = Eigen::VectorXd::Zero(1); break;
    case BlockType::kPid: fresh.pid.kp = 1.0; break;
    case BlockType::kDiscretePid:
      fresh.pid.kp = 1.0;
      fresh.sample_period = kSamplePeriod;
      break;
    case BlockType::kDeadband: fresh.lower = fresh.upper = 0.0; break;
    case BlockType::kTransferFunction:
      fresh.numerator = {1.0};
      fresh.denominator = {1.0, 1.0};
      break;
    case BlockType::kDiscreteTransferFunction:
      fresh.numerator = {1.0};
      fresh.denominator = {1.0, 0.0};
      fresh.sample_period = kSamplePeriod;
      break;
    case BlockType::kStateSpace:
      fresh.A = -one;
      fresh.B = fresh.C = one;
      break;
    case BlockType::kDiscreteStateSpace:
      fresh.A = Eigen::MatrixXd::Zero(1, 1);
      fresh.B = fresh.C = one;
      fresh.sample_period = kSamplePeriod;
      break;
    case BlockType::kPwm: fresh.sample_period = kSamplePeriod; break;
    default: break;
  }
  *block = fresh;
}

int AddControllerBlock(ModelSpec* spec, int controller, control::BlockType type, const std::string& name) {
  if (controller < 0 || controller >= static_cast<int>(spec->controllers.size()))
    throw std::invalid_argument("AddControllerBlock: no controller " + std::to_string(controller) + " (the model has " +
                                std::to_string(spec->controllers.size()) + ")");
  control::BlockSpec block;
  block.name = name;
  ResetBlockParameters(&block, type);
  std::vector<control::BlockSpec>& blocks = spec->controllers[controller].blocks;
  blocks.push_back(block);
  return io::ControllerBlockIndex(*spec, controller, static_cast<int>(blocks.size()) - 1);
}

void SetControllerBlockType(ModelSpec* spec, int flat_block_index, control::BlockType type) {
  const auto [c, b] = io::ControllerBlockOf(*spec, flat_block_index);
  if (c < 0)
    throw std::invalid_argument("SetControllerBlockType: no controller block " + std::to_string(flat_block_index));
  ResetBlockParameters(&spec->controllers[c].blocks[b], type);
}

std::vector<SpecItem> DependentItems(const ModelSpec& spec, const SpecItem& item) {
  std::vector<SpecItem> out;
  std::set<std::string> sensors;  // removed sensors, whose users go too
  if (item.section == SpecSection::kBody) {
    const std::string& body = spec.bodies.at(item.index).name;
    for (size_t h = 0; h < spec.hinges.size(); ++h)
      if (spec.hinges[h].p.body == body || spec.hinges[h].q.body == body)
        out.push_back({SpecSection::kHinge, static_cast<int>(h)});
    for (size_t s = 0; s < spec.sensors.size(); ++s)
      if (spec.sensors[s].point.body == body) {
        out.push_back({SpecSection::kSensor, static_cast<int>(s)});
        sensors.insert(spec.sensors[s].name);
      }
    for (size_t f = 0; f < spec.force_elements.size(); ++f)  // force elements at the body
      if (spec.force_elements[f].from.body == body || spec.force_elements[f].to.body == body)
        out.push_back({SpecSection::kForceElement, static_cast<int>(f)});
  } else if (item.section == SpecSection::kSensor) {
    sensors.insert(spec.sensors.at(item.index).name);
  }
  if (sensors.empty()) return out;
  for (size_t s = 0; s < spec.sensors.size(); ++s)  // sensors measured relative to a removed one
    if (!sensors.count(spec.sensors[s].name) && sensors.count(spec.sensors[s].relative_to))
      out.push_back({SpecSection::kSensor, static_cast<int>(s)});
  for (size_t w = 0; w < spec.wheels.size(); ++w)
    if (sensors.count(spec.wheels[w].sensor)) out.push_back({SpecSection::kWheel, static_cast<int>(w)});
  for (size_t l = 0; l < spec.loads.size(); ++l)
    if (sensors.count(spec.loads[l].sensor)) out.push_back({SpecSection::kLoad, static_cast<int>(l)});
  return out;
}

std::vector<std::string> RemoveItem(ModelSpec* spec, const SpecItem& item) {
  if (item.section == SpecSection::kControllerBlock) {
    const auto [c, b] = io::ControllerBlockOf(*spec, item.index);
    if (c < 0) return {};
    const std::string path = io::ItemPath(*spec, item);
    spec->controllers[c].blocks.erase(spec->controllers[c].blocks.begin() + b);
    return {path};
  }
  if (item.section == SpecSection::kThermal) {
    if (item.index < 0 || item.index >= static_cast<int>(spec->thermal.size())) return {};
    const std::string path = io::ItemPath(*spec, item);
    spec->thermal.erase(spec->thermal.begin() + item.index);
    return {path};
  }
  if (item.section == SpecSection::kGeometry) {
    const auto [body, shape] = io::GeometryShapeOf(*spec, item.index);
    if (body < 0) return {};
    const std::string path = io::ItemPath(*spec, item);
    spec->bodies[body].geometry.erase(spec->bodies[body].geometry.begin() + shape);
    return {path};
  }
  std::vector<SpecItem> all = DependentItems(*spec, item);
  all.insert(all.begin(), item);
  std::vector<std::string> removed;
  std::set<int> bodies, hinges, sensors, wheels, loads, controllers, surfaces, force_elements;
  std::set<std::string> sensor_names;
  for (const SpecItem& it : all) {
    removed.push_back(io::ItemPath(*spec, it));
    switch (it.section) {
      case SpecSection::kBody:
        bodies.insert(it.index);
        spec->layout.node_positions.erase(spec->bodies[it.index].name);
        break;
      case SpecSection::kHinge: hinges.insert(it.index); break;
      case SpecSection::kSensor:
        sensors.insert(it.index);
        sensor_names.insert(spec->sensors[it.index].name);
        break;
      case SpecSection::kWheel: wheels.insert(it.index); break;
      case SpecSection::kLoad: loads.insert(it.index); break;
      case SpecSection::kController: controllers.insert(it.index); break;
      case SpecSection::kSurface: surfaces.insert(it.index); break;
      case SpecSection::kForceElement: force_elements.insert(it.index); break;
      default: break;
    }
  }
  // Surfaces and thermal models sit at removed sensors: they go too (they have no item of their own).
  spec->surfaces.erase(std::remove_if(spec->surfaces.begin(), spec->surfaces.end(),
                                      [&](const SurfaceSpec& s) { return sensor_names.count(s.sensor) > 0; }),
                       spec->surfaces.end());
  spec->thermal.erase(std::remove_if(spec->thermal.begin(), spec->thermal.end(),
                                     [&](const ThermalSpec& t) { return sensor_names.count(t.sensor) > 0; }),
                      spec->thermal.end());
  EraseIndices(&spec->bodies, bodies);
  EraseIndices(&spec->hinges, hinges);
  EraseIndices(&spec->sensors, sensors);
  EraseIndices(&spec->wheels, wheels);
  EraseIndices(&spec->loads, loads);
  EraseIndices(&spec->controllers, controllers);
  EraseIndices(&spec->surfaces, surfaces);
  EraseIndices(&spec->force_elements, force_elements);
  return removed;
}

bool RenameItem(ModelSpec* spec, const SpecItem& item, const std::string& new_name,
                std::string* error) {
  std::string* name = NameOf(spec, item);
  if (name == nullptr) {
    *error = "this item has no name";
    return false;
  }
  if (*name == new_name) return true;
  if (!IsValidName(new_name)) {
    *error = "invalid name " + Quote(new_name) +
             ": use letters, digits, '_' and '-', starting with a letter or '_'";
    return false;
  }
  // Block names are unique per controller; references name them "blk", "blk[k]" inside it and
  // "control.<controller>.blk[...]" elsewhere.
  if (item.section == SpecSection::kControllerBlock) {
    const auto [c, b] = io::ControllerBlockOf(*spec, item.index);
    control::ControllerSpec& controller = spec->controllers[c];
    for (const control::BlockSpec& other : controller.blocks)
      if (other.name == new_name) {
        *error = "the name " + Quote(new_name) + " is already used in controllers[" + controller.name + "]";
        return false;
      }
    const std::string old = *name;
    *name = new_name;
    auto rename = [&](std::string* ref, const std::string& prefix) {
      const std::string head = prefix + old;
      if (ref->compare(0, head.size(), head) == 0 && (ref->size() == head.size() || (*ref)[head.size()] == '['))
        *ref = prefix + new_name + ref->substr(head.size());
    };
    for (control::ControllerSpec& other : spec->controllers) {
      const std::string prefix = &other == &controller ? "" : "control." + controller.name + ".";
      for (control::BlockSpec& block : other.blocks)
        for (control::SignalRef& r : block.inputs) rename(&r.name, prefix);
      for (control::CommandOutputSpec& out : other.outputs) rename(&out.source.name, prefix);
    }
    return true;
  }
  if (NameTaken(*spec, item.section, new_name)) {
    *error = "the name " + Quote(new_name) + " is already used in " + io::SectionKey(item.section);
    return false;
  }
  const std::string old = *name;
  *name = new_name;
  auto rename = [&](std::string* ref) {
    if (*ref == old) *ref = new_name;
  };
  if (item.section == SpecSection::kBody) {
    auto node = spec->layout.node_positions.find(old);
    if (node != spec->layout.node_positions.end()) {
      const Eigen::Vector2d xy = node->second;
      spec->layout.node_positions.erase(node);
      spec->layout.node_positions[new_name] = xy;
    }
    for (HingeSpec& h : spec->hinges) {
      rename(&h.p.body);
      rename(&h.q.body);
    }
    for (SensorSpec& s : spec->sensors) rename(&s.point.body);
    for (ForceElementSpec& f : spec->force_elements) {
      rename(&f.from.body);
      rename(&f.to.body);
    }
    for (ThermalSpec& t : spec->thermal) rename(&t.body);
  } else if (item.section == SpecSection::kSensor) {
    for (SensorSpec& s : spec->sensors) rename(&s.relative_to);
    for (WheelSpec& w : spec->wheels) rename(&w.sensor);
    for (LoadSpec& l : spec->loads) rename(&l.sensor);
    for (SurfaceSpec& s : spec->surfaces) rename(&s.sensor);
    for (ThermalSpec& t : spec->thermal) rename(&t.sensor);
  }
  return true;
}

SpecTopology DescribeTopology(const ModelSpec& spec) {
  const size_t nb = spec.bodies.size(), nh = spec.hinges.size();
  SpecTopology topo;
  topo.hinge_in_tree.assign(nh, 0);
  topo.hinge_valid.assign(nh, 0);
  topo.body_depth.assign(nb, -1);
  std::vector<int> p(nh), q(nh);  // body index, -1 inertial, -2 unknown
  auto index = [&](const std::string& name) {
    return name == kInertialBodyName ? -1 : (FindBody(spec, name) >= 0 ? FindBody(spec, name) : -2);
  };
  for (size_t k = 0; k < nh; ++k) {
    p[k] = index(spec.hinges[k].p.body);
    q[k] = index(spec.hinges[k].q.body);
    topo.hinge_valid[k] = p[k] != -2 && q[k] != -2 && p[k] != q[k];
  }
  auto placed = [&](int b) { return b == -1 || (b >= 0 && topo.body_depth[b] >= 0); };
  auto depth = [&](int b) { return b == -1 ? 0 : topo.body_depth[b]; };
  // Same growth rule as model::Compile: restart after each placement so that lower-numbered
  // hinges are preferred for the tree.
  for (bool progress = true; progress;) {
    progress = false;
    for (size_t k = 0; k < nh && !progress; ++k) {
      if (!topo.hinge_valid[k] || topo.hinge_in_tree[k]) continue;
      const bool p_in = placed(p[k]), q_in = placed(q[k]);
      if (p_in == q_in) continue;
      topo.hinge_in_tree[k] = 1;
      const int parent = p_in ? p[k] : q[k], child = p_in ? q[k] : p[k];
      topo.body_depth[child] = depth(parent) + 1;
      progress = true;
    }
  }
  return topo;
}

}  // namespace flexdyn
