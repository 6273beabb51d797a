#include "core/dynamics/environment.h"

#include <cmath>

#include "core/kinematics/rotation.h"

namespace flexdyn::dynamics {
namespace {

// The central-body field at a body's reference point p (in N), header comment of environment.h.
struct CentralField {
  Eigen::Vector3d e_R = Eigen::Vector3d::UnitX();       ///< unit vector centre -> body, in N
  double mu_R3 = 0.0;                                    ///< mu / |R|^3, 1/s^2
  Eigen::Vector3d grad_Phi = Eigen::Vector3d::Zero();  ///< grad Phi(p), m/s^2, in N
  double Phi = 0.0;                                      ///< Phi(p), J/kg
};

CentralField CalcCentralField(double mu, const Eigen::Vector3d& r_o, const Eigen::Vector3d& p) {
  CentralField f;
  const Eigen::Vector3d R = r_o + p;
  const double R0 = r_o.norm();
  const double Rn = R.norm();
  f.e_R = R / Rn;
  f.mu_R3 = mu / (Rn * Rn * Rn);
  // grad Phi = grad U(R) - grad U(r_o) = mu/|R|^3 [p + (1 - (|R|/R0)^3) r_o], with
  // 1 - (1+q)^(3/2) = -q (3 + 3q + q^2) / (1 + (1+q)^(3/2)), q = (2 r_o.p + p.p)/R0^2, written so
  // that no digits are lost when |p| << R0 (Battin's form of Encke's method).
  const double q = (2.0 * r_o.dot(p) + p.squaredNorm()) / (R0 * R0);
  const double y = std::pow(1.0 + q, 1.5);
  const double one_minus_y = -q * (3.0 + q * (3.0 + q)) / (1.0 + y);
  f.grad_Phi = f.mu_R3 * (p + one_minus_y * r_o);
  // Phi = U(R) - U(r_o) - grad U(r_o).p = mu (|R| - R0)/(|R| R0) - mu r_o.p / R0^3.
  const double dR = (2.0 * r_o.dot(p) + p.squaredNorm()) / (Rn + R0);
  f.Phi = mu * dR / (Rn * R0) - mu * r_o.dot(p) / (R0 * R0 * R0);
  return f;
}

}  // namespace

void AddUniformGravityForce(const Eigen::Vector3d& g_N, BodyWork* bw) {
  // Virtual power of dm g over the body: g . (v + w x rho + phi xi_dot) dm, i.e. the v columns
  // of [m] (II-86) times g_B: [Skew(s) g_B ; m g_B ; a^T g_B] = [s x g_B ; m g_B ; a^T g_B].
  const Eigen::Vector3d g_B = bw->R_NB.transpose() * g_N;
  bw->G.noalias() += bw->m.middleCols<3>(3) * g_B;
}

void AddCentralBodyForce(const Body& body, const Environment& env, const OrbitState& orbit,
                         BodyWork* bw) {
  const CentralField f = CalcCentralField(env.mu, orbit.r_N, bw->p_NB_N);
  const Eigen::Matrix3d R_BN = bw->R_NB.transpose();
  const Eigen::Vector3d e = R_BN * f.e_R;
  const Eigen::Vector3d grad = R_BN * f.grad_Phi;
  const double mass = bw->m(3, 3);
  const Eigen::Matrix3d J = bw->m.topLeftCorner<3, 3>();  // inertia about Bo at xi, II-86
  const Eigen::Vector3d s = body.inertia.CalcFirstMoment(bw->xi);
  // CR-144020 eq. II-117 (torque about the reference point) and II-118 (force).
  bw->G.head<3>() += grad.cross(s) + 3.0 * f.mu_R3 * e.cross(J * e);
  bw->G.segment<3>(3) += -mass * grad - f.mu_R3 * (s - 3.0 * e * e.dot(s));
  // CR-144020 eq. II-119 (modal forces): -grad Phi . a_k - integral phi_k . H rho dm, with the
  // integral written through d J / d xi_k so that it is exactly consistent with [m](xi).
  const int n = body.num_modes;
  if (n == 0) return;
  bw->G.tail(n).noalias() -= bw->m.block(3, 6, 3, n).transpose() * grad;
  Eigen::MatrixXd rows;
  for (int k = 0; k < n; ++k) {
    body.inertia.CalcMassMatrixPartialRows(bw->xi, k, &rows);
    const Eigen::Matrix3d J_k = rows.leftCols<3>();
    bw->G(6 + k) += 0.5 * f.mu_R3 * (J_k.trace() - 3.0 * e.dot(J_k * e));
  }
}

void AddEnvironmentForces(const Model& model, double t, Workspace* ws) {
  const Environment& env = model.environment();
  if (env.uniform_gravity) {
    for (BodyWork& bw : ws->bodies) AddUniformGravityForce(env.g_N, &bw);
  }
  if (env.central_body) {
    const OrbitState orbit = CalcReferenceOrbit(env, t);
    for (int j = 0; j < model.num_bodies(); ++j)
      AddCentralBodyForce(model.body(j), env, orbit, &ws->bodies[j]);
  }
}

double CalcEnvironmentPotential(const Model& model, double t, const Workspace& ws) {
  const Environment& env = model.environment();
  double V = 0.0;
  if (env.uniform_gravity) {
    for (int j = 0; j < model.num_bodies(); ++j) {
      const BodyWork& bw = ws.bodies[j];
      const Eigen::Vector3d s_N = bw.R_NB * model.body(j).inertia.CalcFirstMoment(bw.xi);
      V -= env.g_N.dot(bw.m(3, 3) * bw.p_NB_N + s_N);  // -m g . p_cm
    }
  }
  if (env.central_body) {
    const OrbitState orbit = CalcReferenceOrbit(env, t);
    for (int j = 0; j < model.num_bodies(); ++j) {
      const BodyWork& bw = ws.bodies[j];
      const CentralField f = CalcCentralField(env.mu, orbit.r_N, bw.p_NB_N);
      const Eigen::Vector3d e = bw.R_NB.transpose() * f.e_R;
      const Eigen::Matrix3d J = bw.m.topLeftCorner<3, 3>();
      const Eigen::Vector3d s_N = bw.R_NB * model.body(j).inertia.CalcFirstMoment(bw.xi);
      V += bw.m(3, 3) * f.Phi + f.grad_Phi.dot(s_N) +
           0.5 * f.mu_R3 * (3.0 * e.dot(J * e) - J.trace());
    }
  }
  return V;
}

}  // namespace flexdyn::dynamics
