#pragma once
// Export of a playback as a PNG frame sequence (frame_00000.png, ...) and, when `ffmpeg` is on
// PATH, an MP4 encoded from it. Plain functions; a dialog only picks the folder. The frame loop
// runs on the GUI thread (each frame is rendered and read back); the encoding runs in a
// QProcess and does not block.

#include <QString>

class QProcess;
class QObject;

namespace flexdyn::view3d {

class RunPlayer;
class View3d;

struct FrameExportOptions {
  double t0_s = 0.0, t1_s = 0.0;     ///< span of the run to export
  double frames_per_second = 30.0;   ///< of the video
  double speed = 1.0;                ///< simulated seconds per video second
};

/// Shows t0, t0 + speed / fps, ... <= t1 with `player` and writes each view image into `dir`
/// (created if needed). Returns the number of frames written; on failure -1 with *error set.
int ExportFrameSequence(RunPlayer* player, View3d* view, const QString& dir,
                        const FrameExportOptions& options, QString* error);

/// Path of ffmpeg on PATH, or "" if there is none.
QString FindFfmpeg();

/// Starts `ffmpeg` encoding dir/frame_%05d.png at `frames_per_second` into mp4_path (H.264,
/// yuv420p). Returns the started process (child of `parent`; watch QProcess::finished), or
/// nullptr when ffmpeg is not found.
QProcess* StartMp4Encoding(const QString& dir, double frames_per_second, const QString& mp4_path,
                           QObject* parent);

}  // namespace flexdyn::view3d
