#pragma once
// Frame poses as VTK actor matrices: an actor drawn in its own frame F is placed in N by the
// user matrix X_NF = [R_NF p_NF_N; 0 1] (v_N = R_NF v_F + p_NF_N).

#include <Eigen/Core>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkProp3D.h>

namespace flexdyn::view3d {

/// 4 x 4 homogeneous transform [R p; 0 1].
inline Eigen::Matrix4d MakeTransform(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  Eigen::Matrix4d X = Eigen::Matrix4d::Identity();
  X.topLeftCorner<3, 3>() = R;
  X.topRightCorner<3, 1>() = p;
  return X;
}

/// Sets `prop`'s user matrix to X (creating the matrix once, then reusing it).
inline void SetUserTransform(vtkProp3D* prop, const Eigen::Matrix4d& X) {
  vtkMatrix4x4* m = prop->GetUserMatrix();
  if (!m) {
    vtkNew<vtkMatrix4x4> created;
    prop->SetUserMatrix(created);
    m = prop->GetUserMatrix();
  }
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) m->SetElement(i, j, X(i, j));
  m->Modified();
  prop->Modified();
}

/// The user matrix of `prop` (identity if none).
inline Eigen::Matrix4d UserTransform(vtkProp3D* prop) {
  Eigen::Matrix4d X = Eigen::Matrix4d::Identity();
  if (vtkMatrix4x4* m = prop->GetUserMatrix())
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) X(i, j) = m->GetElement(i, j);
  return X;
}

}  // namespace flexdyn::view3d
