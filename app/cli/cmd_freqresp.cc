// flexdyn-cli freqresp (docs/linear-analysis.md "Command line"): Frequency response of a channel or
// report type, CSV w_rad_s,re,im,mag_dB,phase_deg.
#include <CLI/CLI.hpp>

#include <cmath>

#include "app/cli/commands.h"
#include "app/cli/linear_common.h"
#include "app/linear_source/option_values.h"
#include "core/linear/frequency_response.h"

namespace flexdyn::cli {

namespace lin = flexdyn::linear;

void RegisterFreqrespCommand(CLI::App& app, int* exit_code) {
  auto c = std::make_shared<Common>();
  auto w_file = std::make_shared<std::string>();
  auto wmin = std::make_shared<double>(0.0);
  auto wmax = std::make_shared<double>(0.0);
  auto points = std::make_shared<int>(0);
  CLI::App* cmd = app.add_subcommand("freqresp", "Frequency response: CSV w_rad_s,re,im,mag_dB,phase_deg");
  AddSourceOptions(cmd, c.get());
  AddChannelOptions(cmd, c.get());
  cmd->add_option("--w", *w_file, "frequencies (rad/s), one per line");
  cmd->add_option("--wmin", *wmin, "lowest frequency, rad/s (default: automatic)")
      ->transform(QuantityValue(io::kAngularRate, NotNegative("automatic")));
  cmd->add_option("--wmax", *wmax, "highest frequency, rad/s (default: automatic)")
      ->transform(QuantityValue(io::kAngularRate, NotNegative("automatic")));
  cmd->add_option("--points", *points, "exactly this many log-spaced points from --wmin to --wmax");
  cmd->callback([c, w_file, wmin, wmax, points, exit_code]() {
    Run("freqresp", exit_code, [&]() {
      const lin::StateSpace siso = linear_source::LoadSiso(*c, WarnOnStderr, nullptr, nullptr);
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

}  // namespace flexdyn::cli
