#include "widgets/analysis/pole_marker_overlay.h"

#include <QPainter>
#include <QRegion>

#include "widgets/analysis/s_plane_plot.h"

namespace flexdyn::widgets {
namespace {

constexpr int kHalfSize_px = 5;

}  // namespace

PoleMarkerOverlay::PoleMarkerOverlay(SPlanePlot* plot) : QwtWidgetOverlay(plot->canvas()), plot_(plot) {
  setMaskMode(QwtWidgetOverlay::MaskHint);
  setRenderMode(QwtWidgetOverlay::DrawOverlay);
  setAttribute(Qt::WA_TransparentForMouseEvents);
}

void PoleMarkerOverlay::setPoles(const QVector<QPointF>& points, bool exact) {
  points_ = points;
  exact_ = exact;
  updateOverlay();
}

void PoleMarkerOverlay::drawOverlay(QPainter* painter) const {
  painter->setRenderHint(QPainter::Antialiasing, true);
  // Exact poles solid red; interpolated ones (during a drag) a lighter red, same shape.
  const QColor fill = exact_ ? QColor(0xd6, 0x27, 0x28) : QColor(0xf0, 0x8a, 0x8a);
  painter->setPen(QPen(QColor(0x60, 0x00, 0x00), 1.0));
  painter->setBrush(fill);
  for (const QPointF& p : points_) {
    const QPointF c = plot_->toCanvas({p.x(), p.y()});
    painter->drawRect(QRectF(c.x() - kHalfSize_px, c.y() - kHalfSize_px, 2 * kHalfSize_px, 2 * kHalfSize_px));
  }
}

QRegion PoleMarkerOverlay::maskHint() const {
  QRegion region;
  const QRect bounds = rect();
  for (const QPointF& p : points_) {
    const QPoint c = plot_->toCanvas({p.x(), p.y()}).toPoint();
    const QRect r(c.x() - kHalfSize_px - 2, c.y() - kHalfSize_px - 2, 2 * kHalfSize_px + 5, 2 * kHalfSize_px + 5);
    if (r.intersects(bounds)) region += r;
  }
  return region;
}

}  // namespace flexdyn::widgets
