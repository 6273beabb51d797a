#include "core/dynamics/commanded_coordinates.h"

#include <algorithm>

namespace flexdyn::dynamics {

void SetCommandedTargets(const Model& model, const Eigen::VectorXd& y, Workspace* ws) {
  const int offset = model.aux_state_offset();
  for (const CommandedCoordinateRef& ref : model.commanded_coordinates()) {
    const CompiledCoordinate& cc = model.hinge(ref.hinge).coords[ref.coord];
    HingeWork& hw = ws->hinges[ref.hinge];
    hw.commanded_value(ref.coord) = y(offset + cc.aux_index);
    hw.commanded_rate(ref.coord) = y(offset + cc.aux_index + 1);
  }
}

double CalcCommandedAcceleration(const CommandedSpec& law, double u, double rate) {
  double accel = 0.0;
  const double tau = law.servo_time_constant;
  if (law.kind == CommandedSpec::Kind::kRate) {
    const double r = law.rate_limit > 0.0 ? std::clamp(u, -law.rate_limit, law.rate_limit) : u;
    accel = (r - rate) / tau;
  } else {
    accel = u;
    // The rate limit as a window on the acceleration: the rate approaches +-rate_limit with the
    // time constant tau instead of stopping abruptly (a jump CVODE would have to find).
    if (law.rate_limit > 0.0)
      accel = std::clamp(accel, (-law.rate_limit - rate) / tau, (law.rate_limit - rate) / tau);
  }
  if (law.acceleration_limit > 0.0)
    accel = std::clamp(accel, -law.acceleration_limit, law.acceleration_limit);
  return accel;
}

void CalcCommandedAccelerations(const Model& model, Workspace* ws) {
  const bool have_commands = ws->control_commands.size() > 0;
  for (const CommandedCoordinateRef& ref : model.commanded_coordinates()) {
    const CompiledCoordinate& cc = model.hinge(ref.hinge).coords[ref.coord];
    HingeWork& hw = ws->hinges[ref.hinge];
    const double u = have_commands ? ws->control_commands(cc.command_index) : 0.0;
    hw.alpha_ddot(ref.coord) =
        CalcCommandedAcceleration(cc.commanded, u, hw.commanded_rate(ref.coord));
  }
}

void CalcCommandedStateRates(const Model& model, const Workspace& ws, Eigen::VectorXd* ydot) {
  const int offset = model.aux_state_offset();
  for (const CommandedCoordinateRef& ref : model.commanded_coordinates()) {
    const CompiledCoordinate& cc = model.hinge(ref.hinge).coords[ref.coord];
    const HingeWork& hw = ws.hinges[ref.hinge];
    (*ydot)(offset + cc.aux_index) = hw.commanded_rate(ref.coord);
    (*ydot)(offset + cc.aux_index + 1) = hw.alpha_ddot(ref.coord);
  }
}

}  // namespace flexdyn::dynamics
