#include "app/workbench/run_manager.h"

#include <QFileInfo>
#include <QLocale>
#include <QFutureWatcher>
#include <QtConcurrent/QtConcurrentRun>
#include <cmath>

#include "core/io/results_csv.h"
#include "core/io/results_writer.h"

namespace flexdyn::workbench {
namespace {

// The shortest text that reads back as the same double (the command line must give the same run).
QString Shortest(double value) { return QString::number(value, 'g', QLocale::FloatingPointShortest); }

}  // namespace

RunOptions RunOptions::FromSpec(const SimulationSpec& spec) {
  RunOptions options;
  options.simulation = integration::SimulationOptions::FromSpec(spec);
  return options;
}

QString RunOptions::commandLineOptions() const {
  const integration::SimulationOptions& s = simulation;
  QString text = QStringLiteral("--t-end %1 --output-step %2 --rtol %3 --atol %4")
                     .arg(Shortest(s.t_end))
                     .arg(Shortest(s.output_step))
                     .arg(Shortest(s.rtol))
                     .arg(Shortest(s.atol));
  if (s.max_step > 0.0) text += QStringLiteral(" --max-step %1").arg(Shortest(s.max_step));
  text += s.method == IntegrationMethod::kBdf ? QStringLiteral(" --method bdf")
                                              : QStringLiteral(" --method adams");
  if (conventional) text += QStringLiteral(" --conventional");
  return text;
}

QString RunStateName(RunState state) {
  switch (state) {
    case RunState::kRunning: return QObject::tr("running");
    case RunState::kCompleted: return QObject::tr("completed");
    case RunState::kCancelled: return QObject::tr("cancelled");
    case RunState::kFailed: return QObject::tr("failed");
    case RunState::kLoaded: return QObject::tr("loaded");
  }
  return QString();
}

// What the worker and the GUI thread share while a run goes: atomics only, plus the result,
// which the worker writes before the future finishes and the GUI reads after.
struct RunManager::Job : integration::RunObserver {
  std::atomic<double> t_s{0.0};
  std::atomic<bool> cancel{false};
  QElapsedTimer wall;
  integration::RunResult result;
  QFutureWatcher<void> watcher;

