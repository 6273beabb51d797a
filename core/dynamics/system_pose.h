#pragma once
// Where everything is at one instant of a run, for display (the workbench's 3-D view): body
// frames from the hinge coordinates (CR-144020 eqs. II-3, II-5, the same position pass as the
// dynamics), FE nodes deformed by the modal coordinates (u_node = Phi_node xi, the deformation
// model of II-75/II-76 applied to every node), hinge point frames, sensor triads, momentum
// wheels turned by their spin angle, the force elements' points with spring lengths and
// tensions (the same evaluation as their loads, force_elements.h), the system angular momentum
// and the LVLH triad of the reference orbit. The viewer maps these to actors; it computes none
// of them.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/model/model.h"

namespace flexdyn::dynamics {

class Workspace;

/// A frame F placed in N: v_N = R_NF v_F + p_NF_N.
struct FramePose {
  Eigen::Matrix3d R_NF = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_NF_N = Eigen::Vector3d::Zero();  ///< m
};

/// A force element at one instant (force_elements.h CalcForceElementState): the triads of its
/// points A (`from`) and B (`to`), deformed, in N.
struct ForceElementPose {
  FramePose from, to;
  double length = 0.0;   ///< m, |p_B - p_A|
  double tension = 0.0;  ///< N, springs: positive in tension (with damping); 0 for bushings
  bool slack = false;    ///< a tension_only spring carrying no tension
};

struct SystemPose {
  double t = 0.0;  ///< s
  std::vector<FramePose> bodies;  ///< body frames B (reference point Bo), in Model::bodies() order
  /// Per body: FE nodes at the current deformation, along B (n_nodes x 3, m):
  /// node_B = r_node_B + Phi_trans(node) xi. Empty for bodies without FE data.
  std::vector<Eigen::MatrixXd> fe_nodes_B;
  std::vector<Eigen::VectorXd> xi;  ///< per body: modal coordinates (N entries)
  /// Per hinge: the deformed hinge point frames P (on body p) and Q (on body q) in N. For tree
  /// hinges Q's pose follows from P's by the joint; loop hinges show their closure error here.
  std::vector<FramePose> hinge_p, hinge_q;
  std::vector<FramePose> sensors;  ///< sensor triads S (deformed), in Model::sensors() order
  /// Per wheel: frame W at its sensor point, W = S turned by the spin angle about the spin axis
  /// (axis_S), so a marker fixed in W spins with the rotor.
  std::vector<FramePose> wheels;
  std::vector<double> wheel_angle;  ///< rad, spin angle relative to S
  std::vector<double> wheel_speed;  ///< rad/s, spin rate relative to S
  std::vector<ForceElementPose> force_elements;  ///< in Model::force_elements() order
  Eigen::Vector3d H_N = Eigen::Vector3d::Zero();  ///< system angular momentum about No, N m s (D-9)
  bool has_orbit = false;  ///< central body given: `lvlh` is the LVLH triad at No
  FramePose lvlh;
};

/// Evaluates SystemPose for states of one model. Holds its own Workspace (one per thread);
/// the Model is shared and never modified.
class PoseEvaluator {
 public:
  explicit PoseEvaluator(std::shared_ptr<const Model> model);
  ~PoseEvaluator();
  PoseEvaluator(const PoseEvaluator&) = delete;
  PoseEvaluator& operator=(const PoseEvaluator&) = delete;

  const Model& model() const { return *model_; }

  /// Pose at time t (s) and state y (Model::num_states() entries, the order of
  /// Model::state_names()). Runs one state-derivative evaluation (for H, the wheels and the
  /// force elements); if that fails (a state the dynamics reject) the positions are still given
  /// and H_N is NaN (spring tensions then use the speeds of the state). Throws
  /// std::invalid_argument on a wrong size.
  const SystemPose& Evaluate(double t, const Eigen::VectorXd& y);

  /// Pose from a results row in integration::OutputColumns(model) order (t, then the states,
  /// then the other outputs), as a run's TimeHistory holds it or a results CSV gives it.
  const SystemPose& EvaluateRow(const Eigen::VectorXd& row);

 private:
  std::shared_ptr<const Model> model_;
  std::unique_ptr<Workspace> ws_;
  SystemPose pose_;
};

}  // namespace flexdyn::dynamics
