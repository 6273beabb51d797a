#pragma once
// The Linearization dock (issue 12 §1): operating point (initial state, steady state found by the
// engine, the state of a run at a time, a new run to a time, a state file) and method (accurate
// Richardson default, or the report's quadratic fit), a Linearize button that runs on the
// worker, the result's size, accuracy and staleness, and export like `flexdyn-cli linearize`.
#include <QWidget>

#include "app/workbench/document.h"
#include "app/workbench/linear_analysis.h"
#include "app/workbench/run_manager.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace flexdyn::workbench {

class LinearizationPanel : public QWidget {
  Q_OBJECT
 public:
  enum class PointKind { kInitialState, kEquilibrium, kRunTime, kNewRunTime, kStateFile };

  LinearizationPanel(Document* document, RunManager* runs, LinearAnalysis* analysis,
                     QWidget* parent = nullptr);

  /// Linearizes with the panel's settings. False (with the reason shown) if the settings are
  /// incomplete (no run selected, unreadable state file, model with errors).
  bool linearize();
  /// "Linearize here": the state of run `run_id` at its row at or before t_s.
  bool linearizeAtRun(int run_id, double t_s);

  void setPointKind(PointKind kind);
  void setTime(double t_s);
  void setStateFile(const QString& path);
  void setMethod(linear::LinearizationOptions::Method method);
  QLabel* summaryLabel() const { return summary_; }
  QPushButton* linearizeButton() const { return linearize_button_; }

 private:
  void refreshRuns();
  void updateSummary();
  void exportModel();
  bool requestFor(LinearizationRequest* request, QString* error) const;

  Document* document_;
  RunManager* runs_;
  LinearAnalysis* analysis_;
  QComboBox* point_;
  QComboBox* run_;
  QDoubleSpinBox* time_;
  QLineEdit* state_file_;
  QComboBox* method_;
  QSpinBox* digits_;
  QPushButton* linearize_button_;
  QPushButton* export_button_;
  QProgressBar* busy_;
  QLabel* summary_;
};

}  // namespace flexdyn::workbench
