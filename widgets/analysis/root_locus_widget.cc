#include "widgets/analysis/root_locus_widget.h"

#include <QGridLayout>
#include <QHeaderView>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QSlider>
#include <QSplitter>
#include <QTableView>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "widgets/analysis/locus_drag_controller.h"
#include "widgets/analysis/locus_interpolation.h"
#include "widgets/analysis/pole_table_model.h"
#include "widgets/analysis/root_locus_csv.h"
#include "widgets/analysis/root_locus_plot.h"
#include "widgets/plot_export.h"
#include "widgets/time_history_plot.h"

namespace flexdyn::widgets {
namespace {

constexpr int kSliderSteps = 1000;
constexpr int kPauseBeforeExact_ms = 50;
constexpr double kSliderDecadesMax = 8.0;  // the slider spans at most this many decades below k_max

QString FormatGain(double k) { return QString::number(k, 'g', 6); }

}  // namespace

RootLocusWidget::RootLocusWidget(QWidget* parent) : QWidget(parent) {
  exact_gain_ = std::numeric_limits<double>::quiet_NaN();
  locus_plot_ = new RootLocusPlot();
  step_plot_ = new TimeHistoryPlot();
  step_plot_->setTitle(QStringLiteral("Closed-loop step response"));
  step_plot_->setAxisLabels(QStringLiteral("Time t [s]"), QStringLiteral("Output y"));
  step_plot_->setMinimumHeight(230);

  auto* plots = new QSplitter(Qt::Vertical);
  plots->addWidget(locus_plot_);
  plots->addWidget(step_plot_);
  plots->setStretchFactor(0, 3);
  plots->setStretchFactor(1, 1);

  auto* splitter = new QSplitter(Qt::Horizontal);
  splitter->addWidget(plots);
  splitter->addWidget(makeControls());
  splitter->setStretchFactor(0, 3);
  splitter->setStretchFactor(1, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(splitter);

  worker_ = new RootLocusWorker(this);
  connect(worker_, &RootLocusWorker::locusReady, this, &RootLocusWidget::onLocusReady);
  connect(worker_, &RootLocusWorker::closedLoopPolesReady, this, &RootLocusWidget::onClosedLoopPolesReady);
  connect(worker_, &RootLocusWorker::stepResponseReady, this, &RootLocusWidget::onStepResponseReady);

  drag_ = new LocusDragController(locus_plot_);
  pause_timer_ = new QTimer(this);
  pause_timer_->setSingleShot(true);
  pause_timer_->setInterval(kPauseBeforeExact_ms);
  connect(pause_timer_, &QTimer::timeout, this, &RootLocusWidget::requestExact);
  connect(drag_, &LocusDragController::dragMoved, this, [this](double k) {
    showGain(k, GainSource::kDrag);
    pause_timer_->start();  // exact poles once the mouse rests
  });
  connect(drag_, &LocusDragController::dragFinished, this, [this](double k) {
    pause_timer_->stop();
    showGain(k, GainSource::kDrag);
    requestExact();
  });
}

// The worker (a child) joins its threads before the widgets go away.
RootLocusWidget::~RootLocusWidget() {
  delete worker_;
  worker_ = nullptr;
}

QWidget* RootLocusWidget::makeControls() {
  auto* panel = new QWidget();
  auto* grid = new QGridLayout(panel);
  grid->addWidget(new QLabel(QStringLiteral("Gain k")), 0, 0);
  gain_edit_ = new QLineEdit();
  gain_edit_->setToolTip(QStringLiteral("Loop gain k of u = r - k y; Enter applies"));
  grid->addWidget(gain_edit_, 0, 1);
  gain_slider_ = new QSlider(Qt::Horizontal);
  gain_slider_->setRange(0, kSliderSteps);
  gain_slider_->setToolTip(QStringLiteral("Gain |k|, logarithmic"));
  grid->addWidget(gain_slider_, 1, 0, 1, 2);
  readout_label_ = new QLabel();
  readout_label_->setWordWrap(true);
  readout_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  readout_label_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  readout_label_->setMinimumHeight(3 * readout_label_->fontMetrics().lineSpacing() + 6);
  grid->addWidget(readout_label_, 2, 0, 1, 2);
  pole_table_ = new PoleTableModel(this);
  pole_view_ = new QTableView();
  pole_view_->setModel(pole_table_);
  pole_view_->verticalHeader()->setDefaultSectionSize(20);
  pole_view_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  pole_view_->horizontalHeader()->setStretchLastSection(true);
  panel->setMinimumWidth(400);
  pole_view_->setSelectionBehavior(QAbstractItemView::SelectRows);
  grid->addWidget(pole_view_, 3, 0, 1, 2);
  grid->setRowStretch(3, 1);
  // Design region: minimum damping, minimum natural frequency, maximum settling time (0 = off).
  auto* region = new QWidget();
  auto* region_row = new QHBoxLayout(region);
  region_row->setContentsMargins(0, 0, 0, 0);
  auto spin = [region_row](const QString& label, double max, const QString& suffix, const QString& tip) {
    auto* box = new QDoubleSpinBox();
    box->setRange(0.0, max);
    box->setDecimals(3);
    box->setSuffix(suffix);
    box->setSpecialValueText(QStringLiteral("off"));
    box->setToolTip(tip);
    region_row->addWidget(new QLabel(label));
    region_row->addWidget(box, 1);
    return box;
  };
  QDoubleSpinBox* min_zeta = spin(QStringLiteral("ζ ≥"), 1.0, QString(), QStringLiteral("Minimum damping ratio of every closed-loop pole"));
  min_zeta->setSingleStep(0.05);
  QDoubleSpinBox* min_wn = spin(QStringLiteral("ωn ≥"), 1e6, QStringLiteral(" rad/s"), QStringLiteral("Minimum natural frequency"));
  QDoubleSpinBox* max_ts = spin(QStringLiteral("Ts ≤"), 1e6, QStringLiteral(" s"), QStringLiteral("Maximum 2 % settling time: Re(s) ≤ −4/Ts"));
  grid->addWidget(region, 4, 0, 1, 2);
  auto apply_region = [this, min_zeta, min_wn, max_ts]() {
    PoleDesignSpec spec;
    spec.min_zeta = min_zeta->value();
    spec.min_wn_rad_s = min_wn->value();
    spec.max_settling_time_s = max_ts->value();
    setDesignSpec(spec);
  };
  for (QDoubleSpinBox* box : {min_zeta, min_wn, max_ts})
    connect(box, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, apply_region);
  pole_view_->setSelectionMode(QAbstractItemView::SingleSelection);
  pole_view_->setToolTip(tr("Select a closed-loop pole to animate its mode in the 3-D view"));
  connect(pole_view_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& current) {
            if (current.isValid()) emit closedLoopPoleSelected(current.row());
          });

  connect(gain_slider_, &QSlider::valueChanged, this, &RootLocusWidget::onSliderMoved);
  connect(gain_slider_, &QSlider::sliderReleased, this, &RootLocusWidget::requestExact);
  connect(gain_edit_, &QLineEdit::editingFinished, this, &RootLocusWidget::onGainEdited);
  return panel;
}

void RootLocusWidget::setLoop(const linear::StateSpace& loop, const linear::RootLocusOptions& options) {
  if (loop.num_inputs() != 1 || loop.num_outputs() != 1) {
    throw std::invalid_argument("RootLocusWidget::setLoop: the loop must have one input and one output (has " +
                                std::to_string(loop.num_inputs()) + " and " + std::to_string(loop.num_outputs()) + ")");
  }
  loop_ = std::make_shared<const linear::StateSpace>(loop);
  gain_sign_ = options.negative_gains ? -1.0 : 1.0;
  locus_.reset();
  step_.reset();
  drag_->setInterpolation(nullptr);
  locus_plot_->clearLocus();
  step_plot_->clearSeries();
  step_plot_->replot();
  pole_table_->setPoles(Eigen::VectorXcd());
  exact_generation_ = 0;
  readout_label_->setText(QStringLiteral("Computing the root locus (%1 states)...").arg(loop.num_states()));
  locus_generation_ = worker_->requestLocus(loop_, options);
}

void RootLocusWidget::cancelLocus() {
  worker_->cancelLocus();
  locus_generation_ = 0;
  readout_label_->setText(QStringLiteral("Root locus computation cancelled."));
}

bool RootLocusWidget::isLocusComputing() const { return locus_generation_ != 0 && !locus_; }

void RootLocusWidget::onLocusReady(std::shared_ptr<const LocusResult> result) {
  if (result->generation != locus_generation_) return;  // superseded or cancelled
  if (!result->locus) {
    readout_label_->setText(QStringLiteral("Root locus failed: %1").arg(result->error));
    emit computeFailed(result->error);
    return;
  }
  locus_ = std::move(result);
  drag_->setInterpolation(locus_->interpolation);
  locus_plot_->setLocus(*locus_->locus);
  const double k_hi = locus_->interpolation->maxAbsGain();
  const double k_lo = std::max(locus_->interpolation->minPositiveAbsGain(), k_hi * std::pow(10.0, -kSliderDecadesMax));
  slider_log_max_ = std::log10(k_hi);
  slider_log_min_ = std::min(std::log10(k_lo), slider_log_max_ - 1.0);
  double k = std::abs(gain_);
  if (!(k > 0.0)) k = (1.0 >= k_lo && 1.0 <= k_hi) ? 1.0 : std::sqrt(k_lo * k_hi);
  emit locusShown();
  showGain(gain_sign_ * k, GainSource::kProgram);
  requestExact();
}

void RootLocusWidget::setGain(double k) {
  if (!std::isfinite(k)) return;
  showGain(k, GainSource::kProgram);
  requestExact();
}

void RootLocusWidget::showGain(double k, GainSource source) {
  gain_ = k;
  updating_controls_ = true;
  if (source != GainSource::kSlider) gain_slider_->setValue(sliderPosition(std::abs(k)));
  if (source != GainSource::kEdit || gain_edit_->text().isEmpty()) gain_edit_->setText(FormatGain(k));
  gain_edit_->setStyleSheet(QString());
  updating_controls_ = false;
  if (locus_) {
    const Eigen::VectorXcd poles = locus_->interpolation->PolesAtGain(k);
    locus_plot_->setClosedLoopPoles(poles, false);
    pole_table_->setPoles(poles);
  }
  updateReadout();
  emit gainChanged(k);
}

void RootLocusWidget::requestExact() {
  if (!locus_ || !loop_) return;
  exact_generation_ = worker_->requestClosedLoop(loop_, gain_, locus_plot_->closedLoopPoles(),
                                                 step_duration_s_, step_samples_);
}

void RootLocusWidget::onClosedLoopPolesReady(std::shared_ptr<const ClosedLoopPolesResult> result) {
  if (result->generation != exact_generation_) return;  // the gain moved on since
  if (!result->error.isEmpty()) {
    readout_label_->setText(QStringLiteral("Closed-loop poles failed: %1").arg(result->error));
    emit computeFailed(result->error);
    return;
  }
  exact_gain_ = result->k;
  locus_plot_->setClosedLoopPoles(result->poles, true);
  pole_table_->setPoles(result->poles);
  updateReadout();
  emit exactPolesShown();
}

void RootLocusWidget::onStepResponseReady(std::shared_ptr<const StepResponseResult> result) {
  if (result->generation != exact_generation_) return;
  if (!result->error.isEmpty()) {
    step_plot_->clearSeries();
    step_plot_->replot();
    emit computeFailed(result->error);
    return;
  }
  step_ = std::move(result);
  const linear::TimeResponse& r = step_->response;
  QVector<double> t(static_cast<int>(r.t_s.size())), y(static_cast<int>(r.t_s.size()));
  for (int i = 0; i < t.size(); ++i) {
    t[i] = r.t_s[static_cast<size_t>(i)];
    y[i] = r.y(i, 0);
  }
  step_plot_->setSeries(t, {PlotSeries{QStringLiteral("y at k = %1").arg(FormatGain(step_->k)), y, false}});
  emit stepResponseShown();
}

void RootLocusWidget::onSliderMoved(int position) {
  if (updating_controls_) return;
  showGain(gain_sign_ * sliderGain(position), GainSource::kSlider);
  pause_timer_->start();  // keyboard steps and drags of the slider: exact after a pause
}

void RootLocusWidget::onGainEdited() {
  bool ok = false;
  const double k = QLocale::c().toDouble(gain_edit_->text().trimmed(), &ok);
  if (!ok || !std::isfinite(k)) {
    gain_edit_->setStyleSheet(QStringLiteral("color: #c00000"));
    return;
  }
  if (k == gain_) return;
  showGain(k, GainSource::kEdit);
  requestExact();
}

double RootLocusWidget::sliderGainAt(int position) const { return gain_sign_ * sliderGain(position); }

int RootLocusWidget::sliderPosition(double abs_k) const {
  if (!(abs_k > 0.0)) return 0;
  const double f = (std::log10(abs_k) - slider_log_min_) / (slider_log_max_ - slider_log_min_);
  return static_cast<int>(std::lround(std::clamp(f, 0.0, 1.0) * kSliderSteps));
}

double RootLocusWidget::sliderGain(int position) const {
  const double f = static_cast<double>(position) / kSliderSteps;
  return std::pow(10.0, slider_log_min_ + f * (slider_log_max_ - slider_log_min_));
}

void RootLocusWidget::setDesignSpec(const PoleDesignSpec& spec) {
  design_spec_ = spec;
  locus_plot_->setDesignSpec(spec);
  pole_table_->setDesignSpec(spec);
  updateReadout();
}

bool RootLocusWidget::closedLoopMeetsDesignSpec() const {
  return CountPolesOutside(locus_plot_->closedLoopPoles(), design_spec_) == 0;
}

void RootLocusWidget::updateReadout() {
  if (!locus_) return;
  const Eigen::VectorXcd& poles = locus_plot_->closedLoopPoles();
  int unstable = 0;
  for (Eigen::Index i = 0; i < poles.size(); ++i) unstable += poles(i).real() > 0.0 ? 1 : 0;
  QString text = QStringLiteral("k = %1 (%2)\n").arg(FormatGain(gain_),
      locus_plot_->closedLoopPolesExact() ? QStringLiteral("exact poles") : QStringLiteral("interpolated poles"));
  text += unstable == 0 ? QStringLiteral("Closed loop stable")
                        : QStringLiteral("Closed loop UNSTABLE: %1 poles in Re(s) > 0").arg(unstable);
  if (design_spec_.isActive()) {
    const int outside = CountPolesOutside(poles, design_spec_);
    text += outside == 0 ? QStringLiteral("\nAll poles meet the design region")
                         : QStringLiteral("\n%1 poles outside the design region").arg(outside);
  }
  readout_label_->setText(text);
}

void RootLocusWidget::setStepResponseDuration(double t_final_s, int num_samples) {
  step_duration_s_ = std::max(0.0, t_final_s);
  step_samples_ = std::max(2, num_samples);
}

const Eigen::VectorXcd& RootLocusWidget::shownClosedLoopPoles() const { return locus_plot_->closedLoopPoles(); }
bool RootLocusWidget::shownPolesExact() const { return locus_plot_->closedLoopPolesExact(); }
QPoint RootLocusWidget::closedLoopPoleCanvasPosition(int index) const {
  return locus_plot_->closedLoopPoleCanvasPosition(index);
}
const linear::RootLocus* RootLocusWidget::locus() const { return locus_ ? locus_->locus.get() : nullptr; }

bool RootLocusWidget::exportLocusCsv(const QString& path, QString* error) const {
  if (!locus_) {
    if (error != nullptr) *error = QStringLiteral("no root locus to export");
    return false;
  }
  return WriteRootLocusCsv(*locus_->locus, path, error);
}

bool RootLocusWidget::exportLocusPlot(const QString& path, QSizeF size_mm, int dpi, QString* error) {
  return locus_plot_->exportTo(path, size_mm, dpi, error);
}

bool RootLocusWidget::exportStepPlot(const QString& path, QSizeF size_mm, int dpi, QString* error) {
  return ExportPlot(step_plot_, path, size_mm, dpi, error);
}

}  // namespace flexdyn::widgets
