#include "core/dynamics/state_derivative.h"

#include <cmath>
#include <sstream>

#include "core/dynamics/applied_forces.h"
#include "core/dynamics/commanded_coordinates.h"
#include "core/dynamics/constraint_solver.h"
#include "core/dynamics/control_coupling.h"
#include "core/dynamics/force_elements.h"
#include "core/dynamics/generalized_inputs.h"
#include "core/dynamics/geometric_stiffening_load.h"
#include "core/dynamics/momentum_wheels.h"
#include "core/dynamics/multibody_kinematics.h"

namespace flexdyn::dynamics {
namespace {

// Everything below works in the scratch of *ws sized by the Workspace constructor: an
// evaluation allocates no memory (for rigid bodies; the flexible-body mass matrix routines
// still use temporaries of their own).

const Eigen::VectorXd& NoModes() {
  static const Eigen::VectorXd kNone;
  return kNone;
}

using Vector6d = Eigen::Matrix<double, 6, 1>;

// y += A x for a hinge coefficient matrix A (6 x (6+N)): fixed-size code for rigid bodies.
void AddCoefficientProduct(const Eigen::MatrixXd& A, const Eigen::VectorXd& x, Vector6d* y) {
  if (A.cols() == 6) {
    y->noalias() += Eigen::Map<const Eigen::Matrix<double, 6, 6>>(A.data()) *
                    Eigen::Map<const Vector6d>(x.data());
  } else {
    y->noalias() += A * x;
  }
}

std::string DescribeState(const Model& model, int index) {
  const std::vector<std::string> names = model.state_names();
  return index >= 0 && index < static_cast<int>(names.size()) ? names[index] : "?";
}

// Fails with the name of the first entry of v that is not finite.
bool CheckFinite(const Model& model, double t, const Eigen::VectorXd& v, const char* what,
                 EvalStatus* status) {
  for (int i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v(i))) {
      status->ok = false;
      status->message = std::string(what) + "'" + DescribeState(model, i) +
                        "' is not finite at t = " + std::to_string(t);
      return false;
    }
  }
  return true;
}

// Loop hinges are passive (II-3): their rates follow from the body velocities.
void CalcLoopHingeRates(const Model& model, Workspace* ws) {
  for (int k : model.loop_hinges()) {
    const Hinge& hinge = model.hinge(k);
    HingeWork& hw = ws->hinges[k];
    Vector6d rate = Vector6d::Zero();
    AddCoefficientProduct(hw.coeff.b_q, ws->bodies[hinge.q.body].U, &rate);
    if (hinge.p.body >= 0) AddCoefficientProduct(hw.coeff.b_p, ws->bodies[hinge.p.body].U, &rate);
    hw.beta_dot = rate;
    hw.rates.rot = rate.head<3>();
    hw.rates.delta_dot = rate.tail<3>();
  }
}

// [b_p], [b_q], their rates (II-81 to II-83, appendix C) and the velocity products
// [b_dot] U of every hinge. Fails at an Euler-sequence singularity.
bool CalcHingeTerms(const Model& model, double t, Workspace* ws, EvalStatus* status) {
  for (int k = 0; k < model.num_hinges(); ++k) {
    const Hinge& hinge = model.hinge(k);
    HingeWork& hw = ws->hinges[k];
    if (!hinge.quaternion &&
        kinematics::SingularityMeasure(hinge.sequence, hw.coords.theta(1)) < 1e-9) {
      status->ok = false;
      std::ostringstream msg;
      msg << "hinge '" << hinge.name << "': theta2 = " << hw.coords.theta(1)
          << " rad reached the singularity of Euler sequence " << kinematics::ToString(hinge.sequence)
          << " at t = " << t << " (free all three rotations to use quaternion attitude, or choose "
          << "another sequence)";
      status->message = msg.str();
      return false;
    }
    const BodyWork* bp = hinge.p.body >= 0 ? &ws->bodies[hinge.p.body] : nullptr;
    const BodyWork& bq = ws->bodies[hinge.q.body];
    // Between rigid bodies the velocity product needs no [b_dot] matrices.
    const bool rigid_pair = bq.xi.size() == 0 && (bp == nullptr || bp->xi.size() == 0);
    kinematics::CalcHingeCoefficients(hinge, hw.coords, hw.rotation, hw.rates,
                                      bp ? bp->xi : NoModes(),
                                      bp ? bp->xi_dot : NoModes(), bq.xi, bq.xi_dot, !rigid_pair,
                                      &hw.coeff);
    if (rigid_pair) {
      hw.velocity_product = kinematics::CalcRigidHingeVelocityProduct(
          hinge, hw.rotation, hw.rates, bp != nullptr ? &bp->U : nullptr, bq.U);
      continue;
    }
    hw.velocity_product.setZero();
    AddCoefficientProduct(hw.coeff.b_dot_q, bq.U, &hw.velocity_product);
    if (bp != nullptr) AddCoefficientProduct(hw.coeff.b_dot_p, bp->U, &hw.velocity_product);
  }
  return true;
}

