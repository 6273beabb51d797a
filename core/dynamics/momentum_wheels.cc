#include "core/dynamics/momentum_wheels.h"

#include <algorithm>
#include <cmath>

#include <unsupported/Eigen/AutoDiff>

#include "core/dynamics/applied_forces.h"
#include "core/kinematics/hinge_kinematics.h"
#include "core/kinematics/rotation.h"

namespace flexdyn::dynamics {
namespace {

// c = b^^T a = [a_B; 0; Jsigma^T a_B] (6+N): the wheel's column of II-109.
void SpinColumn(const Eigen::Vector3d& a_B, const Eigen::MatrixXd& Jsigma, int n,
                Eigen::VectorXd* c) {
  c->setZero(6 + n);
  c->head<3>() = a_B;
  if (n > 0) c->tail(n).noalias() = Jsigma.transpose() * a_B;
}

// Motor torque after the torque limit and the speed limiter (the motor stops pushing the wheel
// beyond max_speed), and the net shaft torque with friction.
void CalcShaftTorque(const MomentumWheel& w, double command, WheelWork* ww) {
  double motor = command;
  if (w.max_torque > 0.0) motor = std::clamp(motor, -w.max_torque, w.max_torque);
  if (w.max_speed > 0.0 && std::abs(ww->speed) >= w.max_speed && motor * ww->speed > 0.0)
    motor = 0.0;
  ww->motor_torque = motor;
  const double friction = w.viscous_friction * ww->speed +
                          w.coulomb_friction * std::tanh(ww->speed / w.coulomb_speed);
  ww->shaft_torque = motor - friction;
}

// dJ/dt phi_dot of the elastic rotation Jacobian J(phi), phi = sigma xi (exact, dual numbers):
// the second-order part of b^_dot U that II-107 drops; kept so energy is conserved exactly.
Eigen::Vector3d CalcJacobianRateTerm(const Eigen::Vector3d& phi, const Eigen::Vector3d& phi_dot) {
  using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  kinematics::Vec3<Dual> phi_d;
  for (int i = 0; i < 3; ++i) {
    phi_d(i).value() = phi(i);
    phi_d(i).derivatives() = Eigen::Matrix<double, 1, 1>(phi_dot(i));
  }
  const kinematics::Mat3<Dual> J = kinematics::RotationVectorJacobian<Dual>(phi_d);
  Eigen::Matrix3d J_dot;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) J_dot(i, j) = J(i, j).derivatives()(0);
  return J_dot * phi_dot;
}

}  // namespace

void UpdateWheels(const Model& model, double t, const Eigen::VectorXd& y, Workspace* ws) {
  const int offset = model.aux_state_offset();
  for (int i = 0; i < model.num_wheels(); ++i) {
    const MomentumWheel& w = model.wheels()[i];
    WheelWork& ww = ws->wheels[i];
    const BodyWork& bw = ws->bodies[w.body];
    ww.angle = y(offset + w.aux_index);
    ww.speed = w.constant_speed ? w.speed0 : y(offset + w.aux_index + 1);
    kinematics::CalcPointPose(model.sensor(w.sensor).point, bw.xi, &ww.R_BS, &ww.rho_B,
                              &ww.Jsigma);
    ww.a_B = ww.R_BS * w.axis_S;
    const Eigen::Vector3d w_NB_B = bw.U.head<3>();
    ww.w_NS_B = w_NB_B;
    ww.a_dot_bdotU = 0.0;
    const int n = static_cast<int>(bw.xi.size());
    if (n > 0) {
      const Eigen::Vector3d w_BS_B = ww.Jsigma * bw.xi_dot;  // elastic rotation rate, II-76
      ww.w_NS_B += w_BS_B;
      const HingePoint& point = model.sensor(w.sensor).point;
      ww.a_dot_bdotU = ww.a_B.dot(w_NB_B.cross(w_BS_B) +     // II-107
                                  CalcJacobianRateTerm(point.sigma * bw.xi, point.sigma * bw.xi_dot));
    }
    if (w.constant_speed) {
      ww.motor_torque = ww.shaft_torque = 0.0;
    } else {
      double command = w.torque.Value(t);
      if (ws->control_commands.size() > 0) command += ws->control_commands(w.command_index);
      CalcShaftTorque(w, command, &ww);
    }
  }
}

void CalcWheelMassMatrix(const Model& model, int b, const Eigen::VectorXd& xi,
                         const Eigen::MatrixXd& m, Eigen::MatrixXd* m_eom) {
  *m_eom = m;
  const int n = static_cast<int>(xi.size());
  Eigen::Matrix3d R_BS;
  Eigen::Vector3d rho_B;
  Eigen::MatrixXd Jsigma;
  Eigen::VectorXd c;
  for (int i : model.wheels_on_body(b)) {
    const MomentumWheel& w = model.wheels()[i];
    if (w.constant_speed) continue;
    kinematics::CalcPointPose(model.sensor(w.sensor).point, xi, &R_BS, &rho_B, &Jsigma);
    SpinColumn(R_BS * w.axis_S, Jsigma, n, &c);
    m_eom->noalias() -= w.J_s * c * c.transpose();
  }
}

