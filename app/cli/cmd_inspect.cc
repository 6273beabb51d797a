// flexdyn-cli inspect (README "Command line"): what the compiler made of a model file — per body
// its mass, mass centre, inertia about the reference point and the mass centre, the modal
// description present, the clamped modes with their effective modal masses; the system's mass
// properties in the initial configuration (core/dynamics/mass_properties.h). Text or JSON.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/cli/commands.h"
#include "app/cli/linear_common.h"
#include "app/cli/model_loading.h"
#include "core/dynamics/mass_properties.h"
#include "core/io/atomic_file.h"
#include "core/io/model_file.h"
#include "core/io/state_space_file.h"

namespace flexdyn::cli {
namespace {

struct InspectArgs {
  std::string model;
  bool json = false;
  bool conventional = false;
  std::string out;
};

// JSON number, null for NaN/inf (JSON has neither).
std::string J(double v) { return std::isfinite(v) ? Num(v) : "null"; }

std::string JVec(const Eigen::VectorXd& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + J(v(i));
  return s + "]";
}

std::string JMat3(const Eigen::Matrix3d& M) {
  std::string s = "[";
  for (int r = 0; r < 3; ++r) s += (r ? ", " : "") + JVec(M.row(r).transpose());
  return s + "]";
}

std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, v);
  return buf;
}

std::string TVec(const Eigen::VectorXd& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? " " : "") + Fmt("% .9g", v(i));
  return s + "]";
}

std::string TMat3(const Eigen::Matrix3d& M, const std::string& indent) {
  std::string s;
  for (int r = 0; r < 3; ++r) s += indent + TVec(M.row(r).transpose()) + "\n";
  return s;
}

const char* kDirections[6] = {"v_x", "v_y", "v_z", "w_x", "w_y", "w_z"};

std::string FormatJson(const std::string& model_name, const std::vector<dynamics::BodyMassProperties>& bodies,
                       const dynamics::SystemMassProperties& sys) {
  std::ostringstream s;
  s << "{\n  \"model\": " << io::JsonString(model_name) << ",\n  \"bodies\": [";
  for (size_t b = 0; b < bodies.size(); ++b) {
    const dynamics::BodyMassProperties& p = bodies[b];
    s << (b ? "," : "") << "\n    {\"name\": " << io::JsonString(p.name) << ", \"mass_kg\": " << J(p.mass)
      << ",\n     \"p_BoBcm_B_m\": " << JVec(p.p_BoBcm_B) << ",\n     \"I_Bo_B_kg_m2\": " << JMat3(p.I_Bo_B)
      << ",\n     \"I_Bcm_B_kg_m2\": " << JMat3(p.I_Bcm_B) << ",\n     \"num_modes\": " << p.num_modes
      << ", \"integrals_present\": " << StringListJson(p.integrals_present);
    if (p.num_modes > 0) {
      s << ",\n     \"clamped_modes\": [";
      for (int r = 0; r < p.num_modes; ++r) {
        const double w = p.clamped_omega_rad_s(r);
        s << (r ? "," : "") << "\n       {\"mode\": " << (r + 1) << ", \"omega_rad_s\": " << J(w)
          << ", \"freq_Hz\": " << J(w / (2.0 * M_PI))
          << ", \"effective_mass\": " << JVec(p.effective_mass.row(r).transpose()) << "}";
      }
      s << "],\n     \"effective_mass_columns\": [\"v_x_kg\", \"v_y_kg\", \"v_z_kg\", \"w_x_kg_m2\", "
           "\"w_y_kg_m2\", \"w_z_kg_m2\"],\n     \"effective_mass_sum\": "
        << JVec(p.effective_mass_sum) << ",\n     \"effective_mass_fraction\": " << JVec(p.effective_mass_fraction);
    }
    s << "}";
  }
  s << "\n  ],\n  \"system\": {\"mass_kg\": " << J(sys.mass) << ", \"p_NoScm_N_m\": " << JVec(sys.p_NoScm_N)
    << ",\n             \"I_Scm_N_kg_m2\": " << JMat3(sys.I_Scm_N) << "}\n}\n";
  return s.str();
}

