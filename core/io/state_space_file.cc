#include "core/io/state_space_file.h"

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace flexdyn::io {
namespace {

bool ReadWholeFile(const std::string& path, std::string* content) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return false;
  std::ostringstream s;
  s << file.rdbuf();
  *content = s.str();
  return true;
}

bool FileExists(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

std::string Trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::string FormatDouble(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

bool ReadNameFile(const std::string& path, std::vector<std::string>* names, Diagnostics* diagnostics) {
  std::string text;
  if (!ReadWholeFile(path, &text)) {
    diagnostics->Error(SourceLoc{path, 0, 0}, "", "cannot read the name file");
    return false;
  }
  std::istringstream in(text);
  std::string line;
  names->clear();
  while (std::getline(in, line)) {
    const std::string name = Trim(line.substr(0, line.find('#')));
    if (!name.empty()) names->push_back(name);
  }
  return true;
}

std::string DimsText(long rows, long cols) { return std::to_string(rows) + " x " + std::to_string(cols); }

// The size of one of A, B, C, D as read (or declared in a MAT-file, before its data are read).
// A 0 x 0 matrix (an empty text file, JSON [], MATLAB []) stands for "no inputs"/"no outputs".
struct Shape {
  bool given = false;
  long rows = 0, cols = 0;
  SourceLoc where;  // the file (and line) it came from
};

// Checks A, B, C, D against each other and the name lists (count -1: no list given) before any
// matrix is used, and resolves the defaults: C = I and D = 0 when not given, B n x 0 and C 0 x n
// when given empty. Every diagnostic names the file and the matrix (or name list).
bool CheckShapes(std::array<Shape, 4>* shapes, const std::array<long, 3>& name_counts,
                 const std::array<SourceLoc, 3>& name_where, Diagnostics* diagnostics) {
  const char* letters[4] = {"A", "B", "C", "D"};
  const char* name_keys[3] = {"state_names", "input_names", "output_names"};
  Shape& A = (*shapes)[0];
  Shape& B = (*shapes)[1];
  Shape& C = (*shapes)[2];
  Shape& D = (*shapes)[3];
  auto error = [&](int k, const std::string& message, const std::string& hint) {
    diagnostics->Error((*shapes)[k].where, letters[k], message, hint);
    return false;
  };
  const char* hint = "A is n x n, B n x m, C p x n, D p x m (n states, m inputs, p outputs)";
  if (A.rows != A.cols) return error(0, "A is " + DimsText(A.rows, A.cols) + ": it must be square", hint);
  const long n = A.rows;
  const std::string a_is = ", but A is " + DimsText(n, n);
  auto empty = [](const Shape& s) { return s.given && s.rows == 0 && s.cols == 0; };
  // B: m inputs; empty means none (or the input_names count, which then needs a B)
  if (empty(B)) {
    if (n > 0 && name_counts[1] > 0) {
      return error(1, "B is empty, but input_names lists " + std::to_string(name_counts[1]) +
                          " inputs: B must be " + DimsText(n, name_counts[1]), hint);
    }
    B.rows = n;
  } else if (B.rows != n) {
    return error(1, "B is " + DimsText(B.rows, B.cols) + a_is + ": B must have " +
                        std::to_string(n) + " rows (one per state)", hint);
  }
  const long m = B.cols;
  // C: p outputs; not given: C = I (every state an output)
  if (!C.given) {
    C.rows = n;
    C.cols = n;
  } else if (empty(C)) {
    if (n > 0 && name_counts[2] > 0) {
      return error(2, "C is empty, but output_names lists " + std::to_string(name_counts[2]) +
                          " outputs: C must be " + DimsText(name_counts[2], n), hint);
    }
    C.cols = n;
  } else if (C.cols != n) {
    return error(2, "C is " + DimsText(C.rows, C.cols) + a_is + ": C must have " +
                        std::to_string(n) + " columns (one per state)", hint);
  }
  const long p = C.rows;
  const std::string want_d = DimsText(p, m) + " (C has " + std::to_string(p) + " rows, B " +
                             std::to_string(m) + " columns)";
  if (!D.given) {
    D.rows = p;
    D.cols = m;
  } else if (empty(D)) {
    if (p * m > 0) {
      return error(3, "D is empty: it must be " + want_d,
                   "leave D out for D = 0; an empty D file or [] is not a zero matrix");
    }
    D.rows = p;
    D.cols = m;
  } else if (D.rows != p || D.cols != m) {
    return error(3, "D is " + DimsText(D.rows, D.cols) + ": it must be " + want_d, hint);
  }
  const long counts[3] = {n, m, p};
  const char* kinds[3] = {"states", "inputs", "outputs"};
  bool ok = true;
  for (int k = 0; k < 3; ++k) {
    if (name_counts[k] > 0 && name_counts[k] != counts[k]) {
      diagnostics->Error(name_where[k], name_keys[k],
                         std::to_string(name_counts[k]) + " names for " + std::to_string(counts[k]) +
                             " " + kinds[k], "one name per " + std::string(kinds[k]).substr(0, std::string(kinds[k]).size() - 1));
      ok = false;
    }
  }
  return ok;
}

// Sizes the matrices as the checked shapes say (filling defaults), adds default names and checks
// the values (finite).
bool FinishStateSpace(const std::string& what, const std::array<Shape, 4>& shapes,
                      linear::StateSpace* sys, Diagnostics* diagnostics) {
  Eigen::MatrixXd* mats[4] = {&sys->A, &sys->B, &sys->C, &sys->D};
  for (int k = 1; k < 4; ++k) {
    const Shape& s = shapes[k];
    if (mats[k]->rows() == s.rows && mats[k]->cols() == s.cols) continue;
    *mats[k] = k == 2 && !s.given ? Eigen::MatrixXd::Identity(s.rows, s.cols).eval()
                                  : Eigen::MatrixXd::Zero(s.rows, s.cols).eval();
  }
  linear::FillDefaultNames(sys);
  try {
    linear::ValidateStateSpace(*sys, what);
  } catch (const std::invalid_argument& e) {
    diagnostics->Error(SourceLoc{what, 0, 0}, "", e.what(),
                       "A is n x n, B n x m, C p x n, D p x m; name files need one name per line");
    return false;
  }
  return true;
}

Shape ShapeOf(const Eigen::MatrixXd& M, bool given, const SourceLoc& where) {
  return Shape{given, static_cast<long>(M.rows()), static_cast<long>(M.cols()), where};
}

std::vector<std::string> JsonNames(const YAML::Node& node, const std::string& key,
                                   const std::string& path, Diagnostics* diagnostics, bool* ok) {
  std::vector<std::string> out;
  const YAML::Node n = node[key];
  if (!n) return out;
  if (!n.IsSequence()) {
    diagnostics->Error(SourceLoc{path, n.Mark().line + 1, n.Mark().column + 1}, key,
                       "must be a list of names");
    *ok = false;
    return out;
  }
  for (size_t i = 0; i < n.size(); ++i) {
    const YAML::Node e = n[i];
    if (!e.IsScalar()) {
      diagnostics->Error(SourceLoc{path, e.Mark().line + 1, e.Mark().column + 1}, key,
                         "name " + std::to_string(i + 1) + " is not a string",
                         "a name list is [\"x1\", \"x2\", ...]");
      *ok = false;
      return {};
    }
    out.push_back(e.Scalar());
  }
  return out;
}

}  // namespace

bool ParseStateSpaceMatrix(const std::string& text, const std::string& file_name,
                           Eigen::MatrixXd* matrix, Diagnostics* diagnostics) {
  std::istringstream in(text);
  std::string raw;
  int line_number = 0;
  std::vector<double> values;
  long cols = -1;
  long rows = 0;
  int first_line = 0;
  bool ok = true;
  while (std::getline(in, raw)) {
    ++line_number;
    const size_t cut = raw.find_first_of("#%");
    std::string line = cut == std::string::npos ? raw : raw.substr(0, cut);
    for (char& ch : line) {
      if (ch == ',' || ch == ';' || ch == '\t' || ch == '\r') ch = ' ';
    }
    long count = 0;
    size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && line[i] == ' ') ++i;
      if (i >= line.size()) break;
      const size_t b = i;
      while (i < line.size() && line[i] != ' ') ++i;
      const std::string token = line.substr(b, i - b);
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      if (end == token.c_str() || *end != '\0' || !std::isfinite(v)) {
        diagnostics->Error(SourceLoc{file_name, line_number, static_cast<int>(b) + 1}, "",
                           "'" + token + "' is not a finite number",
                           "state-space text files hold plain numbers separated by blanks or commas");
        ok = false;
      }
      values.push_back(v);
      ++count;
    }
    if (count == 0) continue;
    if (cols < 0) {
      cols = count;
      first_line = line_number;
    } else if (count != cols) {
      diagnostics->Error(SourceLoc{file_name, line_number, 1}, "",
                         "row has " + std::to_string(count) + " numbers, but the first row (line " +
                             std::to_string(first_line) + ") has " + std::to_string(cols),
                         "every row of a matrix must have the same number of columns");
      ok = false;
    }
    ++rows;
  }
  if (!ok) return false;
  if (rows == 0) {
    *matrix = Eigen::MatrixXd(0, 0);
    return true;
  }
  *matrix = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      values.data(), rows, cols);
  return true;
}

