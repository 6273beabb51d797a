#include "widgets/analysis/nyquist_plot.h"

#include <QFont>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_rescaler.h>
#include <qwt_plot_zoomer.h>
#include <qwt_scale_map.h>

#include "widgets/analysis/freq_csv.h"
#include "widgets/analysis/freq_cursor.h"
#include "widgets/analysis/freq_navigation.h"
#include "widgets/analysis/freq_plot_items.h"
#include "widgets/analysis/freq_plot_style.h"
#include "widgets/analysis/nyquist_arrows.h"
#include "widgets/plot_export.h"

namespace flexdyn::widgets {
namespace {

const QColor kCriticalColor(0xd6, 0x27, 0x28);
const QColor kMarginColor(0x20, 0x20, 0x20);
const QColor kCircleColor(0x90, 0x90, 0x90);
constexpr double kRadPerDeg = M_PI / 180.0;

bool Plottable(const linear::FrequencyResponse& r, size_t i) {
  return std::isfinite(r.response[i].real()) && std::isfinite(r.response[i].imag());
}

}  // namespace

NyquistPlot::NyquistPlot(QWidget* parent) : QwtPlot(parent) {
  ApplyFreqReportStyle(this);
  setAxisTitle(QwtPlot::xBottom, FreqAxisTitle(QStringLiteral("Real axis Re G [-]")));
  setAxisTitle(QwtPlot::yLeft, FreqAxisTitle(QStringLiteral("Imaginary axis Im G [-]")));
  auto* grid = new QwtPlotGrid();
  grid->setMajorPen(QColor(0xd8, 0xd8, 0xd8), 0.0, Qt::DashLine);
  grid->attach(this);
  auto* legend = new QwtLegend();
  QFont legend_font;
  legend_font.setPointSizeF(8.5);
  legend->setFont(legend_font);
  insertLegend(legend, QwtPlot::BottomLegend);
  zoomer_ = InstallFreqNavigation(this);
  cursor_ = new FreqCursor(canvas(), [this](const QPointF& p) { return cursorReadout(p); });
  // Equal scales: the x axis leads, y follows the canvas' aspect ratio.
  rescaler_ = new QwtPlotRescaler(canvas(), QwtPlot::xBottom, QwtPlotRescaler::Fitting);
  rescaler_->setAspectRatio(QwtPlot::yLeft, 1.0);
  rescaler_->setAspectRatio(QwtPlot::yRight, 0.0);
  rescaler_->setAspectRatio(QwtPlot::xTop, 0.0);
  // Expand around the centre (the default, ExpandUp, would keep the lower bound and hide Im < 0).
  for (int axis = 0; axis < QwtPlot::axisCnt; ++axis) {
    rescaler_->setExpandingDirection(axis, QwtPlotRescaler::ExpandBoth);
  }
  rebuild();
}

NyquistPlot::~NyquistPlot() = default;

void NyquistPlot::addResponse(const linear::FrequencyResponse& response, const QString& label) {
  const size_t n = response.w_rad_s.size();
  if (response.mag_dB.size() != n || response.phase_deg.size() != n || response.response.size() != n) {
    throw std::invalid_argument("NyquistPlot::addResponse: response '" + response.input_name + "' -> '" +
                                response.output_name + "' has vectors of different lengths");
  }
  Entry e;
  e.response = response;
  e.label = label.isEmpty() ? DefaultResponseLabel(response) : label;
  entries_.append(e);
  rebuild();
}

void NyquistPlot::setMargins(const linear::Margins& margins, int response_index) {
  margins_ = margins;
  margins_index_ = response_index;
  rebuild();
}

void NyquistPlot::clearMargins() {
  margins_.reset();
  rebuild();
}

void NyquistPlot::clear() {
  entries_.clear();
  margins_.reset();
  rebuild();
}

void NyquistPlot::setFigureTitle(const QString& title) {
  title_ = title;
  rebuild();
}

void NyquistPlot::setViewRadius(double radius) {
  if (radius > 0.0) view_radius_ = radius;
  rebuild();
}

QwtPlotCurve* NyquistPlot::responseCurve(int index) const {
  return index >= 0 && index < entries_.size() ? entries_[index].curve : nullptr;
}
QwtPlotCurve* NyquistPlot::mirrorCurve(int index) const {
  return index >= 0 && index < entries_.size() ? entries_[index].mirror : nullptr;
}
NyquistArrows* NyquistPlot::arrows(int index) const {
  return index >= 0 && index < entries_.size() ? entries_[index].arrows : nullptr;
}

void NyquistPlot::addItem(QwtPlotItem* item) {
  item->attach(this);
  items_.append(item);
}

QString NyquistPlot::cursorReadout(const QPointF& pos) const {
  // Nearest w > 0 sample on screen.
  const QwtScaleMap x_map = canvasMap(QwtPlot::xBottom), y_map = canvasMap(QwtPlot::yLeft);
  const Entry* best_entry = nullptr;
  size_t best_i = 0;
  double best_d = HUGE_VAL;
  for (const Entry& e : entries_) {
    for (size_t i = 0; i < e.response.response.size(); ++i) {
      if (!Plottable(e.response, i)) continue;
      const double dx = x_map.transform(e.response.response[i].real()) - x_map.transform(pos.x());
      const double dy = y_map.transform(e.response.response[i].imag()) - y_map.transform(pos.y());
      if (std::hypot(dx, dy) < best_d) {
        best_d = std::hypot(dx, dy);
        best_entry = &e;
        best_i = i;
      }
    }
  }
  if (best_entry == nullptr) return QString();
  const linear::FrequencyResponse& r = best_entry->response;
  return FormatFreqSample(entries_.size() > 1 ? best_entry->label : QString(), r.w_rad_s[best_i],
                          r.mag_dB[best_i], r.phase_deg[best_i]);
}

void NyquistPlot::rebuild() {
  for (QwtPlotItem* item : items_) {
    item->detach();
    delete item;
  }
  items_.clear();

  // The view: the unit circle, the -1 point and the samples within the view radius.
  double x_lo = -1.2, x_hi = 1.2, y_lo = -1.2, y_hi = 1.2;
  for (int k = 0; k < entries_.size(); ++k) {
    Entry& e = entries_[k];
    QVector<QPointF> points, mirror;
    for (size_t i = 0; i < e.response.response.size(); ++i) {
      if (!Plottable(e.response, i)) continue;
      const QPointF p(e.response.response[i].real(), e.response.response[i].imag());
      points.append(p);
      mirror.append(QPointF(p.x(), -p.y()));
      if (std::hypot(p.x(), p.y()) <= view_radius_) {
        x_lo = std::min(x_lo, p.x());
        x_hi = std::max(x_hi, p.x());
        y_lo = std::min({y_lo, p.y(), -p.y()});
        y_hi = std::max({y_hi, p.y(), -p.y()});
      }
    }
    const QColor color = FreqSeriesColor(k);
    e.curve = MakeDataCurve(e.label + QStringLiteral(" (ω > 0)"), points, color, 1.5);
    e.mirror = MakeDataCurve(e.label + QStringLiteral(" (ω < 0)"), mirror, color.lighter(130), 1.0, true);
    e.mirror->setItemAttribute(QwtPlotItem::Legend, false);
    e.mirror->setItemAttribute(QwtPlotItem::AutoScale, false);
    e.curve->setItemAttribute(QwtPlotItem::AutoScale, false);
    e.mirror->setZ(e.curve->z() - 1.0);
    e.arrows = new NyquistArrows(NyquistArrows::PlaceAlong(points, 4, view_radius_), color);
    addItem(e.curve);
    addItem(e.mirror);
    addItem(e.arrows);
  }

  QVector<QPointF> circle;
  for (int i = 0; i <= 360; ++i) circle.append(QPointF(std::cos(i * kRadPerDeg), std::sin(i * kRadPerDeg)));
  addItem(MakeSegment(circle, kCircleColor, 1.0, Qt::DotLine, QStringLiteral("unit circle")));
  addItem(MakeReferenceLine(Qt::Horizontal, 0.0, QColor(0x70, 0x70, 0x70)));
  addItem(MakeReferenceLine(Qt::Vertical, 0.0, QColor(0x70, 0x70, 0x70)));
  auto* critical = new QwtPlotMarker();
  critical->setValue(-1.0, 0.0);
  critical->setSymbol(new QwtSymbol(QwtSymbol::Cross, QBrush(), QPen(kCriticalColor, 2.0), QSize(13, 13)));
  QwtText critical_label(QStringLiteral("−1"));
  critical_label.setColor(kCriticalColor);
  critical->setLabel(critical_label);
  critical->setLabelAlignment(Qt::AlignLeft | Qt::AlignTop);
  critical->setZ(35.0);
  addItem(critical);
  drawMarginMarks();

  QString title = title_.toHtmlEscaped();
  if (margins_) {
    if (!title.isEmpty()) title += QStringLiteral("<br>");
    title += QStringLiteral("<span style=\"font-weight:normal; font-size:9pt\">%1</span>")
                 .arg(FormatMarginSummary(*margins_).toHtmlEscaped());
  }
  QwtText title_text = this->title();
  title_text.setText(title, QwtText::RichText);
  // The margin summary wraps in narrow plots and exports instead of being cut off.
  title_text.setRenderFlags(Qt::AlignHCenter | Qt::AlignTop | Qt::TextWordWrap);
  setTitle(title_text);

  const double pad_x = 0.05 * (x_hi - x_lo), pad_y = 0.05 * (y_hi - y_lo);
  setAxisScale(QwtPlot::xBottom, x_lo - pad_x, x_hi + pad_x);
  setAxisScale(QwtPlot::yLeft, y_lo - pad_y, y_hi + pad_y);
  rescaler_->setIntervalHint(QwtPlot::xBottom, QwtInterval(x_lo - pad_x, x_hi + pad_x));
  rescaler_->rescale();
  ResetFreqZoomBase(this, zoomer_);
}

void NyquistPlot::drawMarginMarks() {
  marks_.clear();
  margin_points_.clear();
  if (!margins_) return;
  const linear::FrequencyResponse empty;
  const linear::FrequencyResponse& loop =
      margins_index_ >= 0 && margins_index_ < entries_.size() ? entries_[margins_index_].response : empty;
  marks_ = MakeFreqMarginMarks(*margins_, loop);
  for (const FreqMarginMark& m : marks_) {
    const QColor color = m.headline ? kMarginColor : QColor(0x90, 0x90, 0x90);
    if (m.kind == FreqMarginMark::Kind::kGainCrossover) {
      // PM: the arc of the unit circle from the critical direction to the crossing.
      QVector<QPointF> arc;
      const int steps = std::max(2, static_cast<int>(std::abs(m.margin)));
      for (int i = 0; i <= steps; ++i) {
        const double a = (m.critical_phase_deg + (m.phase_deg - m.critical_phase_deg) * i / steps) * kRadPerDeg;
        arc.append(QPointF(std::cos(a), std::sin(a)));
      }
      addItem(MakeSegment(arc, color, 2.0));
      const QPointF p = arc.back();
      margin_points_.append(p);
      addItem(MakePointMark(p, QwtSymbol::Ellipse, color, 7.0,
                            m.headline ? QStringLiteral("PM %1°").arg(FormatFreqValue(m.margin)) : QString(),
                            Qt::AlignLeft | Qt::AlignBottom));
    } else {
      // GM: L(j w_pc) = -|L| on the real axis; the segment to -1 is the gain that is left.
      const QPointF p(-std::pow(10.0, m.mag_dB / 20.0), 0.0);
      margin_points_.append(p);
      addItem(MakeSegment({p, QPointF(-1.0, 0.0)}, color, 2.0));
      addItem(MakePointMark(p, QwtSymbol::Rect, color, 7.0,
                            m.headline ? QStringLiteral("GM %1 dB").arg(FormatFreqValue(m.margin)) : QString(),
                            Qt::AlignRight | Qt::AlignTop));
    }
  }
}

void NyquistPlot::resetZoom() { zoomer_->zoom(0); }

bool NyquistPlot::exportFigure(const QString& path, QSizeF size_mm, int dpi, QString* error) {
  return ExportPlot(this, path, size_mm, dpi, error);
}

bool NyquistPlot::exportCsv(const QString& path, QString* error, int index) const {
  if (index < 0 || index >= entries_.size()) {
    if (error != nullptr) *error = QStringLiteral("no response %1 to export").arg(index);
    return false;
  }
  return WriteFreqResponseCsv(entries_[index].response, path, error);
}

}  // namespace flexdyn::widgets
