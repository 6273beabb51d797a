#include "core/dynamics/multibody_kinematics.h"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <array>
#include <cmath>

#include "core/kinematics/rotation.h"

namespace flexdyn::dynamics {
namespace {

using kinematics::Skew;

double WrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

// Target value of constrained coordinate i and its first two rates. A commanded coordinate's
// value and rate are states (SetCommandedTargets); its acceleration waits for the controllers
// (CalcCommandedAccelerations), so *accel is left as it is.
void ConstrainedTarget(const CompiledCoordinate& c, int i, double t, const HingeWork& hw,
                       double* value, double* rate, double* accel) {
  switch (c.mode) {
    case CoordinateMode::kPrescribed:
      c.prescribed.Eval(t, value, rate, accel);
      break;
    case CoordinateMode::kCommanded:
      *value = hw.commanded_value(i);
      *rate = hw.commanded_rate(i);
      break;
    default:
      *value = c.initial;
      *rate = 0.0;
      *accel = 0.0;
  }
}

// Pose of a point frame in N: R_NP = R_NB R_BP, p_NP = p_NB + R_NB rho.
void PointInInertial(const BodyWork* body, const Eigen::Matrix3d& R_BP, const Eigen::Vector3d& rho,
                     Eigen::Matrix3d* R_NP, Eigen::Vector3d* p_NP) {
  if (body == nullptr) {
    *R_NP = R_BP;
    *p_NP = rho;
    return;
  }
  // A point triad aligned with its body (the usual case): R_NP = R_NB without the product.
  if (R_BP == Eigen::Matrix3d::Identity()) {
    *R_NP = body->R_NB;
  } else {
    R_NP->noalias() = body->R_NB * R_BP;
  }
  *p_NP = body->p_NB_N;
  if (rho != Eigen::Vector3d::Zero()) p_NP->noalias() += body->R_NB * rho;
}

// R_NB of a child body from its point frame: R_NQ R_BQ^T, without the product for R_BQ = I.
Eigen::Matrix3d ChildAttitude(const Eigen::Matrix3d& R_NQ, const Eigen::Matrix3d& R_BQ) {
  if (R_BQ == Eigen::Matrix3d::Identity()) return R_NQ;
  return R_NQ * R_BQ.transpose();
}

// Angular velocity and velocity of a point frame, in the point frame (II-78).
void PointVelocity(const BodyWork* body, const Eigen::Matrix3d& R_BP, const Eigen::Vector3d& rho,
                   const Eigen::MatrixXd& Jsigma, const Eigen::MatrixXd& h,
                   Eigen::Vector3d* w_P, Eigen::Vector3d* v_P) {
  if (body == nullptr) {
    w_P->setZero();
    v_P->setZero();
    return;
  }
  const Eigen::Vector3d w_B = body->U.head<3>();
  Eigen::Vector3d w = w_B;
  Eigen::Vector3d v = body->U.segment<3>(3) + w_B.cross(rho);
  if (body->xi_dot.size() > 0) {
    w.noalias() += Jsigma * body->xi_dot;
    v.noalias() += h * body->xi_dot;
  }
  *w_P = R_BP.transpose() * w;
  *v_P = R_BP.transpose() * v;
}

// Body velocity from its point frame's motion: inverse of PointVelocity.
void BodyFromPoint(const Eigen::Matrix3d& R_BP, const Eigen::Vector3d& rho,
                   const Eigen::MatrixXd& Jsigma, const Eigen::MatrixXd& h,
                   const Eigen::Vector3d& w_P, const Eigen::Vector3d& v_P, BodyWork* body) {
  Eigen::Vector3d w_B = R_BP * w_P;
  Eigen::Vector3d v_B = R_BP * v_P;
  if (body->xi_dot.size() > 0) {
    w_B.noalias() -= Jsigma * body->xi_dot;
    v_B.noalias() -= h * body->xi_dot;
  }
  v_B -= w_B.cross(rho);
  body->U.head<3>() = w_B;
  body->U.segment<3>(3) = v_B;
  body->U.tail(body->xi_dot.size()) = body->xi_dot;
}

BodyWork* BodyOf(int index, Workspace* ws) {
  return index < 0 ? nullptr : &ws->bodies[index];
}

}  // namespace

void UpdatePositions(const Model& model, double t, const Eigen::VectorXd& q, Workspace* ws) {
  ws->time = t;
  for (int b = 0; b < model.num_bodies(); ++b) {
    const Body& body = model.body(b);
    ws->bodies[b].xi = q.segment(body.xi_offset, body.num_modes);
  }
  static const Eigen::VectorXd kNoModes;
  for (int k = 0; k < model.num_hinges(); ++k) {
    const Hinge& hinge = model.hinge(k);
    HingeWork& hw = ws->hinges[k];
    const Eigen::VectorXd& xi_p = hinge.p.body >= 0 ? ws->bodies[hinge.p.body].xi : kNoModes;
    const Eigen::VectorXd& xi_q = hinge.q.body >= 0 ? ws->bodies[hinge.q.body].xi : kNoModes;
    kinematics::CalcPointPose(hinge.p, xi_p, &hw.R_BP, &hw.rho_p, &hw.Jsigma_p);
    kinematics::CalcPointPose(hinge.q, xi_q, &hw.R_BQ, &hw.rho_q, &hw.Jsigma_q);
    for (int c = 0; c < 6; ++c) {
      double value, rate, accel = hw.alpha_ddot(c);
      ConstrainedTarget(hinge.coords[c], c, t, hw, &value, &rate, &accel);
      hw.alpha_dot(c) = rate;
      hw.alpha_ddot(c) = accel;
      if (hinge.in_tree && hinge.coords[c].mode != CoordinateMode::kFree) hw.beta(c) = value;
    }
    if (!hinge.in_tree) continue;
    // Free coordinates of tree hinges come from the state.
    int slot = hinge.q_offset;
    if (hinge.quaternion) {
      hw.coords.q_PQ = Eigen::Quaterniond(q(slot), q(slot + 1), q(slot + 2), q(slot + 3));
      hw.coords.q_PQ.normalize();
      slot += 4;
    }
    for (int c : hinge.free_coords) {
      if (hinge.quaternion && c < 3) continue;
      hw.beta(c) = q(slot++);
    }
    hw.coords.theta = hw.beta.head<3>();
    hw.coords.delta = hw.beta.tail<3>();
    kinematics::CalcHingeRotationTerms(hinge, hw.coords, &hw.rotation);
    hw.R_PQ = hw.rotation.R_PQ;
    if (hinge.quaternion)
      hw.beta.head<3>() = hw.coords.theta =
          kinematics::CalcEulerAngles(hinge.sequence, hw.R_PQ, hw.coords.theta);
  }
  // Base-to-tip placement of the bodies (II-3 integrated: positions from hinge coordinates).
  for (int k : model.tree_order()) {
    const Hinge& hinge = model.hinge(k);
    HingeWork& hw = ws->hinges[k];
    Eigen::Matrix3d R_NP, R_NQ;
    Eigen::Vector3d p_NP, p_NQ;
    if (hinge.p_is_parent) {
      PointInInertial(BodyOf(hinge.p.body, ws), hw.R_BP, hw.rho_p, &R_NP, &p_NP);
      R_NQ = R_NP * hw.R_PQ;
      p_NQ = p_NP + R_NP * hw.coords.delta;
      BodyWork& child = ws->bodies[hinge.q.body];
      child.R_NB = ChildAttitude(R_NQ, hw.R_BQ);
      child.p_NB_N = p_NQ - child.R_NB * hw.rho_q;
    } else {
      PointInInertial(BodyOf(hinge.q.body, ws), hw.R_BQ, hw.rho_q, &R_NQ, &p_NQ);
      R_NP = R_NQ * hw.R_PQ.transpose();
      p_NP = p_NQ - R_NP * hw.coords.delta;
      BodyWork& child = ws->bodies[hinge.p.body];
      child.R_NB = ChildAttitude(R_NP, hw.R_BP);
      child.p_NB_N = p_NP - child.R_NB * hw.rho_p;
    }
  }
  // Loop hinges: their coordinates follow from the two bodies' poses; the constrained ones
  // should equal their targets, the difference is the closure error.
  for (int k : model.loop_hinges()) {
    const Hinge& hinge = model.hinge(k);
    HingeWork& hw = ws->hinges[k];
    Eigen::Matrix3d R_NP, R_NQ;
    Eigen::Vector3d p_NP, p_NQ;
    PointInInertial(BodyOf(hinge.p.body, ws), hw.R_BP, hw.rho_p, &R_NP, &p_NP);
    PointInInertial(BodyOf(hinge.q.body, ws), hw.R_BQ, hw.rho_q, &R_NQ, &p_NQ);
    hw.R_PQ = R_NP.transpose() * R_NQ;
    hw.coords.theta = kinematics::CalcEulerAngles(hinge.sequence, hw.R_PQ, hw.coords.theta);
    hw.coords.q_PQ = Eigen::Quaterniond(hw.R_PQ);
    hw.coords.delta = R_NP.transpose() * (p_NQ - p_NP);
    hw.beta.head<3>() = hw.coords.theta;
    hw.beta.tail<3>() = hw.coords.delta;
    kinematics::CalcHingeRotationTerms(hinge, hw.coords, &hw.rotation);
    hw.closure.setZero();
    for (int c : hinge.constrained_coords) {
      double value, rate, accel;
      ConstrainedTarget(hinge.coords[c], c, t, hw, &value, &rate, &accel);
      hw.closure(c) = c < 3 ? WrapAngle(hw.beta(c) - value) : hw.beta(c) - value;
    }
  }
}

void UpdateVelocities(const Model& model, double t, const Eigen::VectorXd& u, bool homogeneous,
                      Workspace* ws) {
  ws->u = u;
  for (int b = 0; b < model.num_bodies(); ++b) {
    const Body& body = model.body(b);
    BodyWork& bw = ws->bodies[b];
    bw.xi_dot = u.segment(body.xidot_offset, body.num_modes);
    bw.U.resize(6 + body.num_modes);
  }
  for (int k : model.tree_order()) {
    const Hinge& hinge = model.hinge(k);
    HingeWork& hw = ws->hinges[k];
    for (int c = 0; c < 6; ++c) {
      const CompiledCoordinate& coord = hinge.coords[c];
      const bool moving =
          coord.mode == CoordinateMode::kPrescribed || coord.mode == CoordinateMode::kCommanded;
      hw.beta_dot(c) = (moving && !homogeneous) ? hw.alpha_dot(c) : 0.0;
    }
    int slot = hinge.u_offset;
    if (hinge.quaternion) {
      hw.beta_dot.head<3>() = u.segment<3>(slot);
      slot += 3;
    }
    for (int c : hinge.free_coords) {
      if (hinge.quaternion && c < 3) continue;
      hw.beta_dot(c) = u(slot++);
    }
    hw.rates.rot = hw.beta_dot.head<3>();
    hw.rates.delta_dot = hw.beta_dot.tail<3>();
    // w_PQ_Q = [pi] theta_dot (B-12), [pi] from UpdatePositions.
    const Eigen::Vector3d w_PQ_Q = hinge.quaternion ? hw.rates.rot
                                                    : Eigen::Vector3d(hw.rotation.pi * hw.rates.rot);
    const Eigen::Vector3d& delta = hw.coords.delta;
    const Eigen::Matrix3d& R_PQ = hw.R_PQ;
    if (hinge.p_is_parent) {
      Eigen::Vector3d w_P, v_P;
      PointVelocity(BodyOf(hinge.p.body, ws), hw.R_BP, hw.rho_p, hw.Jsigma_p, hinge.p.h, &w_P,
                    &v_P);
      const Eigen::Vector3d w_Q = R_PQ.transpose() * w_P + w_PQ_Q;
      const Eigen::Vector3d v_Q = R_PQ.transpose() * (v_P + hw.rates.delta_dot + w_P.cross(delta));
      BodyFromPoint(hw.R_BQ, hw.rho_q, hw.Jsigma_q, hinge.q.h, w_Q, v_Q,
                    &ws->bodies[hinge.q.body]);
    } else {
      Eigen::Vector3d w_Q, v_Q;
      PointVelocity(BodyOf(hinge.q.body, ws), hw.R_BQ, hw.rho_q, hw.Jsigma_q, hinge.q.h, &w_Q,
                    &v_Q);
      const Eigen::Vector3d w_P = R_PQ * (w_Q - w_PQ_Q);
      const Eigen::Vector3d v_P = R_PQ * v_Q - hw.rates.delta_dot - w_P.cross(delta);
      BodyFromPoint(hw.R_BP, hw.rho_p, hw.Jsigma_p, hinge.p.h, w_P, v_P,
                    &ws->bodies[hinge.p.body]);
    }
  }
}

Eigen::VectorXd CalcLoopVelocityResidual(const Model& model, bool homogeneous, Workspace* ws) {
  int rows = 0;
  for (int k : model.loop_hinges())
    rows += static_cast<int>(model.hinge(k).constrained_coords.size());
  Eigen::VectorXd residual(rows);
  static const Eigen::VectorXd kNone;
  int row = 0;
  for (int k : model.loop_hinges()) {
    const Hinge& hinge = model.hinge(k);
    HingeWork& hw = ws->hinges[k];
    const BodyWork* bp = BodyOf(hinge.p.body, ws);
    const BodyWork* bq = BodyOf(hinge.q.body, ws);
    kinematics::CalcHingeCoefficients(hinge, hw.coords, hw.rotation, hw.rates,
                                      bp ? bp->xi : kNone, kNone,
                                      bq ? bq->xi : kNone, kNone, false, &hw.coeff);
    Eigen::Matrix<double, 6, 1> rate = hw.coeff.b_q * bq->U;
    if (bp != nullptr) rate += hw.coeff.b_p * bp->U;
    for (int c : hinge.constrained_coords) {
      const double target = homogeneous ? 0.0
                                        : hw.alpha_dot(c) - kClosureStabilizationRate * hw.closure(c);
      residual(row++) = rate(c) - target;
    }
  }
  return residual;
}

namespace {

// d(closure)/dt per unit dependent speed at the current pose: the homogeneous loop-velocity
// residual is linear in u, C_dep column by column. Overwrites the velocities in *ws.
Eigen::MatrixXd CalcDependentConstraintMatrix(const Model& model, double t, int rows,
                                              Workspace* ws) {
  const std::vector<int>& dep = model.dependent_speeds();
  Eigen::MatrixXd C(rows, dep.size());
  Eigen::VectorXd unit = Eigen::VectorXd::Zero(model.num_speeds());
  for (size_t j = 0; j < dep.size(); ++j) {
    unit.setZero();
    unit(dep[j]) = 1.0;
    UpdateVelocities(model, t, unit, true, ws);
    C.col(j) = CalcLoopVelocityResidual(model, true, ws);
  }
  return C;
}

// Closure of the constrained coordinates of all loop hinges, in CalcLoopVelocityResidual's order.
Eigen::VectorXd LoopClosure(const Model& model, const Workspace& ws) {
  int rows = 0;
  for (int k : model.loop_hinges()) rows += static_cast<int>(model.hinge(k).constrained_coords.size());
  Eigen::VectorXd c(rows);
  int row = 0;
  for (int k : model.loop_hinges())
    for (int i : model.hinge(k).constrained_coords) c(row++) = ws.hinges[k].closure(i);
  return c;
}

// Adds a change du of the dependent speeds' directions to positions q: q_dot = u for hinge
// coordinates and modal coordinates; a quaternion turns by q (x) (1, du/2) (q_dot = q (x) w / 2).
void AddDependentStep(const Model& model, const Eigen::VectorXd& du, Eigen::VectorXd* q) {
  const std::vector<int>& dep = model.dependent_speeds();
  for (int k : model.tree_order()) {
    const Hinge& h = model.hinge(k);
    Eigen::Vector3d turn = Eigen::Vector3d::Zero();
    for (size_t j = 0; j < dep.size(); ++j) {
      const int slot = dep[j] - h.u_offset;
      if (slot < 0 || slot >= h.num_u) continue;
      if (h.quaternion && slot < 3) turn(slot) = du(static_cast<Eigen::Index>(j));
      else (*q)(h.q_offset + slot + (h.quaternion ? 1 : 0)) += du(static_cast<Eigen::Index>(j));
    }
    if (!h.quaternion || turn.isZero()) continue;
    const Eigen::Quaterniond q_PQ((*q)(h.q_offset), (*q)(h.q_offset + 1), (*q)(h.q_offset + 2),
                                  (*q)(h.q_offset + 3));
    const Eigen::Quaterniond q_new =
        (q_PQ * Eigen::Quaterniond(1.0, 0.5 * turn(0), 0.5 * turn(1), 0.5 * turn(2))).normalized();
    q->segment<4>(h.q_offset) << q_new.w(), q_new.x(), q_new.y(), q_new.z();
  }
  for (const Body& b : model.bodies())
    for (size_t j = 0; j < dep.size(); ++j) {
      const int mode = dep[j] - b.xidot_offset;
      if (mode >= 0 && mode < b.num_modes) (*q)(b.xi_offset + mode) += du(static_cast<Eigen::Index>(j));
    }
}

}  // namespace

double CloseLoopPositions(const Model& model, double t, const Eigen::VectorXd& q, Workspace* ws) {
  ws->loops_closed = false;
  Eigen::VectorXd c = LoopClosure(model, *ws);
  const double c_state = c.size() > 0 ? c.lpNorm<Eigen::Infinity>() : 0.0;
  if (model.dependent_speeds().empty() || c.size() == 0) return c_state;
  ws->q_closed = q.head(model.num_positions());
  // Newton converges quadratically from the state, which follows the closed positions
  // (CalcStateDerivative): one step in a normal evaluation. Stop at round-off (no progress).
  constexpr int kMaxIterations = 8;
  constexpr double kRoundOff = 1e-14;
  double c_norm = c_state;
  for (int iter = 0; iter < kMaxIterations && c_norm > kRoundOff; ++iter) {
    const Eigen::MatrixXd C = CalcDependentConstraintMatrix(model, t, static_cast<int>(c.size()), ws);
    Eigen::VectorXd q_next = ws->q_closed;
    AddDependentStep(model, C.completeOrthogonalDecomposition().solve(-c), &q_next);
    UpdatePositions(model, t, q_next, ws);
    const Eigen::VectorXd c_next = LoopClosure(model, *ws);
    const double next_norm = c_next.lpNorm<Eigen::Infinity>();
    if (!(next_norm < c_norm)) {  // no progress: back to the best iterate
      UpdatePositions(model, t, ws->q_closed, ws);
      break;
    }
    ws->q_closed = q_next;
    c = c_next;
    c_norm = next_norm;
  }
  // A pose the loops cannot reach from here (a singular linkage, a far state): keep the
  // state's own pose and its closure stabilization (SolveDependentSpeeds).
  constexpr double kClosable = 1e-6;
  if (!(c_norm <= kClosable)) {
    UpdatePositions(model, t, q, ws);
    return c_state;
  }
  ws->loops_closed = true;
  return c_norm;
}

double SolveDependentSpeeds(const Model& model, double t, Eigen::VectorXd* u, Workspace* ws) {
  if (!model.has_loops()) return 0.0;
  const std::vector<int>& dep = model.dependent_speeds();
  for (int i : dep) (*u)(i) = 0.0;
  UpdateVelocities(model, t, *u, false, ws);
  const Eigen::VectorXd r0 = CalcLoopVelocityResidual(model, false, ws);
  if (dep.empty()) return r0.norm();
  // The residual is affine in u: r = r0 + C_dep u_dep.
  const Eigen::MatrixXd C = CalcDependentConstraintMatrix(model, t, static_cast<int>(r0.size()), ws);
  // Minimum-norm least squares: redundant rigid loops have rank-deficient C.
  const Eigen::VectorXd u_dep = C.completeOrthogonalDecomposition().solve(-r0);
  for (size_t j = 0; j < dep.size(); ++j) (*u)(dep[j]) = u_dep(j);
  UpdateVelocities(model, t, *u, false, ws);
  return (r0 + C * u_dep).norm();
}

}  // namespace flexdyn::dynamics
