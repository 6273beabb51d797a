#include "core/model/load_function.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace flexdyn {

LoadFunction::LoadFunction(const LoadFunctionSpec& spec) : spec_(spec) {
  using Kind = LoadFunctionSpec::Kind;
  if (spec.kind == Kind::kPulseTrain) {
    if (!(spec.width > 0.0))
      throw std::invalid_argument("pulse width must be positive, got " + std::to_string(spec.width));
    if (spec.period < 0.0)
      throw std::invalid_argument("pulse period must not be negative");
    if (spec.period > 0.0 && spec.width > spec.period)
      throw std::invalid_argument("pulse width " + std::to_string(spec.width) +
                                  " s is longer than the period " + std::to_string(spec.period) +
                                  " s");
    if (spec.count < 0) throw std::invalid_argument("pulse count must not be negative");
  }
  if (spec.kind == Kind::kTimeFunction) function_ = TimeFunction(spec.function);
}

double LoadFunction::Value(double t) const {
  using Kind = LoadFunctionSpec::Kind;
  switch (spec_.kind) {
    case Kind::kConstant:
      return spec_.value;
    case Kind::kStep:
      return t < spec_.time ? spec_.before : spec_.after;
    case Kind::kPulseTrain: {
      const double since = t - spec_.start;
      if (since < 0.0) return 0.0;
      if (spec_.period == 0.0) return since < spec_.width ? spec_.amplitude : 0.0;
      const double k = std::floor(since / spec_.period);
      if (spec_.count > 0 && k >= spec_.count) return 0.0;
      return since - k * spec_.period < spec_.width ? spec_.amplitude : 0.0;
    }
    case Kind::kTimeFunction:
      return function_.Value(t);
  }
  return 0.0;
}

double LoadFunction::NextJumpTime(double t) const {
  using Kind = LoadFunctionSpec::Kind;
  constexpr double kNever = std::numeric_limits<double>::infinity();
  switch (spec_.kind) {
    case Kind::kStep:
      return spec_.before != spec_.after && spec_.time > t ? spec_.time : kNever;
    case Kind::kPulseTrain: {
      if (spec_.amplitude == 0.0) return kNever;
      // Edges start + k period (rise) and start + k period + width (fall), k < count; the
      // first after t is in pulse k = floor((t - start) / period) or the next one.
      if (t < spec_.start) return spec_.start;
      double k = spec_.period > 0.0 ? std::floor((t - spec_.start) / spec_.period) : 0.0;
      for (int j = 0; j < 2; ++j, k += 1.0) {
        if (spec_.count > 0 && k >= spec_.count) return kNever;
        const double rise = spec_.start + k * spec_.period;
        if (rise > t) return rise;
        if (rise + spec_.width > t) return rise + spec_.width;
        if (spec_.period == 0.0) return kNever;
      }
      return kNever;
    }
    case Kind::kConstant:
    case Kind::kTimeFunction:  // continuous (tables interpolate linearly)
      return kNever;
  }
  return kNever;
}

bool LoadFunction::IsZero() const {
  using Kind = LoadFunctionSpec::Kind;
  switch (spec_.kind) {
    case Kind::kConstant: return spec_.value == 0.0;
    case Kind::kStep: return spec_.before == 0.0 && spec_.after == 0.0;
    case Kind::kPulseTrain: return spec_.amplitude == 0.0;
    case Kind::kTimeFunction: return false;
  }
  return false;
}

}  // namespace flexdyn
