#pragma once
// Actors for frames and vectors: a triad (x red, y green, z blue), an arrow, and the nutation
// cone of a body axis about the angular momentum. They are placed from the core's pose.

#include <Eigen/Core>
#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "core/dynamics/system_pose.h"

namespace flexdyn::view3d {

/// Three lines of length `length_m` along the frame's axes, coloured x red, y green, z blue.
vtkSmartPointer<vtkActor> MakeTriadActor(double length_m, double line_width = 2.0);

/// Places a triad (or any actor drawn in its own frame F) at X_NF.
void SetFramePose(vtkActor* actor, const dynamics::FramePose& X_NF);

/// A unit arrow along x (vtkArrowSource) with colour rgb.
vtkSmartPointer<vtkActor> MakeArrowActor(const Eigen::Vector3d& rgb);

/// Points `arrow` from p_N along v_N with length length_m. False (arrow unchanged) if v_N is
/// zero or not finite.
bool SetArrow(vtkActor* arrow, const Eigen::Vector3d& p_N, const Eigen::Vector3d& v_N, double length_m);

/// The cone swept by a body axis b_N about the angular momentum direction H_N: apex at the body
/// origin, axis along H, half-angle = angle(b, H) (the nutation angle), plus the axis line b.
class NutationCone {
 public:
  NutationCone();
  vtkActor* cone_actor() const { return cone_actor_; }
  vtkActor* axis_actor() const { return axis_actor_; }
  /// apex_N (m), b_N the body axis and H_N (any lengths), drawn length_m long.
  void Set(const Eigen::Vector3d& apex_N, const Eigen::Vector3d& b_N, const Eigen::Vector3d& H_N,
           double length_m);
  void SetVisible(bool visible);
  double half_angle_rad() const { return half_angle_rad_; }

 private:
  vtkSmartPointer<vtkPolyData> cone_, axis_;
  vtkSmartPointer<vtkActor> cone_actor_, axis_actor_;
  bool visible_ = false;
  double half_angle_rad_ = 0.0;
};

}  // namespace flexdyn::view3d
