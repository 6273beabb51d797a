#include "core/io/function_fields.h"

#include <algorithm>
#include <sstream>

#include "core/io/yaml_section.h"

namespace flexdyn::io {
namespace {

using LoadKind = LoadFunctionSpec::Kind;
using TimeKind = TimeFunctionSpec::Kind;

bool IsLoad(const FieldValue& v) { return std::holds_alternative<LoadFunctionSpec>(v); }

// The time-function part of a value: the prescribed motion itself, or a load's `function`.
const TimeFunctionSpec& TimePart(const FieldValue& v) {
  if (const auto* t = std::get_if<TimeFunctionSpec>(&v)) return *t;
  return std::get<LoadFunctionSpec>(v).function;
}
TimeFunctionSpec& TimePart(FieldValue* v) {
  if (auto* t = std::get_if<TimeFunctionSpec>(v)) return *t;
  return std::get<LoadFunctionSpec>(*v).function;
}

FieldDescriptor Describe(const std::string& key, const std::string& label, const Dimension& dim,
                         const std::string& help) {
  FieldDescriptor f;
  f.key = key;
  f.label = label;
  f.kind = dim == kDimensionless ? FieldKind::kNumber : FieldKind::kQuantity;
  f.dimension = dim;
  f.help = help;
  return f;
}

FunctionParameter LoadParameter(const std::string& key, const std::string& label,
                                const Dimension& dim, double LoadFunctionSpec::*member,
                                const std::string& help) {
  FunctionParameter p;
  p.field = Describe(key, label, dim, help);
  p.get = [member](const FieldValue& v) { return std::get<LoadFunctionSpec>(v).*member; };
  p.set = [member](FieldValue* v, double x) { std::get<LoadFunctionSpec>(*v).*member = x; };
  return p;
}

FunctionParameter TimeParameter(const std::string& key, const std::string& label,
                                const Dimension& dim, double TimeFunctionSpec::*member,
                                const std::string& help) {
  FunctionParameter p;
  p.field = Describe(key, label, dim, help);
  p.get = [member](const FieldValue& v) { return TimePart(v).*member; };
  p.set = [member](FieldValue* v, double x) { TimePart(v).*member = x; };
  return p;
}

FunctionParameter Positive(FunctionParameter p) {
  p.field.min = 0.0;
  p.field.min_exclusive = true;
  return p;
}

FunctionParameter NonNegative(FunctionParameter p) {
  p.field.min = 0.0;
  return p;
}

// Splits at `separator`, trimming blanks; "" gives no parts.
std::vector<std::string> Split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  if (text.find_first_not_of(" \t") == std::string::npos) return parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, separator)) {
    const size_t first = part.find_first_not_of(" \t");
    const size_t last = part.find_last_not_of(" \t");
    parts.push_back(first == std::string::npos ? "" : part.substr(first, last - first + 1));
  }
  if (text.back() == separator) parts.push_back("");
  return parts;
}

bool Quantity(const std::string& text, const Dimension& dim, const std::string& what, double* x,
              std::string* error) {
  std::string message, hint;
  if (ParseQuantity(text, dim, x, &message, &hint)) return true;
  *error = what + ": " + message + (hint.empty() ? "" : " (" + hint + ")");
  return false;
}

}  // namespace

std::vector<std::string> FunctionTypes(FieldKind kind) {
  if (kind == FieldKind::kTimeFunction)
    return {"constant_rate", "polynomial", "sinusoid", "spin_up", "table"};
  return {"constant", "step", "pulse_train", "ramp", "polynomial", "sinusoid", "table"};
}

