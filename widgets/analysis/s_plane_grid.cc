#include "widgets/analysis/s_plane_grid.h"

#include <QFont>
#include <QPainter>
#include <QPen>
#include <QPolygonF>
#include <algorithm>
#include <cmath>

#include <qwt_scale_map.h>

namespace flexdyn::widgets {
namespace {

const QColor kGridColor(0xb0, 0xb0, 0xb0);
const QColor kLabelColor(0x70, 0x70, 0x70);

QString FormatNumber(double v) { return QString::number(v, 'g', 4); }

}  // namespace

SPlaneGrid::SPlaneGrid() : QwtPlotItem() {
  setZ(1.0);  // beneath the curves (z 20) and markers
  setItemAttribute(QwtPlotItem::AutoScale, false);
  setRenderHint(QwtPlotItem::RenderAntialiased, true);
  zeta_ = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};
}

void SPlaneGrid::setZetaValues(const std::vector<double>& zeta) {
  zeta_.clear();
  for (double z : zeta) {
    if (z >= 0.0 && z < 1.0) zeta_.push_back(z);
  }
  itemChanged();
}

std::vector<double> SPlaneGrid::CalcWnCircles(const QRectF& view) {
  std::vector<double> wn;
  if (!view.isValid()) return wn;
  // Distance range of the view rectangle from the origin.
  const double dx = std::max({0.0, view.left(), -view.right()});
  const double dy = std::max({0.0, view.top(), -view.bottom()});
  const double r_min = std::hypot(dx, dy);
  double r_max = 0.0;
  for (const QPointF& c : {view.topLeft(), view.topRight(), view.bottomLeft(), view.bottomRight()}) {
    r_max = std::max(r_max, std::hypot(c.x(), c.y()));
  }
  if (!(r_max > r_min)) return wn;
  // Nice step 1, 2 or 5 x 10^e for about five arcs.
  const double raw = (r_max - r_min) / 5.0;
  const double e = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * e;
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * e >= raw) {
      step = m * e;
      break;
    }
  }
  for (double r = std::max(1.0, std::ceil(r_min / step)) * step; r <= r_max && wn.size() < 50;
       r += step) {
    wn.push_back(r);
  }
  return wn;
}

void SPlaneGrid::draw(QPainter* painter, const QwtScaleMap& x_map, const QwtScaleMap& y_map,
                      const QRectF& canvas_rect) const {
  const QRectF view = QRectF(QPointF(x_map.s1(), y_map.s1()), QPointF(x_map.s2(), y_map.s2())).normalized();
  auto to_px = [&](double re, double im) { return QPointF(x_map.transform(re), y_map.transform(im)); };
  double r_far = 0.0;
  for (const QPointF& c : {view.topLeft(), view.topRight(), view.bottomLeft(), view.bottomRight()}) {
    r_far = std::max(r_far, std::hypot(c.x(), c.y()));
  }
  painter->save();
  painter->setClipRect(canvas_rect);
  QPen pen(kGridColor, 0.0, Qt::DotLine);
  painter->setPen(pen);
  QFont font = painter->font();
  font.setPointSizeF(7.5);
  painter->setFont(font);
  const QFontMetricsF fm(font);

  // Constant-zeta rays s = r (-zeta +- j sqrt(1 - zeta^2)), labelled where they leave the view.
  for (double zeta : zeta_) {
    const double wd = std::sqrt(1.0 - zeta * zeta);
    for (double sign : {1.0, -1.0}) {
      const QPointF end = to_px(-zeta * r_far, sign * wd * r_far);
      const QLineF ray(to_px(0.0, 0.0), end);
      painter->setPen(pen);
      painter->drawLine(ray);
      if (sign < 0.0) continue;
      // Label: the last point of the ray inside the canvas, pulled in by the text size.
      QPointF at;
      bool inside = false;
      for (double t = 1.0; t > 0.0; t -= 0.01) {
        const QPointF p = ray.pointAt(t);
        if (canvas_rect.adjusted(4, fm.height() + 2, -fm.horizontalAdvance(QStringLiteral("0.95")) - 6, -4).contains(p)) {
          at = p;
          inside = true;
          break;
        }
      }
      if (inside) {
        painter->setPen(kLabelColor);
        painter->drawText(at + QPointF(3, -2), FormatNumber(zeta));
      }
    }
  }

  // Constant-wn arcs in the left half-plane, labelled below the negative real axis.
  drawn_wn_rad_s_ = CalcWnCircles(view);
  constexpr int kArcPoints = 181;
  for (double wn : drawn_wn_rad_s_) {
    QPolygonF arc;
    arc.reserve(kArcPoints);
    for (int i = 0; i < kArcPoints; ++i) {
      const double a = M_PI / 2.0 + M_PI * i / (kArcPoints - 1);
      arc.append(to_px(wn * std::cos(a), wn * std::sin(a)));
    }
    painter->setPen(pen);
    painter->drawPolyline(arc);
    const QPointF axis_point = to_px(-wn, 0.0);
    if (canvas_rect.contains(axis_point)) {
      const QString text = FormatNumber(wn);
      painter->setPen(kLabelColor);
      painter->drawText(axis_point + QPointF(-fm.horizontalAdvance(text) - 2, fm.ascent() + 1), text);
    }
  }
  painter->restore();
}

}  // namespace flexdyn::widgets
