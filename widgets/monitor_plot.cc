#include "widgets/monitor_plot.h"

#include <QEvent>
#include <QMouseEvent>
#include <algorithm>
#include <cmath>
#include <limits>

#include <qwt_legend.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_legenditem.h>
#include <qwt_plot_magnifier.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_textlabel.h>
#include <qwt_plot_zoneitem.h>
#include <qwt_plot_zoomer.h>
#include <qwt_scale_div.h>
#include <qwt_scale_engine.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>

namespace flexdyn::widgets {
namespace {

// A linear value axis never spans less than this fraction of the largest |value|, so a conserved
// quantity shows as a flat line, not as magnified round-off (as TimeHistoryPlot does).
constexpr double kMinimumRelativeSpan = 1e-3;
// Bottom of the tolerance band on a log axis (below any double a drift can be, above 0).
constexpr double kLogBandBottom = 1e-300;

QwtText SmallText(const QString& text, double point_size, bool bold = false) {
  QwtText t(text);
  QFont font;
  font.setPointSizeF(point_size);
  font.setBold(bold);
  t.setFont(font);
  return t;
}

// Zooms from the axes as they are when the user starts (they follow a live run), and shows the
// cursor's coordinates.
class FollowingZoomer : public QwtPlotZoomer {
 public:
  explicit FollowingZoomer(QWidget* canvas) : QwtPlotZoomer(canvas, false) {
    setTrackerMode(QwtPicker::AlwaysOn);
    setRubberBandPen(QPen(QColor(0x40, 0x40, 0x40), 1.0, Qt::DashLine));
    setTrackerPen(QPen(Qt::black));
    // Right click: back to following the data; ctrl/shift + right: one zoom step out/in. The
    // middle button is the panner's.
    setMousePattern(QwtEventPattern::MouseSelect2, Qt::RightButton);
    setMousePattern(QwtEventPattern::MouseSelect3, Qt::RightButton, Qt::ControlModifier);
    setMousePattern(QwtEventPattern::MouseSelect6, Qt::RightButton, Qt::ShiftModifier);
  }

