#pragma once
// Camera presets of the 3-D view, ParaView's convention: "+x" looks along +x (the camera on
// the -x side); z is up except when looking along z, where y is up.

#include <Eigen/Core>

class vtkRenderer;

namespace flexdyn::view3d {

enum class CameraPreset { kPlusX, kMinusX, kPlusY, kMinusY, kPlusZ, kMinusZ, kIso };

/// Unit viewing direction (from camera to focal point) and up vector of a preset, along N.
void CameraPresetAxes(CameraPreset preset, Eigen::Vector3d* direction_N, Eigen::Vector3d* up_N);

/// Points the renderer's camera along the preset and fits all visible props.
void ApplyCameraPreset(vtkRenderer* renderer, CameraPreset preset);

/// Moves camera and focal point together so that the focal point is at target_N (the view
/// direction and distance are kept): following a body.
void MoveFocalPoint(vtkRenderer* renderer, const Eigen::Vector3d& target_N);

}  // namespace flexdyn::view3d
