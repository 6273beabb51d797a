#pragma once
// Model: the compiled, immutable form of a ModelSpec (STYLE.md "spec -> Compile -> Model").
// Shared between threads as std::shared_ptr<const Model>; per-run data live in dynamics::Workspace.
//
// State vector y (CR-144020 eq. II-17, with our choice of independent variables, docs/theory.md):
//   y = [ q (positions) ; u_ind (independent speeds) ]
//   q: for each tree hinge, its free coordinates (Euler angles, or a unit quaternion q_PQ for a
//      hinge whose three rotations are all free, then free translations); for each body, xi.
//   u: for each tree hinge, the rates of its free coordinates (Euler rates, or w_PQ_Q for
//      quaternion hinges, then translation rates along P); for each body, xi_dot. In closed loops
//      some u are dependent and are recomputed from the rest at every evaluation (II-5).

#include <Eigen/Core>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/dynamics/body_inertia.h"
#include "core/model/diagnostics.h"
#include "core/model/load_function.h"
#include "core/model/model_spec.h"
#include "core/model/time_function.h"

namespace flexdyn {
namespace control {
class ControlSystem;
}

/// Spring/damper law on one hinge coordinate (linear or tabulated), CR-144020 eq. D-11.
struct SpringLaw {
  bool present = false;
  double stiffness = 0.0, damping = 0.0, neutral = 0.0;
  std::vector<double> table_x, table_force, table_energy;  ///< energy = integral of force dx
  std::vector<double> damping_rate, damping_force;  ///< nonlinear damper table, or empty

