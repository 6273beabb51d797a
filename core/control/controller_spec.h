#pragma once
// ControllerSpec: the plain data of one entry of the model-file section `controllers:`
// (docs/model-format.md "controllers"). A controller is a small block diagram from named input
// signals (the engine's sensor signals such as "sensor.star_tracker.w_x", and "time") to named
// actuator commands ("wheel.rw1.torque", "load.thruster1.force_x"); its block states are the
// auxiliary variables delta of CR-144020 eq. II-4. io::ReadControllerSection fills it,
// control::ControlSystem::Compile checks and compiles it. Every value is SI; signals carry the
// SI unit of whatever they measure or command.
//
// Signal references (SignalRef::name), resolved in this order:
//   "blk"            all outputs of block `blk` of the same controller,
//   "blk[k]"         output k (0-based) of that block,
//   "blk[name]"      the output called `name` of a plugin block,
//   "control.<controller>.<blk>[...]"   a block of another controller,
//   otherwise        an available engine signal, by its exact name ("time" is always available).

#include <Eigen/Core>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "core/model/diagnostics.h"
#include "core/model/time_function_spec.h"

namespace flexdyn::control {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// One input connection of a block, or the source of a command.
struct SignalRef {
  std::string name;  ///< see the reference syntax above
  std::string port;  ///< plugin blocks: the plugin input this feeds; empty otherwise
  SourceLoc loc;
};

enum class BlockType {
  kGain,                      ///< y = K u (K scalar: elementwise; K (p x m): matrix)
  kSum,                       ///< y = sum_i sign_i u_i (inputs of equal width)
  kConstant,                  ///< y = value (vector)
  kFunction,                  ///< y = f(t), a load-style time function (1 output)
  kPid,                       ///< continuous PID with limits, anti-windup, derivative filter
  kSaturation,                ///< y = clamp(u, lower, upper), elementwise
  kRateLimit,                 ///< y' = clamp((u - y)/time_constant, -falling, rising)
  kDeadband,                  ///< y = 0 inside [lower, upper], u - edge outside
  kTransferFunction,          ///< P(s)/Q(s), SISO, CR-144020 eqs. III-64 to III-68
  kStateSpace,                ///< x' = A x + B u, y = C x + D u
  kDiscreteTransferFunction,  ///< P(z)/Q(z), sampled with zero-order hold
  kDiscreteStateSpace,        ///< x[k+1] = A x[k] + B u[k], y[k] = C x[k] + D u[k], ZOH
  kDiscretePid,               ///< sampled PID, ZOH output
  kOnOff,                     ///< three-level thruster relay with deadband and hysteresis
  kPwm,                       ///< pulse-width modulator with minimum on-time (impulse bit)
  kPlugin,                    ///< user code through the C ABI of core/control/plugin_abi.h
};

/// Model-file spelling of a block type ("gain", "discrete_pid", ...).
const char* BlockTypeName(BlockType type);
/// All spellings, in BlockType order.
const std::vector<std::string>& BlockTypeNames();

enum class AntiWindup {
  kNone,            ///< integrate always
  kClamp,           ///< conditional integration: stop while saturated and e pushes further out
  kBackCalculation  ///< I' = ki e + tracking_gain (u_sat - u_unsat)
};

/// PID parameters (continuous and discrete). Elementwise over the input width.
///   u_unsat = kp e + I + D,   I' = ki e (continuous) / I[k+1] = I[k] + T ki e[k] (discrete),
///   D = kd s/(derivative_time_constant s + 1) e,   u = clamp(u_unsat, output_min, output_max).
struct PidSpec {
  double kp = 0.0;                        ///< output unit / input unit
  double ki = 0.0;                        ///< ... per s
  double kd = 0.0;                        ///< ... times s
  double derivative_time_constant = 0.0;  ///< s; > 0 for continuous kd != 0; may be 0 discrete
  double output_min = -kInfinity;
  double output_max = kInfinity;
  AntiWindup anti_windup = AntiWindup::kClamp;
  double tracking_gain = -1.0;            ///< 1/s, back calculation; < 0 = default ki/kp (or 1)
  double integral0 = 0.0;                 ///< initial I, output unit
};

/// One block. The type selects which members are used (docs/model-format.md lists the keys).
struct BlockSpec {
  std::string name;
  BlockType type = BlockType::kGain;
  /// Inputs, concatenated into the block's input vector u in this order. Plugins: one per port.
  std::vector<SignalRef> inputs;

