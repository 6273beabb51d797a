#pragma once
// NyquistPlot: Re/Im of already-computed G(j w) for w > 0 (solid) and its mirror image for
// w < 0 (dashed), with the -1 point, the unit circle, arrows of increasing w and the stability
// margins marked (unit-circle crossing for PM, real-axis crossing for GM). The axes keep an
// equal aspect ratio (QwtPlotRescaler), so circles look round.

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
class QwtPlotRescaler;
class QwtPlotZoomer;

namespace flexdyn::widgets {

class FreqCursor;
class NyquistArrows;

class NyquistPlot : public QwtPlot {
  Q_OBJECT

 public:
  explicit NyquistPlot(QWidget* parent = nullptr);
  ~NyquistPlot() override;

  /// Adds one response (legend `label`, default "input → output"); non-finite samples are skipped.
  void addResponse(const linear::FrequencyResponse& response, const QString& label = QString());
  /// Margins of the loop plotted as response `response_index`.
  void setMargins(const linear::Margins& margins, int response_index = 0);
  void clearMargins();
  void clear();
  void setFigureTitle(const QString& title);
  /// The initial view holds the unit circle and every sample with |G| <= radius (default 4);
  /// loops with integrators run off to infinity, which would otherwise hide the -1 region.
  void setViewRadius(double radius);

  int responseCount() const { return entries_.size(); }
  const linear::FrequencyResponse& response(int index) const { return entries_.at(index).response; }
  /// Curves of response `index`: (Re G, Im G) for w > 0, and the mirror (Re G, -Im G).
  QwtPlotCurve* responseCurve(int index) const;
  QwtPlotCurve* mirrorCurve(int index) const;
  NyquistArrows* arrows(int index) const;
  QwtPlotRescaler* rescaler() const { return rescaler_; }
  QVector<FreqMarginMark> marginMarks() const { return marks_; }
  /// Plot positions of the margin marks: PM on the unit circle, GM on the real axis.
  QVector<QPointF> marginPoints() const { return margin_points_; }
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
    QwtPlotCurve* mirror = nullptr;
    NyquistArrows* arrows = nullptr;
  };
  void rebuild();
  void addItem(QwtPlotItem* item);
  void drawMarginMarks();

  QwtPlotZoomer* zoomer_ = nullptr;
  QwtPlotRescaler* rescaler_ = nullptr;
  FreqCursor* cursor_ = nullptr;
  QVector<Entry> entries_;
  QVector<QwtPlotItem*> items_;
  std::optional<linear::Margins> margins_;
  int margins_index_ = 0;
  QVector<FreqMarginMark> marks_;
  QVector<QPointF> margin_points_;
  QString title_;
  double view_radius_ = 4.0;
};

}  // namespace flexdyn::widgets
