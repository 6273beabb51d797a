#include "widgets/view3d/frame_actors.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vtkArrowSource.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>

#include "widgets/view3d/vtk_pose.h"

namespace flexdyn::view3d {
namespace {
constexpr int kConeSegments = 48;
}

vtkSmartPointer<vtkActor> MakeTriadActor(double length_m, double line_width) {
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(length_m, 0, 0);
  points->InsertNextPoint(0, length_m, 0);
  points->InsertNextPoint(0, 0, length_m);
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetNumberOfComponents(3);
  const unsigned char rgb[3][3] = {{230, 40, 40}, {40, 200, 40}, {50, 90, 255}};
  for (vtkIdType k = 0; k < 3; ++k) {
    const vtkIdType ids[2] = {0, k + 1};
    lines->InsertNextCell(2, ids);
    colors->InsertNextTypedTuple(rgb[k]);
  }
  vtkNew<vtkPolyData> triad;
  triad->SetPoints(points);
  triad->SetLines(lines);
  triad->GetCellData()->SetScalars(colors);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(triad);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLineWidth(line_width);
  actor->GetProperty()->LightingOff();
  actor->SetPickable(false);
  return actor;
}

void SetFramePose(vtkActor* actor, const dynamics::FramePose& X_NF) {
  SetUserTransform(actor, MakeTransform(X_NF.R_NF, X_NF.p_NF_N));
}

vtkSmartPointer<vtkActor> MakeArrowActor(const Eigen::Vector3d& rgb) {
  vtkNew<vtkArrowSource> arrow;
  arrow->SetShaftResolution(16);
  arrow->SetTipResolution(24);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(arrow->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(rgb(0), rgb(1), rgb(2));
  actor->SetPickable(false);
  return actor;
}

bool SetArrow(vtkActor* arrow, const Eigen::Vector3d& p_N, const Eigen::Vector3d& v_N, double length_m) {
  const double norm = v_N.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) return false;
  // Frame A of the arrow: x along v, y and z any perpendicular pair.
  const Eigen::Vector3d x = v_N / norm;
  const Eigen::Vector3d helper = std::abs(x.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d y = helper.cross(x).normalized();
  Eigen::Matrix3d R_NA;
  R_NA << x, y, x.cross(y);
  SetUserTransform(arrow, MakeTransform(R_NA * length_m, p_N));
  return true;
}

NutationCone::NutationCone() {
  cone_ = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> cone_points;
  cone_points->SetNumberOfPoints(kConeSegments + 1);
  cone_->SetPoints(cone_points);
  vtkNew<vtkCellArray> fan, rim;
  for (vtkIdType k = 0; k < kConeSegments; ++k) {
    const vtkIdType ids[3] = {0, k + 1, (k + 1) % kConeSegments + 1};
    fan->InsertNextCell(3, ids);
    rim->InsertNextCell(2, ids + 1);
  }
  cone_->SetPolys(fan);
  cone_->SetLines(rim);
  axis_ = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> axis_points;
  axis_points->SetNumberOfPoints(2);
  axis_->SetPoints(axis_points);
  vtkNew<vtkCellArray> axis_line;
  const vtkIdType ids[2] = {0, 1};
  axis_line->InsertNextCell(2, ids);
  axis_->SetLines(axis_line);

  vtkNew<vtkPolyDataMapper> cone_mapper, axis_mapper;
  cone_mapper->SetInputData(cone_);
  axis_mapper->SetInputData(axis_);
  cone_actor_ = vtkSmartPointer<vtkActor>::New();
  cone_actor_->SetMapper(cone_mapper);
  cone_actor_->GetProperty()->SetColor(1.0, 0.75, 0.2);
  cone_actor_->GetProperty()->SetOpacity(0.2);
  cone_actor_->GetProperty()->SetLineWidth(2.0);
  axis_actor_ = vtkSmartPointer<vtkActor>::New();
  axis_actor_->SetMapper(axis_mapper);
  axis_actor_->GetProperty()->SetColor(1.0, 0.55, 0.0);
  axis_actor_->GetProperty()->SetLineWidth(3.0);
  axis_actor_->GetProperty()->LightingOff();
  SetVisible(false);
}

void NutationCone::Set(const Eigen::Vector3d& apex_N, const Eigen::Vector3d& b_N,
                       const Eigen::Vector3d& H_N, double length_m) {
  const double nb = b_N.norm(), nH = H_N.norm();
  if (!(nb > 0.0) || !(nH > 0.0) || !std::isfinite(nH)) {
    cone_actor_->SetVisibility(false);
    axis_actor_->SetVisibility(false);
    return;
  }
  const Eigen::Vector3d b = b_N / nb, h = H_N / nH;
  half_angle_rad_ = std::acos(std::clamp(b.dot(h), -1.0, 1.0));
  // Rim circle: the tip of b (length L) turned about h; radius L sin(theta) at L cos(theta) along h.
  const Eigen::Vector3d helper = std::abs(h.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d e1 = helper.cross(h).normalized(), e2 = h.cross(e1);
  const double r = length_m * std::sin(half_angle_rad_), a = length_m * std::cos(half_angle_rad_);
  vtkPoints* points = cone_->GetPoints();
  points->SetPoint(0, apex_N.data());
  for (int k = 0; k < kConeSegments; ++k) {
    const double phi = 2.0 * M_PI * k / kConeSegments;
    const Eigen::Vector3d p = apex_N + a * h + r * (std::cos(phi) * e1 + std::sin(phi) * e2);
    points->SetPoint(k + 1, p.data());
  }
  points->Modified();
  const Eigen::Vector3d tip = apex_N + length_m * b;
  axis_->GetPoints()->SetPoint(0, apex_N.data());
  axis_->GetPoints()->SetPoint(1, tip.data());
  axis_->GetPoints()->Modified();
  cone_actor_->SetVisibility(visible_);
  axis_actor_->SetVisibility(visible_);
}

void NutationCone::SetVisible(bool visible) {
  visible_ = visible;
  cone_actor_->SetVisibility(visible);
  axis_actor_->SetVisibility(visible);
}

}  // namespace flexdyn::view3d
