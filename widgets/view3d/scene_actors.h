#pragma once
// Every actor of the 3-D view and how a SystemPose maps onto them: bodies (shapes and FE
// meshes), hinge and sensor triads, wheels, force elements (springs, tethers, bushings), inertial axes, the LVLH triad, the angular momentum
// arrow with the nutation cone, and a text line (time, |H|, wheel notes). VTK only, no Qt.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>
#include <vtkActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

#include "core/dynamics/system_pose.h"
#include "widgets/view3d/body_actors.h"
#include "widgets/view3d/force_element_actors.h"
#include "widgets/view3d/frame_actors.h"
#include "widgets/view3d/scene_layout.h"
#include "widgets/view3d/wheel_actors.h"

class vtkRenderer;

namespace flexdyn::view3d {

/// What is drawn, besides the bodies.
struct SceneOptions {
  double exaggeration = 1.0;   ///< FE deformation scale about the undeformed nodes
  double frame_dt_s = 0.0;     ///< simulated time between displayed frames (wheel markers)
  bool hinge_frames = false;   ///< triads P and Q of every hinge
  bool sensor_frames = false;  ///< triads S of every sensor
  bool momentum = true;        ///< H_N arrow (and the nutation cone if nutation_body >= 0)
  bool inertial_axes = true;
  bool lvlh = true;            ///< LVLH triad (models with an orbit)
  bool wheels = true;
  bool force_elements = true;  ///< springs, tethers and bushings (with a text line per spring)
  int nutation_body = -1;      ///< body whose axis nutation_axis (0, 1, 2) sweeps a cone about H
  int nutation_axis = 2;
};

class SceneActors {
 public:
  explicit SceneActors(vtkRenderer* renderer);
  ~SceneActors();
  SceneActors(const SceneActors&) = delete;
  SceneActors& operator=(const SceneActors&) = delete;

  /// Replaces all actors by those of `layout` (nothing placed until ShowPose).
  void Build(const SceneLayout& layout);
  /// Places everything at `pose` (bodies, FE nodes times options.exaggeration, frames, wheels).
  void ShowPose(const dynamics::SystemPose& pose, const SceneOptions& options);
  /// Overrides body b's FE nodes (n x 3, m, along B) after ShowPose, e.g. for a mode shape.
  void ShowFeNodes(int b, const Eigen::MatrixXd& nodes_B, double scale);
  /// Extra text under the time line (e.g. the mode being animated); "" for none.
  void SetStatusText(const std::string& text);

  int num_bodies() const { return static_cast<int>(bodies_.size()); }
  const BodyActors& body(int b) const { return *bodies_.at(b); }
  int num_wheels() const { return static_cast<int>(wheels_.size()); }
  const WheelActors& wheel(int w) const { return *wheels_.at(w); }
  int num_force_elements() const { return static_cast<int>(force_elements_.size()); }
  const ForceElementActors& force_element(int i) const { return *force_elements_.at(i); }
  vtkActor* momentum_arrow() const { return h_arrow_; }
  const NutationCone& nutation_cone() const { return *cone_; }
  vtkTextActor* text_actor() const { return text_; }
  /// Bounding-box diagonal of the bodies at the first pose after Build, m (sizes the triads).
  double scene_size() const { return scene_size_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  void Clear();
  void UpdateSceneSize();
  void PlaceTriad(vtkActor* triad, const dynamics::FramePose& X_NF, double length_m, bool visible);
  void UpdateText(const dynamics::SystemPose& pose, const SceneOptions& options);

  vtkRenderer* renderer_;
  SceneLayout layout_;
  std::vector<std::unique_ptr<BodyActors>> bodies_;
  std::vector<std::unique_ptr<WheelActors>> wheels_;
  std::vector<std::unique_ptr<ForceElementActors>> force_elements_;
  std::vector<vtkSmartPointer<vtkActor>> hinge_p_, hinge_q_, sensors_;
  vtkSmartPointer<vtkActor> inertial_axes_, lvlh_, h_arrow_;
  std::unique_ptr<NutationCone> cone_;
  vtkSmartPointer<vtkTextActor> text_;
  std::string status_text_, pose_text_;
  double scene_size_ = 0.0;
  std::vector<std::string> warnings_;
};

}  // namespace flexdyn::view3d
