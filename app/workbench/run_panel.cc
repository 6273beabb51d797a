#include "app/workbench/run_panel.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QTableWidget>
#include <QToolBar>
#include <QVBoxLayout>
#include <cmath>

#include "app/workbench/run_options_dialog.h"

namespace flexdyn::workbench {
namespace {

enum Column { kName, kStatus, kTime, kDuration, kOptions, kNumColumns };

QString Seconds(double s) {
  if (!std::isfinite(s)) return QStringLiteral("–");
  return s < 10 ? QString::number(s, 'f', 2) : QString::number(s, 'f', 1);
}

}  // namespace

RunPanel::RunPanel(Document* document, RunManager* runs, QWidget* parent)
    : QWidget(parent), document_(document), runs_(runs) {
  options_ = RunOptions::FromSpec(document_->spec().simulation);
  toolbar_ = new QToolBar;
  toolbar_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  run_action_ = toolbar_->addAction(style()->standardIcon(QStyle::SP_MediaPlay), tr("Run"));
  run_action_->setObjectName(QStringLiteral("runAction"));
  run_action_->setShortcut(QKeySequence(Qt::Key_F5));
  run_action_->setToolTip(tr("Run the model (F5); edits made meanwhile do not change the run"));
  cancel_action_ = toolbar_->addAction(style()->standardIcon(QStyle::SP_MediaStop), tr("Cancel"));
  cancel_action_->setObjectName(QStringLiteral("cancelRunAction"));
  cancel_action_->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F5));
  cancel_action_->setToolTip(tr("Stop the current run, keeping the rows computed so far (Shift+F5)"));
  rerun_action_ = toolbar_->addAction(style()->standardIcon(QStyle::SP_BrowserReload), tr("Re-run"));
  rerun_action_->setToolTip(tr("Run the selected run's model snapshot and options again"));
  options_action_ = toolbar_->addAction(tr("Options…"));
  options_action_->setToolTip(tr("End time, output step, tolerances, method, --conventional"));
  export_action_ = toolbar_->addAction(tr("Export CSV…"));
  export_action_->setToolTip(tr("Write the selected run as flexdyn-cli simulate's CSV"));
  open_results_action_ = toolbar_->addAction(tr("Open results…"));
  open_results_action_->setToolTip(tr("Read a results CSV of this model as a run"));
  remove_action_ = toolbar_->addAction(tr("Remove"));
  remove_action_->setToolTip(tr("Forget the selected run"));

  progress_ = new QProgressBar;
  progress_->setRange(0, 1000);
  progress_->setValue(0);
  progress_->setTextVisible(true);
  progress_->setFormat(tr("idle"));
  status_ = new QLabel;
  status_->setObjectName(QStringLiteral("runStatus"));
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  table_ = new QTableWidget(0, kNumColumns);
  table_->setHorizontalHeaderLabels(
      {tr("Run"), tr("Status"), tr("t reached [s]"), tr("Duration [s]"), tr("Options")});
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setStretchLastSection(true);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(toolbar_);
  layout->addWidget(progress_);
  layout->addWidget(status_);
  layout->addWidget(table_, 1);

  connect(run_action_, &QAction::triggered, this, [this]() { startRun(); });
  connect(cancel_action_, &QAction::triggered, this, &RunPanel::cancelCurrent);
  connect(rerun_action_, &QAction::triggered, this, [this]() {
    if (current_ != 0) runs_->rerun(current_);
  });
  connect(options_action_, &QAction::triggered, this, [this]() { editOptions(); });
  connect(export_action_, &QAction::triggered, this, &RunPanel::exportCurrent);
  connect(open_results_action_, &QAction::triggered, this, &RunPanel::openResults);
  connect(remove_action_, &QAction::triggered, this, [this]() {
    if (current_ != 0) runs_->remove(current_);
  });
  connect(runs_, &RunManager::runStarted, this, &RunPanel::onRunStarted);
  connect(runs_, &RunManager::runFinished, this, &RunPanel::onRunFinished);
  connect(runs_, &RunManager::runRemoved, this, &RunPanel::onRunRemoved);
  connect(table_, &QTableWidget::itemSelectionChanged, this, [this]() {
    const QList<QTableWidgetItem*> items = table_->selectedItems();
    if (items.isEmpty()) return;
    const int id = table_->item(items.first()->row(), kName)->data(Qt::UserRole).toInt();
    if (id != current_) setCurrentRun(id);
  });
  connect(table_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
    if (item->column() != kName) return;
    emit runVisibilityChanged(item->data(Qt::UserRole).toInt(), item->checkState() == Qt::Checked);
  });
  // A new model brings its own simulation defaults.
  connect(document_, &Document::replaced, this,
          [this]() { options_ = RunOptions::FromSpec(document_->spec().simulation); });
  connect(document_, &Document::compiled, this, &RunPanel::updateActions);
  // 10 progress updates per second while anything runs: reads two atomics per run.
  progress_timer_.setInterval(100);
  connect(&progress_timer_, &QTimer::timeout, this, &RunPanel::updateProgress);
  updateActions();
}

