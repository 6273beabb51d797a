#include "widgets/analysis/s_plane_plot.h"

#include <QEvent>
#include <QFont>
#include <QMouseEvent>
#include <QPalette>
#include <QPen>
#include <algorithm>
#include <cmath>

#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_magnifier.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_rescaler.h>
#include <qwt_scale_map.h>
#include <qwt_scale_widget.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include "widgets/analysis/s_plane_design_region.h"
#include "widgets/analysis/s_plane_grid.h"

namespace flexdyn::widgets {
namespace {

constexpr double kPickRadius_px = 10.0;
const QColor kPoleColor(0x1f, 0x77, 0xb4);
const QColor kSelectColor(0xff, 0x7f, 0x0e);

QwtText AxisTitle(const QString& text) {
  QwtText title(text);
  QFont font;
  font.setPointSizeF(9.5);
  title.setFont(font);
  return title;
}

QwtPlotCurve* MakeMarkerCurve(const QString& title, QwtSymbol* symbol, double z) {
  auto* curve = new QwtPlotCurve(title);
  curve->setStyle(QwtPlotCurve::NoCurve);
  curve->setSymbol(symbol);
  curve->setZ(z);
  curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
  return curve;
}

// Keeps one scale on both axes when the canvas is resized, measured on the plot's own canvas maps
// (which leave the layout's canvas margins out, as the base class's pixel sizes do not).
class EqualAspectRescaler : public QwtPlotRescaler {
 public:
  explicit EqualAspectRescaler(SPlanePlot* plot) : QwtPlotRescaler(plot->canvas()), plot_(plot) {}

 protected:
  void rescale(const QSize& old_size, const QSize& new_size) const override { plot_->keepAspect(); }

 private:
  SPlanePlot* plot_;
};

}  // namespace

QVector<QPointF> ToPlotPoints(const Eigen::VectorXcd& values) {
  QVector<QPointF> points;
  points.reserve(static_cast<int>(values.size()));
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (std::isfinite(values(i).real()) && std::isfinite(values(i).imag())) {
      points.append(QPointF(values(i).real(), values(i).imag()));
    }
  }
  return points;
}

SPlanePlot::SPlanePlot(QWidget* parent) : QwtPlot(parent) {
  setAutoReplot(false);
  setCanvasBackground(Qt::white);
  QPalette pal = palette();
  pal.setColor(QPalette::Window, Qt::white);
  setPalette(pal);
  setAutoFillBackground(true);
  setContentsMargins(6, 8, 14, 10);

  auto* plot_canvas = new QwtPlotCanvas();
  plot_canvas->setFrameStyle(QFrame::Box | QFrame::Plain);
  plot_canvas->setLineWidth(1);
  plot_canvas->setBorderRadius(0);
  setCanvas(plot_canvas);

  QFont tick_font;
  tick_font.setPointSizeF(8.5);
  for (const int axis : {QwtPlot::xBottom, QwtPlot::yLeft}) {
    setAxisFont(axis, tick_font);
    axisWidget(axis)->setMargin(2);
  }
  setAxisTitle(QwtPlot::xBottom, AxisTitle(QStringLiteral("Real axis Re(s) [rad/s]")));
  setAxisTitle(QwtPlot::yLeft, AxisTitle(QStringLiteral("Imaginary axis Im(s) [rad/s]")));

  region_ = new SPlaneDesignRegion();
  region_->attach(this);
  grid_ = new SPlaneGrid();
  grid_->attach(this);
  // The axes through the origin.
  for (const auto style : {QwtPlotMarker::VLine, QwtPlotMarker::HLine}) {
    auto* axis_line = new QwtPlotMarker();
    axis_line->setLineStyle(style);
    axis_line->setLinePen(QColor(0x80, 0x80, 0x80), 0.0, Qt::SolidLine);
    axis_line->setValue(0.0, 0.0);
    axis_line->setZ(2.0);
    axis_line->attach(this);
  }

  pole_curve_ = MakeMarkerCurve(QStringLiteral("poles"),
                                new QwtSymbol(QwtSymbol::XCross, Qt::NoBrush, QPen(kPoleColor, 1.6), QSize(9, 9)), 30.0);
  zero_curve_ = MakeMarkerCurve(QStringLiteral("zeros"),
                                new QwtSymbol(QwtSymbol::Ellipse, Qt::NoBrush, QPen(kPoleColor, 1.4), QSize(9, 9)), 30.0);
  selected_curve_ = MakeMarkerCurve(QStringLiteral("selected"),
                                    new QwtSymbol(QwtSymbol::Rect, Qt::NoBrush, QPen(kSelectColor, 2.0), QSize(15, 15)), 31.0);
  for (QwtPlotCurve* c : {pole_curve_, zero_curve_, selected_curve_}) c->attach(this);

  // One scale for both axes; the x axis is the reference (resizes keep its interval).
  rescaler_ = new EqualAspectRescaler(this);
  // Wheel zoom scales both axes by one factor, panning shifts them: the aspect stays.
  magnifier_ = new QwtPlotMagnifier(canvas());
  magnifier_->setMouseButton(Qt::NoButton);
  magnifier_->setWheelFactor(1.0 / 0.9);  // wheel away from the user zooms in
  panner_ = new QwtPlotPanner(canvas());
  panner_->setMouseButton(Qt::RightButton);
  connect(panner_, &QwtPlotPanner::panned, this, [this](int, int) { user_view_ = true; });
  canvas()->installEventFilter(this);
  fitView();
}

