#pragma once
// PoleMarkerOverlay: the closed-loop poles drawn on a transparent overlay over the plot canvas,
// so moving them (a drag, the gain slider) repaints only the markers and leaves the canvas with
// its many locus branches to its backing store (no replot per mouse event).

#include <QVector>
#include <QPointF>

#include <qwt_widget_overlay.h>

namespace flexdyn::widgets {

class SPlanePlot;

class PoleMarkerOverlay : public QwtWidgetOverlay {
 public:
  /// Overlay on `plot`'s canvas; maps s (rad/s) with the plot's current scales.
  explicit PoleMarkerOverlay(SPlanePlot* plot);

  /// Poles as plot points (Re, Im); `exact` = eigenvalues (solid), else interpolated (lighter).
  void setPoles(const QVector<QPointF>& points, bool exact);
  const QVector<QPointF>& points() const { return points_; }
  bool exact() const { return exact_; }

 protected:
  void drawOverlay(QPainter* painter) const override;
  QRegion maskHint() const override;

 private:
  SPlanePlot* plot_ = nullptr;
  QVector<QPointF> points_;
  bool exact_ = false;
};

}  // namespace flexdyn::widgets