int RunPanel::startRun() {
  if (document_->spec().bodies.empty()) {
    status_->setText(tr("Nothing to run: the model has no bodies."));
    return 0;
  }
  if (document_->hasErrors() && !document_->isCompiling()) {
    status_->setText(tr("The model has errors (see Diagnostics); fix them to run it."));
    return 0;
  }
  const QString error = QString::fromStdString(
      integration::CheckSimulationOptions(options_.simulation)).trimmed();
  if (!error.isEmpty()) {
    status_->setText(tr("Run options: %1").arg(error));
    return 0;
  }
  auto spec = std::make_shared<const ModelSpec>(document_->spec());
  // The document's model is of exactly this spec unless a compile is pending (or the run wants
  // the conventional formulation): then RunManager compiles the snapshot.
  std::shared_ptr<const Model> model =
      document_->isCompiling() || options_.conventional ? nullptr : document_->model();
  const QString name = QStringLiteral("%1 #%2")
                           .arg(QString::fromStdString(spec->name.empty() ? "run" : spec->name))
                           .arg(table_->rowCount() + 1);
  return runs_->start(name, spec, model, options_, document_->path());
}

void RunPanel::cancelCurrent() {
  // The selected run if it runs, else the newest running one.
  int id = runs_->isRunning(current_) ? current_ : 0;
  for (int run : runs_->runIds())
    if (id == 0 && runs_->isRunning(run)) id = run;
  if (id != 0) runs_->cancel(id);
}

void RunPanel::setCurrentRun(int id) {
  current_ = id;
  const int row = rowOf(id);
  if (row >= 0 && (table_->currentRow() != row)) table_->selectRow(row);
  updateActions();
  updateProgress();
  emit currentRunChanged(id);
}

bool RunPanel::isRunVisible(int id) const {
  const int row = rowOf(id);
  return row >= 0 && table_->item(row, kName)->checkState() == Qt::Checked;
}

bool RunPanel::editOptions() {
  RunOptionsDialog dialog(options_, document_->spec().simulation, this);
  if (dialog.exec() != QDialog::Accepted) return false;
  options_ = dialog.options();
  return true;
}

void RunPanel::onRunStarted(int id) {
  const RunRecord* record = runs_->run(id);
  const int row = table_->rowCount();
  const QSignalBlocker block(table_);
  table_->insertRow(row);
  auto* name = new QTableWidgetItem(record->name);
  name->setData(Qt::UserRole, id);
  name->setFlags(name->flags() | Qt::ItemIsUserCheckable);
  name->setCheckState(Qt::Checked);
  name->setToolTip(tr("Shown in the plots when checked"));
  table_->setItem(row, kName, name);
  for (int c = kStatus; c < kNumColumns; ++c) table_->setItem(row, c, new QTableWidgetItem);
  table_->item(row, kOptions)->setText(record->options.commandLineOptions());
  updateRow(id);
  if (runs_->isRunning(id)) progress_timer_.start();
  setCurrentRun(id);
}

void RunPanel::onRunFinished(int id) {
  updateRow(id);
  if (runs_->numRunning() == 0) progress_timer_.stop();
  const RunRecord* record = runs_->run(id);
  if (record == nullptr) return;
  const int rows = record->history->num_rows();
  QString line;
  switch (record->state) {
    case RunState::kCompleted:
      line = tr("%1 completed: %2 rows to t = %3 s in %4 s wall time (%5 steps).")
                 .arg(record->name).arg(rows).arg(record->t_reached_s)
                 .arg(Seconds(record->wall_time_s)).arg(record->num_steps);
      break;
    case RunState::kCancelled:
      line = tr("%1 cancelled at t = %2 s: the %3 rows computed so far are kept.")
                 .arg(record->name).arg(record->t_reached_s).arg(rows);
      break;
    case RunState::kFailed:
      line = tr("%1 failed: %2 (%3 rows kept).").arg(record->name, record->message).arg(rows);
      break;
    case RunState::kLoaded:
      line = tr("%1 read: %2 rows to t = %3 s.").arg(record->name).arg(rows).arg(record->t_reached_s);
      break;
    case RunState::kRunning: break;
  }
  status_->setStyleSheet(record->state == RunState::kFailed ? QStringLiteral("color: #b00020")
                                                            : QString());
  status_->setText(line);
  emit message(line);
  updateProgress();
  updateActions();
}

