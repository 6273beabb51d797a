#include "widgets/analysis/nichols_plot.h"

#include <QFont>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_zoomer.h>
#include <qwt_scale_map.h>

#include "widgets/analysis/freq_csv.h"
#include "widgets/analysis/freq_cursor.h"
#include "widgets/analysis/freq_navigation.h"
#include "widgets/analysis/freq_plot_items.h"
#include "widgets/analysis/freq_plot_style.h"
#include "widgets/analysis/nichols_grid.h"
#include "widgets/plot_export.h"

namespace flexdyn::widgets {
namespace {

const QColor kMColor(0xb0, 0xb0, 0xb0);
const QColor kNColor(0xd0, 0xd0, 0xd0);
const QColor kCriticalColor(0xd6, 0x27, 0x28);
const QColor kMarginColor(0x20, 0x20, 0x20);

bool Plottable(const linear::FrequencyResponse& r, size_t i) {
  return std::isfinite(r.mag_dB[i]) && std::isfinite(r.phase_deg[i]);
}

}  // namespace

NicholsPlot::NicholsPlot(QWidget* parent) : QwtPlot(parent) {
  ApplyFreqReportStyle(this);
  setAxisScaleEngine(QwtPlot::xBottom, new PhaseScaleEngine());
  setAxisTitle(QwtPlot::xBottom, FreqAxisTitle(QStringLiteral("Open-loop phase ∠L [deg]")));
  setAxisTitle(QwtPlot::yLeft, FreqAxisTitle(QStringLiteral("Open-loop gain |L| [dB]")));
  auto* grid = new QwtPlotGrid();
  grid->setMajorPen(QColor(0xe0, 0xe0, 0xe0), 0.0, Qt::DotLine);
  grid->attach(this);
  auto* legend = new QwtLegend();
  QFont legend_font;
  legend_font.setPointSizeF(8.5);
  legend->setFont(legend_font);
  insertLegend(legend, QwtPlot::BottomLegend);
  m_levels_dB_ = DefaultNicholsMLevels_dB();
  n_levels_deg_ = DefaultNicholsNLevels_deg();
  zoomer_ = InstallFreqNavigation(this);
  cursor_ = new FreqCursor(canvas(), [this](const QPointF& p) { return cursorReadout(p); });
  rebuild();
}

NicholsPlot::~NicholsPlot() = default;

void NicholsPlot::addResponse(const linear::FrequencyResponse& response, const QString& label) {
  const size_t n = response.w_rad_s.size();
  if (response.mag_dB.size() != n || response.phase_deg.size() != n || response.response.size() != n) {
    throw std::invalid_argument("NicholsPlot::addResponse: response '" + response.input_name + "' -> '" +
                                response.output_name + "' has vectors of different lengths");
  }
  entries_.append({response, label.isEmpty() ? DefaultResponseLabel(response) : label, nullptr});
  rebuild();
}

void NicholsPlot::setMargins(const linear::Margins& margins, int response_index) {
  margins_ = margins;
  margins_index_ = response_index;
  rebuild();
}

void NicholsPlot::clearMargins() {
  margins_.reset();
  rebuild();
}

void NicholsPlot::clear() {
  entries_.clear();
  margins_.reset();
  rebuild();
}

void NicholsPlot::setFigureTitle(const QString& title) {
  title_ = title;
  rebuild();
}

void NicholsPlot::setGridLevels(const QVector<double>& M_dB, const QVector<double>& N_deg) {
  m_levels_dB_ = M_dB;
  n_levels_deg_ = N_deg;
  rebuild();
}

QwtPlotCurve* NicholsPlot::responseCurve(int index) const {
  return index >= 0 && index < entries_.size() ? entries_[index].curve : nullptr;
}

void NicholsPlot::addItem(QwtPlotItem* item) {
  item->attach(this);
  items_.append(item);
}

QString NicholsPlot::cursorReadout(const QPointF& pos) const {
  // The sample nearest to the cursor on screen (pixels, so both axes weigh the same).
  const QwtScaleMap x_map = canvasMap(QwtPlot::xBottom), y_map = canvasMap(QwtPlot::yLeft);
  const QPointF cursor(x_map.transform(pos.x()), y_map.transform(pos.y()));
  const Entry* best_entry = nullptr;
  size_t best_i = 0;
  double best_d = HUGE_VAL;
  for (const Entry& e : entries_) {
    for (size_t i = 0; i < e.response.w_rad_s.size(); ++i) {
      if (!Plottable(e.response, i)) continue;
      const QPointF p(x_map.transform(e.response.phase_deg[i]), y_map.transform(e.response.mag_dB[i]));
      const double d = std::hypot(p.x() - cursor.x(), p.y() - cursor.y());
      if (d < best_d) {
        best_d = d;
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

void NicholsPlot::rebuild() {
  for (QwtPlotItem* item : items_) {
    item->detach();
    delete item;
  }
  items_.clear();
  m_curves_.clear();
  critical_phases_deg_.clear();

  double phase_lo = HUGE_VAL, phase_hi = -HUGE_VAL, gain_lo = HUGE_VAL, gain_hi = -HUGE_VAL;
  for (int k = 0; k < entries_.size(); ++k) {
    Entry& e = entries_[k];
    QVector<QPointF> points;
    for (size_t i = 0; i < e.response.w_rad_s.size(); ++i) {
      if (!Plottable(e.response, i)) continue;
      points.append(QPointF(e.response.phase_deg[i], e.response.mag_dB[i]));
      phase_lo = std::min(phase_lo, e.response.phase_deg[i]);
      phase_hi = std::max(phase_hi, e.response.phase_deg[i]);
      gain_lo = std::min(gain_lo, e.response.mag_dB[i]);
      gain_hi = std::max(gain_hi, e.response.mag_dB[i]);
    }
    e.curve = MakeDataCurve(e.label, points, FreqSeriesColor(k), 1.5);
    addItem(e.curve);
  }
  if (!(phase_lo <= phase_hi)) {
    phase_lo = -360.0, phase_hi = 0.0, gain_lo = -40.0, gain_hi = 40.0;
  }
  // The view always shows the nearest critical point and 0 dB.
  const double critical_near = -180.0 + 360.0 * std::round((0.5 * (phase_lo + phase_hi) + 180.0) / 360.0);
  phase_lo = std::min(phase_lo, critical_near - 45.0);
  phase_hi = std::max(phase_hi, critical_near + 45.0);
  gain_lo = std::min(gain_lo, -20.0);
  gain_hi = std::max(gain_hi, 20.0);
  drawChartGrid(phase_lo, phase_hi);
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

  double x1 = phase_lo, x2 = phase_hi, step = 0.0;
  axisScaleEngine(QwtPlot::xBottom)->autoScale(axisMaxMajor(QwtPlot::xBottom), x1, x2, step);
  setAxisScale(QwtPlot::xBottom, x1, x2, step);
  double y1 = gain_lo, y2 = gain_hi;
  axisScaleEngine(QwtPlot::yLeft)->autoScale(axisMaxMajor(QwtPlot::yLeft), y1, y2, step);
  setAxisScale(QwtPlot::yLeft, y1, y2);
  ResetFreqZoomBase(this, zoomer_);
}

void NicholsPlot::drawChartGrid(double phase_lo_deg, double phase_hi_deg) {
  // The grid is computed for (-360, 0] and repeated every 360 deg across the view.
  const int k_lo = static_cast<int>(std::floor(phase_lo_deg / 360.0)) - 0;
  const int k_hi = static_cast<int>(std::ceil(phase_hi_deg / 360.0)) + 1;
  QFont label_font;
  label_font.setPointSizeF(7.0);
  for (int k = k_lo; k <= k_hi && k - k_lo < 12; ++k) {
    const double shift = 360.0 * k;
    const double critical = -180.0 + shift;
    if (critical >= phase_lo_deg - 1e-9 && critical <= phase_hi_deg + 1e-9) {
      critical_phases_deg_.append(critical);
      auto* mark = new QwtPlotMarker();
      mark->setValue(critical, 0.0);
      mark->setSymbol(new QwtSymbol(QwtSymbol::Cross, QBrush(), QPen(kCriticalColor, 2.0), QSize(13, 13)));
      mark->setZ(35.0);
      addItem(mark);
    }
    if (shift - 360.0 > phase_hi_deg || shift < phase_lo_deg) continue;  // window (shift-360, shift]
    const auto draw = [&](const NicholsGridLocus& locus, const QColor& color, Qt::PenStyle style,
                          const QString& label, bool is_m) {
      for (const QVector<QPointF>& segment : locus.segments) {
        QVector<QPointF> shifted = segment;
        for (QPointF& p : shifted) p.rx() += shift;
        QwtPlotCurve* c = MakeSegment(shifted, color, 0.8, style, label);
        c->setZ(5.0);
        addItem(c);
        if (is_m) m_curves_.append(c);
      }
      // Loci closer than 20 deg to the axis crowd at the chart's edges: drawn, not labelled.
      if (!is_m && std::abs(locus.value) < 20.0) return;
      auto* text = new QwtPlotMarker();
      text->setValue(locus.label_point + QPointF(shift, 0.0));
      QwtText t(label);
      t.setFont(label_font);
      t.setColor(color.darker(160));
      text->setLabel(t);
      text->setLabelAlignment(Qt::AlignCenter);
      text->setZ(6.0);
      addItem(text);
    };
    for (const double m : m_levels_dB_) {
      draw(CalcNicholsMLocus(m), kMColor, Qt::SolidLine, QStringLiteral("%1 dB").arg(FormatFreqValue(m)), true);
    }
    for (const double n : n_levels_deg_) {
      draw(CalcNicholsNLocus(n), kNColor, Qt::DashLine, QStringLiteral("%1°").arg(FormatFreqValue(n)), false);
    }
  }
}

void NicholsPlot::drawMarginMarks() {
  marks_.clear();
  if (!margins_) return;
  const linear::FrequencyResponse empty;
  const linear::FrequencyResponse& loop =
      margins_index_ >= 0 && margins_index_ < entries_.size() ? entries_[margins_index_].response : empty;
  marks_ = MakeFreqMarginMarks(*margins_, loop);
  for (const FreqMarginMark& m : marks_) {
    const QColor color = m.headline ? kMarginColor : QColor(0x90, 0x90, 0x90);
    if (m.kind == FreqMarginMark::Kind::kGainCrossover) {
      // PM: along 0 dB from the critical point to the crossing.
      addItem(MakeSegment({QPointF(m.critical_phase_deg, 0.0), QPointF(m.phase_deg, 0.0)}, color, 2.0));
      addItem(MakePointMark(QPointF(m.phase_deg, 0.0), QwtSymbol::Ellipse, color, 7.0,
                            m.headline ? QStringLiteral("PM %1°").arg(FormatFreqValue(m.margin)) : QString(),
                            Qt::AlignRight | Qt::AlignTop));
    } else {
      // GM: along the critical phase from the crossing to 0 dB.
      addItem(MakeSegment({QPointF(m.phase_deg, m.mag_dB), QPointF(m.phase_deg, 0.0)}, color, 2.0));
      addItem(MakePointMark(QPointF(m.phase_deg, m.mag_dB), QwtSymbol::Rect, color, 7.0,
                            m.headline ? QStringLiteral("GM %1 dB").arg(FormatFreqValue(m.margin)) : QString(),
                            Qt::AlignLeft | Qt::AlignBottom));
    }
  }
}

void NicholsPlot::resetZoom() { zoomer_->zoom(0); }

bool NicholsPlot::exportFigure(const QString& path, QSizeF size_mm, int dpi, QString* error) {
  return ExportPlot(this, path, size_mm, dpi, error);
}

bool NicholsPlot::exportCsv(const QString& path, QString* error, int index) const {
  if (index < 0 || index >= entries_.size()) {
    if (error != nullptr) *error = QStringLiteral("no response %1 to export").arg(index);
    return false;
  }
  return WriteFreqResponseCsv(entries_[index].response, path, error);
}

}  // namespace flexdyn::widgets