// Body force vector {G} of CR-144020 eq. II-85 without the constraint forces:
// elastic and damping forces, [Omega~][m]{U}, the deformation inertial forces II-90..II-97,
// geometric stiffening (beyond the report). External forces arrive with sensors/actuators.
// `environment`: its uniform gravity loads the geometric stiffening (the gravity force itself
// is added by AddEnvironmentForces).
void CalcBodyForces(const Body& body, bool geometric_stiffening, const Environment& environment,
                    BodyWork* bw) {
  const int n = body.num_modes;
  const Eigen::Vector3d w = bw->U.head<3>();
  const Eigen::Vector3d v = bw->U.segment<3>(3);
  // Ordinary momenta, II-49.
  if (n == 0) {
    Eigen::Map<Vector6d>(bw->momentum.data()) =
        Eigen::Map<const Eigen::Matrix<double, 6, 6>>(bw->m.data()) *
        Eigen::Map<const Vector6d>(bw->U.data());
  } else {
    bw->momentum.noalias() = bw->m * bw->U;
  }
  const Eigen::VectorXd& p = bw->momentum;
  bw->G.setZero(6 + n);
  // [Omega~]{p}: the quasi-coordinate terms of II-58.
  bw->G.head<3>() = -(w.cross(p.head<3>()) + v.cross(p.segment<3>(3)));
  bw->G.segment<3>(3) = -w.cross(p.segment<3>(3));
  if (n == 0) return;
  body.inertia.CalcDeformationInertialForces(bw->xi, bw->U, &bw->G_c);
  bw->G += bw->G_c;
  Eigen::VectorXd& elastic = bw->elastic;
  elastic.noalias() = body.stiffness * bw->xi;
  elastic.noalias() += body.damping * bw->xi_dot;
  if (geometric_stiffening && !body.geometric_stiffness.empty()) {
    // Loading of the body known before the constraint solve: centripetal field -W rho with
    // W = w w^T - |w|^2 I, and the uniform field g_B - (w x v): uniform gravity (g_B = R_NB^T g)
    // less the transport part of the reference point's acceleration (docs/theory.md 5.3). Its
    // v_dot and w_dot parts (cases 6..11) follow the solve (CalcAccelerationDependentStiffening).
    // Central-body gravity does not load it: N falls freely with the reference orbit.
    const Eigen::Matrix3d W = w * w.transpose() - w.squaredNorm() * Eigen::Matrix3d::Identity();
    Eigen::Vector3d a = w.cross(v);
    if (environment.uniform_gravity) a -= bw->R_NB.transpose() * environment.g_N;
    const double load[9] = {W(0, 0), W(1, 1), W(2, 2), W(0, 1), W(0, 2), W(1, 2),
                            a(0),    a(1),    a(2)};
    for (int c = 0; c < 9; ++c)
      elastic.noalias() += load[c] * (body.geometric_stiffness[c] * bw->xi);
  }
  bw->G.tail(n) -= elastic;
}

// Step 4: mass matrices [m] (II-86), their factors and the force vectors {G}. Those of rigid
// bodies are constant and were formed by the Workspace constructor.
bool CalcMassMatricesAndForces(const Model& model, double t, Workspace* ws, EvalStatus* status) {
  for (int j = 0; j < model.num_bodies(); ++j) {
    const Body& body = model.body(j);
    BodyWork& bw = ws->bodies[j];
    if (body.num_modes > 0) {
      body.inertia.CalcMassMatrix(bw.xi, &bw.m);
      if (model.wheels_on_body(j).empty()) {
        bw.m_eom = bw.m;
      } else {
        CalcWheelMassMatrix(model, j, bw.xi, bw.m, &bw.m_eom);  // momentum_wheels.h
      }
      bw.m_llt.compute(bw.m_eom);
    }
    if (bw.m_llt.info() != Eigen::Success) {
      status->ok = false;
      status->message = "body '" + body.name + "': mass matrix lost positive definiteness at t = " +
                        std::to_string(t) + " (modal amplitudes too large for the linear model?)";
      return false;
    }
    CalcBodyForces(body, model.options().geometric_stiffening, model.environment(), &bw);
  }
  return true;
}

