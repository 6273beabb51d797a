#include "app/cli/linear_common.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/linear_source/option_values.h"
#include "core/io/atomic_file.h"
#include "core/io/state_space_file.h"

namespace flexdyn::cli {

using flexdyn::io::JsonNumber;
using flexdyn::io::JsonString;

void AddSourceOptions(CLI::App* cmd, Common* c) {
  linear_source::AddModelSourceOptions(cmd, c);  // --at-time checked there (option_values.h)
  cmd->add_option("--out", c->out_file, "output file (default: standard output)");
  linear_source::AddLinearizationOptions(cmd, c);
}

void WarnOnStderr(const std::string& message) {
  std::cerr << "flexdyn-cli: warning: " << message << "\n";
}

void Emit(const Common& c, const std::string& text) {
  if (c.out_file.empty()) {
    // A full disk or a closed pipe behind stdout is an error, not a silent success.
    std::cout << text;
    std::cout.flush();
    if (!std::cout) throw CommandError("cannot write to standard output");
    return;
  }
  // Atomic (core/io/atomic_file.h): temporary file + rename; a device is written in place.
  std::string error;
  if (!io::WriteFileAtomically(c.out_file, text, &error)) throw CommandError(error);
}

std::string Num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

std::string ComplexListJson(const Eigen::VectorXcd& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    s += (i ? ", " : "") + std::string("{\"re\": ") + JsonNumber(v(i).real()) +
         ", \"im\": " + JsonNumber(v(i).imag()) + "}";
  }
  return s + "]";
}

std::string StringListJson(const std::vector<std::string>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + JsonString(v[i]);
  return s + "]";
}

void Run(const std::string& name, int* exit_code, const std::function<void()>& body) {
  try {
    body();
    *exit_code = 0;
  } catch (const UsageError& e) {  // a bad combination of option values (option_values.h)
    std::cerr << "flexdyn-cli " << name << ": error: " << e.what() << "\n";
    *exit_code = 2;
  } catch (const std::exception& e) {
    std::cerr << "flexdyn-cli " << name << ": error: " << e.what() << "\n";
    *exit_code = 1;
  }
}

std::vector<double> ReadColumnFile(const std::string& path, int* num_columns, std::vector<std::vector<double>>* rows) {
  std::string text;
  {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw CommandError("cannot open '" + path + "'");
    std::ostringstream s;
    s << f.rdbuf();
    text = s.str();
  }
  Eigen::MatrixXd M;
  Diagnostics diagnostics;
  if (!io::ParseStateSpaceMatrix(text, path, &M, &diagnostics)) {
    throw CommandError("cannot read '" + path + "':\n" + diagnostics.FormatAll());
  }
  if (M.size() == 0) throw CommandError("'" + path + "' holds no numbers");
  if (num_columns != nullptr) *num_columns = static_cast<int>(M.cols());
  if (rows != nullptr) {
    rows->clear();
    for (Eigen::Index r = 0; r < M.rows(); ++r) {
      rows->push_back(std::vector<double>(static_cast<size_t>(M.cols())));
      for (Eigen::Index k = 0; k < M.cols(); ++k) rows->back()[static_cast<size_t>(k)] = M(r, k);
    }
  }
  // a single row or a single column of numbers
  std::vector<double> flat;
  if (M.rows() == 1 || M.cols() == 1) {
    for (Eigen::Index i = 0; i < M.size(); ++i) flat.push_back(M(i));
  } else {
    for (Eigen::Index r = 0; r < M.rows(); ++r) flat.push_back(M(r, 0));
  }
  return flat;
}

}  // namespace flexdyn::cli