void RunPanel::onRunRemoved(int id) {
  const int row = rowOf(id);
  if (row >= 0) table_->removeRow(row);
  if (current_ == id) setCurrentRun(0);
}

int RunPanel::rowOf(int id) const {
  for (int row = 0; row < table_->rowCount(); ++row)
    if (table_->item(row, kName)->data(Qt::UserRole).toInt() == id) return row;
  return -1;
}

void RunPanel::updateRow(int id) {
  const int row = rowOf(id);
  const RunRecord* record = runs_->run(id);
  if (row < 0 || record == nullptr) return;
  const QSignalBlocker block(table_);
  const bool running = runs_->isRunning(id);
  table_->item(row, kStatus)->setText(running ? RunStateName(RunState::kRunning)
                                              : RunStateName(record->state));
  table_->item(row, kStatus)->setToolTip(record->message);
  table_->item(row, kTime)->setText(QString::number(runs_->progressTime(id), 'g', 6));
  table_->item(row, kDuration)->setText(Seconds(runs_->wallTime(id)));
}

void RunPanel::updateProgress() {
  for (int id : runs_->runIds())
    if (runs_->isRunning(id)) updateRow(id);
  const RunRecord* record = runs_->run(current_);
  if (record == nullptr) {
    progress_->setValue(0);
    progress_->setFormat(tr("idle"));
    return;
  }
  const double t_end = record->options.simulation.t_end;
  const double t = runs_->progressTime(current_);
  const double wall = runs_->wallTime(current_);
  progress_->setValue(t_end > 0 ? static_cast<int>(std::lround(1000.0 * std::min(1.0, t / t_end))) : 0);
  if (runs_->isRunning(current_)) {
    const double left = t > 0 ? wall * (t_end - t) / t : NAN;
    progress_->setFormat(tr("t = %1 / %2 s   wall %3 s   about %4 s left")
                             .arg(t, 0, 'g', 4).arg(t_end, 0, 'g', 4).arg(Seconds(wall), Seconds(left)));
  } else {
    progress_->setFormat(tr("%1: t = %2 s, %3 s wall time")
                             .arg(RunStateName(record->state)).arg(t, 0, 'g', 6).arg(Seconds(wall)));
  }
}

void RunPanel::updateActions() {
  const bool any = current_ != 0 && runs_->run(current_) != nullptr;
  run_action_->setEnabled(!document_->spec().bodies.empty());
  cancel_action_->setEnabled(runs_->numRunning() > 0);
  rerun_action_->setEnabled(any && runs_->run(current_)->spec != nullptr &&
                            runs_->run(current_)->state != RunState::kLoaded);
  export_action_->setEnabled(any);
  remove_action_->setEnabled(any);
}

void RunPanel::exportCurrent() {
  const RunRecord* record = runs_->run(current_);
  if (record == nullptr) return;
  QString suggestion = document_->path().isEmpty()
                           ? QStringLiteral("results.csv")
                           : QFileInfo(document_->path()).absolutePath() + QLatin1Char('/') +
                                 QFileInfo(document_->path()).completeBaseName() + QStringLiteral(".csv");
  const QString path = QFileDialog::getSaveFileName(this, tr("Export run as CSV"), suggestion,
                                                    tr("Results CSV (*.csv)"));
  if (path.isEmpty()) return;
  QString error;
  if (!runs_->exportCsv(current_, path, &error))
    status_->setText(tr("Could not export: %1").arg(error));
  else
    emit message(tr("%1 written to %2").arg(record->name, path));
}

void RunPanel::openResults() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open results CSV"),
                                                    QFileInfo(document_->path()).absolutePath(),
                                                    tr("Results CSV (*.csv)"));
  if (path.isEmpty()) return;
  QString warning, error;
  const int id = runs_->openResults(path, std::make_shared<const ModelSpec>(document_->spec()),
                                    document_->model(), &warning, &error);
  if (id == 0) {
    status_->setText(tr("Could not read results: %1").arg(error));
  } else if (!warning.isEmpty()) {
    status_->setText(warning);
  }
}

}  // namespace flexdyn::workbench
