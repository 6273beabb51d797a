// Field tables of the controllers, their blocks and the thermal models (docs/model-format.md
// "controllers", "thermal"). Values the file writes as lists, matrices, signal references or
// limits with inf are text fields in the file's own syntax, parsed by the reader's code
// (core/io/spec_field_parse.h): the editor accepts and rejects what the reader does.
#include <algorithm>

#include "core/io/spec_field_builders.h"
#include "core/io/spec_field_parse.h"
#include "core/io/spec_field_tables.h"
#include "core/model/spec_edit.h"

namespace flexdyn::io {
namespace {

using namespace fields;
using control::BlockSpec;
using control::BlockType;
using S = ModelSpec;
using Types = std::vector<BlockType>;

constexpr Dimension kPerTime{0, 0, -1, 0};

BlockSpec& Block(S& s, int flat) {
  const auto [c, b] = ControllerBlockOf(s, flat);
  return s.controllers.at(c).blocks.at(b);
}
const BlockSpec& Block(const S& s, int flat) { return Block(const_cast<S&>(s), flat); }

const Types kPidTypes = {BlockType::kPid, BlockType::kDiscretePid};
const Types kSampledTypes = {BlockType::kDiscreteTransferFunction, BlockType::kDiscreteStateSpace,
                             BlockType::kDiscretePid, BlockType::kOnOff, BlockType::kPwm};

FieldDescriptor For(FieldDescriptor f, Types types) {
  f.applies = [types](const S& s, int i) {
    return std::find(types.begin(), types.end(), Block(s, i).type) != types.end();
  };
  return f;
}

/// A key written in the file's syntax, as text. `probe` is a block type that has the key: typed
/// text is checked by parsing it into a block of that type (the item's own type in set()).
FieldDescriptor BlockText(const std::string& key, std::string label, Types types, std::string help) {
  FieldDescriptor f;
  f.key = key;
  f.label = std::move(label);
  f.kind = FieldKind::kText;
  f.help = std::move(help);
  f.get = [key](const S& s, int i) { return FieldValue(FormatBlockKeyText(Block(s, i), key)); };
  f.set = [key](S* s, int i, const FieldValue& v) {
    std::string error, hint;
    ParseBlockKeyText(key, std::get<std::string>(v), &Block(*s, i), &error, &hint);
  };
  const BlockType probe = types.front();
  f.parse = [key, probe](const S* s, int i, const std::string& text, FieldValue* value,
                         std::string* error, std::string* hint) {
    BlockSpec scratch;
    scratch.type = s != nullptr && i >= 0 && i < SectionSize(*s, SpecSection::kControllerBlock)
                       ? Block(*s, i).type
                       : probe;
    if (!ParseBlockKeyText(key, text, &scratch, error, hint)) return false;
    *value = FormatBlockKeyText(scratch, key);
    return true;
  };
  return For(f, types);
}

/// A number of the block (a PID gain, a threshold): typed text through the reader's read of the
/// key (any unit for signal-valued numbers, as the file allows).
FieldDescriptor BlockNumber(const std::string& key, std::string label, Dimension dimension,
                            double& (*ref)(BlockSpec&), Types types, std::string help) {
  FieldDescriptor f;
  f.key = key;
  f.label = std::move(label);
  f.kind = dimension == kDimensionless ? FieldKind::kNumber : FieldKind::kQuantity;
  f.dimension = dimension;
  f.help = std::move(help);
  f.get = [ref](const S& s, int i) { return FieldValue(ref(const_cast<BlockSpec&>(Block(s, i)))); };
  f.set = [ref](S* s, int i, const FieldValue& v) { ref(Block(*s, i)) = std::get<double>(v); };
  const BlockType probe = types.front();
  f.parse = [key, probe, ref](const S*, int, const std::string& text, FieldValue* value,
                              std::string* error, std::string* hint) {
    BlockSpec scratch;
    scratch.type = probe;
    if (!ParseBlockKeyText(key, text, &scratch, error, hint)) return false;
    *value = ref(scratch);
    return true;
  };
  return For(f, types);
}

control::ControllerSpec& Controller(S& s, int i) { return s.controllers.at(i); }

FieldDescriptor ControllerText(const std::string& key, std::string label, std::string help) {
  FieldDescriptor f;
  f.key = key;
  f.label = std::move(label);
  f.kind = FieldKind::kText;
  f.help = std::move(help);
  f.get = [key](const S& s, int i) {
    return FieldValue(FormatControllerKeyText(s.controllers.at(i), key));
  };
  f.set = [key](S* s, int i, const FieldValue& v) {
    std::string error, hint;
    ParseControllerKeyText(key, std::get<std::string>(v), &Controller(*s, i), &error, &hint);
  };
  f.parse = [key](const S*, int, const std::string& text, FieldValue* value, std::string* error,
                  std::string* hint) {
    control::ControllerSpec scratch;
    if (!ParseControllerKeyText(key, text, &scratch, error, hint)) return false;
    *value = FormatControllerKeyText(scratch, key);
    return true;
  };
  return f;
}

}  // namespace

std::vector<FieldDescriptor> MakeControllerFields() {
  std::vector<FieldDescriptor> fields = {
      Text("name", "Name", [](S& s, int i) -> std::string& { return s.controllers[i].name; },
           "controller name"),
      ControllerText("outputs", "Outputs",
                     "commands written by the controller, {command: source, ...}: e.g. "
                     "{wheel.rw1.torque: \"distribution[0]\"}; the source is a block output, 1 wide"),
  };
  FieldDescriptor roles = Flag("roles", "Declare roles", nullptr,
                               "declare the plant/controller partition (CR-144020 eqs. III-29, III-30); "
                               "off: sensors read and commands written");
  roles.get = [](const S& s, int i) { return FieldValue(s.controllers[i].roles.declared); };
  roles.set = [](S* s, int i, const FieldValue& v) {
    control::ControllerRolesSpec& r = s->controllers[i].roles;
    if (std::get<bool>(v)) r.declared = true;
    else r = control::ControllerRolesSpec{};
  };
  fields.push_back(roles);
  const char* kRoles[][3] = {
      {"sensor_signals", "Sensor signals", "X_ss: plant sensor signals the controller reads"},
      {"control_outputs", "Control outputs", "B: commands the controller writes"},
      {"plant_inputs", "Plant inputs", "R_T: commands at which an external plant input is injected"},
      {"sensor_noise", "Sensor noise", "R_s: sensor signals at which noise is injected"}};
  for (const auto& r : kRoles) {
    FieldDescriptor f = ControllerText(std::string("roles.") + r[0], r[1],
                                       std::string(r[2]) + ", a list of names [a, b]");
    f.applies = [](const S& s, int i) { return s.controllers[i].roles.declared; };
    fields.push_back(Group(f, "roles"));
  }
  return fields;
}

std::vector<FieldDescriptor> MakeControllerBlockFields() {
  using T = BlockType;
  Types every;
  for (int k = 0; k <= static_cast<int>(T::kPlugin); ++k) every.push_back(T(k));
  Types with_input;
  for (T t : every)
    if (t != T::kConstant && t != T::kFunction) with_input.push_back(t);
  std::vector<FieldDescriptor> fields;
  fields.push_back(Text("name", "Name", [](S& s, int i) -> std::string& { return Block(s, i).name; },
                        "block name, unique in its controller"));
  // The keys of a block depend on its type: a new type resets them to its defaults (name and
  // inputs stay). The workbench applies it as a whole-spec edit so that undo restores them.
  fields.push_back(Choice("type", "Type", control::BlockTypeNames(),
                          [](const S& s, int i) { return static_cast<int>(Block(s, i).type); },
                          [](S* s, int i, int k) { SetControllerBlockType(s, i, T(k)); },
                          "block type; changing it resets the block's parameters to the type's defaults"));

  FieldDescriptor input = BlockText(
      "input", "Input", with_input,
      "signal references: a name or [a, b] (\"blk\", \"blk[k]\", \"control.<controller>.<blk>\", "
      "an engine signal such as sensor.st.w_x, \"time\"); plugin blocks {port: signal}");
  // Plugins take a map {port: signal}: probe as a plugin when the text is a map.
  input.parse = [](const S* s, int i, const std::string& text, FieldValue* value, std::string* error,
                   std::string* hint) {
    BlockSpec scratch;
    const bool known = s != nullptr && i >= 0 && i < SectionSize(*s, SpecSection::kControllerBlock);
    const size_t first = text.find_first_not_of(" \t");
    scratch.type = known ? Block(*s, i).type
                         : (first != std::string::npos && text[first] == '{' ? T::kPlugin : T::kGain);
    if (!ParseBlockKeyText("input", text, &scratch, error, hint)) return false;
    *value = FormatBlockKeyText(scratch, "input");
    return true;
  };
  fields.push_back(input);

  fields.push_back(BlockText("gain", "Gain K", {T::kGain},
                             "a scalar (elementwise) or a matrix [[k11, k12], [k21, k22]] (p x m)"));
  fields.push_back(BlockText("signs", "Signs", {T::kSum}, "\"+-\" or [1, -1]: one sign per input"));
  fields.push_back(BlockText("value", "Value", {T::kConstant}, "a number or a list [v1, v2, ...]"));
  FieldDescriptor function;
  function.key = "function";
  function.label = "Function";
  function.kind = FieldKind::kLoadFunction;
  function.help = "y = f(t): a value or a function of time as for loads (SI numbers)";
  function.get = [](const S& s, int i) { return FieldValue(Block(s, i).function); };
  function.set = [](S* s, int i, const FieldValue& v) { Block(*s, i).function = std::get<LoadFunctionSpec>(v); };
  fields.push_back(For(function, {T::kFunction}));

  auto pid = [&](FieldDescriptor f) { return Group(f, "PID"); };
  fields.push_back(pid(BlockNumber("kp", "kp", kDimensionless, [](BlockSpec& b) -> double& { return b.pid.kp; },
                                   kPidTypes, "proportional gain, output unit / input unit")));
  fields.push_back(pid(BlockNumber("ki", "ki", kDimensionless, [](BlockSpec& b) -> double& { return b.pid.ki; },
                                   kPidTypes, "integral gain, per s")));
  fields.push_back(pid(BlockNumber("kd", "kd", kDimensionless, [](BlockSpec& b) -> double& { return b.pid.kd; },
                                   kPidTypes, "derivative gain, times s")));
  fields.push_back(pid(BlockNumber("derivative_time_constant", "Derivative filter", kTime,
                                   [](BlockSpec& b) -> double& { return b.pid.derivative_time_constant; },
                                   kPidTypes, "T of D = kd s/(T s + 1) e; > 0 for continuous kd != 0")));
  // "limits" is the PID's output limits and the saturation's [lower, upper]: one key, one field.
  FieldDescriptor limits = BlockText("limits", "Limits", {T::kPid, T::kDiscretePid, T::kSaturation},
                                     "[lower, upper]; -inf or inf for no limit");
  fields.push_back(limits);
  fields.push_back(pid(For(Choice("anti_windup", "Anti-windup", {"none", "clamp", "back_calculation"},
                                  [](const S& s, int i) { return static_cast<int>(Block(s, i).pid.anti_windup); },
                                  [](S* s, int i, int k) { Block(*s, i).pid.anti_windup = control::AntiWindup(k); },
                                  "none, clamp (conditional integration) or back_calculation"),
                           kPidTypes)));
  FieldDescriptor tracking = BlockNumber("tracking_gain", "Tracking gain", kPerTime,
                                         [](BlockSpec& b) -> double& { return b.pid.tracking_gain; },
                                         kPidTypes, "back calculation gain; < 0: the default ki/kp (or 1)");
  tracking.set = [](S* s, int i, const FieldValue& v) {
    const double g = std::get<double>(v);
    Block(*s, i).pid.tracking_gain = g < 0 ? -1.0 : g;  // the file knows only "given" or "default"
  };
  fields.push_back(pid(tracking));
  fields.push_back(pid(BlockNumber("integral0", "Initial integral", kDimensionless,
                                   [](BlockSpec& b) -> double& { return b.pid.integral0; }, kPidTypes,
                                   "I at t = 0, output unit")));

  fields.push_back(BlockText("band", "Band", {T::kDeadband}, "[lower, upper]: the output is 0 inside"));
  fields.push_back(BlockText("rising", "Rising rate", {T::kRateLimit}, "largest rate of increase, unit/s (inf: none)"));
  fields.push_back(BlockText("falling", "Falling rate", {T::kRateLimit}, "largest rate of decrease, unit/s (default: rising)"));
  fields.push_back(BlockNumber("time_constant", "Time constant", kTime,
                               [](BlockSpec& b) -> double& { return b.time_constant; }, {T::kRateLimit},
                               "tracking time constant"));
  fields.push_back(BlockNumber("initial", "Initial output", kDimensionless,
                               [](BlockSpec& b) -> double& { return b.initial_output; }, {T::kRateLimit},
                               "y(0)"));
  const Types tf = {T::kTransferFunction, T::kDiscreteTransferFunction};
  fields.push_back(BlockText("numerator", "Numerator", tf,
                             "coefficients in decreasing powers of s (or z): [2, 1] is 2 s + 1"));
  fields.push_back(BlockText("denominator", "Denominator", tf, "coefficients in decreasing powers"));
  const Types ss = {T::kStateSpace, T::kDiscreteStateSpace};
  fields.push_back(BlockText("A", "A", ss, "state matrix [[..], ..] (n x n)"));
  fields.push_back(BlockText("B", "B", ss, "input matrix (n x m)"));
  fields.push_back(BlockText("C", "C", ss, "output matrix (p x n)"));
  fields.push_back(BlockText("D", "D", ss, "feedthrough (p x m); empty = zeros"));
  fields.push_back(BlockText("x0", "x0", ss, "initial state [..]; empty = zeros"));
  fields.push_back(BlockNumber("on_threshold", "On threshold", kDimensionless,
                               [](BlockSpec& b) -> double& { return b.on_threshold; }, {T::kOnOff},
                               "on above this |u|"));
  fields.push_back(BlockNumber("off_threshold", "Off threshold", kDimensionless,
                               [](BlockSpec& b) -> double& { return b.off_threshold; }, {T::kOnOff},
                               "off again below this (<= on_threshold); < 0: same as on_threshold"));
  fields.push_back(BlockNumber("level", "Level", kDimensionless, [](BlockSpec& b) -> double& { return b.level; },
                               {T::kOnOff, T::kPwm}, "output when on (+-level), e.g. the thrust"));
  fields.push_back(BlockNumber("min_on_time", "Minimum on-time", kTime,
                               [](BlockSpec& b) -> double& { return b.min_on_time; }, {T::kPwm},
                               "pulses shorter than this are dropped"));
  fields.push_back(Text("library", "Library", nullptr, "shared-library path, relative to the model file"));
  fields.back().get = [](const S& s, int i) { return FieldValue(Block(s, i).library); };
  fields.back().set = [](S* s, int i, const FieldValue& v) { Block(*s, i).library = std::get<std::string>(v); };
  fields.back() = For(fields.back(), {T::kPlugin});
  fields.push_back(BlockText("parameters", "Parameters", {T::kPlugin}, "{name: value, ...} passed to the plugin (SI)"));
  auto sampled = [](FieldDescriptor f) { return Group(f, "sampling"); };
  fields.push_back(sampled(BlockNumber("sample_period", "Sample period", kTime,
                                       [](BlockSpec& b) -> double& { return b.sample_period; }, kSampledTypes,
                                       "sample hits at offset + k * sample_period")));
  fields.push_back(sampled(BlockNumber("offset", "Offset", kTime,
                                       [](BlockSpec& b) -> double& { return b.sample_offset; }, kSampledTypes,
                                       "time of the first sample hit")));
  return fields;
}

std::vector<FieldDescriptor> MakeThermalFields() {
  auto sun = [](FieldDescriptor f) {
    f.applies = [](const S& s, int i) { return s.thermal[i].law == ThermalSpec::Law::kSunAngle; };
    return f;
  };
  std::vector<FieldDescriptor> fields = {
      NameRef("body", "Body", SpecSection::kBody, false,
              [](S& s, int i) -> std::string& { return s.thermal[i].body; }, "a flexible body"),
      Choice("model", "Model", {"sun_angle", "command"},
             [](const S& s, int i) { return static_cast<int>(s.thermal[i].law); },
             [](S* s, int i, int k) { s->thermal[i].law = ThermalSpec::Law(k); },
             "sun_angle: xi_thermal = xi_sun max(0, n . s); command: a controller writes "
             "thermal.<body>.xi1..N"),
      sun(NameRef("sensor", "Sensor", SpecSection::kSensor, false,
                  [](S& s, int i) -> std::string& { return s.thermal[i].sensor; },
                  "the sensor whose triad gives the sun-facing normal n")),
      sun(Choice("normal", "Normal", {"l", "m", "n"},
                 [](const S& s, int i) { return s.thermal[i].normal_axis; },
                 [](S* s, int i, int k) { s->thermal[i].normal_axis = k; }, "the axis of the sensor triad that is n")),
  };
  FieldDescriptor xi = Text("xi_sun", "xi_sun", nullptr,
                            "thermal modal deformation in full, normal sun: [xi1, xi2, ...] (N values)");
  xi.get = [](const S& s, int i) { return FieldValue(FormatVectorText(s.thermal[i].xi_sun)); };
  xi.set = [](S* s, int i, const FieldValue& v) {
    std::string error, hint;
    ParseThermalXiSunText(std::get<std::string>(v), &s->thermal[i].xi_sun, &error, &hint);
  };
  xi.parse = [](const S*, int, const std::string& text, FieldValue* value, std::string* error,
                std::string* hint) {
    Eigen::VectorXd v;
    if (!ParseThermalXiSunText(text, &v, error, hint)) return false;
    *value = FormatVectorText(v);
    return true;
  };
  fields.push_back(sun(xi));
  return fields;
}

}  // namespace flexdyn::io
