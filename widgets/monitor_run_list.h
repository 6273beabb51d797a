#pragma once
// MonitorRunList: the runs of a RunSeriesSet as a list with their palette colour; the check box
// shows/hides a run, "Remove" removes the selected run. Edits go to the set, so every view of it
// follows.

#include <QWidget>

class QListWidget;
class QListWidgetItem;
class QPushButton;

namespace flexdyn::widgets {

class RunSeriesSet;

class MonitorRunList : public QWidget {
  Q_OBJECT

 public:
  explicit MonitorRunList(RunSeriesSet* runs, QWidget* parent = nullptr);
  QListWidget* list() const { return list_; }

 private:
  void rebuild();

  RunSeriesSet* runs_;
  QListWidget* list_;
  QPushButton* remove_;
  bool rebuilding_ = false;  // re-entrancy guard: item edits while rebuilding are not user edits
};

}  // namespace flexdyn::widgets
