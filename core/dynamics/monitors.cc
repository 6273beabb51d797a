#include "core/dynamics/monitors.h"

#include <cmath>

#include "core/dynamics/environment.h"
#include "core/dynamics/force_elements.h"
#include "core/dynamics/momentum_wheels.h"

namespace flexdyn::dynamics {

Monitors CalcMonitors(const Model& model, const Workspace& ws) {
  Monitors mon;
  for (int j = 0; j < model.num_bodies(); ++j) {
    const Body& body = model.body(j);
    const BodyWork& bw = ws.bodies[j];
    const Eigen::VectorXd p = bw.m * bw.U;  // ordinary momenta in B, D-5
    const Eigen::Vector3d l_N = bw.R_NB * p.segment<3>(3);
    mon.L_N += l_N;                                                // D-8
    mon.H_N += bw.R_NB * p.head<3>() + bw.p_NB_N.cross(l_N);       // D-9
    mon.kinetic += 0.5 * bw.U.dot(p);
    if (body.num_modes > 0) mon.potential += 0.5 * bw.xi.dot(body.stiffness * bw.xi);
  }
  AddWheelMomentumAndEnergy(model, ws, &mon.H_N, &mon.kinetic);  // relative spin, II-102
  double closure2 = 0.0;
  int rows = 0;
  for (int k = 0; k < model.num_hinges(); ++k) {
    const Hinge& hinge = model.hinge(k);
    const HingeWork& hw = ws.hinges[k];
    for (int c : hinge.free_coords)
      if (!(hinge.quaternion && c < 3)) mon.potential += hinge.coords[c].spring.Energy(hw.beta(c));
    if (!hinge.in_tree) {
      for (int c : hinge.constrained_coords) {
        closure2 += hw.closure(c) * hw.closure(c);
        ++rows;
      }
    }
  }
  mon.potential += CalcEnvironmentPotential(model, ws.time, ws);  // gravity, environment.h
  mon.potential += CalcForceElementPotential(model, ws);  // force_elements.h
  mon.closure_error = rows > 0 ? std::sqrt(closure2 / rows) : 0.0;
  mon.energy = mon.kinetic + mon.potential;
  return mon;
}

}  // namespace flexdyn::dynamics
