#pragma once
// Playback controls of the 3-D view: play/pause, step back/forward, a scrub slider, speed
// (x0.1 to x100 of real time), loop and the time readout. It only reports what the user did;
// RunPlayer decides what is shown.

#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace flexdyn::view3d {

class PlaybackBar : public QWidget {
  Q_OBJECT

 public:
  explicit PlaybackBar(QWidget* parent = nullptr);

  double speed() const;
  bool loops() const;
  bool isPlaying() const;
  double time() const { return t_s_; }

  // For tests: the controls.
  QToolButton* playButton() const { return play_; }
  QToolButton* stepBackButton() const { return step_back_; }
  QToolButton* stepForwardButton() const { return step_forward_; }
  QSlider* slider() const { return slider_; }
  QComboBox* speedBox() const { return speed_; }
  QCheckBox* loopBox() const { return loop_; }
  QLabel* timeLabel() const { return time_label_; }

 public slots:
  /// The times the slider spans, s (a growing run widens it).
  void setTimeRange(double t0_s, double t1_s);
  /// Moves slider and readout to t_s without emitting timeScrubbed.
  void setTime(double t_s);
  /// Shows the play/pause state without emitting playToggled.
  void setPlaying(bool playing);
  /// Selects the nearest speed entry.
  void setSpeed(double speed);

 signals:
  void playToggled(bool playing);
  void stepRequested(int direction);  ///< -1 back, +1 forward (one output row)
  void timeScrubbed(double t_s);
  void speedChanged(double speed);
  void loopToggled(bool loop);

 private:
  void updateReadout();
  double sliderTime(int value) const;

  QToolButton *play_, *step_back_, *step_forward_;
  QSlider* slider_;
  QComboBox* speed_;
  QCheckBox* loop_;
  QLabel* time_label_;
  double t0_s_ = 0.0, t1_s_ = 0.0, t_s_ = 0.0;
  bool updating_ = false;  ///< re-entrancy guard: programmatic changes emit nothing
};

}  // namespace flexdyn::view3d
