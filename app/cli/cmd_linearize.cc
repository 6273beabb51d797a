// flexdyn-cli linearize (docs/linear-analysis.md "Command line"): Linearize a model (or convert a
// state space): A, B, C, D with names as .mat or JSON.
#include <CLI/CLI.hpp>

#include <map>
#include <sstream>

#include "app/cli/commands.h"
#include "app/cli/linear_common.h"
#include "core/io/state_space_file.h"

namespace flexdyn::cli {

namespace lin = flexdyn::linear;

void RegisterLinearizeCommand(CLI::App& app, int* exit_code) {
  auto c = std::make_shared<Common>();
  CLI::App* cmd = app.add_subcommand("linearize", "Linearize a model (or convert a state-space model): "
                                                  "writes A, B, C, D with names to .mat or JSON");
  AddSourceOptions(cmd, c.get());
  cmd->callback([c, exit_code]() {
    Run("linearize", exit_code, [&]() {
      std::string note;
      const lin::StateSpace sys = linear_source::LoadSystem(*c, WarnOnStderr, &note);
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

}  // namespace flexdyn::cli
