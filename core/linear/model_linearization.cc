// FlexDyn models as linear-analysis plants (CR-144020 section III.A; docs/linear-analysis.md
// "FlexDyn models as plants"): the engine's state derivative over the independent states (after
// its constraint elimination), generalized forces along all speeds as inputs, and as outputs the
// linear states followed by the named sensor signals (III-20), about the operating point asked for.
//
// Linear state z: the model state y (model.num_states(), auxiliary states included) except that
// each quaternion hinge's q_PQ (4 entries) is replaced by a small rotation dtheta (3 entries) of Q
// from its nominal attitude, along Q:  q_PQ = q_ref (x) (sqrt(1 - |dtheta/2|^2), dtheta/2).
// The nominal attitude turns at the operating point's w_PQ_Q, so a steady motion (a steady spin,
// LVLH-aligned gravity-gradient libration) gives a time-invariant A, and the unit-norm direction
// of the quaternion (a spurious zero eigenvalue) disappears. In closed loops the positions of the
// dependent speeds are not in z: they are recomputed from the others by closing the loops.
#include "core/linear/model_linearization.h"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "core/control/control_system.h"
#include "core/dynamics/commanded_coordinates.h"
#include "core/dynamics/control_coupling.h"
#include "core/dynamics/generalized_inputs.h"
#include "core/dynamics/multibody_kinematics.h"
#include "core/dynamics/sensor_outputs.h"
#include "core/dynamics/state_derivative.h"
#include "core/integration/simulator.h"
#include "core/kinematics/rotation.h"
#include "core/model/model.h"

namespace flexdyn::linear {
namespace {

const char* const kRotationNames[3] = {"dtheta_x", "dtheta_y", "dtheta_z"};

// Map between the model state y and the linear state z about a reference state y_ref.
class StateMap {
 public:
  StateMap(const Model& model, double t, const Eigen::VectorXd& y_ref)
      : model_(model), t_(t), y_ref_(y_ref) {
    const std::vector<std::string> names = model.state_names();
    const int ny = model.num_states();
    z_index_.assign(ny, -1);
    std::vector<bool> in_quaternion(ny, false), dependent(ny, false);
    for (int k : model.tree_order()) {
      const Hinge& h = model.hinge(k);
      if (!h.quaternion) continue;
      quaternion_offsets_.push_back(h.q_offset);
      for (int i = 0; i < 4; ++i) in_quaternion[h.q_offset + i] = true;
    }
    // Closed loops: the positions that belong to dependent speeds are recomputed from the others
    // so that the loops close (coordinate partitioning), so z holds the independent ones only.
    if (model.has_loops()) {
      std::vector<int> position_of_speed(model.num_speeds(), -1);  // -1: quaternion rotation
      for (int k : model.tree_order()) {
        const Hinge& h = model.hinge(k);
        const int rot = h.quaternion ? 3 : 0;
        for (int j = rot; j < h.num_u; ++j) position_of_speed[h.u_offset + j] = h.q_offset + j + (rot ? 1 : 0);
      }
      for (const Body& b : model.bodies())
        for (int j = 0; j < b.num_modes; ++j) position_of_speed[b.xidot_offset + j] = b.xi_offset + j;
      for (int sp : model.dependent_speeds()) {
        if (position_of_speed[sp] < 0) {
          dependent_positions_.clear();  // a dependent quaternion rotation: keep all positions
          break;
        }
        dependent_positions_.push_back(position_of_speed[sp]);
      }
      for (int i : dependent_positions_) dependent[i] = true;
      if (!dependent_positions_.empty()) loop_ws_ = std::make_unique<dynamics::Workspace>(model);
    }
    int nz = 0;
    for (int i = 0; i < ny; ++i) {
      if (dependent[i]) continue;
      if (in_quaternion[i]) {
        if (i > 0 && in_quaternion[i - 1]) continue;  // one block of 3 per quaternion
        rotation_z_.push_back(nz);
        const std::string prefix = names[i].substr(0, names[i].size() - 3);  // strip "q_w"
        for (const char* c : kRotationNames) z_names_.push_back(prefix + c);
        nz += 3;
      } else {
        z_index_[i] = nz++;
        z_names_.push_back(names[i]);
      }
    }
    z_ref_ = Eigen::VectorXd::Zero(nz);
    for (int i = 0; i < ny; ++i)
      if (z_index_[i] >= 0) z_ref_(z_index_[i]) = y_ref(i);
    for (int q : quaternion_offsets_) {
      Eigen::Quaterniond qr = Quaternion(y_ref, q);
      qr.normalize();
      y_ref_.segment<4>(q) << qr.w(), qr.x(), qr.y(), qr.z();
    }
    if (loop_ws_) y_ref_ = ToModelState(z_ref_);  // closes the loops at the reference
  }

