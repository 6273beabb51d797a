#pragma once
// The workbench's 3-D view in one widget: View3d, its toolbar and the PlaybackBar, with the
// RunPlayer (run poses) and the ModeAnimator (mode shapes) that feed it. The one entry point
// for the application.

#include <QWidget>
#include <memory>
#include <vector>

#include "core/integration/time_history.h"
#include "core/linear/mode_deformation.h"
#include "core/model/model.h"
#include "core/model/model_spec.h"
#include "widgets/view3d/frame_export.h"

namespace flexdyn::view3d {

class ModeAnimator;
class PlaybackBar;
class RunPlayer;
class View3d;
class View3dToolBar;

class View3dPanel : public QWidget {
  Q_OBJECT

 public:
  explicit View3dPanel(QWidget* parent = nullptr);
  ~View3dPanel() override;

  /// Shows `model` (compiled from `spec`: geometry, FE triangles) in its initial state.
  void setModel(std::shared_ptr<const Model> model, const ModelSpec& spec);
  /// Plays `history`, a run of `model` (it may still be growing); shows its first row.
  void setRun(std::shared_ptr<const Model> model, const ModelSpec& spec,
              std::shared_ptr<const integration::TimeHistory> history);
  /// Animates one mode (its FE bodies' deformations) at `amplitude` times the mode shape;
  /// pauses playback. stopMode() shows the run pose again.
  void showMode(const std::vector<linear::BodyModeDeformation>& deformations, double amplitude);
  void stopMode();

  /// Writes the view as PNG without a dialog.
  bool saveScreenshot(const QString& path);
  /// Writes the playback as PNG frames into `dir` (see ExportFrameSequence); starts the MP4
  /// encoding into dir/playback.mp4 when ffmpeg is on PATH. Returns the frame count or -1.
  int exportFrames(const QString& dir, const FrameExportOptions& options, QString* error);

  View3d* view() const { return view_; }
  View3dToolBar* toolBar() const { return toolbar_; }
  PlaybackBar* playbackBar() const { return bar_; }
  RunPlayer* player() const { return player_; }
  ModeAnimator* modeAnimator() const { return modes_; }

 public slots:
  /// Moves the view to the run's row at or just before t_s (e.g. a click on a plot).
  void showTime(double t_s);

 signals:
  void timeChanged(double t_s);
  /// The MP4 encoding started by exportFrames() ended: `ok`, and the file or ffmpeg's message.
  void mp4Finished(bool ok, const QString& path_or_error);

 private:
  void setScene(const Model& model, const ModelSpec& spec);
  void onScreenshotRequested();
  void onExportFramesRequested();

  View3d* view_;
  View3dToolBar* toolbar_;
  PlaybackBar* bar_;
  RunPlayer* player_;
  ModeAnimator* modes_;
};

}  // namespace flexdyn::view3d
