#include "core/dynamics/control_coupling.h"

#include "core/control/control_system.h"
#include "core/dynamics/sensor_outputs.h"

namespace flexdyn::dynamics {

void CalcControlSignals(const Model& model, double t, const Eigen::VectorXd& y, Workspace* ws) {
  Eigen::VectorXd sensors;
  CalcSensorOutputs(model, t, *ws, &sensors, &model.control_sensors_read());
  Eigen::VectorXd& s = ws->control_signals;
  const int num_commanded = static_cast<int>(model.commanded_coordinates().size());
  s.resize(sensors.size() + 2 * model.num_wheels() + 2 * num_commanded);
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
