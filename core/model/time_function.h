#pragma once
// Prescribed hinge motion alpha(t) with its first and second derivatives (CR-144020 eqs. II-5,
// II-6 need alpha_dot and alpha_ddot).

#include <vector>

#include "core/model/model_spec.h"

namespace flexdyn {

class TimeFunction {
 public:
  TimeFunction() = default;
  /// Throws std::invalid_argument for an inconsistent spec (e.g. a table with < 2 points).
  explicit TimeFunction(const TimeFunctionSpec& spec);

  /// alpha(t), alpha_dot(t), alpha_ddot(t) in the coordinate's SI unit (rad or m) per s^k.
  void Eval(double t, double* value, double* rate, double* acceleration) const;
  double Value(double t) const;
  /// The last table time when the table refuses to be evaluated past it (after_end: error),
  /// else +infinity.
  double ValidUntil() const;

 private:
  TimeFunctionSpec spec_;
  std::vector<double> spline_m_;  // second derivatives of the natural cubic spline (tables)
};

}  // namespace flexdyn
