// flexdyn-cli margins (docs/linear-analysis.md "Command line"): Gain, phase and delay margins of a
// loop L (1 + L = 0), with all crossovers, JSON.
#include <CLI/CLI.hpp>

#include <sstream>

#include "app/cli/commands.h"
#include "app/cli/linear_common.h"
#include "core/io/state_space_file.h"
#include "core/linear/margins.h"

namespace flexdyn::cli {

using flexdyn::io::JsonNumber;
using flexdyn::io::JsonString;
namespace lin = flexdyn::linear;

void RegisterMarginsCommand(CLI::App& app, int* exit_code) {
  auto c = std::make_shared<Common>();
  CLI::App* cmd = app.add_subcommand("margins", "Gain, phase and delay margins of a loop L (1 + L = 0), JSON");
  AddSourceOptions(cmd, c.get());
  AddChannelOptions(cmd, c.get());
  cmd->callback([c, exit_code]() {
    Run("margins", exit_code, [&]() {
      std::vector<std::string> warnings;
      std::string type_name;
      const lin::StateSpace loop = linear_source::LoadSiso(*c, WarnOnStderr, &warnings, &type_name);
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

}  // namespace flexdyn::cli
