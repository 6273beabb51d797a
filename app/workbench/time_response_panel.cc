#include "app/workbench/time_response_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QRegularExpression>
#include <QSaveFile>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <cstdio>
#include <qwt_plot_curve.h>

#include "core/io/matrix_file.h"
#include "widgets/plot_export.h"
#include "widgets/time_history_plot.h"

namespace flexdyn::workbench {
namespace {

QDoubleSpinBox* Number(double value, double min, double max, int decimals, const QString& suffix) {
  auto* box = new QDoubleSpinBox;
  box->setRange(min, max);
  box->setDecimals(decimals);
  box->setValue(value);
  box->setSuffix(suffix);
  return box;
}

// %.17g, as flexdyn-cli lsim writes its numbers.
std::string Num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

}  // namespace

TimeResponsePanel::TimeResponsePanel(LinearAnalysis* analysis, RunManager* runs, QWidget* parent)
    : QWidget(parent), analysis_(analysis), runs_(runs) {
  input_ = new QComboBox;
  input_->setEditable(true);
  kind_ = new QComboBox;
  kind_->addItem(tr("Step"), static_cast<int>(linear::InputSignal::Kind::kStep));
  kind_->addItem(tr("Impulse"), static_cast<int>(linear::InputSignal::Kind::kImpulse));
  kind_->addItem(tr("Sine"), static_cast<int>(linear::InputSignal::Kind::kSinusoid));
  kind_->addItem(tr("Table from a file (t, u)"), static_cast<int>(linear::InputSignal::Kind::kTable));
  constexpr int kFreeResponse = 100;  // not an InputSignal kind: no input, x0 from a mode
  kind_->addItem(tr("Free response from a mode (initial condition)"), kFreeResponse);
  table_file_ = new QLineEdit;
  table_file_->setPlaceholderText(tr("columns t [s], u (as flexdyn-cli lsim --input-signal FILE)"));
  mode_ = Number(1, 1, 1e6, 0, QString());
  mode_->setToolTip(tr("Mode number in the Eigenvalues dock: x0 = amplitude · Re(v)"));
  amplitude_ = Number(1.0, -1e12, 1e12, 6, QString());
  frequency_ = Number(1.0, 0.0, 1e6, 6, QStringLiteral(" rad/s"));
  t_final_ = Number(10.0, 1e-6, 1e9, 4, QStringLiteral(" s"));
  dt_ = Number(0.01, 1e-9, 1e6, 6, QStringLiteral(" s"));
  method_ = new QComboBox;
  method_->addItem(tr("Exact (matrix exponential)"), static_cast<int>(linear::TimeResponseOptions::Method::kExact));
  method_->addItem(tr("Report's Adams method (III-76)"), static_cast<int>(linear::TimeResponseOptions::Method::kAdams));
  output_filter_ = new QLineEdit;
  output_filter_->setPlaceholderText(tr("filter outputs, e.g. hinge.*.theta3"));
  outputs_ = new QListWidget;
  outputs_->setMaximumHeight(120);
  run_ = new QComboBox;
  run_column_ = new QComboBox;
  run_column_->setEditable(true);
  auto* compute_button = new QPushButton(tr("Compute"));
  auto* export_button = new QPushButton(tr("Export…"));
  plot_ = new widgets::TimeHistoryPlot;
  plot_->setAxisLabels(tr("Time t [s]"), tr("Linear response y (deviation from the operating point)"));
  plot_->setMinimumHeight(220);
  status_ = new QLabel;
  status_->setWordWrap(true);

  auto* form = new QFormLayout;
  form->addRow(tr("Input"), input_);
  form->addRow(tr("Signal"), kind_);
  form->addRow(tr("Amplitude"), amplitude_);
  form->addRow(tr("Frequency"), frequency_);
  form->addRow(tr("End time"), t_final_);
  form->addRow(tr("Step"), dt_);
  form->addRow(tr("Method"), method_);
  form->addRow(tr("Input table"), table_file_);
  form->addRow(tr("Mode"), mode_);
  form->addRow(tr("Outputs"), output_filter_);
  form->addRow(QString(), outputs_);
  auto* overlay_row = new QHBoxLayout;
  overlay_row->addWidget(run_, 1);
  overlay_row->addWidget(run_column_, 2);
  form->addRow(tr("Run overlay"), overlay_row);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(compute_button);
  buttons->addWidget(export_button);
  buttons->addStretch(1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(status_);
  layout->addWidget(plot_, 1);

  connect(compute_button, &QPushButton::clicked, this, [this]() {
    Setup setup;
    setup.input = input_->currentText();
    const int kind = kind_->currentData().toInt();
    if (kind == kFreeResponse) {
      setup.initial_mode = static_cast<int>(mode_->value()) - 1;
    } else {
      setup.kind = static_cast<linear::InputSignal::Kind>(kind);
    }
    setup.table_file = table_file_->text();
    setup.amplitude = amplitude_->value();
    setup.frequency_rad_s = frequency_->value();
    setup.t_final_s = t_final_->value();
    setup.dt_s = dt_->value();
    setup.method = static_cast<linear::TimeResponseOptions::Method>(method_->currentData().toInt());
    compute(setup);
  });
  connect(export_button, &QPushButton::clicked, this, [this]() {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export time response"), QString(),
                                                      tr("Data CSV (*.csv);;PDF (*.pdf);;SVG (*.svg);;PNG (*.png)"));
    if (path.isEmpty()) return;
    QString error;
    const bool ok = path.endsWith(QLatin1String(".csv"), Qt::CaseInsensitive)
                        ? exportCsv(path, &error)
                        : widgets::ExportPlot(plot_, path, QSizeF(160.0, 100.0), 300, &error);
    if (!ok) status_->setText(tr("Could not export: %1").arg(error));
  });
  connect(output_filter_, &QLineEdit::textChanged, this, [this](const QString& text) {
    const QRegularExpression pattern(QRegularExpression::wildcardToRegularExpression(
        QStringLiteral("*") + text.trimmed() + QStringLiteral("*")), QRegularExpression::CaseInsensitiveOption);
    for (int i = 0; i < outputs_->count(); ++i)
      outputs_->item(i)->setHidden(!text.trimmed().isEmpty() && !pattern.match(outputs_->item(i)->text()).hasMatch());
  });
  connect(outputs_, &QListWidget::itemChanged, this, &TimeResponsePanel::replot);
  connect(run_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this]() {
    run_column_->clear();
    const RunRecord* record = runs_->run(run_->currentData().toInt());
    if (record == nullptr) return;
    for (const std::string& c : record->history->columns()) run_column_->addItem(QString::fromStdString(c));
  });
  connect(run_column_, &QComboBox::currentTextChanged, this, [this](const QString& column) {
    setRunOverlay(run_->currentData().toInt(), column);
  });
  connect(runs_, &RunManager::runFinished, this, [this]() {
    const int selected = run_->currentData().toInt();
    const QSignalBlocker block(run_);
    run_->clear();
    run_->addItem(tr("(none)"), 0);
    for (int id : runs_->runIds())
      if (!runs_->isRunning(id)) run_->addItem(runs_->run(id)->name, id);
    run_->setCurrentIndex(std::max(0, run_->findData(selected)));
  });
  connect(analysis_, &LinearAnalysis::finished, this, [this](bool ok, const QString&) {
    if (ok) refillChannels();
  });
  connect(&watcher_, &QFutureWatcher<linear::TimeResponse>::finished, this, [this]() {
    busy_ = false;
    response_ = watcher_.result();
    status_->setText(tr("%1 samples to t = %2 s.").arg(response_->t_s.size()).arg(response_->t_s.back()));
    replot();
    emit computed();
  });
  run_->addItem(tr("(none)"), 0);
  refillChannels();
}

