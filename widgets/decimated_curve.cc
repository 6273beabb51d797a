#include "widgets/decimated_curve.h"

#include <QPainter>
#include <QPolygonF>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <qwt_clipper.h>
#include <qwt_painter.h>
#include <qwt_scale_map.h>

#include "widgets/decimation.h"

namespace flexdyn::widgets {
namespace {

int RequireColumn(const RunSeries& series, const std::string& name) {
  const int index = series.columnIndex(name);
  if (index < 0) throw std::invalid_argument("DecimatedCurve: the run has no column '" + name + "'");
  return index;
}

// The chunk count of the unsorted fallback, per canvas pixel column.
constexpr int kChunksPerPixelColumn = 2;

}  // namespace

RunColumnData::RunColumnData(std::shared_ptr<const RunSeries> series, int x_column, int y_column,
                             bool positive_only)
    : series_(std::move(series)), x_column_(x_column), y_column_(y_column),
      positive_only_(positive_only) {}

size_t RunColumnData::size() const { return static_cast<size_t>(series_->rowCount()); }

QPointF RunColumnData::sample(size_t i) const {
  return QPointF(series_->values(x_column_)[i], series_->values(y_column_)[i]);
}

QRectF RunColumnData::boundingRect() const {
  const ColumnRange& x = series_->range(x_column_);
  const ColumnRange& y = series_->range(y_column_);
  if (x.empty() || y.empty()) return QRectF(0.0, 0.0, -1.0, -1.0);  // Qwt's "invalid"
  double y_min = y.min;
  if (positive_only_) {
    if (y.min_positive <= 0.0) return QRectF(0.0, 0.0, -1.0, -1.0);
    y_min = std::max(y.min, y.min_positive);
  }
  return QRectF(QPointF(x.min, y_min), QPointF(x.max, y.max));
}

DecimatedCurve::DecimatedCurve(const QString& title, std::shared_ptr<const RunSeries> series,
                               const std::string& x_column, const std::string& y_column,
                               bool x_sorted)
    : QwtPlotCurve(title), x_sorted_(x_sorted) {
  const int x = RequireColumn(*series, x_column), y = RequireColumn(*series, y_column);
  setSamples(new RunColumnData(std::move(series), x, y, false));  // the curve owns the data
  setRenderHint(QwtPlotItem::RenderAntialiased, true);
  setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
}

const RunColumnData& DecimatedCurve::columnData() const {
  return *static_cast<const RunColumnData*>(data());
}

void DecimatedCurve::setPositiveOnly(bool on) {
  static_cast<RunColumnData*>(data())->setPositiveOnly(on);
  itemChanged();
}

void DecimatedCurve::drawSeries(QPainter* painter, const QwtScaleMap& x_map,
                                const QwtScaleMap& y_map, const QRectF& canvas_rect, int from,
                                int to) const {
  const RunColumnData& d = columnData();
  const int n = static_cast<int>(d.size());
  if (!decimation_enabled_) {
    drawn_.clear();
    QwtPlotCurve::drawSeries(painter, x_map, y_map, canvas_rect, from, to);
    return;
  }
  if (n == 0) {
    drawn_.clear();
    return;
  }
  const double* x = d.series().values(d.xColumn()).data();
  const double* y = d.series().values(d.yColumn()).data();
  const int num_columns = std::max(1, static_cast<int>(std::ceil(canvas_rect.width())));
  drawn_view_ = {std::min(x_map.s1(), x_map.s2()), std::max(x_map.s1(), x_map.s2()), num_columns};
  if (x_sorted_) {
    blocks_.Update(y, n, d.positiveOnly());
    DecimateSortedMinMax(x, y, n, drawn_view_.x_lo, drawn_view_.x_hi, num_columns,
                         d.positiveOnly(), &drawn_, &blocks_);
  } else {
    DecimateByIndexMinMax(x, y, n, kChunksPerPixelColumn * num_columns, d.positiveOnly(), &drawn_);
  }
  QPolygonF points;
  points.reserve(static_cast<int>(drawn_.size()));
  for (int i : drawn_) points.append(QPointF(x_map.transform(x[i]), y_map.transform(y[i])));
  // Clipped to a margin around the canvas: zoomed far in, mapped points can be far outside it,
  // where QPainter loses precision.
  const QRectF clip = canvas_rect.adjusted(-10.0, -10.0, 10.0, 10.0);
  points = QwtClipper::clipPolygonF(clip, points);
  painter->setPen(pen());
  painter->setBrush(Qt::NoBrush);
  // A dense envelope (the line travels more than 8 pixels up and down per pixel column) is drawn
  // aliased: antialiased stroking of tall strokes in every column is what made a 4 x 1M-row
  // repaint cost 16 ms (docs/performance.md), and on such an envelope the two look the same.
  double travel_px = 0.0;
  for (int k = 1; k < points.size(); ++k) travel_px += std::abs(points[k].y() - points[k - 1].y());
  if (travel_px > 8.0 * num_columns) painter->setRenderHint(QPainter::Antialiasing, false);
  QwtPainter::drawPolyline(painter, points);
}

}  // namespace flexdyn::widgets
