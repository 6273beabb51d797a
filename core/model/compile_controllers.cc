// Compile stage of the model-file section `controllers:` (docs/model-format.md "controllers"):
// the control system of CR-144020 eq. II-4 reads named sensor signals and state signals (hinge
// and modal coordinates and rates, monitors) and drives wheel torques, load components,
// commanded hinge coordinates, user-code thermal deformations and generalized-force actuators
// on the free hinge and modal coordinates. Called from Compile() after the wheels.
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

// The state signals (docs/model-format.md "controllers"): every position and speed, the Euler
// angles and rotation vectors of quaternion hinges and the appendix-D monitors, named as the
// results columns (the rotation vectors hinge.<h>.phi_x..phi_z are signals only, no columns).
void AddStateSignals(const Model& M, std::vector<std::string>* names, std::vector<StateSignal>* out) {
  auto add = [&](const std::string& name, StateSignal::Kind kind, int index, int hinge) {
    StateSignal ss;
    ss.signal = static_cast<int>(names->size());
    ss.kind = kind;
    ss.index = index;
    ss.hinge = hinge;
    names->push_back(name);
    out->push_back(ss);
  };
  const std::vector<std::string>& q = M.position_names();
  const std::vector<std::string>& u = M.speed_names();
  for (size_t i = 0; i < q.size(); ++i) add(q[i], StateSignal::Kind::kPosition, static_cast<int>(i), -1);
  for (size_t i = 0; i < u.size(); ++i) add(u[i], StateSignal::Kind::kSpeed, static_cast<int>(i), -1);
  for (int k : M.tree_order()) {
    const Hinge& h = M.hinge(k);
    if (!h.quaternion) continue;
    for (int i = 0; i < 3; ++i)
      add("hinge." + h.name + "." + kHingeCoordinateNames[i], StateSignal::Kind::kEulerAngle, i, k);
  }
  // The rotation vector phi = angle * axis of q_PQ (rad): a singularity-free attitude signal.
  for (int k : M.tree_order()) {
    const Hinge& h = M.hinge(k);
    if (!h.quaternion) continue;
    int i = 0;
    for (const char* c : {"phi_x", "phi_y", "phi_z"})
      add("hinge." + h.name + "." + c, StateSignal::Kind::kRotationVector, i++, k);
  }
  int i = 0;
  for (const char* m : {"H_x", "H_y", "H_z", "L_x", "L_y", "L_z", "energy", "closure_error"})
    add(m, StateSignal::Kind::kMonitor, i++, -1);
}

// The constraint forces lambda depend on the accelerations, hence on the commands of the same
// evaluation: reading them would be an algebraic loop through the plant (docs/theory.md 5.8).
bool RefuseConstraintForceSignals(const ModelSpec& spec, Diagnostics* diags) {
  bool ok = true;
  auto check = [&](const std::string& name, const SourceLoc& loc, const std::string& field) {
    if (name.rfind("lambda.", 0) != 0) return;
    ok = false;
    diags->Error(loc, field,
                 "constraint force " + name + " cannot be a controller input: lambda follows from "
                 "the accelerations, which depend on the commands of the same instant (an "
                 "algebraic loop through the plant)",
                 "measure the hinge torque another way (e.g. a spring's deflection, or the "
                 "command of a commanded coordinate's servo), or read it from the results");
  };
  for (const control::ControllerSpec& c : spec.controllers) {
    for (const control::BlockSpec& b : c.blocks)
      for (const control::SignalRef& r : b.inputs)
        check(r.name, b.LocOf("input"), "controllers[" + c.name + "].blocks[" + b.name + "].input");
    for (const control::CommandOutputSpec& o : c.outputs)
      check(o.source.name, o.loc, "controllers[" + c.name + "].outputs." + o.command);
    for (const std::string& s : c.roles.sensor_signals)
      check(s, c.roles.loc, "controllers[" + c.name + "].roles.sensor_signals");
  }
  return ok;
}

}  // namespace

