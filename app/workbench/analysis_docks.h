#pragma once
// The analysis side of the workbench window (issue 12): the document's LinearAnalysis and the
// Linearization, Eigenvalues and Transfer functions docks, with an "Analysis" menu. The selected mode is offered to
// the 3-D view through modeSelected().
#include <QList>
#include <QObject>

#include "app/workbench/document.h"
#include "app/workbench/linear_analysis.h"
#include "app/workbench/run_manager.h"

class QDockWidget;
class QMainWindow;

namespace flexdyn::workbench {

class EigenPanel;
class LinearizationPanel;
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
  QList<QDockWidget*> docks_;
};

}  // namespace flexdyn::workbench