  int size() const { return static_cast<int>(z_ref_.size()); }
  const Eigen::VectorXd& z_ref() const { return z_ref_; }
  const Eigen::VectorXd& y_ref() const { return y_ref_; }
  const std::vector<std::string>& names() const { return z_names_; }
  /// z index of model-state entry i, or -1 for quaternion entries.
  int z_index(int i) const { return z_index_[i]; }
  const std::vector<int>& rotation_z() const { return rotation_z_; }

  /// y(z). Throws if a rotation leaves the chart (|dtheta| >= 2).
  Eigen::VectorXd ToModelState(const Eigen::VectorXd& z) const {
    Eigen::VectorXd y = y_ref_;
    for (Eigen::Index i = 0; i < y.size(); ++i)
      if (z_index_[i] >= 0) y(i) = z(z_index_[i]);
    for (size_t k = 0; k < quaternion_offsets_.size(); ++k) {
      const Eigen::Vector3d v = 0.5 * z.segment<3>(rotation_z_[k]);
      if (v.squaredNorm() >= 1.0) throw std::runtime_error("linearization: attitude perturbation too large");
      const Eigen::Quaterniond dq(std::sqrt(1.0 - v.squaredNorm()), v(0), v(1), v(2));
      const Eigen::Quaterniond q = Quaternion(y_ref_, quaternion_offsets_[k]) * dq;
      y.segment<4>(quaternion_offsets_[k]) << q.w(), q.x(), q.y(), q.z();
    }
    if (loop_ws_) CloseLoops(&y);
    return y;
  }

  /// Number of positions recomputed from the loop closure (0 for trees).
  int num_dependent_positions() const { return static_cast<int>(dependent_positions_.size()); }

  /// z_dot from y(z) and y_dot. The nominal attitude turns as q_ref_dot = q_ref (x) w_half_ref
  /// (w_half_ref = w_PQ_Q / 2 at the operating point, set by SetReferenceRates), so with
  /// dq = q_ref^-1 (x) q:  dq_dot = q_ref^-1 (x) q_dot - w_half_ref (x) dq,  dtheta_dot = 2 vec(dq_dot).
  Eigen::VectorXd ToLinearRate(const Eigen::VectorXd& y, const Eigen::VectorXd& y_dot) const {
    Eigen::VectorXd z_dot(size());
    for (Eigen::Index i = 0; i < y.size(); ++i)
      if (z_index_[i] >= 0) z_dot(z_index_[i]) = y_dot(i);
    for (size_t k = 0; k < quaternion_offsets_.size(); ++k) {
      const int o = quaternion_offsets_[k];
      const Eigen::Quaterniond qr_inv = Quaternion(y_ref_, o).conjugate();
      const Eigen::Quaterniond dq = qr_inv * Quaternion(y, o);
      const Eigen::Quaterniond a = qr_inv * Quaternion(y_dot, o);
      const Eigen::Quaterniond b = w_half_ref_[k] * dq;
      z_dot.segment<3>(rotation_z_[k]) = 2.0 * (a.vec() - b.vec());
    }
    return z_dot;
  }

  void SetReferenceRates(const Eigen::VectorXd& y_dot_ref) {
    w_half_ref_.clear();
    for (int o : quaternion_offsets_) {
      Eigen::Quaterniond w = Quaternion(y_ref_, o).conjugate() * Quaternion(y_dot_ref, o);
      w.w() = 0.0;  // exactly a pure quaternion for a unit q_ref
      w_half_ref_.push_back(w);
    }
  }

 private:
  static Eigen::Quaterniond Quaternion(const Eigen::VectorXd& y, int o) {
    return Eigen::Quaterniond(y(o), y(o + 1), y(o + 2), y(o + 3));
  }

  // Closure error of the constrained coordinates of all loop hinges at positions y.head(nq).
  Eigen::VectorXd Closure(const Eigen::VectorXd& y) const {
    // Commanded coordinates of loop hinges take their targets from the auxiliary states.
    if (!model_.commanded_coordinates().empty())
      dynamics::SetCommandedTargets(model_, y, loop_ws_.get());
    dynamics::UpdatePositions(model_, t_, y.head(model_.num_positions()), loop_ws_.get());
    std::vector<double> c;
    for (int k : model_.loop_hinges())
      for (int j : model_.hinge(k).constrained_coords) c.push_back(loop_ws_->hinges[k].closure(j));
    return Eigen::Map<const Eigen::VectorXd>(c.data(), static_cast<Eigen::Index>(c.size()));
  }

