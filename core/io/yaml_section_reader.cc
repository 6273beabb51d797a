#include "core/io/yaml_section_reader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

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
  *origin = " " + Quote(file->node.Scalar());
  const int before = diags_->num_errors();
  *value = ReadMatrixFile(file->node.Scalar(), diags_, file->loc, item.field);
  return diags_->num_errors() == before;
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

}  // namespace flexdyn::io
