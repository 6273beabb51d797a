#pragma once
// The analysis side of the workbench window (issue 12): the document's LinearAnalysis and the
// Linearization, Eigenvalues, Transfer functions, Frequency response, Root locus and Time response docks, with an "Analysis" menu. The selected mode is offered to
// the 3-D view through modeSelected().
#include <QList>
#include <QObject>

#include "app/workbench/document.h"
#include "app/workbench/linear_analysis.h"
#include "app/workbench/run_manager.h"

class QDockWidget;
class QMainWindow;

namespace flexdyn::widgets {
class RootLocusWidget;
}  // namespace flexdyn::widgets

namespace flexdyn::workbench {

class EigenPanel;
class LinearizationPanel;
class FrequencyPanel;
class TimeResponsePanel;
class TransferFunctionPanel;

class AnalysisDocks : public QObject {
  Q_OBJECT
 public:
  AnalysisDocks(Document* document, RunManager* runs, QMainWindow* window);
  ~AnalysisDocks() override;

  LinearAnalysis* analysis() { return &analysis_; }
  LinearizationPanel* linearizationPanel() { return linearization_; }
  EigenPanel* eigenPanel() { return eigen_; }
  TransferFunctionPanel* transferFunctionPanel() { return tf_; }
  FrequencyPanel* frequencyPanel() { return frequency_; }
  TimeResponsePanel* timeResponsePanel() { return time_response_; }
  widgets::RootLocusWidget* rootLocus() { return root_locus_; }
  QList<QDockWidget*> docks() const { return docks_; }

 signals:
  /// A mode of the current linear model was picked (index into LinearModel::modes).
  void modeSelected(int index);

 private:
  QDockWidget* addDock(const QString& title, const QString& name, QWidget* widget);

  Document* document_;
  QMainWindow* window_;
  LinearAnalysis analysis_;
  LinearizationPanel* linearization_ = nullptr;
  EigenPanel* eigen_ = nullptr;
  TransferFunctionPanel* tf_ = nullptr;
  FrequencyPanel* frequency_ = nullptr;
  TimeResponsePanel* time_response_ = nullptr;
  widgets::RootLocusWidget* root_locus_ = nullptr;
  QList<QDockWidget*> docks_;
};

}  // namespace flexdyn::workbench
