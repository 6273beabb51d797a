#include "core/dynamics/workspace.h"

#include "core/control/control_system.h"
#include "core/dynamics/constraint_solver.h"
#include "core/dynamics/momentum_wheels.h"

namespace flexdyn::dynamics {
namespace {

std::vector<std::vector<ConstraintIncidence>> IncidenceOfBodies(const Model& model) {
  std::vector<std::vector<ConstraintIncidence>> incidence(model.num_bodies());
  for (int k = 0; k < model.num_hinges(); ++k) {
    const Hinge& hinge = model.hinge(k);
    if (hinge.constrained_coords.empty()) continue;
    if (hinge.p.body >= 0) incidence[hinge.p.body].push_back({k, true});
    incidence[hinge.q.body].push_back({k, false});
  }
  return incidence;
}

}  // namespace

Workspace::Workspace(const Model& model)
    : bodies(model.num_bodies()), hinges(model.num_hinges()),
      body_constraints(IncidenceOfBodies(model)),
      constraint_solver(std::make_unique<ConstraintSolver>(model, body_constraints)) {
  for (int b = 0; b < model.num_bodies(); ++b) {
    const int n = model.body(b).num_modes;
    BodyWork& bw = bodies[b];
    bw.xi.setZero(n);
    bw.xi_dot.setZero(n);
    bw.U.setZero(6 + n);
    bw.U_dot.setZero(6 + n);
    // A rigid body's [m] is constant: formed and factored here once (state_derivative.cc
    // refreshes those of flexible bodies).
    model.body(b).inertia.CalcMassMatrix(bw.xi, &bw.m);
    CalcWheelMassMatrix(model, b, bw.xi, bw.m, &bw.m_eom);
    bw.m_llt.compute(bw.m_eom);
    bw.G.setZero(6 + n);
    bw.momentum.setZero(6 + n);
    bw.force.setZero(6 + n);
    bw.G_c.setZero(6 + n);
    bw.elastic.setZero(n);
  }
  for (int k = 0; k < model.num_hinges(); ++k) {
    const Hinge& hinge = model.hinge(k);
    for (int c = 0; c < 3; ++c) hinges[k].coords.theta(c) = hinge.coords[c].initial;
    for (int c = 0; c < 6; ++c) {
      hinges[k].commanded_value(c) = hinge.coords[c].initial;
      hinges[k].commanded_rate(c) = hinge.coords[c].rate;
    }
  }
  wheels.resize(model.num_wheels());
  if (model.control() != nullptr) control_discrete = model.control()->InitialDiscreteState();
  u.setZero(model.num_speeds());
  lambda.setZero(model.num_constraints());
  u_state.setZero(model.num_speeds());
  u_dot.setZero(model.num_speeds());
  constraint_rhs.setZero(model.num_constraints());
}

Workspace::~Workspace() = default;

}  // namespace flexdyn::dynamics
