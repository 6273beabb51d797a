#include "app/workbench/frequency_panel.h"

#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTabWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include "app/workbench/transfer_function_panel.h"
#include "app/workbench/mode_labels.h"
#include "core/linear/eigen_analysis.h"
#include "widgets/analysis/bode_plot.h"
#include "widgets/analysis/nichols_plot.h"
#include "widgets/analysis/nyquist_plot.h"

namespace flexdyn::workbench {

FrequencyPanel::FrequencyPanel(TransferFunctionPanel* transfer_functions, QWidget* parent)
    : QWidget(parent), transfer_functions_(transfer_functions) {
  bode_ = new widgets::BodePlot;
  nichols_ = new widgets::NicholsPlot;
  nyquist_ = new widgets::NyquistPlot;
  tabs_ = new QTabWidget;
  tabs_->addTab(bode_, tr("Bode"));
  tabs_->addTab(nichols_, tr("Nichols"));
  tabs_->addTab(nyquist_, tr("Nyquist"));
  status_ = new QLabel;
  status_->setWordWrap(true);
  auto* export_button = new QPushButton(tr("Export…"));
  export_button->setToolTip(tr("The shown plot as PNG, SVG or PDF, or its data as CSV"));
  auto* row = new QHBoxLayout;
  row->addWidget(status_, 1);
  row->addWidget(export_button);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(tabs_, 1);
  layout->addLayout(row);

  connect(export_button, &QPushButton::clicked, this, &FrequencyPanel::exportCurrent);
  connect(transfer_functions_, &TransferFunctionPanel::currentChanged, this, &FrequencyPanel::refresh);
  connect(transfer_functions_, &TransferFunctionPanel::checkedChanged, this, &FrequencyPanel::refresh);
  connect(&watcher_, &QFutureWatcher<FrequencyResult>::finished, this, &FrequencyPanel::onFinished);
  status_->setText(tr("Set up a transfer function (Transfer functions dock)."));
}

void FrequencyPanel::refresh() {
  if (busy_) {
    pending_ = true;  // recomputed when the running one ends; its result is dropped
    return;
  }
  // The checked kept transfer functions, or the current one when none is checked.
  std::vector<linear::StateSpace> systems;
  std::vector<QString> labels;
  for (const KeptTransferFunction* kept : transfer_functions_->checked()) {
    systems.push_back(kept->siso);
    labels.push_back(kept->label + QStringLiteral(" (") + kept->operating_point + ')');
  }
  if (systems.empty() && transfer_functions_->current() != nullptr) {
    systems.push_back(transfer_functions_->current()->siso);
    labels.push_back(transfer_functions_->current()->label);
  }
  if (systems.empty()) return;
  const int generation = ++generation_;
  busy_ = true;
  status_->setText(tr("Computing the frequency response…"));
  watcher_.setFuture(QtConcurrent::run([generation, systems, labels]() {
    FrequencyResult result;
    result.generation = generation;
    result.labels = labels;
    for (const linear::StateSpace& siso : systems)
      result.responses.push_back(linear::CalcFrequencyResponseAuto(siso, linear::FrequencyGridOptions{}));
    // Resonances of the loop: lightly damped poles in the plotted range, labelled with the body
    // or hinge whose state dominates their eigenvector.
    const std::vector<double>& w = result.responses.front().w_rad_s;
    const std::vector<linear::Mode> modes = linear::CalcModes(systems.front(), true);
    for (const ModeLabel& label : MakeModeLabels(modes, systems.front().state_names)) {
      if (w.empty() || label.wn_rad_s < w.front() || label.wn_rad_s > w.back()) continue;
      result.resonances.emplace_back(label.wn_rad_s, label.text.toStdString());
    }
    try {
      result.margins = linear::CalcMargins(systems.front());
    } catch (const std::exception& e) {
      result.message = QString::fromUtf8(e.what());
    }
    return result;
  }));
}

void FrequencyPanel::onFinished() {
  busy_ = false;
  FrequencyResult result = watcher_.result();
  if (pending_ || result.generation != generation_) {
    pending_ = false;
    refresh();
    return;
  }
  result_ = std::move(result);
  bode_->clear();
  nichols_->clear();
  nyquist_->clear();
  for (size_t i = 0; i < result_.responses.size(); ++i) {
    bode_->addResponse(result_.responses[i], result_.labels[i]);
    nichols_->addResponse(result_.responses[i], result_.labels[i]);
    nyquist_->addResponse(result_.responses[i], result_.labels[i]);
  }
  QVector<QPair<double, QString>> peaks;
  for (const auto& [wn, owner] : result_.resonances) peaks.append({wn, QString::fromStdString(owner)});
  bode_->setPeakLabels(peaks);
  if (result_.margins) {
    bode_->setMargins(*result_.margins, 0);
    nichols_->setMargins(*result_.margins, 0);
    nyquist_->setMargins(*result_.margins, 0);
  }
  status_->setText(result_.margins ? tr("Margins of %1 as the loop L (1 + L = 0).").arg(result_.labels.front())
                                   : tr("No margins: %1").arg(result_.message));
  emit updated();
}

void FrequencyPanel::exportCurrent() {
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Export %1").arg(tabs_->tabText(tabs_->currentIndex())), QString(),
      tr("PDF (*.pdf);;SVG (*.svg);;PNG (*.png);;Data CSV (*.csv)"));
  if (path.isEmpty()) return;
  QString error;
  bool ok = false;
  const QSizeF size_mm(160.0, tabs_->currentWidget() == bode_ ? 140.0 : 120.0);
  if (path.endsWith(QLatin1String(".csv"), Qt::CaseInsensitive)) {
    ok = bode_->exportCsv(path, &error, 0);
  } else if (tabs_->currentWidget() == bode_) {
    ok = bode_->exportFigure(path, size_mm, 300, &error);
  } else if (tabs_->currentWidget() == nichols_) {
    ok = nichols_->exportFigure(path, size_mm, 300, &error);
  } else {
    ok = nyquist_->exportFigure(path, QSizeF(140.0, 140.0), 300, &error);
  }
  if (!ok) status_->setText(tr("Could not export: %1").arg(error));
}

}  // namespace flexdyn::workbench