void AddHingeSpringForces(const Model& model, Workspace* ws) {
  for (int k = 0; k < model.num_hinges(); ++k) {
    const Hinge& hinge = model.hinge(k);
    HingeWork& hw = ws->hinges[k];
    for (int c : hinge.free_coords) {
      const SpringLaw& spring = hinge.coords[c].spring;
      // Quaternion hinges: the rotation-vector spring of force_elements.h.
      if (!spring.present || (hinge.quaternion && c < 3)) continue;
      const double f = spring.Force(hw.beta(c), hw.beta_dot(c));
      // Virtual power f * beta_dot_c = f * (b_p U_m + b_q U_n)_c.
      if (hinge.p.body >= 0) ws->bodies[hinge.p.body].G += hw.coeff.b_p.row(c).transpose() * f;
      ws->bodies[hinge.q.body].G += hw.coeff.b_q.row(c).transpose() * f;
    }
  }
}

// Step 5: Lagrange multipliers (II-6) and body accelerations (II-1).
bool CalcMultipliersAndAccelerations(const Model& model, double t, Workspace* ws,
                                     EvalStatus* status) {
  Eigen::VectorXd& rhs = ws->constraint_rhs;
  for (int k = 0; k < model.num_hinges(); ++k) {
    const Hinge& hinge = model.hinge(k);
    const HingeWork& hw = ws->hinges[k];
    int row = hinge.lambda_offset;
    for (int c : hinge.constrained_coords) {
      double target_accel = hw.alpha_ddot(c);
      // Loop closure stabilization consistent with SolveDependentSpeeds.
      if (!hinge.in_tree)
        target_accel += kClosureStabilizationRate * kClosureStabilizationRate * hw.closure(c);
      rhs(row++) = target_accel - hw.velocity_product(c);
    }
  }
  std::string reason;
  if (!ws->constraint_solver->Solve(model, &rhs, ws, &ws->lambda, &reason)) {
    status->ok = false;
    status->message = reason + " at t = " + std::to_string(t);
    return false;
  }
  return true;
}

// y_dot = [q_dot; u_dot_independent], with the relative accelerations of the tree hinges.
void AssembleStateDerivative(const Model& model, Workspace* ws, Eigen::VectorXd* ydot) {
  const int nq = model.num_positions();
  ydot->resize(model.num_states());
  Eigen::VectorXd& u_dot = ws->u_dot;
  for (int j = 0; j < model.num_bodies(); ++j) {
    const Body& body = model.body(j);
    const BodyWork& bw = ws->bodies[j];
    ydot->segment(body.xi_offset, body.num_modes) = bw.xi_dot;
    u_dot.segment(body.xidot_offset, body.num_modes) = bw.U_dot.tail(body.num_modes);
  }
  for (int k : model.tree_order()) {
    const Hinge& hinge = model.hinge(k);
    const HingeWork& hw = ws->hinges[k];
    const BodyWork* bp = hinge.p.body >= 0 ? &ws->bodies[hinge.p.body] : nullptr;
    const BodyWork& bq = ws->bodies[hinge.q.body];
    // Relative accelerations d/dt (b_p U_m + b_q U_n): all rows for a quaternion hinge, else
    // only the free rows (one for a revolute).
    Vector6d beta_ddot = hw.velocity_product;
    if (hinge.quaternion) {
      AddCoefficientProduct(hw.coeff.b_q, bq.U_dot, &beta_ddot);
      if (bp != nullptr) AddCoefficientProduct(hw.coeff.b_p, bp->U_dot, &beta_ddot);
    } else {
      for (int c : hinge.free_coords) {
        beta_ddot(c) += hw.coeff.b_q.row(c).dot(bq.U_dot);
        if (bp != nullptr) beta_ddot(c) += hw.coeff.b_p.row(c).dot(bp->U_dot);
      }
    }
    int qs = hinge.q_offset;
    int us = hinge.u_offset;
    if (hinge.quaternion) {
      const Eigen::Quaterniond& qq = hw.coords.q_PQ;
      const Eigen::Quaterniond w(0.0, hw.rates.rot(0), hw.rates.rot(1), hw.rates.rot(2));
      const Eigen::Quaterniond q_dot(0.5 * (qq * w).coeffs());
      ydot->segment<4>(qs) << q_dot.w(), q_dot.x(), q_dot.y(), q_dot.z();
      u_dot.segment<3>(us) = beta_ddot.head<3>();
      qs += 4;
      us += 3;
    }
    for (int c : hinge.free_coords) {
      if (hinge.quaternion && c < 3) continue;
      (*ydot)(qs++) = hw.beta_dot(c);
      u_dot(us++) = beta_ddot(c);
    }
  }
  const std::vector<int>& ind = model.independent_speeds();
  for (size_t i = 0; i < ind.size(); ++i) (*ydot)(nq + static_cast<int>(i)) = u_dot(ind[i]);
  if (model.num_wheels() > 0) CalcWheelRates(model, *ws, ydot);
  if (!model.commanded_coordinates().empty()) CalcCommandedStateRates(model, *ws, ydot);
  CalcActuatorStateRates(model, *ws, ydot);
  if (model.control() != nullptr)
    ydot->segment(model.control_state_offset(), ws->control_state_dot.size()) = ws->control_state_dot;
}

}  // namespace

