#include "widgets/view3d/force_element_actors.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include "widgets/view3d/frame_actors.h"
#include "widgets/view3d/vtk_pose.h"

namespace flexdyn::view3d {
namespace {

constexpr int kCoilTurns = 10;
constexpr int kPointsPerTurn = 12;
constexpr double kLead = 0.12;       // straight wire at each end, fraction of the length
constexpr double kDashFill = 0.6;    // drawn part of each dash period
constexpr double kCoilRadius = 0.012, kDash = 0.03, kBlock = 0.03;  // fractions of the scene size
constexpr double kTriadA = 0.1, kTriadB = 0.075;

const Eigen::Vector3d kTensionRgb(1.0, 0.55, 0.2), kCompressionRgb(0.3, 0.75, 1.0);
const Eigen::Vector3d kTautRgb(1.0, 0.85, 0.15), kSlackRgb(0.6, 0.65, 0.75);
const Eigen::Vector3d kBushingRgb(0.55, 0.9, 0.55);

void SetColor(vtkActor* actor, const Eigen::Vector3d& rgb) {
  actor->GetProperty()->SetColor(rgb(0), rgb(1), rgb(2));
}

// Two unit vectors normal to the unit vector u and to each other.
void NormalPair(const Eigen::Vector3d& u, Eigen::Vector3d* e1, Eigen::Vector3d* e2) {
  const Eigen::Vector3d helper = std::abs(u.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  *e1 = helper.cross(u).normalized();
  *e2 = u.cross(*e1);
}

}  // namespace

ForceElementActors::ForceElementActors(const ForceElementLayout& element) : element_(element) {
  line_data_ = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(line_data_);
  line_ = vtkSmartPointer<vtkActor>::New();
  line_->SetMapper(mapper);
  line_->GetProperty()->LightingOff();
  line_->GetProperty()->SetLineWidth(element.tension_only ? 3.0 : 2.0);
  line_->SetPickable(false);
  SetColor(line_, element.bushing ? kBushingRgb : element.tension_only ? kTautRgb : kTensionRgb);
  SetSegment(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  if (!element.bushing) return;
  vtkNew<vtkCubeSource> cube;  // unit cube, scaled by its matrix
  vtkNew<vtkPolyDataMapper> cube_mapper;
  cube_mapper->SetInputConnection(cube->GetOutputPort());
  marker_ = vtkSmartPointer<vtkActor>::New();
  marker_->SetMapper(cube_mapper);
  SetColor(marker_, kBushingRgb);
  marker_->GetProperty()->SetOpacity(0.8);
  marker_->SetPickable(false);
  from_triad_ = MakeTriadActor(1.0, 3.0);
  to_triad_ = MakeTriadActor(1.0, 2.0);
}

void ForceElementActors::AddTo(vtkRenderer* renderer) const {
  for (vtkActor* a : {line_.Get(), marker_.Get(), from_triad_.Get(), to_triad_.Get()})
    if (a) renderer->AddActor(a);
}

void ForceElementActors::RemoveFrom(vtkRenderer* renderer) const {
  for (vtkActor* a : {line_.Get(), marker_.Get(), from_triad_.Get(), to_triad_.Get()})
    if (a) renderer->RemoveActor(a);
}

void ForceElementActors::SetPose(const dynamics::ForceElementPose& pose, double size_m) {
  const Eigen::Vector3d& p_A = pose.from.p_NF_N;
  const Eigen::Vector3d& p_B = pose.to.p_NF_N;
  dashed_ = false;
  if (element_.bushing) {
    SetSegment(p_A, p_B);
    SetUserTransform(marker_, MakeTransform(pose.from.R_NF * (kBlock * size_m), p_A));
    SetUserTransform(from_triad_, MakeTransform(pose.from.R_NF * (kTriadA * size_m), p_A));
    SetUserTransform(to_triad_, MakeTransform(pose.to.R_NF * (kTriadB * size_m), p_B));
  } else if (element_.tension_only) {
    dashed_ = pose.slack;
    if (dashed_) {
      SetDashes(p_A, p_B, kDash * size_m);
    } else {
      SetSegment(p_A, p_B);
    }
    SetColor(line_, dashed_ ? kSlackRgb : kTautRgb);
    line_->GetProperty()->SetLineWidth(dashed_ ? 2.0 : 3.0);
  } else {
    SetCoil(p_A, p_B, kCoilRadius * size_m);
    SetColor(line_, pose.tension < 0.0 ? kCompressionRgb : kTensionRgb);
  }
  SetVisible(visible_);
}

void ForceElementActors::SetVisible(bool visible) {
  visible_ = visible;
  for (vtkActor* a : {line_.Get(), marker_.Get(), from_triad_.Get(), to_triad_.Get()})
    if (a) a->SetVisibility(visible);
}

Eigen::MatrixXd ForceElementActors::DisplayedLinePoints_N() const {
  vtkPoints* points = line_data_->GetPoints();
  const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
  Eigen::MatrixXd p_N(n, 3);
  for (vtkIdType i = 0; i < n; ++i) {
    double p[3];
    points->GetPoint(i, p);
    p_N.row(i) << p[0], p[1], p[2];
  }
  return p_N;
}

std::string ForceElementActors::Note(const dynamics::ForceElementPose& pose) const {
  if (element_.bushing) return {};
  char text[160];
  if (pose.slack) {
    std::snprintf(text, sizeof text, "%s: l = %.4g m, slack", element_.name.c_str(), pose.length);
  } else {
    std::snprintf(text, sizeof text, "%s: l = %.4g m, T = %.4g N", element_.name.c_str(), pose.length, pose.tension);
  }
  return text;
}

void ForceElementActors::SetSegment(const Eigen::Vector3d& p_A, const Eigen::Vector3d& p_B) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();  // the core's points as they are
  points->InsertNextPoint(p_A.data());
  points->InsertNextPoint(p_B.data());
  vtkNew<vtkCellArray> lines;
  const vtkIdType ids[2] = {0, 1};
  lines->InsertNextCell(2, ids);
  line_data_->SetPoints(points);
  line_data_->SetLines(lines);
  line_data_->Modified();
}

void ForceElementActors::SetDashes(const Eigen::Vector3d& p_A, const Eigen::Vector3d& p_B, double dash_m) {
  const Eigen::Vector3d d = p_B - p_A;
  const double l = d.norm();
  const int n = std::clamp(static_cast<int>(std::round(l / std::max(dash_m, 1e-9))), 3, 100);
  // n dashes from A to B, the last one ending at B (so the first and last points are A and B).
  const double period = 1.0 / (n - 1 + kDashFill);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();  // the core's points as they are
  vtkNew<vtkCellArray> lines;
  for (int k = 0; k < n; ++k) {
    const double s0 = k * period, s1 = k == n - 1 ? 1.0 : s0 + kDashFill * period;
    const Eigen::Vector3d a = p_A + s0 * d, b = p_A + s1 * d;
    const vtkIdType ids[2] = {points->InsertNextPoint(a.data()), points->InsertNextPoint(b.data())};
    lines->InsertNextCell(2, ids);
  }
  line_data_->SetPoints(points);
  line_data_->SetLines(lines);
  line_data_->Modified();
}

void ForceElementActors::SetCoil(const Eigen::Vector3d& p_A, const Eigen::Vector3d& p_B, double radius_m) {
  const Eigen::Vector3d d = p_B - p_A;
  const double l = d.norm();
  if (!(l > 0.0) || !std::isfinite(l)) {
    SetSegment(p_A, p_B);
    return;
  }
  Eigen::Vector3d e1, e2;
  NormalPair(d / l, &e1, &e2);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();  // the core's points as they are
  points->InsertNextPoint(p_A.data());
  const int n = kCoilTurns * kPointsPerTurn;
  for (int i = 0; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    const double phi = 2.0 * M_PI * kCoilTurns * s;
    const Eigen::Vector3d p = p_A + (kLead + (1.0 - 2.0 * kLead) * s) * d +
                              radius_m * (std::cos(phi) * e1 + std::sin(phi) * e2);
    points->InsertNextPoint(p.data());
  }
  points->InsertNextPoint(p_B.data());
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(points->GetNumberOfPoints());
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) lines->InsertCellPoint(i);
  line_data_->SetPoints(points);
  line_data_->SetLines(lines);
  line_data_->Modified();
}

}  // namespace flexdyn::view3d