bool ReadStateSpaceText(const std::string& prefix, linear::StateSpace* sys, Diagnostics* diagnostics) {
  *sys = linear::StateSpace();
  bool ok = true;
  bool have[4] = {false, false, false, false};
  Eigen::MatrixXd* mats[4] = {&sys->A, &sys->B, &sys->C, &sys->D};
  const char* letters[4] = {"A", "B", "C", "D"};
  for (int k = 0; k < 4; ++k) {
    const std::string path = prefix + "_" + letters[k] + ".txt";
    if (!FileExists(path)) {
      if (k < 2) {
        diagnostics->Error(SourceLoc{path, 0, 0}, "",
                           std::string("cannot open the ") + letters[k] + " matrix file",
                           "--ss PREFIX reads PREFIX_A.txt and PREFIX_B.txt (and optional "
                           "PREFIX_C.txt, PREFIX_D.txt)");
        ok = false;
      }
      continue;
    }
    std::string text;
    if (!ReadWholeFile(path, &text)) {
      diagnostics->Error(SourceLoc{path, 0, 0}, "", "cannot read the file");
      ok = false;
      continue;
    }
    if (!ParseStateSpaceMatrix(text, path, mats[k], diagnostics)) {
      ok = false;
      continue;
    }
    have[k] = true;
  }
  if (!ok) return false;
  const char* name_files[3] = {"_states.txt", "_inputs.txt", "_outputs.txt"};
  std::vector<std::string>* name_lists[3] = {&sys->state_names, &sys->input_names, &sys->output_names};
  std::array<long, 3> name_counts = {-1, -1, -1};
  std::array<SourceLoc, 3> name_where;
  for (int k = 0; k < 3; ++k) {
    const std::string path = prefix + name_files[k];
    name_where[k] = SourceLoc{path, 0, 0};
    if (!FileExists(path)) continue;
    if (!ReadNameFile(path, name_lists[k], diagnostics)) ok = false;
    name_counts[k] = static_cast<long>(name_lists[k]->size());
  }
  if (!ok) return false;
  std::array<Shape, 4> shapes;
  for (int k = 0; k < 4; ++k) {
    shapes[k] = ShapeOf(*mats[k], have[k], SourceLoc{prefix + "_" + letters[k] + ".txt", 0, 0});
  }
  if (!CheckShapes(&shapes, name_counts, name_where, diagnostics)) return false;
  return FinishStateSpace(prefix + "_*.txt", shapes, sys, diagnostics);
}

