#pragma once
// NicholsPlot: open-loop gain [dB] over open-loop phase [deg] of already-computed frequency
// responses, on a Nichols chart (M- and N-loci of the closed loop L / (1 + L), nichols_grid.h),
// with the critical points (-180 + k 360 deg, 0 dB) and the stability margins marked. The phase
// is the core's Bode-branch phase as given.

#include <QSizeF>
#include <QString>
#include <QVector>
#include <optional>
#include <qwt_plot.h>

#include "core/linear/frequency_response.h"
#include "core/linear/margins.h"
#include "widgets/analysis/freq_margin_marks.h"

class QwtPlotCurve;
class QwtPlotItem;
class QwtPlotZoomer;

namespace flexdyn::widgets {

class FreqCursor;

class NicholsPlot : public QwtPlot {
  Q_OBJECT

 public:
  explicit NicholsPlot(QWidget* parent = nullptr);
  ~NicholsPlot() override;

  /// Adds one response (legend `label`, default "input → output"); non-finite samples are skipped.
  void addResponse(const linear::FrequencyResponse& response, const QString& label = QString());
  /// Margins of the loop plotted as response `response_index`.
  void setMargins(const linear::Margins& margins, int response_index = 0);
  void clearMargins();
  void clear();
  void setFigureTitle(const QString& title);
  /// M-circle levels in dB and N-circle levels in deg (defaults: nichols_grid.h).
  void setGridLevels(const QVector<double>& M_dB, const QVector<double>& N_deg);

  int responseCount() const { return entries_.size(); }
  const linear::FrequencyResponse& response(int index) const { return entries_.at(index).response; }
  /// Curve of response `index`: points (phase_deg, mag_dB); nullptr if out of range.
  QwtPlotCurve* responseCurve(int index) const;
  QVector<FreqMarginMark> marginMarks() const { return marks_; }
  /// Phases (deg) of the critical points marked.
  QVector<double> criticalPhases_deg() const { return critical_phases_deg_; }
  /// The M-circle curves drawn (one per segment; title "M <value> dB").
  QVector<QwtPlotCurve*> mCircleCurves() const { return m_curves_; }
  QString cursorReadout(const QPointF& pos) const;

  bool exportFigure(const QString& path, QSizeF size_mm, int dpi, QString* error);
  bool exportCsv(const QString& path, QString* error, int index = 0) const;

 public slots:
  void resetZoom();

 private:
  struct Entry {
    linear::FrequencyResponse response;
    QString label;
    QwtPlotCurve* curve = nullptr;
  };
  void rebuild();
  void addItem(QwtPlotItem* item);
  void drawChartGrid(double phase_lo_deg, double phase_hi_deg);
  void drawMarginMarks();

  QwtPlotZoomer* zoomer_ = nullptr;
  FreqCursor* cursor_ = nullptr;
  QVector<Entry> entries_;
  QVector<QwtPlotItem*> items_;
  QVector<QwtPlotCurve*> m_curves_;
  QVector<double> critical_phases_deg_;
  QVector<double> m_levels_dB_, n_levels_deg_;
  std::optional<linear::Margins> margins_;
  int margins_index_ = 0;
  QVector<FreqMarginMark> marks_;
  QString title_;
};

}  // namespace flexdyn::widgets
