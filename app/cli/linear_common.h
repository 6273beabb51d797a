#pragma once
// What the linear-analysis commands (cmd_linearize.cc .. cmd_lsim.cc) share: their options (the
// shared source/channel options of app/linear_source plus --out), running a command body with
// its errors turned into messages, writing the result, and the number/JSON formats.

#include <CLI/CLI.hpp>

#include <Eigen/Core>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/linear_source/linear_source.h"

namespace flexdyn::cli {

/// A linear-analysis command's options: model source and channel (shared with flexdyn-plot) and
/// the output file.
struct Common : linear_source::LinearSourceOptions {
  std::string out_file;  ///< --out (empty: standard output)
};

class CommandError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// MODEL .. --json, --out, --method, --digits (in this order: it is the --help order).
void AddSourceOptions(CLI::App* cmd, Common* c);
using linear_source::AddChannelOptions;

/// Prints "flexdyn-cli: warning: MESSAGE" on standard error (the loaders' WarningSink).
void WarnOnStderr(const std::string& message);

/// Writes `text` to --out or stdout. Throws CommandError when the file cannot be written.
void Emit(const Common& c, const std::string& text);

/// Runs `body`, turning every error into "flexdyn-cli NAME: error: ..." and exit code 1.
void Run(const std::string& name, int* exit_code, const std::function<void()>& body);

/// %.17g, the round-trip format of every CSV number.
std::string Num(double v);
/// [{"re": .., "im": ..}, ...]
std::string ComplexListJson(const Eigen::VectorXcd& v);
/// ["a", "b", ...]
std::string StringListJson(const std::vector<std::string>& v);

/// Numbers of a whitespace/comma separated file: a single row or column flattened, else the first
/// column. *num_columns and *rows (optional) get the table. Throws CommandError.
std::vector<double> ReadColumnFile(const std::string& path, int* num_columns,
                                   std::vector<std::vector<double>>* rows);

}  // namespace flexdyn::cli
