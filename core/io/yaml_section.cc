#include "core/io/yaml_section.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

#include "core/io/matrix_file.h"

namespace flexdyn::io {

std::string DescribeNode(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Scalar: return Quote(n.Scalar());
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
  }
  return "something else";
}

std::string FormatNumber(double x) {
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  char buffer[64];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof(buffer), x);
  return std::string(buffer, r.ptr);
}

SourceLoc SectionReader::Loc(const YAML::Node& node) const {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null() || mark.line < 0) return SourceLoc{file_, 0, 0};
  return SourceLoc{file_, mark.line + 1, mark.column + 1};
}

bool SectionReader::MapEntries(const Item& item, const std::vector<std::string>& allowed,
                               const std::string& what, Fields* fields,
                               std::vector<std::string>* order) {
  fields->clear();
  if (item.IsNull()) return true;
  if (!item.node.IsMap()) {
    Error(item, "expected " + what + ", got " + DescribeNode(item.node),
          "write it as 'key: value' lines indented below, or {key: value, ...}");
    return false;
  }
  for (auto it = item.node.begin(); it != item.node.end(); ++it) {
    const YAML::Node key = it->first;
    const SourceLoc key_loc = Loc(key);
    if (!key.IsScalar()) {
      diags_->Error(key_loc, item.field, "map keys must be plain words, got " + DescribeNode(key));
      continue;
    }
    const std::string name = key.Scalar();
    const std::string field = item.field.empty() ? name : item.field + "." + name;
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      const std::string guess = ClosestMatch(name, allowed);
      diags_->Error(key_loc, field, "unknown key " + Quote(name) + " in " + what,
                    guess.empty() ? "allowed keys: " + ListWords(allowed)
                                  : "did you mean '" + guess + "'?");
      continue;
    }
    if (fields->count(name)) {
      diags_->Error(key_loc, field,
                    "duplicate key " + Quote(name) + " (first given at line " +
                        std::to_string((*fields)[name].loc.line) + ")",
                    "give each key once");
      continue;
    }
    const YAML::Node value = it->second;
    (*fields)[name] = Item{value, value.IsScalar() ? Loc(value) : key_loc, field};
    if (order != nullptr) order->push_back(name);
  }
  return true;
}

bool SectionReader::ExpectScalar(const Item& item, const std::string& expected) {
  if (item.IsNull()) {
    Error(item, "value missing: expected " + expected, "write the value after the ':'");
    return false;
  }
  if (!item.node.IsScalar()) {
    Error(item, "expected " + expected + ", got " + DescribeNode(item.node),
          item.node.IsSequence() ? "write a single value, not a list"
                                 : "write a single value, not a map");
    return false;
  }
  return true;
}

bool SectionReader::Quantity(const Item& item, const Dimension& dimension, double* value) {
  if (!ExpectScalar(item, DescribeDimension(dimension))) return false;
  std::string error, hint;
  if (!ParseQuantity(item.node.Scalar(), dimension, value, &error, &hint)) {
    Error(item, error, hint);
    return false;
  }
  return true;
}

bool SectionReader::Integer(const Item& item, int* value) {
  if (!ExpectScalar(item, "an integer")) return false;
  const std::string& s = item.node.Scalar();
  const char* first = s.data();
  const char* last = first + s.size();
  if (first < last && *first == '+') ++first;
  int v = 0;
  const std::from_chars_result r = std::from_chars(first, last, v);
  if (first == last || r.ec != std::errc() || r.ptr != last) {
    Error(item, "expected an integer, got " + Quote(s), "write a whole number such as 3");
    return false;
  }
  *value = v;
  return true;
}

bool SectionReader::Boolean(const Item& item, bool* value) {
  if (!ExpectScalar(item, "true or false")) return false;
  std::string s = item.node.Scalar();
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (s == "true" || s == "yes" || s == "on") {
    *value = true;
    return true;
  }
  if (s == "false" || s == "no" || s == "off") {
    *value = false;
    return true;
  }
  Error(item, "expected true or false, got " + Quote(item.node.Scalar()));
  return false;
}

