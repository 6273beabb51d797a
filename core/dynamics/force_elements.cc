#include "core/dynamics/force_elements.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/dynamics/applied_forces.h"
#include "core/kinematics/hinge_kinematics.h"
#include "core/kinematics/rotation.h"
#include "core/kinematics/sensor_kinematics.h"

namespace flexdyn::dynamics {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// A point of a force element during an evaluation, along N.
struct PointMotion {
  Eigen::Matrix3d R_NP = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_N = Eigen::Vector3d::Zero();  // m, from No
  Eigen::Vector3d v_N = Eigen::Vector3d::Zero();  // m/s
  Eigen::Vector3d w_N = Eigen::Vector3d::Zero();  // rad/s
};

PointMotion CalcPointMotion(const HingePoint& point, const Workspace& ws) {
  PointMotion m;
  if (point.body < 0) {  // on the inertial frame: B = N
    m.R_NP = point.R_BP0;
    m.p_N = point.r_B;
    return m;
  }
  const BodyWork& bw = ws.bodies[point.body];
  kinematics::SensorState s;
  kinematics::CalcSensorState(point, bw.R_NB, bw.p_NB_N, bw.xi, bw.U, &s);
  m.R_NP = s.R_NS;
  m.p_N = s.p_NS_N;
  m.v_N = s.v_NS_N;
  m.w_N = s.R_NS * s.w_NS_S;
  return m;
}

// Adds a force F_N (N, at the point) and a torque T_N (N m), along N, to the point's body.
void AddPointLoad(const HingePoint& point, const Eigen::Vector3d& F_N, const Eigen::Vector3d& T_N,
                  Workspace* ws) {
  if (point.body < 0) return;
  BodyWork& bw = ws->bodies[point.body];
  Eigen::Matrix3d R_BP;
  Eigen::Vector3d rho_B;
  Eigen::MatrixXd Jsigma;
  kinematics::CalcPointPose(point, bw.xi, &R_BP, &rho_B, &Jsigma);
  AddPointForceAndTorque(point, rho_B, Jsigma, bw.R_NB.transpose() * F_N,
                         bw.R_NB.transpose() * T_N, &bw);
}

// Rotation vector phi of R (R = exp(Skew(phi))), |phi| <= pi.
Eigen::Vector3d RotationVector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

// Integral of max(f, 0) over [a, b] (a <= b) for f linear from fa to fb.
double PositivePartIntegral(double fa, double fb, double a, double b) {
  if (fa >= 0.0 && fb >= 0.0) return 0.5 * (fa + fb) * (b - a);
  if (fa <= 0.0 && fb <= 0.0) return 0.0;
  const double fp = std::max(fa, fb);
  return 0.5 * fp * fp / (std::abs(fa) + std::abs(fb)) * (b - a);
}

// Integral of max(T_el, 0) from the free length to l: exact for the piecewise-linear tension
// (linear law or table, linear beyond the table's ends).
double TensionOnlyPotential(const ForceElement& e, double l) {
  const double l0 = e.law.neutral;
  const double lo = std::min(l0, l), hi = std::max(l0, l);
  std::vector<double> knots = {lo};
  for (double x : e.law.table_x)
    if (x > lo && x < hi) knots.push_back(x);
  knots.push_back(hi);
  double sum = 0.0;
  for (size_t i = 1; i < knots.size(); ++i)
    sum += PositivePartIntegral(CalcSpringElasticTension(e, knots[i - 1]),
                                CalcSpringElasticTension(e, knots[i]), knots[i - 1], knots[i]);
  return l >= l0 ? sum : -sum;
}

void AddSpringForces(const ForceElement& e, Workspace* ws) {
  const ForceElementState s = CalcForceElementState(e, *ws);
  const double T = s.tension;
  if (!(s.length > 1e-12) || T == 0.0) return;
  const Eigen::Vector3d u_N = (s.p_NB_N - s.p_NA_N) / s.length;
  AddPointLoad(e.to, -T * u_N, Eigen::Vector3d::Zero(), ws);
  AddPointLoad(e.from, T * u_N, Eigen::Vector3d::Zero(), ws);
}

// e = [phi; d_A] and v = [w_AB_A; d_A_dot] of a bushing (force_elements.h).
void CalcBushingDisplacement(const PointMotion& a, const PointMotion& b, Vector6d* e, Vector6d* v,
                             Eigen::Matrix3d* R_NA) {
  *R_NA = a.R_NP;
  const Eigen::Matrix3d R_AN = a.R_NP.transpose();
  const Eigen::Vector3d d_A = R_AN * (b.p_N - a.p_N);
  e->head<3>() = RotationVector(R_AN * b.R_NP);
  e->tail<3>() = d_A;
  if (v != nullptr) {
    v->head<3>() = R_AN * (b.w_N - a.w_N);
    v->tail<3>() = R_AN * (b.v_N - a.v_N) - (R_AN * a.w_N).cross(d_A);
  }
}

void AddBushingForces(const ForceElement& el, Workspace* ws) {
  const PointMotion a = CalcPointMotion(el.from, *ws);
  const PointMotion b = CalcPointMotion(el.to, *ws);
  Vector6d e, v;
  Eigen::Matrix3d R_NA;
  CalcBushingDisplacement(a, b, &e, &v, &R_NA);
  const Vector6d g = el.K * e;
  const Vector6d cv = el.C * v;
  const Eigen::Matrix3d J = kinematics::RotationVectorJacobian<double>(e.head<3>());
  const Eigen::Vector3d m_A = J.transpose().partialPivLu().solve(g.head<3>()) + cv.head<3>();
  const Eigen::Vector3d f_A = g.tail<3>() + cv.tail<3>();
  const Eigen::Vector3d d_A = e.tail<3>();
  AddPointLoad(el.to, -R_NA * f_A, -R_NA * m_A, ws);
  AddPointLoad(el.from, R_NA * f_A, R_NA * (m_A + d_A.cross(f_A)), ws);
}

// K and C of a quaternion hinge's rotational spring (diagonal, from theta1..3); false if none.
bool QuaternionSpring(const Hinge& hinge, Eigen::Vector3d* k, Eigen::Vector3d* c) {
  if (!hinge.quaternion) return false;
  bool any = false;
  for (int i = 0; i < 3; ++i) {
    const SpringLaw& s = hinge.coords[i].spring;
    (*k)(i) = s.present ? s.stiffness : 0.0;
    (*c)(i) = s.present ? s.damping : 0.0;
    any = any || s.present;
  }
  return any;
}

void AddQuaternionHingeSprings(const Model& model, Workspace* ws) {
  for (int h = 0; h < model.num_hinges(); ++h) {
    const Hinge& hinge = model.hinge(h);
    Eigen::Vector3d k, c;
    if (!QuaternionSpring(hinge, &k, &c)) continue;
    const HingeWork& hw = ws->hinges[h];
    const Eigen::Vector3d phi = RotationVector(hw.R_PQ);
    const Eigen::Vector3d w_PQ_Q = hw.beta_dot.head<3>();
    const Eigen::Matrix3d J = kinematics::RotationVectorJacobian<double>(phi);
    const Eigen::Vector3d tau_Q =
        -J.partialPivLu().solve(k.cwiseProduct(phi)) - c.cwiseProduct(w_PQ_Q);
    // Virtual power tau . w_PQ_Q = tau . (b_p U_m + b_q U_n)_rot.
    if (hinge.p.body >= 0)
      ws->bodies[hinge.p.body].G += hw.coeff.b_p.topRows<3>().transpose() * tau_Q;
    ws->bodies[hinge.q.body].G += hw.coeff.b_q.topRows<3>().transpose() * tau_Q;
  }
}

}  // namespace

