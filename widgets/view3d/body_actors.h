#pragma once
// The actors of one body: its shapes (box, cylinder, sphere, cone, STL/OBJ mesh), each fixed in
// B, and its FE mesh (beam elements as lines, shell triangles as surface) whose points follow
// the deformed nodes. Placing them is a mapping of the core's pose; nothing is computed here.

#include <Eigen/Core>
#include <string>
#include <vector>
#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "core/dynamics/system_pose.h"
#include "widgets/view3d/scene_layout.h"

class vtkRenderer;

namespace flexdyn::view3d {

class BodyActors {
 public:
  /// Actors for `layout`; `default_rgb` colours shapes without a colour of their own.
  BodyActors(const BodyLayout& layout, const Eigen::Vector3d& default_rgb);

  void AddTo(vtkRenderer* renderer) const;
  void RemoveFrom(vtkRenderer* renderer) const;

  /// Places every actor by the body frame B: X_NC = X_NB X_BC for each shape C.
  void SetPose(const dynamics::FramePose& X_NB);
  /// FE points at r0 + scale (nodes_B - r0), r0 the undeformed nodes; nodes_B (n x 3, m, along
  /// B). Ignored without an FE mesh or for a wrong row count.
  void SetFeNodes(const Eigen::MatrixXd& nodes_B, double scale);

  int num_actors() const { return static_cast<int>(actors_.size()); }
  vtkActor* actor(int i) const { return actors_.at(i).actor; }
  vtkActor* fe_actor() const { return fe_actor_; }
  /// The FE points as displayed, in N (n x 3, m): the vtkPoints mapped by the actor's matrix.
  Eigen::MatrixXd DisplayedFeNodes_N() const;
  /// Problems met while building (e.g. an unreadable mesh file), for the view's message line.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  struct ShapeActor {
    vtkSmartPointer<vtkActor> actor;
    Eigen::Matrix4d X_BC = Eigen::Matrix4d::Identity();  ///< actor frame C in B
  };
  void AddShape(const GeometrySpec& shape, const Eigen::Vector3d& default_rgb);
  void AddFeMesh(const FeMeshLayout& mesh, const Eigen::Vector3d& default_rgb);

  std::vector<ShapeActor> actors_;  ///< shapes, then the FE mesh (if any)
  vtkSmartPointer<vtkActor> fe_actor_;
  vtkSmartPointer<vtkPolyData> fe_polydata_;
  Eigen::MatrixXd fe_nodes0_B_;  ///< (n x 3) undeformed
  std::vector<std::string> warnings_;
};

}  // namespace flexdyn::view3d