  // Newton (minimum norm: loop constraints may be redundant) on the dependent positions.
  void CloseLoops(Eigen::VectorXd* y) const {
    Eigen::VectorXd c = Closure(*y);
    for (int iter = 0; iter < 30 && c.lpNorm<Eigen::Infinity>() > 1e-14; ++iter) {
      Eigen::MatrixXd J(c.size(), dependent_positions_.size());
      for (size_t j = 0; j < dependent_positions_.size(); ++j) {
        const int i = dependent_positions_[j];
        const double h = 1e-7 * std::max(1.0, std::abs((*y)(i)));
        Eigen::VectorXd yp = *y, ym = *y;
        yp(i) += h;
        ym(i) -= h;
        J.col(j) = (Closure(yp) - Closure(ym)) / (2.0 * h);
      }
      Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(J);
      cod.setThreshold(1e-10);
      const Eigen::VectorXd step = cod.solve(-c);
      for (size_t j = 0; j < dependent_positions_.size(); ++j) (*y)(dependent_positions_[j]) += step(j);
      const Eigen::VectorXd c_new = Closure(*y);
      if (c_new.lpNorm<Eigen::Infinity>() >= c.lpNorm<Eigen::Infinity>() && step.norm() < 1e-15) break;
      c = c_new;
    }
    if (!(c.lpNorm<Eigen::Infinity>() <= 1e-10))
      throw std::runtime_error("linearization: the closed loop cannot be closed at a perturbed "
                               "state (closure error " + std::to_string(c.lpNorm<Eigen::Infinity>()) + ")");
  }

