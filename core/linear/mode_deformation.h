#pragma once
// Eigenvectors of a linearized FlexDyn model mapped back to body deformations (CR-144020 section
// III.B asks for mode shapes; FlexDyn maps them onto the structure for tables and animation).
// A mode's entries on the states `body.<name>.xi<k>` are the body's modal amplitudes xi (complex);
// on an FE body each node moves by the mode shapes [h; sigma] of the FE data:
//   u_node = Phi_node xi   (6 x 1: translation x, y, z in m and rotation rx, ry, rz in rad, along B).
// The physical motion of the mode is Re(u e^{lambda t}) for any complex scale of the eigenvector.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/linear/eigen_analysis.h"
#include "core/model/model.h"

namespace flexdyn::linear {

/// One flexible body's share of one mode.
struct BodyModeDeformation {
  int body = -1;
  std::string body_name;
  Eigen::VectorXcd xi;                  ///< (N) modal amplitudes (0 where xi_k is not a state)
  Eigen::MatrixXd node_positions_B;     ///< (n_nodes x 3) undeformed, m (FE bodies; else empty)
  Eigen::MatrixXcd node_displacements;  ///< (n_nodes x 6) x, y, z, rx, ry, rz along B
};

/// The deformation of every flexible body in `mode` of a linear model of `model` whose states are
/// named `state_names` (as model linearization names them). Bodies none of whose xi are states
/// (e.g. with all modes prescribed) are skipped.
std::vector<BodyModeDeformation> CalcModeDeformations(const Model& model, const Mode& mode,
                                                      const std::vector<std::string>& state_names);

}  // namespace flexdyn::linear
