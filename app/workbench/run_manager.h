#pragma once
// RunManager: the workbench's runs. Each run integrates a snapshot of a document's model on a
// worker thread (integration::Simulate with a RunObserver), appending rows to a TimeHistory the
// plots read while it grows. The GUI thread never waits: progress is polled from atomics, the
// end arrives as a queued signal. Runs are kept (model snapshot, options, status, duration)
// until removed; results can be written as the CSV of `flexdyn-cli simulate` and read back.
#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QThreadPool>
#include <atomic>
#include <map>
#include <memory>

#include "core/integration/simulator.h"
#include "core/integration/time_history.h"
#include "core/model/model.h"
#include "core/model/model_spec.h"

namespace flexdyn::workbench {

/// What a run is asked to do: the simulate command's options.
struct RunOptions {
  integration::SimulationOptions simulation;
  bool conventional = false;  ///< the report's formulation: no geometric stiffening

  /// The model's `simulation:` section.
  static RunOptions FromSpec(const SimulationSpec& spec);
  /// The flexdyn-cli simulate options that give the same run, e.g. "--t-end 10 --method bdf".
  QString commandLineOptions() const;
};

enum class RunState { kRunning, kCompleted, kCancelled, kFailed, kLoaded };
QString RunStateName(RunState state);

/// One run. The model and spec are immutable snapshots: editing the document afterwards does
/// not touch them. `history` grows while the state is kRunning.
struct RunRecord {
  int id = 0;
  QString name;
  std::shared_ptr<const ModelSpec> spec;
  std::shared_ptr<const Model> model;  ///< what runs (nullptr only if the spec did not compile)
  RunOptions options;
  std::shared_ptr<integration::TimeHistory> history;
  RunState state = RunState::kRunning;
  QString message;           ///< the core's message for failures and cancels
  double wall_time_s = 0.0;  ///< duration of the integration
  double t_reached_s = 0.0;  ///< last time the integrator reached
  long num_steps = 0;
  QString source_path;       ///< the model file (or results CSV for loaded runs)
  /// The rows are in OutputColumns(*model) order (always, except for a CSV of another model):
  /// the 3-D view can place the bodies from them.
  bool rows_match_model = true;
};

class RunManager : public QObject {
  Q_OBJECT
 public:
  explicit RunManager(QObject* parent = nullptr);
  /// Cancels every running run and waits for the workers (only at shutdown).
  ~RunManager() override;

  /// Starts a run of `spec`. `model` is the compiled model of exactly this spec (and of
  /// options.conventional), shared by the run (no copy), or nullptr to compile the snapshot here
  /// first. Returns the run id; the run may fail at once (runFinished follows).
  int start(const QString& name, std::shared_ptr<const ModelSpec> spec,
            std::shared_ptr<const Model> model, const RunOptions& options,
            const QString& source_path);
  /// Starts the same snapshot and options again as a new run.
  int rerun(int id);
  /// Asks a running run to stop; it keeps the rows so far (state kCancelled).
  void cancel(int id);
  void cancelAll();
  /// Forgets a finished run (a running one is cancelled first and removed when it ends).
  void remove(int id);

  const RunRecord* run(int id) const;
  std::vector<int> runIds() const;
  bool isRunning(int id) const;
  int numRunning() const;
  /// Simulated time reached by a running run (its last progress report), s.
  double progressTime(int id) const;
  /// Wall time since a running run started (or its duration when finished), s.
  double wallTime(int id) const;

  /// Writes the run's rows as flexdyn-cli simulate's CSV (atomic write).
  bool exportCsv(int id, const QString& path, QString* error) const;
  /// Reads a results CSV written for `spec`/`model` as a finished run (state kLoaded). Columns
  /// are kept by name; *warning says if they are not the model's output columns (then the 3-D
  /// view cannot place the bodies). Returns the run id, or 0 with *error.
  int openResults(const QString& csv_path, std::shared_ptr<const ModelSpec> spec,
                  std::shared_ptr<const Model> model, QString* warning, QString* error);

 signals:
  void runStarted(int id);
  void runFinished(int id);
  void runRemoved(int id);

 private:
  struct Job;
  void finish(int id);

  QThreadPool pool_;
  std::map<int, RunRecord> runs_;
  std::map<int, std::shared_ptr<Job>> jobs_;
  int next_id_ = 1;
};

}  // namespace flexdyn::workbench