  void OnProgress(double t, double t_end) override { t_s.store(t, std::memory_order_relaxed); }
  bool CancelRequested() override { return cancel.load(std::memory_order_relaxed); }
};

RunManager::RunManager(QObject* parent) : QObject(parent) {
  // Runs are long: their own pool, so the document's compile (global pool) never queues behind
  // them. Any number of runs may go at once; the OS shares the cores.
  pool_.setMaxThreadCount(16);
  pool_.setExpiryTimeout(-1);
}

RunManager::~RunManager() {
  cancelAll();
  pool_.waitForDone();
}

int RunManager::start(const QString& name, std::shared_ptr<const ModelSpec> spec,
                      std::shared_ptr<const Model> model, const RunOptions& options,
                      const QString& source_path) {
  const int id = next_id_++;
  RunRecord& record = runs_[id];
  record.id = id;
  record.name = name;
  record.spec = std::move(spec);
  record.options = options;
  record.history = std::make_shared<integration::TimeHistory>();
  record.state = RunState::kRunning;
  record.source_path = source_path;
  if (!model) {
    // Compiled here (milliseconds), so that the columns exist before any plot reads the history.
    CompileOptions compile_options;
    compile_options.geometric_stiffening = !options.conventional;
    Diagnostics diagnostics;
    model = Compile(*record.spec, compile_options, &diagnostics);
    if (!model || diagnostics.has_errors()) {
      record.state = RunState::kFailed;
      record.message = tr("the model does not compile: %1")
                           .arg(QString::fromStdString(diagnostics.FormatAll()).trimmed());
      emit runStarted(id);
      emit runFinished(id);
      return id;
    }
  }
  record.model = std::move(model);
  // Columns before the rows and before any reader sees the history (time_history.h).
  record.history->SetColumns(integration::OutputColumns(*record.model));

  auto job = std::make_shared<Job>();
  jobs_[id] = job;
  connect(&job->watcher, &QFutureWatcher<void>::finished, this, [this, id]() { finish(id); });
  const std::shared_ptr<const Model> shared_model = record.model;
  const std::shared_ptr<integration::TimeHistory> history = record.history;
  const integration::SimulationOptions simulation = options.simulation;
  Job* raw = job.get();
  job->wall.start();
  job->watcher.setFuture(QtConcurrent::run(&pool_, [raw, shared_model, history, simulation]() {
    raw->result = integration::Simulate(shared_model, simulation, history.get(), raw);
  }));
  emit runStarted(id);
  return id;
}

void RunManager::finish(int id) {
  auto job_it = jobs_.find(id);
  if (job_it == jobs_.end()) return;
  const std::shared_ptr<Job> job = job_it->second;
  jobs_.erase(job_it);
  auto it = runs_.find(id);
  if (it == runs_.end()) return;
  RunRecord& record = it->second;
  record.wall_time_s = job->wall.nsecsElapsed() * 1e-9;
  {
    const integration::RunResult& result = job->result;
    record.t_reached_s = result.t_reached;
    record.num_steps = result.num_steps;
    record.message = QString::fromStdString(result.message);
    switch (result.status) {
      case integration::RunStatus::kCompleted: record.state = RunState::kCompleted; break;
      case integration::RunStatus::kCancelled: record.state = RunState::kCancelled; break;
      case integration::RunStatus::kFailed: record.state = RunState::kFailed; break;
    }
  }
  emit runFinished(id);
}

int RunManager::rerun(int id) {
  const RunRecord* old = run(id);
  if (old == nullptr || !old->spec) return 0;
  // The same immutable model, so the new run copies nothing.
  return start(old->name, old->spec, old->model, old->options, old->source_path);
}

void RunManager::cancel(int id) {
  auto it = jobs_.find(id);
  if (it != jobs_.end()) it->second->cancel.store(true);
}

void RunManager::cancelAll() {
  for (auto& [id, job] : jobs_) job->cancel.store(true);
}

void RunManager::remove(int id) {
  if (isRunning(id)) {
    // Removed when it ends: the worker still writes its history.
    cancel(id);
    connect(this, &RunManager::runFinished, this, [this, id](int finished) {
      if (finished == id) remove(id);
    });
    return;
  }
  if (runs_.erase(id) > 0) emit runRemoved(id);
}

const RunRecord* RunManager::run(int id) const {
  auto it = runs_.find(id);
  return it == runs_.end() ? nullptr : &it->second;
}

std::vector<int> RunManager::runIds() const {
  std::vector<int> ids;
  for (const auto& [id, record] : runs_) ids.push_back(id);
  return ids;
}

bool RunManager::isRunning(int id) const { return jobs_.count(id) > 0; }

int RunManager::numRunning() const { return static_cast<int>(jobs_.size()); }

double RunManager::progressTime(int id) const {
  auto it = jobs_.find(id);
  if (it != jobs_.end()) return it->second->t_s.load(std::memory_order_relaxed);
  const RunRecord* record = run(id);
  return record != nullptr ? record->t_reached_s : 0.0;
}

double RunManager::wallTime(int id) const {
  auto it = jobs_.find(id);
  if (it != jobs_.end()) return it->second->wall.nsecsElapsed() * 1e-9;
  const RunRecord* record = run(id);
  return record != nullptr ? record->wall_time_s : 0.0;
}

bool RunManager::exportCsv(int id, const QString& path, QString* error) const {
  const RunRecord* record = run(id);
  if (record == nullptr) {
    if (error) *error = tr("no run %1").arg(id);
    return false;
  }
  std::string message;
  if (!io::WriteResultsCsv(*record->history, path.toStdString(), &message)) {
    if (error) *error = QString::fromStdString(message);
    return false;
  }
  return true;
}

int RunManager::openResults(const QString& csv_path, std::shared_ptr<const ModelSpec> spec,
                            std::shared_ptr<const Model> model, QString* warning,
                            QString* error) {
  Diagnostics diagnostics;
  const std::optional<io::ResultsTable> table =
      io::ReadResultsCsv(csv_path.toStdString(), &diagnostics);
  if (!table) {
    if (error) *error = QString::fromStdString(diagnostics.FormatAll());
    return 0;
  }
  if (table->num_columns() == 0 || table->names().front() != "t") {
    if (error) *error = tr("%1: the first column must be t (a flexdyn-cli simulate CSV)").arg(csv_path);
    return 0;
  }
  std::shared_ptr<integration::TimeHistory> history = io::ToTimeHistory(*table);
  if (warning) warning->clear();
  const bool matches = model && table->names() == integration::OutputColumns(*model);
  if (!matches && warning) {
    *warning = tr("%1 was not written for this model (its columns differ from the model's "
                  "outputs): its channels can be plotted, but the 3-D view cannot place the "
                  "bodies from it.")
                   .arg(csv_path);
  }
  const int id = next_id_++;
  RunRecord& record = runs_[id];
  record.id = id;
  record.name = QFileInfo(csv_path).fileName();
  record.spec = std::move(spec);
  record.model = std::move(model);
  if (record.spec) record.options = RunOptions::FromSpec(record.spec->simulation);
  record.history = std::move(history);
  record.state = RunState::kLoaded;
  record.rows_match_model = matches;
  record.t_reached_s = table->num_rows() > 0 ? table->column(0).back() : 0.0;
  record.source_path = csv_path;
  emit runStarted(id);
  emit runFinished(id);
  return id;
}

}  // namespace flexdyn::workbench