void CalcAllSpeeds(const Model& model, double t, const Eigen::VectorXd& y, Workspace* ws,
                   Eigen::VectorXd* u) {
  const int nq = model.num_positions();
  // y itself rather than y.head(nq), which would be copied: only its positions are read.
  if (!model.commanded_coordinates().empty()) SetCommandedTargets(model, y, ws);
  UpdatePositions(model, t, y, ws);
  if (model.has_loops()) CloseLoopPositions(model, t, y, ws);  // the evaluation's pose
  u->setZero(model.num_speeds());
  const std::vector<int>& ind = model.independent_speeds();
  for (size_t i = 0; i < ind.size(); ++i) (*u)(ind[i]) = y(nq + static_cast<int>(i));
  if (model.has_loops()) {
    SolveDependentSpeeds(model, t, u, ws);
  } else {
    UpdateVelocities(model, t, *u, false, ws);
  }
}

EvalStatus CalcStateDerivative(const Model& model, double t, const Eigen::VectorXd& y,
                               Workspace* ws, Eigen::VectorXd* ydot) {
  EvalStatus status;
  if (!CheckFinite(model, t, y, "state ", &status)) return status;
  // Steps 1-3: positions, kinematic coefficients, dependent velocities, position rates.
  CalcAllSpeeds(model, t, y, ws, &ws->u_state);
  if (model.control() != nullptr) {
    EvaluateControllers(model, t, y, ws);  // control_coupling.h
    if (ws->command_inputs.size() > 0) ws->control_commands += ws->command_inputs;
  } else {
    ws->control_commands = ws->command_inputs;
  }
  if (model.num_wheels() > 0) UpdateWheels(model, t, y, ws);
  if (!model.commanded_coordinates().empty()) CalcCommandedAccelerations(model, ws);
  CalcLoopHingeRates(model, ws);
  if (!CalcHingeTerms(model, t, ws, &status)) return status;
  // Step 4: mass matrices and force vectors.
  if (!CalcMassMatricesAndForces(model, t, ws, &status)) return status;
  AddHingeSpringForces(model, ws);
  AddForceElementForces(model, ws);  // springs, tethers, bushings, quaternion hinge springs
  AddAppliedForces(model, t, ws);
  if (ws->input_forces.size() > 0) AddGeneralizedInputForces(model, ws->input_forces, ws);
  AddActuatorForces(model, y, ws);  // controllers' hinge and modal forces, generalized_inputs.h
  if (model.num_wheels() > 0) AddWheelForces(model, ws);
  // Step 5: Lagrange multipliers (II-6) and accelerations (II-1); with geometric stiffening,
  // repeated for the load of the accelerations themselves (geometric_stiffening_load.h).
  if (!CalcMultipliersAndAccelerations(model, t, ws, &status)) return status;
  if (HasGeometricStiffening(model) &&
      !CalcAccelerationDependentStiffening(
          model, t, [&]() { return CalcMultipliersAndAccelerations(model, t, ws, &status); }, ws,
          &status))
    return status;
  AssembleStateDerivative(model, ws, ydot);
  // The state's dependent positions follow the closed ones, which the dynamics used: the
  // independent states integrate the ODE on the loop manifold, so energy is conserved to the
  // integration tolerance, not to the closure drift (docs/theory.md 5.7).
  if (ws->loops_closed)
    ydot->head(model.num_positions()) +=
        kClosureStabilizationRate * (ws->q_closed - y.head(model.num_positions()));
  CheckFinite(model, t, *ydot, "derivative of state ", &status);
  return status;
}

}  // namespace flexdyn::dynamics
