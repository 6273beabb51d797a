#include "widgets/analysis/bode_plot.h"

#include <QFont>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_zoomer.h>
#include <qwt_scale_engine.h>
#include <qwt_scale_widget.h>

#include "widgets/analysis/freq_csv.h"
#include "widgets/analysis/freq_cursor.h"
#include "widgets/analysis/freq_navigation.h"
#include "widgets/analysis/freq_plot_items.h"
#include "widgets/plot_export.h"

namespace flexdyn::widgets {
namespace {

const QColor kMarginColor(0x20, 0x20, 0x20);
const QColor kLevelColor(0x70, 0x70, 0x70);

QwtPlot* MakePanel(QWidget* parent, const QString& y_title) {
  auto* plot = new QwtPlot(parent);
  ApplyFreqReportStyle(plot);
  plot->setAxisScaleEngine(QwtPlot::xBottom, new QwtLogScaleEngine());
  plot->setAxisTitle(QwtPlot::yLeft, FreqAxisTitle(y_title));
  auto* grid = new QwtPlotGrid();
  grid->setMajorPen(QColor(0xc8, 0xc8, 0xc8), 0.0, Qt::DashLine);
  grid->setMinorPen(QColor(0xe6, 0xe6, 0xe6), 0.0, Qt::DotLine);
  grid->enableXMin(true);  // decades and their 2..9 subdivisions, as on Bode paper
  grid->enableYMin(false);
  grid->attach(plot);
  return plot;
}

bool Plottable(const linear::FrequencyResponse& r, size_t i) {
  return r.w_rad_s[i] > 0.0 && std::isfinite(r.w_rad_s[i]) && std::isfinite(r.mag_dB[i]) &&
         std::isfinite(r.phase_deg[i]);
}

// Index of the plottable sample nearest in log w to w_rad_s, or -1.
int NearestSample(const linear::FrequencyResponse& r, double w_rad_s) {
  int best = -1;
  double best_distance = HUGE_VAL;
  for (size_t i = 0; i < r.w_rad_s.size(); ++i) {
    if (!Plottable(r, i)) continue;
    const double d = std::abs(std::log(r.w_rad_s[i] / w_rad_s));
    if (d < best_distance) {
      best_distance = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

}  // namespace

BodePlot::BodePlot(QWidget* parent) : QWidget(parent) {
  mag_plot_ = MakePanel(this, QStringLiteral("Magnitude |G| [dB]"));
  phase_plot_ = MakePanel(this, QStringLiteral("Phase ∠G [deg]"));
  phase_plot_->setAxisScaleEngine(QwtPlot::yLeft, new PhaseScaleEngine());
  auto* legend = new QwtLegend();
  QFont legend_font;
  legend_font.setPointSizeF(8.5);
  legend->setFont(legend_font);
  legend->setMaxColumns(2);
  mag_plot_->insertLegend(legend, QwtPlot::BottomLegend);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(mag_plot_, 1);
  layout->addWidget(phase_plot_, 1);
  QPalette pal = palette();
  pal.setColor(QPalette::Window, Qt::white);
  setPalette(pal);
  setAutoFillBackground(true);

  mag_zoomer_ = InstallFreqNavigation(mag_plot_);
  phase_zoomer_ = InstallFreqNavigation(phase_plot_);
  mag_cursor_ = new FreqCursor(mag_plot_->canvas(), [this](const QPointF& p) { return cursorReadout(p.x()); });
  phase_cursor_ = new FreqCursor(phase_plot_->canvas(), [this](const QPointF& p) { return cursorReadout(p.x()); });
  linkFrequencyAxis(mag_plot_, phase_plot_);
  linkFrequencyAxis(phase_plot_, mag_plot_);
  setFrequencyUnit(FrequencyUnit::kRadPerSecond);
}

// Items are owned and deleted by the QwtPlots' item dictionaries.
BodePlot::~BodePlot() = default;

void BodePlot::linkFrequencyAxis(QwtPlot* from, QwtPlot* to) {
  connect(from->axisWidget(QwtPlot::xBottom), &QwtScaleWidget::scaleDivChanged, this, [this, from, to]() {
    if (linking_) return;
    const QwtInterval a = from->axisScaleDiv(QwtPlot::xBottom).interval();
    const QwtInterval b = to->axisScaleDiv(QwtPlot::xBottom).interval();
    if (a == b) return;
    linking_ = true;
    to->setAxisScale(QwtPlot::xBottom, a.minValue(), a.maxValue());
    to->replot();
    linking_ = false;
  });
}

void BodePlot::addResponse(const linear::FrequencyResponse& response, const QString& label) {
  const size_t n = response.w_rad_s.size();
  if (response.mag_dB.size() != n || response.phase_deg.size() != n || response.response.size() != n) {
    throw std::invalid_argument("BodePlot::addResponse: response '" + response.input_name + "' -> '" +
                                response.output_name + "' has vectors of different lengths");
  }
  Entry e;
  e.response = response;
  e.label = label.isEmpty() ? DefaultResponseLabel(response) : label;
  e.readouts = CalcFreqReadouts(response);
  entries_.append(e);
  rebuild();
}

void BodePlot::setMargins(const linear::Margins& margins, int response_index) {
  margins_ = margins;
  margins_index_ = response_index;
  rebuild();
}

void BodePlot::clearMargins() {
  margins_.reset();
  rebuild();
}

void BodePlot::clear() {
  peak_labels_.clear();
  entries_.clear();
  margins_.reset();
  rebuild();
}

void BodePlot::setTitle(const QString& title) {
  title_ = title;
  rebuild();
}

void BodePlot::setFrequencyUnit(FrequencyUnit unit) {
  unit_ = unit;
  phase_plot_->setAxisTitle(QwtPlot::xBottom, FreqAxisTitle(FrequencyAxisTitle(unit)));
  rebuild();
}

void BodePlot::setReadoutsVisible(bool visible) {
  readouts_visible_ = visible;
  rebuild();
}

QwtPlotCurve* BodePlot::magnitudeCurve(int index) const {
  return index >= 0 && index < entries_.size() ? entries_[index].mag_curve : nullptr;
}

QwtPlotCurve* BodePlot::phaseCurve(int index) const {
  return index >= 0 && index < entries_.size() ? entries_[index].phase_curve : nullptr;
}

QString BodePlot::cursorReadout(double x) const {
  const double w_rad_s = unit_ == FrequencyUnit::kHertz ? x * 2.0 * M_PI : x;
  if (!(w_rad_s > 0.0)) return QString();
  QStringList lines;
  for (const Entry& e : entries_) {
    const int i = NearestSample(e.response, w_rad_s);
    if (i < 0) continue;
    lines << FormatFreqSample(entries_.size() > 1 ? e.label : QString(), e.response.w_rad_s[i],
                              e.response.mag_dB[i], e.response.phase_deg[i]);
  }
  return lines.join(QLatin1Char('\n'));
}

void BodePlot::clearItems() {
  for (QwtPlotItem* item : items_) {
    item->detach();
    delete item;
  }
  items_.clear();
  for (Entry& e : entries_) e.mag_curve = e.phase_curve = nullptr;
}

void BodePlot::addItem(QwtPlot* plot, QwtPlotItem* item) {
  item->attach(plot);
  items_.append(item);
}

void BodePlot::setPeakLabels(const QVector<QPair<double, QString>>& w_rad_s_and_text) {
  peak_labels_ = w_rad_s_and_text;
  rebuild();
}

void BodePlot::drawPeakLabels() {
  if (entries_.isEmpty()) return;
  const linear::FrequencyResponse& r = entries_.front().response;
  // Decluttered: a label within 0.25 decade of the last one drawn is left out, and successive
  // labels alternate above and below the curve.
  double last_drawn_w = 0.0;
  bool above = true;
  for (const auto& [w, text] : peak_labels_) {
    if (last_drawn_w > 0.0 && std::abs(std::log10(w / last_drawn_w)) < 0.25) continue;
    // The curve's magnitude at w (linear in log w between the samples around it).
    const auto it = std::lower_bound(r.w_rad_s.begin(), r.w_rad_s.end(), w);
    if (it == r.w_rad_s.begin() || it == r.w_rad_s.end()) continue;
    const size_t i = static_cast<size_t>(it - r.w_rad_s.begin());
    const double f = std::log(w / r.w_rad_s[i - 1]) / std::log(r.w_rad_s[i] / r.w_rad_s[i - 1]);
    const double mag_dB = r.mag_dB[i - 1] + f * (r.mag_dB[i] - r.mag_dB[i - 1]);
    auto* marker = new QwtPlotMarker(text);
    marker->setValue(axisX(w), mag_dB);
    QwtText label(text);
    QFont font = label.font();
    font.setPointSizeF(7.5);
    label.setFont(font);
    label.setColor(QColor(60, 60, 60));
    marker->setLabel(label);
    marker->setLabelAlignment((above ? Qt::AlignTop : Qt::AlignBottom) | Qt::AlignHCenter);
    addItem(mag_plot_, marker);
    last_drawn_w = w;
    above = !above;
  }
}

void BodePlot::rebuild() {
  clearItems();
  double x_min = HUGE_VAL, x_max = -HUGE_VAL, phase_min = HUGE_VAL, phase_max = -HUGE_VAL;
  for (int k = 0; k < entries_.size(); ++k) {
    Entry& e = entries_[k];
    QVector<QPointF> mag, phase;
    for (size_t i = 0; i < e.response.w_rad_s.size(); ++i) {
      if (!Plottable(e.response, i)) continue;
      const double x = axisX(e.response.w_rad_s[i]);
      mag.append(QPointF(x, e.response.mag_dB[i]));
      phase.append(QPointF(x, e.response.phase_deg[i]));
      x_min = std::min(x_min, x);
      x_max = std::max(x_max, x);
      phase_min = std::min(phase_min, e.response.phase_deg[i]);
      phase_max = std::max(phase_max, e.response.phase_deg[i]);
    }
    QString legend = e.label;
    const FreqReadouts& r = e.readouts;
    if (readouts_visible_ && r.low_frequency_flat) {
      legend += QStringLiteral("  (BW %1 rad/s, Mr %2 dB at %3 rad/s)")
                    .arg(FormatFreqValue(r.bandwidth_rad_s), FormatFreqValue(r.resonance_peak_dB),
                         FormatFreqValue(r.peak_w_rad_s));
    }
    e.mag_curve = MakeDataCurve(legend, mag, FreqSeriesColor(k), 1.5);
    e.phase_curve = MakeDataCurve(legend, phase, FreqSeriesColor(k), 1.5);
    e.phase_curve->setItemAttribute(QwtPlotItem::Legend, false);  // one legend, under the magnitude
    addItem(mag_plot_, e.mag_curve);
    addItem(phase_plot_, e.phase_curve);
    if (readouts_visible_) drawReadouts(k);
  }

  addItem(mag_plot_, MakeReferenceLine(Qt::Horizontal, 0.0, kLevelColor));
  if (phase_min <= phase_max) drawCriticalPhaseLevels(phase_min, phase_max);
  drawMarginMarks();
  drawPeakLabels();

  // Title: the caller's title and the margin summary under it.
  QString title = title_.toHtmlEscaped();
  if (margins_) {
    if (!title.isEmpty()) title += QStringLiteral("<br>");
    title += QStringLiteral("<span style=\"font-weight:normal; font-size:9pt\">%1</span>")
                 .arg(FormatMarginSummary(*margins_).toHtmlEscaped());
  }
  QwtText title_text = mag_plot_->title();
  title_text.setText(title, QwtText::RichText);
  // The margin summary wraps in narrow plots and exports instead of being cut off.
  title_text.setRenderFlags(Qt::AlignHCenter | Qt::AlignTop | Qt::TextWordWrap);
  mag_plot_->setTitle(title_text);

  // The frequency axis spans exactly the data; the value axes autoscale.
  for (QwtPlot* plot : {mag_plot_, phase_plot_}) {
    if (x_min < x_max) {
      plot->setAxisScale(QwtPlot::xBottom, x_min, x_max);
    } else {
      plot->setAxisAutoScale(QwtPlot::xBottom, true);
    }
    plot->setAxisAutoScale(QwtPlot::yLeft, true);
  }
  ResetFreqZoomBase(mag_plot_, mag_zoomer_);
  ResetFreqZoomBase(phase_plot_, phase_zoomer_);
}

void BodePlot::drawReadouts(int index) {
  const FreqReadouts& r = entries_[index].readouts;
  if (!r.low_frequency_flat) return;
  const QColor color = FreqSeriesColor(index);
  if (std::isfinite(r.peak_w_rad_s) && r.resonance_peak_dB > 0.05) {
    addItem(mag_plot_, MakePointMark(QPointF(axisX(r.peak_w_rad_s), r.peak_dB), QwtSymbol::DTriangle,
                                     color, 8.0));
  }
  if (std::isfinite(r.bandwidth_rad_s)) {
    addItem(mag_plot_, MakePointMark(QPointF(axisX(r.bandwidth_rad_s), r.low_frequency_gain_dB - 10.0 * std::log10(2.0)),
                                     QwtSymbol::Diamond, color, 8.0));
  }
}

void BodePlot::drawCriticalPhaseLevels(double phase_min_deg, double phase_max_deg) {
  // Every -180 + k 360 deg level within (or next to) the plotted phase range.
  const int k_lo = static_cast<int>(std::floor((phase_min_deg + 180.0) / 360.0));
  const int k_hi = static_cast<int>(std::ceil((phase_max_deg + 180.0) / 360.0));
  for (int k = k_lo; k <= k_hi && k - k_lo < 20; ++k) {
    const double level = -180.0 + 360.0 * k;
    if (level < phase_min_deg - 45.0 || level > phase_max_deg + 45.0) continue;
    addItem(phase_plot_, MakeReferenceLine(Qt::Horizontal, level, kLevelColor));
  }
}

void BodePlot::drawMarginMarks() {
  marks_.clear();
  if (!margins_) return;
  const linear::FrequencyResponse empty;
  const linear::FrequencyResponse& loop =
      margins_index_ >= 0 && margins_index_ < entries_.size() ? entries_[margins_index_].response : empty;
  marks_ = MakeFreqMarginMarks(*margins_, loop);
  for (const FreqMarginMark& m : marks_) {
    const double x = axisX(m.w_rad_s);
    // Headline crossovers in black with labels; the others as light lines only.
    const QColor color = m.headline ? kMarginColor : QColor(0xa0, 0xa0, 0xa0);
    const double width = m.headline ? 2.0 : 1.0;
    addItem(mag_plot_, MakeReferenceLine(Qt::Vertical, x, color));
    addItem(phase_plot_, MakeReferenceLine(Qt::Vertical, x, color));
    if (m.kind == FreqMarginMark::Kind::kGainCrossover) {
      // PM: from the -180 level up (or down) to the phase at w_gc.
      addItem(phase_plot_, MakeSegment({QPointF(x, m.critical_phase_deg), QPointF(x, m.phase_deg)}, color, width));
      QString label;
      if (m.headline) {
        label = QStringLiteral("PM %1°\nDM %2 s").arg(FormatFreqValue(m.margin), FormatFreqValue(m.delay_margin_s));
      }
      addItem(phase_plot_, MakePointMark(QPointF(x, m.phase_deg), QwtSymbol::Ellipse, color, 7.0, label,
                                         Qt::AlignRight | Qt::AlignVCenter));
      addItem(mag_plot_, MakePointMark(QPointF(x, 0.0), QwtSymbol::Ellipse, color, 7.0));
    } else {
      // GM: from |L| at w_pc up (or down) to 0 dB.
      addItem(mag_plot_, MakeSegment({QPointF(x, m.mag_dB), QPointF(x, 0.0)}, color, width));
      const QString label = m.headline ? QStringLiteral("GM %1 dB").arg(FormatFreqValue(m.margin)) : QString();
      addItem(mag_plot_, MakePointMark(QPointF(x, m.mag_dB), QwtSymbol::Rect, color, 7.0, label,
                                       Qt::AlignRight | Qt::AlignBottom));
      addItem(phase_plot_, MakePointMark(QPointF(x, m.phase_deg), QwtSymbol::Rect, color, 7.0));
    }
  }
}

void BodePlot::resetZoom() {
  mag_zoomer_->zoom(0);
  phase_zoomer_->zoom(0);
}

bool BodePlot::exportFigure(const QString& path, QSizeF size_mm, int dpi, QString* error) {
  return ExportStackedPlots({mag_plot_, phase_plot_}, path, size_mm, dpi, error);
}

bool BodePlot::exportCsv(const QString& path, QString* error, int index) const {
  if (index < 0 || index >= entries_.size()) {
    if (error != nullptr) *error = QStringLiteral("no response %1 to export").arg(index);
    return false;
  }
  return WriteFreqResponseCsv(entries_[index].response, path, error);
}

}  // namespace flexdyn::widgets