std::string FunctionType(const FieldValue& value) {
  if (IsLoad(value)) {
    switch (std::get<LoadFunctionSpec>(value).kind) {
      case LoadKind::kConstant: return "constant";
      case LoadKind::kStep: return "step";
      case LoadKind::kPulseTrain: return "pulse_train";
      case LoadKind::kTimeFunction: break;
    }
  }
  switch (TimePart(value).kind) {
    case TimeKind::kConstantRate: return IsLoad(value) ? "ramp" : "constant_rate";
    case TimeKind::kPolynomial: return "polynomial";
    case TimeKind::kSinusoid: return "sinusoid";
    case TimeKind::kSpinUp: return "spin_up";
    case TimeKind::kTable: return "table";
  }
  return "";
}

bool SetFunctionType(FieldValue* value, const std::string& type) {
  const bool load = IsLoad(*value);
  const std::vector<std::string> types = FunctionTypes(load ? FieldKind::kLoadFunction
                                                            : FieldKind::kTimeFunction);
  if (std::find(types.begin(), types.end(), type) == types.end()) return false;
  if (load) {
    LoadFunctionSpec& f = std::get<LoadFunctionSpec>(*value);
    f.kind = type == "constant" ? LoadKind::kConstant
             : type == "step" ? LoadKind::kStep
             : type == "pulse_train" ? LoadKind::kPulseTrain
                                     : LoadKind::kTimeFunction;
    if (f.kind != LoadKind::kTimeFunction) return true;
  }
  TimeFunctionSpec& f = TimePart(value);
  f.kind = type == "polynomial" ? TimeKind::kPolynomial
           : type == "sinusoid" ? TimeKind::kSinusoid
           : type == "spin_up" ? TimeKind::kSpinUp
           : type == "table" ? TimeKind::kTable
                             : TimeKind::kConstantRate;
  if (f.kind == TimeKind::kPolynomial && f.coefficients.empty()) f.coefficients = {0.0};
  if (f.kind == TimeKind::kTable && f.table_time.size() < 2) {
    f.table_time = {0.0, 1.0};
    f.table_value = {0.0, 0.0};
  }
  return true;
}

std::vector<FunctionParameter> FunctionParameters(const std::string& type, const Dimension& unit) {
  using L = LoadFunctionSpec;
  using T = TimeFunctionSpec;
  const Dimension rate = unit / kTime;
  if (type == "constant") return {LoadParameter("value", "Value", unit, &L::value, "the value")};
  if (type == "step") {
    return {LoadParameter("time", "Time", kTime, &L::time, "time of the step, s"),
            LoadParameter("before", "Before", unit, &L::before, "value for t < time"),
            LoadParameter("after", "After", unit, &L::after, "value from t = time on")};
  }
  if (type == "pulse_train") {
    FunctionParameter count;
    count.field = Describe("count", "Count", kDimensionless, "number of pulses; 0 = unlimited");
    count.field.kind = FieldKind::kInteger;
    count.field.min = 0.0;
    count.get = [](const FieldValue& v) { return double(std::get<L>(v).count); };
    count.set = [](FieldValue* v, double x) { std::get<L>(*v).count = static_cast<int>(x); };
    return {LoadParameter("amplitude", "Amplitude", unit, &L::amplitude,
                          "value during a pulse, 0 between pulses"),
            LoadParameter("start", "Start", kTime, &L::start, "rise of the first pulse, s"),
            Positive(LoadParameter("width", "Width", kTime, &L::width, "pulse length, s, > 0")),
            NonNegative(LoadParameter("period", "Period", kTime, &L::period,
                                      "from one rise to the next, s, >= width; 0 = a single pulse")),
            count};
  }
  if (type == "ramp" || type == "constant_rate") {
    return {TimeParameter("value0", "Value at t = 0", unit, &T::value0, "the value at t = 0"),
            TimeParameter("rate", "Rate", rate, &T::rate, "value0 + rate t")};
  }
  if (type == "sinusoid") {
    return {TimeParameter("offset", "Offset", unit, &T::offset, "the mean value"),
            TimeParameter("amplitude", "Amplitude", unit, &T::amplitude,
                          "offset + amplitude sin(frequency t + phase)"),
            TimeParameter("frequency", "Frequency", kAngularRate, &T::frequency,
                          "rad/s; Hz allowed (0.5 Hz = pi rad/s)"),
            TimeParameter("phase", "Phase", kAngle, &T::phase, "phase at t = 0, rad")};
  }
  if (type == "spin_up") {
    return {TimeParameter("value0", "Value at t = 0", unit, &T::value0, "the value at t = 0"),
            TimeParameter("final_rate", "Final rate", rate, &T::final_rate,
                          "rate reached from rest over the duration (Kane-Ryan-Banerjee profile), "
                          "then held"),
            Positive(TimeParameter("duration", "Duration", kTime, &T::duration,
                                   "spin-up time, s, > 0"))};
  }
  return {};
}

