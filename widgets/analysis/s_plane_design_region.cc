#include "widgets/analysis/s_plane_design_region.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include <qwt_scale_map.h>

namespace flexdyn::widgets {

SPlaneDesignRegion::SPlaneDesignRegion() : QwtPlotItem() {
  setZ(0.5);  // beneath the grid
  setItemAttribute(QwtPlotItem::AutoScale, false);
  setRenderHint(QwtPlotItem::RenderAntialiased, true);
}

void SPlaneDesignRegion::setSpec(const PoleDesignSpec& spec) {
  spec_ = spec;
  itemChanged();
}

void SPlaneDesignRegion::draw(QPainter* painter, const QwtScaleMap& x_map, const QwtScaleMap& y_map,
                              const QRectF& canvas_rect) const {
  if (!spec_.isActive()) return;
  auto to_px = [&](double re, double im) { return QPointF(x_map.transform(re), y_map.transform(im)); };
  // Far enough to leave the view from any point inside it.
  const double r_far = 4.0 * (std::abs(x_map.s1()) + std::abs(x_map.s2()) + std::abs(y_map.s1()) +
                              std::abs(y_map.s2())) + 1.0;

  // The allowed region, built in pixels: the cone, less the disc, cut by the half-plane.
  QPainterPath allowed;
  {
    const double theta = std::acos(std::clamp(spec_.min_zeta, 0.0, 1.0));  // half-angle from -Re
    QPolygonF cone;
    cone.append(to_px(0.0, 0.0));
    constexpr int kPoints = 64;
    for (int i = 0; i <= kPoints; ++i) {
      const double a = M_PI - theta + 2.0 * theta * i / kPoints;
      cone.append(to_px(r_far * std::cos(a), r_far * std::sin(a)));
    }
    cone.append(to_px(0.0, 0.0));
    allowed.addPolygon(cone);
  }
  if (spec_.min_wn_rad_s > 0.0) {
    QPainterPath disc;
    const QPointF c = to_px(0.0, 0.0);
    const double rx = std::abs(x_map.transform(spec_.min_wn_rad_s) - x_map.transform(0.0));
    const double ry = std::abs(y_map.transform(spec_.min_wn_rad_s) - y_map.transform(0.0));
    disc.addEllipse(c, rx, ry);
    allowed = allowed.subtracted(disc);
  }
  if (spec_.max_settling_time_s > 0.0) {
    const double sigma = -4.0 / spec_.max_settling_time_s;
    QPainterPath half;
    half.addRect(QRectF(to_px(-r_far, r_far), to_px(sigma, -r_far)).normalized());
    allowed = allowed.intersected(half);
  }
  QPainterPath forbidden;
  forbidden.addRect(canvas_rect);
  forbidden = forbidden.subtracted(allowed);

  painter->save();
  painter->setPen(Qt::NoPen);
  painter->setBrush(QColor(0xd6, 0x27, 0x28, 28));
  painter->drawPath(forbidden);
  painter->setPen(QPen(QColor(0xd6, 0x27, 0x28, 140), 1.0));
  painter->setBrush(Qt::NoBrush);
  painter->drawPath(allowed.intersected([&] {
    QPainterPath r;
    r.addRect(canvas_rect.adjusted(-2, -2, 2, 2));
    return r;
  }()));
  painter->restore();
}

}  // namespace flexdyn::widgets