void TimeResponsePanel::refillChannels() {
  const LinearModel* lm = analysis_->current();
  input_->clear();
  outputs_->clear();
  if (lm == nullptr) return;
  for (const std::string& n : lm->sys.input_names) input_->addItem(QString::fromStdString(n));
  const QSignalBlocker block(outputs_);
  for (size_t i = 0; i < lm->sys.output_names.size(); ++i) {
    auto* item = new QListWidgetItem(QString::fromStdString(lm->sys.output_names[i]));
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(i == 0 ? Qt::Checked : Qt::Unchecked);
    outputs_->addItem(item);
  }
}

bool TimeResponsePanel::compute(const Setup& setup) {
  const LinearModel* lm = analysis_->current();
  if (lm == nullptr) {
    status_->setText(tr("Linearize the model first."));
    return false;
  }
  if (busy_) return false;
  int input = -1;
  try {
    input = linear::ResolveChannel(lm->sys.input_names, setup.input.toStdString(), "input");
  } catch (const std::exception& e) {
    status_->setText(QString::fromUtf8(e.what()));
    return false;
  }
  if (!(setup.dt_s > 0.0) || !(setup.t_final_s > setup.dt_s)) {
    status_->setText(tr("The end time must exceed the step, and both be positive."));
    return false;
  }
  linear::InputSignal signal;
  signal.kind = setup.kind;
  signal.amplitude = setup.amplitude;
  signal.frequency_rad_s = setup.frequency_rad_s;
  linear::TimeResponseOptions options;
  options.t_final_s = setup.t_final_s;
  options.dt_s = setup.dt_s;
  options.method = setup.method;
  if (setup.initial_mode >= 0) {
    if (setup.initial_mode >= static_cast<int>(lm->modes.size())) {
      status_->setText(tr("There is no mode %1 (the model has %2).").arg(setup.initial_mode + 1).arg(lm->modes.size()));
      return false;
    }
    // The free response of one mode: no input, the state starting on the mode's shape.
    signal.kind = linear::InputSignal::Kind::kStep;
    signal.amplitude = 0.0;
    options.x0 = setup.amplitude * lm->modes[static_cast<size_t>(setup.initial_mode)].eigenvector.real();
  } else if (signal.kind == linear::InputSignal::Kind::kTable) {
    Diagnostics diagnostics;
    const Eigen::MatrixXd table = io::ReadMatrixFile(setup.table_file.toStdString(), &diagnostics,
                                                     SourceLoc{}, "input table");
    if (diagnostics.has_errors() || table.cols() != 2 || table.rows() < 2) {
      status_->setText(diagnostics.has_errors() ? QString::fromStdString(diagnostics.FormatAll()).trimmed()
                                                : tr("%1: expected two columns t, u and at least two rows")
                                                      .arg(setup.table_file));
      return false;
    }
    for (Eigen::Index r = 0; r < table.rows(); ++r) signal.table_time.push_back(table(r, 0));
    signal.table_value = table.col(1);
  }
  const linear::StateSpace sys = lm->sys;
  input_names_ = sys.input_names;
  output_names_ = sys.output_names;
  busy_ = true;
  status_->setText(tr("Computing…"));
  watcher_.setFuture(QtConcurrent::run([sys, input, signal, options]() {
    return linear::CalcTimeResponse(sys, {input}, signal, options);
  }));
  return true;
}

