#pragma once
// ModelSpec: the editable description of a FlexDyn model, exactly what a model file holds
// (docs/model-format.md). It is plain data; io::ReadModelFile fills it, model::Compile checks it and
// turns it into the immutable Model. Every quantity is SI (kg, m, s, rad, N, N m); conversions from
// the file's unit strings happen in io/.
//
// Frames: B = a body's reference frame (origin at its reference point, which need not be the mass
// centre); P, Q = the triads of a hinge's two points; N = inertial.

#include <Eigen/Core>
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/control/controller_spec.h"
#include "core/kinematics/rotation.h"
#include "core/model/time_function_spec.h"
#include "core/model/diagnostics.h"

namespace flexdyn {

/// Spring/damper on one free hinge coordinate: generalized force
///   f = -stiffness * (x - neutral) - damping * x_dot            (linear), or
///   f = -table_force(x) - damping * x_dot                        (nonlinear, table in x).
struct SpringSpec {
  bool present = false;
  double stiffness = 0.0;  ///< N/m or N m/rad
  double damping = 0.0;    ///< N s/m or N m s/rad
  double neutral = 0.0;    ///< m or rad
  std::vector<double> table_x, table_force;  ///< nonlinear characteristic (restoring force at x)
  /// Nonlinear damper (replaces `damping`): f = -damping_table(x_dot), rate in m/s or rad/s,
  /// force in N or N m, interpolated linearly (linear beyond the ends). Empty: linear damping.
  std::vector<double> damping_table_rate, damping_table_force;
  SourceLoc loc;
};

enum class CoordinateMode { kFree, kLocked, kPrescribed, kCommanded };

/// How a controller drives a commanded coordinate (docs/model-format.md "Commanded
/// coordinates"). The coordinate is constrained like a prescribed one (a row of II-5); its target
/// value and rate are auxiliary states and its target acceleration is
///   kRate:         a = (clamp(u, +-rate_limit) - rate) / servo_time_constant  (first-order servo)
///   kAcceleration: a = u, kept within [(-rate_limit - rate), (rate_limit - rate)] / servo_time_constant
/// then clamped to +-acceleration_limit, with u the command hinge.<h>.<coord>.rate / .acceleration.
struct CommandedSpec {
  enum class Kind { kRate, kAcceleration };
  Kind kind = Kind::kRate;
  double servo_time_constant = 0.0;  ///< s; required (> 0) for kRate and with a rate limit
  double rate_limit = 0.0;           ///< rad/s or m/s; 0 = none
  double acceleration_limit = 0.0;   ///< rad/s^2 or m/s^2; 0 = none
  SourceLoc loc;
};

/// A torque (theta) or force (x, y, z) actuator on a free coordinate, driven by the controller
/// command hinge.<h>.<coord>.torque / .force (docs/model-format.md "Hinge actuators").
struct ActuatorSpec {
  bool present = false;
  double max = 0.0;            ///< max_torque (N m) / max_force (N): saturation; 0 = none
  double slew_rate = 0.0;      ///< N m/s or N/s: rate limit of the applied torque; 0 = none
  double time_constant = 0.01; ///< s: first-order tracking of the slew-limited actuator state
  SourceLoc loc;
};

/// One of the six relative coordinates of a hinge: theta1..3 (Euler angles, rad) or x, y, z
/// (translation of q from p along the P triad, m).
struct CoordinateSpec {
  CoordinateMode mode = CoordinateMode::kLocked;
  double initial = 0.0;  ///< initial value (free, commanded), or the fixed value (locked)
  double rate = 0.0;     ///< initial rate (free, commanded); ignored for locked
  TimeFunctionSpec prescribed;  ///< used when mode == kPrescribed
  CommandedSpec commanded;      ///< used when mode == kCommanded
  SpringSpec spring;
  ActuatorSpec actuator;        ///< free coordinates only
  SourceLoc loc;
};

/// A point of a hinge on one body (CR-144020 Fig. I-2).
struct HingePointSpec {
  std::string body;  ///< body name, or "inertial" (the ground)
  Eigen::Vector3d position_B = Eigen::Vector3d::Zero();  ///< undeformed position on the body, m
  Eigen::Matrix3d R_BP0 = Eigen::Matrix3d::Identity();    ///< natural misalignment of the triad
  /// Modal translation h (3 x N) and rotation sigma (3 x N) amplitudes at the point, body frame.
  /// Empty on rigid bodies. On FE bodies they may instead come from `fe_node`.
  Eigen::MatrixXd modal_translation, modal_rotation;
  int fe_node = -1;  ///< 0-based FE node whose mode-shape rows give h and sigma, or -1
  SourceLoc loc;
};

/// A hinge: two points p (on body m) and q (on body n) and six relative coordinates.
/// Hinge 1 (the first in the file) joins the inertial frame (p) to body 1 (q).
struct HingeSpec {
  std::string name;
  HingePointSpec p, q;
  kinematics::EulerSequence sequence = kinematics::EulerSequence::k123;
  std::array<CoordinateSpec, 6> coordinates;  ///< theta1, theta2, theta3, x, y, z
  /// Hinges with three free rotations (quaternion attitude) only, in place of the theta initial
  /// values and rates (docs/model-format.md "Initial attitude"): R_PQ at t = 0 as a unit
  /// quaternion (w, x, y, z), and the relative angular velocity w_PQ_Q, rad/s (the results'
  /// hinge.<h>.w_x .. w_z columns). No Euler-angle singularity on the way in.
  std::optional<Eigen::Vector4d> initial_quaternion;
  std::optional<Eigen::Vector3d> initial_rates_Q;
  SourceLoc loc;
};

/// Inertial integrals given directly (CR-144020 eqs. II-30 to II-37, option (b)).
/// All about the body reference point in the body frame; N = number of modes.
struct ModalIntegralsSpec {
  Eigen::MatrixXd a;   ///< (3 x N)  a_k = integral phi_k dm                          (II-33)
  Eigen::MatrixXd e;   ///< (N x N)  e_jk = integral phi_j . phi_k dm; default identity (II-34)
  Eigen::MatrixXd d0;  ///< (3 x N)  d_k = integral rho0 x phi_k dm (+ rotary inertia)  (II-36)
  std::vector<Eigen::Matrix3d> b;  ///< N of (3x3): b_j = integral rho0 phi_j^T dm      (II-32)
  std::vector<Eigen::Matrix3d> c;  ///< N*N of (3x3), [j*N+k]: integral phi_j phi_k^T dm (II-32)
};

/// Finite-element description (option (a), CR-144020 appendix A).
struct FiniteElementSpec {
  Eigen::MatrixXd node_positions_B;  ///< (n_nodes x 3), m
  /// (6 n_nodes x 6 n_nodes) mass matrix, lumped or consistent, DOFs ordered node by node
  /// (x, y, z, rx, ry, rz of node 0, then node 1, ...). The reader converts other orderings.
  Eigen::MatrixXd mass_matrix;
  /// (6 n_nodes x N) mode shapes in the same DOF order: translation h and rotation sigma rows.
  Eigen::MatrixXd mode_shapes;
  /// Optional beam elements (pairs of 0-based node indices) with axial properties, used to form
  /// geometric stiffness from the inertial loading. Empty if none.
  std::vector<std::array<int, 2>> beam_elements;
  int root_node = 0;  ///< clamped node of the beam tree (load path for geometric stiffness)
};

/// Geometric stiffness (beyond CR-144020): generalized elastic force -K_G(load) * xi with
///   K_G = sum_c load_c * cases[c],
/// load_c the body-frame inertial loading coefficients in kGeometricLoadCases order:
///   W_xx, W_yy, W_zz, W_xy, W_xz, W_yz  (W = w w^T - |w|^2 I, the centripetal field -W rho),
///   a_x, a_y, a_z                       (uniform field -a, a = v_dot + w x v: the inertial
///                                        acceleration of the reference point, along B),
///   wdot_x, wdot_y, wdot_z              (tangential field -w_dot x rho).
/// w, v, w_dot, v_dot are the body's U and U_dot (first six entries). v_dot and w_dot come out
/// of the same evaluation (docs/theory.md 5.3: fixed-point iteration).
struct GeometricStiffnessSpec {
  bool present = false;
  bool from_fe = false;                ///< compute from FE beam elements
  /// kGeometricLoadCases.size() (12) of (N x N) when given directly (missing cases are zero);
  /// Compile() also accepts the first 9 only (wdot cases zero).
  std::vector<Eigen::MatrixXd> cases;
};

struct FlexibleSpec {
  enum class Source { kModalIntegrals, kFiniteElement };
  Source source = Source::kModalIntegrals;
  int num_modes = 0;
  /// `modes: [k1, k2, ...]` of a finite_element body: the 1-based mode-shape columns chosen,
  /// increasing (empty for `modes: N`, the first N). The matrices here hold only those N modes.
  std::vector<int> mode_numbers;
  ModalIntegralsSpec integrals;
  FiniteElementSpec fe;
  Eigen::MatrixXd stiffness;  ///< (N x N) modal [k]; omega^2 on the diagonal for normal modes
  Eigen::MatrixXd damping;    ///< (N x N) modal [C]
  GeometricStiffnessSpec geometric_stiffness;
  Eigen::VectorXd xi0, xi_dot0;  ///< initial modal coordinates and rates (N)
  SourceLoc loc;
};

/// One shape of a body's 3-D view (docs/model-format.md "geometry"). Display only: Compile and
/// the dynamics ignore it. A shape has its own frame G, placed in B by position_B and R_BG
/// (v_B = R_BG v_G + position_B); box, cylinder, sphere and cone are centred on G's origin, the
/// cylinder's and cone's axis is G's `axis` (the cone's base at -length/2, its apex at +length/2).
struct GeometrySpec {
  enum class Type {
    kBox,       ///< edge lengths `size` along G's x, y, z
    kCylinder,  ///< `radius`, `length` along `axis`
    kSphere,    ///< `radius`
    kCone,      ///< base `radius`, `length` along `axis`
    kMesh,      ///< triangles of an STL or OBJ file, vertices times `scale` in G
    kFeMesh,    ///< FE bodies: nodes, beam_elements and `triangles`, deformed by the modes
  };
  Type type = Type::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box: lx, ly, lz, m
  double radius = 0.0;                             ///< cylinder, sphere, cone, m
  double length = 0.0;                             ///< cylinder, cone, m
  int axis = 2;                                    ///< cylinder, cone: 0, 1, 2 = x, y, z of G
  /// mesh: the path as written in the file; a relative path is relative to the directory of
  /// ModelSpec::source_file (resolve with io::ResolveSidePath(mesh_file, spec.source_file)).
  std::string mesh_file;
  double mesh_scale = 1.0;  ///< mesh: metres per file unit (0.001 for a file in mm)
  /// fe_mesh: shell triangles, 0-based rows of the body's FE `nodes`. Empty if none.
  std::vector<std::array<int, 3>> triangles;
  Eigen::Vector3d position_B = Eigen::Vector3d::Zero();  ///< origin of G in B, m (not fe_mesh)
  Eigen::Matrix3d R_BG = Eigen::Matrix3d::Identity();    ///< orientation of G in B (not fe_mesh)
  std::optional<Eigen::Vector3d> color;  ///< red, green, blue in [0, 1]; empty = viewer default
  double opacity = 1.0;                  ///< [0, 1], 0 = invisible
  SourceLoc loc;
};

struct BodySpec {
  std::string name;
  double mass = 0.0;                                       ///< kg
  Eigen::Vector3d first_moment_B = Eigen::Vector3d::Zero();  ///< integral rho dm, kg m
  Eigen::Matrix3d inertia_B = Eigen::Matrix3d::Zero();  ///< about the reference point, kg m^2
  bool mass_properties_given = false;  ///< false for FE bodies whose rigid properties come from FE
  std::optional<FlexibleSpec> flexible;
  /// Shapes drawn for the body in the 3-D view, in file order. Empty: the viewer's default
  /// (a finite_element body is drawn as if given one {type: fe_mesh}).
  std::vector<GeometrySpec> geometry;
  SourceLoc loc;
};

enum class IntegrationMethod { kBdf, kAdams };

/// The `simulation:` section: defaults for simulate, overridable on the command line.
struct SimulationSpec {
  double t_end = 10.0;
  double output_step = 0.01;
  double rtol = 1e-8;
  double atol = 1e-10;
  double max_step = 0.0;  ///< 0 = no limit
  IntegrationMethod method = IntegrationMethod::kAdams;
  SourceLoc loc;
};

/// A sensor point (CR-144020 section II.C.1, Fig. II-2): a triad S fixed to a structural point of
/// a body. `point` uses the hinge-point description: body, undeformed position in B, natural
/// misalignment R_BS0 (v_B = R_BS0 v_S), modal translation h_s and rotation sigma_s (II-75, II-76)
/// or an FE node. `point.body` must be a body, not "inertial".
struct SensorSpec {
  std::string name;
  HingePointSpec point;
  /// Optional reference sensor R: adds this sensor's line of sight, range, attitude and the
  /// pointing error of R's boresight as seen from R (docs/model-format.md "sensors").
  std::string relative_to;
  Eigen::Vector3d boresight_R = Eigen::Vector3d::UnitZ();  ///< boresight along R's triad (any length)
  /// Adds the inertial Euler angles theta1..3 of R_NS in this sequence, which the LVLH and
  /// relative angles then use too (default for those: 123).
  std::optional<kinematics::EulerSequence> euler_sequence;
  SourceLoc loc;
};

/// A force and a torque applied at a sensor point (CR-144020 eqs. II-73, II-74).
struct LoadSpec {
  enum class Frame {
    kBody,      ///< components along the sensor triad S (moves with the body and its deformation)
    kInertial,  ///< components along N
  };
  std::string name;
  std::string sensor;  ///< name of a sensor in `sensors`
  Frame frame = Frame::kBody;
  std::array<LoadFunctionSpec, 3> force;   ///< N
  std::array<LoadFunctionSpec, 3> torque;  ///< N m
  SourceLoc loc;
};

/// A force element between two points (docs/model-format.md "force_elements"): `from` and `to`
/// are points on bodies or on "inertial" (position in B, orientation R_BP0 of the triad, FE node).
///  kSpring: point-to-point spring-damper; tension T = preload + stiffness (l - free_length)
///           (or table_tension(l)) + damping l_dot along the line from `from` to `to`
///           (T > 0 pulls the points together); tension_only: T = max(T, 0) (a tether).
///  kBushing: six-axis bushing on e = [phi; d] of the `to` triad relative to the `from` triad,
///           along `from` (phi: rotation vector of R_FT, d: translation): wrench -K e - C e_dot.
struct ForceElementSpec {
  enum class Type { kSpring, kBushing };
  std::string name;
  Type type = Type::kSpring;
  HingePointSpec from, to;
  // kSpring
  double stiffness = 0.0;    ///< N/m
  double damping = 0.0;      ///< N s/m
  double free_length = 0.0;  ///< m
  double preload = 0.0;      ///< N, tension at the free length
  std::vector<double> table_length, table_tension;  ///< m, N: tabulated law (replaces stiffness)
  bool tension_only = false;
  // kBushing: rows and columns [rx, ry, rz, x, y, z]
  Eigen::Matrix<double, 6, 6> stiffness6 = Eigen::Matrix<double, 6, 6>::Zero();  ///< N m/rad, N/m
  Eigen::Matrix<double, 6, 6> damping6 = Eigen::Matrix<double, 6, 6>::Zero();    ///< N m s/rad, N s/m
  SourceLoc loc;
};

/// Reference orbit of the system origin about the central body (docs/model-format.md
/// "environment"). Circular: r_o(t) = radius R_z(raan) R_x(inclination) [cos u, sin u, 0] in N
/// with u(t) = arg_latitude0 + n t. Keplerian: the ellipse (semi_major_axis, eccentricity,
/// inclination, raan, arg_periapsis) with true anomaly true_anomaly0 at t = 0.
struct OrbitSpec {
  enum class Type { kCircular, kKeplerian };
  Type type = Type::kCircular;
  double radius = 0.0;           ///< m (circular)
  double semi_major_axis = 0.0;  ///< m (keplerian)
  double eccentricity = 0.0;     ///< keplerian, 0 <= e < 1
  double inclination = 0.0;      ///< rad
  double raan = 0.0;             ///< right ascension of the ascending node, rad
  double arg_periapsis = 0.0;    ///< rad (keplerian)
  double arg_latitude0 = 0.0;    ///< argument of latitude at t = 0, rad (circular)
  double true_anomaly0 = 0.0;    ///< true anomaly at t = 0, rad (keplerian)
  SourceLoc loc;
};

/// Central-body gravity with the gravity-gradient force, torque and modal forces
/// (CR-144020 eqs. II-113 to II-127).
struct CentralBodySpec {
  double mu = 3.986004418e14;  ///< gravitational parameter G M, m^3/s^2 (default: Earth)
  double radius = 6378137.0;   ///< m, of the central body (shadow, atmosphere altitude)
  OrbitSpec orbit;
  SourceLoc loc;
};

/// Solar radiation pressure on the model's surfaces.
struct SolarPressureSpec {
  Eigen::Vector3d sun_direction_N = Eigen::Vector3d::UnitX();  ///< toward the sun, in N (any length)
  double pressure = 4.56e-6;  ///< N/m^2, solar flux / c at 1 AU
  /// Eclipses by the central body; kDefault = conical with a central body, none without.
  enum class Shadow { kDefault, kNone, kCylindrical, kConical };
  Shadow shadow = Shadow::kDefault;
  double sun_distance = 1.495978707e11;  ///< m, 1 AU
  SourceLoc loc;
};

/// An exponential atmosphere rho = rho0 exp(-(h - h0) / H) (h the altitude above the central
/// body's radius; a constant rho0 without a central body), at rest in N.
struct AtmosphereSpec {
  double density0 = 0.0;            ///< kg/m^3 at the reference altitude
  double reference_altitude = 0.0;  ///< m
  double scale_height = 0.0;        ///< m; 0 = constant density
  SourceLoc loc;
};

/// The `environment:` section.
struct EnvironmentSpec {
  std::optional<Eigen::Vector3d> uniform_gravity_N;  ///< m/s^2, in N
  std::optional<CentralBodySpec> central_body;
  std::optional<SolarPressureSpec> solar_pressure;
  std::optional<AtmosphereSpec> atmosphere;
  SourceLoc loc;
};

/// Thermal deformation of a flexible body (CR-144020 section II.E): the elastic restoring force
/// becomes -[k](xi - xi_thermal) with xi_thermal = xi_sun max(0, n . s), n an axis of a sensor
/// triad and s the sun direction of environment.solar_pressure (a simple sun-angle model), or
/// xi_thermal from user code through controller commands.
struct ThermalSpec {
  /// sun_angle: the built-in law above; command: xi_thermal is written by a controller (a block
  /// diagram or a C plugin: user code) as the commands thermal.<body>.xi1..N.
  enum class Law { kSunAngle, kCommand };
  Law law = Law::kSunAngle;
  std::string body;       ///< a flexible body
  std::string sensor;     ///< sensor whose triad gives the sun-facing normal
  int normal_axis = 2;    ///< 0, 1, 2 = l, m, n
  Eigen::VectorXd xi_sun; ///< (N) thermal modal deformation in full, normal sun
  SourceLoc loc;
};

/// A one-sided flat plate at a sensor point for solar radiation pressure and aerodynamic drag.
struct SurfaceSpec {
  std::string name;
  std::string sensor;       ///< name of a sensor in `sensors`; the plate's centre of pressure
  int normal_axis = 2;      ///< 0, 1, 2 = l, m, n of the sensor triad: the outward normal
  double area = 0.0;        ///< m^2
  double specular = 0.0;    ///< specular reflectivity; absorbed = 1 - specular - diffuse
  double diffuse = 0.0;     ///< diffuse reflectivity
  double drag_coefficient = 2.2;
  SourceLoc loc;
};

/// A momentum wheel (CR-144020 section II.E.1, eqs. II-98 to II-111): an axisymmetric rotor at a
/// sensor point, spinning about the l, m or n axis of the sensor triad.
struct WheelSpec {
  std::string name;
  std::string sensor;                 ///< name of a sensor in `sensors`
  int spin_axis = 2;                  ///< 0, 1, 2 = l, m, n of the sensor triad ({P_w} of II-101)
  double spin_inertia = 0.0;          ///< J_s, kg m^2
  double transverse_inertia = 0.0;    ///< J_T, kg m^2
  double mass = 0.0;                  ///< kg (used only when !inertia_in_body)
  /// True (the report's practice, p. II-98): the body's mass properties already hold the locked
  /// wheel. False: the compiler adds mass, J_s and J_T at the sensor point (rigid bodies only).
  bool inertia_in_body = true;
  bool constant_speed = false;        ///< gyroscopic only: the spin rate stays at initial_speed
  double initial_speed = 0.0;         ///< rad/s, relative to the sensor triad (theta_dot)
  double initial_angle = 0.0;         ///< rad
  LoadFunctionSpec torque;            ///< motor torque on the rotor about the spin axis, N m
  double max_torque = 0.0;            ///< N m; 0 = unlimited
  double max_speed = 0.0;             ///< rad/s; 0 = unlimited (the motor stops pushing beyond)
  double viscous_friction = 0.0;      ///< N m s/rad
  double coulomb_friction = 0.0;      ///< N m
  double coulomb_speed = 1e-3;        ///< rad/s: tanh smoothing of the Coulomb friction sign
  double static_imbalance = 0.0;      ///< kg m: rotating radial force U_s theta_dot^2
  double dynamic_imbalance = 0.0;     ///< kg m^2: rotating transverse torque U_d theta_dot^2
  SourceLoc loc;
};

/// The `layout:` section: where the workbench's graph editor draws the node of each body and of
/// the ground. Display only, ignored by the engine.
struct LayoutSpec {
  /// Node name (a body name or "inertial") -> scene position x, y in scene pixels (Qt scene
  /// coordinates: x to the right, y down). Names of no body are kept (the reader warns).
  std::map<std::string, Eigen::Vector2d> node_positions;
  SourceLoc loc;  ///< the `layout:` key
};

struct ModelSpec {
  int format_version = 1;
  std::string name;
  std::string source_file;  ///< path the spec was read from (for relative side files and messages)
  std::vector<BodySpec> bodies;
  std::vector<HingeSpec> hinges;
  SimulationSpec simulation;
  std::vector<SensorSpec> sensors;
  std::vector<LoadSpec> loads;
  std::vector<ForceElementSpec> force_elements;  ///< docs/model-format.md "force_elements"
  EnvironmentSpec environment;
  std::vector<WheelSpec> wheels;
  std::vector<SurfaceSpec> surfaces;
  std::vector<ThermalSpec> thermal;
  std::vector<control::ControllerSpec> controllers;  ///< core/control/controller_spec.h
  LayoutSpec layout;
};

/// Names of the six hinge coordinates, in storage order.
inline const std::array<const char*, 6> kHingeCoordinateNames = {"theta1", "theta2", "theta3",
                                                                 "x", "y", "z"};
inline const std::array<const char*, 12> kGeometricLoadCases = {
    "W_xx", "W_yy", "W_zz", "W_xy", "W_xz", "W_yz", "a_x",
    "a_y",  "a_z",  "wdot_x", "wdot_y", "wdot_z"};
/// Name of the ground in hinge points.
inline constexpr const char* kInertialBodyName = "inertial";

}  // namespace flexdyn