SPlanePlot::~SPlanePlot() = default;

void SPlanePlot::setPoleLabels(const QStringList& labels) {
  for (QwtPlotMarker* m : pole_labels_) {
    m->detach();
    delete m;
  }
  pole_labels_.clear();
  for (int i = 0; i < labels.size() && i < poles_.size(); ++i) {
    if (labels[i].isEmpty()) continue;
    auto* marker = new QwtPlotMarker();
    marker->setValue(poles_(i).real(), poles_(i).imag());
    QwtText text(labels[i]);
    QFont font = text.font();
    font.setPointSizeF(7.5);
    text.setFont(font);
    text.setColor(QColor(60, 60, 60));
    marker->setLabel(text);
    marker->setLabelAlignment(Qt::AlignRight | Qt::AlignTop);
    marker->setTitle(labels[i]);
    marker->attach(this);
    pole_labels_.append(marker);
  }
  replot();
}

QString SPlanePlot::poleLabel(int index) const {
  return index >= 0 && index < pole_labels_.size() ? pole_labels_[index]->title().text() : QString();
}

void SPlanePlot::setPoles(const Eigen::VectorXcd& poles) {
  if (!pole_labels_.isEmpty()) setPoleLabels({});
  poles_ = poles;
  pole_curve_->setSamples(ToPlotPoints(poles_));
  selected_ = -1;
  updateSelectionMarker();
  if (!user_view_) fitView();
  replot();
}

void SPlanePlot::setZeros(const Eigen::VectorXcd& zeros) {
  zeros_ = zeros;
  zero_curve_->setSamples(ToPlotPoints(zeros_));
  if (!user_view_) fitView();
  replot();
}

void SPlanePlot::setSelected(int index) {
  selected_ = index >= 0 && index < poles_.size() ? index : -1;
  updateSelectionMarker();
  replot();
}

void SPlanePlot::updateSelectionMarker() {
  QVector<QPointF> points;
  if (selected_ >= 0) points.append(QPointF(poles_(selected_).real(), poles_(selected_).imag()));
  selected_curve_->setSamples(points);
}

void SPlanePlot::setDesignSpec(const PoleDesignSpec& spec) {
  region_->setSpec(spec);
  replot();
}

const PoleDesignSpec& SPlanePlot::designSpec() const { return region_->spec(); }

void SPlanePlot::setViewRect(const QRectF& rect) {
  fit_rect_ = rect.normalized();
  user_view_ = false;
  applyView(fit_rect_);
  replot();
}

void SPlanePlot::fitView() {
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;  // the origin is always in view
  auto include = [&](double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  };
  for (const Eigen::VectorXcd* v : {&poles_, &zeros_}) {
    for (Eigen::Index i = 0; i < v->size(); ++i) include((*v)(i).real(), (*v)(i).imag());
  }
  const QRectF extra = fitExtraRect();
  if (extra.isValid()) {
    include(extra.left(), extra.top());
    include(extra.right(), extra.bottom());
  }
  double span = std::max(x1 - x0, y1 - y0);
  if (!(span > 0.0)) span = 2.0;
  const double margin = 0.08 * span;
  setViewRect(QRectF(QPointF(x0 - margin, y0 - margin), QPointF(x1 + margin, y1 + margin)));
}