  Eigen::MatrixXd gain = Eigen::MatrixXd::Constant(1, 1, 1.0);  ///< gain: (1 x 1) or (p x m)
  std::vector<double> signs;                                     ///< sum: +1/-1 per input
  Eigen::VectorXd value;                                         ///< constant
  LoadFunctionSpec function;                                     ///< function
  PidSpec pid;                                                   ///< pid, discrete_pid
  double lower = -kInfinity, upper = kInfinity;                  ///< saturation, deadband
  /// rate_limit: rising (> 0) and falling (> 0) rate limits, unit/s; tracking time constant, s.
  double rising_rate = kInfinity, falling_rate = kInfinity, time_constant = 0.01;
  double initial_output = 0.0;  ///< rate_limit: y(0)
  /// (discrete_)transfer_function: coefficients in DECREASING powers of s (or z), as written
  /// in the file: [2, 1] is 2 s + 1.
  std::vector<double> numerator, denominator;
  Eigen::MatrixXd A, B, C, D;  ///< (discrete_)state_space; D empty = zeros
  Eigen::VectorXd x0;          ///< (discrete_)state_space initial state; empty = zeros
  /// Discrete blocks, sampled on_off and pwm: sample hits at offset + k * sample_period, k >= 0.
  double sample_period = 0.0, sample_offset = 0.0;
  /// on_off: on above on_threshold (|u|), off again below off_threshold (<= on_threshold; equal
  /// = no hysteresis). Output +-level or 0. pwm: level is the thrust when on.
  double on_threshold = 0.0, off_threshold = -1.0;  ///< off < 0 = same as on_threshold
  double level = 1.0;
  double min_on_time = 0.0;  ///< pwm: pulses shorter than this are dropped, s
  std::string library;       ///< plugin: shared-library path (relative to the model file)
  std::vector<std::pair<std::string, double>> parameters;  ///< plugin: name = value (SI)

  SourceLoc loc;
  /// Locations of individual keys ("numerator", "A", ...), for compile diagnostics.
  std::map<std::string, SourceLoc> field_locs;
  /// The location of key `field`, or of the block.
  const SourceLoc& LocOf(const std::string& field) const {
    auto it = field_locs.find(field);
    return it == field_locs.end() ? loc : it->second;
  }
};

/// A command written by the controller: command <- source (the source must be 1 wide).
struct CommandOutputSpec {
  std::string command;  ///< an available command name
  SignalRef source;
  SourceLoc loc;
};

/// The report's plant/controller partition (CR-144020 eqs. III-29, III-30):
///   X_ss sensor_signals  -- plant sensor signals the controller reads (engine signal names),
///   B    control_outputs -- commands it writes (command names),
///   R_T  plant_inputs    -- commands at which an external plant input is injected (the plant
///                           sees B - R_T; eq. III-30: b_T = -a_14),
///   R_s  sensor_noise    -- sensor signals at which noise is injected (the controller sees
///                           X_ss + R_s; eq. III-30: b_s = a_32).
/// When `declared` is false the compiler uses: X_ss = every engine signal read except "time",
/// B = every command written, R_T = R_s = none.
struct ControllerRolesSpec {
  bool declared = false;
  std::vector<std::string> sensor_signals, control_outputs, plant_inputs, sensor_noise;
  SourceLoc loc;
};

struct ControllerSpec {
  std::string name;
  std::vector<BlockSpec> blocks;
  std::vector<CommandOutputSpec> outputs;
  ControllerRolesSpec roles;
  SourceLoc loc;
};

}  // namespace flexdyn::control
