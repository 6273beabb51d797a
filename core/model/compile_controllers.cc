// Compile stage of the model-file section `controllers:` (docs/model-format.md "controllers"):
// the control system of CR-144020 eq. II-4 reads named sensor signals and drives wheel torques,
// load components, commanded hinge coordinates and user-code thermal deformations. Called from Compile() after the wheels.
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

// A commanded coordinate that no controller drives follows a zero command (rate servo: the rate
// decays to 0; acceleration: the initial rate is kept).
void WarnAboutUndrivenCoordinates(const ModelSpec& spec, const Model& M, Diagnostics* diags) {
  std::vector<bool> driven(M.control_command_names().size(), false);
  if (M.control() != nullptr)
    for (int c : M.control()->driven_commands()) driven[c] = true;
  for (const CommandedCoordinateRef& ref : M.commanded_coordinates()) {
    const Hinge& h = M.hinge(ref.hinge);
    const CompiledCoordinate& cc = h.coords[ref.coord];
    if (driven[cc.command_index]) continue;
    SourceLoc loc{spec.source_file};
    for (const HingeSpec& hs : spec.hinges)
      if (hs.name == h.name) loc = hs.coordinates[ref.coord].loc;
    const std::string& command = M.control_command_names()[cc.command_index];
    diags->Warning(loc, "hinges[" + h.name + "].coordinates." + kHingeCoordinateNames[ref.coord],
                   "commanded coordinate has no controller driving " + command +
                       ": its command is 0",
                   "write '" + command + ": <source>' under the outputs of a controller");
  }
}

// A `model: command` thermal deformation that no controller drives stays zero.
void WarnAboutUndrivenThermal(const ModelSpec& spec, const Model& M, Diagnostics* diags) {
  std::vector<bool> driven(M.control_command_names().size(), false);
  if (M.control() != nullptr)
    for (int c : M.control()->driven_commands()) driven[c] = true;
  for (const ThermalDeformation& th : M.thermal()) {
    if (!th.commanded) continue;
    bool any = false;
    for (int k = 0; k < th.xi_sun.size(); ++k) any = any || driven[th.command_index + k];
    if (any) continue;
    const std::string& body = M.body(th.body).name;
    for (size_t i = 0; i < spec.thermal.size(); ++i)
      if (spec.thermal[i].body == body && spec.thermal[i].law == ThermalSpec::Law::kCommand)
        diags->Warning(spec.thermal[i].loc, "thermal[" + std::to_string(i) + "]",
                       "no controller drives thermal." + body + ".xi1 ..: the deformation is 0",
                       "write 'thermal." + body + ".xi1: <source>' under the outputs of a "
                       "controller (e.g. a plugin block with the thermal model)");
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
  for (const CommandedCoordinateRef& ref : M.commanded_coordinates_) {
    const std::string name =
        "hinge." + M.hinges_[ref.hinge].name + "." + kHingeCoordinateNames[ref.coord];
    M.control_signal_names_.push_back(name);
    M.control_signal_names_.push_back(name + "_dot");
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
  for (const CommandedCoordinateRef& ref : M.commanded_coordinates_) {
    Hinge& h = M.hinges_[ref.hinge];
    CompiledCoordinate& cc = h.coords[ref.coord];
    cc.command_index = static_cast<int>(M.control_command_names_.size());
    M.control_command_names_.push_back(
        "hinge." + h.name + "." + kHingeCoordinateNames[ref.coord] +
        (cc.commanded.kind == CommandedSpec::Kind::kRate ? ".rate" : ".acceleration"));
  }
  for (ThermalDeformation& th : M.thermal_) {  // user-code thermal models (model: command)
    if (!th.commanded) continue;
    th.command_index = static_cast<int>(M.control_command_names_.size());
    for (int k = 0; k < th.xi_sun.size(); ++k)
      M.control_command_names_.push_back("thermal." + M.bodies_[th.body].name + ".xi" +
                                         std::to_string(k + 1));
  }
  if (!spec.controllers.empty()) {
    M.control_ = control::ControlSystem::Compile(spec.controllers, M.control_signal_names_,
                                                 M.control_command_names_, diags);
  }
  // Which sensors' columns the controllers read (control_sensors_read()): sensor outputs come
  // first among the signals, each sensor's columns together, in SensorOutputColumns order.
  M.control_sensors_read_.assign(M.sensors_.size(), false);
  if (M.control_ != nullptr) {
    for (int used : M.control_->used_signals()) {
      const std::string& name = M.control_signal_names_[used];
      for (size_t i = 0; i < M.sensors_.size(); ++i)
        if (name.rfind("sensor." + M.sensors_[i].name + ".", 0) == 0) M.control_sensors_read_[i] = true;
    }
  }
  WarnAboutIdleLoads(spec, M, diags);
  WarnAboutUndrivenCoordinates(spec, M, diags);
  WarnAboutUndrivenThermal(spec, M, diags);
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
