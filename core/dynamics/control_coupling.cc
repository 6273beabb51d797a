#include "core/dynamics/control_coupling.h"

#include <cmath>

#include "core/control/control_system.h"
#include "core/dynamics/momentum_wheels.h"
#include "core/dynamics/monitors.h"
#include "core/dynamics/sensor_outputs.h"

namespace flexdyn::dynamics {

namespace {

// The appendix-D monitors at the positions and velocities of *ws, before the mass matrices and
// wheel kinematics of this evaluation are formed (step 4): they depend on the state only.
Monitors CalcStateMonitors(const Model& model, double t, const Eigen::VectorXd& y, Workspace* ws) {
  for (int j = 0; j < model.num_bodies(); ++j) {
    const Body& body = model.body(j);
    if (body.num_modes > 0) body.inertia.CalcMassMatrix(ws->bodies[j].xi, &ws->bodies[j].m);
  }
  if (model.num_wheels() > 0) UpdateWheels(model, t, y, ws);  // spin axes and rates only
  return CalcMonitors(model, *ws);
}

// Rotation vector phi = angle * axis (rad, |phi| <= pi) of the unit quaternion (w, x, y, z) at
// y(o..o+3) (normalized here; q and -q give the same phi). Smooth through phi = 0.
Eigen::Vector3d QuaternionRotationVector(const Eigen::VectorXd& y, int o) {
  Eigen::Vector4d q = y.segment<4>(o);
  q.normalize();
  if (q(0) < 0.0) q = -q;
  const Eigen::Vector3d v = q.tail<3>();
  const double s = v.norm();  // sin(angle / 2)
  // angle / s = 2 atan2(s, w) / s, -> 2 / w (relative error s^2 / 3 < 1e-16 below 1e-8)
  const double factor = s > 1e-8 ? 2.0 * std::atan2(s, q(0)) / s : 2.0 / q(0);
  return factor * v;
}

// The state signals `which` (Model::state_signals() entries) into s.
void CalcStateSignals(const Model& model, double t, const Eigen::VectorXd& y,
                      const std::vector<StateSignal>& which, Workspace* ws, Eigen::VectorXd* s) {
  bool monitors = false;
  for (const StateSignal& ss : which) monitors = monitors || ss.kind == StateSignal::Kind::kMonitor;
  Monitors mon;
  if (monitors) mon = CalcStateMonitors(model, t, y, ws);
  for (const StateSignal& ss : which) {
    double v = 0.0;
    switch (ss.kind) {
      case StateSignal::Kind::kPosition:  // with closed loops, the pose the evaluation uses
        v = ws->loops_closed ? ws->q_closed(ss.index) : y(ss.index);
        break;
      case StateSignal::Kind::kSpeed: v = ws->u(ss.index); break;
      case StateSignal::Kind::kEulerAngle: v = ws->hinges[ss.hinge].coords.theta(ss.index); break;
      case StateSignal::Kind::kRotationVector:
        v = QuaternionRotationVector(y, model.hinge(ss.hinge).q_offset)(ss.index);
        break;
      case StateSignal::Kind::kMonitor: {
        const double all[8] = {mon.H_N(0), mon.H_N(1), mon.H_N(2), mon.L_N(0), mon.L_N(1),
                               mon.L_N(2), mon.energy, mon.closure_error};
        v = all[ss.index];
        break;
      }
    }
    (*s)(ss.signal) = v;
  }
}

}  // namespace

void CalcControlSignals(const Model& model, double t, const Eigen::VectorXd& y, Workspace* ws,
                        bool all_signals) {
  Eigen::VectorXd sensors;
  CalcSensorOutputs(model, t, *ws, &sensors, all_signals ? nullptr : &model.control_sensors_read());
  Eigen::VectorXd& s = ws->control_signals;
  const int num_commanded = static_cast<int>(model.commanded_coordinates().size());
  s.setZero(static_cast<Eigen::Index>(model.control_signal_names().size()));
  s.head(sensors.size()) = sensors;
  const int offset = model.aux_state_offset();
  Eigen::Index i_s = sensors.size();
  for (int i = 0; i < model.num_wheels(); ++i) {
    const MomentumWheel& w = model.wheels()[i];
    s(i_s++) = y(offset + w.aux_index);
    s(i_s++) = w.constant_speed ? w.speed0 : y(offset + w.aux_index + 1);
  }
  // Commanded coordinates: their target value and rate (states, not commands: no algebraic loop).
  for (const CommandedCoordinateRef& ref : model.commanded_coordinates()) {
    const CompiledCoordinate& cc = model.hinge(ref.hinge).coords[ref.coord];
    s(i_s++) = y(offset + cc.aux_index);
    s(i_s++) = y(offset + cc.aux_index + 1);
  }
  (void)num_commanded;
  // Hinge and modal coordinates and rates, monitors: only those read (or all, on request).
  CalcStateSignals(model, t, y, all_signals ? model.state_signals() : model.control_state_signals(),
                   ws, &s);
}

void EvaluateControllers(const Model& model, double t, const Eigen::VectorXd& y, Workspace* ws) {
  const control::ControlSystem& control = *model.control();
  CalcControlSignals(model, t, y, ws);
  ws->control_commands.setZero(static_cast<int>(model.control_command_names().size()));
  const Eigen::VectorXd x_c =
      y.segment(model.control_state_offset(), control.num_continuous_states());
  control.CalcOutputsAndDerivatives(t, x_c, ws->control_discrete, ws->control_signals,
                                    &ws->control_commands, &ws->control_state_dot);
}

}  // namespace flexdyn::dynamics
