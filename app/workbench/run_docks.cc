#include "app/workbench/run_docks.h"

#include <QDockWidget>
#include <QMainWindow>
#include <QMenuBar>
#include <QStatusBar>
#include <QToolBar>

#include "app/workbench/run_panel.h"

namespace flexdyn::workbench {

RunDocks::RunDocks(Document* document, QMainWindow* window)
    : QObject(window), document_(document), window_(window) {
  run_panel_ = new RunPanel(document_, &runs_);
  runs_dock_ = new QDockWidget(tr("Runs"), window_);
  runs_dock_->setObjectName(QStringLiteral("runsDock"));
  runs_dock_->setWidget(run_panel_);
  window_->addDockWidget(Qt::BottomDockWidgetArea, runs_dock_);

  QMenu* menu = window_->menuBar()->addMenu(tr("&Run"));
  for (QAction* action : {run_panel_->runAction(), run_panel_->cancelAction(),
                          run_panel_->rerunAction(), run_panel_->optionsAction()})
    menu->addAction(action);
  menu->addSeparator();
  menu->addAction(run_panel_->exportAction());
  menu->addAction(run_panel_->openResultsAction());
  QToolBar* bar = window_->addToolBar(tr("Run"));
  bar->setObjectName(QStringLiteral("runToolBar"));
  bar->addAction(run_panel_->runAction());
  bar->addAction(run_panel_->cancelAction());

  connect(run_panel_, &RunPanel::message, window_,
          [this](const QString& text) { window_->statusBar()->showMessage(text, 8000); });
  connect(&runs_, &RunManager::runStarted, this, &RunDocks::onRunStarted);
  connect(&runs_, &RunManager::runFinished, this, &RunDocks::onRunFinished);
}

RunDocks::~RunDocks() = default;

QList<QDockWidget*> RunDocks::docks() const { return {runs_dock_}; }

void RunDocks::onRunStarted(int id) {}

void RunDocks::onRunFinished(int id) {}

}  // namespace flexdyn::workbench