  /// Generalized force on the coordinate (N or N m).
  double Force(double x, double x_dot) const;
  /// Potential energy stored (J).
  double Energy(double x) const;
};

/// SpringLaw of a spec, with its checks (table rows, increasing x); problems go to *diagnostics
/// under `field`. core/model/model.cc.
SpringLaw CompileSpringLaw(const SpringSpec& spec, const std::string& field,
                           Diagnostics* diagnostics);

struct CompiledCoordinate {
  CoordinateMode mode = CoordinateMode::kLocked;
  double initial = 0.0;
  double rate = 0.0;
  TimeFunction prescribed;
  SpringLaw spring;
  /// kCommanded (core/dynamics/commanded_coordinates.h): the servo law; the target value is at
  /// y(aux_state_offset() + aux_index), its rate at + 1; the command is
  /// control_command_names()[command_index].
  CommandedSpec commanded;
  int aux_index = -1;
  int command_index = -1;
};

/// A generalized-force actuator along one speed: a free hinge coordinate (torque or force
/// between the hinge's two bodies) or a modal coordinate (modal force), driven by the command
/// control_command_names()[command_index] (docs/model-format.md "Hinge actuators";
/// core/dynamics/generalized_inputs.h). The applied force is clamp(command, +-max); with a slew
/// rate it is the first-order actuator state F' = clamp((clamp(u, +-max) - F)/time_constant,
/// +-slew_rate) at y(aux_state_offset() + aux_index).
struct ForceActuator {
  int speed = -1;          ///< index into the full speed vector (Model::speed_names())
  int command_index = -1;  ///< into Model::control_command_names()
  double max = 0.0;        ///< N m or N (modal: N m); 0 = unlimited
  double slew_rate = 0.0;  ///< N m/s or N/s; 0 = none (no actuator state)
  double time_constant = 0.01;  ///< s, with a slew rate
  int aux_index = -1;      ///< with a slew rate: the applied force's auxiliary state
  bool declared = false;   ///< the model file gives an actuator spec for it
};

/// A controller input that is a function of the state alone (not a sensor, wheel or commanded
/// coordinate): compiled only for the signals some controller reads.
struct StateSignal {
  enum class Kind {
    kPosition,    ///< y(index): a position (hinge coordinate, quaternion component, xi)
    kSpeed,       ///< u(index): a speed of the full speed vector (dependent ones included)
    kEulerAngle,  ///< Euler angle `index` (0..2) of the quaternion hinge `hinge`
    kMonitor,     ///< H_x H_y H_z L_x L_y L_z energy closure_error: `index` 0..7
    kRotationVector,  ///< component `index` (0..2) of phi = angle * axis of q_PQ (rad, |phi| <= pi)
                      ///< of the quaternion hinge `hinge`
  };
  int signal = -1;  ///< index into Model::control_signal_names()
  Kind kind = Kind::kPosition;
  int index = -1;
  int hinge = -1;
};

/// A commanded coordinate: coordinate `coord` (0..5) of hinge `hinge`.
struct CommandedCoordinateRef {
  int hinge = -1, coord = -1;
};

struct HingePoint {
  int body = -1;  ///< body index, -1 = inertial
  Eigen::Vector3d r_B = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_BP0 = Eigen::Matrix3d::Identity();
  Eigen::MatrixXd h;      ///< (3 x N) modal translation amplitudes (N = 0 on rigid bodies)
  Eigen::MatrixXd sigma;  ///< (3 x N) modal rotation amplitudes
};

struct Hinge {
  std::string name;
  HingePoint p, q;
  kinematics::EulerSequence sequence = kinematics::EulerSequence::k123;
  std::array<CompiledCoordinate, 6> coords;
  /// All three rotations free: attitude as a quaternion, rotational speeds w_PQ_Q (beyond the
  /// report: removes the Euler-angle singularity of tumbling bodies).
  bool quaternion = false;
  bool in_tree = true;
  bool p_is_parent = true;      ///< tree hinges: body p is nearer the ground than body q
  std::vector<int> free_coords;         ///< coordinate indices 0..5 with mode free
  std::vector<int> constrained_coords;  ///< locked, prescribed, commanded: rows of II-5
  int q_offset = -1, num_q = 0;         ///< slice of the position vector (tree hinges)
  int u_offset = -1, num_u = 0;         ///< slice of the full speed vector (tree hinges)
  int lambda_offset = 0;                ///< first row of this hinge in the constraint vector
};

struct Body {
  std::string name;
  dynamics::BodyInertia inertia;
  Eigen::MatrixXd stiffness, damping;  ///< (N x N) modal [k], [C]
  /// kGeometricLoadCases.size() (12) (N x N) load cases, or empty
  std::vector<Eigen::MatrixXd> geometric_stiffness;
  /// FE bodies only (else empty), for deformed shapes: node positions (n_nodes x 3, m) and mode
  /// shapes (6 n_nodes x N; x, y, z, rx, ry, rz per node), as in FiniteElementSpec.
  Eigen::MatrixXd fe_node_positions_B, fe_mode_shapes;
  int num_modes = 0;
  int xi_offset = -1;     ///< slice of the position vector
  int xidot_offset = -1;  ///< slice of the full speed vector
  int parent_hinge = -1;  ///< tree hinge joining this body to the part nearer the ground
};

/// A compiled sensor point (CR-144020 eqs. II-75 to II-79). `point.R_BP0` is the natural
/// misalignment R_BS0; h, sigma are (3 x N) of the sensor's body. point.body >= 0 always.
struct Sensor {
  std::string name;
  HingePoint point;
  int relative_to = -1;  ///< reference sensor for relative outputs, or -1
  Eigen::Vector3d boresight_R = Eigen::Vector3d::UnitZ();  ///< unit, along the reference triad
  bool euler_output = false;  ///< theta1..3 of R_NS in `sequence` among the outputs
  kinematics::EulerSequence sequence = kinematics::EulerSequence::k123;  ///< of all angle outputs
};

/// A force and torque at a sensor point, CR-144020 eq. II-74 (core/dynamics/applied_forces.h).
struct AppliedLoad {
  std::string name;
  int sensor = -1;              ///< index into Model::sensors()
  bool inertial_frame = false;  ///< components along N (else along the sensor triad S)
  std::array<LoadFunction, 3> force;   ///< N
  std::array<LoadFunction, 3> torque;  ///< N m
  int command_index = -1;  ///< first of force_x..z, torque_x..z in Model::control_command_names()
};

/// A compiled force element (ForceElementSpec; core/dynamics/force_elements.h). Points as hinge
/// points: body -1 = inertial, R_BP0 the triad of the point on its body.
struct ForceElement {
  std::string name;
  ForceElementSpec::Type type = ForceElementSpec::Type::kSpring;
  HingePoint from, to;
  /// kSpring: law in the length l (x = l, neutral = free length, damping in l_dot); the
  /// elastic tension is -law.Force(l, 0) + preload.
  SpringLaw law;
  double preload = 0.0;
  bool tension_only = false;
  Eigen::Matrix<double, 6, 6> K = Eigen::Matrix<double, 6, 6>::Zero();  ///< kBushing, symmetric
  Eigen::Matrix<double, 6, 6> C = Eigen::Matrix<double, 6, 6>::Zero();  ///< kBushing
};

/// Compiled `environment:` (core/dynamics/environment.h).
struct Environment {
  bool uniform_gravity = false;
  Eigen::Vector3d g_N = Eigen::Vector3d::Zero();  ///< m/s^2, in N
  bool central_body = false;
  double mu = 0.0;               ///< m^3/s^2
  double body_radius = 0.0;      ///< m, radius of the central body (shadow, altitude)
  // Keplerian reference orbit of the system origin (circular: e = 0, arg_periapsis = 0, M0 = u0).
  double semi_major_axis = 0.0;  ///< m
  double eccentricity = 0.0;
  double inclination = 0.0, raan = 0.0, arg_periapsis = 0.0;  ///< rad
  double mean_anomaly0 = 0.0;    ///< rad, at t = 0
  double mean_motion = 0.0;      ///< n = sqrt(mu / a^3), rad/s
  bool solar_pressure = false;
  Eigen::Vector3d sun_N = Eigen::Vector3d::UnitX();  ///< unit, from the central body toward the sun
  double solar_pressure_N_m2 = 0.0;
  enum class Shadow { kNone, kCylindrical, kConical };
  Shadow shadow = Shadow::kNone;  ///< eclipses by the central body (core/dynamics/eclipse.h)
  double sun_distance = 1.495978707e11;  ///< m, from the central body's centre
  double sun_radius = 6.957e8;           ///< m
  bool atmosphere = false;
  double density0 = 0.0, reference_altitude = 0.0, scale_height = 0.0;
};

/// A compiled thermal deformation model (core/dynamics/thermal_deformation.h).
struct ThermalDeformation {
  int body = -1, sensor = -1;  ///< sensor -1 when commanded
  /// xi_thermal = control_commands[command_index ..+N] (thermal.<body>.xi1..N), else the sun law.
  bool commanded = false;
  int command_index = -1;
  Eigen::Vector3d normal_S = Eigen::Vector3d::UnitZ();
  Eigen::VectorXd xi_sun;  ///< (N)
};

/// A compiled flat plate (core/dynamics/surface_forces.h).
struct Surface {
  std::string name;
  int sensor = -1;
  Eigen::Vector3d normal_S = Eigen::Vector3d::UnitZ();  ///< unit outward normal along S
  double area = 0.0, specular = 0.0, diffuse = 0.0, drag_coefficient = 0.0;
};

/// A compiled momentum wheel (CR-144020 section II.E.1, core/dynamics/momentum_wheels.h).
struct MomentumWheel {
  std::string name;
  int sensor = -1;  ///< index into Model::sensors(); the wheel turns with that triad S
  int body = -1;    ///< the sensor's body
  Eigen::Vector3d axis_S = Eigen::Vector3d::UnitZ();  ///< unit spin axis {P_w} along S, II-101
  double J_s = 0.0, J_t = 0.0;                        ///< spin and transverse inertia, kg m^2
  bool constant_speed = false;
  double speed0 = 0.0, angle0 = 0.0;  ///< rad/s, rad (relative to S)
  LoadFunction torque;                ///< motor torque command, N m
  double max_torque = 0.0, max_speed = 0.0;  ///< 0 = unlimited
  double viscous_friction = 0.0, coulomb_friction = 0.0, coulomb_speed = 1e-3;
  double static_imbalance = 0.0, dynamic_imbalance = 0.0;
  /// Spin angle at y(aux_state_offset() + aux_index); the spin rate follows unless constant speed.
  int aux_index = -1;
  int command_index = -1;  ///< into Model::control_command_names() (variable-speed wheels)
};

struct CompileOptions {
  /// false reproduces the report's conventional formulation (no geometric stiffening).
  bool geometric_stiffening = true;
};

class Model {
 public:
  const std::string& name() const { return name_; }
  int num_bodies() const { return static_cast<int>(bodies_.size()); }
  int num_hinges() const { return static_cast<int>(hinges_.size()); }
  const std::vector<Body>& bodies() const { return bodies_; }
  const std::vector<Hinge>& hinges() const { return hinges_; }
  const Body& body(int i) const { return bodies_.at(i); }
  const Hinge& hinge(int i) const { return hinges_.at(i); }

