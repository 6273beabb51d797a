#include "widgets/monitor_panel.h"

#include <QDoubleValidator>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "widgets/monitor_plot.h"
#include "widgets/monitor_run_list.h"
#include "widgets/plot_export.h"
#include "widgets/run_series_set.h"

namespace flexdyn::widgets {
namespace {

using Monitor = MonitorPanel::Monitor;

struct Channel {
  const char* column;
  const char* legend;
};

// What each monitor plot shows. Symbols as in CR-144020 appendix D: H, L system momenta about the
// inertial origin in inertial components (eqs. D-9, D-8), E = T + V (eq. D-10).
struct MonitorDefinition {
  Monitor monitor;
  const char* title;
  const char* value_label;
  bool log_values;
  std::vector<Channel> channels;  // empty: found per run (wheel momenta)
};

const std::vector<MonitorDefinition>& Definitions() {
  static const std::vector<MonitorDefinition> kDefinitions = {
      {Monitor::kAngularMomentum, "Angular momentum about the inertial origin", "H [N m s]", false,
       {{"H_x", "H_x"}, {"H_y", "H_y"}, {"H_z", "H_z"}, {kHNormColumn, "|H|"}}},
      {Monitor::kLinearMomentum, "Linear momentum", "L [N s]", false,
       {{"L_x", "L_x"}, {"L_y", "L_y"}, {"L_z", "L_z"}, {kLNormColumn, "|L|"}}},
      {Monitor::kEnergy, "Total energy T + V", "E [J]", false, {{"energy", "E"}}},
      {Monitor::kEnergyDrift, "Energy drift", "|E − E₀| / |E₀| [-]", true,
       {{kEnergyDriftColumn, "|E − E₀| / |E₀|"}}},
      {Monitor::kMomentumDrift, "Angular momentum drift", "Relative drift [-]", true,
       {{kHNormDriftColumn, "||H| − |H₀|| / |H₀|"}, {kHDriftColumn, "|H − H₀| / |H₀|"}}},
      {Monitor::kClosureError, "Loop-closure error (RMS)", "Closure error [m, rad]", false,
       {{"closure_error", "closure error"}}},
      {Monitor::kWheelMomenta, "Wheel momenta", "h [N m s]", false, {}},
  };
  return kDefinitions;
}

bool IsWheelMomentum(const std::string& name) {
  const std::string prefix = "wheel.", suffix = ".momentum";
  return name.size() > prefix.size() + suffix.size() && name.compare(0, prefix.size(), prefix) == 0 &&
         name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

MonitorPanel::MonitorPanel(RunSeriesSet* runs, QWidget* parent) : QWidget(parent), runs_(runs) {
  auto* controls = new QHBoxLayout();
  auto* run_list = new MonitorRunList(runs_, this);
  run_list->setMaximumHeight(90);
  controls->addWidget(run_list, 1);
  auto* buttons = new QVBoxLayout();
  auto* tolerance_row = new QHBoxLayout();
  tolerance_row->addWidget(new QLabel(tr("|H| drift tolerance:"), this));
  tolerance_edit_ = new QLineEdit(QString::number(momentum_tolerance_, 'g', 3), this);
  tolerance_edit_->setValidator(new QDoubleValidator(1e-300, 1e300, 6, tolerance_edit_));
  tolerance_edit_->setMaximumWidth(90);
  tolerance_row->addWidget(tolerance_edit_);
  buttons->addLayout(tolerance_row);
  auto* rescale = new QPushButton(tr("Rescale all"), this);
  auto* export_button = new QPushButton(tr("Export…"), this);
  buttons->addWidget(rescale);
  buttons->addWidget(export_button);
  buttons->addStretch(1);
  controls->addLayout(buttons);

  auto* stack = new QWidget();
  auto* stack_layout = new QVBoxLayout(stack);
  stack_layout->setContentsMargins(0, 0, 0, 0);
  stack_layout->setSpacing(2);
  for (const MonitorDefinition& d : Definitions()) {
    auto* plot = new MonitorPlot(stack);
    plot->setObjectName(QString::fromUtf8(d.title));
    plot->setLabels(QString::fromUtf8(d.title), tr("Time t [s]"), QString::fromUtf8(d.value_label));
    plot->setLogValueAxis(d.log_values);
    plot->setMinimumHeight(190);
    stack_layout->addWidget(plot);
    plots_[d.monitor] = plot;
    connect(plot, &MonitorPlot::timeClicked, this, &MonitorPanel::timeClicked);
  }
  plots_[Monitor::kMomentumDrift]->setToleranceBand(
      momentum_tolerance_, tr("tolerance %1").arg(momentum_tolerance_, 0, 'g', 3));
  auto* scroll = new QScrollArea(this);
  scroll->setWidget(stack);
  scroll->setWidgetResizable(true);
  // The stack's height (all plots) must not become the dock's size hint: the window would grow
  // past the screen to show it. The scroll area takes what the dock gets.
  scroll->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Ignored);
  scroll->setMinimumHeight(200);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(controls);
  layout->addWidget(scroll, 1);

  connect(tolerance_edit_, &QLineEdit::editingFinished, this, [this] {
    bool ok = false;
    const double value = tolerance_edit_->text().toDouble(&ok);
    if (ok && value > 0.0) setMomentumTolerance(value);
  });
  connect(rescale, &QPushButton::clicked, this, [this] {
    for (auto& [monitor, plot] : plots_) plot->rescale();
  });
  connect(export_button, &QPushButton::clicked, this, &MonitorPanel::exportWithDialog);

  connect(runs_, &RunSeriesSet::runAdded, this, [this](int id) {
    addRunCurves(id);
    onRowsAppended({id});
  });
  connect(runs_, &RunSeriesSet::runAboutToBeRemoved, this, [this](int id) {
    for (auto& [monitor, plot] : plots_) {
      plot->removeRunCurves(id);
      plot->refresh();
    }
    updateOptionalPlots();
  });
  connect(runs_, &RunSeriesSet::runVisibilityChanged, this, [this](int id, bool visible) {
    for (auto& [monitor, plot] : plots_) {
      plot->setRunVisible(id, visible);
      plot->refresh();
    }
    updateToleranceNote();
  });
  connect(runs_, &RunSeriesSet::rowsAppended, this, &MonitorPanel::onRowsAppended);
  for (int id : runs_->runIds()) addRunCurves(id);
  onRowsAppended(runs_->runIds());
}

MonitorPanel::~MonitorPanel() = default;

MonitorPlot* MonitorPanel::plot(Monitor monitor) const { return plots_.at(monitor); }

void MonitorPanel::addRunCurves(int run_id) {
  const RunEntry* run = runs_->run(run_id);
  if (run == nullptr) return;
  const RunSeries& series = *run->series;
  for (const MonitorDefinition& d : Definitions()) {
    MonitorPlot* plot = plots_.at(d.monitor);
    std::vector<Channel> channels = d.channels;
    std::vector<std::string> wheel_columns;  // keeps the names alive for `channels`
    if (d.monitor == Monitor::kWheelMomenta) {
      for (const std::string& name : series.columns())
        if (IsWheelMomentum(name)) wheel_columns.push_back(name);
      for (const std::string& name : wheel_columns) channels.push_back({name.c_str(), nullptr});
    }
    // The legend names the components (line styles) once; the run list names the colours. In a
    // narrow dock, "run: component" entries for every run would cover the curves.
    const bool first_run = plot->curves().isEmpty();
    int component = 0;
    for (const Channel& c : channels) {
      if (!series.hasColumn(c.column)) continue;
      const QString legend = QString::fromUtf8(c.legend != nullptr ? c.legend : c.column);
      DecimatedCurve* curve = plot->addCurve(run_id, run->series, kTimeColumn, c.column, legend,
                                             RunComponentPen(run->color, component++));
      curve->setItemAttribute(QwtPlotItem::Legend, first_run);
      curve->setVisible(run->visible);
    }
  }
}

void MonitorPanel::onRowsAppended(const QList<int>& run_ids) {
  updateOptionalPlots();
  updateToleranceNote();
  // Only the plots with curves of the runs that grew are repainted.
  for (auto& [monitor, plot] : plots_) {
    if (plot->isHidden()) continue;
    const bool affected = std::any_of(run_ids.begin(), run_ids.end(),
                                      [plot = plot](int id) { return plot->hasRunCurves(id); });
    if (affected) plot->refresh();
  }
}

void MonitorPanel::updateOptionalPlots() {
  // Loop closure: only if some run's closure error is not identically zero (a model with loops).
  bool closure = false;
  for (int id : runs_->runIds()) {
    const RunSeries& s = *runs_->run(id)->series;
    const int c = s.columnIndex("closure_error");
    if (c >= 0 && !s.range(c).empty() && (s.range(c).max != 0.0 || s.range(c).min != 0.0))
      closure = true;
  }
  const std::pair<Monitor, bool> optional[] = {
      {Monitor::kClosureError, closure},
      {Monitor::kWheelMomenta, !plots_.at(Monitor::kWheelMomenta)->curves().isEmpty()}};
  for (const auto& [monitor, show] : optional) {
    MonitorPlot* plot = plots_.at(monitor);
    if (plot->isHidden() == !show) continue;
    plot->setHidden(!show);
    if (show) plot->refresh();  // hidden plots are not refreshed while rows arrive
  }
}

void MonitorPanel::updateToleranceNote() {
  QStringList lines;
  bool all_inside = true;
  for (int id : runs_->runIds()) {
    const RunEntry* run = runs_->run(id);
    const int c = run->series->columnIndex(kHDriftColumn);
    if (!run->visible || c < 0 || run->series->range(c).empty()) continue;
    // |H - H0| >= ||H| - |H0||, so the vector drift decides.
    const double worst = run->series->range(c).max;
    const bool inside = worst <= momentum_tolerance_;
    all_inside = all_inside && inside;
    QString line = tr("%1: max |H − H₀|/|H₀| = %2 %3")
                       .arg(run->name, QString::number(worst, 'g', 3),
                            inside ? tr("(inside)") : tr("(EXCEEDS tolerance)"));
    if (!run->series->driftIsRelative(kHDriftColumn)) line += tr(" [H₀ = 0: absolute, N m s]");
    lines.append(line);
  }
  plots_.at(Monitor::kMomentumDrift)
      ->setNote(lines.join(QLatin1Char('\n')),
                all_inside ? QColor(0x1a, 0x70, 0x1a) : QColor(0xc0, 0x00, 0x00));
}

void MonitorPanel::setMomentumTolerance(double relative_drift) {
  if (!(relative_drift > 0.0)) return;
  momentum_tolerance_ = relative_drift;
  tolerance_edit_->setText(QString::number(relative_drift, 'g', 3));
  MonitorPlot* plot = plots_.at(Monitor::kMomentumDrift);
  plot->setToleranceBand(relative_drift, tr("tolerance %1").arg(relative_drift, 0, 'g', 3));
  updateToleranceNote();
  plot->refresh();
}

void MonitorPanel::setTimeCursor(double t_s) {
  for (auto& [monitor, plot] : plots_) plot->setTimeCursor(t_s);
}

QVector<MonitorPlot*> MonitorPanel::shownPlots() const {
  QVector<MonitorPlot*> shown;
  for (const MonitorDefinition& d : Definitions()) {
    MonitorPlot* plot = plots_.at(d.monitor);
    if (!plot->isHidden() && !plot->curves().isEmpty()) shown.append(plot);
  }
  return shown;
}

bool MonitorPanel::exportPlots(const QString& path, QSizeF size_mm, int dpi, QString* error) {
  QVector<QwtPlot*> plots;
  for (MonitorPlot* p : shownPlots()) plots.append(p);
  return ExportStackedPlots(plots, path, size_mm, dpi, error);
}

void MonitorPanel::exportWithDialog() {
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Export monitors"), QString(), tr("PNG image (*.png);;SVG (*.svg);;PDF (*.pdf)"));
  if (path.isEmpty()) return;
  // A4-wide page, 55 mm per plot.
  const QSizeF size_mm(180.0, 55.0 * std::max(1, static_cast<int>(shownPlots().size())));
  QString error;
  if (!exportPlots(path, size_mm, 150, &error)) QMessageBox::warning(this, tr("Export"), error);
}

}  // namespace flexdyn::widgets
