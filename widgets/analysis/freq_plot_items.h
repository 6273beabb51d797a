#pragma once
// Small factories for the annotation items the frequency-response plots share: reference lines,
// labelled points and line segments, all in report style. The caller attaches them.

#include <QColor>
#include <QPointF>
#include <QString>
#include <QVector>
#include <Qt>

#include <qwt_symbol.h>

class QwtPlotCurve;
class QwtPlotMarker;

namespace flexdyn::widgets {

/// A dotted horizontal (Qt::Horizontal) or vertical reference line at `value`, optional label.
QwtPlotMarker* MakeReferenceLine(Qt::Orientation orientation, double value, const QColor& color,
                                 const QString& label = QString(),
                                 Qt::Alignment label_alignment = Qt::AlignRight | Qt::AlignTop);

/// A point symbol at `point` with an optional label beside it (white-boxed for readability).
QwtPlotMarker* MakePointMark(const QPointF& point, QwtSymbol::Style style, const QColor& color,
                             double size_px, const QString& label = QString(),
                             Qt::Alignment label_alignment = Qt::AlignRight | Qt::AlignTop);

/// A polyline through `points` (no legend entry), e.g. a margin segment or a chart grid line.
QwtPlotCurve* MakeSegment(const QVector<QPointF>& points, const QColor& color, double width_px,
                          Qt::PenStyle style = Qt::SolidLine, const QString& title = QString());

/// A data curve with a legend entry, antialiased.
QwtPlotCurve* MakeDataCurve(const QString& title, const QVector<QPointF>& points,
                            const QColor& color, double width_px, bool dashed = false);

}  // namespace flexdyn::widgets