  int num_positions() const { return num_q_; }
  int num_speeds() const { return num_u_; }  ///< all speeds, independent and dependent
  int num_independent_speeds() const { return static_cast<int>(independent_speeds_.size()); }
  /// y = [q (num_positions); independent speeds; auxiliary states (wheel spin angles and rates,
  /// commanded hinge coordinates and their rates, controller states)].
  int num_states() const { return num_q_ + num_independent_speeds() + num_aux_states(); }
  int num_aux_states() const { return static_cast<int>(aux_state_names_.size()); }
  int aux_state_offset() const { return num_q_ + num_independent_speeds(); }
  /// True if auxiliary state k (0-based within the auxiliary states) is a speed (a wheel's spin
  /// rate, a commanded coordinate's rate) rather than a position-like state (spin angle,
  /// commanded coordinate value, controller state).
  bool aux_state_is_speed(int k) const { return aux_state_is_speed_.at(k); }
  int num_constraints() const { return num_constraints_; }
  int max_body_size() const { return max_body_size_; }

  /// Tree hinges in base-to-tip order (each hinge's parent body is already placed).
  const std::vector<int>& tree_order() const { return tree_order_; }
  const std::vector<int>& loop_hinges() const { return loop_hinges_; }
  const std::vector<int>& independent_speeds() const { return independent_speeds_; }
  const std::vector<int>& dependent_speeds() const { return dependent_speeds_; }
  bool has_loops() const { return !loop_hinges_.empty(); }

