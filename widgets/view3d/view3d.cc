#include "widgets/view3d/view3d.h"

#include <QCoreApplication>
#include <QResizeEvent>
#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>
#include <algorithm>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include "widgets/view3d/vtk_pose.h"

namespace flexdyn::view3d {

View3d::View3d(QWidget* parent) : QWidget(parent) {
  vtk_widget_ = new QVTKOpenGLNativeWidget(this);
  render_window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  vtk_widget_->setRenderWindow(render_window_);
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  renderer_->SetBackground(0.08, 0.09, 0.12);
  renderer_->SetBackground2(0.25, 0.27, 0.33);
  renderer_->GradientBackgroundOn();
  render_window_->AddRenderer(renderer_);
  scene_ = std::make_unique<SceneActors>(renderer_);

  vtkNew<vtkInteractorStyleTrackballCamera> style;
  render_window_->GetInteractor()->SetInteractorStyle(style);
  style->AddObserver(vtkCommand::StartInteractionEvent, this, &View3d::onInteractionStart);
  style->AddObserver(vtkCommand::EndInteractionEvent, this, &View3d::onInteractionEnd);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(vtk_widget_);
  setMinimumSize(200, 150);
}

View3d::~View3d() { scene_.reset(); }

void View3d::setScene(const SceneLayout& layout) {
  layout_ = layout;
  scene_->Build(layout);
  has_pose_ = false;
  camera_fitted_ = false;
  if (follow_body_ >= static_cast<int>(layout.bodies.size())) follow_body_ = -1;
  if (options_.nutation_body >= static_cast<int>(layout.bodies.size())) options_.nutation_body = -1;
  if (!scene_->warnings().empty()) {
    QString text;
    for (const std::string& w : scene_->warnings()) text += QString::fromStdString(w) + "\n";
    setStatusText(text.trimmed());
  }
}

void View3d::showPose(const dynamics::SystemPose& pose) {
  pose_ = pose;
  has_pose_ = true;
  reshowPose();
}

void View3d::reshowPose() {
  if (!has_pose_) return;
  scene_->ShowPose(pose_, options_);
  if (!camera_fitted_) {
    ApplyCameraPreset(renderer_, preset_);
    camera_fitted_ = true;
  }
  if (follow_body_ >= 0 && follow_body_ < static_cast<int>(pose_.bodies.size()))
    MoveFocalPoint(renderer_, pose_.bodies[follow_body_].p_NF_N);
  // Wheel markers shown stroboscopically: say so where the mouse is, too.
  QString notes;
  for (int w = 0; w < scene_->num_wheels(); ++w) {
    const std::string note = scene_->wheel(w).Note(pose_, w);
    if (!note.empty()) notes += QString::fromStdString(note) + "\n";
  }
  vtk_widget_->setToolTip(notes.trimmed());
  render();
}

void View3d::showFeNodes(int b, const Eigen::MatrixXd& nodes_B, double scale) {
  scene_->ShowFeNodes(b, nodes_B, scale);
  render();
}

void View3d::setOptions(const SceneOptions& options) {
  options_ = options;
  reshowPose();
}

void View3d::setExaggeration(double scale) {
  options_.exaggeration = scale;
  reshowPose();
}

void View3d::setHingeFramesVisible(bool visible) {
  options_.hinge_frames = visible;
  reshowPose();
}

void View3d::setSensorFramesVisible(bool visible) {
  options_.sensor_frames = visible;
  reshowPose();
}

void View3d::setMomentumVisible(bool visible) {
  options_.momentum = visible;
  reshowPose();
}

void View3d::setForceElementsVisible(bool visible) {
  options_.force_elements = visible;
  reshowPose();
}

void View3d::setNutationBody(int body, int axis) {
  options_.nutation_body = body;
  options_.nutation_axis = axis;
  reshowPose();
}

void View3d::setFrameTimeStep(double dt_s) { options_.frame_dt_s = dt_s; }

void View3d::setStatusText(const QString& text) {
  scene_->SetStatusText(text.toStdString());
  render();
}

void View3d::setCameraPreset(CameraPreset preset) {
  preset_ = preset;
  ApplyCameraPreset(renderer_, preset);
  if (follow_body_ >= 0 && has_pose_ && follow_body_ < static_cast<int>(pose_.bodies.size()))
    MoveFocalPoint(renderer_, pose_.bodies[follow_body_].p_NF_N);
  render();
}

void View3d::resetCamera() { setCameraPreset(preset_); }

void View3d::setFollowBody(int b) {
  follow_body_ = b;
  reshowPose();
}

void View3d::setAnimating(bool animating) {
  animating_ = animating;
  updatePixelRatio();
}

void View3d::setReducedPixelRatio(double fraction) {
  reduced_fraction_ = std::clamp(fraction, 0.1, 1.0);
  updatePixelRatio();
}

double View3d::renderPixelRatio() const { return vtk_widget_->effectiveDevicePixelRatio(); }

void View3d::updatePixelRatio() {
  const bool reduced = (animating_ || interacting_) && reduced_fraction_ < 1.0;
  const double wanted = reduced ? devicePixelRatioF() * reduced_fraction_ : 0.0;  // 0: Qt's own
  if (vtk_widget_->customDevicePixelRatio() == wanted) return;
  applyCustomPixelRatio(wanted);
  emit renderQualityChanged(reduced);
  render();
}

void View3d::applyCustomPixelRatio(double ratio) {
  vtk_widget_->setCustomDevicePixelRatio(ratio);
  // VTK 9.1 sizes its render buffer in resizeGL only: resend the widget's size so that the new
  // ratio takes effect now rather than at the next window resize.
  if (vtk_widget_->isVisible()) {
    QResizeEvent resize(vtk_widget_->size(), vtk_widget_->size());
    QCoreApplication::sendEvent(vtk_widget_, &resize);
  }
}

void View3d::onInteractionStart() {
  interacting_ = true;
  updatePixelRatio();
}

void View3d::onInteractionEnd() {
  interacting_ = false;
  updatePixelRatio();
}

void View3d::render() {
  renderer_->ResetCameraClippingRange();
  render_window_->Render();
  vtk_widget_->update();
}

vtkRenderer* View3d::renderer() const { return renderer_; }

Eigen::Matrix4d View3d::bodyActorTransform(int b, int i) const {
  return UserTransform(scene_->body(b).actor(i));
}

QImage View3d::grabImage() {
  const double custom = vtk_widget_->customDevicePixelRatio();
  if (custom != 0.0) applyCustomPixelRatio(0.0);
  render();
  QImage image = vtk_widget_->grabFramebuffer();
  if (custom != 0.0) {
    applyCustomPixelRatio(custom);
    render();
  }
  return image;
}

bool View3d::saveScreenshot(const QString& path) {
  const QImage image = grabImage();
  return !image.isNull() && image.save(path, "PNG");
}

}  // namespace flexdyn::view3d