bool SectionReader::Choice(const Item& item, const std::vector<std::string>& choices,
                           std::string* value) {
  if (!ExpectScalar(item, "one of " + ListWords(choices))) return false;
  const std::string s = item.node.Scalar();
  if (std::find(choices.begin(), choices.end(), s) != choices.end()) {
    *value = s;
    return true;
  }
  const std::string guess = ClosestMatch(s, choices);
  Error(item, "unknown value " + Quote(s) + "; expected one of " + ListWords(choices),
        guess.empty() ? "" : "did you mean '" + guess + "'?");
  return false;
}

bool SectionReader::Sequence(const Item& item, kinematics::EulerSequence* value) {
  if (!ExpectScalar(item, "an Euler sequence such as \"123\"")) return false;
  const std::optional<kinematics::EulerSequence> seq =
      kinematics::ParseEulerSequence(item.node.Scalar());
  if (seq) {
    *value = *seq;
    return true;
  }
  Error(item, "unknown Euler sequence " + Quote(item.node.Scalar()),
        "use one of the 12 sequences of CR-144020 Table B-1: 123, 121, 131, 132, 231, 232, 212, "
        "213, 312, 313, 323, 321; letters such as xyz also work");
  return false;
}

bool SectionReader::Name(const Item& item, const std::string& what, std::string* value) {
  if (!ExpectScalar(item, "a name")) return false;
  *value = item.node.Scalar();
  if (!IsValidName(*value)) {
    Error(item, what + " name " + Quote(*value) + " is not a valid name",
          "use letters, digits, '_' and '-', starting with a letter or '_'");
    return false;
  }
  return true;
}

bool SectionReader::SideFile(const Item& item, Eigen::MatrixXd* value, std::string* origin) {
  Fields f;
  if (!MapEntries(item, {"file"}, "a side-file reference {file: path}", &f)) return false;
  const Item* file = Find(f, "file");
  if (file == nullptr) {
    Error(item, "side-file reference has no 'file' key", "write {file: name.csv}");
    return false;
  }
  if (!ExpectScalar(*file, "a file name")) return false;
  const std::string& path = file->node.Scalar();
  *origin = " " + Quote(path);
  Diagnostics side;
  *value = ReadMatrixFile(path, &side, file->loc, item.field);
  // A problem of the side file as a whole (an empty file) has no line there: it is reported at
  // the model-file line that names the file, and names it.
  const std::string reference = "; side file referenced at ";
  for (const Diagnostic& d : side.items()) {
    if (d.loc.line > 0 || d.loc.file == file->loc.file) {
      diags_->Add(d.severity, d.loc, d.field, d.message, d.hint);
      continue;
    }
    const std::string message = d.message.substr(0, d.message.find(reference));
    const std::string resolved = d.loc.file != path ? " (" + d.loc.file + ")" : "";
    diags_->Add(d.severity, file->loc, d.field,
                "side file " + Quote(path) + resolved + ": " + message, d.hint);
  }
  return !side.has_errors();
}

