#include "widgets/analysis/root_locus_plot.h"

#include <QPen>
#include <algorithm>
#include <cmath>

#include <qwt_plot_curve.h>
#include <qwt_scale_widget.h>
#include <qwt_symbol.h>

#include "widgets/analysis/pole_marker_overlay.h"
#include "widgets/plot_export.h"

namespace flexdyn::widgets {
namespace {

// Tableau-10, as TimeHistoryPlot: branches stay distinguishable where they cross.
QColor BranchColor(int index) {
  static const QColor kColors[] = {QColor(0x1f, 0x77, 0xb4), QColor(0x2c, 0xa0, 0x2c),
                                   QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b),
                                   QColor(0xe3, 0x77, 0xc2), QColor(0x17, 0xbe, 0xcf),
                                   QColor(0xbc, 0xbd, 0x22), QColor(0x7f, 0x7f, 0x7f),
                                   QColor(0xff, 0x7f, 0x0e), QColor(0x00, 0x00, 0x00)};
  return kColors[index % 10];
}

QwtPlotCurve* MakeLineCurve(const QString& title, const QPen& pen, double z) {
  auto* curve = new QwtPlotCurve(title);
  curve->setPen(pen);
  curve->setZ(z);
  curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
  curve->setItemAttribute(QwtPlotItem::AutoScale, false);
  return curve;
}

}  // namespace

RootLocusPlot::RootLocusPlot(QWidget* parent) : SPlanePlot(parent) {
  setTitle(QStringLiteral("Root locus"));
  breakaway_curve_ = new QwtPlotCurve(QStringLiteral("break-away points"));
  breakaway_curve_->setStyle(QwtPlotCurve::NoCurve);
  breakaway_curve_->setSymbol(new QwtSymbol(QwtSymbol::Diamond, QColor(0x2c, 0xa0, 0x2c),
                                            QPen(Qt::black, 1.0), QSize(8, 8)));
  breakaway_curve_->setZ(29.0);
  breakaway_curve_->attach(this);

  closed_loop_curve_ = new QwtPlotCurve(QStringLiteral("closed-loop poles"));
  closed_loop_curve_->setStyle(QwtPlotCurve::NoCurve);
  closed_loop_curve_->setSymbol(new QwtSymbol(QwtSymbol::Rect, QColor(0xd6, 0x27, 0x28),
                                              QPen(QColor(0x60, 0x00, 0x00), 1.0), QSize(10, 10)));
  closed_loop_curve_->setZ(40.0);
  closed_loop_curve_->setVisible(false);
  closed_loop_curve_->attach(this);

  overlay_ = new PoleMarkerOverlay(this);
  // The markers follow zoom and pan.
  for (const int axis : {QwtPlot::xBottom, QwtPlot::yLeft}) {
    connect(axisWidget(axis), &QwtScaleWidget::scaleDivChanged, overlay_, [this]() { overlay_->updateOverlay(); });
  }
}

RootLocusPlot::~RootLocusPlot() = default;

void RootLocusPlot::clearLocus() {
  for (QwtPlotCurve* c : branch_curves_ + asymptote_curves_) {
    c->detach();
    delete c;
  }
  branch_curves_.clear();
  asymptote_curves_.clear();
  breakaway_curve_->setSamples(QVector<QPointF>());
  locus_extent_ = QRectF();
  setClosedLoopPoles(Eigen::VectorXcd(), false);
  setPoles(Eigen::VectorXcd());
  setZeros(Eigen::VectorXcd());
}

void RootLocusPlot::setLocus(const linear::RootLocus& locus) {
  clearLocus();
  for (Eigen::Index b = 0; b < locus.roots.cols(); ++b) {
    auto* curve = MakeLineCurve(QStringLiteral("branch %1").arg(b + 1), QPen(BranchColor(static_cast<int>(b)), 1.3), 20.0);
    curve->setSamples(ToPlotPoints(locus.roots.col(b)));
    curve->attach(this);
    branch_curves_.append(curve);
  }

  // The view holds the open-loop roots, the break-away points and the centroid, with room around.
  QVector<QPointF> breakaways;
  for (const linear::BreakawayPoint& p : locus.breakaway_points) {
    breakaways.append(QPointF(p.s.real(), p.s.imag()));
    if (p.s.imag() != 0.0) breakaways.append(QPointF(p.s.real(), -p.s.imag()));
  }
  breakaway_curve_->setSamples(breakaways);
  QVector<QPointF> extent_points = ToPlotPoints(locus.open_loop_poles) + ToPlotPoints(locus.open_loop_zeros) + breakaways;
  extent_points.append(QPointF(locus.centroid, 0.0));
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0, radius = 0.0;
  for (const QPointF& p : extent_points) {
    x0 = std::min(x0, p.x());
    x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y());
    y1 = std::max(y1, p.y());
    radius = std::max(radius, std::hypot(p.x(), p.y()));
  }
  const double pad = 0.3 * std::max({x1 - x0, y1 - y0, 1e-12});
  locus_extent_ = QRectF(QPointF(x0 - pad, y0 - pad), QPointF(x1 + pad, y1 + pad));

  // Asymptotes from the centroid, long enough to leave any sensible view.
  const double length = 1e3 * std::max(radius, 1.0);
  for (double angle_deg : locus.asymptote_angles_deg) {
    const double a = angle_deg * M_PI / 180.0;
    QPen pen(QColor(0x60, 0x60, 0x60), 1.0);
    pen.setDashPattern({6.0, 4.0});
    auto* curve = MakeLineCurve(QStringLiteral("asymptote %1 deg").arg(angle_deg), pen, 15.0);
    curve->setSamples(QVector<QPointF>{QPointF(locus.centroid, 0.0),
                                       QPointF(locus.centroid + length * std::cos(a), length * std::sin(a))});
    curve->attach(this);
    asymptote_curves_.append(curve);
  }
  setZeros(locus.open_loop_zeros);
  setPoles(locus.open_loop_poles);  // fits the view (fitExtraRect) and replots
  fitView();
  replot();
}

void RootLocusPlot::setClosedLoopPoles(const Eigen::VectorXcd& poles, bool exact) {
  closed_loop_poles_ = poles;
  closed_loop_exact_ = exact;
  overlay_->setPoles(ToPlotPoints(poles), exact);
}

QPoint RootLocusPlot::closedLoopPoleCanvasPosition(int index) const {
  if (index < 0 || index >= closed_loop_poles_.size()) return QPoint(-1, -1);
  return toCanvas(closed_loop_poles_(index)).toPoint();
}

int RootLocusPlot::breakawayCount() const { return static_cast<int>(breakaway_curve_->dataSize()); }

bool RootLocusPlot::exportTo(const QString& path, QSizeF size_mm, int dpi, QString* error) {
  closed_loop_curve_->setSamples(ToPlotPoints(closed_loop_poles_));
  closed_loop_curve_->setVisible(true);
  const bool ok = ExportPlot(this, path, size_mm, dpi, error);
  closed_loop_curve_->setVisible(false);
  return ok;
}

}  // namespace flexdyn::widgets
