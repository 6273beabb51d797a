#pragma once
// A momentum wheel drawn as a disc at its sensor point with a spoke marker that turns with the
// rotor. On fast wheels the marker would alias (it can appear to stand still or run backwards),
// so past kMaxMarkerStep_rad of spin per displayed frame it turns once per `divisor` rotor
// revolutions instead, is tinted, and the view says so.

#include <Eigen/Core>
#include <string>
#include <vtkActor.h>
#include <vtkSmartPointer.h>

#include "core/dynamics/system_pose.h"
#include "widgets/view3d/scene_layout.h"

class vtkRenderer;

namespace flexdyn::view3d {

constexpr double kMaxMarkerStep_rad = 30.0 * M_PI / 180.0;

struct StroboscopicMarker {
  double angle_rad = 0.0;  ///< displayed marker angle about the spin axis, relative to S
  int divisor = 1;         ///< 1: the true angle; else the marker turns once per divisor revolutions
};

/// Marker angle for spin angle `angle_rad` and rate `speed_rad_s` when displayed frames are
/// `frame_dt_s` of simulated time apart (0 = a still picture: the true angle). The divisor is the
/// smallest power of two that brings the displayed step to <= kMaxMarkerStep_rad; the displayed
/// angle fmod(angle, 2 pi divisor) / divisor keeps the sense of rotation.
StroboscopicMarker CalcStroboscopicMarker(double angle_rad, double speed_rad_s, double frame_dt_s);

class WheelActors {
 public:
  /// Disc of radius radius_m at the wheel's sensor point, normal to its spin axis.
  WheelActors(const WheelLayout& wheel, double radius_m);
  void AddTo(vtkRenderer* renderer) const;
  void RemoveFrom(vtkRenderer* renderer) const;
  /// Places disc and marker from pose (sensors[wheel.sensor], wheels[w], wheel_angle/speed[w]).
  void SetPose(const dynamics::SystemPose& pose, int w, double frame_dt_s);
  void SetVisible(bool visible);

  vtkActor* disc_actor() const { return disc_; }
  vtkActor* marker_actor() const { return marker_; }
  const StroboscopicMarker& marker() const { return marker_state_; }
  /// "rw1: 2865 rpm, marker turns once per 8 revolutions (stroboscopic)", or "" when true.
  std::string Note(const dynamics::SystemPose& pose, int w) const;

 private:
  WheelLayout wheel_;
  Eigen::Matrix4d X_SD_;  ///< disc (vtkCylinderSource, axis y) in S
  Eigen::Matrix4d X_WM_;  ///< spoke (unit cube scaled) in W
  vtkSmartPointer<vtkActor> disc_, marker_;
  StroboscopicMarker marker_state_;
};

}  // namespace flexdyn::view3d
