// flexdyn-cli linear analysis commands (docs/linear-analysis.md): linearize, eig, tf, freqresp,
// margins, rlocus, lsim. The handlers only parse options, read files through core/io (a MODEL
// and its --state file included), call core/linear on the in-memory model and format the results.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "core/io/model_file.h"
#include "core/io/state_file.h"
#include "core/io/state_space_file.h"
#include "core/linear/balance.h"
#include "core/linear/eigen_analysis.h"
#include "core/linear/frequency_response.h"
#include "core/linear/linearize.h"
#include "core/linear/margins.h"
#include "core/linear/mode_deformation.h"
#include "core/linear/model_linearization.h"
#include "core/linear/plant_controller.h"
#include "core/linear/root_locus.h"
#include "core/linear/time_response.h"
#include "core/linear/transfer_function.h"
#include "core/linear/zeros.h"

namespace flexdyn::cli {
namespace {

using flexdyn::io::JsonNumber;
using flexdyn::io::JsonString;
namespace lin = flexdyn::linear;

struct Common {
  std::string model;  // positional MODEL (FlexDyn model file)
  double at_time_s = -1.0;
  std::string state_file;
  bool equilibrium = false;
  std::string ss_prefix;
  std::string mat_file;
  std::string json_file;
  std::string input;
  std::string output;
  std::string out_file;
  std::string partition_file;
  std::string type;
  std::vector<std::string> feedback;  // Type VII feedback channels (MODEL with roles)
  std::string method = "richardson";
  int digits = 5;
};

class CommandError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void AddSourceOptions(CLI::App* cmd, Common* c) {
  cmd->add_option("MODEL", c->model, "FlexDyn model file (linearized at the operating point)");
  cmd->add_option("--at-time", c->at_time_s, "MODEL: linearize at this time of a nonlinear run, s");
  cmd->add_option("--state", c->state_file, "MODEL: linearize at the state in this file");
  cmd->add_flag("--equilibrium", c->equilibrium, "MODEL: linearize at a steady state found by the program");
  cmd->add_option("--ss", c->ss_prefix, "state-space text files PREFIX_A.txt .. PREFIX_D.txt");
  cmd->add_option("--mat", c->mat_file, "MAT-file (Level 5) holding A, B, C, D");
  cmd->add_option("--json", c->json_file, "JSON state space as written by 'linearize'");
  cmd->add_option("--out", c->out_file, "output file (default: standard output)");
  cmd->add_option("--method", c->method, "MODEL linearization: richardson (default) or report")
      ->check(CLI::IsMember({"richardson", "report"}));
  cmd->add_option("--digits", c->digits, "report method: significant digits to agree (default 5)");
}

void AddChannelOptions(CLI::App* cmd, Common* c) {
  cmd->add_option("--input", c->input, "input by name or 1-based index (typed: R_T/R_s channel)");
  cmd->add_option("--output", c->output, "output by name or 1-based index (typed: Z state)");
  cmd->add_option("--partition", c->partition_file, "plant/controller partition file (YAML) for --type");
  cmd->add_option("--type", c->type,
                  "report transfer-function type I..VII (--ss/--mat/--json: needs --partition; "
                  "MODEL: from the controllers' roles, or --partition on the closed loop)");
  cmd->add_option("--feedback", c->feedback,
                  "--type VII on a MODEL: control outputs (B) that keep feeding back (repeatable)");
}

// The MODEL form: reads and compiles the model file and, for --state, the state file (the core
// takes both in memory). Returns false with the reasons in *diagnostics.
bool MakeRequest(const Common& c, lin::OperatingPointRequest* req, Diagnostics* diagnostics) {
  const ModelSpec spec = io::ReadModelFile(c.model, diagnostics);
  if (diagnostics->has_errors()) return false;
  req->model = Compile(spec, CompileOptions{}, diagnostics);
  if (!req->model || diagnostics->has_errors()) return false;
  req->source_name = c.model;
  if (c.at_time_s >= 0.0) {
    req->kind = lin::OperatingPointRequest::Kind::kAtTime;
    req->at_time_s = c.at_time_s;
  } else if (!c.state_file.empty()) {
    req->kind = lin::OperatingPointRequest::Kind::kGivenState;
    return io::ReadStateFile(c.state_file, req->model->num_states(), SourceLoc{c.model}, "--state",
                             &req->state, diagnostics);
  } else if (c.equilibrium) {
    req->kind = lin::OperatingPointRequest::Kind::kEquilibrium;
  }
  return true;
}

lin::LinearizationOptions MakeLinearizationOptions(const Common& c) {
  lin::LinearizationOptions options;
  options.method = c.method == "report" ? lin::LinearizationOptions::Method::kReportQuadratic
                                        : lin::LinearizationOptions::Method::kRichardson;
  options.significant_digits = c.digits;
  return options;
}

void WarnIfNotConverged(const Common& c, const lin::LinearizationReport& report) {
  if (report.converged) return;
  // The matrices are still used, but the user must know they may be inaccurate.
  std::cerr << "flexdyn-cli: warning: the " << c.method << " linearization did not reach the "
            << "requested accuracy in " << report.messages.size() << " column(s)";
  if (!report.messages.empty()) std::cerr << ", e.g. " << report.messages.front();
  std::cerr << (c.method == "report" ? " (try the default --method richardson)" : "") << "\n";
}

// The state space of the command's one model source. *model (optional) gets the compiled MODEL
// (null for the other sources).
lin::StateSpace LoadSystem(const Common& c, std::string* source_note,
                           std::shared_ptr<const Model>* model = nullptr) {
  int sources = (!c.ss_prefix.empty()) + (!c.mat_file.empty()) + (!c.json_file.empty()) + (!c.model.empty());
  if (sources != 1) {
    throw CommandError("give exactly one model: MODEL, --ss PREFIX, --mat FILE or --json FILE");
  }
  Diagnostics diagnostics;
  lin::StateSpace sys;
  bool ok = false;
  const int points = (c.at_time_s >= 0.0) + (!c.state_file.empty()) + c.equilibrium;
  if (points > 1) throw CommandError("give at most one of --at-time, --state, --equilibrium");
  if (points > 0 && c.model.empty()) {
    throw CommandError("--at-time, --state and --equilibrium choose where a MODEL is linearized");
  }
  if (!c.model.empty()) {
    const lin::LinearizationOptions options = MakeLinearizationOptions(c);
    lin::LinearizationReport report;
    lin::OperatingPointRequest request;
    ok = MakeRequest(c, &request, &diagnostics) &&
         lin::LinearizeModel(request, &options, &sys, &report, &diagnostics);
    if (ok) WarnIfNotConverged(c, report);
    if (ok && model != nullptr) *model = request.model;
    if (ok && source_note != nullptr) {
      *source_note = std::string("{\"method\": ") + JsonString(c.method) +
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
    throw CommandError("cannot read the model:\n" + diagnostics.FormatAll());
  }
  return sys;
}

// A typed transfer function of a MODEL from its controllers' roles (plant and controller
// linearized separately, docs/linear-analysis.md "Plant/controller partition of a model").
lin::StateSpace SelectModelTyped(const Common& c, std::vector<std::string>* warnings, std::string* type_name) {
  if (c.input.empty() || c.output.empty()) throw CommandError("--type needs --input and --output");
  const lin::TransferFunctionType type = lin::ParseTransferFunctionType(c.type);
  if (!c.feedback.empty() && type != lin::TransferFunctionType::kVII) {
    throw CommandError("--feedback is used with --type VII");
  }
  const int points = (c.at_time_s >= 0.0) + (!c.state_file.empty()) + c.equilibrium;
  if (points > 1) throw CommandError("give at most one of --at-time, --state, --equilibrium");
  Diagnostics diagnostics;
  const lin::LinearizationOptions options = MakeLinearizationOptions(c);
  lin::LinearizationReport report;
  lin::PlantControllerLoop loop;
  lin::OperatingPointRequest request;
  if (!MakeRequest(c, &request, &diagnostics) ||
      !lin::LinearizeModelPlantController(request, &options, &loop, &report, &diagnostics) ||
      diagnostics.has_errors()) {
    throw CommandError("cannot read the model:\n" + diagnostics.FormatAll());
  }
  WarnIfNotConverged(c, report);
  for (const std::string& f : c.feedback) {
    loop.feedback_channels.push_back(lin::ResolveChannel(loop.control_output_names(), f, "control output"));
  }
  if (warnings != nullptr) *warnings = loop.warnings;
  if (type_name != nullptr) *type_name = lin::ToString(type);
  return lin::MakeTypedTransferFunction(loop, type, c.input, c.output);
}

// The SISO system the command works on: a typed report transfer function, or one input/output
// channel of the model.
lin::StateSpace SelectSiso(const Common& c, const lin::StateSpace& sys, std::vector<std::string>* warnings,
                           std::string* type_name) {
  if (!c.type.empty()) {
    if (c.partition_file.empty()) {
      throw CommandError("--type needs --partition FILE (or a MODEL whose controllers give the partition)");
    }
    if (!c.feedback.empty()) {
      throw CommandError("--feedback is for a MODEL's roles; with --partition list feedback_channels in the file");
    }
    if (c.input.empty() || c.output.empty()) throw CommandError("--type needs --input and --output");
    Diagnostics diagnostics;
    lin::PartitionSpec spec;
    if (!io::ReadPartitionFile(c.partition_file, &spec, &diagnostics)) {
      throw CommandError("cannot read the partition file:\n" + diagnostics.FormatAll());
    }
    const lin::PlantControllerModel pc = lin::BuildPlantControllerModel(sys, spec);
    if (warnings != nullptr) *warnings = pc.warnings;
    const lin::TransferFunctionType type = lin::ParseTransferFunctionType(c.type);
    if (type_name != nullptr) *type_name = lin::ToString(type);
    return lin::MakeTypedTransferFunction(pc, type, c.input, c.output);
  }
  if (!c.partition_file.empty()) throw CommandError("--partition is used with --type I..VII");
  if (!c.feedback.empty()) throw CommandError("--feedback is used with --type VII");
  if (c.input.empty() && sys.num_inputs() != 1) {
    throw CommandError("the model has " + std::to_string(sys.num_inputs()) + " inputs: choose one with --input");
  }
  if (c.output.empty() && sys.num_outputs() != 1) {
    throw CommandError("the model has " + std::to_string(sys.num_outputs()) + " outputs: choose one with --output");
  }
  const int in = c.input.empty() ? 0 : lin::ResolveChannel(sys.input_names, c.input, "input");
  const int out = c.output.empty() ? 0 : lin::ResolveChannel(sys.output_names, c.output, "output");
  if (type_name != nullptr) *type_name = "channel";
  return lin::SelectChannel(sys, in, out);
}

// The SISO system of tf/freqresp/margins/rlocus: a MODEL with --type and no --partition goes
// through the controllers' roles; everything else is loaded and then selected.
lin::StateSpace LoadSiso(const Common& c, std::vector<std::string>* warnings, std::string* type_name) {
  if (!c.model.empty() && !c.type.empty() && c.partition_file.empty()) {
    const int sources = (!c.ss_prefix.empty()) + (!c.mat_file.empty()) + (!c.json_file.empty());
    if (sources != 0) throw CommandError("give exactly one model: MODEL, --ss PREFIX, --mat FILE or --json FILE");
    return SelectModelTyped(c, warnings, type_name);
  }
  const lin::StateSpace sys = LoadSystem(c, nullptr);
  return SelectSiso(c, sys, warnings, type_name);
}

// Writes `text` to --out or stdout.
void Emit(const Common& c, const std::string& text) {
  if (c.out_file.empty()) {
    std::cout << text;
    return;
  }
  std::ofstream f(c.out_file, std::ios::binary);
  if (!f) throw CommandError("cannot write '" + c.out_file + "'");
  f << text;
  if (!f) throw CommandError("error writing '" + c.out_file + "'");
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

// Runs `body`, turning every error into a message and exit code 1.
void Run(const std::string& name, int* exit_code, const std::function<void()>& body) {
  try {
    body();
    *exit_code = 0;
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

// ------------------------------------------------------------------------------------ commands

void RegisterLinearize(CLI::App& app, int* exit_code) {
  auto c = std::make_shared<Common>();
  CLI::App* cmd = app.add_subcommand("linearize", "Linearize a model (or convert a state-space model): "
                                                  "writes A, B, C, D with names to .mat or JSON");
  AddSourceOptions(cmd, c.get());
  cmd->callback([c, exit_code]() {
    Run("linearize", exit_code, [&]() {
      std::string note;
      const lin::StateSpace sys = LoadSystem(*c, &note);
      const std::string ext = c->out_file.size() >= 4 ? c->out_file.substr(c->out_file.size() - 4) : "";
      if (ext == ".mat") {
        io::WriteStateSpaceMat(c->out_file, sys);
        return;
      }
      std::ostringstream s;
      std::map<std::string, std::string> extra;
      if (!note.empty()) extra["linearization"] = note;
      io::WriteStateSpaceJson(s, sys, extra);
      Emit(*c, s.str());
    });
  });
}

// Mode shapes of a MODEL's flexible bodies (core/linear/mode_deformation.h), long CSV:
// mode,body,node,x_m,y_m,z_m,component,re,im with component x, y, z (m), rx, ry, rz (rad) at each
// FE node, and xi1.. (node and position empty) for the modal amplitudes of every flexible body.
// `model` is the compiled MODEL that `sys` linearizes (null for the other sources).
void WriteModeDeformations(const Common& c, const std::shared_ptr<const Model>& model,
                           const lin::StateSpace& sys, const std::vector<lin::Mode>& modes,
                           const std::string& path) {
  if (c.model.empty() || !model) throw CommandError("--deformations needs a MODEL (it maps xi onto bodies)");
  std::ofstream f(path);
  if (!f) throw CommandError("cannot write '" + path + "'");
  static const char* kComponents[6] = {"x", "y", "z", "rx", "ry", "rz"};
  f << "mode,body,node,x_m,y_m,z_m,component,re,im\n";
  for (size_t k = 0; k < modes.size(); ++k) {
    for (const lin::BodyModeDeformation& d : lin::CalcModeDeformations(*model, modes[k], sys.state_names)) {
      for (int j = 0; j < d.xi.size(); ++j)
        f << (k + 1) << "," << d.body_name << ",,,,,xi" << (j + 1) << "," << Num(d.xi(j).real())
          << "," << Num(d.xi(j).imag()) << "\n";
      for (int node = 0; node < d.node_displacements.rows(); ++node) {
        const std::string where = std::to_string(k + 1) + "," + d.body_name + "," +
                                  std::to_string(node) + "," + Num(d.node_positions_B(node, 0)) +
                                  "," + Num(d.node_positions_B(node, 1)) + "," +
                                  Num(d.node_positions_B(node, 2)) + ",";
        for (int q = 0; q < 6; ++q)
          f << where << kComponents[q] << "," << Num(d.node_displacements(node, q).real()) << ","
            << Num(d.node_displacements(node, q).imag()) << "\n";
      }
    }
  }
}

void RegisterEig(CLI::App& app, int* exit_code) {
  auto c = std::make_shared<Common>();
  auto vectors_file = std::make_shared<std::string>();
  auto deformations_file = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("eig", "Eigenvalues: CSV re,im,wn_rad_s,freq_Hz,zeta");
  AddSourceOptions(cmd, c.get());
  cmd->add_option("--vectors", *vectors_file,
                  "also write mode shapes (CSV mode,state,re,im,magnitude,phase_deg)");
  cmd->add_option("--deformations", *deformations_file,
                  "MODEL: also write the flexible bodies' mode shapes (CSV mode,body,node,x_m,y_m,"
                  "z_m,component,re,im; FE nodes and modal amplitudes)");
  cmd->callback([c, vectors_file, deformations_file, exit_code]() {
    Run("eig", exit_code, [&]() {
      std::shared_ptr<const Model> model;
      const lin::StateSpace sys = LoadSystem(*c, nullptr, &model);
      const bool with_vectors = !vectors_file->empty() || !deformations_file->empty();
      const std::vector<lin::Mode> modes = lin::CalcModes(sys, with_vectors);
      if (!deformations_file->empty()) WriteModeDeformations(*c, model, sys, modes, *deformations_file);
      std::string text = "re,im,wn_rad_s,freq_Hz,zeta\n";
      for (const lin::Mode& m : modes) {
        text += Num(m.eigenvalue.real()) + "," + Num(m.eigenvalue.imag()) + "," + Num(m.wn_rad_s) + "," +
                Num(m.freq_Hz) + "," + Num(m.zeta) + "\n";
      }
      Emit(*c, text);
      if (!vectors_file->empty()) {
        std::ofstream f(*vectors_file);
        if (!f) throw CommandError("cannot write '" + *vectors_file + "'");
        f << "mode,state,re,im,magnitude,phase_deg\n";
        for (size_t k = 0; k < modes.size(); ++k) {
          for (const lin::ModeComponent& mc : lin::CalcModeShape(modes[k], sys.state_names)) {
            f << (k + 1) << "," << mc.state_name << "," << Num(mc.value.real()) << "," << Num(mc.value.imag())
              << "," << Num(mc.magnitude) << "," << Num(mc.phase_deg) << "\n";
          }
        }
      }
    });
  });
}

void RegisterTf(CLI::App& app, int* exit_code) {
  auto c = std::make_shared<Common>();
  auto mimo = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("tf", "Transfer function: poles, zeros, root gain, Bode gain, "
                                           "relative degree (JSON)");
  AddSourceOptions(cmd, c.get());
  AddChannelOptions(cmd, c.get());
  cmd->add_flag("--transmission-zeros", *mimo, "multivariable transmission zeros of all inputs/outputs");
  cmd->callback([c, mimo, exit_code]() {
    Run("tf", exit_code, [&]() {
      std::ostringstream s;
      if (*mimo) {
        const lin::StateSpace sys = LoadSystem(*c, nullptr);
        const lin::TransmissionZeros tz = lin::CalcTransmissionZeros(sys);
        Eigen::VectorXcd poles = lin::CalcEigenvalues(sys.A);
        lin::SortComplex(&poles);
        s << "{\n  \"inputs\": " << StringListJson(sys.input_names)
          << ",\n  \"outputs\": " << StringListJson(sys.output_names)
          << ",\n  \"poles\": " << ComplexListJson(poles)
          << ",\n  \"transmission_zeros\": " << ComplexListJson(tz.zeros)
          << ",\n  \"normal_rank\": " << tz.normal_rank
          << ",\n  \"degenerate\": " << (tz.degenerate ? "true" : "false") << "\n}\n";
        Emit(*c, s.str());
        return;
      }
      std::vector<std::string> warnings;
      std::string type_name;
      const lin::StateSpace siso = LoadSiso(*c, &warnings, &type_name);
      const lin::TransferFunction tf = lin::CalcTransferFunction(siso);
      s << "{\n  \"type\": " << JsonString(type_name) << ",\n  \"input\": " << JsonString(tf.input_name)
        << ",\n  \"output\": " << JsonString(tf.output_name)
        << ",\n  \"poles\": " << ComplexListJson(tf.poles)
        << ",\n  \"zeros\": " << ComplexListJson(tf.zeros)
        << ",\n  \"root_gain\": " << JsonNumber(tf.root_gain)
        << ",\n  \"bode_gain\": " << JsonNumber(tf.bode_gain)
        << ",\n  \"relative_degree\": " << tf.relative_degree
        << ",\n  \"num_origin_poles\": " << tf.num_origin_poles
        << ",\n  \"num_origin_zeros\": " << tf.num_origin_zeros
        << ",\n  \"identically_zero\": " << (tf.identically_zero ? "true" : "false")
        << ",\n  \"feedthrough\": " << JsonNumber(tf.feedthrough)
        << ",\n  \"warnings\": " << StringListJson(warnings) << "\n}\n";
      Emit(*c, s.str());
    });
  });
}

void RegisterFreqresp(CLI::App& app, int* exit_code) {
  auto c = std::make_shared<Common>();
  auto w_file = std::make_shared<std::string>();
  auto wmin = std::make_shared<double>(0.0);
  auto wmax = std::make_shared<double>(0.0);
  auto points = std::make_shared<int>(0);
  CLI::App* cmd = app.add_subcommand("freqresp", "Frequency response: CSV w_rad_s,re,im,mag_dB,phase_deg");
  AddSourceOptions(cmd, c.get());
  AddChannelOptions(cmd, c.get());
  cmd->add_option("--w", *w_file, "frequencies (rad/s), one per line");
  cmd->add_option("--wmin", *wmin, "lowest frequency, rad/s (default: automatic)");
  cmd->add_option("--wmax", *wmax, "highest frequency, rad/s (default: automatic)");
  cmd->add_option("--points", *points, "exactly this many log-spaced points from --wmin to --wmax");
  cmd->callback([c, w_file, wmin, wmax, points, exit_code]() {
    Run("freqresp", exit_code, [&]() {
      const lin::StateSpace siso = LoadSiso(*c, nullptr, nullptr);
      lin::FrequencyResponse fr;
      if (!w_file->empty()) {
        if (*points > 0 || *wmin > 0.0 || *wmax > 0.0) throw CommandError("--w excludes --wmin/--wmax/--points");
        fr = lin::CalcFrequencyResponse(siso, ReadColumnFile(*w_file, nullptr, nullptr));
      } else if (*points > 0) {
        if (!(*wmin > 0.0) || !(*wmax > *wmin) || *points < 2) {
          throw CommandError("--points needs --wmin > 0, --wmax > --wmin and at least 2 points");
        }
        std::vector<double> w;
        for (int i = 0; i < *points; ++i) {
          w.push_back(*wmin * std::pow(*wmax / *wmin, static_cast<double>(i) / (*points - 1)));
        }
        fr = lin::CalcFrequencyResponse(siso, w);
      } else {
        lin::FrequencyGridOptions grid;
        grid.w_min_rad_s = *wmin;
        grid.w_max_rad_s = *wmax;
        fr = lin::CalcFrequencyResponseAuto(siso, grid);
      }
      std::string text = "w_rad_s,re,im,mag_dB,phase_deg\n";
      for (size_t i = 0; i < fr.w_rad_s.size(); ++i) {
        text += Num(fr.w_rad_s[i]) + "," + Num(fr.response[i].real()) + "," + Num(fr.response[i].imag()) + "," +
                Num(fr.mag_dB[i]) + "," + Num(fr.phase_deg[i]) + "\n";
      }
      Emit(*c, text);
    });
  });
}

void RegisterMargins(CLI::App& app, int* exit_code) {
  auto c = std::make_shared<Common>();
  CLI::App* cmd = app.add_subcommand("margins", "Gain, phase and delay margins of a loop L (1 + L = 0), JSON");
  AddSourceOptions(cmd, c.get());
  AddChannelOptions(cmd, c.get());
  cmd->callback([c, exit_code]() {
    Run("margins", exit_code, [&]() {
      std::vector<std::string> warnings;
      std::string type_name;
      const lin::StateSpace loop = LoadSiso(*c, &warnings, &type_name);
      const lin::Margins m = lin::CalcMargins(loop);
      std::ostringstream s;
      s << "{\n  \"type\": " << JsonString(type_name) << ",\n  \"input\": " << JsonString(loop.input_names[0])
        << ",\n  \"output\": " << JsonString(loop.output_names[0])
        << ",\n  \"gain_margin\": " << JsonNumber(m.gain_margin)
        << ",\n  \"gain_margin_dB\": " << JsonNumber(m.gain_margin_dB)
        << ",\n  \"gain_margin_w_rad_s\": " << JsonNumber(m.w_gain_margin_rad_s)
        << ",\n  \"phase_margin_deg\": " << JsonNumber(m.phase_margin_deg)
        << ",\n  \"phase_margin_w_rad_s\": " << JsonNumber(m.w_phase_margin_rad_s)
        << ",\n  \"delay_margin_s\": " << JsonNumber(m.delay_margin_s)
        << ",\n  \"delay_margin_w_rad_s\": " << JsonNumber(m.w_delay_margin_rad_s)
        << ",\n  \"closed_loop_stable\": " << (m.closed_loop_stable ? "true" : "false")
        << ",\n  \"gain_crossovers\": [";
      for (size_t i = 0; i < m.gain_crossovers.size(); ++i) {
        const lin::GainCrossover& g = m.gain_crossovers[i];
        s << (i ? "," : "") << "\n    {\"w_rad_s\": " << JsonNumber(g.w_rad_s) << ", \"phase_deg\": "
          << JsonNumber(g.phase_deg) << ", \"phase_margin_deg\": " << JsonNumber(g.phase_margin_deg)
          << ", \"delay_margin_s\": " << JsonNumber(g.delay_margin_s) << "}";
      }
      s << (m.gain_crossovers.empty() ? "]" : "\n  ]") << ",\n  \"phase_crossovers\": [";
      for (size_t i = 0; i < m.phase_crossovers.size(); ++i) {
        const lin::PhaseCrossover& p = m.phase_crossovers[i];
        s << (i ? "," : "") << "\n    {\"w_rad_s\": " << JsonNumber(p.w_rad_s) << ", \"phase_deg\": "
          << JsonNumber(p.phase_deg) << ", \"gain_margin\": " << JsonNumber(p.gain_margin)
          << ", \"gain_margin_dB\": " << JsonNumber(p.gain_margin_dB)
          << ", \"asymptotic\": " << (p.asymptotic ? "true" : "false") << "}";
      }
      s << (m.phase_crossovers.empty() ? "]" : "\n  ]") << ",\n  \"warnings\": " << StringListJson(warnings)
        << "\n}\n";
      Emit(*c, s.str());
    });
  });
}

void RegisterRlocus(CLI::App& app, int* exit_code) {
  auto c = std::make_shared<Common>();
  auto k_file = std::make_shared<std::string>();
  auto negative = std::make_shared<bool>(false);
  auto k_max = std::make_shared<double>(0.0);
  auto info_file = std::make_shared<std::string>();
  auto point = std::make_shared<std::vector<double>>();
  CLI::App* cmd = app.add_subcommand("rlocus", "Root locus: CSV k,branch,re,im (eig(A - k/(1+kD) B C))");
  AddSourceOptions(cmd, c.get());
  AddChannelOptions(cmd, c.get());
  cmd->add_option("--k", *k_file, "gains, one per line (default: adaptive 0..k_max)");
  cmd->add_flag("--negative", *negative, "complementary locus, k from 0 to -inf");
  cmd->add_option("--kmax", *k_max, "largest |k| (default: from the zero-pole gain and relative degree)");
  cmd->add_option("--info", *info_file, "also write asymptotes and breakaway points (JSON)");
  cmd->add_option("--point", *point, "print the gain and damping at s = RE IM (JSON) instead")->expected(2);
  cmd->callback([c, k_file, negative, k_max, info_file, point, exit_code]() {
    Run("rlocus", exit_code, [&]() {
      const lin::StateSpace loop = LoadSiso(*c, nullptr, nullptr);
      if (point->size() == 2) {
        const lin::LocusPoint p = lin::CalcGainAtPoint(loop, {(*point)[0], (*point)[1]});
        std::ostringstream s;
        s << "{\n  \"s\": {\"re\": " << JsonNumber(p.s.real()) << ", \"im\": " << JsonNumber(p.s.imag())
          << "},\n  \"k\": " << JsonNumber(p.k) << ",\n  \"k_complex\": {\"re\": " << JsonNumber(p.k_complex.real())
          << ", \"im\": " << JsonNumber(p.k_complex.imag()) << "},\n  \"angle_error_deg\": "
          << JsonNumber(p.angle_error_deg) << ",\n  \"wn_rad_s\": " << JsonNumber(p.wn_rad_s)
          << ",\n  \"zeta\": " << JsonNumber(p.zeta) << "\n}\n";
        Emit(*c, s.str());
        return;
      }
      lin::RootLocusOptions options;
      options.negative_gains = *negative;
      options.k_max = *k_max;
      if (!k_file->empty()) options.gains = ReadColumnFile(*k_file, nullptr, nullptr);
      const lin::RootLocus rl = lin::CalcRootLocus(loop, options);
      std::string text = "k,branch,re,im\n";
      for (Eigen::Index i = 0; i < rl.roots.rows(); ++i) {
        for (Eigen::Index b = 0; b < rl.roots.cols(); ++b) {
          text += Num(rl.gains[static_cast<size_t>(i)]) + "," + std::to_string(b + 1) + "," +
                  Num(rl.roots(i, b).real()) + "," + Num(rl.roots(i, b).imag()) + "\n";
        }
      }
      Emit(*c, text);
      if (!info_file->empty()) {
        std::ofstream f(*info_file);
        if (!f) throw CommandError("cannot write '" + *info_file + "'");
        f << "{\n  \"open_loop_poles\": " << ComplexListJson(rl.open_loop_poles)
          << ",\n  \"open_loop_zeros\": " << ComplexListJson(rl.open_loop_zeros)
          << ",\n  \"root_gain\": " << JsonNumber(rl.root_gain)
          << ",\n  \"relative_degree\": " << rl.relative_degree
          << ",\n  \"centroid\": " << JsonNumber(rl.centroid) << ",\n  \"asymptote_angles_deg\": [";
        for (size_t i = 0; i < rl.asymptote_angles_deg.size(); ++i) {
          f << (i ? ", " : "") << JsonNumber(rl.asymptote_angles_deg[i]);
        }
        f << "],\n  \"breakaway_points\": [";
        for (size_t i = 0; i < rl.breakaway_points.size(); ++i) {
          const lin::BreakawayPoint& b = rl.breakaway_points[i];
          f << (i ? ", " : "") << "{\"re\": " << JsonNumber(b.s.real()) << ", \"im\": " << JsonNumber(b.s.imag())
            << ", \"k\": " << JsonNumber(b.k) << "}";
        }
        f << "]\n}\n";
      }
    });
  });
}

void RegisterLsim(CLI::App& app, int* exit_code) {
  auto c = std::make_shared<Common>();
  auto signal = std::make_shared<std::string>("step");
  auto amplitude = std::make_shared<double>(1.0);
  auto frequency = std::make_shared<double>(1.0);
  auto t_final = std::make_shared<double>(10.0);
  auto dt = std::make_shared<double>(0.01);
  auto method = std::make_shared<std::string>("exact");
  CLI::App* cmd = app.add_subcommand("lsim", "Linear time response: CSV t_s,<inputs>,<outputs>");
  AddSourceOptions(cmd, c.get());
  cmd->add_option("--input", c->input, "driven input by name or 1-based index (default: all inputs)");
  cmd->add_option("--input-signal", *signal, "step, impulse, sine, or a file with columns t,u (or t,u1..um)");
  cmd->add_option("--amplitude", *amplitude, "step/impulse/sine amplitude (default 1)");
  cmd->add_option("--frequency", *frequency, "sine frequency, rad/s (default 1)");
  cmd->add_option("--t-final", *t_final, "end time, s (default 10)");
  cmd->add_option("--dt", *dt, "output step, s (default 0.01)");
  cmd->add_option("--integrator", *method, "exact (matrix exponential, default) or adams (CR-144020 III-76)")
      ->check(CLI::IsMember({"exact", "adams"}));
  cmd->callback([c, signal, amplitude, frequency, t_final, dt, method, exit_code]() {
    Run("lsim", exit_code, [&]() {
      const lin::StateSpace sys = LoadSystem(*c, nullptr);
      std::vector<int> inputs;
      if (!c->input.empty()) {
        inputs.push_back(lin::ResolveChannel(sys.input_names, c->input, "input"));
      } else {
        for (int i = 0; i < sys.num_inputs(); ++i) inputs.push_back(i);
      }
      lin::InputSignal sig;
      sig.amplitude = *amplitude;
      sig.frequency_rad_s = *frequency;
      if (*signal == "step") {
        sig.kind = lin::InputSignal::Kind::kStep;
      } else if (*signal == "impulse") {
        sig.kind = lin::InputSignal::Kind::kImpulse;
      } else if (*signal == "sine") {
        sig.kind = lin::InputSignal::Kind::kSinusoid;
      } else {
        sig.kind = lin::InputSignal::Kind::kTable;
        int cols = 0;
        std::vector<std::vector<double>> rows;
        ReadColumnFile(*signal, &cols, &rows);
        if (cols != static_cast<int>(inputs.size()) + 1) {
          if (cols == sys.num_inputs() + 1) {
            inputs.clear();
            for (int i = 0; i < sys.num_inputs(); ++i) inputs.push_back(i);
          } else {
            throw CommandError("input file '" + *signal + "' has " + std::to_string(cols) +
                               " columns; expected t and one column per driven input (" +
                               std::to_string(inputs.size()) + ")");
          }
        }
        sig.table_value.resize(static_cast<Eigen::Index>(rows.size()), cols - 1);
        for (size_t r = 0; r < rows.size(); ++r) {
          sig.table_time.push_back(rows[r][0]);
          for (int k = 1; k < cols; ++k) sig.table_value(static_cast<Eigen::Index>(r), k - 1) = rows[r][static_cast<size_t>(k)];
        }
      }
      lin::TimeResponseOptions options;
      options.t_final_s = *t_final;
      options.dt_s = *dt;
      options.method = *method == "adams" ? lin::TimeResponseOptions::Method::kAdams
                                          : lin::TimeResponseOptions::Method::kExact;
      const lin::TimeResponse r = lin::CalcTimeResponse(sys, inputs, sig, options);
      std::string text = "t_s";
      for (const std::string& n : sys.input_names) text += "," + n;
      for (const std::string& n : sys.output_names) text += "," + n;
      text += "\n";
      for (size_t k = 0; k < r.t_s.size(); ++k) {
        text += Num(r.t_s[k]);
        for (Eigen::Index i = 0; i < r.u.cols(); ++i) text += "," + Num(r.u(static_cast<Eigen::Index>(k), i));
        for (Eigen::Index i = 0; i < r.y.cols(); ++i) text += "," + Num(r.y(static_cast<Eigen::Index>(k), i));
        text += "\n";
      }
      Emit(*c, text);
    });
  });
}

}  // namespace

void RegisterLinearCommands(CLI::App& app, int* exit_code) {
  RegisterLinearize(app, exit_code);
  RegisterEig(app, exit_code);
  RegisterTf(app, exit_code);
  RegisterFreqresp(app, exit_code);
  RegisterMargins(app, exit_code);
  RegisterRlocus(app, exit_code);
  RegisterLsim(app, exit_code);
}

}  // namespace flexdyn::cli
