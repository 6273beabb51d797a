#include "widgets/analysis/freq_readouts.h"

#include <cmath>
#include <vector>

namespace flexdyn::widgets {

FreqReadouts CalcFreqReadouts(const linear::FrequencyResponse& response) {
  FreqReadouts r;
  // The usable samples: positive frequency (log axis) and a finite magnitude.
  std::vector<double> log_w, mag_dB;
  const size_t n = std::min(response.w_rad_s.size(), response.mag_dB.size());
  for (size_t i = 0; i < n; ++i) {
    if (response.w_rad_s[i] > 0.0 && std::isfinite(response.mag_dB[i])) {
      log_w.push_back(std::log10(response.w_rad_s[i]));
      mag_dB.push_back(response.mag_dB[i]);
    }
  }
  if (mag_dB.empty()) return r;

  size_t peak = 0;
  for (size_t i = 1; i < mag_dB.size(); ++i) {
    if (mag_dB[i] > mag_dB[peak]) peak = i;
  }
  r.peak_dB = mag_dB[peak];
  r.peak_w_rad_s = std::pow(10.0, log_w[peak]);
  r.low_frequency_gain_dB = mag_dB.front();

  // Flat low end: the slope over the first tenth of a decade (or the first two samples).
  size_t k = 1;
  while (k + 1 < log_w.size() && log_w[k] - log_w.front() < 0.1) ++k;
  if (k < log_w.size() && log_w[k] > log_w.front()) {
    const double slope_dB_per_decade = (mag_dB[k] - mag_dB.front()) / (log_w[k] - log_w.front());
    r.low_frequency_flat = std::abs(slope_dB_per_decade) < 1.0;
  }
  if (!r.low_frequency_flat) return r;

  r.resonance_peak_dB = r.peak_dB - r.low_frequency_gain_dB;
  // The half-power level |G| = |G_0| / sqrt 2 (-3.01 dB), the usual meaning of "-3 dB".
  const double level_dB = r.low_frequency_gain_dB - 10.0 * std::log10(2.0);
  for (size_t i = 1; i < mag_dB.size(); ++i) {
    if (mag_dB[i] < level_dB) {
      const double t = (mag_dB[i - 1] - level_dB) / (mag_dB[i - 1] - mag_dB[i]);
      r.bandwidth_rad_s = std::pow(10.0, log_w[i - 1] + t * (log_w[i] - log_w[i - 1]));
      break;
    }
  }
  return r;
}

}  // namespace flexdyn::widgets
