#pragma once
// Readouts of a plotted frequency response, taken from its data points only (no model, no
// refinement): the low-frequency gain, the -3 dB bandwidth and the resonance peak. They describe
// the curve as drawn, so they are as accurate as the grid the core chose (CalcFrequencyResponseAuto
// locates every peak to 0.1 dB).

#include <limits>

#include "core/linear/frequency_response.h"

namespace flexdyn::widgets {

struct FreqReadouts {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double low_frequency_gain_dB = kNaN;  ///< mag_dB at the lowest frequency of the data
  /// True when the magnitude is flat at the low end (|slope| < 1 dB/decade over the first samples),
  /// i.e. no net integrator or differentiator: only then is a -3 dB bandwidth defined.
  bool low_frequency_flat = false;
  /// First frequency where |G| falls to 1/sqrt 2 of the low-frequency gain (-3.01 dB), rad/s, by linear
  /// interpolation in (log10 w, dB) between the two samples around it; NaN if not flat or never.
  double bandwidth_rad_s = kNaN;
  double peak_dB = kNaN;         ///< largest mag_dB sample
  double peak_w_rad_s = kNaN;    ///< its frequency, rad/s
  /// peak_dB - low_frequency_gain_dB: the resonance peak M_r in dB (NaN if not flat).
  double resonance_peak_dB = kNaN;
};

/// Readouts of `response` (w_rad_s increasing; samples at w <= 0 or with non-finite magnitude
/// are skipped). All fields NaN for an empty response.
FreqReadouts CalcFreqReadouts(const linear::FrequencyResponse& response);

}  // namespace flexdyn::widgets
