#include "app/workbench/run_docks.h"

#include <QDockWidget>
#include <QMainWindow>
#include <QMenuBar>
#include <QStatusBar>
#include <QToolBar>

#include "app/workbench/run_panel.h"
#include "widgets/channel_browser.h"
#include "widgets/monitor_panel.h"
#include "widgets/run_series_set.h"

namespace flexdyn::workbench {

RunDocks::RunDocks(Document* document, QMainWindow* window)
    : QObject(window), document_(document), window_(window) {
  run_panel_ = new RunPanel(document_, &runs_);
  runs_dock_ = addDock(tr("Runs"), QStringLiteral("runsDock"), run_panel_, Qt::BottomDockWidgetArea);
  series_ = new widgets::RunSeriesSet(this);
  // 10 plot updates a second while a run goes (the range is 10-30): each update copies
  // the new rows under the history's lock and repaints the plots; at 20 Hz this slowed the run
  // itself by ~6 % on 2 cores, at 10 Hz by less (docs/performance.md).
  series_->setPollInterval_ms(100);
  monitors_ = new widgets::MonitorPanel(series_);
  channels_ = new widgets::ChannelBrowser(series_);
  QDockWidget* monitors = addDock(tr("Monitors"), QStringLiteral("monitorsDock"), monitors_,
                                  Qt::RightDockWidgetArea);
  QDockWidget* channels = addDock(tr("Channels"), QStringLiteral("channelsDock"), channels_,
                                  Qt::RightDockWidgetArea);
  window_->tabifyDockWidget(monitors, channels);
  // A run shows its monitors.
  connect(&runs_, &RunManager::runStarted, monitors, [monitors]() {
    monitors->show();
    monitors->raise();
  });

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
  connect(&runs_, &RunManager::runRemoved, series_, &widgets::RunSeriesSet::removeRun);
  connect(run_panel_, &RunPanel::runVisibilityChanged, series_, &widgets::RunSeriesSet::setRunVisible);
  // One time cursor: a click in any plot moves all of them (and the 3-D view, via timeClicked).
  connect(monitors_, &widgets::MonitorPanel::timeClicked, this, &RunDocks::timeClicked);
  connect(channels_, &widgets::ChannelBrowser::timeClicked, this, &RunDocks::timeClicked);
  connect(this, &RunDocks::timeClicked, this, &RunDocks::setTime);
}

RunDocks::~RunDocks() = default;

QDockWidget* RunDocks::addDock(const QString& title, const QString& name, QWidget* widget,
                               Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, window_);
  dock->setObjectName(name);
  dock->setWidget(widget);
  window_->addDockWidget(area, dock);
  docks_ << dock;
  return dock;
}

void RunDocks::setTime(double t_s) {
  time_s_ = t_s;
  monitors_->setTimeCursor(t_s);
  channels_->setTimeCursor(t_s);
}

void RunDocks::onRunStarted(int id) {
  const RunRecord* record = runs_.run(id);
  if (record == nullptr || !record->history) return;
  // Rows are plotted as they arrive (the set polls live runs 20 times a second).
  series_->addRun(id, record->name, record->history);
  series_->setRunLive(id, runs_.isRunning(id));
}

void RunDocks::onRunFinished(int id) {
  if (series_->run(id) != nullptr) series_->setRunLive(id, false);  // one final update
}

}  // namespace flexdyn::workbench
