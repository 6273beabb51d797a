#pragma once
// RunSeriesSet: the runs the GUI shows, each with its RunSeries cache, a colour from the run
// palette, a visible flag and a live flag. While any run is live a QTimer polls the live caches
// (20 Hz by default) and says which runs got new rows; MonitorPanel and ChannelBrowser observe one
// shared set, so each row is copied from the history once for all plots.

#include <QColor>
#include <QList>
#include <QObject>
#include <QPen>
#include <QString>
#include <QTimer>
#include <map>
#include <memory>

#include "core/integration/time_history.h"
#include "widgets/run_series.h"

namespace flexdyn::widgets {

/// Colour `slot` of the run palette (Tableau-10; cycles after 10).
QColor RunPaletteColor(int slot);

/// Pen for component `component` (0, 1, 2, ...) of a run drawn in `run_color`: one colour per
/// run, told apart within the run by dash pattern and shade (solid, dashed, dotted, dash-dot...).
QPen RunComponentPen(const QColor& run_color, int component);

struct RunEntry {
  int id = -1;
  QString name;
  QColor color;
  bool visible = true;
  bool live = false;
  std::shared_ptr<RunSeries> series;
};

class RunSeriesSet : public QObject {
  Q_OBJECT

 public:
  explicit RunSeriesSet(QObject* parent = nullptr);
  ~RunSeriesSet() override;

  /// Adds run `run_id` (replacing a run with that id), caching the rows already in `history`
  /// (its columns must be set). The run starts not live: call setRunLive(id, true) to poll it.
  /// Throws std::invalid_argument on a null history.
  void addRun(int run_id, const QString& name,
              std::shared_ptr<const integration::TimeHistory> history);
  /// live: poll the run's history until set false; false: one final update now.
  void setRunLive(int run_id, bool live);
  void removeRun(int run_id);
  void setRunVisible(int run_id, bool visible);

  /// Run ids in the order they were added.
  QList<int> runIds() const { return order_; }
  /// nullptr if there is no such run.
  const RunEntry* run(int run_id) const;
  bool isAnyRunLive() const;

  void setPollInterval_ms(int interval_ms) { timer_.setInterval(interval_ms); }
  int pollInterval_ms() const { return timer_.interval(); }
  /// Updates the live runs' caches now (the timer calls this); returns the rows appended.
  int poll();

 signals:
  void runAdded(int run_id);
  void runAboutToBeRemoved(int run_id);
  void runVisibilityChanged(int run_id, bool visible);
  void runLiveChanged(int run_id, bool live);
  /// The caches of `run_ids` grew.
  void rowsAppended(const QList<int>& run_ids);

 private:
  RunEntry* find(int run_id);
  int freePaletteSlot() const;

  std::map<int, RunEntry> runs_;
  QList<int> order_;
  QTimer timer_;
};

}  // namespace flexdyn::widgets