// Generalized-force actuators along every speed of a tree hinge and every modal coordinate,
// with the saturation and slew rate of the coordinates' `actuator:` specs (slew-limited ones get
// an auxiliary state, before the controller states).
void CompileActuators(const ModelSpec& spec, Model* model, Diagnostics* diags) {
  Model& M = *model;
  M.actuators_.clear();
  M.num_actuator_states_ = 0;
  for (int k = 0; k < M.num_hinges(); ++k) {
    const Hinge& h = M.hinge(k);
    for (int c = 0; c < 6; ++c) {
      const ActuatorSpec& as = spec.hinges[k].coordinates[c].actuator;
      if (!as.present) continue;
      const std::string field = "hinges[" + h.name + "].coordinates." + kHingeCoordinateNames[c] +
                                ".actuator";
      if (h.coords[c].mode != CoordinateMode::kFree)
        diags->Error(as.loc, field, "an actuator needs a free coordinate",
                     "set 'mode: free' (a commanded coordinate is driven by its servo, its torque "
                     "is lambda), or remove the actuator");
      else if (!h.in_tree)
        diags->Error(as.loc, field,
                     "hinge '" + h.name + "' closes a loop: its free coordinates are not speeds of "
                     "the model, so they cannot carry an actuator",
                     "put the actuator on a tree hinge of the loop");
    }
  }
  auto add = [&](int speed, const std::string& command, const ActuatorSpec* as) {
    ForceActuator a;
    a.speed = speed;
    a.command_index = static_cast<int>(M.control_command_names_.size());
    M.control_command_names_.push_back(command);
    if (as != nullptr && as->present) {
      a.declared = true;
      a.max = as->max;
      a.slew_rate = as->slew_rate;
      a.time_constant = as->time_constant;
      if (a.slew_rate > 0.0) {
        a.aux_index = static_cast<int>(M.aux_state_names_.size());
        const std::string base = command.substr(0, command.rfind('.'));
        const bool torque = command.size() > 7 && command.compare(command.size() - 7, 7, ".torque") == 0;
        M.aux_state_names_.push_back(base + (torque ? ".applied_torque" : ".applied_force"));
        M.aux_state_is_speed_.push_back(false);
        Eigen::VectorXd aux(M.aux_initial_state_.size() + 1);
        aux << M.aux_initial_state_, 0.0;
        M.aux_initial_state_ = aux;
        ++M.num_actuator_states_;
      }
    }
    M.actuators_.push_back(a);
  };
  for (int k : M.tree_order_) {
    const Hinge& h = M.hinges_[k];
    int slot = h.u_offset;
    const std::string prefix = "hinge." + h.name + ".";
    // Three free rotations: the motors act along Q's axes, theta1..3's actuator: specs limit
    // the torques along x, y, z of Q (w_x.torque .. w_z.torque).
    if (h.quaternion) {
      int c = 0;
      for (const char* w : {"w_x", "w_y", "w_z"})
        add(slot++, prefix + w + ".torque", &spec.hinges[k].coordinates[c++].actuator);
    }
    for (int c : h.free_coords) {
      if (h.quaternion && c < 3) continue;
      add(slot++, prefix + kHingeCoordinateNames[c] + (c < 3 ? ".torque" : ".force"),
          &spec.hinges[k].coordinates[c].actuator);
    }
  }
  for (const Body& b : M.bodies_)
    for (int j = 0; j < b.num_modes; ++j)
      add(b.xidot_offset + j, "body." + b.name + ".xi" + std::to_string(j + 1) + ".force", nullptr);
}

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
  M.state_signals_.clear();
  M.control_state_signals_.clear();
  AddStateSignals(M, &M.control_signal_names_, &M.state_signals_);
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
  CompileActuators(spec, &M, diags);
  if (!spec.controllers.empty() && RefuseConstraintForceSignals(spec, diags)) {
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
    // The state signals read (they follow the sensor, wheel and commanded-coordinate signals).
    const int first = M.state_signals_.empty() ? 0 : M.state_signals_.front().signal;
    for (int used : M.control_->used_signals())
      if (!M.state_signals_.empty() && used >= first &&
          used < first + static_cast<int>(M.state_signals_.size()))
        M.control_state_signals_.push_back(M.state_signals_[static_cast<size_t>(used - first)]);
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
