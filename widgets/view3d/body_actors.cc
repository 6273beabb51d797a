#include "widgets/view3d/body_actors.h"

#include <QFileInfo>
#include <vtkAlgorithmOutput.h>
#include <vtkCellArray.h>
#include <vtkConeSource.h>
#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPoints.h>
#include <vtkPolyDataAlgorithm.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSTLReader.h>
#include <vtkSphereSource.h>

#include "widgets/view3d/vtk_pose.h"

namespace flexdyn::view3d {
namespace {

constexpr int kCircleResolution = 32;

/// Rotation taking the y axis (vtkCylinderSource's) to axis `axis` (0, 1, 2) of G.
Eigen::Matrix3d R_GY(int axis) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  if (axis == 0) R << 0, 1, 0, -1, 0, 0, 0, 0, 1;  // y -> x
  if (axis == 2) R << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // y -> z
  return R;
}

void StyleActor(vtkActor* actor, const std::optional<Eigen::Vector3d>& rgb,
                const Eigen::Vector3d& default_rgb, double opacity) {
  const Eigen::Vector3d c = rgb.value_or(default_rgb);
  actor->GetProperty()->SetColor(c(0), c(1), c(2));
  actor->GetProperty()->SetOpacity(opacity);
  actor->SetVisibility(opacity > 0.0);
}

}  // namespace

BodyActors::BodyActors(const BodyLayout& layout, const Eigen::Vector3d& default_rgb) {
  for (const GeometrySpec& shape : layout.shapes) AddShape(shape, default_rgb);
  if (layout.has_fe_mesh && layout.fe_mesh.nodes_B.rows() > 0) AddFeMesh(layout.fe_mesh, default_rgb);
}

void BodyActors::AddShape(const GeometrySpec& shape, const Eigen::Vector3d& default_rgb) {
  vtkSmartPointer<vtkPolyDataAlgorithm> source;
  Eigen::Matrix4d X_GC = Eigen::Matrix4d::Identity();
  switch (shape.type) {
    case GeometrySpec::Type::kBox: {
      vtkNew<vtkCubeSource> cube;
      cube->SetXLength(shape.size(0));
      cube->SetYLength(shape.size(1));
      cube->SetZLength(shape.size(2));
      source = cube;
      break;
    }
    case GeometrySpec::Type::kCylinder: {
      vtkNew<vtkCylinderSource> cylinder;
      cylinder->SetRadius(shape.radius);
      cylinder->SetHeight(shape.length);
      cylinder->SetResolution(kCircleResolution);
      X_GC.topLeftCorner<3, 3>() = R_GY(shape.axis);
      source = cylinder;
      break;
    }
    case GeometrySpec::Type::kSphere: {
      vtkNew<vtkSphereSource> sphere;
      sphere->SetRadius(shape.radius);
      sphere->SetThetaResolution(kCircleResolution);
      sphere->SetPhiResolution(kCircleResolution / 2);
      source = sphere;
      break;
    }
    case GeometrySpec::Type::kCone: {
      // vtkConeSource: centred on the middle of its axis, apex at +height/2 along Direction.
      vtkNew<vtkConeSource> cone;
      cone->SetRadius(shape.radius);
      cone->SetHeight(shape.length);
      cone->SetResolution(kCircleResolution);
      const Eigen::Vector3d axis_G = Eigen::Vector3d::Unit(shape.axis);
      cone->SetDirection(axis_G(0), axis_G(1), axis_G(2));
      source = cone;
      break;
    }
    case GeometrySpec::Type::kMesh: {
      const QString suffix = QFileInfo(QString::fromStdString(shape.mesh_file)).suffix().toLower();
      if (!QFileInfo::exists(QString::fromStdString(shape.mesh_file))) {
        warnings_.push_back("mesh file '" + shape.mesh_file + "' not found");
        return;
      }
      if (suffix == "obj") {
        vtkNew<vtkOBJReader> reader;
        reader->SetFileName(shape.mesh_file.c_str());
        source = reader;
      } else {
        vtkNew<vtkSTLReader> reader;
        reader->SetFileName(shape.mesh_file.c_str());
        source = reader;
      }
      X_GC.topLeftCorner<3, 3>() *= shape.mesh_scale;
      break;
    }
    case GeometrySpec::Type::kFeMesh:
      return;  // handled by AddFeMesh
  }
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  ShapeActor shape_actor;
  shape_actor.actor = vtkSmartPointer<vtkActor>::New();
  shape_actor.actor->SetMapper(mapper);
  StyleActor(shape_actor.actor, shape.color, default_rgb, shape.opacity);
  shape_actor.X_BC = MakeTransform(shape.R_BG, shape.position_B) * X_GC;
  SetUserTransform(shape_actor.actor, shape_actor.X_BC);
  actors_.push_back(shape_actor);
}