void WriteStateSpaceText(const std::string& prefix, const linear::StateSpace& sys) {
  auto write = [](const std::string& path, const std::string& text) {
    std::ofstream f(path);
    if (!f) throw std::runtime_error("cannot write '" + path + "'");
    f << text;
    if (!f) throw std::runtime_error("error writing '" + path + "'");
  };
  const Eigen::MatrixXd* mats[4] = {&sys.A, &sys.B, &sys.C, &sys.D};
  const char* letters[4] = {"A", "B", "C", "D"};
  for (int k = 0; k < 4; ++k) {
    std::string text;
    for (Eigen::Index r = 0; r < mats[k]->rows(); ++r) {
      for (Eigen::Index c = 0; c < mats[k]->cols(); ++c) {
        text += (c > 0 ? " " : "") + FormatDouble((*mats[k])(r, c));
      }
      text += "\n";
    }
    write(prefix + "_" + letters[k] + ".txt", text);
  }
  const std::vector<std::string>* lists[3] = {&sys.state_names, &sys.input_names, &sys.output_names};
  const char* name_files[3] = {"_states.txt", "_inputs.txt", "_outputs.txt"};
  for (int k = 0; k < 3; ++k) {
    std::string text;
    for (const std::string& s : *lists[k]) text += s + "\n";
    write(prefix + name_files[k], text);
  }
}

