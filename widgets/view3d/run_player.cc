#include "widgets/view3d/run_player.h"

#include <algorithm>
#include <exception>

#include "widgets/view3d/view3d.h"

namespace flexdyn::view3d {
namespace {
constexpr int kFrameInterval_ms = 33;      // ~30 frames per second
constexpr int kLiveGrace_ms = 2000;        // at the end, keep playing if rows came this recently
}  // namespace

RunPlayer::RunPlayer(View3d* view, QObject* parent) : QObject(parent), view_(view) {
  timer_.setInterval(kFrameInterval_ms);
  connect(&timer_, &QTimer::timeout, this, &RunPlayer::tick);
}

RunPlayer::~RunPlayer() = default;

void RunPlayer::setModel(std::shared_ptr<const Model> model) { setRun(std::move(model), nullptr); }

void RunPlayer::setRun(std::shared_ptr<const Model> model,
                       std::shared_ptr<const integration::TimeHistory> history) {
  setPlaying(false);
  model_ = std::move(model);
  history_ = std::move(history);
  evaluator_ = model_ ? std::make_unique<dynamics::PoseEvaluator>(model_) : nullptr;
  num_rows_ = 0;
  row_ = -1;
  t_s_ = 0.0;
  since_growth_.start();
  if (history_) timer_.start();  // also polls a growing history while paused
  else timer_.stop();
  checkGrowth();
  if (num_rows_ > 0) showRow(0);
  else showInitialState();
  emit rangeChanged(startTime(), endTime());
  emit timeChanged(t_s_);
}

double RunPlayer::rowTime(int i) const { return history_->Row(i)(0); }

double RunPlayer::startTime() const { return num_rows_ > 0 ? rowTime(0) : 0.0; }

double RunPlayer::endTime() const { return num_rows_ > 0 ? rowTime(num_rows_ - 1) : 0.0; }

int RunPlayer::rowAtOrBefore(double t_s) const {
  // Rows are in increasing time: the last row with t <= t_s (row 0 if t_s is before it).
  int lo = 0, hi = num_rows_ - 1;
  while (lo < hi) {
    const int mid = lo + (hi - lo + 1) / 2;
    if (rowTime(mid) <= t_s) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

void RunPlayer::showInitialState() {
  if (!evaluator_) return;
  try {
    view_->showPose(evaluator_->Evaluate(0.0, model_->initial_state()));
  } catch (const std::exception& e) {
    view_->setStatusText(tr("cannot show the initial state: %1").arg(e.what()));
  }
}

void RunPlayer::showRow(int i) {
  if (!evaluator_ || i < 0 || i >= num_rows_) return;
  if (i == row_ && view_->hasPose()) return;
  try {
    view_->showPose(evaluator_->EvaluateRow(history_->Row(i)));
    row_ = i;
  } catch (const std::exception& e) {
    view_->setStatusText(tr("cannot show row %1: %2").arg(i).arg(e.what()));
  }
}

void RunPlayer::checkGrowth() {
  if (!history_) return;
  const int n = history_->num_rows();
  if (n == num_rows_) return;
  const bool first = num_rows_ == 0;
  num_rows_ = n;
  since_growth_.restart();
  emit rangeChanged(startTime(), endTime());
  if (first && n > 0) {
    showRow(0);
    t_s_ = rowTime(0);
    emit timeChanged(t_s_);
  }
}

void RunPlayer::showTime(double t_s) {
  if (num_rows_ == 0) return;
  t_s_ = std::clamp(t_s, startTime(), endTime());
  showRow(rowAtOrBefore(t_s_));
  emit timeChanged(t_s_);
}

void RunPlayer::refresh() {
  if (row_ < 0) {
    if (num_rows_ > 0) showRow(rowAtOrBefore(t_s_));
    else showInitialState();
    return;
  }
  const int row = row_;
  row_ = -1;  // force a new evaluation
  showRow(row);
}

void RunPlayer::step(int direction) {
  setPlaying(false);
  if (num_rows_ == 0) return;
  const int row = std::clamp((row_ < 0 ? 0 : row_) + (direction < 0 ? -1 : 1), 0, num_rows_ - 1);
  t_s_ = rowTime(row);
  showRow(row);
  emit timeChanged(t_s_);
}

void RunPlayer::setPlaying(bool playing) {
  if (playing && num_rows_ == 0) playing = false;
  if (playing == playing_) return;
  playing_ = playing;
  if (playing_ && t_s_ >= endTime() && since_growth_.elapsed() > kLiveGrace_ms) {
    t_s_ = startTime();  // play again from the start
  }
  view_->setFrameTimeStep(playing_ ? speed_ * kFrameInterval_ms * 1e-3 : 0.0);
  view_->setAnimating(playing_);
  wall_.start();
  emit playingChanged(playing_);
  if (!playing_) refresh();  // still picture: true wheel angles, full resolution
}

void RunPlayer::setSpeed(double speed) {
  speed_ = speed > 0.0 ? speed : 1.0;
  if (playing_) view_->setFrameTimeStep(speed_ * kFrameInterval_ms * 1e-3);
}

void RunPlayer::setLoop(bool loop) { loop_ = loop; }

void RunPlayer::tick() {
  checkGrowth();
  if (!playing_) return;
  const double dt_wall_s = wall_.restart() * 1e-3;
  double t = t_s_ + speed_ * dt_wall_s;
  const double t_end = endTime();
  if (t > t_end) {
    if (loop_ && t_end > startTime()) {
      t = startTime();
    } else if (since_growth_.elapsed() <= kLiveGrace_ms) {
      t = t_end;  // live run: wait at its front
    } else {
      showTime(t_end);
      setPlaying(false);
      return;
    }
  }
  showTime(t);
}

}  // namespace flexdyn::view3d
