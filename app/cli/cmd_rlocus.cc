// flexdyn-cli rlocus (docs/linear-analysis.md "Command line"): Root locus (CSV k,branch,re,im,
// optional asymptotes/breakaway JSON) or the gain at a point.
#include <CLI/CLI.hpp>

#include <fstream>
#include <sstream>

#include "app/cli/commands.h"
#include "app/cli/linear_common.h"
#include "app/linear_source/option_values.h"
#include "core/io/atomic_file.h"
#include "core/io/state_space_file.h"
#include "core/linear/root_locus.h"

namespace flexdyn::cli {

using flexdyn::io::JsonNumber;
namespace lin = flexdyn::linear;

void RegisterRlocusCommand(CLI::App& app, int* exit_code) {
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
  cmd->add_option("--kmax", *k_max, "largest |k| (default: from the zero-pole gain and relative degree)")
      ->transform(QuantityValue(io::kDimensionless, NotNegative("the default")));
  cmd->add_option("--info", *info_file, "also write asymptotes and breakaway points (JSON)");
  cmd->add_option("--point", *point, "print the gain and damping at s = RE IM (JSON) instead")->expected(2);
  cmd->callback([c, k_file, negative, k_max, info_file, point, exit_code]() {
    Run("rlocus", exit_code, [&]() {
      const lin::StateSpace loop = linear_source::LoadSiso(*c, WarnOnStderr, nullptr, nullptr);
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
        std::ostringstream f;  // written atomically below (core/io/atomic_file.h)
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
        std::string error;
        if (!io::WriteFileAtomically(*info_file, f.str(), &error)) throw CommandError(error);
      }
    });
  });
}

}  // namespace flexdyn::cli