  const std::vector<std::string>& position_names() const { return position_names_; }
  const std::vector<std::string>& speed_names() const { return speed_names_; }
  /// Names of the state vector entries, e.g. "hinge.h1.theta1", "body.boom.xi2_dot".
  std::vector<std::string> state_names() const;

  /// Consistent initial state built from the user's initial conditions (CR-144020 p. II-6).
  const Eigen::VectorXd& initial_state() const { return initial_state_; }
  const SimulationSpec& simulation() const { return simulation_; }
  const CompileOptions& options() const { return options_; }

  /// Sensor points, applied loads and environment (docs/model-format.md "sensors", "loads",
  /// "environment"), compiled by CompileEnvironment (core/model/compile_environment.cc).
  int num_sensors() const { return static_cast<int>(sensors_.size()); }
  const std::vector<Sensor>& sensors() const { return sensors_; }
  const Sensor& sensor(int i) const { return sensors_.at(i); }
  const std::vector<AppliedLoad>& loads() const { return loads_; }
  /// Springs, tethers and bushings between points (core/dynamics/force_elements.h).
  const std::vector<ForceElement>& force_elements() const { return force_elements_; }
  const Environment& environment() const { return environment_; }
  const std::vector<Surface>& surfaces() const { return surfaces_; }
  const std::vector<ThermalDeformation>& thermal() const { return thermal_; }
  int num_wheels() const { return static_cast<int>(wheels_.size()); }
  const std::vector<MomentumWheel>& wheels() const { return wheels_; }
  /// The controllers (core/control/control_system.h), or nullptr without `controllers:`. Their
  /// continuous states follow the wheel states in y; their discrete states live in the run.
  const control::ControlSystem* control() const { return control_.get(); }
  /// Commanded hinge coordinates (mode kCommanded), in hinge order; their auxiliary states
  /// follow the wheel states.
  const std::vector<CommandedCoordinateRef>& commanded_coordinates() const {
    return commanded_coordinates_;
  }
  /// y index of the first controller state.
  int control_state_offset() const {
    return aux_state_offset() + num_wheel_states_ +
           2 * static_cast<int>(commanded_coordinates_.size()) + num_actuator_states_;
  }
  /// Generalized-force actuators: one per free coordinate of a tree hinge and per modal
  /// coordinate, in speed order (commands hinge.<h>.<coord>.torque / .force, hinge.<h>.w_x.torque
  /// for quaternion hinges, body.<b>.xiK.force). The slew-limited ones have an auxiliary state
  /// after the commanded coordinates' (before the controller states).
  const std::vector<ForceActuator>& actuators() const { return actuators_; }
  /// All state signals of control_signal_names() (after the commanded coordinates' signals).
  const std::vector<StateSignal>& state_signals() const { return state_signals_; }
  /// The state signals the controllers read (empty without controllers): only these are
  /// computed at every right-hand side.
  const std::vector<StateSignal>& control_state_signals() const { return control_state_signals_; }
  /// Inputs the controllers read: the sensor signals, then wheel.<name>.angle and .speed, then
  /// hinge.<h>.<coord> and hinge.<h>.<coord>_dot of the commanded coordinates, then the state
  /// signals named as the results columns: every position (free hinge coordinates, quaternion
  /// q_w..q_z, body.<b>.xiK), every speed (..._dot, w_x..w_z, dependent loop rates), the Euler
  /// angles hinge.<h>.theta1..3 of quaternion hinges, H_x H_y H_z L_x L_y L_z energy
  /// closure_error.
  const std::vector<std::string>& control_signal_names() const { return control_signal_names_; }
  /// Commands they may drive: wheel.<name>.torque, load.<name>.force_x .. torque_z (added to
  /// the model's own time functions), then hinge.<h>.<coord>.rate (or .acceleration) of the
  /// commanded coordinates, thermal.<b>.xiK, then the actuators() commands.
  const std::vector<std::string>& control_command_names() const { return control_command_names_; }
  /// Per sensor: does a controller read any of its signals (the sensor outputs computed at every
  /// right-hand side; all false without controllers).
  const std::vector<bool>& control_sensors_read() const { return control_sensors_read_; }
  /// Indices into wheels() of the wheels on body b.
  const std::vector<int>& wheels_on_body(int b) const { return wheels_on_body_.at(b); }

