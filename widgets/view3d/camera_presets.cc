#include "widgets/view3d/camera_presets.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

namespace flexdyn::view3d {

void CameraPresetAxes(CameraPreset preset, Eigen::Vector3d* direction_N, Eigen::Vector3d* up_N) {
  *up_N = Eigen::Vector3d::UnitZ();
  switch (preset) {
    case CameraPreset::kPlusX: *direction_N = Eigen::Vector3d::UnitX(); break;
    case CameraPreset::kMinusX: *direction_N = -Eigen::Vector3d::UnitX(); break;
    case CameraPreset::kPlusY: *direction_N = Eigen::Vector3d::UnitY(); break;
    case CameraPreset::kMinusY: *direction_N = -Eigen::Vector3d::UnitY(); break;
    case CameraPreset::kPlusZ: *direction_N = Eigen::Vector3d::UnitZ(); *up_N = Eigen::Vector3d::UnitY(); break;
    case CameraPreset::kMinusZ: *direction_N = -Eigen::Vector3d::UnitZ(); *up_N = Eigen::Vector3d::UnitY(); break;
    case CameraPreset::kIso: *direction_N = Eigen::Vector3d(-1, -1, -1).normalized(); break;
  }
}

void ApplyCameraPreset(vtkRenderer* renderer, CameraPreset preset) {
  Eigen::Vector3d direction_N, up_N;
  CameraPresetAxes(preset, &direction_N, &up_N);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(-direction_N.x(), -direction_N.y(), -direction_N.z());
  camera->SetViewUp(up_N.x(), up_N.y(), up_N.z());
  renderer->ResetCamera();
  renderer->ResetCameraClippingRange();
}

void MoveFocalPoint(vtkRenderer* renderer, const Eigen::Vector3d& target_N) {
  vtkCamera* camera = renderer->GetActiveCamera();
  double focal[3], position[3];
  camera->GetFocalPoint(focal);
  camera->GetPosition(position);
  const Eigen::Vector3d shift = target_N - Eigen::Vector3d(focal[0], focal[1], focal[2]);
  camera->SetFocalPoint(target_N.x(), target_N.y(), target_N.z());
  camera->SetPosition(position[0] + shift.x(), position[1] + shift.y(), position[2] + shift.z());
  renderer->ResetCameraClippingRange();
}

}  // namespace flexdyn::view3d