  const Model& model_;
  double t_ = 0.0;
  std::vector<int> dependent_positions_;
  // Scratch of the loop closure: one StateMap is used from one thread at a time.
  mutable std::unique_ptr<dynamics::Workspace> loop_ws_;
  Eigen::VectorXd y_ref_, z_ref_;
  std::vector<int> z_index_, quaternion_offsets_, rotation_z_;
  std::vector<std::string> z_names_;
  std::vector<Eigen::Quaterniond> w_half_ref_;
};

// Evaluates the model at (t, y) with inputs u = [generalized forces (num_speeds); commands
// (Model::control_command_names())], or u empty.
Eigen::VectorXd EvalModel(const Model& model, double t, const Eigen::VectorXd& y,
                          const Eigen::VectorXd& u, dynamics::Workspace* ws) {
  if (u.size() == 0) {
    ws->input_forces.resize(0);
    ws->command_inputs.resize(0);
  } else {
    ws->input_forces = u.head(model.num_speeds());
    ws->command_inputs = u.tail(u.size() - model.num_speeds());
  }
  Eigen::VectorXd y_dot;
  const dynamics::EvalStatus status = dynamics::CalcStateDerivative(model, t, y, ws, &y_dot);
  if (!status.ok) throw std::runtime_error("linearization: model evaluation failed: " + status.message);
  return y_dot;
}

// The commands that are inputs of the linear model: all of Model::control_command_names()
// except the generalized-force actuators that no controller drives and the model file does not
// declare (those are the columns force.hinge.<h>.<coord> / force.body.<b>.xiK already).
std::vector<int> LinearInputCommands(const Model& model) {
  const int ncmd = static_cast<int>(model.control_command_names().size());
  std::vector<bool> keep(static_cast<size_t>(ncmd), true);
  for (const ForceActuator& a : model.actuators()) keep[static_cast<size_t>(a.command_index)] = a.declared;
  if (model.control() != nullptr)
    for (int c : model.control()->driven_commands()) keep[static_cast<size_t>(c)] = true;
  std::vector<int> out;
  for (int c = 0; c < ncmd; ++c)
    if (keep[static_cast<size_t>(c)]) out.push_back(c);
  return out;
}

// Whether a state signal can be an output of the linear model about model state y_ref: not the
// closure error (an RMS, not differentiable where the loops close), and the Euler angles of a
// quaternion hinge only away from the sequence singularity (|cos theta2| or |sin theta2| >=
// kEulerOutputMargin at y_ref; at gimbal lock, where an LVLH-held attitude may sit, the angles
// have no derivative: hinge.<h>.phi_x..z and dtheta are the attitude outputs there).
constexpr double kEulerOutputMargin = 1e-2;
constexpr int kClosureErrorMonitor = 7;  // StateSignal::Kind::kMonitor index (H_x..energy: 0..6)
std::vector<bool> LinearOutputSignals(const Model& model, double t, const Eigen::VectorXd& y_ref) {
  std::vector<bool> ok(model.control_signal_names().size(), true);
  dynamics::Workspace ws(model);
  EvalModel(model, t, y_ref, Eigen::VectorXd(), &ws);  // the Euler angles of y_ref
  for (const StateSignal& ss : model.state_signals()) {
    const size_t k = static_cast<size_t>(ss.signal);
    if (ss.kind == StateSignal::Kind::kMonitor && ss.index == kClosureErrorMonitor) ok[k] = false;
    if (ss.kind == StateSignal::Kind::kEulerAngle) {
      const double theta2 = ws.hinges[static_cast<size_t>(ss.hinge)].coords.theta(1);
      ok[k] = kinematics::SingularityMeasure(model.hinge(ss.hinge).sequence, theta2) >= kEulerOutputMargin;
    }
  }
  return ok;
}

// The state signals (Model::state_signals(): indices into control_signal_names()) that are not
// linear states already and can be linear outputs (LinearOutputSignals): quaternion components,
// Euler angles and rotation vectors of quaternion hinges, dependent rates and positions, the
// monitors H_x..H_z, L_x..L_z, energy. Outputs of the linear model after the sensor signals.
std::vector<int> ExtraSignalOutputs(const Model& model, const std::vector<std::string>& z_names,
                                    const std::vector<bool>& allowed) {
  std::vector<int> out;
  for (const StateSignal& ss : model.state_signals()) {
    if (!allowed[static_cast<size_t>(ss.signal)]) continue;
    const std::string& name = model.control_signal_names()[static_cast<size_t>(ss.signal)];
    if (std::find(z_names.begin(), z_names.end(), name) == z_names.end()) out.push_back(ss.signal);
  }
  return out;
}

// The DynamicsFunction over z, with inputs u = [generalized forces (num_speeds); the commands
// `commands` (indices into control_command_names())] and outputs [z; sensor signals; the signals
// `extra_outputs`]. Each function owns its workspace: one linearization calls f from one
// thread, but two linearizations of one model can run at once.
DynamicsFunction MakeModelFunction(const std::shared_ptr<const Model>& model,
                                   const std::shared_ptr<const StateMap>& map,
                                   const std::vector<int>& commands,
                                   const std::vector<int>& extra_outputs) {
  auto ws = std::make_shared<dynamics::Workspace>(*model);
  const int nspeeds = model->num_speeds();
  const int ncmd = static_cast<int>(model->control_command_names().size());
  const int nsensors = static_cast<int>(dynamics::SensorOutputColumns(*model).size());
  return [model, map, ws, commands, extra_outputs, nspeeds, ncmd, nsensors](
             double t, const Eigen::VectorXd& z, const Eigen::VectorXd& u, Eigen::VectorXd* z_dot,
             Eigen::VectorXd* y_out) {
    const Eigen::VectorXd y = map->ToModelState(z);
    Eigen::VectorXd inputs;
    if (u.size() > 0) {
      inputs = Eigen::VectorXd::Zero(nspeeds + ncmd);
      inputs.head(nspeeds) = u.head(nspeeds);
      for (size_t k = 0; k < commands.size(); ++k)
        inputs(nspeeds + commands[k]) = u(nspeeds + static_cast<Eigen::Index>(k));
    }
    const Eigen::VectorXd y_dot = EvalModel(*model, t, y, inputs, ws.get());
    *z_dot = map->ToLinearRate(y, y_dot);
    if (y_out != nullptr) {
      dynamics::CalcControlSignals(*model, t, y, ws.get(), /*all_signals=*/true);
      const Eigen::VectorXd& s = ws->control_signals;
      y_out->resize(z.size() + nsensors + static_cast<Eigen::Index>(extra_outputs.size()));
      y_out->head(z.size()) = z;
      y_out->segment(z.size(), nsensors) = s.head(nsensors);
      for (size_t k = 0; k < extra_outputs.size(); ++k)
        (*y_out)(z.size() + nsensors + static_cast<Eigen::Index>(k)) = s(extra_outputs[k]);
    }
  };
}

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

}  // namespace

bool FindModelEquilibrium(const Model& model, double t, Eigen::VectorXd* y,
                          EquilibriumReport* report) {
  EquilibriumReport local;
  EquilibriumReport& rep = report != nullptr ? *report : local;
  rep = EquilibriumReport{};
  const Eigen::VectorXd u_none;
  const int nq = model.num_positions(), ns = model.num_independent_speeds();
  const int aux = model.aux_state_offset(), ny = model.num_states();
  const std::vector<std::string> names = model.state_names();
  StateMap map(model, t, *y);
  dynamics::Workspace ws(model);
  const Eigen::VectorXd y_dot0 = EvalModel(model, t, map.y_ref(), u_none, &ws);
  // Unknowns: quaternion rotations, and the positions and position-like auxiliary states (wheel
  // angles, controller states) that are at rest; those that move steadily and all speeds (wheel
  // spin rates included) are held. Residual: the speed rates and the rates of the position-like
  // auxiliary states at rest.
  constexpr double kRestRate = 1e-10;
  std::vector<int> unknowns(map.rotation_z().begin(), map.rotation_z().end());
  for (int r : map.rotation_z()) unknowns.insert(unknowns.end(), {r + 1, r + 2});
  std::vector<int> residual_rows;  // model-state indices
  std::vector<std::string> residual_names;
  for (int i = 0; i < ny; ++i) {
    const int zi = map.z_index(i);
    if (zi < 0) continue;
    const bool at_rest = std::abs(y_dot0(i)) <= kRestRate;
    const bool is_speed = (i >= nq && i < nq + ns) || (i >= aux && model.aux_state_is_speed(i - aux));
    const bool position_like = !is_speed;
    if (position_like && at_rest) unknowns.push_back(zi);
    if (is_speed || (i >= aux && at_rest)) {
      residual_rows.push_back(i);
      residual_names.push_back(names[i]);
    }
  }
  std::sort(unknowns.begin(), unknowns.end());
  auto residual = [&](const Eigen::VectorXd& z) {
    const Eigen::VectorXd y_dot = EvalModel(model, t, map.ToModelState(z), u_none, &ws);
    Eigen::VectorXd r(residual_rows.size());
    for (size_t k = 0; k < residual_rows.size(); ++k) r(k) = y_dot(residual_rows[k]);
    return r;
  };
  Eigen::VectorXd z = map.z_ref();
  Eigen::VectorXd r = residual(z);
  const double r0 = r.size() ? r.lpNorm<Eigen::Infinity>() : 0.0;
  // Round-off floor: the residual terms are of the size of the rates of the state (e.g. w x J w
  // of a spinning body is ~ |w| |y_dot|), so 1e-14 of the largest |y_dot| is noise.
  double tol = std::max(1e-12 * r0, 1e-14 * y_dot0.lpNorm<Eigen::Infinity>());
  rep.initial_residual = r0;
  // Minimum-norm Gauss-Newton correction at z (the Jacobian is rank deficient for cyclic
  // coordinates); central-difference Jacobian (smooth residual: 1e-6 steps, ~1e-10 relative).
  // Also raises tol to what a 1e-12 displacement of the unknowns gives.
  auto newton_step = [&](const Eigen::VectorXd& zz, const Eigen::VectorXd& rr) {
    Eigen::MatrixXd J(rr.size(), unknowns.size());
    for (size_t j = 0; j < unknowns.size(); ++j) {
      const int k = unknowns[j];
      const double h = 1e-6 * std::max(1.0, std::abs(zz(k)));
      Eigen::VectorXd zp = zz, zm = zz;
      zp(k) += h;
      zm(k) -= h;
      J.col(j) = (residual(zp) - residual(zm)) / (2.0 * h);
    }
    tol = std::max(tol, 1e-12 * J.cwiseAbs().maxCoeff() * std::max(1.0, zz.lpNorm<Eigen::Infinity>()));
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(J);
    cod.setThreshold(1e-10);
    return Eigen::VectorXd(cod.solve(-rr));
  };
  // Iterate to the tolerance, then up to two polishing steps while |r| still decreases.
  int polish = 0;
  for (int iter = 0; iter < 50 && !unknowns.empty() && polish < 2; ++iter) {
    const Eigen::VectorXd step = newton_step(z, r);
    if (r.lpNorm<Eigen::Infinity>() <= tol) ++polish;
    double lambda = 1.0;  // backtracking so that |r| decreases
    Eigen::VectorXd z_new = z, r_new = r;
    for (int ls = 0; ls < 20; ++ls, lambda *= 0.5) {
      z_new = z;
      for (size_t j = 0; j < unknowns.size(); ++j) z_new(unknowns[j]) += lambda * step(j);
      try {
        r_new = residual(z_new);
      } catch (const std::runtime_error&) {
        continue;  // out of the attitude chart or a failed evaluation: shorter step
      }
      if (r_new.norm() < r.norm()) break;
    }
    ++rep.iterations;
    if (!(r_new.norm() < r.norm())) break;  // no descent: at a (least-squares) minimum
    z = z_new;
    r = r_new;
  }
  // Accuracy of the solution, per unknown: the size of the Newton correction at the final z.
  Eigen::VectorXd accuracy = Eigen::VectorXd::Zero(z.size());
  if (!unknowns.empty() && r.size() > 0 && r.lpNorm<Eigen::Infinity>() > 0.0) {
    const Eigen::VectorXd step = newton_step(z, r);
    for (size_t j = 0; j < unknowns.size(); ++j) accuracy(unknowns[j]) = std::abs(step(j));
  }
  rep.final_residual = r.size() ? r.lpNorm<Eigen::Infinity>() : 0.0;
  if (r.size() > 0 && rep.final_residual > tol) {
    Eigen::Index worst = 0;
    r.cwiseAbs().maxCoeff(&worst);
    rep.message = "no equilibrium found: residual |rate| = " + Num(rep.final_residual) + " of '" +
                  residual_names[worst] + "' (started at " + Num(r0) + ", tolerance " + Num(tol) +
                  ") after " + std::to_string(rep.iterations) +
                  " Gauss-Newton steps on the positions at rest and the quaternion attitudes, "
                  "speeds held at their given values" +
                  (unknowns.empty() ? std::string(" (no position is at rest: nothing to adjust)")
                                    : std::string());
    return false;
  }
  // Unknowns within the search's accuracy of 0 (e.g. 1e-25 m, moved by round-off) become exactly
  // 0: the report's linearization method would otherwise perturb them by 1 % of that value.
  double z_max = 1.0;
  for (int k : unknowns) z_max = std::max(z_max, std::abs(z(k)));
  for (int k : unknowns)
    if (std::abs(z(k)) <= std::max(accuracy(k), 1e-14 * z_max)) z(k) = 0.0;
  *y = map.ToModelState(z);
  return true;
}

namespace {

// The model, its operating point and the map to the linear state (shared by the closed-loop and
// the plant/controller linearizations).
struct OperatingPoint {
  std::shared_ptr<const Model> model;
  std::shared_ptr<const StateMap> map;
  double t = 0.0;
};

bool FindOperatingPoint(const OperatingPointRequest& request, OperatingPoint* op,
                        Diagnostics* diagnostics) {
  if (!request.model) throw std::invalid_argument("linearization: the operating-point request has no model");
  const std::shared_ptr<const Model>& model = request.model;
  const SourceLoc where{request.source_name};
  Eigen::VectorXd y0 = model->initial_state();
  double t = 0.0;
  try {
    switch (request.kind) {
      case OperatingPointRequest::Kind::kInitialState:
        break;
      case OperatingPointRequest::Kind::kAtTime: {
        if (!(request.at_time_s >= 0.0)) {
          diagnostics->Error(where, "--at-time", "the time must be >= 0 s");
          return false;
        }
        if (request.at_time_s == 0.0) break;
        integration::SimulationOptions options =
            integration::SimulationOptions::FromSpec(model->simulation());
        options.t_end = request.at_time_s;
        options.output_step = request.at_time_s;
        integration::TimeHistory history;
        const integration::RunResult run = integration::Simulate(model, options, &history);
        if (run.status != integration::RunStatus::kCompleted || history.num_rows() == 0) {
          diagnostics->Error(where, "--at-time", "the nonlinear run did not reach t = " +
                             Num(request.at_time_s) + " s: " + run.message);
          return false;
        }
        const Eigen::VectorXd row = history.Row(history.num_rows() - 1);
        y0 = row.segment(1, model->num_states());  // columns: t, the states, ...
        t = row(0);
        break;
      }
      case OperatingPointRequest::Kind::kGivenState: {
        if (request.state.size() != model->num_states()) {
          diagnostics->Error(where, "state",
                             "needs " + std::to_string(model->num_states()) +
                                 " values (the model's states, in the order of the `flexdyn-cli "
                                 "simulate` columns after t), got " +
                                 std::to_string(request.state.size()));
          return false;
        }
        if (!std::isfinite(request.state_time_s)) {
          diagnostics->Error(where, "state", "the time of the state must be finite");
          return false;
        }
        y0 = request.state;
        t = request.state_time_s;
        break;
      }
      case OperatingPointRequest::Kind::kEquilibrium: {
        EquilibriumReport rep;
        if (!FindModelEquilibrium(*model, t, &y0, &rep)) {
          diagnostics->Error(where, "--equilibrium", rep.message);
          return false;
        }
        break;
      }
    }
  } catch (const std::runtime_error& e) {
    diagnostics->Error(where, "operating point", e.what());
    return false;
  }
  auto map = std::make_shared<StateMap>(*model, t, y0);
  {
    dynamics::Workspace ws(*model);
    const Eigen::VectorXd y_dot_ref = EvalModel(*model, t, map->y_ref(), Eigen::VectorXd(), &ws);
    map->SetReferenceRates(y_dot_ref);
  }
  op->model = model;
  op->map = map;
  op->t = t;
  return true;
}

}  // namespace

bool MakeModelLinearizationProblem(const OperatingPointRequest& request,
                                   ModelLinearizationProblem* problem, Diagnostics* diagnostics) {
  OperatingPoint op;
  if (!FindOperatingPoint(request, &op, diagnostics)) return false;
  const std::shared_ptr<const Model>& model = op.model;
  const std::shared_ptr<const StateMap>& map = op.map;
  const double t = op.t;
  const std::vector<int> commands = LinearInputCommands(*model);
  const std::vector<int> extra_outputs =
      ExtraSignalOutputs(*model, map->names(), LinearOutputSignals(*model, t, map->y_ref()));
  problem->f = MakeModelFunction(model, map, commands, extra_outputs);
  problem->t = t;
  problem->x0 = map->z_ref();
  problem->input_names = dynamics::GeneralizedInputNames(*model);
  for (int c : commands) problem->input_names.push_back(model->control_command_names()[static_cast<size_t>(c)]);
  problem->u0 = Eigen::VectorXd::Zero(static_cast<int>(problem->input_names.size()));
  problem->state_names = map->names();
  problem->output_names = problem->state_names;
  const std::vector<std::string> sensors = dynamics::SensorOutputColumns(*model);
  problem->output_names.insert(problem->output_names.end(), sensors.begin(), sensors.end());
  for (int c : extra_outputs) problem->output_names.push_back(model->control_signal_names()[static_cast<size_t>(c)]);
  problem->model_state = map->y_ref();
  // Angles, modal coordinates and rates have different scales; Richardson steps start at
  // 5 % of max(|value|, 1).
  problem->options.variable_scale = Eigen::VectorXd::Ones(map->size() + problem->u0.size());
  return true;
}

bool LinearizeModel(const OperatingPointRequest& request, const LinearizationOptions* options,
                    StateSpace* sys, LinearizationReport* report, Diagnostics* diagnostics) {
  ModelLinearizationProblem problem;
  if (!MakeModelLinearizationProblem(request, &problem, diagnostics)) return false;
  LinearizationOptions o = options != nullptr ? *options : problem.options;
  if (options != nullptr && o.variable_scale.size() == 0) o.variable_scale = problem.options.variable_scale;
  *sys = Linearize(problem.f, problem.t, problem.x0, problem.u0, problem.state_names,
                   problem.input_names, problem.output_names, o, report);
  return true;
}

namespace {

// Appends the entries of `extra` not yet in *list.
void AppendNew(const std::vector<int>& extra, std::vector<int>* list) {
  for (int i : extra)
    if (std::find(list->begin(), list->end(), i) == list->end()) list->push_back(i);
}

void MergeReport(const LinearizationReport& part, const std::string& prefix, LinearizationReport* all) {
  all->converged = all->converged && part.converged;
  all->num_evaluations += part.num_evaluations;
  for (const std::string& m : part.messages) all->messages.push_back(prefix + m);
}

}  // namespace

bool LinearizeModelPlantController(const OperatingPointRequest& request,
                                   const LinearizationOptions* options, PlantControllerLoop* loop,
                                   LinearizationReport* report, Diagnostics* diagnostics) {
  OperatingPoint op;
  if (!FindOperatingPoint(request, &op, diagnostics)) return false;
  const std::shared_ptr<const Model> model = op.model;
  const std::shared_ptr<const StateMap> map = op.map;
  const double t = op.t;
  const control::ControlSystem* control = model->control();
  if (control == nullptr) {
    diagnostics->Error(SourceLoc{request.source_name}, "controllers",
                       "the model has no controllers: the plant/controller partition of the typed "
                       "transfer functions comes from the controllers' roles",
                       "add a 'controllers:' section, or give a state space with --partition FILE");
    return false;
  }
  // Loop signals (X_ss first) and commands (B first), all controllers together.
  std::vector<int> signals, commands;
  for (const control::ControllerRoles& r : control->roles()) AppendNew(r.sensor_signals, &signals);
  const int ns = static_cast<int>(signals.size());
  AppendNew(control->used_signals(), &signals);
  for (const control::ControllerRoles& r : control->roles()) AppendNew(r.control_outputs, &commands);
  const int nb = static_cast<int>(commands.size());
  AppendNew(control->driven_commands(), &commands);
  std::vector<int> plant_outputs = signals;  // then the signals no controller reads
  // as ExtraSignalOutputs
  const std::vector<bool> allowed = LinearOutputSignals(*model, t, map->y_ref());
  std::vector<int> all_signals;
  for (size_t i = 0; i < allowed.size(); ++i)
    if (allowed[i]) all_signals.push_back(static_cast<int>(i));
  AppendNew(all_signals, &plant_outputs);
  // Linear states: the controllers' continuous states are a block of the model state.
  const int c0 = model->control_state_offset(), nc = control->num_continuous_states();
  std::vector<int> z_plant, z_ctrl;
  std::vector<bool> is_ctrl(static_cast<size_t>(map->size()), false);
  for (int i = c0; i < c0 + nc; ++i) {
    z_ctrl.push_back(map->z_index(i));
    is_ctrl[static_cast<size_t>(map->z_index(i))] = true;
  }
  for (int i = 0; i < map->size(); ++i)
    if (!is_ctrl[static_cast<size_t>(i)]) z_plant.push_back(i);
  // The operating point's signals and commands.
  const int nspeeds = model->num_speeds();
  const int ncmd = static_cast<int>(model->control_command_names().size());
  Eigen::VectorXd s_ref, c_ref;
  Eigen::VectorXd x_d;
  {
    dynamics::Workspace ws(*model);
    EvalModel(*model, t, map->y_ref(), Eigen::VectorXd(), &ws);
    s_ref = ws.control_signals;
    c_ref = ws.control_commands;
    x_d = ws.control_discrete;
  }
  const Eigen::VectorXd z_ref = map->z_ref();
  // Plant: the controllers still run inside the engine, so their commands are cancelled through
  // the command inputs (an evaluation without inputs gives them first; sensor signals do not
  // depend on commands, so the second evaluation's controller commands are the same).
  auto ws = std::make_shared<dynamics::Workspace>(*model);
  DynamicsFunction f_plant = [=](double tt, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                 Eigen::VectorXd* x_dot, Eigen::VectorXd* y_out) {
    Eigen::VectorXd z = z_ref;
    for (size_t i = 0; i < z_plant.size(); ++i) z(z_plant[i]) = x(static_cast<Eigen::Index>(i));
    const Eigen::VectorXd y = map->ToModelState(z);
    EvalModel(*model, tt, y, Eigen::VectorXd(), ws.get());
    Eigen::VectorXd inputs = Eigen::VectorXd::Zero(nspeeds + ncmd);
    inputs.tail(ncmd) = c_ref - ws->control_commands;
    for (size_t k = 0; k < commands.size(); ++k) inputs(nspeeds + commands[k]) += u(static_cast<Eigen::Index>(k));
    const Eigen::VectorXd y_dot = EvalModel(*model, tt, y, inputs, ws.get());
    const Eigen::VectorXd z_dot = map->ToLinearRate(y, y_dot);
    x_dot->resize(static_cast<Eigen::Index>(z_plant.size()));
    for (size_t i = 0; i < z_plant.size(); ++i) (*x_dot)(static_cast<Eigen::Index>(i)) = z_dot(z_plant[i]);
    if (y_out != nullptr) {
      // Every signal, not only those the controllers read (the others are outputs too).
      dynamics::CalcControlSignals(*model, tt, y, ws.get(), /*all_signals=*/true);
      y_out->resize(static_cast<Eigen::Index>(plant_outputs.size()));
      for (size_t k = 0; k < plant_outputs.size(); ++k)
        (*y_out)(static_cast<Eigen::Index>(k)) = ws->control_signals(plant_outputs[k]);
    }
  };
  // Controller: the ControlSystem alone, the other signals at their operating-point values.
  DynamicsFunction f_ctrl = [=](double tt, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                Eigen::VectorXd* x_dot, Eigen::VectorXd* y_out) {
    Eigen::VectorXd s = s_ref;
    for (size_t k = 0; k < signals.size(); ++k) s(signals[k]) = u(static_cast<Eigen::Index>(k));
    Eigen::VectorXd cmd = Eigen::VectorXd::Zero(ncmd);
    control->CalcOutputsAndDerivatives(tt, x, x_d, s, &cmd, x_dot);
    if (y_out != nullptr) {
      y_out->resize(static_cast<Eigen::Index>(commands.size()));
      for (size_t k = 0; k < commands.size(); ++k) (*y_out)(static_cast<Eigen::Index>(k)) = cmd(commands[k]);
    }
  };
  auto names = [](const std::vector<std::string>& all, const std::vector<int>& idx) {
    std::vector<std::string> out;
    for (int i : idx) out.push_back(all[static_cast<size_t>(i)]);
    return out;
  };
  const std::vector<std::string> command_names = names(model->control_command_names(), commands);
  const std::vector<std::string> signal_names = names(model->control_signal_names(), signals);
  Eigen::VectorXd xp0(static_cast<Eigen::Index>(z_plant.size())), xk0(nc);
  for (size_t i = 0; i < z_plant.size(); ++i) xp0(static_cast<Eigen::Index>(i)) = z_ref(z_plant[i]);
  for (int i = 0; i < nc; ++i) xk0(i) = z_ref(z_ctrl[static_cast<size_t>(i)]);
  Eigen::VectorXd sk0(static_cast<Eigen::Index>(signals.size()));
  for (size_t k = 0; k < signals.size(); ++k) sk0(static_cast<Eigen::Index>(k)) = s_ref(signals[k]);
  LinearizationOptions o = options != nullptr ? *options : LinearizationOptions{};
  LinearizationReport rep_p, rep_k;
  try {
    o.variable_scale = Eigen::VectorXd::Ones(xp0.size() + static_cast<Eigen::Index>(commands.size()));
    loop->plant = Linearize(f_plant, t, xp0, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(commands.size())),
                            names(map->names(), z_plant), command_names,
                            names(model->control_signal_names(), plant_outputs), o, &rep_p);
    o.variable_scale = Eigen::VectorXd::Ones(nc + sk0.size());
    loop->controller = Linearize(f_ctrl, t, xk0, sk0, names(map->names(), z_ctrl), signal_names,
                                 command_names, o, &rep_k);
  } catch (const std::runtime_error& e) {
    diagnostics->Error(SourceLoc{request.source_name}, "linearization", e.what());
    return false;
  }
  loop->num_sensors = ns;
  loop->num_control_outputs = nb;
  loop->feedback_channels.clear();
  loop->warnings.clear();
  if (static_cast<int>(signals.size()) > ns || static_cast<int>(commands.size()) > nb) {
    std::string side;
    for (size_t k = ns; k < signals.size(); ++k) side += " " + signal_names[k];
    for (size_t k = nb; k < commands.size(); ++k) side += " " + command_names[k];
    loop->warnings.push_back("signals/commands of the controllers outside the roles (X_ss, B) form side "
                             "loops that stay closed in Types III..VII and are absent in I and II:" + side);
  }
  if (control->num_discrete_states() > 0) {
    loop->warnings.push_back("sampled controller blocks are held at their values at the operating "
                             "point (no continuous-time equivalent): their paths are open");
  }
  if (report != nullptr) {
    *report = LinearizationReport{};
    MergeReport(rep_p, "plant: ", report);
    MergeReport(rep_k, "controller: ", report);
  }
  return true;
}

}  // namespace flexdyn::linear
