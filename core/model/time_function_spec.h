#pragma once
// Functions of time as the model file gives them: prescribed hinge motion (TimeFunctionSpec) and
// load components, wheel torques and controller signals (LoadFunctionSpec). Evaluated by
// core/model/time_function.h and core/model/load_function.h.

#include <string>
#include <vector>

#include "core/model/diagnostics.h"

namespace flexdyn {

/// A scalar function of time for prescribed hinge motion. Value, rate and acceleration are needed
/// (alpha, alpha_dot, alpha_ddot of CR-144020 eqs. II-5 and II-6).
struct TimeFunctionSpec {
  enum class Kind {
    kConstantRate,  ///< value0 + rate * t
    kPolynomial,    ///< sum coefficients[i] * t^i
    kSinusoid,      ///< offset + amplitude * sin(frequency * t + phase); frequency in rad/s
    kSpinUp,        ///< smooth spin-up from rest to `final_rate` over `duration` (Kane-Ryan-Banerjee
                    ///< 1987 profile), then constant rate; angle starts at value0
    kTable,         ///< cubic-spline interpolation through (table_time, table_value)
  };
  /// What a table does after its last row (docs/model-format.md "Prescribed motion").
  enum class AfterEnd {
    kUnspecified,  ///< as kHoldValue; Compile warns when the simulation goes past the table
    kHoldValue,    ///< the last value, rate and acceleration 0 (the rate jumps to 0 there)
    kHoldRate,     ///< continues at the spline's end rate (acceleration 0, continuous there)
    kError,        ///< a run past the last row is refused before it starts
  };
  Kind kind = Kind::kConstantRate;
  AfterEnd after_end = AfterEnd::kUnspecified;  ///< tables only
  double value0 = 0.0;
  double rate = 0.0;
  std::vector<double> coefficients;
  double offset = 0.0, amplitude = 0.0, frequency = 0.0, phase = 0.0;
  double final_rate = 0.0, duration = 0.0;
  std::vector<double> table_time, table_value;
  SourceLoc loc;
};

/// A scalar function of time in the unit of what it drives (a load component in N or N m, a wheel
/// torque, a controller signal).
struct LoadFunctionSpec {
  enum class Kind {
    kConstant,      ///< value
    kStep,          ///< before for t < time, after for t >= time
    kPulseTrain,    ///< amplitude on [start + k period, start + k period + width), k < count
    kTimeFunction,  ///< `function`: ramp (constant_rate), polynomial, sinusoid or table
  };
  Kind kind = Kind::kConstant;
  double value = 0.0;
  double before = 0.0, after = 0.0, time = 0.0;            ///< step
  double amplitude = 0.0, start = 0.0, width = 0.0;        ///< pulse train
  double period = 0.0;  ///< s; 0 = a single pulse
  int count = 0;        ///< number of pulses; 0 = unlimited (needs period > 0)
  TimeFunctionSpec function;
  SourceLoc loc;
};

/// Exact equality of the functions: the kind and every parameter compare with == (also those
/// of the other kinds, which an editor keeps for switching back). `loc` says where the function
/// was read, not what it is, and is not compared.
inline bool operator==(const TimeFunctionSpec& a, const TimeFunctionSpec& b) {
  return a.kind == b.kind && a.after_end == b.after_end && a.value0 == b.value0 && a.rate == b.rate &&
         a.coefficients == b.coefficients && a.offset == b.offset && a.amplitude == b.amplitude &&
         a.frequency == b.frequency && a.phase == b.phase && a.final_rate == b.final_rate &&
         a.duration == b.duration && a.table_time == b.table_time && a.table_value == b.table_value;
}
inline bool operator!=(const TimeFunctionSpec& a, const TimeFunctionSpec& b) { return !(a == b); }

/// As for TimeFunctionSpec: every parameter exactly, `loc` aside.
inline bool operator==(const LoadFunctionSpec& a, const LoadFunctionSpec& b) {
  return a.kind == b.kind && a.value == b.value && a.before == b.before && a.after == b.after &&
         a.time == b.time && a.amplitude == b.amplitude && a.start == b.start &&
         a.width == b.width && a.period == b.period && a.count == b.count &&
         a.function == b.function;
}
inline bool operator!=(const LoadFunctionSpec& a, const LoadFunctionSpec& b) { return !(a == b); }

}  // namespace flexdyn
