// flexdyn-cli eig (docs/linear-analysis.md "Command line"): Eigenvalues, and optionally mode shapes
// (states, or the flexible bodies' FE nodes), as CSV.
#include <CLI/CLI.hpp>

#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>

#include "app/cli/commands.h"
#include "app/cli/linear_common.h"
#include "core/io/atomic_file.h"
#include "core/io/modes_csv.h"
#include "core/linear/eigen_analysis.h"
#include "core/linear/mode_deformation.h"

namespace flexdyn::cli {

namespace lin = flexdyn::linear;

namespace {

// Mode shapes of a MODEL's flexible bodies (core/linear/mode_deformation.h), long CSV:
// mode,body,node,x_m,y_m,z_m,component,re,im with component x, y, z (m), rx, ry, rz (rad) at each
// FE node, and xi1.. (node and position empty) for the modal amplitudes of every flexible body.
// `model` is the compiled MODEL that `sys` linearizes (null for the other sources).
void WriteModeDeformations(const Common& c, const std::shared_ptr<const Model>& model,
                           const lin::StateSpace& sys, const std::vector<lin::Mode>& modes,
                           const std::string& path) {
  if (c.model.empty() || !model) throw CommandError("--deformations needs a MODEL (it maps xi onto bodies)");
  std::ostringstream f;  // written atomically below (core/io/atomic_file.h)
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
  std::string error;
  if (!io::WriteFileAtomically(path, f.str(), &error)) throw CommandError(error);
}

}  // namespace

void RegisterEigCommand(CLI::App& app, int* exit_code) {
  auto c = std::make_shared<Common>();
  auto vectors_file = std::make_shared<std::string>();
  auto deformations_file = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("eig", "Eigenvalues: CSV re,im,wn_rad_s,freq_Hz,zeta,tau_s");
  AddSourceOptions(cmd, c.get());
  cmd->add_option("--vectors", *vectors_file,
                  "also write mode shapes (CSV mode,state,re,im,magnitude,phase_deg)");
  cmd->add_option("--deformations", *deformations_file,
                  "MODEL: also write the flexible bodies' mode shapes (CSV mode,body,node,x_m,y_m,"
                  "z_m,component,re,im; FE nodes and modal amplitudes)");
  cmd->callback([c, vectors_file, deformations_file, exit_code]() {
    Run("eig", exit_code, [&]() {
      std::shared_ptr<const Model> model;
      const lin::StateSpace sys = linear_source::LoadSystem(*c, WarnOnStderr, nullptr, &model);
      const bool with_vectors = !vectors_file->empty() || !deformations_file->empty();
      const std::vector<lin::Mode> modes = lin::CalcModes(sys, with_vectors);
      if (!deformations_file->empty()) WriteModeDeformations(*c, model, sys, modes, *deformations_file);
      Emit(*c, io::ModesCsv(modes));
      if (!vectors_file->empty()) {
        std::ostringstream f;  // written atomically below (core/io/atomic_file.h)
        f << "mode,state,re,im,magnitude,phase_deg\n";
        for (size_t k = 0; k < modes.size(); ++k) {
          for (const lin::ModeComponent& mc : lin::CalcModeShape(modes[k], sys.state_names)) {
            f << (k + 1) << "," << mc.state_name << "," << Num(mc.value.real()) << "," << Num(mc.value.imag())
              << "," << Num(mc.magnitude) << "," << Num(mc.phase_deg) << "\n";
          }
        }
        std::string error;
        if (!io::WriteFileAtomically(*vectors_file, f.str(), &error)) throw CommandError(error);
      }
    });
  });
}

}  // namespace flexdyn::cli