 protected:
  void begin() override {
    if (zoomRectIndex() == 0) setZoomBase(false);
    QwtPlotZoomer::begin();
  }
  QwtText trackerTextF(const QPointF& p) const override {
    QwtText text(QStringLiteral("%1, %2").arg(QString::number(p.x(), 'g', 6),
                                              QString::number(p.y(), 'g', 6)));
    text.setBackgroundBrush(QColor(255, 255, 255, 210));
    return text;
  }
};

}  // namespace

MonitorPlot::MonitorPlot(QWidget* parent)
    : QwtPlot(parent), time_cursor_s_(std::numeric_limits<double>::quiet_NaN()) {
  setAutoReplot(false);
  setCanvasBackground(Qt::white);
  QPalette pal = palette();
  pal.setColor(QPalette::Window, Qt::white);
  setPalette(pal);
  setAutoFillBackground(true);
  setContentsMargins(4, 4, 10, 4);
  auto* plot_canvas = new QwtPlotCanvas();
  plot_canvas->setFrameStyle(QFrame::Box | QFrame::Plain);
  plot_canvas->setLineWidth(1);
  setCanvas(plot_canvas);
  plot_canvas->installEventFilter(this);

  QFont tick_font;
  tick_font.setPointSizeF(8.0);
  for (const int axis : {QwtPlot::xBottom, QwtPlot::yLeft}) setAxisFont(axis, tick_font);

  grid_ = new QwtPlotGrid();
  grid_->setMajorPen(QColor(0xc8, 0xc8, 0xc8), 0.0, Qt::DashLine);
  grid_->attach(this);

  // Legend inside the canvas, so stacked plots keep equal canvas widths.
  auto* legend = new QwtPlotLegendItem();
  legend->setAlignment(Qt::AlignTop | Qt::AlignRight);
  legend->setMaxColumns(4);
  QFont legend_font;
  legend_font.setPointSizeF(7.5);
  legend->setFont(legend_font);
  legend->setBackgroundMode(QwtPlotLegendItem::LegendBackground);
  legend->setBackgroundBrush(QColor(255, 255, 255, 220));
  legend->setBorderPen(QPen(QColor(0xa0, 0xa0, 0xa0)));
  legend->setBorderRadius(2);
  legend->setMargin(2);
  legend->setSpacing(2);
  legend->setItemMargin(0);
  legend->attach(this);

  time_cursor_ = new QwtPlotMarker();
  time_cursor_->setLineStyle(QwtPlotMarker::VLine);
  time_cursor_->setLinePen(QColor(0x30, 0x30, 0x30), 1.0, Qt::DashDotLine);  // not a run colour
  time_cursor_->setZ(100.0);
  time_cursor_->setVisible(false);
  time_cursor_->attach(this);

  zoomer_ = new FollowingZoomer(canvas());
  connect(zoomer_, &QwtPlotZoomer::zoomed, this, [this](const QRectF&) {
    if (zoomer_->zoomRectIndex() == 0) rescale();
  });
  auto* panner = new QwtPlotPanner(canvas());
  panner->setMouseButton(Qt::MiddleButton);
  auto* magnifier = new QwtPlotMagnifier(canvas());
  magnifier->setMouseButton(Qt::NoButton);  // wheel only; the right button is the zoomer's
  setMinimumHeight(150);
}

// Items are owned and deleted by QwtPlot; zoomer, panner and magnifier are children of the canvas.
MonitorPlot::~MonitorPlot() = default;

void MonitorPlot::setLabels(const QString& title, const QString& x_label, const QString& y_label) {
  setTitle(SmallText(title, 9.0, true));
  setAxisTitle(QwtPlot::xBottom, SmallText(x_label, 8.5));
  setAxisTitle(QwtPlot::yLeft, SmallText(y_label, 8.5));
}

void MonitorPlot::setLogValueAxis(bool on) {
  log_values_ = on;
  if (on) {
    setAxisScaleEngine(QwtPlot::yLeft, new QwtLogScaleEngine());
  } else {
    setAxisScaleEngine(QwtPlot::yLeft, new QwtLinearScaleEngine());
  }
  for (DecimatedCurve* c : curves_) c->setPositiveOnly(on);
}

DecimatedCurve* MonitorPlot::addCurve(int run_id, std::shared_ptr<const RunSeries> series,
                                      const std::string& x_column, const std::string& y_column,
                                      const QString& legend, const QPen& pen) {
  auto* curve = new DecimatedCurve(legend, std::move(series), x_column, y_column, time_axis_);
  curve->setRunId(run_id);
  curve->setPen(pen);
  curve->setPositiveOnly(log_values_);
  curve->attach(this);
  curves_.append(curve);
  return curve;
}

void MonitorPlot::removeRunCurves(int run_id) {
  for (int i = curves_.size() - 1; i >= 0; --i) {
    if (curves_[i]->runId() != run_id) continue;
    curves_[i]->detach();
    delete curves_[i];
    curves_.remove(i);
  }
}

void MonitorPlot::removeAllCurves() {
  for (DecimatedCurve* c : curves_) {
    c->detach();
    delete c;
  }
  curves_.clear();
}

bool MonitorPlot::hasRunCurves(int run_id) const {
  return std::any_of(curves_.begin(), curves_.end(),
                     [run_id](const DecimatedCurve* c) { return c->runId() == run_id; });
}

void MonitorPlot::setRunVisible(int run_id, bool visible) {
  for (DecimatedCurve* c : curves_)
    if (c->runId() == run_id) c->setVisible(visible);
}

void MonitorPlot::refresh() {
  if (autoscale_ && have_set_) {
    // Axes moved since followData() set them: the zoomer, panner or magnifier did it.
    const QwtScaleDiv& x = axisScaleDiv(QwtPlot::xBottom);
    const QwtScaleDiv& y = axisScaleDiv(QwtPlot::yLeft);
    if (x.lowerBound() != set_x_[0] || x.upperBound() != set_x_[1] ||
        y.lowerBound() != set_y_[0] || y.upperBound() != set_y_[1]) {
      autoscale_ = false;
    }
  }
  if (autoscale_) followData();
  replot();
}

void MonitorPlot::rescale() {
  autoscale_ = true;
  have_set_ = false;
  followData();
  replot();
  zoomer_->setZoomBase(false);
}

void MonitorPlot::followData() {
  // Union of the visible curves' cached bounding boxes (a single point has a null QRectF, so
  // the union is taken by hand).
  bool have_data = false;
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;
  for (const DecimatedCurve* c : curves_) {
    if (!c->isVisible()) continue;
    const QRectF r = c->boundingRect();
    if (r.width() < 0.0 || r.height() < 0.0) continue;  // no drawable samples yet
    if (!have_data) {
      x_lo = r.left(), x_hi = r.right(), y_lo = r.top(), y_hi = r.bottom();
      have_data = true;
    } else {
      x_lo = std::min(x_lo, r.left()), x_hi = std::max(x_hi, r.right());
      y_lo = std::min(y_lo, r.top()), y_hi = std::max(y_hi, r.bottom());
    }
  }
  if (!have_data) return;
  if (tolerance_line_ != nullptr) {
    y_lo = std::min(y_lo, tolerance_line_->yValue());
    y_hi = std::max(y_hi, tolerance_line_->yValue());
  }
  if (!(x_hi > x_lo)) x_hi = x_lo + 1.0;
  setAxisScale(QwtPlot::xBottom, x_lo, x_hi);

  if (!log_values_) {
    const double largest = std::max(std::abs(y_lo), std::abs(y_hi));
    // A quantity that stays exactly zero (a body at rest) gets a unit span, not 1e-300.
    const double floor_span = largest > 0.0 ? kMinimumRelativeSpan * largest : 2.0;
    if (y_hi - y_lo < floor_span) {
      const double mid = 0.5 * (y_lo + y_hi);
      y_lo = mid - 0.5 * floor_span;
      y_hi = mid + 0.5 * floor_span;
    }
  }
  double step = 0.0;
  QwtScaleEngine* engine = axisScaleEngine(QwtPlot::yLeft);
  engine->autoScale(axisMaxMajor(QwtPlot::yLeft), y_lo, y_hi, step);
  setAxisScaleDiv(QwtPlot::yLeft, engine->divideScale(y_lo, y_hi, axisMaxMajor(QwtPlot::yLeft),
                                                      axisMaxMinor(QwtPlot::yLeft), step));
  updateAxes();
  set_x_[0] = axisScaleDiv(QwtPlot::xBottom).lowerBound();
  set_x_[1] = axisScaleDiv(QwtPlot::xBottom).upperBound();
  set_y_[0] = axisScaleDiv(QwtPlot::yLeft).lowerBound();
  set_y_[1] = axisScaleDiv(QwtPlot::yLeft).upperBound();
  have_set_ = true;
}

void MonitorPlot::setToleranceBand(double upper, const QString& label) {
  if (tolerance_zone_ == nullptr) {
    tolerance_zone_ = new QwtPlotZoneItem();
    tolerance_zone_->setOrientation(Qt::Horizontal);
    tolerance_zone_->setBrush(QColor(0x2c, 0xa0, 0x2c, 40));
    tolerance_zone_->setPen(QPen(Qt::NoPen));
    tolerance_zone_->setZ(0.5);
    tolerance_zone_->attach(this);
    tolerance_line_ = new QwtPlotMarker();
    tolerance_line_->setLineStyle(QwtPlotMarker::HLine);
    tolerance_line_->setLinePen(QColor(0x2c, 0xa0, 0x2c), 1.2, Qt::DashLine);
    tolerance_line_->setLabelAlignment(Qt::AlignLeft | Qt::AlignTop);
    tolerance_line_->attach(this);
  }
  tolerance_zone_->setInterval(log_values_ ? kLogBandBottom : -1e300, upper);
  tolerance_line_->setYValue(upper);
  tolerance_line_->setLabel(SmallText(label, 7.5));
}

void MonitorPlot::setNote(const QString& text, const QColor& color) {
  if (note_ == nullptr) {
    note_ = new QwtPlotTextLabel();
    note_->setZ(150.0);
    note_->attach(this);
  }
  QwtText t = SmallText(text, 7.5, true);
  t.setColor(color);
  t.setRenderFlags(Qt::AlignLeft | Qt::AlignBottom);  // the legend is top right
  t.setBackgroundBrush(QColor(255, 255, 255, 200));
  note_->setText(t);
}

QString MonitorPlot::note() const { return note_ != nullptr ? note_->text().text() : QString(); }

void MonitorPlot::setTimeCursor(double t_s) {
  time_cursor_s_ = t_s;
  const bool shown = time_axis_ && std::isfinite(t_s);
  if (shown) time_cursor_->setXValue(t_s);
  time_cursor_->setVisible(shown);
  replot();
}

bool MonitorPlot::isTimeCursorShown() const { return time_cursor_->isVisible(); }

bool MonitorPlot::eventFilter(QObject* watched, QEvent* event) {
  if (watched == canvas()) {
    if (event->type() == QEvent::MouseButtonPress) {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() == Qt::LeftButton) press_pos_ = mouse->pos();
    } else if (event->type() == QEvent::MouseButtonRelease) {
      auto* mouse = static_cast<QMouseEvent*>(event);
      // A click, not the end of a zoom drag.
      if (mouse->button() == Qt::LeftButton && time_axis_ &&
          (mouse->pos() - press_pos_).manhattanLength() < 4) {
        emit timeClicked(invTransform(QwtPlot::xBottom, mouse->pos().x()));
      }
    } else if (event->type() == QEvent::MouseButtonDblClick) {
      rescale();
    }
  }
  return QwtPlot::eventFilter(watched, event);
}

}  // namespace flexdyn::widgets
