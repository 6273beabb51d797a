#pragma once
// BodePlot: magnitude [dB] over phase [deg] of already-computed frequency responses
// (core/linear/frequency_response.h), on a shared logarithmic frequency axis (rad/s or Hz) whose
// zoom and pan are linked between the two panels. Several responses overlay in distinct colours.
// Stability margins (core/linear/margins.h) are marked at the gain and phase crossovers; the
// bandwidth and resonance peak of each response are read from its plotted samples
// (freq_readouts.h). The phase is the core's Bode-branch phase as given, never re-unwrapped.

#include <QSizeF>
#include <QString>
#include <QVector>
#include <QWidget>
#include <optional>

#include "core/linear/frequency_response.h"
#include "core/linear/margins.h"
#include "widgets/analysis/freq_margin_marks.h"
#include "widgets/analysis/freq_plot_style.h"
#include "widgets/analysis/freq_readouts.h"

class QwtPlot;
class QwtPlotCurve;
class QwtPlotItem;
class QwtPlotZoomer;

namespace flexdyn::widgets {

class FreqCursor;

class BodePlot : public QWidget {
  Q_OBJECT

 public:
  explicit BodePlot(QWidget* parent = nullptr);
  ~BodePlot() override;

  /// Adds one response; `label` (legend) defaults to "input → output". Samples at w <= 0 or with
  /// non-finite values are left out of the curves (a log axis cannot show them).
  void addResponse(const linear::FrequencyResponse& response, const QString& label = QString());
  /// Margins of the loop plotted as response `response_index` (its phase branch places the marks).
  void setMargins(const linear::Margins& margins, int response_index = 0);
  void clearMargins();
  /// Removes responses and margins.
  void clear();

  /// Figure title (first line above the magnitude panel; the margin summary goes below it).
  void setTitle(const QString& title);
  void setFrequencyUnit(FrequencyUnit unit);
  FrequencyUnit frequencyUnit() const { return unit_; }
  /// Bandwidth/peak readouts in the legend and as symbols (default on).
  void setReadoutsVisible(bool visible);

  int responseCount() const { return entries_.size(); }
  const linear::FrequencyResponse& response(int index) const { return entries_.at(index).response; }
  QString responseLabel(int index) const { return entries_.at(index).label; }
  FreqReadouts readouts(int index) const { return entries_.at(index).readouts; }
  /// The marks drawn for the current margins (empty without margins).
  QVector<FreqMarginMark> marginMarks() const { return marks_; }

  QwtPlot* magnitudePlot() const { return mag_plot_; }
  QwtPlot* phasePlot() const { return phase_plot_; }
  /// Curves of response `index` (x in the frequency unit, y in dB / deg); nullptr if out of range.
  QwtPlotCurve* magnitudeCurve(int index) const;
  QwtPlotCurve* phaseCurve(int index) const;
  /// The cursor readout at frequency-axis value x (nearest sample of each response).
  QString cursorReadout(double x) const;

  /// Labels at frequencies of the magnitude curve of response 0, e.g. the body each resonance
  /// belongs to ("boom mode 2"); drawn at the curve there. Kept until clear() or the next call.
  void setPeakLabels(const QVector<QPair<double, QString>>& w_rad_s_and_text);
  int peakLabelCount() const { return peak_labels_.size(); }
  QString peakLabel(int index) const { return peak_labels_.value(index).second; }

  /// Both panels stacked on one page (PNG/SVG/PDF by extension, size in mm), via plot_export.h.
  bool exportFigure(const QString& path, QSizeF size_mm, int dpi, QString* error);
  /// The data of response `index` as flexdyn-cli freqresp writes it (freq_csv.h).
  bool exportCsv(const QString& path, QString* error, int index = 0) const;

 public slots:
  /// Back to the full data range on both panels.
  void resetZoom();

 private:
  struct Entry {
    linear::FrequencyResponse response;
    QString label;
    FreqReadouts readouts;
    QwtPlotCurve* mag_curve = nullptr;
    QwtPlotCurve* phase_curve = nullptr;
  };

  void rebuild();
  void clearItems();
  void addItem(QwtPlot* plot, QwtPlotItem* item);
  void drawReadouts(int index);
  void drawMarginMarks();
  void drawPeakLabels();
  void drawCriticalPhaseLevels(double phase_min_deg, double phase_max_deg);
  void linkFrequencyAxis(QwtPlot* from, QwtPlot* to);
  double axisX(double w_rad_s) const { return FrequencyAxisValue(w_rad_s, unit_); }

  QwtPlot* mag_plot_ = nullptr;
  QwtPlot* phase_plot_ = nullptr;
  QwtPlotZoomer* mag_zoomer_ = nullptr;
  QwtPlotZoomer* phase_zoomer_ = nullptr;
  FreqCursor* mag_cursor_ = nullptr;
  FreqCursor* phase_cursor_ = nullptr;
  QVector<Entry> entries_;
  QVector<QwtPlotItem*> items_;  ///< everything rebuild() attached (curves, marks)
  std::optional<linear::Margins> margins_;
  int margins_index_ = 0;
  QVector<FreqMarginMark> marks_;
  QString title_;
  FrequencyUnit unit_ = FrequencyUnit::kRadPerSecond;
  QVector<QPair<double, QString>> peak_labels_;
  bool readouts_visible_ = true;
  bool linking_ = false;  ///< re-entrancy guard of the linked frequency axes
};

}  // namespace flexdyn::widgets