bool ReadStateSpaceMat(const std::string& path, linear::StateSpace* sys, Diagnostics* diagnostics) {
  *sys = linear::StateSpace();
  MatFileReader reader;
  if (!reader.Open(path, diagnostics)) return false;
  const SourceLoc loc{path, 0, 0};
  const char* letters[4] = {"A", "B", "C", "D"};
  Eigen::MatrixXd* mats[4] = {&sys->A, &sys->B, &sys->C, &sys->D};
  std::array<Shape, 4> shapes;
  bool ok = true;
  // 1. kinds and declared sizes only: nothing is read or allocated before they fit together
  for (int k = 0; k < 4; ++k) {
    const MatVariable* v = reader.Find(letters[k]);
    shapes[k].where = loc;
    if (v == nullptr) {
      if (k < 2) {
        diagnostics->Error(loc, letters[k], std::string("the MAT-file has no variable '") + letters[k] + "'",
                           "store the state-space matrices as variables A, B (and C, D)");
        ok = false;
      }
      continue;
    }
    if (v->corrupt || v->kind != MatVariable::Kind::kNumeric) {
      diagnostics->Error(loc, letters[k],
                         std::string("variable '") + letters[k] + "' " +
                             (v->corrupt ? v->note
                                         : "is " + (v->note.empty() ? std::string("not a real numeric matrix") : v->note)),
                         v->corrupt ? "" : "store A, B, C, D as real full double matrices");
      ok = false;
      continue;
    }
    shapes[k] = Shape{true, v->rows, v->cols, loc};
  }
  if (!ok) return false;
  const char* name_vars[3] = {"state_names", "input_names", "output_names"};
  std::vector<std::string>* lists[3] = {&sys->state_names, &sys->input_names, &sys->output_names};
  std::array<long, 3> name_counts = {-1, -1, -1};
  const std::array<SourceLoc, 3> name_where = {loc, loc, loc};
  for (int k = 0; k < 3; ++k) {
    if (reader.Find(name_vars[k]) == nullptr) continue;
    if (!reader.ReadStrings(name_vars[k], lists[k], diagnostics)) {
      ok = false;
      continue;
    }
    name_counts[k] = static_cast<long>(lists[k]->size());
  }
  if (!ok || !CheckShapes(&shapes, name_counts, name_where, diagnostics)) return false;
  // 2. the data
  for (int k = 0; k < 4; ++k) {
    if (reader.Find(letters[k]) != nullptr && !reader.ReadNumeric(letters[k], mats[k], diagnostics)) ok = false;
  }
  if (!ok) return false;
  return FinishStateSpace(path, shapes, sys, diagnostics);
}

void WriteStateSpaceMat(const std::string& path, const linear::StateSpace& sys,
                        const std::map<std::string, Eigen::MatrixXd>& extra, MatVersion version) {
  linear::ValidateStateSpace(sys, "WriteStateSpaceMat");
  MatFileWriter writer(path, version);
  std::string error;
  bool ok = writer.Open(&error) && writer.WriteNumeric("A", sys.A, &error) &&
            writer.WriteNumeric("B", sys.B, &error) && writer.WriteNumeric("C", sys.C, &error) &&
            writer.WriteNumeric("D", sys.D, &error) &&
            writer.WriteCharMatrix("state_names", sys.state_names, &error) &&
            writer.WriteCharMatrix("input_names", sys.input_names, &error) &&
            writer.WriteCharMatrix("output_names", sys.output_names, &error);
  for (auto it = extra.begin(); ok && it != extra.end(); ++it) ok = writer.WriteNumeric(it->first, it->second, &error);
  if (!ok || !writer.Commit(&error)) throw std::runtime_error(error);
}

std::string JsonNumber(double v) {
  if (std::isnan(v)) return "\"nan\"";
  if (std::isinf(v)) return v > 0 ? "\"inf\"" : "\"-inf\"";
  return FormatDouble(v);
}

