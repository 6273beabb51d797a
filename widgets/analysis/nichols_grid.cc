#include "widgets/analysis/nichols_grid.h"

#include <cmath>
#include <complex>

namespace flexdyn::widgets {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

// Open-loop L of closed-loop T, as (phase in (-360, 0] deg, gain dB); false at L = inf or 0.
bool OpenLoopPoint(const std::complex<double>& T, QPointF* point) {
  const std::complex<double> L = T / (1.0 - T);
  const double mag = std::abs(L);
  if (!(mag > 0.0) || !std::isfinite(mag)) return false;
  double phase_deg = std::arg(L) * kDegPerRad;
  if (phase_deg > 0.0) phase_deg -= 360.0;
  *point = QPointF(phase_deg, 20.0 * std::log10(mag));
  return true;
}

// Appends `point` to the last segment, or starts a new one after a wrap of the phase window.
void Append(NicholsGridLocus* locus, const QPointF& point, bool* new_segment) {
  if (!*new_segment && !locus->segments.isEmpty() && !locus->segments.back().isEmpty() &&
      std::abs(locus->segments.back().back().x() - point.x()) < 180.0) {
    locus->segments.back().append(point);
  } else {
    locus->segments.append({point});
  }
  *new_segment = false;
}

}  // namespace

NicholsGridLocus CalcNicholsMLocus(double M_dB) {
  NicholsGridLocus locus;
  locus.value = M_dB;
  const double M = std::pow(10.0, M_dB / 20.0);
  bool new_segment = true;
  bool have_label = false;
  for (int i = -359; i <= 360; ++i) {
    const double theta = 0.5 * i / kDegPerRad;
    QPointF p;
    if (!OpenLoopPoint(std::polar(M, theta), &p) || std::abs(p.y()) > 200.0) {
      new_segment = true;
      continue;
    }
    Append(&locus, p, &new_segment);
  }
  // Label: the top of a closed locus (M > 1, at -180 deg), otherwise where it passes -105 deg
  // (there the open loci are far enough apart for their labels not to overlap).
  const double label_phase = M_dB > 0.0 ? -180.0 : -105.0;
  double best = HUGE_VAL;
  for (const auto& segment : locus.segments) {
    for (const QPointF& p : segment) {
      const double d = std::abs(p.x() - label_phase) - (M_dB > 0.0 ? 1e-3 * p.y() : 0.0);
      if (d < best) {
        best = d;
        locus.label_point = p;
        have_label = true;
      }
    }
  }
  if (!have_label) locus.label_point = QPointF(label_phase, M_dB);
  return locus;
}

NicholsGridLocus CalcNicholsNLocus(double N_deg) {
  NicholsGridLocus locus;
  locus.value = N_deg;
  bool new_segment = true;
  for (int i = 0; i <= 600; ++i) {
    const double r = std::pow(10.0, -3.0 + 6.0 * i / 600.0);
    QPointF p;
    if (!OpenLoopPoint(std::polar(r, N_deg / kDegPerRad), &p) || std::abs(p.y()) > 200.0) {
      new_segment = true;
      continue;
    }
    Append(&locus, p, &new_segment);
  }
  // Label at the locus' point nearest to -20 dB (low on the chart, out of the M labels' way).
  double best = HUGE_VAL;
  for (const auto& segment : locus.segments) {
    for (const QPointF& p : segment) {
      if (std::abs(p.y() + 20.0) < best) {
        best = std::abs(p.y() + 20.0);
        locus.label_point = p;
      }
    }
  }
  return locus;
}

QVector<double> DefaultNicholsMLevels_dB() { return {-12.0, -6.0, -3.0, -1.0, 0.0, 1.0, 3.0, 6.0, 12.0}; }

QVector<double> DefaultNicholsNLevels_deg() {
  QVector<double> levels;
  for (const double n : {-150.0, -120.0, -90.0, -60.0, -30.0, -10.0, -5.0, -1.0}) levels << n << -n;
  return levels;
}

}  // namespace flexdyn::widgets
