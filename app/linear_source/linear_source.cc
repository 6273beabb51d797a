#include "app/linear_source/linear_source.h"

#include <cstdio>

#include "app/linear_source/option_values.h"
#include "core/io/model_file.h"
#include "core/io/state_file.h"
#include "core/io/state_space_file.h"
#include "core/linear/linearize.h"
#include "core/linear/model_linearization.h"
#include "core/linear/plant_controller.h"
#include "core/linear/transfer_function.h"

namespace flexdyn::linear_source {
namespace {

namespace lin = flexdyn::linear;
using Error = LinearSourceError;

// The MODEL form: reads and compiles the model file and, for --state, the state file (the core
// takes both in memory). Returns false with the reasons in *diagnostics.
bool MakeRequest(const LinearSourceOptions& c, const WarningSink& warn, lin::OperatingPointRequest* req,
                 Diagnostics* diagnostics) {
  const ModelSpec spec = io::ReadModelFile(c.model, diagnostics);
  if (diagnostics->has_errors()) return false;
  CompileOptions compile_options;
  compile_options.geometric_stiffening = !c.conventional;
  req->model = Compile(spec, compile_options, diagnostics);
  if (!req->model || diagnostics->has_errors()) return false;
  req->source_name = c.model;
  if (c.at_time_s >= 0.0) {
    req->kind = lin::OperatingPointRequest::Kind::kAtTime;
    req->at_time_s = c.at_time_s;
    // The run to --at-time takes the model's settings but ends at T, whatever its t_end (as
    // `simulate --t-end T` does): legal, but said, since a T past t_end may be a unit slip.
    const double t_end = req->model->simulation().t_end;
    if (c.at_time_s > t_end && warn) {
      char text[160];
      std::snprintf(text, sizeof(text),
                    "--at-time %.9g s is past the model's t_end = %.9g s: the nonlinear run "
                    "continues to it", c.at_time_s, t_end);
      warn(text);
    }
  } else if (!c.state_file.empty()) {
    req->kind = lin::OperatingPointRequest::Kind::kGivenState;
    return io::ReadStateFile(c.state_file, req->model->num_states(), SourceLoc{c.model}, "--state",
                             &req->state, diagnostics);
  } else if (c.equilibrium) {
    req->kind = lin::OperatingPointRequest::Kind::kEquilibrium;
  }
  return true;
}

lin::LinearizationOptions MakeLinearizationOptions(const LinearSourceOptions& c) {
  lin::LinearizationOptions options;
  options.method = c.method == "report" ? lin::LinearizationOptions::Method::kReportQuadratic
                                        : lin::LinearizationOptions::Method::kRichardson;
  options.significant_digits = c.digits;
  return options;
}

void WarnIfNotConverged(const LinearSourceOptions& c, const lin::LinearizationReport& report,
                        const WarningSink& warn) {
  if (report.converged || !warn) return;
  // The matrices are still used, but the user must know they may be inaccurate.
  std::string text = "the " + c.method + " linearization did not reach the requested accuracy in " +
                     std::to_string(report.messages.size()) + " column(s)";
  if (!report.messages.empty()) text += ", e.g. " + report.messages.front();
  text += c.method == "report" ? " (try the default --method richardson)" : "";
  warn(text);
}

// A typed transfer function of a MODEL from its controllers' roles (plant and controller
// linearized separately, docs/linear-analysis.md "Plant/controller partition of a model").
lin::StateSpace SelectModelTyped(const LinearSourceOptions& c, const WarningSink& warn,
                                 std::vector<std::string>* warnings, std::string* type_name) {
  if (c.input.empty() || c.output.empty()) throw Error("--type needs --input and --output");
  const lin::TransferFunctionType type = lin::ParseTransferFunctionType(c.type);
  if (!c.feedback.empty() && type != lin::TransferFunctionType::kVII) {
    throw Error("--feedback is used with --type VII");
  }
  const int points = (c.at_time_s >= 0.0) + (!c.state_file.empty()) + c.equilibrium;
  if (points > 1) throw Error("give at most one of --at-time, --state, --equilibrium");
  Diagnostics diagnostics;
  const lin::LinearizationOptions options = MakeLinearizationOptions(c);
  lin::LinearizationReport report;
  lin::PlantControllerLoop loop;
  lin::OperatingPointRequest request;
  if (!MakeRequest(c, warn, &request, &diagnostics) ||
      !lin::LinearizeModelPlantController(request, &options, &loop, &report, &diagnostics) ||
      diagnostics.has_errors()) {
    throw Error("cannot read the model:\n" + diagnostics.FormatAll());
  }
  WarnIfNotConverged(c, report, warn);
  for (const std::string& f : c.feedback) {
    loop.feedback_channels.push_back(lin::ResolveChannel(loop.control_output_names(), f, "control output"));
  }
  if (warnings != nullptr) *warnings = loop.warnings;
  if (type_name != nullptr) *type_name = lin::ToString(type);
  return lin::MakeTypedTransferFunction(loop, type, c.input, c.output);
}

// The SISO system the command works on: a typed report transfer function, or one input/output
// channel of the model.
lin::StateSpace SelectSiso(const LinearSourceOptions& c, const lin::StateSpace& sys,
                           std::vector<std::string>* warnings, std::string* type_name) {
  if (!c.type.empty()) {
    if (c.partition_file.empty()) {
      throw Error("--type needs --partition FILE (or a MODEL whose controllers give the partition)");
    }
    if (!c.feedback.empty()) {
      throw Error("--feedback is for a MODEL's roles; with --partition list feedback_channels in the file");
    }
    if (c.input.empty() || c.output.empty()) throw Error("--type needs --input and --output");
    Diagnostics diagnostics;
    lin::PartitionSpec spec;
    if (!io::ReadPartitionFile(c.partition_file, &spec, &diagnostics)) {
      throw Error("cannot read the partition file:\n" + diagnostics.FormatAll());
    }
    const lin::PlantControllerModel pc = lin::BuildPlantControllerModel(sys, spec);
    if (warnings != nullptr) *warnings = pc.warnings;
    const lin::TransferFunctionType type = lin::ParseTransferFunctionType(c.type);
    if (type_name != nullptr) *type_name = lin::ToString(type);
    return lin::MakeTypedTransferFunction(pc, type, c.input, c.output);
  }
  if (!c.partition_file.empty()) throw Error("--partition is used with --type I..VII");
  if (!c.feedback.empty()) throw Error("--feedback is used with --type VII");
  if (c.input.empty() && sys.num_inputs() != 1) {
    throw Error("the model has " + std::to_string(sys.num_inputs()) + " inputs: choose one with --input");
  }
  if (c.output.empty() && sys.num_outputs() != 1) {
    throw Error("the model has " + std::to_string(sys.num_outputs()) + " outputs: choose one with --output");
  }
  const int in = c.input.empty() ? 0 : lin::ResolveChannel(sys.input_names, c.input, "input");
  const int out = c.output.empty() ? 0 : lin::ResolveChannel(sys.output_names, c.output, "output");
  if (type_name != nullptr) *type_name = "channel";
  return lin::SelectChannel(sys, in, out);
}

}  // namespace

void AddModelSourceOptions(CLI::App* cmd, LinearSourceOptions* c) {
  cmd->add_option("MODEL", c->model, "FlexDyn model file (linearized at the operating point)");
  // Read like the model file's times ('2 min'; nan, inf, overflow are errors), >= 0: a bad value
  // is an error naming the option (exit status 2). A time past the model's t_end is legal (the
  // run to it continues past t_end, with a warning: MakeRequest).
  cmd->add_option("--at-time", c->at_time_s,
                  "MODEL: linearize at this time of a nonlinear run, s, >= 0 (0 = the initial state; past "
                  "the model's t_end the run continues, with a warning)")
      ->transform(cli::QuantityValue(io::kTime, cli::NotNegative("the initial state")));
  cmd->add_option("--state", c->state_file, "MODEL: linearize at the state in this file");
  cmd->add_flag("--equilibrium", c->equilibrium, "MODEL: linearize at a steady state found by the program");
  cmd->add_option("--ss", c->ss_prefix, "state-space text files PREFIX_A.txt .. PREFIX_D.txt");
  cmd->add_option("--mat", c->mat_file, "MAT-file (Level 5) holding A, B, C, D");
  cmd->add_option("--json", c->json_file, "JSON state space as written by 'linearize'");
}

void AddLinearizationOptions(CLI::App* cmd, LinearSourceOptions* c) {
  cmd->add_option("--method", c->method, "MODEL linearization: richardson (default) or report")
      ->check(CLI::IsMember({"richardson", "report"}));
  cmd->add_option("--digits", c->digits, "report method: significant digits to agree (default 5)");
  cmd->add_flag("--conventional", c->conventional,
                "MODEL: compile without geometric stiffening (as simulate --conventional)");
}

void AddChannelOptions(CLI::App* cmd, LinearSourceOptions* c) {
  cmd->add_option("--input", c->input, "input by name or 1-based index (typed: R_T/R_s channel)");
  cmd->add_option("--output", c->output, "output by name or 1-based index (typed: Z state)");
  cmd->add_option("--partition", c->partition_file, "plant/controller partition file (YAML) for --type");
  cmd->add_option("--type", c->type,
                  "report transfer-function type I..VII (--ss/--mat/--json: needs --partition; "
                  "MODEL: from the controllers' roles, or --partition on the closed loop)");
  cmd->add_option("--feedback", c->feedback,
                  "--type VII on a MODEL: control outputs (B) that keep feeding back (repeatable)");
}

linear::StateSpace LoadSystem(const LinearSourceOptions& c, const WarningSink& warn,
                              std::string* source_note, std::shared_ptr<const Model>* model) {
  int sources = (!c.ss_prefix.empty()) + (!c.mat_file.empty()) + (!c.json_file.empty()) + (!c.model.empty());
  if (sources != 1) {
    throw Error("give exactly one model: MODEL, --ss PREFIX, --mat FILE or --json FILE");
  }
  Diagnostics diagnostics;
  lin::StateSpace sys;
  bool ok = false;
  const int points = (c.at_time_s >= 0.0) + (!c.state_file.empty()) + c.equilibrium;
  if (points > 1) throw Error("give at most one of --at-time, --state, --equilibrium");
  if (points > 0 && c.model.empty()) {
    throw Error("--at-time, --state and --equilibrium choose where a MODEL is linearized");
  }
  if (c.conventional && c.model.empty()) {
    throw Error("--conventional chooses how a MODEL is compiled; --ss/--mat/--json are already linear");
  }
  if (!c.model.empty()) {
    const lin::LinearizationOptions options = MakeLinearizationOptions(c);
    lin::LinearizationReport report;
    lin::OperatingPointRequest request;
    ok = MakeRequest(c, warn, &request, &diagnostics) &&
         lin::LinearizeModel(request, &options, &sys, &report, &diagnostics);
    if (ok) WarnIfNotConverged(c, report, warn);
    if (ok && model != nullptr) *model = request.model;
    if (ok && source_note != nullptr) {
      *source_note = std::string("{\"method\": ") + io::JsonString(c.method) +
                     ", \"converged\": " + (report.converged ? "true" : "false") +
                     ", \"evaluations\": " + std::to_string(report.num_evaluations) + "}";
    }
  } else if (!c.ss_prefix.empty()) {
    ok = io::ReadStateSpaceText(c.ss_prefix, &sys, &diagnostics);
  } else if (!c.mat_file.empty()) {
    ok = io::ReadStateSpaceMat(c.mat_file, &sys, &diagnostics);
  } else {
    ok = io::ReadStateSpaceJson(c.json_file, &sys, &diagnostics);
  }
  if (!ok || diagnostics.has_errors()) {
    throw Error("cannot read the model:\n" + diagnostics.FormatAll());
  }
  return sys;
}

linear::StateSpace LoadSiso(const LinearSourceOptions& c, const WarningSink& warn,
                            std::vector<std::string>* warnings, std::string* type_name) {
  if (!c.model.empty() && !c.type.empty() && c.partition_file.empty()) {
    const int sources = (!c.ss_prefix.empty()) + (!c.mat_file.empty()) + (!c.json_file.empty());
    if (sources != 0) throw Error("give exactly one model: MODEL, --ss PREFIX, --mat FILE or --json FILE");
    return SelectModelTyped(c, warn, warnings, type_name);
  }
  const lin::StateSpace sys = LoadSystem(c, warn, nullptr);
  return SelectSiso(c, sys, warnings, type_name);
}

}  // namespace flexdyn::linear_source
