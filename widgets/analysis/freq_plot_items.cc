#include "widgets/analysis/freq_plot_items.h"

#include <QBrush>
#include <QFont>
#include <QPen>

#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_text.h>

namespace flexdyn::widgets {
namespace {

QwtText LabelText(const QString& label, const QColor& color) {
  QwtText text(label);
  QFont font;
  font.setPointSizeF(8.0);
  text.setFont(font);
  text.setColor(color.darker(130));
  // A translucent white box keeps the label readable over curves and grid lines.
  text.setBackgroundBrush(QBrush(QColor(255, 255, 255, 215)));
  return text;
}

}  // namespace

QwtPlotMarker* MakeReferenceLine(Qt::Orientation orientation, double value, const QColor& color,
                                 const QString& label, Qt::Alignment label_alignment) {
  auto* marker = new QwtPlotMarker();
  marker->setLineStyle(orientation == Qt::Horizontal ? QwtPlotMarker::HLine : QwtPlotMarker::VLine);
  marker->setLinePen(color, 1.0, Qt::DotLine);
  if (orientation == Qt::Horizontal) {
    marker->setYValue(value);
  } else {
    marker->setXValue(value);
  }
  if (!label.isEmpty()) {
    marker->setLabel(LabelText(label, color));
    marker->setLabelAlignment(label_alignment);
    marker->setLabelOrientation(Qt::Horizontal);
  }
  marker->setRenderHint(QwtPlotItem::RenderAntialiased, true);
  return marker;
}

QwtPlotMarker* MakePointMark(const QPointF& point, QwtSymbol::Style style, const QColor& color,
                             double size_px, const QString& label, Qt::Alignment label_alignment) {
  auto* marker = new QwtPlotMarker();
  marker->setValue(point);
  marker->setSymbol(new QwtSymbol(style, QBrush(Qt::white), QPen(color, 1.6), QSize(size_px, size_px)));
  if (!label.isEmpty()) {
    marker->setLabel(LabelText(label, color));
    marker->setLabelAlignment(label_alignment);
    marker->setSpacing(6);
  }
  marker->setRenderHint(QwtPlotItem::RenderAntialiased, true);
  marker->setZ(30.0);  // above the curves
  return marker;
}

QwtPlotCurve* MakeSegment(const QVector<QPointF>& points, const QColor& color, double width_px,
                          Qt::PenStyle style, const QString& title) {
  auto* curve = new QwtPlotCurve(title);
  curve->setPen(QPen(color, width_px, style));
  curve->setItemAttribute(QwtPlotItem::Legend, false);
  curve->setItemAttribute(QwtPlotItem::AutoScale, false);  // annotations never widen the axes
  curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
  curve->setSamples(points);
  return curve;
}

QwtPlotCurve* MakeDataCurve(const QString& title, const QVector<QPointF>& points,
                            const QColor& color, double width_px, bool dashed) {
  auto* curve = new QwtPlotCurve(title);
  QPen pen(color, width_px);
  if (dashed) pen.setDashPattern({5.0, 3.0});
  curve->setPen(pen);
  curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
  curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
  curve->setSamples(points);
  curve->setZ(20.0);
  return curve;
}

}  // namespace flexdyn::widgets
