#pragma once
// Cursor readout for the frequency-response plots: a QwtPlotPicker that follows the mouse and
// shows the data sample nearest to it as "ω = … rad/s  |G| = … dB  ∠G = … °". It reads samples;
// the plot supplies them through a function (nearest sample of the cursor position).

#include <functional>
#include <qwt_plot_picker.h>

namespace flexdyn::widgets {

class FreqCursor : public QwtPlotPicker {
  Q_OBJECT

 public:
  /// Text for a cursor at plot coordinates `pos` (axis units); empty for no readout.
  using TextFunction = std::function<QString(const QPointF& pos)>;

  /// A tracker on `canvas` (xBottom/yLeft), always on, no selection, no rubber band.
  FreqCursor(QWidget* canvas, TextFunction text_of);

  /// The readout text at `pos` (what the tracker shows), for tests and status bars.
  QString readoutAt(const QPointF& pos) const;

 protected:
  QwtText trackerTextF(const QPointF& pos) const override;

 private:
  TextFunction text_of_;
};

/// "ω = 3.83 rad/s   |G| = −8.86 dB   ∠G = −180°" for one sample, with an optional prefix
/// line (the response's label).
QString FormatFreqSample(const QString& label, double w_rad_s, double mag_dB, double phase_deg);

}  // namespace flexdyn::widgets
