#pragma once
// The 3-D view: a QVTKOpenGLNativeWidget showing a SceneLayout at the poses it is given. It maps
// the core's SystemPose onto actors (scene_actors.h) and computes no kinematics. While animating
// or while the camera is dragged it renders at a reduced device-pixel ratio (software GL keeps
// its frame rate), and at full resolution when still.

#include <QImage>
#include <QWidget>
#include <memory>
#include <vtkSmartPointer.h>

#include "core/dynamics/system_pose.h"
#include "widgets/view3d/camera_presets.h"
#include "widgets/view3d/scene_actors.h"
#include "widgets/view3d/scene_layout.h"

class QVTKOpenGLNativeWidget;
class vtkGenericOpenGLRenderWindow;
class vtkRenderer;

namespace flexdyn::view3d {

class View3d : public QWidget {
  Q_OBJECT

 public:
  explicit View3d(QWidget* parent = nullptr);
  ~View3d() override;

  /// Builds the actors of `layout`; the camera is fitted at the next showPose.
  void setScene(const SceneLayout& layout);
  const SceneLayout& layout() const { return layout_; }
  /// Shows `pose` (the bodies of the current layout) and renders.
  void showPose(const dynamics::SystemPose& pose);
  bool hasPose() const { return has_pose_; }
  const dynamics::SystemPose& pose() const { return pose_; }
  /// Body b's FE points at r0 + scale (nodes_B - r0) on its last pose, then renders (modes).
  void showFeNodes(int b, const Eigen::MatrixXd& nodes_B, double scale = 1.0);
  /// Shows the last pose again (e.g. after a mode animation stops).
  void reshowPose();

  const SceneOptions& options() const { return options_; }
  void setOptions(const SceneOptions& options);
  void setExaggeration(double scale);
  void setHingeFramesVisible(bool visible);
  void setSensorFramesVisible(bool visible);
  void setMomentumVisible(bool visible);
  /// Springs, tethers and bushings (force_elements:) and their text lines.
  void setForceElementsVisible(bool visible);
  /// Body whose axis (0, 1, 2 = x, y, z of B) sweeps the nutation cone about H; -1: none.
  void setNutationBody(int body, int axis = 2);
  /// Simulated seconds between displayed frames (0 = still): for the wheel markers.
  void setFrameTimeStep(double dt_s);
  void setStatusText(const QString& text);

  void setCameraPreset(CameraPreset preset);
  /// Back to the last preset, fitted to the scene.
  void resetCamera();
  /// Keeps body b's origin at the centre of the view (-1: fixed camera).
  void setFollowBody(int b);
  int followBody() const { return follow_body_; }

  /// Reduced resolution while true (playback, mode animation); see setReducedPixelRatio.
  void setAnimating(bool animating);
  /// Fraction of the screen's device-pixel ratio used while animating or dragging (0.1..1).
  void setReducedPixelRatio(double fraction);
  /// The device-pixel ratio VTK renders at now.
  double renderPixelRatio() const;
  void render();

  /// The view at full resolution (the widget's size times its device-pixel ratio).
  QImage grabImage();
  /// Writes grabImage() as PNG; false if it cannot be written.
  bool saveScreenshot(const QString& path);

  // For tests and benchmarks.
  const SceneActors& scene() const { return *scene_; }
  int numBodyActors(int b) const { return scene_->body(b).num_actors(); }
  /// User matrix of body b's actor i (shape frame C, or B for the FE mesh) in N.
  Eigen::Matrix4d bodyActorTransform(int b, int i = 0) const;
  /// Body b's FE points as displayed, in N (n x 3, m).
  Eigen::MatrixXd displayedFeNodes_N(int b) const { return scene_->body(b).DisplayedFeNodes_N(); }
  QVTKOpenGLNativeWidget* vtkWidget() const { return vtk_widget_; }
  vtkRenderer* renderer() const;

 signals:
  void renderQualityChanged(bool reduced);

 private:
  void updatePixelRatio();
  void applyCustomPixelRatio(double ratio);  ///< 0: Qt's own
  void onInteractionStart();
  void onInteractionEnd();

  QVTKOpenGLNativeWidget* vtk_widget_;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> render_window_;
  vtkSmartPointer<vtkRenderer> renderer_;
  std::unique_ptr<SceneActors> scene_;
  SceneLayout layout_;
  SceneOptions options_;
  dynamics::SystemPose pose_;
  bool has_pose_ = false;
  bool camera_fitted_ = false;
  CameraPreset preset_ = CameraPreset::kIso;
  int follow_body_ = -1;
  bool animating_ = false, interacting_ = false;
  double reduced_fraction_ = 0.5;
};

}  // namespace flexdyn::view3d