std::string JsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", c);
          out += buf;
        } else {
          out.push_back(c);
        }
    }
  }
  return out + "\"";
}

void WriteStateSpaceJson(std::ostream& out, const linear::StateSpace& sys,
                         const std::map<std::string, std::string>& extra) {
  auto names = [&](const std::vector<std::string>& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + JsonString(v[i]);
    return s + "]";
  };
  auto matrix = [&](const Eigen::MatrixXd& M) {
    std::string s = "[";
    for (Eigen::Index r = 0; r < M.rows(); ++r) {
      s += r ? ",\n    [" : "\n    [";
      for (Eigen::Index c = 0; c < M.cols(); ++c) s += (c ? ", " : "") + JsonNumber(M(r, c));
      s += "]";
    }
    return s + (M.rows() ? "\n  ]" : "]");
  };
  out << "{\n";
  out << "  \"state_names\": " << names(sys.state_names) << ",\n";
  out << "  \"input_names\": " << names(sys.input_names) << ",\n";
  out << "  \"output_names\": " << names(sys.output_names) << ",\n";
  for (const auto& [key, value] : extra) out << "  " << JsonString(key) << ": " << value << ",\n";
  out << "  \"A\": " << matrix(sys.A) << ",\n";
  out << "  \"B\": " << matrix(sys.B) << ",\n";
  out << "  \"C\": " << matrix(sys.C) << ",\n";
  out << "  \"D\": " << matrix(sys.D) << "\n";
  out << "}\n";
}

bool ReadStateSpaceJson(const std::string& path, linear::StateSpace* sys, Diagnostics* diagnostics) {
  *sys = linear::StateSpace();
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    diagnostics->Error(SourceLoc{path, 0, 0}, "", "cannot open the JSON file");
    return false;
  } catch (const YAML::Exception& e) {
    diagnostics->Error(SourceLoc{path, e.mark.line + 1, e.mark.column + 1}, "", e.msg);
    return false;
  }
  auto at = [&](const YAML::Node& n) {
    return SourceLoc{path, n.Mark().line + 1, n.Mark().column + 1};
  };
  if (!root.IsMap()) {
    diagnostics->Error(root.IsDefined() && !root.IsNull() ? at(root) : SourceLoc{path, 1, 1}, "",
                       "a state-space JSON file is an object",
                       "{\"A\": [[...], ...], \"B\": [[...]], \"C\": ..., \"D\": ..., \"state_names\": [...]}");
    return false;
  }
  bool ok = true;
  std::array<Shape, 4> shapes;
  Eigen::MatrixXd* mats[4] = {&sys->A, &sys->B, &sys->C, &sys->D};
  const char* letters[4] = {"A", "B", "C", "D"};
  const char* hint = "a matrix is a list of rows, e.g. [[1, 0], [0, 1]]; [] for no inputs/outputs";
  for (int k = 0; k < 4; ++k) {
    const YAML::Node m = root[letters[k]];
    shapes[k].where = SourceLoc{path, 0, 0};
    if (!m) {
      if (k < 2) {
        diagnostics->Error(SourceLoc{path, 0, 0}, letters[k], "missing matrix", hint);
        ok = false;
      }
      continue;
    }
    shapes[k].where = at(m);
    if (!m.IsSequence()) {
      diagnostics->Error(at(m), letters[k], "is not a list of rows", hint);
      ok = false;
      continue;
    }
    const long rows = static_cast<long>(m.size());
    long cols = -1;
    bool matrix_ok = true;
    std::vector<double> values;
    for (long r = 0; r < rows && matrix_ok; ++r) {
      const YAML::Node row = m[r];
      if (!row.IsSequence()) {
        diagnostics->Error(at(row), letters[k],
                           "row " + std::to_string(r + 1) + " is not a list of numbers", hint);
        matrix_ok = false;
        break;
      }
      if (cols < 0) cols = static_cast<long>(row.size());
      if (static_cast<long>(row.size()) != cols) {
        diagnostics->Error(at(row), letters[k],
                           "row " + std::to_string(r + 1) + " has " + std::to_string(row.size()) +
                               " numbers, row 1 has " + std::to_string(cols),
                           "every row of a matrix must have the same number of columns");
        matrix_ok = false;
        break;
      }
      for (long c = 0; c < cols; ++c) {
        const YAML::Node e = row[c];
        double v = 0.0;
        if (!e.IsScalar() || !YAML::convert<double>::decode(e, v)) {
          diagnostics->Error(at(e), letters[k],
                             "entry (" + std::to_string(r + 1) + ", " + std::to_string(c + 1) +
                                 ") is not a number", hint);
          matrix_ok = false;
          break;
        }
        values.push_back(v);
      }
    }
    if (!matrix_ok) {
      ok = false;
      continue;
    }
    if (rows > 0 && cols == 0) {
      diagnostics->Error(at(m), letters[k], "has " + std::to_string(rows) + " empty rows",
                         "write a matrix with no columns as [] (or leave it out)");
      ok = false;
      continue;
    }
    *mats[k] = rows == 0 ? Eigen::MatrixXd(0, 0)
                         : Eigen::MatrixXd(Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
                               values.data(), rows, cols));
    shapes[k] = ShapeOf(*mats[k], true, at(m));
  }
  const char* name_keys[3] = {"state_names", "input_names", "output_names"};
  std::vector<std::string>* lists[3] = {&sys->state_names, &sys->input_names, &sys->output_names};
  std::array<long, 3> name_counts = {-1, -1, -1};
  std::array<SourceLoc, 3> name_where;
  for (int k = 0; k < 3; ++k) {
    *lists[k] = JsonNames(root, name_keys[k], path, diagnostics, &ok);
    const YAML::Node n = root[name_keys[k]];
    name_where[k] = n ? at(n) : SourceLoc{path, 0, 0};
    name_counts[k] = n ? static_cast<long>(lists[k]->size()) : -1;
  }
  if (!ok || !CheckShapes(&shapes, name_counts, name_where, diagnostics)) return false;
  return FinishStateSpace(path, shapes, sys, diagnostics);
}

