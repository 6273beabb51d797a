#pragma once
// The run side of the workbench window: the Runs dock (RunPanel), the live monitors, the
// channel browser and the 3-D view, and the wiring between them: a run started in the Runs dock
// appears in the plots as it goes, the selected run plays in the 3-D view, and the plots' time
// cursor and the playback time follow each other.
#include <QList>
#include <QObject>

#include "app/workbench/document.h"
#include "app/workbench/run_manager.h"

class QDockWidget;
class QMainWindow;
class QMenu;

namespace flexdyn::widgets {
class ChannelBrowser;
class MonitorPanel;
class RunSeriesSet;
}  // namespace flexdyn::widgets

namespace flexdyn::workbench {

class RunPanel;

class RunDocks : public QObject {
  Q_OBJECT
 public:
  /// Adds the docks to `window` and a "Run" menu to its menu bar.
  RunDocks(Document* document, QMainWindow* window);
  ~RunDocks() override;

  RunManager* runs() { return &runs_; }
  RunPanel* runPanel() { return run_panel_; }
  QDockWidget* runsDock() { return runs_dock_; }
  widgets::RunSeriesSet* plottedRuns() { return series_; }
  widgets::MonitorPanel* monitors() { return monitors_; }
  widgets::ChannelBrowser* channels() { return channels_; }
  /// Every dock added here, for the View menu.
  QList<QDockWidget*> docks() const { return docks_; }
  /// The time shown by the plots' cursors (and, when present, the 3-D view), s.
  void setTime(double t_s);
  /// The last time set by setTime (0 before any), s.
  double time() const { return time_s_; }

 signals:
  /// A plot was clicked at time t_s (the linked time cursor).
  void timeClicked(double t_s);

 private:
  void onRunStarted(int id);
  void onRunFinished(int id);
  QDockWidget* addDock(const QString& title, const QString& name, QWidget* widget,
                       Qt::DockWidgetArea area);

  Document* document_;
  QMainWindow* window_;
  RunManager runs_;
  RunPanel* run_panel_ = nullptr;
  QDockWidget* runs_dock_ = nullptr;
  widgets::RunSeriesSet* series_ = nullptr;
  widgets::MonitorPanel* monitors_ = nullptr;
  widgets::ChannelBrowser* channels_ = nullptr;
  QList<QDockWidget*> docks_;
  double time_s_ = 0.0;
};

}  // namespace flexdyn::workbench
