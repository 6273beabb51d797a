#include "app/plot/analysis_data.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/io/modes_csv.h"
#include "core/linear/transfer_function.h"

namespace flexdyn::plot {
namespace {

namespace lin = flexdyn::linear;

std::string Num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

// The grid of flexdyn-cli freqresp: --points log-spaced from --wmin to --wmax, else adaptive.
lin::FrequencyResponse CalcResponse(const lin::StateSpace& siso, const AnalysisSettings& s) {
  if (s.num_points > 0) {
    if (!(s.w_min_rad_s > 0.0) || !(s.w_max_rad_s > s.w_min_rad_s) || s.num_points < 2) {
      throw std::invalid_argument("--points needs --wmin > 0, --wmax > --wmin and at least 2 points");
    }
    std::vector<double> w;
    for (int i = 0; i < s.num_points; ++i) {
      w.push_back(s.w_min_rad_s *
                  std::pow(s.w_max_rad_s / s.w_min_rad_s, static_cast<double>(i) / (s.num_points - 1)));
    }
    return lin::CalcFrequencyResponse(siso, w);
  }
  lin::FrequencyGridOptions grid;
  grid.w_min_rad_s = s.w_min_rad_s;
  grid.w_max_rad_s = s.w_max_rad_s;
  return lin::CalcFrequencyResponseAuto(siso, grid);
}

}  // namespace

const std::vector<std::string>& AnalysisKindNames() {
  static const std::vector<std::string> kNames = {"bode", "nichols", "nyquist", "rlocus", "eig", "step"};
  return kNames;
}

std::optional<AnalysisKind> ParseAnalysisKind(const std::string& name) {
  const std::vector<std::string>& names = AnalysisKindNames();
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<AnalysisKind>(i);
  }
  return std::nullopt;
}

AnalysisData CalcAnalysisData(AnalysisKind kind, const lin::StateSpace& sys,
                              const AnalysisSettings& settings, bool with_zeros) {
  const bool siso = sys.num_inputs() == 1 && sys.num_outputs() == 1;
  if (!siso && (kind != AnalysisKind::kEigenvalues || with_zeros)) {
    throw std::invalid_argument("the figure needs one input and one output (got " +
                                std::to_string(sys.num_inputs()) + " x " +
                                std::to_string(sys.num_outputs()) + ")");
  }
  AnalysisData data;
  data.kind = kind;
  data.input_names = sys.input_names;
  data.output_names = sys.output_names;
  data.view_rad_s = settings.view_rad_s;
  switch (kind) {
    case AnalysisKind::kBode:
    case AnalysisKind::kNichols:
    case AnalysisKind::kNyquist:
      data.response = CalcResponse(sys, settings);
      if (settings.with_margins) data.margins = lin::CalcMargins(sys);
      break;
    case AnalysisKind::kRootLocus: {
      lin::RootLocusOptions options;
      options.k_max = settings.k_max;
      options.negative_gains = settings.negative_gains;
      data.locus = lin::CalcRootLocus(sys, options);
      if (std::isfinite(settings.gain)) data.closed_loop_poles = lin::CalcClosedLoopPoles(sys, settings.gain);
      break;
    }
    case AnalysisKind::kEigenvalues:
      data.modes = lin::CalcModes(sys, /*with_vectors=*/false);
      if (with_zeros) data.zeros = lin::CalcTransferFunction(sys).zeros;
      break;
    case AnalysisKind::kStep: {
      lin::InputSignal step;  // unit step
      lin::TimeResponseOptions options;
      options.t_final_s = settings.t_final_s;
      options.dt_s = settings.dt_s;
      data.step = lin::CalcTimeResponse(sys, {0}, step, options);
      break;
    }
  }
  return data;
}

std::string FormatAnalysisCsv(const AnalysisData& data) {
  std::string text;
  switch (data.kind) {
    case AnalysisKind::kBode:
    case AnalysisKind::kNichols:
    case AnalysisKind::kNyquist: {
      const lin::FrequencyResponse& fr = data.response;
      text = "w_rad_s,re,im,mag_dB,phase_deg\n";
      for (size_t i = 0; i < fr.w_rad_s.size(); ++i) {
        text += Num(fr.w_rad_s[i]) + "," + Num(fr.response[i].real()) + "," + Num(fr.response[i].imag()) +
                "," + Num(fr.mag_dB[i]) + "," + Num(fr.phase_deg[i]) + "\n";
      }
      break;
    }
    case AnalysisKind::kRootLocus: {
      const lin::RootLocus& rl = data.locus;
      text = "k,branch,re,im\n";
      for (Eigen::Index i = 0; i < rl.roots.rows(); ++i) {
        for (Eigen::Index b = 0; b < rl.roots.cols(); ++b) {
          text += Num(rl.gains[static_cast<size_t>(i)]) + "," + std::to_string(b + 1) + "," +
                  Num(rl.roots(i, b).real()) + "," + Num(rl.roots(i, b).imag()) + "\n";
        }
      }
      break;
    }
    case AnalysisKind::kEigenvalues:
      text = io::ModesCsv(data.modes);  // = flexdyn-cli eig
      break;
    case AnalysisKind::kStep: {
      const lin::TimeResponse& r = data.step;
      text = "t_s";
      for (const std::string& n : data.input_names) text += "," + n;
      for (const std::string& n : data.output_names) text += "," + n;
      text += "\n";
      for (size_t k = 0; k < r.t_s.size(); ++k) {
        const auto row = static_cast<Eigen::Index>(k);
        text += Num(r.t_s[k]);
        for (Eigen::Index i = 0; i < r.u.cols(); ++i) text += "," + Num(r.u(row, i));
        for (Eigen::Index i = 0; i < r.y.cols(); ++i) text += "," + Num(r.y(row, i));
        text += "\n";
      }
      break;
    }
  }
  return text;
}

}  // namespace flexdyn::plot