void BodyActors::AddFeMesh(const FeMeshLayout& mesh, const Eigen::Vector3d& default_rgb) {
  fe_nodes0_B_ = mesh.nodes_B;
  const int n = static_cast<int>(mesh.nodes_B.rows());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (int i = 0; i < n; ++i) points->SetPoint(i, mesh.nodes_B(i, 0), mesh.nodes_B(i, 1), mesh.nodes_B(i, 2));
  fe_polydata_ = vtkSmartPointer<vtkPolyData>::New();
  fe_polydata_->SetPoints(points);
  auto valid = [n](int i) { return i >= 0 && i < n; };
  vtkNew<vtkCellArray> lines, polys, verts;
  for (const auto& e : mesh.beams) {
    if (!valid(e[0]) || !valid(e[1])) continue;
    const vtkIdType ids[2] = {e[0], e[1]};
    lines->InsertNextCell(2, ids);
  }
  for (const auto& t : mesh.triangles) {
    if (!valid(t[0]) || !valid(t[1]) || !valid(t[2])) continue;
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    polys->InsertNextCell(3, ids);
  }
  // Nodes of a mesh without shells are drawn as points too (beam nodes, loose node clouds).
  if (polys->GetNumberOfCells() == 0)
    for (vtkIdType i = 0; i < n; ++i) verts->InsertNextCell(1, &i);
  fe_polydata_->SetLines(lines);
  fe_polydata_->SetPolys(polys);
  fe_polydata_->SetVerts(verts);

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(fe_polydata_);
  ShapeActor shape_actor;
  shape_actor.actor = vtkSmartPointer<vtkActor>::New();
  shape_actor.actor->SetMapper(mapper);
  StyleActor(shape_actor.actor, mesh.color, default_rgb, mesh.opacity);
  shape_actor.actor->GetProperty()->SetLineWidth(4.0);
  shape_actor.actor->GetProperty()->SetPointSize(7.0);
  fe_actor_ = shape_actor.actor;
  actors_.push_back(shape_actor);
}

void BodyActors::AddTo(vtkRenderer* renderer) const {
  for (const ShapeActor& a : actors_) renderer->AddActor(a.actor);
}

void BodyActors::RemoveFrom(vtkRenderer* renderer) const {
  for (const ShapeActor& a : actors_) renderer->RemoveActor(a.actor);
}

void BodyActors::SetPose(const dynamics::FramePose& X_NB) {
  const Eigen::Matrix4d X = MakeTransform(X_NB.R_NF, X_NB.p_NF_N);
  for (ShapeActor& a : actors_) SetUserTransform(a.actor, X * a.X_BC);
}

void BodyActors::SetFeNodes(const Eigen::MatrixXd& nodes_B, double scale) {
  if (!fe_polydata_ || nodes_B.rows() != fe_nodes0_B_.rows() || nodes_B.cols() != 3) return;
  vtkPoints* points = fe_polydata_->GetPoints();
  auto* data = vtkDoubleArray::SafeDownCast(points->GetData());
  double* xyz = data->GetPointer(0);
  const int n = static_cast<int>(nodes_B.rows());
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k)
      xyz[3 * i + k] = fe_nodes0_B_(i, k) + scale * (nodes_B(i, k) - fe_nodes0_B_(i, k));
  data->Modified();
  points->Modified();
}

Eigen::MatrixXd BodyActors::DisplayedFeNodes_N() const {
  if (!fe_polydata_) return {};
  const Eigen::Matrix4d X_NB = UserTransform(fe_actor_);
  vtkPoints* points = fe_polydata_->GetPoints();
  Eigen::MatrixXd nodes_N(points->GetNumberOfPoints(), 3);
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) {
    double p[3];
    points->GetPoint(i, p);
    const Eigen::Vector4d p_N = X_NB * Eigen::Vector4d(p[0], p[1], p[2], 1.0);
    nodes_N.row(i) = p_N.head<3>().transpose();
  }
  return nodes_N;
}

}  // namespace flexdyn::view3d
