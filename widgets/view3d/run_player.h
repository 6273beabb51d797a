#pragma once
// Plays a run in the 3-D view: keeps the playback time, finds the output row at or just before
// it (a binary search over the history's own rows: no cache of the run, so the first frame is
// shown at once and a growing history is fine), evaluates that row's pose with its own
// PoseEvaluator and hands it to the View3d.

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <memory>

#include "core/dynamics/system_pose.h"
#include "core/integration/time_history.h"
#include "core/model/model.h"

namespace flexdyn::view3d {

class View3d;

class RunPlayer : public QObject {
  Q_OBJECT

 public:
  explicit RunPlayer(View3d* view, QObject* parent = nullptr);
  ~RunPlayer() override;

  /// No run: shows the model's initial state at t = 0.
  void setModel(std::shared_ptr<const Model> model);
  /// Plays `history` (rows in integration::OutputColumns(*model) order; it may still grow).
  /// Shows its first row, or the initial state until a row arrives.
  void setRun(std::shared_ptr<const Model> model, std::shared_ptr<const integration::TimeHistory> history);

  double time() const { return t_s_; }
  double startTime() const;
  double endTime() const;  ///< time of the last row so far, s
  int currentRow() const { return row_; }  ///< -1: the initial state is shown
  bool isPlaying() const { return playing_; }
  double speed() const { return speed_; }
  bool loops() const { return loop_; }
  /// Milliseconds between frames while playing.
  int frameInterval() const { return timer_.interval(); }

 public slots:
  void setPlaying(bool playing);
  void play() { setPlaying(true); }
  void pause() { setPlaying(false); }
  void step(int direction);  ///< one output row back (-1) or forward (+1); pauses
  /// Shows the row at or just before t_s (clamped to the rows so far).
  void showTime(double t_s);
  void setSpeed(double speed);  ///< multiple of real time
  void setLoop(bool loop);
  /// Shows the current row again (e.g. after a mode animation).
  void refresh();

 signals:
  void timeChanged(double t_s);
  void rangeChanged(double t0_s, double t1_s);
  void playingChanged(bool playing);

 private:
  void tick();
  void checkGrowth();
  double rowTime(int i) const;
  int rowAtOrBefore(double t_s) const;
  void showRow(int i);
  void showInitialState();

  View3d* view_;
  std::shared_ptr<const Model> model_;
  std::shared_ptr<const integration::TimeHistory> history_;
  std::unique_ptr<dynamics::PoseEvaluator> evaluator_;
  QTimer timer_;
  QElapsedTimer wall_, since_growth_;
  int num_rows_ = 0;
  int row_ = -1;
  double t_s_ = 0.0, speed_ = 1.0;
  bool playing_ = false, loop_ = false;
};

}  // namespace flexdyn::view3d
