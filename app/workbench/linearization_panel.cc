#include "app/workbench/linearization_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include "core/io/state_file.h"

namespace flexdyn::workbench {

using Kind = linear::OperatingPointRequest::Kind;

LinearizationPanel::LinearizationPanel(Document* document, RunManager* runs,
                                       LinearAnalysis* analysis, QWidget* parent)
    : QWidget(parent), document_(document), runs_(runs), analysis_(analysis) {
  point_ = new QComboBox;
  point_->addItem(tr("Initial state"), static_cast<int>(PointKind::kInitialState));
  point_->addItem(tr("Steady state (equilibrium / steady spin search)"), static_cast<int>(PointKind::kEquilibrium));
  point_->addItem(tr("State of a run at time t"), static_cast<int>(PointKind::kRunTime));
  point_->addItem(tr("New run to time t (--at-time)"), static_cast<int>(PointKind::kNewRunTime));
  point_->addItem(tr("State file"), static_cast<int>(PointKind::kStateFile));
  run_ = new QComboBox;
  run_->setToolTip(tr("The run whose state at time t is the operating point"));
  time_ = new QDoubleSpinBox;
  time_->setRange(0.0, 1e9);
  time_->setDecimals(6);
  time_->setSuffix(QStringLiteral(" s"));
  state_file_ = new QLineEdit;
  state_file_->setPlaceholderText(tr("one value per state, as flexdyn-cli linearize --state"));
  auto* browse = new QPushButton(tr("…"));
  connect(browse, &QPushButton::clicked, this, [this]() {
    const QString path = QFileDialog::getOpenFileName(this, tr("State file"),
                                                      QFileInfo(document_->path()).absolutePath());
    if (!path.isEmpty()) setStateFile(path);
  });
  auto* file_row = new QHBoxLayout;
  file_row->addWidget(state_file_, 1);
  file_row->addWidget(browse);
  method_ = new QComboBox;
  method_->addItem(tr("Accurate (Richardson extrapolation)"),
                   static_cast<int>(linear::LinearizationOptions::Method::kRichardson));
  method_->addItem(tr("Report's quadratic fit (CR-144020 III-22)"),
                   static_cast<int>(linear::LinearizationOptions::Method::kReportQuadratic));
  digits_ = new QSpinBox;
  digits_->setRange(1, 12);
  digits_->setValue(5);
  digits_->setToolTip(tr("Report method: significant digits successive halvings must agree to"));

  linearize_button_ = new QPushButton(tr("Linearize"));
  linearize_button_->setObjectName(QStringLiteral("linearizeButton"));
  export_button_ = new QPushButton(tr("Export…"));
  export_button_->setToolTip(tr("A, B, C, D with names as .mat, .json or text files (flexdyn-cli linearize)"));
  busy_ = new QProgressBar;
  busy_->setRange(0, 0);
  busy_->setMaximumHeight(10);
  busy_->setTextVisible(false);
  busy_->hide();
  summary_ = new QLabel;
  summary_->setObjectName(QStringLiteral("linearizationSummary"));
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* form = new QFormLayout;
  form->addRow(tr("Operating point"), point_);
  form->addRow(tr("Run"), run_);
  form->addRow(tr("Time t"), time_);
  form->addRow(tr("State file"), file_row);
  form->addRow(tr("Method"), method_);
  form->addRow(tr("Digits"), digits_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(linearize_button_);
  buttons->addWidget(export_button_);
  buttons->addStretch(1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(busy_);
  layout->addWidget(summary_);
  layout->addStretch(1);

  auto update_enabled = [this]() {
    const auto kind = static_cast<PointKind>(point_->currentData().toInt());
    run_->setEnabled(kind == PointKind::kRunTime);
    time_->setEnabled(kind == PointKind::kRunTime || kind == PointKind::kNewRunTime);
    state_file_->setEnabled(kind == PointKind::kStateFile);
    digits_->setEnabled(method_->currentIndex() == 1);
  };
  connect(point_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, update_enabled);
  connect(method_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, update_enabled);
  update_enabled();
  connect(linearize_button_, &QPushButton::clicked, this, [this]() { linearize(); });
  connect(export_button_, &QPushButton::clicked, this, &LinearizationPanel::exportModel);
  connect(analysis_, &LinearAnalysis::started, this, [this]() {
    busy_->show();
    summary_->setStyleSheet(QString());
    summary_->setText(tr("Linearizing…"));
  });
  connect(analysis_, &LinearAnalysis::finished, this, [this](bool ok, const QString& message) {
    busy_->hide();
    if (!ok) {
      summary_->setStyleSheet(QStringLiteral("color: #b00020"));
      summary_->setText(tr("Linearization failed: %1").arg(message));
      return;
    }
    updateSummary();
  });
  connect(analysis_, &LinearAnalysis::staleChanged, this, &LinearizationPanel::updateSummary);
  connect(runs_, &RunManager::runFinished, this, &LinearizationPanel::refreshRuns);
  connect(runs_, &RunManager::runRemoved, this, &LinearizationPanel::refreshRuns);
  refreshRuns();
  updateSummary();
}

void LinearizationPanel::refreshRuns() {
  const int selected = run_->currentData().toInt();
  run_->clear();
  for (int id : runs_->runIds()) {
    const RunRecord* record = runs_->run(id);
    if (runs_->isRunning(id) || !record->rows_match_model || record->history->num_rows() == 0) continue;
    run_->addItem(QStringLiteral("%1 (0 … %2 s)").arg(record->name).arg(record->t_reached_s), id);
  }
  const int index = run_->findData(selected);
  run_->setCurrentIndex(index >= 0 ? index : run_->count() - 1);
}

void LinearizationPanel::setPointKind(PointKind kind) {
  point_->setCurrentIndex(point_->findData(static_cast<int>(kind)));
}

void LinearizationPanel::setTime(double t_s) { time_->setValue(t_s); }

void LinearizationPanel::setStateFile(const QString& path) {
  state_file_->setText(path);
  setPointKind(PointKind::kStateFile);
}

void LinearizationPanel::setMethod(linear::LinearizationOptions::Method method) {
  method_->setCurrentIndex(method_->findData(static_cast<int>(method)));
}

bool LinearizationPanel::requestFor(LinearizationRequest* request, QString* error) const {
  const std::shared_ptr<const Model> model = document_->model();
  if (!model || document_->hasErrors()) {
    *error = tr("the model has errors (see Diagnostics)");
    return false;
  }
  request->method = static_cast<linear::LinearizationOptions::Method>(method_->currentData().toInt());
  request->significant_digits = digits_->value();
  switch (static_cast<PointKind>(point_->currentData().toInt())) {
    case PointKind::kInitialState:
      request->kind = Kind::kInitialState;
      request->description = tr("the initial state");
      return true;
    case PointKind::kEquilibrium:
      request->kind = Kind::kEquilibrium;
      request->description = tr("the steady state found from the initial state");
      return true;
    case PointKind::kNewRunTime:
      request->kind = Kind::kAtTime;
      request->at_time_s = time_->value();
      request->description = tr("t = %1 s of a new run").arg(time_->value());
      return true;
    case PointKind::kRunTime: {
      const int id = run_->currentData().toInt();
      const RunRecord* record = runs_->run(id);
      if (record == nullptr) {
        *error = tr("choose a finished run of this model (Runs dock)");
        return false;
      }
      if (!record->model || record->model->num_states() != model->num_states() ||
          record->model->state_names() != model->state_names()) {
        *error = tr("%1 was made with another version of the model (its states differ)").arg(record->name);
        return false;
      }
      const int row = record->history->RowAtOrBefore(time_->value());
      const Eigen::VectorXd values = record->history->Row(row);
      request->kind = Kind::kGivenState;
      request->state = values.segment(1, model->num_states());
      request->state_time_s = values(0);
      request->description = tr("t = %1 s of %2").arg(values(0)).arg(record->name);
      return true;
    }
    case PointKind::kStateFile: {
      Diagnostics diagnostics;
      Eigen::VectorXd state;
      if (!io::ReadStateFile(state_file_->text().toStdString(), model->num_states(),
                             SourceLoc{document_->path().toStdString()}, "state file", &state,
                             &diagnostics)) {
        *error = QString::fromStdString(diagnostics.FormatAll()).trimmed();
        return false;
      }
      request->kind = Kind::kGivenState;
      request->state = state;
      request->description = tr("the state in %1").arg(QFileInfo(state_file_->text()).fileName());
      return true;
    }
  }
  return false;
}

bool LinearizationPanel::linearize() {
  LinearizationRequest request;
  QString error;
  if (!requestFor(&request, &error)) {
    summary_->setStyleSheet(QStringLiteral("color: #b00020"));
    summary_->setText(error);
    return false;
  }
  analysis_->linearize(request, document_->model(), document_->displayName());
  return true;
}

bool LinearizationPanel::linearizeAtRun(int run_id, double t_s) {
  refreshRuns();
  const int index = run_->findData(run_id);
  if (index < 0) return false;
  run_->setCurrentIndex(index);
  setPointKind(PointKind::kRunTime);
  setTime(t_s);
  return linearize();
}

void LinearizationPanel::updateSummary() {
  export_button_->setEnabled(analysis_->current() != nullptr);
  const LinearModel* lm = analysis_->current();
  if (lm == nullptr) {
    if (!analysis_->isBusy()) summary_->setText(tr("No linear model yet."));
    return;
  }
  const linear::StateSpace& sys = lm->sys;
  QString text = tr("%1 states, %2 inputs, %3 outputs at %4; %5 method, %6 evaluations, %7 s.")
                     .arg(sys.num_states()).arg(sys.num_inputs()).arg(sys.num_outputs())
                     .arg(lm->description, lm->method_name)
                     .arg(lm->report.num_evaluations)
                     .arg(lm->elapsed_s, 0, 'f', 2);
  QStringList warnings;
  if (!lm->report.converged) {
    warnings << tr("the linearization did not reach the requested accuracy in %1 column(s)%2")
                    .arg(lm->report.messages.size())
                    .arg(lm->report.messages.empty()
                             ? QString()
                             : tr(", e.g. %1").arg(QString::fromStdString(lm->report.messages.front())));
  }
  if (lm->loop) {
    for (const std::string& w : lm->loop->warnings) warnings << QString::fromStdString(w);
  }
  if (analysis_->isStale()) warnings << tr("the model changed since: linearize again");
  summary_->setStyleSheet(warnings.isEmpty() ? QString() : QStringLiteral("color: #8a5a00"));
  if (!warnings.isEmpty()) text += QStringLiteral("\n") + tr("Warning: ") + warnings.join(QStringLiteral("\nWarning: "));
  summary_->setText(text);
}

void LinearizationPanel::exportModel() {
  const QString base = document_->path().isEmpty()
                           ? QStringLiteral("linear.json")
                           : QFileInfo(document_->path()).absolutePath() + QLatin1Char('/') +
                                 QFileInfo(document_->path()).completeBaseName() + QStringLiteral("_linear.json");
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Export linear model"), base,
      tr("JSON (*.json);;MAT-file (*.mat);;Text files PREFIX_A.txt .. PREFIX_D.txt (*)"));
  if (path.isEmpty()) return;
  QString error;
  if (!analysis_->exportTo(path, &error)) {
    summary_->setStyleSheet(QStringLiteral("color: #b00020"));
    summary_->setText(tr("Could not export: %1").arg(error));
  }
}

}  // namespace flexdyn::workbench