std::string FormatText(const std::string& model_name, const std::vector<dynamics::BodyMassProperties>& bodies,
                       const dynamics::SystemMassProperties& sys) {
  std::string s = "model " + model_name + "\n";
  for (const dynamics::BodyMassProperties& p : bodies) {
    s += "\nbody " + p.name + (p.num_modes ? " (flexible, " + std::to_string(p.num_modes) + " modes)" : " (rigid)") + "\n";
    s += "  mass                 " + Fmt("%.9g", p.mass) + " kg\n";
    s += "  mass centre p_BoBcm_B " + TVec(p.p_BoBcm_B) + " m\n";
    s += "  inertia about Bo, in B (kg m^2):\n" + TMat3(p.I_Bo_B, "    ");
    s += "  inertia about the mass centre, in B (kg m^2):\n" + TMat3(p.I_Bcm_B, "    ");
    if (p.num_modes == 0) continue;
    std::string present;
    for (const std::string& n : p.integrals_present) present += (present.empty() ? "" : ", ") + n;
    s += "  modal description: " + present + "\n";
    s += "  clamped modes and effective modal masses (v: kg, w: kg m^2 about Bo):\n";
    char line[256];
    std::snprintf(line, sizeof(line), "    %4s %14s %14s", "mode", "freq_Hz", "omega_rad_s");
    s += line;
    for (const char* d : kDirections) {
      std::snprintf(line, sizeof(line), " %13s", d);
      s += line;
    }
    s += "\n";
    for (int r = 0; r < p.num_modes; ++r) {
      const double w = p.clamped_omega_rad_s(r);
      std::snprintf(line, sizeof(line), "    %4d %14.7g %14.7g", r + 1, w / (2.0 * M_PI), w);
      s += line;
      for (int d = 0; d < 6; ++d) s += Fmt(" %13.6g", p.effective_mass(r, d));
      s += "\n";
    }
    std::snprintf(line, sizeof(line), "    %4s %14s %14s", "sum", "", "");
    s += line;
    for (int d = 0; d < 6; ++d) s += Fmt(" %13.6g", p.effective_mass_sum(d));
    s += "\n";
    std::snprintf(line, sizeof(line), "    %-34s", "fraction of m, m, m, Jxx, Jyy, Jzz");
    s += line;
    for (int d = 0; d < 6; ++d) s += Fmt(" %13.6g", p.effective_mass_fraction(d));
    s += "\n";
  }
  s += "\nsystem (initial configuration)\n";
  s += "  mass                 " + Fmt("%.9g", sys.mass) + " kg\n";
  s += "  mass centre p_NoScm_N " + TVec(sys.p_NoScm_N) + " m\n";
  s += "  inertia about the system mass centre, in N (kg m^2):\n" + TMat3(sys.I_Scm_N, "    ");
  return s;
}

void RunInspect(const InspectArgs& args) {
  Diagnostics diags;
  CompileOptions options;
  options.geometric_stiffening = !args.conventional;
  const std::shared_ptr<const Model> model = ReadAndCompileModel(args.model, options, &diags);
  if (!model) throw CommandError("cannot read the model:\n" + diags.FormatAll());
  std::vector<dynamics::BodyMassProperties> bodies;
  for (const Body& b : model->bodies()) bodies.push_back(dynamics::CalcBodyMassProperties(b));
  const dynamics::SystemMassProperties sys = dynamics::CalcSystemMassProperties(model, model->initial_state());
  const std::string name = model->name().empty() ? args.model : model->name();
  const std::string text = args.json ? FormatJson(name, bodies, sys) : FormatText(name, bodies, sys);
  if (args.out.empty()) {
    std::cout << text;
    return;
  }
  std::string error;  // temporary file + rename (core/io/atomic_file.h)
  if (!io::WriteFileAtomically(args.out, text, &error)) throw CommandError(error);
}

}  // namespace

void RegisterInspectCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<InspectArgs>();
  CLI::App* cmd = app.add_subcommand(
      "inspect", "Compiled mass properties: per body mass, mass centre, inertias, clamped modes and "
                 "effective modal masses; system mass properties (text or --json)");
  cmd->add_option("MODEL", args->model, "FlexDyn model file")->required();
  cmd->add_flag("--json", args->json, "JSON instead of text");
  cmd->add_option("--out", args->out, "output file (default: standard output)");
  cmd->add_flag("--conventional", args->conventional,
                "compile without geometric stiffening (as simulate --conventional)");
  cmd->callback([args, exit_code]() { Run("inspect", exit_code, [&]() { RunInspect(*args); }); });
}

}  // namespace flexdyn::cli
