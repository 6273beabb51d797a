#include "widgets/analysis/nyquist_arrows.h"

#include <QPainter>
#include <QPolygonF>
#include <cmath>

#include <qwt_scale_map.h>

namespace flexdyn::widgets {

NyquistArrows::NyquistArrows(const QVector<Arrow>& arrows, const QColor& color)
    : arrows_(arrows), color_(color) {
  setZ(25.0);
  setRenderHint(QwtPlotItem::RenderAntialiased, true);
  setItemAttribute(QwtPlotItem::AutoScale, false);
}

void NyquistArrows::draw(QPainter* painter, const QwtScaleMap& x_map, const QwtScaleMap& y_map,
                         const QRectF& canvas_rect) const {
  constexpr double kLength_px = 11.0, kHalfWidth_px = 4.5;
  painter->save();
  painter->setPen(QPen(color_, 1.0));
  painter->setBrush(color_);
  for (const Arrow& a : arrows_) {
    const QPointF tip(x_map.transform(a.tip.x()), y_map.transform(a.tip.y()));
    const QPointF from(x_map.transform(a.from.x()), y_map.transform(a.from.y()));
    if (!canvas_rect.contains(tip)) continue;
    const double dx = tip.x() - from.x(), dy = tip.y() - from.y();
    const double len = std::hypot(dx, dy);
    if (!(len > 0.0)) continue;
    const QPointF u(dx / len, dy / len), n(-u.y(), u.x());
    const QPointF base = tip - kLength_px * u;
    painter->drawPolygon(QPolygonF({tip, base + kHalfWidth_px * n, base - kHalfWidth_px * n}));
  }
  painter->restore();
}

QVector<NyquistArrows::Arrow> NyquistArrows::PlaceAlong(const QVector<QPointF>& points, int count,
                                                        double view_radius) {
  QVector<Arrow> arrows;
  if (points.size() < 2 || count <= 0) return arrows;
  const auto inside = [view_radius](const QPointF& p) { return std::hypot(p.x(), p.y()) <= view_radius; };
  double total = 0.0;
  for (int i = 1; i < points.size(); ++i) {
    if (inside(points[i]) && inside(points[i - 1])) total += std::hypot(points[i].x() - points[i - 1].x(), points[i].y() - points[i - 1].y());
  }
  if (!(total > 0.0)) return arrows;
  double travelled = 0.0;
  int next = 0;
  for (int i = 1; i < points.size() && next < count; ++i) {
    if (!(inside(points[i]) && inside(points[i - 1]))) continue;
    travelled += std::hypot(points[i].x() - points[i - 1].x(), points[i].y() - points[i - 1].y());
    if (travelled >= total * (next + 0.5) / count) {
      arrows.append({points[i - 1], points[i]});
      ++next;
    }
  }
  return arrows;
}

}  // namespace flexdyn::widgets