 private:
  friend std::shared_ptr<const Model> Compile(const ModelSpec&, const CompileOptions&,
                                              Diagnostics*);
  friend void CompileEnvironment(const ModelSpec&, Model*, Diagnostics*);
  friend void CompileWheels(const ModelSpec&, Model*, Diagnostics*);
  friend void CompileForceElements(const ModelSpec&, Model*, Diagnostics*);
  friend void CompileControllers(const ModelSpec&, Model*, Diagnostics*);
  friend void CompileActuators(const ModelSpec&, Model*, Diagnostics*);
  friend bool CompileLoopInitialState(const ModelSpec&, Model*, Eigen::VectorXd*, Eigen::VectorXd*,
                                      Diagnostics*);
  std::string name_;
  std::vector<Body> bodies_;
  std::vector<Hinge> hinges_;
  int num_q_ = 0, num_u_ = 0, num_constraints_ = 0, max_body_size_ = 6;
  std::vector<int> tree_order_, loop_hinges_, independent_speeds_, dependent_speeds_;
  std::vector<std::string> position_names_, speed_names_;
  Eigen::VectorXd initial_state_;
  SimulationSpec simulation_;
  CompileOptions options_;
  std::vector<Sensor> sensors_;
  std::vector<AppliedLoad> loads_;
  std::vector<ForceElement> force_elements_;
  Environment environment_;
  std::vector<Surface> surfaces_;
  std::vector<ThermalDeformation> thermal_;
  std::vector<MomentumWheel> wheels_;
  std::vector<std::vector<int>> wheels_on_body_;
  std::vector<std::string> aux_state_names_;
  std::vector<bool> aux_state_is_speed_;
  Eigen::VectorXd aux_initial_state_;
  int num_wheel_states_ = 0;
  std::vector<CommandedCoordinateRef> commanded_coordinates_;
  std::vector<ForceActuator> actuators_;
  int num_actuator_states_ = 0;
  std::vector<StateSignal> state_signals_, control_state_signals_;
  std::shared_ptr<const control::ControlSystem> control_;
  std::vector<std::string> control_signal_names_, control_command_names_;
  std::vector<bool> control_sensors_read_;
};

/// Compiles spec.sensors, spec.loads and spec.environment into *model (whose bodies are already
/// compiled); problems go to *diagnostics. Called by Compile().
void CompileEnvironment(const ModelSpec& spec, Model* model, Diagnostics* diagnostics);

/// A hinge or sensor point on body `body` (-1: the inertial frame): position, misalignment and
/// the modal translation h and rotation sigma at the point (CR-144020 eqs. II-75, II-76), from
/// the point's own amplitudes or its FE node. model's bodies must be compiled.
void CompileBodyPoint(const ModelSpec& spec, const Model& model, int body,
                      const HingePointSpec& ps, const std::string& field, HingePoint* point,
                      Diagnostics* diagnostics);

/// Compiles spec.force_elements into *model (bodies compiled). core/model/compile_force_elements.cc.
void CompileForceElements(const ModelSpec& spec, Model* model, Diagnostics* diagnostics);

/// Compiles spec.wheels into *model (after CompileEnvironment: wheels sit at sensors) and appends
/// their auxiliary states. core/model/compile_wheels.cc.
void CompileWheels(const ModelSpec& spec, Model* model, Diagnostics* diagnostics);

/// The generalized-force actuators (Model::actuators()) and their commands and states; called
/// by CompileControllers. core/model/compile_controllers.cc.
void CompileActuators(const ModelSpec& spec, Model* model, Diagnostics* diagnostics);

/// Consistent initial state of a model with closed loops (docs/theory.md 5.2): picks the
/// dependent speeds, closes the initial positions *q (independent hinge coordinates held,
/// the rest moved by the smallest correction) and sets the dependent rates in *u; notes and
/// warnings say what changed. False, with an error, if the loops cannot be closed.
/// core/model/compile_loops.cc.
bool CompileLoopInitialState(const ModelSpec& spec, Model* model, Eigen::VectorXd* q,
                             Eigen::VectorXd* u, Diagnostics* diagnostics);

/// Compiles spec.controllers against the model's signals and commands (after CompileWheels) and
/// appends their continuous states. core/model/compile_controllers.cc.
void CompileControllers(const ModelSpec& spec, Model* model, Diagnostics* diagnostics);

/// The spec with every `inertia_in_body: false` wheel's mass and locked inertia added to its
/// (rigid) body's mass properties, so that the body data hold the locked wheel (report practice).
ModelSpec AddWheelMassToBodies(const ModelSpec& spec, Diagnostics* diagnostics);

/// Checks the spec and compiles it. Returns nullptr when `diagnostics` holds errors; warnings
/// and notes (e.g. "dependent modal rate replaced") are added either way.
std::shared_ptr<const Model> Compile(const ModelSpec& spec, const CompileOptions& options,
                                     Diagnostics* diagnostics);

}  // namespace flexdyn
