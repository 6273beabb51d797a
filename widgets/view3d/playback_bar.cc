#include "widgets/view3d/playback_bar.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <algorithm>
#include <cmath>

namespace flexdyn::view3d {
namespace {
constexpr int kSliderSteps = 10000;
const double kSpeeds[] = {0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100};
}  // namespace

PlaybackBar::PlaybackBar(QWidget* parent) : QWidget(parent) {
  auto make_button = [this](QStyle::StandardPixmap icon, const QString& tip) {
    auto* button = new QToolButton(this);
    button->setIcon(style()->standardIcon(icon));
    button->setToolTip(tip);
    button->setAutoRaise(true);
    return button;
  };
  step_back_ = make_button(QStyle::SP_MediaSkipBackward, tr("Step back one output row"));
  play_ = make_button(QStyle::SP_MediaPlay, tr("Play / pause"));
  play_->setCheckable(true);
  step_forward_ = make_button(QStyle::SP_MediaSkipForward, tr("Step forward one output row"));
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setRange(0, kSliderSteps);
  slider_->setToolTip(tr("Playback time"));
  speed_ = new QComboBox(this);
  for (double s : kSpeeds) speed_->addItem(QStringLiteral("\u00d7%1").arg(s), s);
  speed_->setCurrentIndex(3);
  speed_->setToolTip(tr("Playback speed, multiple of real time"));
  loop_ = new QCheckBox(tr("Loop"), this);
  time_label_ = new QLabel(this);
  time_label_->setMinimumWidth(150);
  time_label_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);

  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(step_back_);
  layout->addWidget(play_);
  layout->addWidget(step_forward_);
  layout->addWidget(slider_, 1);
  layout->addWidget(time_label_);
  layout->addWidget(speed_);
  layout->addWidget(loop_);

  connect(play_, &QToolButton::toggled, this, [this](bool on) {
    play_->setIcon(style()->standardIcon(on ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    if (!updating_) emit playToggled(on);
  });
  connect(step_back_, &QToolButton::clicked, this, [this] { emit stepRequested(-1); });
  connect(step_forward_, &QToolButton::clicked, this, [this] { emit stepRequested(+1); });
  connect(slider_, &QSlider::valueChanged, this, [this](int value) {
    if (updating_) return;
    t_s_ = sliderTime(value);
    updateReadout();
    emit timeScrubbed(t_s_);
  });
  connect(speed_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this] { if (!updating_) emit speedChanged(speed()); });
  connect(loop_, &QCheckBox::toggled, this, [this](bool on) { if (!updating_) emit loopToggled(on); });
  updateReadout();
}

double PlaybackBar::speed() const { return speed_->currentData().toDouble(); }
bool PlaybackBar::loops() const { return loop_->isChecked(); }
bool PlaybackBar::isPlaying() const { return play_->isChecked(); }

double PlaybackBar::sliderTime(int value) const {
  return t0_s_ + (t1_s_ - t0_s_) * value / kSliderSteps;
}

void PlaybackBar::setTimeRange(double t0_s, double t1_s) {
  t0_s_ = t0_s;
  t1_s_ = std::max(t0_s, t1_s);
  setTime(t_s_);
}

void PlaybackBar::setTime(double t_s) {
  t_s_ = t_s;
  const double span = t1_s_ - t0_s_;
  const int value = span > 0.0 ? static_cast<int>(std::lround((t_s - t0_s_) / span * kSliderSteps)) : 0;
  updating_ = true;
  slider_->setValue(std::clamp(value, 0, kSliderSteps));
  updating_ = false;
  updateReadout();
}

void PlaybackBar::setPlaying(bool playing) {
  updating_ = true;
  play_->setChecked(playing);
  updating_ = false;
}

void PlaybackBar::setSpeed(double speed) {
  int best = 0;
  for (int i = 0; i < speed_->count(); ++i)
    if (std::abs(std::log(speed_->itemData(i).toDouble() / speed)) <
        std::abs(std::log(speed_->itemData(best).toDouble() / speed)))
      best = i;
  updating_ = true;
  speed_->setCurrentIndex(best);
  updating_ = false;
}

void PlaybackBar::updateReadout() {
  time_label_->setText(QStringLiteral("%1 / %2 s").arg(t_s_, 0, 'f', 3).arg(t1_s_, 0, 'f', 3));
}

}  // namespace flexdyn::view3d
