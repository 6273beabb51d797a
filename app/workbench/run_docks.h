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
  /// Every dock added here, for the View menu.
  QList<QDockWidget*> docks() const;

 private:
  void onRunStarted(int id);
  void onRunFinished(int id);

  Document* document_;
  QMainWindow* window_;
  RunManager runs_;
  RunPanel* run_panel_ = nullptr;
  QDockWidget* runs_dock_ = nullptr;
};

}  // namespace flexdyn::workbench
