// Fixed-point iteration on the acceleration-dependent geometric stiffening load (see header).
#include "core/dynamics/geometric_stiffening_load.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace flexdyn::dynamics {
namespace {

// A change that stops shrinking (less than halved by an iteration) while below this relative
// size is the round-off floor of the constraint solve (ill-conditioned [m] of many-mode
// bodies), accepted as converged.
constexpr double kRoundoffFloor = 1e-10;

struct CoupledBody {
  int body = -1;
  Eigen::MatrixXd P;      // (N x 6) modal force per unit [w_dot; v_dot]
  Eigen::VectorXd force;  // (N) P U_dot of the last iterate, already subtracted from G
  Eigen::VectorXd new_force;  // (N) P U_dot of the current iterate
  Eigen::VectorXd U_dot;  // (6+N) accelerations of the last solve
};

}  // namespace

bool HasGeometricStiffening(const Model& model) {
  // O(1) for rigid models (their bodies have no modes, so no geometric stiffness).
  if (!model.options().geometric_stiffening || model.max_body_size() <= 6) return false;
  for (const Body& body : model.bodies()) {
    if (!body.geometric_stiffness.empty()) return true;
  }
  return false;
}

bool CalcAccelerationDependentStiffening(const Model& model, double t,
                                         const std::function<bool()>& solve, Workspace* ws,
                                         EvalStatus* status) {
  // kGeometricLoadCases: a_x..a_z at 6..8 (load v_dot_i), wdot_x..wdot_z at 9..11 (load w_dot_i).
  std::vector<CoupledBody> coupled;
  for (int j = 0; j < model.num_bodies(); ++j) {
    const Body& body = model.body(j);
    if (body.geometric_stiffness.size() != kGeometricLoadCases.size()) continue;
    const BodyWork& bw = ws->bodies[j];
    CoupledBody c;
    c.body = j;
    c.P.resize(body.num_modes, 6);
    for (int i = 0; i < 3; ++i) {
      c.P.col(i).noalias() = body.geometric_stiffness[9 + i] * bw.xi;
      c.P.col(3 + i).noalias() = body.geometric_stiffness[6 + i] * bw.xi;
    }
    if (c.P.isZero(0.0)) continue;
    c.force.setZero(body.num_modes);
    c.U_dot = bw.U_dot;
    coupled.push_back(std::move(c));
  }
  double previous_change = std::numeric_limits<double>::infinity();
  for (int iteration = 1;; ++iteration) {
    // The load of the last accelerations. If it changes the modal forces by no more than the
    // tolerance, the next solve could not move the accelerations by more than its own
    // round-off: converged (also for no coupled body or U_dot = 0, without a solve). This
    // also ends the 2-cycles of round-off that a fully constrained base's rigid accelerations
    // (G-independent in exact arithmetic) can show.
    double force_change = 0.0, force_scale = 0.0;
    for (CoupledBody& c : coupled) {
      const BodyWork& bw = ws->bodies[c.body];
      const int n = static_cast<int>(c.force.size());
      c.new_force.noalias() = c.P * c.U_dot.head<6>();
      force_change = std::max(force_change, (c.new_force - c.force).lpNorm<Eigen::Infinity>());
      force_scale = std::max(force_scale, bw.G.tail(n).lpNorm<Eigen::Infinity>() +
                                              c.new_force.lpNorm<Eigen::Infinity>());
    }
    if (force_change <= kGeometricLoadTolerance * force_scale) return true;
    for (CoupledBody& c : coupled) {
      BodyWork& bw = ws->bodies[c.body];
      const int n = static_cast<int>(c.force.size());
      bw.G.tail(n) -= c.new_force - c.force;  // CR-144020 eq. II-85 {G}, modal rows
      c.force = c.new_force;
    }
    if (!solve()) return false;
    double change = 0.0, scale = 0.0;
    int worst = -1;
    // Over all accelerations of the body: its rigid ones alone can be round-off noise about
    // zero (a prescribed base at constant rate) that no relative test would pass.
    for (CoupledBody& c : coupled) {
      const Eigen::VectorXd& U_dot = ws->bodies[c.body].U_dot;
      const double d = (U_dot - c.U_dot).lpNorm<Eigen::Infinity>();
      if (!std::isfinite(d)) {
        status->ok = false;
        status->message = "body '" + model.body(c.body).name +
                          "': the geometric stiffening load made the accelerations non-finite "
                          "at t = " + std::to_string(t);
        return false;
      }
      if (d > change || worst < 0) {
        change = d;
        worst = c.body;
      }
      scale = std::max(scale, U_dot.lpNorm<Eigen::Infinity>());
      c.U_dot = U_dot;
    }
    if (change <= kGeometricLoadTolerance * scale) return true;
    // No longer contracting while tiny: the round-off floor.
    if (change > 0.5 * previous_change && change <= kRoundoffFloor * scale) return true;
    previous_change = change;
    if (iteration == kGeometricLoadMaxIterations) {
      status->ok = false;
      std::ostringstream msg;
      msg << "body '" << model.body(worst).name
          << "': the geometric stiffening load of the accelerations (v_dot, w_dot) did not "
             "converge in "
          << kGeometricLoadMaxIterations << " fixed-point iterations at t = " << t
          << " (last relative change " << change / scale
          << "): the modal amplitudes are too large for the linear geometric stiffness, or run "
             "with --conventional";
      status->message = msg.str();
      return false;
    }
  }
}

}  // namespace flexdyn::dynamics
