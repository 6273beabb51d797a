#pragma once
// One component of an applied force or torque as a function of time (model-file `loads:`,
// docs/model-format.md). Only the value is needed: loads enter the force vector {G_ex}
// (CR-144020 eq. II-74), not the constraint equations.

#include "core/model/model_spec.h"
#include "core/model/time_function.h"

namespace flexdyn {

class LoadFunction {
 public:
  LoadFunction() = default;
  /// Throws std::invalid_argument for an inconsistent spec (pulse width <= 0, width > period,
  /// an unlimited pulse train without a period, a bad time function).
  explicit LoadFunction(const LoadFunctionSpec& spec);

  /// Value at time t (s), in the component's SI unit (N or N m).
  double Value(double t) const;
  /// True if the value is 0 for all t (lets force evaluation skip the load).
  bool IsZero() const;
  /// The first time after t (s) at which the value jumps (a step, a pulse edge), or +infinity.
  /// The simulator stops the integrator there and restarts it, so that a jump is landed on
  /// exactly instead of being found by step-size control.
  double NextJumpTime(double t) const;

 private:
  LoadFunctionSpec spec_;
  TimeFunction function_;
};

}  // namespace flexdyn
