#pragma once
// The Runs dock: Run / Cancel / Re-run / Options / Export CSV / Open results, a progress bar
// with simulated time, wall time and the estimated time left of the current run, the core's
// message when a run fails or is cancelled, and the run list (name, status, t reached,
// duration, options; a check box shows the run in the plots). It starts runs of the document's
// model through RunManager and never waits for one.
#include <QTimer>
#include <QWidget>

#include "app/workbench/document.h"
#include "app/workbench/run_manager.h"

class QAction;
class QLabel;
class QProgressBar;
class QTableWidget;
class QToolBar;

namespace flexdyn::workbench {

class RunPanel : public QWidget {
  Q_OBJECT
 public:
  RunPanel(Document* document, RunManager* runs, QWidget* parent = nullptr);

  /// Starts a run of the document's current spec with the panel's options; 0 if the model has
  /// errors (the message says so) or has no bodies.
  int startRun();
  /// Cancels the current run (the newest running one).
  void cancelCurrent();
  int currentRun() const { return current_; }
  void setCurrentRun(int id);
  bool isRunVisible(int id) const;

  const RunOptions& options() const { return options_; }
  void setOptions(const RunOptions& options) { options_ = options; }
  /// Options dialog; returns true if the user accepted new options.
  bool editOptions();

  QAction* runAction() const { return run_action_; }
  QAction* cancelAction() const { return cancel_action_; }
  QAction* rerunAction() const { return rerun_action_; }
  QAction* optionsAction() const { return options_action_; }
  QAction* exportAction() const { return export_action_; }
  QAction* openResultsAction() const { return open_results_action_; }
  QProgressBar* progressBar() const { return progress_; }
  QLabel* statusLabel() const { return status_; }
  QTableWidget* runTable() const { return table_; }

 signals:
  /// The run selected in the list (playback, readouts) changed; 0 for none.
  void currentRunChanged(int id);
  void runVisibilityChanged(int id, bool visible);
  /// A line for the status bar.
  void message(const QString& text);

 private:
  void onRunStarted(int id);
  void onRunFinished(int id);
  void onRunRemoved(int id);
  void updateProgress();
  void updateRow(int id);
  int rowOf(int id) const;
  void exportCurrent();
  void openResults();
  void updateActions();

  Document* document_;
  RunManager* runs_;
  RunOptions options_;
  int current_ = 0;
  QTimer progress_timer_;
  QToolBar* toolbar_;
  QAction *run_action_, *cancel_action_, *rerun_action_, *options_action_, *export_action_,
      *open_results_action_, *remove_action_;
  QProgressBar* progress_;
  QLabel* status_;
  QTableWidget* table_;
};

}  // namespace flexdyn::workbench