std::string FunctionListKey(const std::string& type) {
  if (type == "polynomial") return "coefficients";
  if (type == "table") return "table";
  return "";
}

std::string FormatFunctionList(const FieldValue& value) {
  const std::string type = FunctionType(value);
  const TimeFunctionSpec& f = TimePart(value);
  std::string text;
  if (type == "polynomial") {
    for (size_t k = 0; k < f.coefficients.size(); ++k)
      text += (k ? ", " : "") + FormatNumber(f.coefficients[k]);
  } else if (type == "table") {
    for (size_t i = 0; i < f.table_time.size() && i < f.table_value.size(); ++i)
      text += (i ? "; " : "") + FormatNumber(f.table_time[i]) + ", " + FormatNumber(f.table_value[i]);
  }
  return text;
}

bool ParseFunctionList(const std::string& text, const Dimension& unit, FieldValue* value,
                       std::string* error) {
  const std::string type = FunctionType(*value);
  if (type == "polynomial") {
    // Coefficient k has the unit of the value divided by s^k, as in the reader.
    const std::vector<std::string> parts = Split(text, ',');
    if (parts.empty()) {
      *error = "polynomial needs a non-empty list of coefficients";
      return false;
    }
    std::vector<double> c(parts.size());
    for (size_t k = 0; k < parts.size(); ++k)
      if (!Quantity(parts[k], unit / kTime.Pow(static_cast<int>(k)), "c" + std::to_string(k),
                    &c[k], error))
        return false;
    TimePart(value).coefficients = c;
    return true;
  }
  if (type == "table") {
    const std::vector<std::string> rows = Split(text, ';');
    std::vector<double> t(rows.size()), v(rows.size());
    for (size_t i = 0; i < rows.size(); ++i) {
      const std::vector<std::string> pair = Split(rows[i], ',');
      const std::string row = "row " + std::to_string(i);
      if (pair.size() != 2) {
        *error = row + ": expected 't, value', got '" + rows[i] + "'";
        return false;
      }
      if (!Quantity(pair[0], kTime, row + " t", &t[i], error) ||
          !Quantity(pair[1], unit, row + " value", &v[i], error))
        return false;
    }
    if (rows.size() < 2) {
      *error = "table needs at least 2 rows, got " + std::to_string(rows.size());
      return false;
    }
    for (size_t i = 1; i < t.size(); ++i) {
      if (!(t[i] > t[i - 1])) {
        *error = "table times must increase strictly; row " + std::to_string(i) +
                 " does not exceed row " + std::to_string(i - 1);
        return false;
      }
    }
    TimePart(value).table_time = t;
    TimePart(value).table_value = v;
    return true;
  }
  *error = "type " + type + " has no list";
  return false;
}

std::string FormatFunctionText(const FieldValue& value) {
  YAML::Emitter out;
  if (const auto* load = std::get_if<LoadFunctionSpec>(&value)) {
    EmitTimeFunction(out, *load);
  } else {
    out << YAML::Flow << YAML::BeginMap;
    EmitTimeFunctionKeys(out, std::get<TimeFunctionSpec>(value), "constant_rate");
    out << YAML::EndMap;
  }
  return out.c_str();
}

}  // namespace flexdyn::io
