#pragma once
// Geometry of the Nichols chart grid: loci of constant closed-loop magnitude (M-circles) and
// constant closed-loop phase (N-circles) of T = L / (1 + L), in open-loop (phase deg, gain dB)
// coordinates. This is chart paper, like a log grid: it depends on no system.

#include <QPointF>
#include <QVector>

namespace flexdyn::widgets {

/// One grid locus in the phase window (-360, 0] deg, split where it wraps or goes off to
/// infinite gain; points are (phase_deg, gain_dB) of L.
struct NicholsGridLocus {
  double value = 0.0;                     ///< M in dB, or N (closed-loop phase) in deg
  QVector<QVector<QPointF>> segments;
  QPointF label_point;                    ///< where the chart writes `value`
};

/// |L / (1 + L)| = 10^(M_dB / 20) for T = M e^(j theta), theta sampled every 0.5 deg.
NicholsGridLocus CalcNicholsMLocus(double M_dB);

/// arg(L / (1 + L)) = N_deg (in (-180, 180), not 0) for T = r e^(j N), r = 1e-3 .. 1e3.
NicholsGridLocus CalcNicholsNLocus(double N_deg);

/// The chart's default levels: M = -12, -6, -3, -1, 0, 1, 3, 6, 12 dB and
/// N = -150, -120, -90, -60, -30, -10, -5, -1 deg with their mirror images +1 .. +150 deg.
QVector<double> DefaultNicholsMLevels_dB();
QVector<double> DefaultNicholsNLevels_deg();

}  // namespace flexdyn::widgets
