#include "core/dynamics/generalized_inputs.h"

#include <algorithm>

namespace flexdyn::dynamics {

std::vector<std::string> GeneralizedInputNames(const Model& model) {
  std::vector<std::string> names;
  for (std::string s : model.speed_names()) {
    if (s.size() > 4 && s.compare(s.size() - 4, 4, "_dot") == 0) s.resize(s.size() - 4);
    names.push_back("force." + s);
  }
  return names;
}

void AddGeneralizedInputForces(const Model& model, const Eigen::VectorXd& f, Workspace* ws) {
  if (f.size() == 0) return;
  for (int k : model.tree_order()) {
    const Hinge& hinge = model.hinge(k);
    const HingeWork& hw = ws->hinges[k];
    int slot = hinge.u_offset;
    auto apply = [&](int row, double force) {
      if (force == 0.0) return;
      if (hinge.p.body >= 0) ws->bodies[hinge.p.body].G += hw.coeff.b_p.row(row).transpose() * force;
      ws->bodies[hinge.q.body].G += hw.coeff.b_q.row(row).transpose() * force;
    };
    if (hinge.quaternion)
      for (int r = 0; r < 3; ++r) apply(r, f(slot++));
    for (int c : hinge.free_coords) {
      if (hinge.quaternion && c < 3) continue;
      apply(c, f(slot++));
    }
  }
  for (int j = 0; j < model.num_bodies(); ++j) {
    const Body& body = model.body(j);
    ws->bodies[j].G.tail(body.num_modes) += f.segment(body.xidot_offset, body.num_modes);
  }
}

namespace {

double Saturate(const ForceActuator& a, double u) {
  return a.max > 0.0 ? std::clamp(u, -a.max, a.max) : u;
}

double Command(const ForceActuator& a, const Workspace& ws) {
  return ws.control_commands.size() > 0 ? ws.control_commands(a.command_index) : 0.0;
}

}  // namespace

void AddActuatorForces(const Model& model, const Eigen::VectorXd& y, Workspace* ws) {
  const std::vector<ForceActuator>& actuators = model.actuators();
  if (actuators.empty()) return;
  Eigen::VectorXd& f = ws->actuator_forces;
  f.setZero(model.num_speeds());
  bool any = false;
  const int offset = model.aux_state_offset();
  for (const ForceActuator& a : actuators) {
    // Slew-limited: the actuator state (within +-max, as its target is); else the saturated
    // command, memoryless like a wheel's max_torque.
    const double force = a.aux_index >= 0 ? y(offset + a.aux_index) : Saturate(a, Command(a, *ws));
    f(a.speed) = force;
    any = any || force != 0.0;
  }
  if (any) AddGeneralizedInputForces(model, f, ws);
}

void CalcActuatorStateRates(const Model& model, const Workspace& ws, Eigen::VectorXd* ydot) {
  const int offset = model.aux_state_offset();
  for (const ForceActuator& a : model.actuators()) {
    if (a.aux_index < 0) continue;
    const double target = Saturate(a, Command(a, ws));
    const double rate = (target - ws.actuator_forces(a.speed)) / a.time_constant;
    (*ydot)(offset + a.aux_index) = std::clamp(rate, -a.slew_rate, a.slew_rate);
  }
}

}  // namespace flexdyn::dynamics
