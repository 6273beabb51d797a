#pragma once
// RootLocusPlot: an SPlanePlot with a root locus drawn on it -- the branches (one curve per
// column of linear::RootLocus::roots), the open-loop poles x and zeros o, the asymptotes (dashed,
// from the centroid), the break-away points, and the closed-loop poles at the current gain
// (filled squares, on a PoleMarkerOverlay so that they move without a replot).

#include <Eigen/Core>
#include <QString>
#include <QVector>
#include <QSizeF>

#include "core/linear/root_locus.h"
#include "widgets/analysis/s_plane_plot.h"

class QwtPlotCurve;

namespace flexdyn::widgets {

class PoleMarkerOverlay;

class RootLocusPlot : public SPlanePlot {
  Q_OBJECT

 public:
  explicit RootLocusPlot(QWidget* parent = nullptr);
  ~RootLocusPlot() override;

  /// Replaces the drawn locus (and the open-loop poles and zeros); fits the view.
  void setLocus(const linear::RootLocus& locus);
  void clearLocus();

  /// Closed-loop poles at the current gain (rad/s); `exact` = eigenvalues, else interpolated.
  void setClosedLoopPoles(const Eigen::VectorXcd& poles, bool exact);
  const Eigen::VectorXcd& closedLoopPoles() const { return closed_loop_poles_; }
  bool closedLoopPolesExact() const { return closed_loop_exact_; }
  /// Canvas pixel position of closed-loop pole `index` (-1, -1 when out of range).
  QPoint closedLoopPoleCanvasPosition(int index) const;

  int branchCount() const { return branch_curves_.size(); }
  int asymptoteCount() const { return asymptote_curves_.size(); }
  int breakawayCount() const;

  /// ExportPlot (plot_export.h) with the closed-loop poles drawn as plot items.
  bool exportTo(const QString& path, QSizeF size_mm, int dpi, QString* error);

 protected:
  QRectF fitExtraRect() const override { return locus_extent_; }

 private:
  QVector<QwtPlotCurve*> branch_curves_;
  QVector<QwtPlotCurve*> asymptote_curves_;
  QwtPlotCurve* breakaway_curve_ = nullptr;
  QwtPlotCurve* closed_loop_curve_ = nullptr;  // hidden on screen; drawn in exports
  PoleMarkerOverlay* overlay_ = nullptr;
  Eigen::VectorXcd closed_loop_poles_;
  bool closed_loop_exact_ = false;
  QRectF locus_extent_;
};

}  // namespace flexdyn::widgets
