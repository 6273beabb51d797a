#include "widgets/view3d/frame_export.h"

#include <QDir>
#include <QImage>
#include <QProcess>
#include <QStandardPaths>
#include <cmath>

#include "widgets/view3d/run_player.h"
#include "widgets/view3d/view3d.h"

namespace flexdyn::view3d {

int ExportFrameSequence(RunPlayer* player, View3d* view, const QString& dir,
                        const FrameExportOptions& options, QString* error) {
  if (!(options.frames_per_second > 0.0) || !(options.speed > 0.0) || !(options.t1_s >= options.t0_s)) {
    *error = QStringLiteral("frame export: need fps > 0, speed > 0 and t1 >= t0");
    return -1;
  }
  if (!QDir().mkpath(dir)) {
    *error = QStringLiteral("frame export: cannot create folder '%1'").arg(dir);
    return -1;
  }
  const bool was_playing = player->isPlaying();
  player->pause();
  const double dt_s = options.speed / options.frames_per_second;
  const int num_frames = static_cast<int>(std::floor((options.t1_s - options.t0_s) / dt_s + 1e-9)) + 1;
  view->setFrameTimeStep(dt_s);  // wheel markers as they would appear in the video
  int written = 0;
  for (int k = 0; k < num_frames; ++k) {
    player->showTime(options.t0_s + k * dt_s);
    const QString path = QDir(dir).filePath(QStringLiteral("frame_%1.png").arg(k, 5, 10, QLatin1Char('0')));
    if (!view->grabImage().save(path, "PNG")) {
      *error = QStringLiteral("frame export: cannot write '%1'").arg(path);
      written = -1;
      break;
    }
    ++written;
  }
  view->setFrameTimeStep(0.0);
  player->refresh();
  if (was_playing) player->play();
  return written;
}

QString FindFfmpeg() { return QStandardPaths::findExecutable(QStringLiteral("ffmpeg")); }

QProcess* StartMp4Encoding(const QString& dir, double frames_per_second, const QString& mp4_path,
                           QObject* parent) {
  const QString ffmpeg = FindFfmpeg();
  if (ffmpeg.isEmpty()) return nullptr;
  auto* process = new QProcess(parent);
  // Even width and height for yuv420p.
  process->start(ffmpeg, {"-y", "-loglevel", "error", "-framerate", QString::number(frames_per_second), "-i",
                          QDir(dir).filePath("frame_%05d.png"), "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                          "-c:v", "libx264", "-pix_fmt", "yuv420p", mp4_path});
  return process;
}

}  // namespace flexdyn::view3d
