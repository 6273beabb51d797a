#include "app/workbench/analysis_docks.h"

#include <QDockWidget>
#include <QMainWindow>
#include <QMenuBar>

#include "app/workbench/eigen_panel.h"
#include "app/workbench/frequency_panel.h"
#include "app/workbench/linearization_panel.h"
#include "app/workbench/time_response_panel.h"
#include "app/workbench/transfer_function_panel.h"
#include "widgets/analysis/root_locus_widget.h"

namespace flexdyn::workbench {

AnalysisDocks::AnalysisDocks(Document* document, RunManager* runs, QMainWindow* window)
    : QObject(window), document_(document), window_(window) {
  linearization_ = new LinearizationPanel(document_, runs, &analysis_);
  eigen_ = new EigenPanel(&analysis_);
  QDockWidget* linearization = addDock(tr("Linearization"), QStringLiteral("linearizationDock"), linearization_);
  QDockWidget* eigen = addDock(tr("Eigenvalues"), QStringLiteral("eigenDock"), eigen_);
  tf_ = new TransferFunctionPanel(&analysis_);
  QDockWidget* tf = addDock(tr("Transfer functions"), QStringLiteral("transferFunctionDock"), tf_);
  frequency_ = new FrequencyPanel(tf_);
  QDockWidget* frequency = addDock(tr("Frequency response"), QStringLiteral("frequencyDock"), frequency_);
  root_locus_ = new widgets::RootLocusWidget;
  QDockWidget* locus = addDock(tr("Root locus"), QStringLiteral("rootLocusDock"), root_locus_);
  window_->tabifyDockWidget(linearization, eigen);
  window_->tabifyDockWidget(linearization, tf);
  window_->tabifyDockWidget(linearization, frequency);
  time_response_ = new TimeResponsePanel(&analysis_, runs);
  QDockWidget* time_response = addDock(tr("Time response"), QStringLiteral("timeResponseDock"), time_response_);
  window_->tabifyDockWidget(linearization, locus);
  window_->tabifyDockWidget(linearization, time_response);
  // The root locus is of the current transfer function, as the loop L (1 + k L = 0).
  connect(tf_, &TransferFunctionPanel::currentChanged, this, [this]() {
    if (tf_->current() != nullptr) root_locus_->setLoop(tf_->current()->siso);
  });
  linearization->raise();

  QMenu* menu = window_->menuBar()->addMenu(tr("&Analysis"));
  menu->addAction(tr("&Linearize"), linearization_, [this]() { linearization_->linearize(); },
                  QKeySequence(Qt::Key_F6));
  menu->addAction(tr("&Eigenvalues"), eigen, [eigen]() {
    eigen->show();
    eigen->raise();
  });

  connect(document_, &Document::specChanged, &analysis_, &LinearAnalysis::markStale);
  connect(document_, &Document::replaced, &analysis_, &LinearAnalysis::markStale);
  connect(eigen_, &EigenPanel::modeSelected, this, &AnalysisDocks::modeSelected);
}

AnalysisDocks::~AnalysisDocks() = default;

QDockWidget* AnalysisDocks::addDock(const QString& title, const QString& name, QWidget* widget) {
  auto* dock = new QDockWidget(title, window_);
  dock->setObjectName(name);
  dock->setWidget(widget);
  window_->addDockWidget(Qt::RightDockWidgetArea, dock);
  docks_ << dock;
  return dock;
}

}  // namespace flexdyn::workbench
