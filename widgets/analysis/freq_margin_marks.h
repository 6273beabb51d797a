#pragma once
// Where the stability margins of core/linear/margins.h go on a frequency-response plot, and
// their label texts. The margins are the core's; the only thing added here is the 360 deg branch
// shift that puts the core's factor-branch crossover phase onto the branch of the plotted (Bode)
// phase, read from the plotted sample nearest to the crossover.

#include <QString>
#include <QVector>

#include "core/linear/frequency_response.h"
#include "core/linear/margins.h"

namespace flexdyn::widgets {

/// One crossover to mark on a plot.
struct FreqMarginMark {
  enum class Kind { kGainCrossover, kPhaseCrossover };
  Kind kind = Kind::kGainCrossover;
  double w_rad_s = 0.0;           ///< crossover frequency, rad/s (finite, > 0)
  double mag_dB = 0.0;            ///< |L| there: 0 dB at a gain crossover, -GM dB at a phase crossover
  double phase_deg = 0.0;         ///< phase of L there, on the plotted response's branch
  double critical_phase_deg = 0.0;///< the -180 + k 360 deg level of this crossover, same branch
  double margin = 0.0;            ///< PM deg (gain crossover) or GM dB (phase crossover)
  double delay_margin_s = 0.0;    ///< gain crossovers only
  bool headline = false;          ///< the Margins' headline GM or PM
  QString label;                  ///< e.g. "PM 35.6° at 0.0528 rad/s" or "GM 8.86 dB at 3.83 rad/s"
};

/// Marks of all non-asymptotic crossovers of `margins`, increasing w within each kind (gain
/// crossovers first). `response` (may be empty: then no branch shift) is the plotted loop.
QVector<FreqMarginMark> MakeFreqMarginMarks(const linear::Margins& margins,
                                            const linear::FrequencyResponse& response);

/// Three significant digits, "∞"/"−∞" for infinities, e.g. 8.86, 0.0528, 35.6.
QString FormatFreqValue(double value);

/// One-line summary: "GM 8.86 dB at 3.83 rad/s · PM 35.6° at 0.0528 rad/s · DM 11.8 s · closed
/// loop stable" (missing margins as "GM ∞").
QString FormatMarginSummary(const linear::Margins& margins);

}  // namespace flexdyn::widgets
