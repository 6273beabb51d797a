// Reader and writer of the model-file section `controllers:` (docs/model-format.md
// "controllers"), on the shared checked reads of core/io/yaml_section.h.
#include "core/io/model_file_control.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <set>

#include "core/io/matrix_file.h"
#include "core/io/spec_field_parse.h"
#include "core/io/units.h"
#include "core/io/yaml_section.h"

namespace flexdyn::io {
namespace {

using control::BlockSpec;
using control::BlockType;
using control::ControllerSpec;
using control::SignalRef;

constexpr Dimension kPerTime{0, 0, -1, 0};  // 1/s


// Keys of each block type besides name, type and input.
const std::map<BlockType, std::vector<std::string>>& TypeKeys() {
  static const std::vector<std::string> kPid = {"kp", "ki", "kd", "derivative_time_constant",
                                                "limits", "anti_windup", "tracking_gain",
                                                "integral0"};
  static const std::vector<std::string> kSample = {"sample_period", "offset"};
  auto join = [](std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  static const std::map<BlockType, std::vector<std::string>> kKeys = {
      {BlockType::kGain, {"gain"}},
      {BlockType::kSum, {"signs"}},
      {BlockType::kConstant, {"value"}},
      {BlockType::kFunction, {"function"}},
      {BlockType::kPid, kPid},
      {BlockType::kSaturation, {"limits"}},
      {BlockType::kRateLimit, {"rising", "falling", "time_constant", "initial"}},
      {BlockType::kDeadband, {"band"}},
      {BlockType::kTransferFunction, {"numerator", "denominator"}},
      {BlockType::kStateSpace, {"A", "B", "C", "D", "x0"}},
      {BlockType::kDiscreteTransferFunction, join({"numerator", "denominator"}, kSample)},
      {BlockType::kDiscreteStateSpace, join({"A", "B", "C", "D", "x0"}, kSample)},
      {BlockType::kDiscretePid, join(kPid, kSample)},
      {BlockType::kOnOff, join({"on_threshold", "off_threshold", "level"}, kSample)},
      {BlockType::kPwm, join({"level", "min_on_time"}, kSample)},
      {BlockType::kPlugin, {"library", "parameters"}},
  };
  return kKeys;
}

const std::map<BlockType, std::vector<std::string>>& RequiredKeys() {
  static const std::map<BlockType, std::vector<std::string>> kKeys = {
      {BlockType::kGain, {"gain"}},
      {BlockType::kConstant, {"value"}},
      {BlockType::kFunction, {"function"}},
      {BlockType::kRateLimit, {"rising"}},
      {BlockType::kDeadband, {"band"}},
      {BlockType::kSaturation, {"limits"}},
      {BlockType::kTransferFunction, {"numerator", "denominator"}},
      {BlockType::kStateSpace, {"A", "B", "C"}},
      {BlockType::kDiscreteTransferFunction, {"numerator", "denominator", "sample_period"}},
      {BlockType::kDiscreteStateSpace, {"A", "B", "C", "sample_period"}},
      {BlockType::kDiscretePid, {"sample_period"}},
      {BlockType::kOnOff, {"on_threshold"}},
      {BlockType::kPwm, {"sample_period", "level"}},
      {BlockType::kPlugin, {"library"}},
  };
  return kKeys;
}

class ControllerReader : public SectionReader {
 public:
  ControllerReader(const std::string& file, Diagnostics* diagnostics)
      : SectionReader(file, diagnostics) {}

  void ReadControllers(const Item& item, std::vector<ControllerSpec>* out);

 // Public inside this file: the editor's parsers (core/io/spec_field_parse.h) use them too.
  // A list of numbers (any unit); a scalar counts as a list of one when allow_scalar.
  bool NumberList(const Item& item, bool allow_scalar, std::vector<double>* values,
                  bool allow_inf = false) {
    values->clear();
    if (allow_scalar && item.node.IsScalar()) {
      double v = 0.0;
      if (!AnyQuantity(item, &v, allow_inf)) return false;
      values->push_back(v);
      return true;
    }
    if (item.IsNull() || !item.node.IsSequence()) {
      Error(item, "expected a list of numbers, got " + DescribeNode(item.node), "write [a, b, ...]");
      return false;
    }
    bool ok = true;
    for (size_t i = 0; i < item.node.size(); ++i) {
      double v = 0.0;
      ok = AnyQuantity(Child(item.node[i], item.field + "[" + std::to_string(i) + "]"), &v, allow_inf) && ok;
      values->push_back(v);
    }
    return ok;
  }
  bool Limits(const Item& item, double* lower, double* upper) {
    std::vector<double> v;
    if (!NumberList(item, false, &v, true)) return false;
    if (v.size() != 2) {
      Error(item, "expected [lower, upper], got " + std::to_string(v.size()) + " values",
            "write [-0.1, 0.1]; use -inf or inf for no limit");
      return false;
    }
    *lower = v[0];
    *upper = v[1];
    return true;
  }
  // A matrix inline ([[..], ..]; a scalar is 1 x 1) or from {file: path}.
  bool Matrix(const Item& item, Eigen::MatrixXd* value) {
    if (item.node.IsScalar()) {
      double v = 0.0;
      if (!AnyQuantity(item, &v)) return false;
      *value = Eigen::MatrixXd::Constant(1, 1, v);
      return true;
    }
    std::string origin;
    auto element = [this](const Item& e, double* x) { return AnyQuantity(e, x); };
    return SectionReader::Matrix(item, element, value, &origin);
  }
  bool Ref(const Item& item, SignalRef* ref) {
    if (!ExpectScalar(item, "a signal or block name")) return false;
    ref->name = item.node.Scalar();
    ref->loc = item.loc;
    if (ref->name.empty()) {
      Error(item, "empty signal name");
      return false;
    }
    return true;
  }

  void ReadController(const Item& item, ControllerSpec* controller);
  void ReadBlock(const Item& item, BlockSpec* block);
  void ReadTypedKeys(const Fields& f, BlockSpec* block);
  void ReadInputs(const Item& item, bool plugin, BlockSpec* block);
  void ReadRoles(const Item& item, control::ControllerRolesSpec* roles);
  void ReadOutputs(const Item& item, const std::string& field, ControllerSpec* controller);
};

void ControllerReader::ReadControllers(const Item& item, std::vector<ControllerSpec>* out) {
  if (item.IsNull()) return;
  if (!item.node.IsSequence()) {
    Error(item, "expected a list of controllers, got " + DescribeNode(item.node),
          "write each controller as an item '- name: ...'");
    return;
  }
  std::map<std::string, int> lines;
  for (size_t i = 0; i < item.node.size(); ++i) {
    ControllerSpec c;
    ReadController(Child(item.node[i], "controllers[" + std::to_string(i) + "]"), &c);
    if (!c.name.empty()) {
      if (lines.count(c.name))
        diags_->Error(c.loc, "controllers[" + c.name + "]",
                      "duplicate controller name " + Quote(c.name) + " (first at line " +
                          std::to_string(lines[c.name]) + ")", "give each controller its own name");
      else
        lines[c.name] = c.loc.line;
    }
    out->push_back(std::move(c));
  }
}

void ControllerReader::ReadController(const Item& raw, ControllerSpec* c) {
  Item item = raw;
  c->loc = item.loc;
  if (!item.node.IsMap()) {
    Error(item, "expected a controller (a map with name, blocks, outputs), got " + DescribeNode(item.node));
    return;
  }
  const YAML::Node name_node = item.node["name"];
  if (name_node.IsDefined() && name_node.IsScalar() && IsValidName(name_node.Scalar()))
    item.field = "controllers[" + name_node.Scalar() + "]";
  Fields f;
  if (!MapEntries(item, {"name", "blocks", "outputs", "roles"}, "a controller", &f)) return;
  if (const Item* n = Find(f, "name")) Name(*n, "controller", &c->name);
  else Error(item, "controller has no name", "add 'name: attitude'");
  if (const Item* blocks = Find(f, "blocks")) {
    if (!blocks->node.IsSequence()) {
      Error(*blocks, "expected a list of blocks, got " + DescribeNode(blocks->node),
            "write each block as an item '- {name: ..., type: ..., input: ...}'");
    } else {
      std::map<std::string, int> lines;
      for (size_t i = 0; i < blocks->node.size(); ++i) {
        BlockSpec b;
        ReadBlock(Child(blocks->node[i], item.field + ".blocks[" + std::to_string(i) + "]"), &b);
        if (!b.name.empty()) {
          if (lines.count(b.name))
            diags_->Error(b.loc, item.field + ".blocks[" + b.name + "]",
                          "duplicate block name " + Quote(b.name) + " (first at line " +
                              std::to_string(lines[b.name]) + ")", "give each block its own name");
          else
            lines[b.name] = b.loc.line;
        }
        c->blocks.push_back(std::move(b));
      }
    }
  }
  if (const Item* outputs = Find(f, "outputs")) ReadOutputs(*outputs, item.field, c);
  if (const Item* roles = Find(f, "roles")) ReadRoles(*roles, &c->roles);
}

void ControllerReader::ReadOutputs(const Item& item, const std::string&, ControllerSpec* c) {
  const Item* outputs = &item;
  Fields of;
  std::vector<std::string> order;
  if (MapEntries(*outputs, {}, "the outputs map (command: source)", &of, &order)) {
    for (const std::string& command : order) {
      const Item& value = of[command];
      control::CommandOutputSpec out;
      out.command = command;
      out.loc = value.loc;
      for (auto it = outputs->node.begin(); it != outputs->node.end(); ++it)
        if (it->first.IsScalar() && it->first.Scalar() == command) out.loc = Loc(it->first);
      if (Ref(value, &out.source)) c->outputs.push_back(out);
    }
  }
}

void ControllerReader::ReadRoles(const Item& item, control::ControllerRolesSpec* roles) {
  roles->declared = true;
  roles->loc = item.loc;
  Fields f;
  if (!MapEntries(item, {"sensor_signals", "control_outputs", "plant_inputs", "sensor_noise"},
                  "roles", &f))
    return;
  auto names = [&](const char* key, std::vector<std::string>* out) {
    const Item* list = Find(f, key);
    if (list == nullptr) return;
    if (list->node.IsScalar()) {
      out->push_back(list->node.Scalar());
      return;
    }
    if (!list->node.IsSequence()) {
      Error(*list, "expected a list of names, got " + DescribeNode(list->node));
      return;
    }
    for (size_t i = 0; i < list->node.size(); ++i) {
      const Item e = Child(list->node[i], list->field + "[" + std::to_string(i) + "]");
      if (ExpectScalar(e, "a name")) out->push_back(e.node.Scalar());
    }
  };
  names("sensor_signals", &roles->sensor_signals);
  names("control_outputs", &roles->control_outputs);
  names("plant_inputs", &roles->plant_inputs);
  names("sensor_noise", &roles->sensor_noise);
}

void ControllerReader::ReadInputs(const Item& item, bool plugin, BlockSpec* b) {
  b->field_locs["input"] = item.loc;
  if (item.node.IsMap()) {
    if (!plugin) {
      Error(item, "a map of inputs is only for plugin blocks", "write 'input: name' or 'input: [a, b]'");
      return;
    }
    Fields f;
    std::vector<std::string> order;
    if (!MapEntries(item, {}, "the plugin inputs (port: signal)", &f, &order)) return;
    for (const std::string& port : order) {
      SignalRef r;
      if (Ref(f[port], &r)) {
        r.port = port;
        b->inputs.push_back(r);
      }
    }
    return;
  }
  if (plugin) {
    Error(item, "plugin inputs are a map {port: signal}", "write 'input: {q_w: sensor.st.q_w, ...}'");
    return;
  }
  if (item.node.IsSequence()) {
    for (size_t i = 0; i < item.node.size(); ++i) {
      SignalRef r;
      if (Ref(Child(item.node[i], item.field + "[" + std::to_string(i) + "]"), &r))
        b->inputs.push_back(r);
    }
    return;
  }
  SignalRef r;
  if (Ref(item, &r)) b->inputs.push_back(r);
}

void ControllerReader::ReadBlock(const Item& raw, BlockSpec* b) {
  Item item = raw;
  b->loc = item.loc;
  if (!item.node.IsMap()) {
    Error(item, "expected a block (a map with name, type, input, ...), got " + DescribeNode(item.node));
    return;
  }
  const YAML::Node name_node = item.node["name"];
  const std::string parent = item.field.substr(0, item.field.rfind(".blocks["));
  if (name_node.IsDefined() && name_node.IsScalar() && IsValidName(name_node.Scalar()))
    item.field = parent + ".blocks[" + name_node.Scalar() + "]";
  std::vector<std::string> allowed = {"name", "type", "input"};
  std::set<std::string> every;
  for (const auto& [type, keys] : TypeKeys()) every.insert(keys.begin(), keys.end());
  allowed.insert(allowed.end(), every.begin(), every.end());
  Fields f;
  if (!MapEntries(item, allowed, "a block", &f)) return;
  for (const auto& [key, value] : f) b->field_locs[key] = value.loc;
  if (const Item* n = Find(f, "name")) Name(*n, "block", &b->name);
  else Error(item, "block has no name", "add 'name: ...'");
  const Item* type = Find(f, "type");
  if (type == nullptr) {
    Error(item, "block has no type", "add 'type:' " + ListWords(control::BlockTypeNames()));
    return;
  }
  std::string kind;
  if (!Choice(*type, control::BlockTypeNames(), &kind)) return;
  const auto& names = control::BlockTypeNames();
  b->type = static_cast<BlockType>(std::find(names.begin(), names.end(), kind) - names.begin());
  const std::vector<std::string>& keys = TypeKeys().at(b->type);
  for (const auto& [key, value] : f) {
    if (key == "name" || key == "type" || key == "input") continue;
    if (std::find(keys.begin(), keys.end(), key) == keys.end())
      Error(value, "key '" + key + "' is not used by block type " + kind,
            "keys of " + kind + ": " + ListWords(keys));
  }
  auto required = RequiredKeys().find(b->type);
  if (required != RequiredKeys().end())
    for (const std::string& key : required->second)
      if (Find(f, key) == nullptr) Error(item, "block type " + kind + " needs '" + key + "'");
  if (const Item* in = Find(f, "input")) ReadInputs(*in, b->type == BlockType::kPlugin, b);
  ReadTypedKeys(f, b);
}

// The keys of b->type present in `f` (all but name, type and input).
void ControllerReader::ReadTypedKeys(const Fields& f, BlockSpec* b) {
  auto any = [&](const char* key, double* v, bool allow_inf = false) {
    if (const Item* i = Find(f, key)) AnyQuantity(*i, v, allow_inf);
  };
  auto quantity = [&](const char* key, const Dimension& d, double* v) {
    if (const Item* i = Find(f, key)) Quantity(*i, d, v);
  };
  auto matrix = [&](const char* key, Eigen::MatrixXd* m) {
    if (const Item* i = Find(f, key)) Matrix(*i, m);
  };
  auto vector = [&](const char* key, Eigen::VectorXd* v) {
    if (const Item* i = Find(f, key)) {
      std::vector<double> values;
      if (NumberList(*i, true, &values))
        *v = Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
    }
  };
  switch (b->type) {
    case BlockType::kGain: matrix("gain", &b->gain); break;
    case BlockType::kSum:
      if (const Item* s = Find(f, "signs")) {
        if (s->node.IsScalar() && !s->node.Scalar().empty() &&
            s->node.Scalar().find_first_not_of("+-") == std::string::npos) {
          for (char c : s->node.Scalar()) b->signs.push_back(c == '+' ? 1.0 : -1.0);
        } else {
          NumberList(*s, false, &b->signs);
        }
      }
      break;
    case BlockType::kConstant: vector("value", &b->value); break;
    case BlockType::kFunction:
      if (const Item* fn = Find(f, "function")) ReadTimeFunction(*fn, nullptr, "time function", &b->function);
      break;
    case BlockType::kPid:
    case BlockType::kDiscretePid: {
      any("kp", &b->pid.kp);
      any("ki", &b->pid.ki);
      any("kd", &b->pid.kd);
      quantity("derivative_time_constant", kTime, &b->pid.derivative_time_constant);
      if (const Item* l = Find(f, "limits")) Limits(*l, &b->pid.output_min, &b->pid.output_max);
      if (const Item* a = Find(f, "anti_windup")) {
        std::string mode;
        if (Choice(*a, {"none", "clamp", "back_calculation"}, &mode))
          b->pid.anti_windup = mode == "none" ? control::AntiWindup::kNone
                               : mode == "clamp" ? control::AntiWindup::kClamp
                                                 : control::AntiWindup::kBackCalculation;
      }
      quantity("tracking_gain", kPerTime, &b->pid.tracking_gain);
      any("integral0", &b->pid.integral0);
      break;
    }
    case BlockType::kSaturation:
      if (const Item* l = Find(f, "limits")) Limits(*l, &b->lower, &b->upper);
      break;
    case BlockType::kDeadband:
      if (const Item* l = Find(f, "band")) Limits(*l, &b->lower, &b->upper);
      break;
    case BlockType::kRateLimit:
      any("rising", &b->rising_rate, true);
      b->falling_rate = b->rising_rate;
      any("falling", &b->falling_rate, true);
      quantity("time_constant", kTime, &b->time_constant);
      any("initial", &b->initial_output);
      break;
    case BlockType::kTransferFunction:
    case BlockType::kDiscreteTransferFunction:
      if (const Item* n = Find(f, "numerator")) NumberList(*n, true, &b->numerator);
      if (const Item* d = Find(f, "denominator")) NumberList(*d, true, &b->denominator);
      break;
    case BlockType::kStateSpace:
    case BlockType::kDiscreteStateSpace:
      matrix("A", &b->A);
      matrix("B", &b->B);
      matrix("C", &b->C);
      matrix("D", &b->D);
      vector("x0", &b->x0);
      break;
    case BlockType::kOnOff:
      any("on_threshold", &b->on_threshold);
      any("off_threshold", &b->off_threshold);
      any("level", &b->level);
      break;
    case BlockType::kPwm:
      any("level", &b->level);
      quantity("min_on_time", kTime, &b->min_on_time);
      break;
    case BlockType::kPlugin: {
      if (const Item* l = Find(f, "library"))
        if (ExpectScalar(*l, "a shared-library path")) b->library = l->node.Scalar();
      if (const Item* p = Find(f, "parameters")) {
        Fields pf;
        std::vector<std::string> order;
        if (MapEntries(*p, {}, "plugin parameters (name: value)", &pf, &order))
          for (const std::string& key : order) {
            double v = 0.0;
            if (AnyQuantity(pf[key], &v)) b->parameters.emplace_back(key, v);
          }
      }
      break;
    }
  }
  quantity("sample_period", kTime, &b->sample_period);
  quantity("offset", kTime, &b->sample_offset);
}

// ---------------------------------------------------------------------------------------------
// Writer

void EmitList(YAML::Emitter& out, const std::vector<double>& v) {
  EmitVector(out, Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
}

void EmitPid(YAML::Emitter& out, const control::PidSpec& p) {
  EmitNumber(out, "kp", p.kp);
  EmitNumber(out, "ki", p.ki);
  EmitNumber(out, "kd", p.kd);
  EmitNumber(out, "derivative_time_constant", p.derivative_time_constant);
  out << YAML::Key << "limits" << YAML::Value;
  EmitList(out, {p.output_min, p.output_max});
  out << YAML::Key << "anti_windup" << YAML::Value
      << (p.anti_windup == control::AntiWindup::kNone    ? "none"
          : p.anti_windup == control::AntiWindup::kClamp ? "clamp"
                                                         : "back_calculation");
  if (p.tracking_gain >= 0.0) EmitNumber(out, "tracking_gain", p.tracking_gain);
  EmitNumber(out, "integral0", p.integral0);
}

void EmitBlock(YAML::Emitter& out, const BlockSpec& b) {
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << b.name;
  out << YAML::Key << "type" << YAML::Value << control::BlockTypeName(b.type);
  if (!b.inputs.empty()) {
    out << YAML::Key << "input" << YAML::Value;
    if (b.type == BlockType::kPlugin) {
      out << YAML::BeginMap;
      for (const SignalRef& r : b.inputs) out << YAML::Key << r.port << YAML::Value << r.name;
      out << YAML::EndMap;
    } else if (b.inputs.size() == 1) {
      out << b.inputs[0].name;
    } else {
      out << YAML::Flow << YAML::BeginSeq;
      for (const SignalRef& r : b.inputs) out << r.name;
      out << YAML::EndSeq;
    }
  }
  const bool sampled = b.type == BlockType::kDiscreteTransferFunction ||
                       b.type == BlockType::kDiscreteStateSpace ||
                       b.type == BlockType::kDiscretePid || b.type == BlockType::kPwm ||
                       (b.type == BlockType::kOnOff && b.sample_period != 0.0);
  switch (b.type) {
    case BlockType::kGain:
      out << YAML::Key << "gain" << YAML::Value;
      if (b.gain.rows() == 1 && b.gain.cols() == 1) out << FormatNumber(b.gain(0, 0));
      else EmitMatrix(out, b.gain);
      break;
    case BlockType::kSum:
      if (!b.signs.empty()) {
        bool unit = true;
        std::string text;
        for (double s : b.signs) {
          unit = unit && (s == 1.0 || s == -1.0);
          text += s > 0 ? '+' : '-';
        }
        out << YAML::Key << "signs" << YAML::Value;
        if (unit) out << YAML::DoubleQuoted << text;
        else EmitList(out, b.signs);
      }
      break;
    case BlockType::kConstant:
      out << YAML::Key << "value" << YAML::Value;
      if (b.value.size() == 1) out << FormatNumber(b.value(0));
      else EmitList(out, std::vector<double>(b.value.data(), b.value.data() + b.value.size()));
      break;
    case BlockType::kFunction:
      out << YAML::Key << "function" << YAML::Value;
      EmitTimeFunction(out, b.function);
      break;
    case BlockType::kPid:
    case BlockType::kDiscretePid:
      EmitPid(out, b.pid);
      break;
    case BlockType::kSaturation:
    case BlockType::kDeadband:
      out << YAML::Key << (b.type == BlockType::kSaturation ? "limits" : "band") << YAML::Value;
      EmitList(out, {b.lower, b.upper});
      break;
    case BlockType::kRateLimit:
      EmitNumber(out, "rising", b.rising_rate);
      EmitNumber(out, "falling", b.falling_rate);
      EmitNumber(out, "time_constant", b.time_constant);
      EmitNumber(out, "initial", b.initial_output);
      break;
    case BlockType::kTransferFunction:
    case BlockType::kDiscreteTransferFunction:
      out << YAML::Key << "numerator" << YAML::Value;
      EmitList(out, b.numerator);
      out << YAML::Key << "denominator" << YAML::Value;
      EmitList(out, b.denominator);
      break;
    case BlockType::kStateSpace:
    case BlockType::kDiscreteStateSpace:
      out << YAML::Key << "A" << YAML::Value;
      EmitMatrix(out, b.A);
      out << YAML::Key << "B" << YAML::Value;
      EmitMatrix(out, b.B);
      out << YAML::Key << "C" << YAML::Value;
      EmitMatrix(out, b.C);
      if (b.D.size() > 0) {
        out << YAML::Key << "D" << YAML::Value;
        EmitMatrix(out, b.D);
      }
      if (b.x0.size() > 0) {
        out << YAML::Key << "x0" << YAML::Value;
        EmitList(out, std::vector<double>(b.x0.data(), b.x0.data() + b.x0.size()));
      }
      break;
    case BlockType::kOnOff:
      EmitNumber(out, "on_threshold", b.on_threshold);
      if (b.off_threshold >= 0.0) EmitNumber(out, "off_threshold", b.off_threshold);
      EmitNumber(out, "level", b.level);
      break;
    case BlockType::kPwm:
      EmitNumber(out, "level", b.level);
      EmitNumber(out, "min_on_time", b.min_on_time);
      break;
    case BlockType::kPlugin:
      out << YAML::Key << "library" << YAML::Value << b.library;
      if (!b.parameters.empty()) {
        out << YAML::Key << "parameters" << YAML::Value << YAML::Flow << YAML::BeginMap;
        for (const auto& [name, value] : b.parameters) EmitNumber(out, name.c_str(), value);
        out << YAML::EndMap;
      }
      break;
  }
  if (sampled) {
    EmitNumber(out, "sample_period", b.sample_period);
    EmitNumber(out, "offset", b.sample_offset);
  }
  out << YAML::EndMap;
}

void EmitNames(YAML::Emitter& out, const char* key, const std::vector<std::string>& names) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const std::string& n : names) out << n;
  out << YAML::EndSeq;
}

}  // namespace

const std::vector<std::string>& ControllerSectionKeys() {
  static const std::vector<std::string> kKeys = {"controllers"};
  return kKeys;
}

void ReadControllerSection(const YAML::Node& root, const std::string& path,
                           Diagnostics* diagnostics,
                           std::vector<control::ControllerSpec>* controllers) {
  if (!root.IsMap() || !root["controllers"].IsDefined()) return;
  SourceLoc loc{path, 0, 0};
  for (auto it = root.begin(); it != root.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == "controllers") {
      const YAML::Mark mark = it->first.Mark();
      if (!mark.is_null()) loc = SourceLoc{path, mark.line + 1, mark.column + 1};
      break;
    }
  }
  ControllerReader reader(path, diagnostics);
  reader.ReadControllers(Item{root["controllers"], loc, "controllers"}, controllers);
}

