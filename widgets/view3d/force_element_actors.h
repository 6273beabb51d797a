#pragma once
// A force element drawn between its two points as the core places them (SystemPose's
// force_elements): a spring-damper as a coil from point A (`from`) to point B (`to`), warm in
// tension and cool in compression; a tether (tension_only) as a straight line, solid when taut and
// dashed grey when slack; a bushing as a small block at A with the triads A and B. The coil and
// dash points are drawing only; lengths, tensions and slackness come from the core.

#include <Eigen/Core>
#include <string>
#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "core/dynamics/system_pose.h"
#include "widgets/view3d/scene_layout.h"

class vtkRenderer;

namespace flexdyn::view3d {

class ForceElementActors {
 public:
  explicit ForceElementActors(const ForceElementLayout& element);
  void AddTo(vtkRenderer* renderer) const;
  void RemoveFrom(vtkRenderer* renderer) const;
  /// Places the actors at `pose`; size_m (the scene size, m) sets the coil radius, dash length,
  /// block and triad sizes.
  void SetPose(const dynamics::ForceElementPose& pose, double size_m);
  void SetVisible(bool visible);

  const ForceElementLayout& layout() const { return element_; }
  /// The coil, tether line (its dashes) or, for a bushing, the line from A to B.
  vtkActor* line_actor() const { return line_; }
  /// Bushings: the block at A and the triads A and B; nullptr for springs.
  vtkActor* marker_actor() const { return marker_; }
  vtkActor* from_triad() const { return from_triad_; }
  vtkActor* to_triad() const { return to_triad_; }
  /// The line's points as drawn, in N (n x 3, m): first A, last B.
  Eigen::MatrixXd DisplayedLinePoints_N() const;
  bool dashed() const { return dashed_; }
  /// "tether: l = 2.031 m, T = 1.52 N" (springs; "slack" for a slack tether), "" for bushings.
  std::string Note(const dynamics::ForceElementPose& pose) const;

 private:
  void SetCoil(const Eigen::Vector3d& p_A, const Eigen::Vector3d& p_B, double radius_m);
  void SetDashes(const Eigen::Vector3d& p_A, const Eigen::Vector3d& p_B, double dash_m);
  void SetSegment(const Eigen::Vector3d& p_A, const Eigen::Vector3d& p_B);

  ForceElementLayout element_;
  vtkSmartPointer<vtkPolyData> line_data_;
  vtkSmartPointer<vtkActor> line_, marker_, from_triad_, to_triad_;
  bool dashed_ = false;
  bool visible_ = true;
};

}  // namespace flexdyn::view3d
