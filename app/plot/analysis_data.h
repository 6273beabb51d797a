#pragma once
// The data of flexdyn-plot's linear-analysis figures (bode, nichols, nyquist, rlocus, eig, step),
// computed by core/linear from the system the shared source options loaded
// (app/linear_source), and written back as the CSV the matching flexdyn-cli command writes.

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/linear/eigen_analysis.h"
#include "core/linear/frequency_response.h"
#include "core/linear/margins.h"
#include "core/linear/root_locus.h"
#include "core/linear/state_space.h"
#include "core/linear/time_response.h"

namespace flexdyn::plot {

enum class AnalysisKind { kBode, kNichols, kNyquist, kRootLocus, kEigenvalues, kStep };

/// Command names "bode", "nichols", "nyquist", "rlocus", "eig", "step", in AnalysisKind order.
const std::vector<std::string>& AnalysisKindNames();
/// The kind of a command name; nullopt for any other word.
std::optional<AnalysisKind> ParseAnalysisKind(const std::string& name);

/// Figure options beyond the system (defaults as flexdyn-cli's freqresp, rlocus, lsim).
struct AnalysisSettings {
  // bode, nichols, nyquist: --wmin/--wmax (0 = automatic), --points (0 = adaptive grid)
  double w_min_rad_s = 0.0;
  double w_max_rad_s = 0.0;
  int num_points = 0;
  bool with_margins = true;  ///< mark core/linear/margins.h's crossovers
  // rlocus
  double k_max = 0.0;  ///< 0 = automatic
  bool negative_gains = false;
  double gain = std::numeric_limits<double>::quiet_NaN();  ///< mark closed-loop poles at k (NaN: none)
  // rlocus, eig: the s-plane view {re_min, re_max, im_min, im_max} in rad/s (empty: fitted)
  std::vector<double> view_rad_s;
  // step: unit step of the SISO channel
  double t_final_s = 10.0;
  double dt_s = 0.01;
};

/// What a figure shows; only the members of its kind are filled.
struct AnalysisData {
  AnalysisKind kind = AnalysisKind::kBode;
  std::vector<std::string> input_names;   ///< the system's (one for SISO kinds)
  std::vector<std::string> output_names;
  linear::FrequencyResponse response;     ///< bode, nichols, nyquist
  std::optional<linear::Margins> margins;
  linear::RootLocus locus;                ///< rlocus
  Eigen::VectorXcd closed_loop_poles;     ///< rlocus at settings.gain (empty: none), rad/s
  std::vector<linear::Mode> modes;        ///< eig: eigenvalues of A
  Eigen::VectorXcd zeros;                 ///< eig of a SISO channel: its zeros, rad/s
  linear::TimeResponse step;              ///< step: u and y of the unit step
  std::vector<double> view_rad_s;         ///< rlocus, eig: settings.view_rad_s
};

/// Computes the data of `kind` for `sys` (1 input and 1 output for every kind but kEigenvalues;
/// for kEigenvalues `with_zeros` adds the zeros of that SISO `sys`). Throws std::invalid_argument
/// for a non-SISO system or bad settings.
AnalysisData CalcAnalysisData(AnalysisKind kind, const linear::StateSpace& sys,
                              const AnalysisSettings& settings, bool with_zeros = false);

/// The data as flexdyn-cli writes it, numbers %.17g: freqresp's w_rad_s,re,im,mag_dB,phase_deg;
/// rlocus's k,branch,re,im; eig's re,im,wn_rad_s,freq_Hz,zeta (the poles); lsim's
/// t_s,<inputs>,<outputs>.
std::string FormatAnalysisCsv(const AnalysisData& data);

}  // namespace flexdyn::plot
