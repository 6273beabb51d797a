#include "widgets/view3d/scene_actors.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include "widgets/view3d/vtk_pose.h"

namespace flexdyn::view3d {
namespace {

const Eigen::Vector3d kBodyColors[] = {{0.75, 0.75, 0.78}, {0.25, 0.45, 0.8}, {0.85, 0.55, 0.25},
                                       {0.4, 0.7, 0.45},   {0.7, 0.4, 0.65},  {0.6, 0.6, 0.3}};

/// A rough size of the layout, m: the largest shape or FE extent from its body origin.
double LayoutExtent(const SceneLayout& layout) {
  double extent = 0.0;
  for (const BodyLayout& body : layout.bodies) {
    for (const GeometrySpec& g : body.shapes)
      extent = std::max(extent, g.position_B.norm() + std::max({g.size.maxCoeff(), g.radius, g.length}));
    if (body.fe_mesh.nodes_B.rows() > 0) extent = std::max(extent, body.fe_mesh.nodes_B.rowwise().norm().maxCoeff());
  }
  return extent > 0.0 ? extent : 1.0;
}

}  // namespace

SceneActors::SceneActors(vtkRenderer* renderer) : renderer_(renderer) {
  inertial_axes_ = MakeTriadActor(1.0, 3.0);
  lvlh_ = MakeTriadActor(1.0, 4.0);
  h_arrow_ = MakeArrowActor({0.95, 0.3, 0.9});
  cone_ = std::make_unique<NutationCone>();
  text_ = vtkSmartPointer<vtkTextActor>::New();
  text_->GetTextProperty()->SetFontSize(15);
  text_->GetTextProperty()->SetColor(0.9, 0.9, 0.9);
  text_->SetDisplayPosition(10, 10);
  for (vtkProp* p : {static_cast<vtkProp*>(inertial_axes_), static_cast<vtkProp*>(lvlh_),
                     static_cast<vtkProp*>(h_arrow_), static_cast<vtkProp*>(cone_->cone_actor()),
                     static_cast<vtkProp*>(cone_->axis_actor())})
    renderer_->AddViewProp(p);
  renderer_->AddViewProp(text_);
  lvlh_->SetVisibility(false);
  h_arrow_->SetVisibility(false);
}

SceneActors::~SceneActors() {
  Clear();
  for (vtkProp* p : {static_cast<vtkProp*>(inertial_axes_), static_cast<vtkProp*>(lvlh_),
                     static_cast<vtkProp*>(h_arrow_), static_cast<vtkProp*>(cone_->cone_actor()),
                     static_cast<vtkProp*>(cone_->axis_actor()), static_cast<vtkProp*>(text_)})
    renderer_->RemoveViewProp(p);
}

void SceneActors::Clear() {
  for (const auto& b : bodies_) b->RemoveFrom(renderer_);
  for (const auto& w : wheels_) w->RemoveFrom(renderer_);
  for (const auto& e : force_elements_) e->RemoveFrom(renderer_);
  for (auto* list : {&hinge_p_, &hinge_q_, &sensors_})
    for (const auto& a : *list) renderer_->RemoveActor(a);
  bodies_.clear();
  wheels_.clear();
  force_elements_.clear();
  hinge_p_.clear();
  hinge_q_.clear();
  sensors_.clear();
  warnings_.clear();
}

void SceneActors::Build(const SceneLayout& layout) {
  Clear();
  layout_ = layout;
  scene_size_ = 0.0;
  for (size_t b = 0; b < layout.bodies.size(); ++b) {
    bodies_.push_back(std::make_unique<BodyActors>(layout.bodies[b], kBodyColors[b % std::size(kBodyColors)]));
    bodies_.back()->AddTo(renderer_);
    for (const std::string& w : bodies_.back()->warnings()) warnings_.push_back(layout.bodies[b].name + ": " + w);
  }
  const double wheel_radius = 0.05 * LayoutExtent(layout);
  for (const WheelLayout& w : layout.wheels) {
    wheels_.push_back(std::make_unique<WheelActors>(w, wheel_radius));
    wheels_.back()->AddTo(renderer_);
  }
  for (const ForceElementLayout& e : layout.force_elements) {
    force_elements_.push_back(std::make_unique<ForceElementActors>(e));
    force_elements_.back()->AddTo(renderer_);
  }
  auto add_triads = [this](std::vector<vtkSmartPointer<vtkActor>>* list, size_t n) {
    for (size_t i = 0; i < n; ++i) {
      list->push_back(MakeTriadActor(1.0));
      list->back()->SetVisibility(false);
      renderer_->AddActor(list->back());
    }
  };
  add_triads(&hinge_p_, layout.hinge_names.size());
  add_triads(&hinge_q_, layout.hinge_names.size());
  add_triads(&sensors_, layout.sensor_names.size());
}

void SceneActors::UpdateSceneSize() {
  double bounds[6] = {1e300, -1e300, 1e300, -1e300, 1e300, -1e300};
  bool any = false;
  for (const auto& body : bodies_) {
    for (int i = 0; i < body->num_actors(); ++i) {
      const double* b = body->actor(i)->GetBounds();
      if (!b || b[0] > b[1]) continue;
      for (int k = 0; k < 3; ++k) {
        bounds[2 * k] = std::min(bounds[2 * k], b[2 * k]);
        bounds[2 * k + 1] = std::max(bounds[2 * k + 1], b[2 * k + 1]);
      }
      any = true;
    }
  }
  const double diagonal = any ? std::sqrt(std::pow(bounds[1] - bounds[0], 2) + std::pow(bounds[3] - bounds[2], 2) +
                                          std::pow(bounds[5] - bounds[4], 2))
                              : 0.0;
  scene_size_ = diagonal > 0.0 && std::isfinite(diagonal) ? diagonal : 1.0;
}

void SceneActors::PlaceTriad(vtkActor* triad, const dynamics::FramePose& X_NF, double length_m, bool visible) {
  SetUserTransform(triad, MakeTransform(X_NF.R_NF * length_m, X_NF.p_NF_N));
  triad->SetVisibility(visible);
}

void SceneActors::ShowPose(const dynamics::SystemPose& pose, const SceneOptions& options) {
  for (size_t b = 0; b < bodies_.size() && b < pose.bodies.size(); ++b) {
    bodies_[b]->SetPose(pose.bodies[b]);
    if (b < pose.fe_nodes_B.size() && pose.fe_nodes_B[b].rows() > 0)
      bodies_[b]->SetFeNodes(pose.fe_nodes_B[b], options.exaggeration);
  }
  if (scene_size_ == 0.0) UpdateSceneSize();
  const double L = scene_size_;

  for (size_t h = 0; h < hinge_p_.size() && h < pose.hinge_p.size() && h < pose.hinge_q.size(); ++h) {
    PlaceTriad(hinge_p_[h], pose.hinge_p[h], 0.08 * L, options.hinge_frames);
    PlaceTriad(hinge_q_[h], pose.hinge_q[h], 0.06 * L, options.hinge_frames);
  }
  for (size_t s = 0; s < sensors_.size() && s < pose.sensors.size(); ++s)
    PlaceTriad(sensors_[s], pose.sensors[s], 0.06 * L, options.sensor_frames);
  for (size_t w = 0; w < wheels_.size(); ++w) {
    wheels_[w]->SetPose(pose, static_cast<int>(w), options.frame_dt_s);
    wheels_[w]->SetVisible(options.wheels);
  }
  for (size_t i = 0; i < force_elements_.size() && i < pose.force_elements.size(); ++i) {
    force_elements_[i]->SetPose(pose.force_elements[i], L);
    force_elements_[i]->SetVisible(options.force_elements);
  }
  PlaceTriad(inertial_axes_, dynamics::FramePose{}, 0.3 * L, options.inertial_axes);
  PlaceTriad(lvlh_, pose.lvlh, 0.25 * L, options.lvlh && pose.has_orbit);

  // H_N drawn from the system origin No; its length is fixed, |H| goes to the text line.
  const bool h_ok = SetArrow(h_arrow_, Eigen::Vector3d::Zero(), pose.H_N, 0.45 * L);
  h_arrow_->SetVisibility(options.momentum && h_ok);
  const int nb = options.nutation_body;
  if (options.momentum && nb >= 0 && nb < static_cast<int>(pose.bodies.size())) {
    cone_->SetVisible(true);
    const dynamics::FramePose& X_NB = pose.bodies[nb];
    cone_->Set(X_NB.p_NF_N, X_NB.R_NF.col(std::clamp(options.nutation_axis, 0, 2)), pose.H_N, 0.3 * L);
  } else {
    cone_->SetVisible(false);
  }
  UpdateText(pose, options);
}

void SceneActors::ShowFeNodes(int b, const Eigen::MatrixXd& nodes_B, double scale) {
  if (b >= 0 && b < num_bodies()) bodies_[b]->SetFeNodes(nodes_B, scale);
}

void SceneActors::SetStatusText(const std::string& text) {
  status_text_ = text;
  text_->SetInput((pose_text_ + (status_text_.empty() ? "" : "\n" + status_text_)).c_str());
}

void SceneActors::UpdateText(const dynamics::SystemPose& pose, const SceneOptions& options) {
  char line[160];
  std::snprintf(line, sizeof line, "t = %.3f s   |H| = %.4g N m s", pose.t, pose.H_N.norm());
  pose_text_ = line;
  if (cone_->cone_actor()->GetVisibility()) {
    std::snprintf(line, sizeof line, "   nutation %.2f deg", cone_->half_angle_rad() * 180.0 / M_PI);
    pose_text_ += line;
  }
  // A line per spring (the first few): its length and tension from the core.
  constexpr size_t kMaxSpringNotes = 4;
  for (size_t i = 0, shown = 0; options.force_elements && i < force_elements_.size() &&
                                i < pose.force_elements.size() && shown < kMaxSpringNotes; ++i) {
    const std::string note = force_elements_[i]->Note(pose.force_elements[i]);
    if (note.empty()) continue;
    pose_text_ += "\n" + note;
    ++shown;
  }
  for (size_t w = 0; w < wheels_.size(); ++w) {
    const std::string note = wheels_[w]->Note(pose, static_cast<int>(w));
    if (!note.empty()) pose_text_ = note + "\n" + pose_text_;
  }
  SetStatusText(status_text_);
}

}  // namespace flexdyn::view3d
