#pragma once
// SPlaneGrid: the s-plane's constant-damping rays (zeta) and constant-natural-frequency arcs (wn)
// in the left half-plane, labelled, as MATLAB's sgrid draws them. The arcs follow the visible
// range, so zooming in on a mode keeps a handful of readable circles.

#include <QRectF>
#include <vector>

#include <qwt_plot_item.h>

namespace flexdyn::widgets {

class SPlaneGrid : public QwtPlotItem {
 public:
  SPlaneGrid();

  /// Damping ratios of the rays, each in [0, 1) (default 0.1 .. 0.9).
  void setZetaValues(const std::vector<double>& zeta);
  const std::vector<double>& zetaValues() const { return zeta_; }

  /// Natural frequencies (rad/s) of the arcs for the view `view` (plot coordinates, rad/s):
  /// "nice" multiples of a step chosen so that about five arcs cross the view.
  static std::vector<double> CalcWnCircles(const QRectF& view);
  /// The arcs drawn by the last draw(), rad/s.
  const std::vector<double>& drawnWn_rad_s() const { return drawn_wn_rad_s_; }

  int rtti() const override { return QwtPlotItem::Rtti_PlotUserItem + 21; }
  void draw(QPainter* painter, const QwtScaleMap& x_map, const QwtScaleMap& y_map,
            const QRectF& canvas_rect) const override;

 private:
  std::vector<double> zeta_;
  mutable std::vector<double> drawn_wn_rad_s_;
};

}  // namespace flexdyn::widgets
