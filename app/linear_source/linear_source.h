#pragma once
// The system a linear-analysis command works on, from its command line (docs/linear-analysis.md
// "Command line"): a MODEL linearized at an operating point (--at-time/--state/--equilibrium,
// --method/--digits), or a state space read from --ss/--mat/--json; then, for the SISO commands,
// one --input/--output channel or a report transfer function --type I..VII (--partition,
// --feedback). flexdyn-cli and flexdyn-plot register and load it through these functions.

#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/linear/state_space.h"
#include "core/model/model.h"

namespace flexdyn::linear_source {

/// The source and channel options as given on the command line (empty = not given).
struct LinearSourceOptions {
  std::string model;  ///< positional MODEL (FlexDyn model file)
  double at_time_s = -1.0;
  std::string state_file;
  bool equilibrium = false;
  std::string ss_prefix;
  std::string mat_file;
  std::string json_file;
  std::string input;
  std::string output;
  std::string partition_file;
  std::string type;
  std::vector<std::string> feedback;  ///< Type VII feedback channels (MODEL with roles)
  std::string method = "richardson";
  int digits = 5;
  /// --conventional: compile the MODEL without geometric stiffening (CompileOptions), as
  /// `simulate --conventional` does: the report's conventional formulation.
  bool conventional = false;
};

/// A bad option combination or an unreadable model, state, state-space or partition file; the
/// message says which (file diagnostics as "file:line:col: error: ..." lines).
class LinearSourceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Receives a warning line (no program name, no newline), e.g. a linearization that did not reach
/// its accuracy; the matrices are still used.
using WarningSink = std::function<void(const std::string& message)>;

/// MODEL, --at-time, --state, --equilibrium, --ss, --mat, --json.
void AddModelSourceOptions(CLI::App* cmd, LinearSourceOptions* options);
/// --method, --digits, --conventional (MODEL linearization).
void AddLinearizationOptions(CLI::App* cmd, LinearSourceOptions* options);
/// --input, --output, --partition, --type, --feedback.
void AddChannelOptions(CLI::App* cmd, LinearSourceOptions* options);

/// The state space of the one model source (channel options ignored). *source_note (optional)
/// gets a JSON object {"method", "converged", "evaluations"} for a MODEL; *model (optional) the
/// compiled MODEL (untouched for the other sources). Throws LinearSourceError.
linear::StateSpace LoadSystem(const LinearSourceOptions& options, const WarningSink& warn,
                              std::string* source_note = nullptr,
                              std::shared_ptr<const Model>* model = nullptr);

/// The SISO system of tf/freqresp/margins/rlocus: a typed transfer function (a MODEL with --type
/// and no --partition through its controllers' roles, else the loaded system with --partition),
/// or one --input/--output channel (optional when the system has one). *warnings (optional) gets
/// the partition's warnings, *type_name (optional) "I".."VII" or "channel". Throws
/// LinearSourceError; std::invalid_argument from core/linear for unknown channels or types.
linear::StateSpace LoadSiso(const LinearSourceOptions& options, const WarningSink& warn,
                            std::vector<std::string>* warnings, std::string* type_name);

}  // namespace flexdyn::linear_source