void TimeResponsePanel::setShownOutputs(const QStringList& names) {
  const QSignalBlocker block(outputs_);
  for (int i = 0; i < outputs_->count(); ++i)
    outputs_->item(i)->setCheckState(names.contains(outputs_->item(i)->text()) ? Qt::Checked : Qt::Unchecked);
  replot();
}

void TimeResponsePanel::replot() {
  if (!response_) return;
  QVector<double> t(response_->t_s.begin(), response_->t_s.end());
  QVector<widgets::PlotSeries> series;
  for (int i = 0; i < outputs_->count() && i < static_cast<int>(output_names_.size()); ++i) {
    if (outputs_->item(i)->checkState() != Qt::Checked) continue;
    widgets::PlotSeries s;
    s.name = outputs_->item(i)->text() + tr(" (linear)");
    for (int k = 0; k < response_->y.rows(); ++k) s.values << response_->y(k, i);
    series << s;
  }
  plot_->setSeries(t, series);
  if (overlay_ != nullptr) plot_->setAxisAutoScale(QwtPlot::yLeft, true);
  plot_->replot();
}

bool TimeResponsePanel::setRunOverlay(int run_id, const QString& column) {
  if (overlay_ != nullptr) {
    overlay_->detach();
    delete overlay_;
    overlay_ = nullptr;
  }
  const RunRecord* record = runs_->run(run_id);
  if (record == nullptr || column.isEmpty() || record->history->ColumnIndex(column.toStdString()) < 0) {
    plot_->replot();
    return false;
  }
  // The nonlinear channel as its deviation from the first row: comparable with the linear
  // response about an operating point at the run's start.
  const std::vector<double> t = record->history->Column("t");
  const std::vector<double> y = record->history->Column(column.toStdString());
  QVector<QPointF> points;
  for (size_t i = 0; i < t.size(); ++i) points << QPointF(t[i], y[i] - y.front());
  overlay_ = new QwtPlotCurve(tr("%1: %2 − first row (nonlinear)").arg(record->name, column));
  overlay_->setPen(QPen(Qt::black, 1.5, Qt::DashLine));
  overlay_->setSamples(points);
  overlay_->setRenderHint(QwtPlotItem::RenderAntialiased);
  overlay_->attach(plot_);
  plot_->setAxisAutoScale(QwtPlot::yLeft, true);  // the value axis holds both curves
  plot_->replot();
  return true;
}

bool TimeResponsePanel::exportCsv(const QString& path, QString* error) const {
  if (!response_) {
    if (error) *error = tr("no response yet");
    return false;
  }
  std::string text = "t_s";
  for (const std::string& n : input_names_) text += "," + n;
  for (const std::string& n : output_names_) text += "," + n;
  text += "\n";
  for (size_t k = 0; k < response_->t_s.size(); ++k) {
    const Eigen::Index r = static_cast<Eigen::Index>(k);
    text += Num(response_->t_s[k]);
    for (Eigen::Index i = 0; i < response_->u.cols(); ++i) text += "," + Num(response_->u(r, i));
    for (Eigen::Index i = 0; i < response_->y.cols(); ++i) text += "," + Num(response_->y(r, i));
    text += "\n";
  }
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly) ||
      file.write(text.data(), static_cast<qint64>(text.size())) != static_cast<qint64>(text.size()) ||
      !file.commit()) {
    if (error) *error = tr("cannot write %1").arg(path);
    return false;
  }
  return true;
}

}  // namespace flexdyn::workbench
