#include "widgets/view3d/wheel_actors.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include "widgets/view3d/vtk_pose.h"

namespace flexdyn::view3d {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;

/// Columns: a unit vector u perpendicular to axis, axis x u, axis.
Eigen::Matrix3d SpinAxisFrame(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d helper = std::abs(axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d u = (helper - helper.dot(axis) * axis).normalized();
  Eigen::Matrix3d R;
  R << u, axis.cross(u), axis;
  return R;
}

vtkSmartPointer<vtkActor> MakeSourceActor(vtkPolyDataAlgorithm* source) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

}  // namespace

StroboscopicMarker CalcStroboscopicMarker(double angle_rad, double speed_rad_s, double frame_dt_s) {
  StroboscopicMarker m;
  m.angle_rad = angle_rad;
  const double step_rad = std::abs(speed_rad_s * frame_dt_s);
  if (!(step_rad > kMaxMarkerStep_rad) || !std::isfinite(step_rad)) return m;
  while (m.divisor < (1 << 20) && step_rad / m.divisor > kMaxMarkerStep_rad) m.divisor *= 2;
  m.angle_rad = std::fmod(angle_rad, kTwoPi * m.divisor) / m.divisor;
  return m;
}

WheelActors::WheelActors(const WheelLayout& wheel, double radius_m) : wheel_(wheel) {
  const Eigen::Matrix3d R_SA = SpinAxisFrame(wheel.axis_S);  // A: x = spoke, z = spin axis
  // vtkCylinderSource's axis is y: disc frame D = A turned so that y_D = z_A.
  Eigen::Matrix3d R_AD;
  R_AD << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  X_SD_ = MakeTransform(R_SA * R_AD, Eigen::Vector3d::Zero());
  vtkNew<vtkCylinderSource> disc;
  disc->SetRadius(radius_m);
  disc->SetHeight(0.25 * radius_m);
  disc->SetResolution(32);
  disc_ = MakeSourceActor(disc);
  disc_->GetProperty()->SetColor(0.35, 0.35, 0.4);

  // Spoke from the hub to the rim along A's x, standing proud of both disc faces.
  vtkNew<vtkCubeSource> spoke;
  spoke->SetXLength(radius_m);
  spoke->SetYLength(0.15 * radius_m);
  spoke->SetZLength(0.35 * radius_m);
  spoke->SetCenter(0.5 * radius_m, 0.0, 0.0);
  marker_ = MakeSourceActor(spoke);
  X_WM_ = MakeTransform(R_SA, Eigen::Vector3d::Zero());
  SetUserTransform(disc_, X_SD_);
  SetUserTransform(marker_, X_WM_);
}

void WheelActors::AddTo(vtkRenderer* renderer) const {
  renderer->AddActor(disc_);
  renderer->AddActor(marker_);
}

void WheelActors::RemoveFrom(vtkRenderer* renderer) const {
  renderer->RemoveActor(disc_);
  renderer->RemoveActor(marker_);
}

void WheelActors::SetPose(const dynamics::SystemPose& pose, int w, double frame_dt_s) {
  if (wheel_.sensor < 0 || wheel_.sensor >= static_cast<int>(pose.sensors.size()) ||
      w >= static_cast<int>(pose.wheels.size()))
    return;
  const dynamics::FramePose& X_NS = pose.sensors[wheel_.sensor];
  const Eigen::Matrix4d T_NS = MakeTransform(X_NS.R_NF, X_NS.p_NF_N);
  SetUserTransform(disc_, T_NS * X_SD_);
  marker_state_ = CalcStroboscopicMarker(pose.wheel_angle[w], pose.wheel_speed[w], frame_dt_s);
  Eigen::Matrix4d T_NW;
  if (marker_state_.divisor == 1) {
    const dynamics::FramePose& X_NW = pose.wheels[w];  // the core's rotor frame, as is
    T_NW = MakeTransform(X_NW.R_NF, X_NW.p_NF_N);
    marker_->GetProperty()->SetColor(1.0, 0.85, 0.1);
  } else {
    const Eigen::Matrix3d R_SW = Eigen::AngleAxisd(marker_state_.angle_rad, wheel_.axis_S).toRotationMatrix();
    T_NW = T_NS * MakeTransform(R_SW, Eigen::Vector3d::Zero());
    marker_->GetProperty()->SetColor(0.95, 0.2, 0.85);  // tinted: stroboscopic
  }
  SetUserTransform(marker_, T_NW * X_WM_);
}

void WheelActors::SetVisible(bool visible) {
  disc_->SetVisibility(visible);
  marker_->SetVisibility(visible);
}

std::string WheelActors::Note(const dynamics::SystemPose& pose, int w) const {
  if (marker_state_.divisor == 1 || w >= static_cast<int>(pose.wheel_speed.size())) return {};
  char text[160];
  std::snprintf(text, sizeof text, "%s: %.0f rpm, marker turns once per %d revolutions (stroboscopic)",
                wheel_.name.c_str(), pose.wheel_speed[w] * 60.0 / kTwoPi, marker_state_.divisor);
  return text;
}

}  // namespace flexdyn::view3d
