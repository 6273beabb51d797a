// flexdyn-cli linearize (docs/linear-analysis.md "Command line"): Linearize a model (or convert a
// state space): A, B, C, D with names as .mat or JSON.
#include <CLI/CLI.hpp>

#include <map>
#include <sstream>

#include "app/cli/commands.h"
#include "app/cli/linear_common.h"
#include "core/io/atomic_file.h"
#include "core/io/state_space_file.h"

namespace flexdyn::cli {

namespace lin = flexdyn::linear;

void RegisterLinearizeCommand(CLI::App& app, int* exit_code) {
  auto c = std::make_shared<Common>();
  CLI::App* cmd = app.add_subcommand("linearize", "Linearize a model (or convert a state-space model): "
                                                  "writes A, B, C, D with names to .mat or JSON");
  AddSourceOptions(cmd, c.get());
  auto mat_version = std::make_shared<std::string>("5");
  cmd->add_option("--mat-version", *mat_version,
                  "--out FILE.mat: 5 (Level 5, compressed; default) or 7.3 (HDF5)")
      ->check(CLI::IsMember({"5", "7", "7.3"}));
  cmd->callback([c, exit_code, mat_version]() {
    Run("linearize", exit_code, [&]() {
      std::string note;
      const lin::StateSpace sys = linear_source::LoadSystem(*c, WarnOnStderr, &note);
      const std::string ext = c->out_file.size() >= 4 ? c->out_file.substr(c->out_file.size() - 4) : "";
      if (ext == ".mat") {
        // Atomic (core/io/atomic_file.h): the writer fills a temporary file, renamed when done.
        std::string error;
        const bool written = io::WriteFileAtomicallyWith(
            c->out_file,
            [&](const std::string& temp_path, std::string*) {
              io::MatVersion version = io::MatVersion::kV5;
              io::ParseMatVersion(*mat_version, &version);
              io::WriteStateSpaceMat(temp_path, sys, {}, version);
              return true;
            },
            &error);
        if (!written) throw CommandError(error);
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

}  // namespace flexdyn::cli
