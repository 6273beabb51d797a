#include "widgets/analysis/freq_plot_style.h"

#include "core/linear/frequency_response.h"

#include <QFont>
#include <QPalette>
#include <algorithm>
#include <cmath>

#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_scale_div.h>
#include <qwt_scale_widget.h>

namespace flexdyn::widgets {

void ApplyFreqReportStyle(QwtPlot* plot) {
  plot->setAutoReplot(false);
  plot->setCanvasBackground(Qt::white);
  QPalette pal = plot->palette();
  pal.setColor(QPalette::Window, Qt::white);
  plot->setPalette(pal);
  plot->setAutoFillBackground(true);
  // White space around the panel, also in exports (they honour the contents margins).
  plot->setContentsMargins(6, 8, 14, 8);

  auto* canvas = new QwtPlotCanvas();
  canvas->setFrameStyle(QFrame::Box | QFrame::Plain);
  canvas->setLineWidth(1);
  canvas->setBorderRadius(0);
  plot->setCanvas(canvas);

  QFont tick_font;
  tick_font.setPointSizeF(8.5);
  for (const int axis : {QwtPlot::xBottom, QwtPlot::yLeft}) {
    plot->setAxisFont(axis, tick_font);
    plot->axisWidget(axis)->setMargin(2);
  }
  QwtText title_text;
  QFont title_font;
  title_font.setPointSizeF(10.5);
  title_font.setBold(true);
  title_text.setFont(title_font);
  plot->setTitle(title_text);
}

QwtText FreqAxisTitle(const QString& text) {
  QwtText title(text);
  QFont font;
  font.setPointSizeF(9.5);
  title.setFont(font);
  return title;
}

QColor FreqSeriesColor(int index) {
  static const QColor kColors[] = {QColor(0x1f, 0x77, 0xb4), QColor(0xd6, 0x27, 0x28),
                                   QColor(0x2c, 0xa0, 0x2c), QColor(0xff, 0x7f, 0x0e),
                                   QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b),
                                   QColor(0xe3, 0x77, 0xc2), QColor(0x7f, 0x7f, 0x7f),
                                   QColor(0xbc, 0xbd, 0x22), QColor(0x17, 0xbe, 0xcf)};
  constexpr int kCount = sizeof(kColors) / sizeof(kColors[0]);
  return kColors[((index % kCount) + kCount) % kCount];
}

double PhaseScaleEngine::PhaseStep_deg(double x1, double x2, int maxNumSteps) {
  const double span = std::abs(x2 - x1);
  const int steps = std::max(1, maxNumSteps);
  if (!(span >= 90.0) || !std::isfinite(span)) return 0.0;
  double step = 45.0;
  while (span / step > steps) step *= 2.0;
  return step;
}

void PhaseScaleEngine::autoScale(int maxNumSteps, double& x1, double& x2, double& stepSize) const {
  const double step = PhaseStep_deg(x1, x2, maxNumSteps);
  if (step == 0.0) {
    QwtLinearScaleEngine::autoScale(maxNumSteps, x1, x2, stepSize);
    return;
  }
  const double lo = std::min(x1, x2), hi = std::max(x1, x2);
  x1 = std::floor(lo / step + 1e-9) * step;
  x2 = std::ceil(hi / step - 1e-9) * step;
  stepSize = step;
}

QwtScaleDiv PhaseScaleEngine::divideScale(double x1, double x2, int maxMajorSteps,
                                          int maxMinorSteps, double stepSize) const {
  const double lo = std::min(x1, x2), hi = std::max(x1, x2);
  double step = PhaseStep_deg(lo, hi, maxMajorSteps);
  if (step == 0.0) return QwtLinearScaleEngine::divideScale(x1, x2, maxMajorSteps, maxMinorSteps, stepSize);
  if (stepSize > step && std::fmod(stepSize, 45.0) == 0.0) step = stepSize;
  // Minor ticks at 15 deg for a 45 deg step, else at a half step.
  const double minor = step == 45.0 ? 15.0 : step / 2.0;
  QList<double> major_ticks, minor_ticks;
  for (double v = std::ceil(lo / minor - 1e-9) * minor; v <= hi + 1e-9 * step; v += minor) {
    const double r = v / step;
    if (std::abs(r - std::round(r)) < 1e-9) {
      major_ticks.append(v);
    } else if (maxMinorSteps > 0) {
      minor_ticks.append(v);
    }
  }
  QwtScaleDiv div(lo, hi);
  div.setTicks(QwtScaleDiv::MajorTick, major_ticks);
  div.setTicks(QwtScaleDiv::MinorTick, minor_ticks);
  if (x1 > x2) div.invert();
  return div;
}

double FrequencyAxisValue(double w_rad_s, FrequencyUnit unit) {
  return unit == FrequencyUnit::kHertz ? w_rad_s / (2.0 * M_PI) : w_rad_s;
}

QString FrequencyAxisTitle(FrequencyUnit unit) {
  return unit == FrequencyUnit::kHertz ? QStringLiteral("Frequency f [Hz]")
                                       : QStringLiteral("Frequency ω [rad/s]");
}

QString DefaultResponseLabel(const linear::FrequencyResponse& response) {
  return QString::fromStdString(response.input_name) + QStringLiteral(" → ") +
         QString::fromStdString(response.output_name);
}

}  // namespace flexdyn::widgets