ForceElementState CalcForceElementState(const ForceElement& e, const Workspace& ws) {
  const PointMotion a = CalcPointMotion(e.from, ws);
  const PointMotion b = CalcPointMotion(e.to, ws);
  ForceElementState s;
  s.R_NA = a.R_NP;
  s.R_NB = b.R_NP;
  s.p_NA_N = a.p_N;
  s.p_NB_N = b.p_N;
  const Eigen::Vector3d d_N = b.p_N - a.p_N;
  s.length = d_N.norm();
  if (!(s.length > 1e-12)) return s;  // coincident points: no direction (docs/model-format.md)
  s.length_rate = (d_N / s.length).dot(b.v_N - a.v_N);
  if (e.type != ForceElementSpec::Type::kSpring) return s;
  s.tension = CalcSpringElasticTension(e, s.length) + e.law.damping * s.length_rate;
  if (e.tension_only) s.tension = std::max(s.tension, 0.0);
  return s;
}

double CalcSpringElasticTension(const ForceElement& element, double l) {
  return -element.law.Force(l, 0.0) + element.preload;
}

double CalcSpringPotential(const ForceElement& element, double l) {
  if (element.tension_only) return TensionOnlyPotential(element, l);
  return element.law.Energy(l) + element.preload * (l - element.law.neutral);
}

void AddForceElementForces(const Model& model, Workspace* ws) {
  for (const ForceElement& e : model.force_elements()) {
    if (e.type == ForceElementSpec::Type::kSpring) {
      AddSpringForces(e, ws);
    } else {
      AddBushingForces(e, ws);
    }
  }
  AddQuaternionHingeSprings(model, ws);
}

double CalcForceElementPotential(const Model& model, const Workspace& ws) {
  double V = 0.0;
  for (const ForceElement& e : model.force_elements()) {
    const PointMotion a = CalcPointMotion(e.from, ws);
    const PointMotion b = CalcPointMotion(e.to, ws);
    if (e.type == ForceElementSpec::Type::kSpring) {
      V += CalcSpringPotential(e, (b.p_N - a.p_N).norm());
    } else {
      Vector6d d;
      Eigen::Matrix3d R_NA;
      CalcBushingDisplacement(a, b, &d, nullptr, &R_NA);
      V += 0.5 * d.dot(e.K * d);
    }
  }
  for (int h = 0; h < model.num_hinges(); ++h) {
    Eigen::Vector3d k, c;
    if (!QuaternionSpring(model.hinge(h), &k, &c)) continue;
    const Eigen::Vector3d phi = RotationVector(ws.hinges[h].R_PQ);
    V += 0.5 * phi.dot(k.cwiseProduct(phi));
  }
  return V;
}

}  // namespace flexdyn::dynamics