void SPlanePlot::keepAspect() {
  if (!user_view_ && fit_rect_.isValid()) {
    applyView(fit_rect_);
  } else {
    // The user's zoom: keep the centre and the x scale per pixel.
    const QRectF view = viewRect();
    const double per_px = view.width() / std::max(1.0, std::abs(canvasMap(QwtPlot::xBottom).pDist()));
    const double w_px = std::abs(canvasMap(QwtPlot::xBottom).pDist());
    const double h_px = std::abs(canvasMap(QwtPlot::yLeft).pDist());
    const QPointF c = view.center();
    setAxisScale(QwtPlot::xBottom, c.x() - 0.5 * per_px * w_px, c.x() + 0.5 * per_px * w_px);
    setAxisScale(QwtPlot::yLeft, c.y() - 0.5 * per_px * h_px, c.y() + 0.5 * per_px * h_px);
  }
  replot();
}

void SPlanePlot::applyView(const QRectF& rect) {
  // Pixel lengths of the axes as the canvas maps measure them.
  const double x_px = std::abs(canvasMap(QwtPlot::xBottom).pDist());
  const double y_px = std::abs(canvasMap(QwtPlot::yLeft).pDist());
  const double w_px = x_px > 10 ? x_px : 400.0;
  const double h_px = y_px > 10 ? y_px : 400.0;
  // Equal units per pixel on both axes, large enough to hold rect.
  const double per_px = std::max(rect.width() / w_px, rect.height() / h_px);
  const QPointF c = rect.center();
  setAxisScale(QwtPlot::xBottom, c.x() - 0.5 * per_px * w_px, c.x() + 0.5 * per_px * w_px);
  setAxisScale(QwtPlot::yLeft, c.y() - 0.5 * per_px * h_px, c.y() + 0.5 * per_px * h_px);
}

QRectF SPlanePlot::viewRect() const {
  const QwtScaleMap x = canvasMap(QwtPlot::xBottom), y = canvasMap(QwtPlot::yLeft);
  return QRectF(QPointF(x.s1(), y.s1()), QPointF(x.s2(), y.s2())).normalized();
}

QPointF SPlanePlot::toCanvas(const std::complex<double>& s) const {
  return QPointF(canvasMap(QwtPlot::xBottom).transform(s.real()),
                 canvasMap(QwtPlot::yLeft).transform(s.imag()));
}

std::complex<double> SPlanePlot::fromCanvas(const QPointF& canvas_pos) const {
  return {canvasMap(QwtPlot::xBottom).invTransform(canvas_pos.x()),
          canvasMap(QwtPlot::yLeft).invTransform(canvas_pos.y())};
}

QPoint SPlanePlot::poleCanvasPosition(int index) const {
  if (index < 0 || index >= poles_.size()) return QPoint(-1, -1);
  return toCanvas(poles_(index)).toPoint();
}

bool SPlanePlot::eventFilter(QObject* object, QEvent* event) {
  if (object != canvas()) return QwtPlot::eventFilter(object, event);
  switch (event->type()) {
    case QEvent::Wheel:
      user_view_ = true;
      break;
    case QEvent::MouseButtonDblClick:
      fitView();
      return true;
    case QEvent::MouseButtonPress: {
      const auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() != Qt::LeftButton) break;
      int best = -1;
      double best_px = kPickRadius_px;
      for (Eigen::Index i = 0; i < poles_.size(); ++i) {
        const QPointF d = toCanvas(poles_(i)) - mouse->localPos();
        const double dist = std::hypot(d.x(), d.y());
        if (dist <= best_px) {
          best_px = dist;
          best = static_cast<int>(i);
        }
      }
      if (best >= 0) {
        setSelected(best);
        emit poleSelected(best);
      }
      break;
    }
    default:
      break;
  }
  return QwtPlot::eventFilter(object, event);
}

}  // namespace flexdyn::widgets
