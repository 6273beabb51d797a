// Compile stage of the model-file section `controllers:` (docs/model-format.md "controllers"):
// the control system of CR-144020 eq. II-4 reads named sensor signals and drives wheel torques
// and load components. Called from Compile() after the wheels.
#include "core/control/control_system.h"
#include "core/dynamics/sensor_outputs.h"
#include "core/model/model.h"

namespace flexdyn {

void CompileControllers(const ModelSpec& spec, Model* model, Diagnostics* diags) {
  Model& M = *model;
  M.control_signal_names_ = dynamics::SensorOutputColumns(M);
  for (const MomentumWheel& w : M.wheels_) {
    M.control_signal_names_.push_back("wheel." + w.name + ".angle");
    M.control_signal_names_.push_back("wheel." + w.name + ".speed");
  }
  M.control_command_names_.clear();
  for (MomentumWheel& w : M.wheels_) {
    if (w.constant_speed) continue;
    w.command_index = static_cast<int>(M.control_command_names_.size());
    M.control_command_names_.push_back("wheel." + w.name + ".torque");
  }
  for (AppliedLoad& load : M.loads_) {
    load.command_index = static_cast<int>(M.control_command_names_.size());
    for (const char* c : {"force_x", "force_y", "force_z", "torque_x", "torque_y", "torque_z"})
      M.control_command_names_.push_back("load." + load.name + "." + c);
  }
  if (spec.controllers.empty()) return;
  M.control_ = control::ControlSystem::Compile(spec.controllers, M.control_signal_names_,
                                               M.control_command_names_, diags);
  if (!M.control_) return;
  const std::vector<std::string>& names = M.control_->continuous_state_names();
  M.aux_state_names_.insert(M.aux_state_names_.end(), names.begin(), names.end());
  const Eigen::VectorXd x0 = M.control_->InitialContinuousState();
  Eigen::VectorXd aux(M.aux_initial_state_.size() + x0.size());
  aux << M.aux_initial_state_, x0;
  M.aux_initial_state_ = aux;
}

}  // namespace flexdyn
