#pragma once
// Shared look of the frequency-response plots (Bode, Nichols, Nyquist): report-figure styling,
// series colours, axis titles, and a phase scale engine whose ticks fall on multiples of 45 deg.

#include <QColor>
#include <QString>
#include <qwt_scale_engine.h>
#include <qwt_text.h>

class QwtPlot;

namespace flexdyn::linear {
struct FrequencyResponse;
}

namespace flexdyn::widgets {

/// White background, boxed canvas without grey fill, readable fonts and a bold title. Grid and
/// legend are added by the caller (they depend on the plot).
void ApplyFreqReportStyle(QwtPlot* plot);

/// Axis title text with the report font, e.g. "Magnitude |G| [dB]".
QwtText FreqAxisTitle(const QString& text);

/// Colour of response `index` (0-based): Tableau-10, distinguishable in print and for most
/// colour-blind readers.
QColor FreqSeriesColor(int index);

/// Linear scale engine for phase axes in degrees: the major step is 45, 90, 180, 360, ... deg
/// (the smallest giving at most `maxNumSteps` steps), so ticks sit on multiples of 45/90 deg.
/// Ranges narrower than 2 x 45 deg fall back to the ordinary 1-2-5 steps.
class PhaseScaleEngine : public QwtLinearScaleEngine {
 public:
  void autoScale(int maxNumSteps, double& x1, double& x2, double& stepSize) const override;
  QwtScaleDiv divideScale(double x1, double x2, int maxMajorSteps, int maxMinorSteps,
                          double stepSize = 0.0) const override;
  /// The major step for the range [x1, x2] deg (0 when the fallback applies).
  static double PhaseStep_deg(double x1, double x2, int maxNumSteps);
};

/// Frequency axis unit of the Bode plot; data stay in rad/s, only the axis changes.
enum class FrequencyUnit { kRadPerSecond, kHertz };

/// Axis value of w_rad_s in `unit` (w / 2 pi for Hz).
double FrequencyAxisValue(double w_rad_s, FrequencyUnit unit);

/// "Frequency ω [rad/s]" or "Frequency f [Hz]".
QString FrequencyAxisTitle(FrequencyUnit unit);

/// Legend label of a response without one given: "input → output".
QString DefaultResponseLabel(const linear::FrequencyResponse& response);

}  // namespace flexdyn::widgets