void AddWheelForces(const Model& model, Workspace* ws) {
  for (int i = 0; i < model.num_wheels(); ++i) {
    const MomentumWheel& w = model.wheels()[i];
    const WheelWork& ww = ws->wheels[i];
    BodyWork& bw = ws->bodies[w.body];
    const int n = static_cast<int>(bw.xi.size());
    // X = a T_s - J_s a a^T(b^_dot U) + J_s theta_dot w_s x a, along B; {G} -= b^^T X.
    Eigen::Vector3d X_B = w.J_s * ww.speed * ww.w_NS_B.cross(ww.a_B);
    if (!w.constant_speed) X_B += ww.a_B * (ww.shaft_torque - w.J_s * ww.a_dot_bdotU);
    bw.G.head<3>() -= X_B;
    if (n > 0) bw.G.tail(n).noalias() -= ww.Jsigma.transpose() * X_B;
    // Imbalance: force and torque at the point rotating with the rotor, perpendicular to a.
    if (w.static_imbalance == 0.0 && w.dynamic_imbalance == 0.0) continue;
    const Eigen::Vector3d e1_S = w.axis_S.unitOrthogonal();
    const Eigen::Vector3d e2_S = w.axis_S.cross(e1_S);
    const Eigen::Vector3d u_B =
        ww.R_BS * (std::cos(ww.angle) * e1_S + std::sin(ww.angle) * e2_S);
    const double speed2 = ww.speed * ww.speed;
    const Eigen::Vector3d f_B = w.static_imbalance * speed2 * u_B;
    const Eigen::Vector3d T_B = w.dynamic_imbalance * speed2 * u_B;
    AddPointForceAndTorque(model.sensor(w.sensor).point, ww.rho_B, ww.Jsigma, f_B, T_B, &bw);
  }
}

void CalcWheelRates(const Model& model, const Workspace& ws, Eigen::VectorXd* ydot) {
  const int offset = model.aux_state_offset();
  for (int i = 0; i < model.num_wheels(); ++i) {
    const MomentumWheel& w = model.wheels()[i];
    const WheelWork& ww = ws.wheels[i];
    (*ydot)(offset + w.aux_index) = ww.speed;
    if (w.constant_speed) continue;
    const BodyWork& bw = ws.bodies[w.body];
    // theta_ddot = T_s/J_s - a^T w_s_dot, w_s_dot = b^ U_dot + b^_dot U (II-108).
    double a_w_dot = ww.a_B.dot(bw.U_dot.head<3>()) + ww.a_dot_bdotU;
    const int n = static_cast<int>(bw.xi.size());
    if (n > 0) a_w_dot += ww.a_B.dot(ww.Jsigma * bw.U_dot.tail(n));
    (*ydot)(offset + w.aux_index + 1) = ww.shaft_torque / w.J_s - a_w_dot;
  }
}

void AddWheelMomentumAndEnergy(const Model& model, const Workspace& ws, Eigen::Vector3d* H_N,
                               double* kinetic) {
  for (int i = 0; i < model.num_wheels(); ++i) {
    const MomentumWheel& w = model.wheels()[i];
    const WheelWork& ww = ws.wheels[i];
    const double h_rel = w.J_s * ww.speed;
    *H_N += ws.bodies[w.body].R_NB * (h_rel * ww.a_B);  // a pure couple: no moment arm (D-9)
    *kinetic += h_rel * ww.a_B.dot(ww.w_NS_B) + 0.5 * h_rel * ww.speed;
  }
}

std::vector<std::string> WheelOutputColumns(const Model& model) {
  std::vector<std::string> names;
  for (const MomentumWheel& w : model.wheels()) {
    names.push_back("wheel." + w.name + ".torque");
    names.push_back("wheel." + w.name + ".momentum");
  }
  return names;
}

void CalcWheelOutputs(const Model& model, const Workspace& ws, Eigen::VectorXd* out) {
  out->resize(2 * model.num_wheels());
  for (int i = 0; i < model.num_wheels(); ++i) {
    const MomentumWheel& w = model.wheels()[i];
    const WheelWork& ww = ws.wheels[i];
    (*out)(2 * i) = ww.motor_torque;
    (*out)(2 * i + 1) = w.J_s * (ww.a_B.dot(ww.w_NS_B) + ww.speed);
  }
}

}  // namespace flexdyn::dynamics
