#include "core/dynamics/control_coupling.h"

#include "core/control/control_system.h"
#include "core/dynamics/sensor_outputs.h"

namespace flexdyn::dynamics {

void CalcControlSignals(const Model& model, double t, const Eigen::VectorXd& y, Workspace* ws) {
  Eigen::VectorXd sensors;
  CalcSensorOutputs(model, t, *ws, &sensors);
  Eigen::VectorXd& s = ws->control_signals;
  s.resize(sensors.size() + 2 * model.num_wheels());
  s.head(sensors.size()) = sensors;
  const int offset = model.aux_state_offset();
  for (int i = 0; i < model.num_wheels(); ++i) {
    const MomentumWheel& w = model.wheels()[i];
    s(sensors.size() + 2 * i) = y(offset + w.aux_index);
    s(sensors.size() + 2 * i + 1) = w.constant_speed ? w.speed0 : y(offset + w.aux_index + 1);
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