void EmitControllerSection(const std::vector<control::ControllerSpec>& controllers,
                           YAML::Emitter* out_ptr) {
  if (controllers.empty()) return;
  YAML::Emitter& out = *out_ptr;
  out << YAML::Key << "controllers" << YAML::Value << YAML::BeginSeq;
  for (const ControllerSpec& c : controllers) {
    out << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << c.name;
    out << YAML::Key << "blocks" << YAML::Value << YAML::BeginSeq;
    for (const BlockSpec& b : c.blocks) EmitBlock(out, b);
    out << YAML::EndSeq;
    if (!c.outputs.empty()) {
      out << YAML::Key << "outputs" << YAML::Value << YAML::BeginMap;
      for (const control::CommandOutputSpec& o : c.outputs)
        out << YAML::Key << o.command << YAML::Value << o.source.name;
      out << YAML::EndMap;
    }
    if (c.roles.declared) {
      out << YAML::Key << "roles" << YAML::Value << YAML::BeginMap;
      EmitNames(out, "sensor_signals", c.roles.sensor_signals);
      EmitNames(out, "control_outputs", c.roles.control_outputs);
      EmitNames(out, "plant_inputs", c.roles.plant_inputs);
      EmitNames(out, "sensor_noise", c.roles.sensor_noise);
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

std::vector<control::ControllerSpec> ReadControllersText(const std::string& text,
                                                         const std::string& path,
                                                         Diagnostics* diagnostics) {
  std::vector<control::ControllerSpec> controllers;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    diagnostics->Error(SourceLoc{path, e.mark.line + 1, e.mark.column + 1}, "",
                       "YAML syntax error: " + e.msg);
    return controllers;
  }
  ReadControllerSection(root, path, diagnostics, &controllers);
  return controllers;
}

std::string FormatControllersText(const std::vector<control::ControllerSpec>& controllers) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  EmitControllerSection(controllers, &out);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

// ---------------------------------------------------------------------------------------------
// The editor's parsers (core/io/spec_field_parse.h): the reader above on one key.

namespace {

bool LoadFieldText(const std::string& text, YAML::Node* node, std::string* error, std::string* hint) {
  try {
    *node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    *error = "YAML syntax error: " + e.msg;
    hint->clear();
    return false;
  }
  return true;
}

// False with the first error of `d`.
bool NoErrors(const Diagnostics& d, std::string* error, std::string* hint) {
  for (const Diagnostic& x : d.items())
    if (x.severity == Severity::kError) {
      *error = x.message;
      *hint = x.hint;
      return false;
    }
  return true;
}

// node[a][b]... for the dotted path "a.b"; an undefined node if absent.
YAML::Node NodeAt(YAML::Node node, const std::string& path) {
  size_t start = 0;
  while (node.IsDefined() && start <= path.size()) {
    const size_t dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    node = node[part];
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return node;
}

std::string FlowText(const YAML::Node& node) {
  if (!node.IsDefined()) return "";
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

}  // namespace

bool ParseBlockKeyText(const std::string& key, const std::string& text, control::BlockSpec* block,
                       std::string* error, std::string* hint) {
  hint->clear();
  if (key != "input") {
    const std::vector<std::string>& keys = TypeKeys().at(block->type);
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
      const std::string kind = control::BlockTypeName(block->type);
      *error = "key '" + key + "' is not used by block type " + kind;
      *hint = "keys of " + kind + ": " + ListWords(keys);
      return false;
    }
  }
  YAML::Node node;
  if (!LoadFieldText(text, &node, error, hint)) return false;
  Diagnostics d;
  ControllerReader reader("", &d);
  const Item item{node, SourceLoc{}, key};
  BlockSpec scratch = *block;
  if (key == "input") {
    scratch.inputs.clear();
    reader.ReadInputs(item, scratch.type == BlockType::kPlugin, &scratch);
  } else {
    if (key == "signs") scratch.signs.clear();  // the reader appends to these
    if (key == "parameters") scratch.parameters.clear();
    reader.ReadTypedKeys({{key, item}}, &scratch);
  }
  if (!NoErrors(d, error, hint)) return false;
  // Only the key's members change: the reader's "falling defaults to rising" is for whole blocks.
  if (key == "rising") scratch.falling_rate = block->falling_rate;
  scratch.field_locs = block->field_locs;
  *block = std::move(scratch);
  return true;
}

std::string FormatBlockKeyText(const control::BlockSpec& block, const std::string& key) {
  YAML::Emitter out;
  EmitBlock(out, block);
  return FlowText(NodeAt(YAML::Load(out.c_str()), key));
}

bool ParseControllerKeyText(const std::string& key, const std::string& text,
                            control::ControllerSpec* controller, std::string* error,
                            std::string* hint) {
  hint->clear();
  YAML::Node node;
  if (!LoadFieldText(text, &node, error, hint)) return false;
  Diagnostics d;
  ControllerReader reader("", &d);
  ControllerSpec scratch = *controller;
  const std::string roles = "roles.";
  if (key == "outputs") {
    scratch.outputs.clear();
    reader.ReadOutputs(Item{node, SourceLoc{}, key}, "", &scratch);
  } else if (key.compare(0, roles.size(), roles) == 0) {
    const std::string list = key.substr(roles.size());
    YAML::Node map(YAML::NodeType::Map);
    map[list] = node;
    control::ControllerRolesSpec read;
    reader.ReadRoles(Item{map, SourceLoc{}, "roles"}, &read);
    std::vector<std::string>* target = list == "sensor_signals"    ? &read.sensor_signals
                                       : list == "control_outputs" ? &read.control_outputs
                                       : list == "plant_inputs"    ? &read.plant_inputs
                                                                   : &read.sensor_noise;
    std::vector<std::string>* dest = list == "sensor_signals"    ? &scratch.roles.sensor_signals
                                     : list == "control_outputs" ? &scratch.roles.control_outputs
                                     : list == "plant_inputs"    ? &scratch.roles.plant_inputs
                                                                 : &scratch.roles.sensor_noise;
    *dest = *target;
    scratch.roles.declared = true;
  } else {
    *error = "unknown controller key '" + key + "'";
    return false;
  }
  if (!NoErrors(d, error, hint)) return false;
  *controller = std::move(scratch);
  return true;
}

std::string FormatControllerKeyText(const control::ControllerSpec& controller, const std::string& key) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  EmitControllerSection({controller}, &out);
  out << YAML::EndMap;
  return FlowText(NodeAt(YAML::Load(out.c_str())["controllers"][0], key));
}

}  // namespace flexdyn::io