bool SectionReader::Matrix(const Item& item,
                           const std::function<bool(const Item&, double*)>& element,
                           Eigen::MatrixXd* value, std::string* origin) {
  origin->clear();
  if (item.node.IsMap()) {
    if (!SideFile(item, value, origin)) return false;
    *origin = " (from side file" + *origin + ")";
    return true;
  }
  if (item.IsNull() || !item.node.IsSequence()) {
    Error(item, "expected a matrix (a list of rows) or {file: path}, got " + DescribeNode(item.node),
          "write [[a, b], [c, d]] or {file: name.csv}");
    return false;
  }
  const size_t rows = item.node.size();
  size_t cols = 0;
  bool ok = true;
  std::vector<std::vector<double>> data(rows);
  for (size_t i = 0; i < rows; ++i) {
    const Item row = Child(item.node[i], item.field + "[" + std::to_string(i) + "]");
    if (!row.node.IsSequence()) {
      Error(row, "expected a matrix row (a list of numbers), got " + DescribeNode(row.node),
            "a matrix is a list of rows: [[a, b], [c, d]]");
      ok = false;
      continue;
    }
    if (i == 0) cols = row.node.size();
    if (row.node.size() != cols) {
      Error(row, "row has " + std::to_string(row.node.size()) + " entries, but row 0 has " +
                     std::to_string(cols),
            "every row of a matrix must have the same number of entries");
      ok = false;
      continue;
    }
    data[i].resize(cols);
    for (size_t j = 0; j < cols; ++j)
      ok = element(Child(row.node[j], row.field + "[" + std::to_string(j) + "]"), &data[i][j]) && ok;
  }
  if (!ok) return false;
  value->resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  for (size_t i = 0; i < rows; ++i)
    for (size_t j = 0; j < cols; ++j)
      (*value)(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = data[i][j];
  return true;
}

bool SectionReader::FixedVector(const Item& item, const Dimension& dimension, int size,
                                double* values) {
  if (item.IsNull() || !item.node.IsSequence()) {
    Error(item, "expected a list of numbers, got " + DescribeNode(item.node),
          "write [v1, v2, ...]");
    return false;
  }
  if (item.node.size() != static_cast<size_t>(size)) {
    Error(item, "expected " + std::to_string(size) + " values, got " +
                    std::to_string(item.node.size()),
          "give exactly " + std::to_string(size) + " values");
    return false;
  }
  bool ok = true;
  for (int i = 0; i < size; ++i) {
    const Item element = Child(item.node[static_cast<size_t>(i)],
                               item.field + "[" + std::to_string(i) + "]");
    if (element.node.IsSequence()) {
      Error(element, "expected a number, got a list", "this field is a flat list [v1, v2, ...]");
      ok = false;
      continue;
    }
    ok = Quantity(element, dimension, &values[i]) && ok;
  }
  return ok;
}

bool SectionReader::Rotation(const Item& item, const std::string& what, Eigen::Matrix3d* value) {
  Fields f;
  if (!MapEntries(item, {"sequence", "angles", "matrix"}, what, &f)) return false;
  if (const Item* m = Find(f, "matrix")) {
    if (Find(f, "sequence") || Find(f, "angles")) {
      Error(*m, "give either matrix or sequence/angles, not both");
      return false;
    }
    Eigen::MatrixXd R;
    std::string origin;
    auto element = [this](const Item& e, double* x) { return Quantity(e, kDimensionless, x); };
    if (!Matrix(*m, element, &R, &origin)) return false;
    if (R.rows() != 3 || R.cols() != 3) {
      Error(*m, "matrix is " + std::to_string(R.rows()) + " x " + std::to_string(R.cols()) +
                    origin + ", expected 3 x 3 (a rotation matrix)",
            "give a 3 x 3 matrix");
      return false;
    }
    const double orthogonality =
        (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (orthogonality > 1e-6 || R.determinant() < 0.0) {
      Error(*m, "matrix is not a rotation (R^T R - I is " + std::to_string(orthogonality) +
                    ", det " + std::to_string(R.determinant()) + ")",
            "give an orthonormal matrix with determinant +1, or sequence and angles");
      return false;
    }
    *value = R;
    return true;
  }
  kinematics::EulerSequence sequence = kinematics::EulerSequence::k123;
  if (const Item* s = Find(f, "sequence")) {
    if (!ExpectScalar(*s, "an Euler sequence such as \"123\"")) return false;
    const std::optional<kinematics::EulerSequence> seq =
        kinematics::ParseEulerSequence(s->node.Scalar());
    if (!seq) {
      Error(*s, "unknown Euler sequence " + Quote(s->node.Scalar()),
            "use one of 123, 121, 131, 132, 231, 232, 212, 213, 312, 313, 323, 321");
      return false;
    }
    sequence = *seq;
  }
  const Item* angles = Find(f, "angles");
  if (angles == nullptr) {
    Error(item, what + " has neither angles nor matrix",
          "add 'angles: [a1, a2, a3]' (with 'sequence', default 123) or 'matrix:'");
    return false;
  }
  Eigen::Vector3d theta;
  if (!FixedVector(*angles, kAngle, 3, theta.data())) return false;
  *value = kinematics::CalcRotationMatrix<double>(sequence, theta);
  return true;
}

Eigen::MatrixXd ListedModes(const Eigen::MatrixXd& m, const std::vector<int>& listed, bool rows) {
  const Eigen::Index n = static_cast<Eigen::Index>(listed.size());
  const auto k = [&](Eigen::Index j) { return static_cast<Eigen::Index>(listed[static_cast<size_t>(j)] - 1); };
  Eigen::MatrixXd out(rows ? n : m.rows(), n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < out.rows(); ++i) out(i, j) = m(rows ? k(i) : i, k(j));
  return out;
}

bool SectionReader::ModalColumns(const Item& item, const std::string& body, const BodyModes& modes,
                                 Eigen::MatrixXd* value) {
  const Eigen::Index n = modes.num_modes;
  const Eigen::Index all = modes.given;
  const bool either = !modes.listed.empty() && all > 0 && all != n && modes.listed.back() <= all;
  Eigen::MatrixXd m;
  std::string origin;
  auto element = [this](const Item& e, double* x) { return Quantity(e, kDimensionless, x); };
  if (!Matrix(item, element, &m, &origin)) return false;
  if (m.rows() == 3 && m.cols() == n) {
    *value = m;
    return true;
  }
  if (either && m.rows() == 3 && m.cols() == all) {
    *value = ListedModes(m, modes.listed, false);
    return true;
  }
  const std::string shape = "matrix is " + std::to_string(m.rows()) + " x " + std::to_string(m.cols()) + origin;
  if (!either) {
    Error(item,
          shape + ", expected 3 x " + std::to_string(n) + " (3 x N for body " + Quote(body) + " with N = " +
              std::to_string(n) + " modes)",
          "give a 3 x " + std::to_string(n) + " matrix");
  } else {
    Error(item,
          shape + ", expected 3 x " + std::to_string(n) + " or 3 x " + std::to_string(all) +
              " (3 x N for the listed modes, or 3 x every mode; body " + Quote(body) + " lists " +
              std::to_string(n) + " of " + std::to_string(all) + " modes)",
          "give one column per listed mode, or one per mode the body's matrices were given for");
  }
  return false;
}

// A signal-valued number: plain (SI) or "<number> <unit>" of any dimension (control signals
// carry whatever unit they measure). With allow_inf, "inf", "-inf", ".inf", "-.inf" too.
bool SectionReader::AnyQuantity(const Item& item, double* value, bool allow_inf) {
  if (!ExpectScalar(item, "a number")) return false;
  const std::string s = item.node.Scalar();
  if (allow_inf) {
    if (s == "inf" || s == "+inf" || s == ".inf" || s == "+.inf" || s == ".Inf") {
      *value = std::numeric_limits<double>::infinity();
      return true;
    }
    if (s == "-inf" || s == "-.inf" || s == "-.Inf") {
      *value = -std::numeric_limits<double>::infinity();
      return true;
    }
  }
  if (ParseNumber(s, value)) return true;
  const size_t first = s.find_first_not_of(' ');
  const size_t space = s.find(' ', first == std::string::npos ? 0 : first);
  double number = 0.0, scale = 1.0;
  Dimension dimension;
  std::string error;
  if (space != std::string::npos && ParseNumber(s.substr(0, space), &number)) {
    if (ParseUnit(s.substr(space + 1), &scale, &dimension, &error)) {
      *value = number * scale;
      return true;
    }
    Error(item, error, "write a plain number (SI) or '<number> <unit>'");
    return false;
  }
  Error(item, "expected a number, got " + Quote(s),
        allow_inf ? "write a number, '<number> <unit>' or -inf/inf" : "write a number or '<number> <unit>'");
  return false;
}

void SectionReader::ReadTimeFunction(const Item& item, const Dimension* dimension,
                                     const std::string& what, LoadFunctionSpec* function) {
  using Kind = LoadFunctionSpec::Kind;
  function->loc = item.loc;
  function->function.loc = item.loc;
  // A value in the function's unit divided by s^time_power (any unit when dimension is null).
  auto value_of = [&](const Item& v, int time_power, double* x) {
    if (dimension == nullptr) return AnyQuantity(v, x);
    return Quantity(v, *dimension / kTime.Pow(time_power), x);
  };
  if (item.node.IsScalar()) {
    function->kind = Kind::kConstant;
    value_of(item, 0, &function->value);
    return;
  }
  const std::vector<std::string> all = {"type",     "value",     "time",   "before", "after",
                                        "amplitude", "start",    "width",  "period", "count",
                                        "value0",   "rate",      "coefficients", "offset",
                                        "frequency", "phase",    "table"};
  Fields f;
  std::vector<std::string> order;
  if (!MapEntries(item, all, "a " + what, &f, &order)) return;
  const Item* type = Find(f, "type");
  if (type == nullptr) {
    Error(item, what + " has no type",
          "add 'type:' constant, step, pulse_train, ramp, polynomial, sinusoid or table");
    return;
  }
  std::string kind;
  if (!Choice(*type, {"constant", "step", "pulse_train", "ramp", "polynomial", "sinusoid", "table"},
              &kind))
    return;
  std::vector<std::string> keys;
  if (kind == "constant") keys = {"value"};
  else if (kind == "step") keys = {"time", "before", "after"};
  else if (kind == "pulse_train") keys = {"amplitude", "start", "width", "period", "count"};
  else if (kind == "ramp") keys = {"value0", "rate"};
  else if (kind == "polynomial") keys = {"coefficients"};
  else if (kind == "sinusoid") keys = {"offset", "amplitude", "frequency", "phase"};
  else keys = {"table"};
  for (const std::string& key : order) {
    if (key == "type" || std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
    Error(*Find(f, key), "key '" + key + "' is not used by type " + kind,
          "keys of " + kind + ": " + ListWords(keys));
  }
  auto quantity = [&](const char* key, const Dimension& d, double* value) {
    if (const Item* v = Find(f, key)) return Quantity(*v, d, value);
    return false;
  };
  auto value = [&](const char* key, int time_power, double* x) {
    if (const Item* v = Find(f, key)) return value_of(*v, time_power, x);
    return false;
  };
  auto require = [&](const char* key) {
    if (Find(f, key)) return;
    Error(item, "type " + kind + " needs '" + key + "'", "keys of " + kind + ": " + ListWords(keys));
  };
  TimeFunctionSpec& tf = function->function;
  if (kind == "constant") {
    function->kind = Kind::kConstant;
    require("value");
    value("value", 0, &function->value);
  } else if (kind == "step") {
    function->kind = Kind::kStep;
    require("after");
    quantity("time", kTime, &function->time);
    value("before", 0, &function->before);
    value("after", 0, &function->after);
  } else if (kind == "pulse_train") {
    function->kind = Kind::kPulseTrain;
    require("amplitude");
    require("width");
    value("amplitude", 0, &function->amplitude);
    quantity("start", kTime, &function->start);
    if (quantity("width", kTime, &function->width) && !(function->width > 0.0))
      Error(*Find(f, "width"), "pulse width must be positive");
    if (quantity("period", kTime, &function->period) && function->period < 0.0)
      Error(*Find(f, "period"), "period must not be negative", "0 means a single pulse");
    if (const Item* c = Find(f, "count"))
      if (Integer(*c, &function->count) && function->count < 0)
        Error(*c, "count must not be negative", "0 means unlimited");
    if (function->period > 0.0 && function->width > function->period)
      Error(item, "pulse width is longer than the period");
  } else if (kind == "ramp") {
    function->kind = Kind::kTimeFunction;
    tf.kind = TimeFunctionSpec::Kind::kConstantRate;
    value("value0", 0, &tf.value0);
    value("rate", 1, &tf.rate);
  } else if (kind == "polynomial") {
    function->kind = Kind::kTimeFunction;
    tf.kind = TimeFunctionSpec::Kind::kPolynomial;
    const Item* c = Find(f, "coefficients");
    if (c == nullptr || !c->node.IsSequence() || c->node.size() == 0) {
      Error(c ? *c : item, "polynomial needs a non-empty list of coefficients",
            "write [c0, c1, ...] for c0 + c1 t + ...; c_k in the component's unit / s^k");
      return;
    }
    for (size_t k = 0; k < c->node.size(); ++k) {
      double x = 0.0;
      value_of(Child(c->node[k], c->field + "[" + std::to_string(k) + "]"), static_cast<int>(k), &x);
      tf.coefficients.push_back(x);
    }
  } else if (kind == "sinusoid") {
    function->kind = Kind::kTimeFunction;
    tf.kind = TimeFunctionSpec::Kind::kSinusoid;
    require("amplitude");
    require("frequency");
    value("offset", 0, &tf.offset);
    value("amplitude", 0, &tf.amplitude);
    quantity("frequency", kAngularRate, &tf.frequency);
    quantity("phase", kAngle, &tf.phase);
  } else {
    function->kind = Kind::kTimeFunction;
    tf.kind = TimeFunctionSpec::Kind::kTable;
    if (const Item* t = Find(f, "table")) ReadFunctionTable(*t, dimension, &tf);
    else require("table");
  }
}

void SectionReader::ReadFunctionTable(const Item& item, const Dimension* dimension,
                                      TimeFunctionSpec* function) {
  Eigen::MatrixXd m;
  if (item.node.IsMap()) {
    std::string origin;
    if (!SideFile(item, &m, &origin)) return;
    if (m.cols() != 2) {
      Error(item, "table side file has " + std::to_string(m.cols()) + " columns, expected 2 (t, value)");
      return;
    }
  } else {
    if (item.IsNull() || !item.node.IsSequence()) {
      Error(item, "expected a table [[t, value], ...], got " + DescribeNode(item.node));
      return;
    }
    m.resize(static_cast<Eigen::Index>(item.node.size()), 2);
    bool ok = true;
    for (size_t i = 0; i < item.node.size(); ++i) {
      const Item row = Child(item.node[i], item.field + "[" + std::to_string(i) + "]");
      if (!row.node.IsSequence() || row.node.size() != 2) {
        Error(row, "expected a pair [t, value], got " + DescribeNode(row.node));
        ok = false;
        continue;
      }
      ok = Quantity(Child(row.node[0], row.field + "[0]"), kTime, &m(i, 0)) && ok;
      const Item v = Child(row.node[1], row.field + "[1]");
      ok = (dimension == nullptr ? AnyQuantity(v, &m(i, 1)) : Quantity(v, *dimension, &m(i, 1))) && ok;
    }
    if (!ok) return;
  }
  if (m.rows() < 2) {
    Error(item, "table needs at least 2 rows, got " + std::to_string(m.rows()));
    return;
  }
  for (Eigen::Index i = 1; i < m.rows(); ++i) {
    if (!(m(i, 0) > m(i - 1, 0))) {
      Error(item, "table times must increase strictly; row " + std::to_string(i) +
                      " does not exceed row " + std::to_string(i - 1));
      return;
    }
  }
  function->table_time.assign(m.col(0).data(), m.col(0).data() + m.rows());
  function->table_value.assign(m.col(1).data(), m.col(1).data() + m.rows());
}


void EmitVector(YAML::Emitter& out, const Eigen::VectorXd& v) {
  out << YAML::Flow << YAML::BeginSeq;
  for (Eigen::Index i = 0; i < v.size(); ++i) out << FormatNumber(v(i));
  out << YAML::EndSeq;
}

void EmitMatrix(YAML::Emitter& out, const Eigen::MatrixXd& m) {
  if (m.rows() == 0) {
    out << YAML::Flow << YAML::BeginSeq << YAML::EndSeq;
    return;
  }
  const bool small = m.size() <= 9;  // larger matrices one row per line
  out << (small ? YAML::Flow : YAML::Block) << YAML::BeginSeq;
  for (Eigen::Index i = 0; i < m.rows(); ++i) EmitVector(out, m.row(i).transpose());
  out << YAML::EndSeq;
}

void EmitNumber(YAML::Emitter& out, const char* key, double x) {
  out << YAML::Key << key << YAML::Value << FormatNumber(x);
}

void EmitModalAttachment(YAML::Emitter& out, int fe_node, const Eigen::MatrixXd& modal_translation,
                         const Eigen::MatrixXd& modal_rotation) {
  if (fe_node >= 0) {
    out << YAML::Key << "fe_node" << YAML::Value << fe_node;
    return;
  }
  if (modal_translation.size() > 0) {
    out << YAML::Key << "modal_translation" << YAML::Value;
    EmitMatrix(out, modal_translation);
  }
  if (modal_rotation.size() > 0) {
    out << YAML::Key << "modal_rotation" << YAML::Value;
    EmitMatrix(out, modal_rotation);
  }
}

void EmitTable(YAML::Emitter& out, const std::vector<double>& x, const std::vector<double>& y) {
  out << YAML::BeginSeq;
  for (size_t i = 0; i < x.size() && i < y.size(); ++i)
    out << YAML::Flow << YAML::BeginSeq << FormatNumber(x[i]) << FormatNumber(y[i]) << YAML::EndSeq;
  out << YAML::EndSeq;
}

void EmitTimeFunctionKeys(YAML::Emitter& out, const TimeFunctionSpec& f,
                          const char* constant_rate_type) {
  switch (f.kind) {
    case TimeFunctionSpec::Kind::kConstantRate:
      out << YAML::Key << "type" << YAML::Value << constant_rate_type;
      EmitNumber(out, "value0", f.value0);
      EmitNumber(out, "rate", f.rate);
      break;
    case TimeFunctionSpec::Kind::kPolynomial:
      out << YAML::Key << "type" << YAML::Value << "polynomial";
      out << YAML::Key << "coefficients" << YAML::Value;
      EmitVector(out, Eigen::Map<const Eigen::VectorXd>(
                          f.coefficients.data(), static_cast<Eigen::Index>(f.coefficients.size())));
      break;
    case TimeFunctionSpec::Kind::kSinusoid:
      out << YAML::Key << "type" << YAML::Value << "sinusoid";
      EmitNumber(out, "offset", f.offset);
      EmitNumber(out, "amplitude", f.amplitude);
      EmitNumber(out, "frequency", f.frequency);
      EmitNumber(out, "phase", f.phase);
      break;
    case TimeFunctionSpec::Kind::kSpinUp:
      out << YAML::Key << "type" << YAML::Value << "spin_up";
      EmitNumber(out, "value0", f.value0);
      EmitNumber(out, "final_rate", f.final_rate);
      EmitNumber(out, "duration", f.duration);
      break;
    case TimeFunctionSpec::Kind::kTable:
      out << YAML::Key << "type" << YAML::Value << "table";
      out << YAML::Key << "table" << YAML::Value << YAML::Flow;
      EmitTable(out, f.table_time, f.table_value);
      if (f.after_end != TimeFunctionSpec::AfterEnd::kUnspecified) {
        using AfterEnd = TimeFunctionSpec::AfterEnd;
        out << YAML::Key << "after_end" << YAML::Value
            << (f.after_end == AfterEnd::kHoldValue ? "hold_value"
                : f.after_end == AfterEnd::kHoldRate ? "hold_rate" : "error");
      }
      break;
  }
}

void EmitTimeFunction(YAML::Emitter& out, const LoadFunctionSpec& c) {
  using Kind = LoadFunctionSpec::Kind;
  if (c.kind == Kind::kConstant) {
    out << FormatNumber(c.value);
    return;
  }
  out << YAML::Flow << YAML::BeginMap;
  switch (c.kind) {
    case Kind::kConstant:
      break;
    case Kind::kStep:
      out << YAML::Key << "type" << YAML::Value << "step";
      EmitNumber(out, "time", c.time);
      EmitNumber(out, "before", c.before);
      EmitNumber(out, "after", c.after);
      break;
    case Kind::kPulseTrain:
      out << YAML::Key << "type" << YAML::Value << "pulse_train";
      EmitNumber(out, "amplitude", c.amplitude);
      EmitNumber(out, "start", c.start);
      EmitNumber(out, "width", c.width);
      EmitNumber(out, "period", c.period);
      out << YAML::Key << "count" << YAML::Value << c.count;
      break;
    case Kind::kTimeFunction:
      EmitTimeFunctionKeys(out, c.function, "ramp");
      break;
  }
  out << YAML::EndMap;
}

}  // namespace flexdyn::io
