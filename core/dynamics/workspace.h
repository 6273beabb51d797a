#pragma once
// Per-run scratch for the state-derivative evaluation. One Workspace per thread; the Model it is
// built from is shared and never modified (STYLE.md "Model, state, computation").

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <memory>
#include <vector>

#include "core/kinematics/hinge_kinematics.h"
#include "core/model/model.h"

namespace flexdyn::dynamics {

struct BodyWork {
  Eigen::Matrix3d R_NB = Eigen::Matrix3d::Identity();  ///< body attitude
  Eigen::Vector3d p_NB_N = Eigen::Vector3d::Zero();    ///< reference point position
  Eigen::VectorXd xi, xi_dot;                          ///< (N)
  Eigen::VectorXd U;      ///< (6+N) [w_NB_B, v_NB_B, xi_dot]
  Eigen::MatrixXd m;      ///< (6+N)^2 mass matrix [m](xi), II-86 (locked wheels included)
  /// [m] of the equations of motion: [m] less the spin inertia of variable-speed wheels
  /// (core/dynamics/momentum_wheels.h); equal to [m] on bodies without them.
  Eigen::MatrixXd m_eom;
  Eigen::LLT<Eigen::MatrixXd> m_llt;  ///< [m_eom] = L L^T (constant for rigid bodies)
  Eigen::VectorXd G;      ///< (6+N) force vector {G}, II-85
  Eigen::VectorXd U_dot;  ///< (6+N)
  // Scratch of the evaluation, sized once by the Workspace constructor.
  Eigen::VectorXd momentum;       ///< (6+N) [m] U, II-49
  Eigen::VectorXd force;          ///< (6+N) {G} plus the constraint forces [b]^T lambda
  Eigen::VectorXd G_c, elastic;   ///< (6+N), (N)
};

/// A momentum wheel during an evaluation (core/dynamics/momentum_wheels.h), frames in the names.
struct WheelWork {
  double angle = 0.0, speed = 0.0;                  ///< rad, rad/s relative to the sensor triad
  double motor_torque = 0.0, shaft_torque = 0.0;    ///< N m: command after limits; net of friction
  Eigen::Matrix3d R_BS = Eigen::Matrix3d::Identity();
  Eigen::Vector3d rho_B = Eigen::Vector3d::Zero();  ///< point position in B, m
  Eigen::Vector3d a_B = Eigen::Vector3d::UnitZ();   ///< spin axis along B
  Eigen::Vector3d w_NS_B = Eigen::Vector3d::Zero(); ///< sensor triad angular velocity, along B
  double a_dot_bdotU = 0.0;  ///< a^T (b^_dot U), rad/s^2 (II-107)
  Eigen::MatrixXd Jsigma;    ///< (3 x N) elastic rotation Jacobian at the point
};

/// A hinge with constrained coordinates acting on a body: its rows of II-5 load the body
/// through [b_p]^T (p_side) or [b_q]^T.
struct ConstraintIncidence {
  int hinge;
  bool p_side;
};

struct HingeWork {
  kinematics::HingeCoordinates coords;
  kinematics::HingeRates rates;
  Eigen::Matrix<double, 6, 1> beta = Eigen::Matrix<double, 6, 1>::Zero();  ///< coordinate values
  Eigen::Matrix<double, 6, 1> beta_dot = Eigen::Matrix<double, 6, 1>::Zero();
  // Point frames on their bodies at the current deformation.
  Eigen::Matrix3d R_BP = Eigen::Matrix3d::Identity(), R_BQ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d rho_p = Eigen::Vector3d::Zero(), rho_q = Eigen::Vector3d::Zero();
  Eigen::MatrixXd Jsigma_p, Jsigma_q;
  Eigen::Matrix3d R_PQ = Eigen::Matrix3d::Identity();
  /// R_PQ, [pi], [pi]^-1 of `coords` (UpdatePositions); for loop hinges formed from the Euler
  /// angles of the body poses, so its R_PQ may differ from the one above by the closure error.
  kinematics::HingeRotationTerms rotation;
  kinematics::HingeCoefficients coeff;
  Eigen::Matrix<double, 6, 1> velocity_product = Eigen::Matrix<double, 6, 1>::Zero();  ///< b_dot U
  Eigen::Matrix<double, 6, 1> closure = Eigen::Matrix<double, 6, 1>::Zero();  ///< loop hinges
  /// Target rate and acceleration of the constrained coordinates (II-5, II-6).
  Eigen::Matrix<double, 6, 1> alpha_dot = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> alpha_ddot = Eigen::Matrix<double, 6, 1>::Zero();
  /// Commanded coordinates: target value and rate from the state (core/dynamics/
  /// commanded_coordinates.h); the initial values until the first SetCommandedTargets.
  Eigen::Matrix<double, 6, 1> commanded_value = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> commanded_rate = Eigen::Matrix<double, 6, 1>::Zero();
};

class ConstraintSolver;

class Workspace {
 public:
  explicit Workspace(const Model& model);
  ~Workspace();
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;

  std::vector<BodyWork> bodies;
  std::vector<HingeWork> hinges;
  Eigen::VectorXd u;       ///< all speeds (independent and dependent)
  /// Closed loops: the positions the evaluation used, the state's with the loops closed
  /// (CloseLoopPositions); valid when `loops_closed`.
  Eigen::VectorXd q_closed;
  bool loops_closed = false;
  Eigen::VectorXd lambda;  ///< Lagrange multipliers, II-6 (num_constraints)
  /// Per body: the hinges with constrained coordinates that act on it (constraint forces).
  std::vector<std::vector<ConstraintIncidence>> body_constraints;
  std::unique_ptr<ConstraintSolver> constraint_solver;
  bool redundant_constraints_seen = false;  ///< minimum-norm multipliers were needed
  double time = 0.0;
  // Scratch of the evaluation, sized once by the constructor.
  Eigen::VectorXd u_state;         ///< all speeds from the state (num_speeds)
  Eigen::VectorXd u_dot;           ///< all speed rates (num_speeds)
  Eigen::VectorXd constraint_rhs;  ///< right-hand side of II-6 (num_constraints)
  /// Generalized input forces along the speeds (num_speeds, core/dynamics/generalized_inputs.h),
  /// or empty for none: the plant inputs of linear analysis.
  Eigen::VectorXd input_forces;
  std::vector<WheelWork> wheels;
  /// Commands added to the model's own (Model::control_command_names(): wheel torques, load
  /// components, commanded coordinates), or empty: the plant inputs of linear analysis.
  Eigen::VectorXd command_inputs;
  // Controllers (core/dynamics/control_coupling.h); empty without them and command inputs.
  Eigen::VectorXd control_signals;   ///< Model::control_signal_names() values
  Eigen::VectorXd control_commands;  ///< Model::control_command_names() values (+ command_inputs)
  Eigen::VectorXd control_state_dot; ///< rates of the controller continuous states
  Eigen::VectorXd control_discrete;  ///< held discrete states, updated by the simulator
  /// Applied forces of the generalized-force actuators along the speeds (num_speeds;
  /// core/dynamics/generalized_inputs.h AddActuatorForces), empty for a model without them.
  Eigen::VectorXd actuator_forces;
};

}  // namespace flexdyn::dynamics
