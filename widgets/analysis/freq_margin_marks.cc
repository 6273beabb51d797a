#include "widgets/analysis/freq_margin_marks.h"

#include <QStringList>
#include <algorithm>
#include <cmath>

namespace flexdyn::widgets {
namespace {

// Phase of the plotted sample nearest in log w to w_rad_s; NaN if the response has none.
double NearestPlottedPhase_deg(const linear::FrequencyResponse& response, double w_rad_s) {
  double best_phase = std::nan(""), best_distance = HUGE_VAL;
  const size_t n = std::min(response.w_rad_s.size(), response.phase_deg.size());
  for (size_t i = 0; i < n; ++i) {
    if (!(response.w_rad_s[i] > 0.0) || !std::isfinite(response.phase_deg[i])) continue;
    const double d = std::abs(std::log(response.w_rad_s[i] / w_rad_s));
    if (d < best_distance) {
      best_distance = d;
      best_phase = response.phase_deg[i];
    }
  }
  return best_phase;
}

// The multiple of 360 deg that takes the core's crossover phase onto the plotted branch.
double BranchShift_deg(const linear::FrequencyResponse& response, double w_rad_s,
                       double core_phase_deg) {
  const double plotted = NearestPlottedPhase_deg(response, w_rad_s);
  if (!std::isfinite(plotted)) return 0.0;
  return 360.0 * std::round((plotted - core_phase_deg) / 360.0);
}

bool SameFrequency(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b)); }

}  // namespace

QString FormatFreqValue(double value) {
  if (std::isinf(value)) return value > 0 ? QStringLiteral("∞") : QStringLiteral("−∞");
  if (std::isnan(value)) return QStringLiteral("n/a");
  QString text = QString::number(value, 'g', 3);
  text.replace(QStringLiteral("e+0"), QStringLiteral("e")).replace(QStringLiteral("e-0"), QStringLiteral("e-"));
  return text;
}

QVector<FreqMarginMark> MakeFreqMarginMarks(const linear::Margins& margins,
                                            const linear::FrequencyResponse& response) {
  QVector<FreqMarginMark> marks;
  for (const linear::GainCrossover& g : margins.gain_crossovers) {
    if (!(g.w_rad_s > 0.0) || !std::isfinite(g.w_rad_s)) continue;
    FreqMarginMark m;
    m.kind = FreqMarginMark::Kind::kGainCrossover;
    m.w_rad_s = g.w_rad_s;
    m.mag_dB = 0.0;
    m.phase_deg = g.phase_deg + BranchShift_deg(response, g.w_rad_s, g.phase_deg);
    m.critical_phase_deg = m.phase_deg - g.phase_margin_deg;
    m.margin = g.phase_margin_deg;
    m.delay_margin_s = g.delay_margin_s;
    m.headline = SameFrequency(g.w_rad_s, margins.w_phase_margin_rad_s);
    m.label = QStringLiteral("PM %1° at %2 rad/s").arg(FormatFreqValue(g.phase_margin_deg),
                                                        FormatFreqValue(g.w_rad_s));
    marks.append(m);
  }
  for (const linear::PhaseCrossover& p : margins.phase_crossovers) {
    if (p.asymptotic || !(p.w_rad_s > 0.0) || !std::isfinite(p.w_rad_s)) continue;
    FreqMarginMark m;
    m.kind = FreqMarginMark::Kind::kPhaseCrossover;
    m.w_rad_s = p.w_rad_s;
    m.mag_dB = -p.gain_margin_dB;
    m.phase_deg = p.phase_deg + BranchShift_deg(response, p.w_rad_s, p.phase_deg);
    m.critical_phase_deg = m.phase_deg;
    m.margin = p.gain_margin_dB;
    m.headline = SameFrequency(p.w_rad_s, margins.w_gain_margin_rad_s);
    m.label = QStringLiteral("GM %1 dB at %2 rad/s").arg(FormatFreqValue(p.gain_margin_dB),
                                                          FormatFreqValue(p.w_rad_s));
    marks.append(m);
  }
  return marks;
}

QString FormatMarginSummary(const linear::Margins& margins) {
  QStringList parts;
  QString gm = QStringLiteral("GM %1 dB").arg(FormatFreqValue(margins.gain_margin_dB));
  if (std::isfinite(margins.w_gain_margin_rad_s)) {
    gm += QStringLiteral(" at %1 rad/s").arg(FormatFreqValue(margins.w_gain_margin_rad_s));
  }
  QString pm = QStringLiteral("PM %1°").arg(FormatFreqValue(margins.phase_margin_deg));
  if (std::isfinite(margins.w_phase_margin_rad_s)) {
    pm += QStringLiteral(" at %1 rad/s").arg(FormatFreqValue(margins.w_phase_margin_rad_s));
  }
  parts << gm << pm << QStringLiteral("DM %1 s").arg(FormatFreqValue(margins.delay_margin_s))
        << (margins.closed_loop_stable ? QStringLiteral("closed loop stable")
                                       : QStringLiteral("closed loop UNSTABLE"));
  return parts.join(QStringLiteral(" · "));
}

}  // namespace flexdyn::widgets
