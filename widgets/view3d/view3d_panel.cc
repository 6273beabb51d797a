#include "widgets/view3d/view3d_panel.h"

#include <QFileDialog>
#include <QMessageBox>
#include <QProcess>
#include <QVBoxLayout>

#include "widgets/view3d/mode_animator.h"
#include "widgets/view3d/playback_bar.h"
#include "widgets/view3d/run_player.h"
#include "widgets/view3d/scene_layout.h"
#include "widgets/view3d/view3d.h"
#include "widgets/view3d/view3d_toolbar.h"

namespace flexdyn::view3d {

View3dPanel::View3dPanel(QWidget* parent) : QWidget(parent) {
  view_ = new View3d(this);
  toolbar_ = new View3dToolBar(view_, this);
  bar_ = new PlaybackBar(this);
  player_ = new RunPlayer(view_, this);
  modes_ = new ModeAnimator(view_, this);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(toolbar_);
  layout->addWidget(view_, 1);
  layout->addWidget(bar_);

  connect(bar_, &PlaybackBar::playToggled, this, [this](bool on) {
    if (on) stopMode();
    player_->setPlaying(on);
  });
  connect(bar_, &PlaybackBar::stepRequested, this, [this](int direction) {
    stopMode();
    player_->step(direction);
  });
  connect(bar_, &PlaybackBar::timeScrubbed, this, &View3dPanel::showTime);
  connect(bar_, &PlaybackBar::speedChanged, player_, &RunPlayer::setSpeed);
  connect(bar_, &PlaybackBar::loopToggled, player_, &RunPlayer::setLoop);
  connect(player_, &RunPlayer::playingChanged, bar_, &PlaybackBar::setPlaying);
  connect(player_, &RunPlayer::rangeChanged, bar_, &PlaybackBar::setTimeRange);
  connect(player_, &RunPlayer::timeChanged, bar_, &PlaybackBar::setTime);
  connect(player_, &RunPlayer::timeChanged, this, &View3dPanel::timeChanged);
  connect(modes_, &ModeAnimator::stopped, player_, &RunPlayer::refresh);
  connect(toolbar_, &View3dToolBar::screenshotRequested, this, &View3dPanel::onScreenshotRequested);
  connect(toolbar_, &View3dToolBar::exportFramesRequested, this, &View3dPanel::onExportFramesRequested);
}

View3dPanel::~View3dPanel() = default;

void View3dPanel::setScene(const Model& model, const ModelSpec& spec) {
  modes_->stop();
  const SceneLayout layout = MakeSceneLayout(model, spec);
  std::vector<std::string> names;
  for (const BodyLayout& b : layout.bodies) names.push_back(b.name);
  view_->setScene(layout);
  toolbar_->setBodyNames(names);
  view_->setExaggeration(toolbar_->exaggeration());
}

void View3dPanel::setModel(std::shared_ptr<const Model> model, const ModelSpec& spec) {
  if (!model) return;
  setScene(*model, spec);
  player_->setModel(std::move(model));
}

void View3dPanel::setRun(std::shared_ptr<const Model> model, const ModelSpec& spec,
                         std::shared_ptr<const integration::TimeHistory> history) {
  if (!model) return;
  setScene(*model, spec);
  player_->setRun(std::move(model), std::move(history));
}

void View3dPanel::showTime(double t_s) {
  stopMode();
  player_->showTime(t_s);
}

void View3dPanel::showMode(const std::vector<linear::BodyModeDeformation>& deformations, double amplitude) {
  player_->pause();
  modes_->start(deformations, amplitude);
}

void View3dPanel::stopMode() { modes_->stop(); }

bool View3dPanel::saveScreenshot(const QString& path) { return view_->saveScreenshot(path); }

int View3dPanel::exportFrames(const QString& dir, const FrameExportOptions& options, QString* error) {
  stopMode();
  const int frames = ExportFrameSequence(player_, view_, dir, options, error);
  if (frames <= 0) return frames;
  if (QProcess* ffmpeg = StartMp4Encoding(dir, options.frames_per_second, dir + "/playback.mp4", this)) {
    view_->setStatusText(tr("encoding %1/playback.mp4 ...").arg(dir));
    connect(ffmpeg, qOverload<int, QProcess::ExitStatus>(&QProcess::finished), this,
            [this, ffmpeg, dir](int code, QProcess::ExitStatus status) {
              const bool ok = status == QProcess::NormalExit && code == 0;
              const QString message = ok ? dir + QStringLiteral("/playback.mp4")
                                         : QString::fromLocal8Bit(ffmpeg->readAllStandardError());
              view_->setStatusText(ok ? tr("wrote %1").arg(message) : tr("ffmpeg failed: %1").arg(message));
              ffmpeg->deleteLater();
              emit mp4Finished(ok, message);
            });
  }
  return frames;
}

void View3dPanel::onScreenshotRequested() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save 3-D view"), QString(), tr("PNG image (*.png)"));
  if (path.isEmpty()) return;
  if (!saveScreenshot(path)) QMessageBox::warning(this, tr("Screenshot"), tr("Cannot write %1").arg(path));
}

void View3dPanel::onExportFramesRequested() {
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Folder for the PNG frames"));
  if (dir.isEmpty()) return;
  FrameExportOptions options;
  options.t0_s = player_->startTime();
  options.t1_s = player_->endTime();
  options.speed = player_->speed();
  QString error;
  if (exportFrames(dir, options, &error) < 0) QMessageBox::warning(this, tr("Export frames"), error);
}

}  // namespace flexdyn::view3d
