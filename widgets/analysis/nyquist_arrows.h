#pragma once
// Arrowheads along a Nyquist curve that show the direction of increasing frequency. Drawn in
// screen space (fixed size in pixels), each pointing from a sample to the next one.

#include <QColor>
#include <QPointF>
#include <QVector>
#include <qwt_plot_item.h>

namespace flexdyn::widgets {

class NyquistArrows : public QwtPlotItem {
 public:
  /// One arrow: at `tip`, pointing along `tip - from` (plot coordinates).
  struct Arrow {
    QPointF from;
    QPointF tip;
  };
  NyquistArrows(const QVector<Arrow>& arrows, const QColor& color);
  int rtti() const override { return QwtPlotItem::Rtti_PlotUserItem + 41; }
  void draw(QPainter* painter, const QwtScaleMap& x_map, const QwtScaleMap& y_map,
            const QRectF& canvas_rect) const override;
  const QVector<Arrow>& arrows() const { return arrows_; }

  /// Arrows at `count` points spaced evenly in arc length along `points` (in order of increasing
  /// w), counted only over the part with |point| <= view_radius so they land inside the view.
  static QVector<Arrow> PlaceAlong(const QVector<QPointF>& points, int count, double view_radius);

 private:
  QVector<Arrow> arrows_;
  QColor color_;
};

}  // namespace flexdyn::widgets