bool ReadStateSpaceAuto(const std::string& path_or_prefix, linear::StateSpace* sys,
                        Diagnostics* diagnostics) {
  const std::string ext = std::filesystem::path(path_or_prefix).extension().string();
  if (ext == ".mat") return ReadStateSpaceMat(path_or_prefix, sys, diagnostics);
  if (ext == ".json") return ReadStateSpaceJson(path_or_prefix, sys, diagnostics);
  return ReadStateSpaceText(path_or_prefix, sys, diagnostics);
}

bool ReadPartitionFile(const std::string& path, linear::PartitionSpec* spec, Diagnostics* diagnostics) {
  *spec = linear::PartitionSpec();
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    diagnostics->Error(SourceLoc{path, 0, 0}, "", "cannot open the partition file");
    return false;
  } catch (const YAML::Exception& e) {
    diagnostics->Error(SourceLoc{path, e.mark.line + 1, e.mark.column + 1}, "", e.msg);
    return false;
  }
  if (!root.IsMap()) {
    diagnostics->Error(SourceLoc{path, 1, 1}, "", "a partition file is a map of lists",
                       "keys: plant_states, controller_states, sensor_states, "
                       "control_output_states, sensor_outputs, control_outputs, feedback_channels");
    return false;
  }
  const std::map<std::string, std::vector<std::string>*> keys = {
      {"plant_states", &spec->plant_states},
      {"controller_states", &spec->controller_states},
      {"sensor_states", &spec->sensor_states},
      {"control_output_states", &spec->control_output_states},
      {"sensor_outputs", &spec->sensor_outputs},
      {"control_outputs", &spec->control_outputs},
      {"feedback_channels", &spec->feedback_channels},
  };
  bool ok = true;
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    const SourceLoc loc{path, kv.first.Mark().line + 1, kv.first.Mark().column + 1};
    auto it = keys.find(key);
    if (it == keys.end()) {
      diagnostics->Error(loc, key, "unknown key",
                         "keys: plant_states, controller_states, sensor_states, "
                         "control_output_states, sensor_outputs, control_outputs, feedback_channels");
      ok = false;
      continue;
    }
    const YAML::Node& list = kv.second;
    if (list.IsNull()) continue;
    if (!list.IsSequence()) {
      diagnostics->Error(loc, key, "must be a list of state/output names or 1-based indices");
      ok = false;
      continue;
    }
    for (const YAML::Node& e : list) it->second->push_back(e.as<std::string>());
  }
  return ok;
}

}  // namespace flexdyn::io
