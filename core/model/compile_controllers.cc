// Compile stage of the model-file section `controllers:` (docs/model-format.md "controllers"):
// the control system of CR-144020 eq. II-4 reads named sensor signals and drives wheel torques
// and load components. Called from Compile() after the wheels.
#include "core/control/control_system.h"
#include "core/dynamics/sensor_outputs.h"
#include "core/model/model.h"

namespace flexdyn {
namespace {

// A load with no force, no torque and no controller driving it does nothing.
void WarnAboutIdleLoads(const ModelSpec& spec, const Model& M, Diagnostics* diags) {
  std::vector<bool> driven(M.control_command_names().size(), false);
  if (M.control() != nullptr)
    for (int c : M.control()->driven_commands()) driven[c] = true;
  for (const AppliedLoad& load : M.loads()) {
    bool active = false;
    for (int c = 0; c < 3; ++c)
      active = active || !load.force[c].IsZero() || !load.torque[c].IsZero();
    for (int c = 0; c < 6; ++c) active = active || driven[load.command_index + c];
    if (active) continue;
    for (const LoadSpec& ls : spec.loads)
      if (ls.name == load.name)
        diags->Warning(ls.loc, "loads[" + ls.name + "]",
                       "load has no force, no torque and no controller driving it: it does nothing",
                       "add 'force: [fx, fy, fz]' and/or 'torque: [tx, ty, tz]', or drive "
                       "load." + ls.name + ".force_x .. torque_z from a controller");
  }
}

}  // namespace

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
  if (!spec.controllers.empty()) {
    M.control_ = control::ControlSystem::Compile(spec.controllers, M.control_signal_names_,
                                                 M.control_command_names_, diags);
  }
  WarnAboutIdleLoads(spec, M, diags);
  if (!M.control_) return;
  const std::vector<std::string>& names = M.control_->continuous_state_names();
  M.aux_state_names_.insert(M.aux_state_names_.end(), names.begin(), names.end());
  M.aux_state_is_speed_.insert(M.aux_state_is_speed_.end(), names.size(), false);
  const Eigen::VectorXd x0 = M.control_->InitialContinuousState();
  Eigen::VectorXd aux(M.aux_initial_state_.size() + x0.size());
  aux << M.aux_initial_state_, x0;
  M.aux_initial_state_ = aux;
}

}  // namespace flexdyn
