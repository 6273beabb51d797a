#include "widgets/analysis/freq_cursor.h"

#include <QBrush>
#include <QColor>
#include <QFont>
#include <QPen>

#include <qwt_picker_machine.h>
#include <qwt_plot.h>
#include <qwt_text.h>

#include "widgets/analysis/freq_margin_marks.h"

namespace flexdyn::widgets {

FreqCursor::FreqCursor(QWidget* canvas, TextFunction text_of)
    : QwtPlotPicker(QwtPlot::xBottom, QwtPlot::yLeft, QwtPicker::NoRubberBand,
                    QwtPicker::AlwaysOn, canvas),
      text_of_(std::move(text_of)) {
  setStateMachine(new QwtPickerTrackerMachine());
  QFont font;
  font.setPointSizeF(8.5);
  setTrackerFont(font);
  setTrackerPen(QPen(Qt::black));
}

QString FreqCursor::readoutAt(const QPointF& pos) const { return text_of_ ? text_of_(pos) : QString(); }

QwtText FreqCursor::trackerTextF(const QPointF& pos) const {
  QwtText text(readoutAt(pos));
  // A white box behind the text keeps it readable over curves and grid.
  text.setBackgroundBrush(QBrush(QColor(255, 255, 255, 230)));
  text.setBorderPen(QPen(QColor(0x80, 0x80, 0x80)));
  text.setRenderFlags(Qt::AlignLeft | Qt::AlignVCenter);
  return text;
}

QString FormatFreqSample(const QString& label, double w_rad_s, double mag_dB, double phase_deg) {
  QString text = QStringLiteral("ω = %1 rad/s   |G| = %2 dB   ∠G = %3°")
                     .arg(FormatFreqValue(w_rad_s), FormatFreqValue(mag_dB), FormatFreqValue(phase_deg));
  return label.isEmpty() ? text : label + QLatin1Char('\n') + text;
}

}  // namespace flexdyn::widgets
