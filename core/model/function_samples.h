#pragma once
// Samples of a function of time over a span, evaluated by the core's own classes (TimeFunction,
// LoadFunction), for previews: the workbench plots these and computes nothing itself. An
// inconsistent spec (a pulse longer than its period, a table with one row) is an expected
// outcome of editing, so it comes back as a message, not as an exception.

#include <string>
#include <vector>

#include "core/model/time_function_spec.h"

namespace flexdyn {

struct FunctionSamples {
  std::vector<double> t;      ///< s, strictly increasing
  std::vector<double> value;  ///< the function at t, in the SI unit of what it drives
  /// Non-empty if the spec is inconsistent: the message of the evaluator's constructor (the
  /// compiler reports the same text); t and value are then empty.
  std::string error;
  bool ok() const { return error.empty(); }
};

/// `n` >= 2 evenly spaced samples of a load function on [t0, t1] (s, t0 < t1), plus two samples
/// around each jump (a step, a pulse edge) inside the span: at the largest double below the jump
/// time and at the jump time, so a plot draws vertical edges. At most 4 n jump samples are added
/// (a dense pulse train is drawn from the even samples beyond that). Every value is
/// LoadFunction(spec).Value(t[i]). Throws std::invalid_argument if t0 >= t1 or n < 2.
FunctionSamples SampleLoadFunction(const LoadFunctionSpec& spec, double t0, double t1, int n);

/// `n` >= 2 evenly spaced samples of prescribed motion on [t0, t1]: TimeFunction(spec).Value(t[i])
/// (rad or m). Throws std::invalid_argument if t0 >= t1 or n < 2.
FunctionSamples SampleTimeFunction(const TimeFunctionSpec& spec, double t0, double t1, int n);

}  // namespace flexdyn
