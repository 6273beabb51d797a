// Unit tests of core/kinematics/hinge_kinematics.{h,cc}: the hinge kinematic coefficients
// [b_p], [b_q] (CR-144020 eqs. II-81 to II-83) and their time derivatives (appendix C).
//
// Independent references (never the code under test):
//  - [b_p], [b_q]: two bodies are moved in the test by direct vector kinematics written here
//    (R_NB(t) = R_NB exp(Skew(w_B t)), p_NB(t) = p_NB + R_NB v_B t, xi(t) = xi + xi_dot t; point
//    triads R_BP = exp(Skew(sigma xi)) R_BP0 with Eigen's matrix exponential, rho = r + h xi, eqs.
//    II-75, II-76); the hinge coordinates are formed from the two point frames at t = +-dt
//    (Euler angles by CalcEulerAngles continued from the current angles, delta = R_NP^T p_PQ_N)
//    and differenced (central, Richardson-extrapolated). Quaternion hinges: Skew(w_PQ_Q) =
//    R_PQ^T dR_PQ/dt. The rates must equal b_p U_m + b_q U_n.
//  - [b_dot_p], [b_dot_q]: central (Richardson) differences of b along the motion given by the
//    rates passed in (theta + theta_dot t, delta + delta_dot t, q_PQ exp(w_PQ_Q t / 2),
//    xi + xi_dot t).
// All 12 Euler sequences, rigid and flexible bodies, the inertial frame on the p side (hinge 1).
// Each test prints its worst error so the margin to the tolerance is visible in the log.

#include "core/kinematics/hinge_kinematics.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <unsupported/Eigen/MatrixFunctions>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>

namespace flexdyn::kinematics {
namespace {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

// CR-144020 Table B-1: sequence -> axes of theta1, theta2, theta3 (transcribed, not SequenceAxes).
struct SequenceRow {
  EulerSequence sequence;
  const char* axes;
};
const SequenceRow kSequences[12] = {
    {EulerSequence::k123, "123"}, {EulerSequence::k121, "121"}, {EulerSequence::k131, "131"},
    {EulerSequence::k132, "132"}, {EulerSequence::k231, "231"}, {EulerSequence::k232, "232"},
    {EulerSequence::k212, "212"}, {EulerSequence::k213, "213"}, {EulerSequence::k312, "312"},
    {EulerSequence::k313, "313"}, {EulerSequence::k323, "323"}, {EulerSequence::k321, "321"},
};

Matrix3d Hat(const Vector3d& a) {
  Matrix3d S;
  S << 0, -a(2), a(1), a(2), 0, -a(0), -a(1), a(0), 0;
  return S;
}
Vector3d Vee(const Matrix3d& W) {
  return 0.5 * Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1));
}
Matrix3d Expm(const Vector3d& phi) { return Matrix3d(Hat(phi).exp()); }

// R_PQ = R_a1(theta1) R_a2(theta2) R_a3(theta3) (eq. B-6), right-handed, from Eigen::AngleAxisd.
Matrix3d ReferenceRotation(const SequenceRow& row, const Vector3d& theta) {
  Matrix3d R = Matrix3d::Identity();
  for (int i = 0; i < 3; ++i)
    R = R * Eigen::AngleAxisd(theta(i), Vector3d::Unit(row.axes[i] - '1')).toRotationMatrix();
  return R;
}

// Central difference with one Richardson step: error O(h^4).
MatrixXd Derivative(const std::function<MatrixXd(double)>& f, double h) {
  auto d = [&](double s) { return MatrixXd((f(s) - f(-s)) / (2.0 * s)); };
  return (4.0 * d(0.5 * h) - d(h)) / 3.0;
}

class Random {
 public:
  explicit Random(unsigned seed) : gen_(seed) {}
  double Uniform(double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(gen_); }
  MatrixXd Matrix(int rows, int cols, double scale) {
    MatrixXd m(rows, cols);
    for (int i = 0; i < m.size(); ++i) m(i) = Uniform(-scale, scale);
    return m;
  }
  Vector3d Vec(double scale) { return Matrix(3, 1, scale); }
  Matrix3d Rotation() {
    Vector3d axis = Vec(1.0);
    while (axis.norm() < 1e-3) axis = Vec(1.0);
    return Eigen::AngleAxisd(Uniform(-M_PI, M_PI), axis.normalized()).toRotationMatrix();
  }
  // Euler angles with theta2 at least `margin` from the sequence singularity.
  Vector3d Angles(const SequenceRow& row, double margin) {
    const bool symmetric = row.axes[0] == row.axes[2];
    for (;;) {
      const Vector3d theta(Uniform(-M_PI, M_PI), Uniform(-M_PI, M_PI), Uniform(-M_PI, M_PI));
      const double measure =
          symmetric ? std::abs(std::sin(theta(1))) : std::abs(std::cos(theta(1)));
      if (measure >= margin) return theta;
    }
  }

 private:
  std::mt19937 gen_;
};

// Rigid body: 0 modes; inertial frame: body = -1, 0 modes.
struct BodyConfig {
  const char* name;
  int modes_m;  ///< -1 = inertial frame on the p side
  int modes_n;
};
const BodyConfig kConfigs[] = {
    {"rigid-rigid", 0, 0},   {"flex-flex", 2, 3},      {"flex-rigid", 3, 0},
    {"rigid-flex", 0, 2},    {"inertial-rigid", -1, 0}, {"inertial-flex", -1, 3},
};

HingePoint RandomPoint(int body, int modes, Random* rng) {
  HingePoint p;
  p.body = body;
  p.r_B = rng->Vec(1.0);
  p.R_BP0 = rng->Rotation();
  p.h = rng->Matrix(3, modes, 0.5);
  p.sigma = rng->Matrix(3, modes, 0.8);
  return p;
}

// A body (or the inertial frame) and its motion, written independently of the code under test.
struct Side {
  bool inertial = false;
  Matrix3d R_NB = Matrix3d::Identity();
  Vector3d p_NB = Vector3d::Zero();
  VectorXd xi;  ///< (N)
  VectorXd U;   ///< (6+N) [w_NB_B, v_NB_B, xi_dot]; empty for the inertial frame
};

// Point triad and position on its body at deformation xi (II-75, II-76).
void ReferencePointOnBody(const HingePoint& point, const VectorXd& xi, Matrix3d* R_BP,
                          Vector3d* rho) {
  if (xi.size() == 0) {
    *R_BP = point.R_BP0;
    *rho = point.r_B;
    return;
  }
  *R_BP = Expm(point.sigma * xi) * point.R_BP0;
  *rho = point.r_B + point.h * xi;
}

// Pose in N of a point triad at time t along the side's motion.
void ReferencePointInN(const HingePoint& point, const Side& side, double t, Matrix3d* R_NP,
                       Vector3d* p_NP) {
  if (side.inertial) {
    *R_NP = point.R_BP0;
    *p_NP = point.r_B;
    return;
  }
  const int n = static_cast<int>(side.xi.size());
  const VectorXd xi = side.xi + t * side.U.tail(n);
  Matrix3d R_BP;
  Vector3d rho;
  ReferencePointOnBody(point, xi, &R_BP, &rho);
  const Matrix3d R_NB = side.R_NB * Expm(t * side.U.head<3>());
  const Vector3d p_NB = side.p_NB + t * side.R_NB * side.U.segment<3>(3);
  *R_NP = R_NB * R_BP;
  *p_NP = p_NB + R_NB * rho;
}

// Relative pose of the hinge at time t.
void ReferenceHinge(const Hinge& hinge, const Side& m, const Side& n, double t, Matrix3d* R_PQ,
                    Vector3d* delta) {
  Matrix3d R_NP, R_NQ;
  Vector3d p_NP, p_NQ;
  ReferencePointInN(hinge.p, m, t, &R_NP, &p_NP);
  ReferencePointInN(hinge.q, n, t, &R_NQ, &p_NQ);
  *R_PQ = R_NP.transpose() * R_NQ;
  *delta = R_NP.transpose() * (p_NQ - p_NP);
}

// Random hinge and bodies with the hinge at R_PQ0, delta0: body m is placed at random and body n
// is placed so that its q triad sits at the given relative pose.
void MakeScenario(const BodyConfig& config, const Matrix3d& R_PQ0, const Vector3d& delta0,
                  Random* rng, Hinge* hinge, Side* m, Side* n) {
  const bool inertial = config.modes_m < 0;
  const int nm = inertial ? 0 : config.modes_m;
  const int nn = config.modes_n;
  hinge->p = RandomPoint(inertial ? -1 : 0, nm, rng);
  hinge->q = RandomPoint(1, nn, rng);
  m->inertial = inertial;
  m->xi = rng->Matrix(nm, 1, 0.5);
  if (!inertial) {
    m->R_NB = rng->Rotation();
    m->p_NB = rng->Vec(2.0);
    m->U = rng->Matrix(6 + nm, 1, 1.0);
  }
  n->xi = rng->Matrix(nn, 1, 0.5);
  n->U = rng->Matrix(6 + nn, 1, 1.0);
  Matrix3d R_NP, R_BQ;
  Vector3d p_NP, rho_q;
  ReferencePointInN(hinge->p, *m, 0.0, &R_NP, &p_NP);
  ReferencePointOnBody(hinge->q, n->xi, &R_BQ, &rho_q);
  const Matrix3d R_NQ = R_NP * R_PQ0;
  n->R_NB = R_NQ * R_BQ.transpose();
  n->p_NB = p_NP + R_NP * delta0 - n->R_NB * rho_q;
}

VectorXd RatesFromCoefficients(const HingeCoefficients& b, const Side& m, const Side& n) {
  VectorXd rate = b.b_q * n.U;
  if (!m.inertial) rate += b.b_p * m.U;
  return rate;
}

constexpr double kStep = 5e-4;  // Richardson base step, s (FD error ~ h^4, ~6e-12 here)

// [b_p], [b_q] of Euler hinges reproduce the central-difference rates of the Euler angles and of
// delta formed from two independently moved bodies.
TEST(HingeCoefficientsTest, EulerRatesMatchFiniteDifferencesOfMovedBodies) {
  Random rng(20240611);
  double worst_rot = 0, worst_trans = 0, worst_setup = 0;
  int cases = 0;
  for (const SequenceRow& row : kSequences) {
    for (const BodyConfig& config : kConfigs) {
      for (int trial = 0; trial < 4; ++trial) {
        SCOPED_TRACE(std::string(row.axes) + " " + config.name + " trial " +
                     std::to_string(trial));
        Hinge hinge;
        hinge.sequence = row.sequence;
        const Vector3d theta0 = rng.Angles(row, 0.3);
        const Vector3d delta0 = rng.Vec(1.0);
        Side m, n;
        MakeScenario(config, ReferenceRotation(row, theta0), delta0, &rng, &hinge, &m, &n);
        Matrix3d R_PQ;
        Vector3d delta;
        ReferenceHinge(hinge, m, n, 0.0, &R_PQ, &delta);
        const Vector3d theta_back = CalcEulerAngles(row.sequence, R_PQ, theta0);
        const double setup =
            std::max((theta_back - theta0).norm(), (delta - delta0).norm());
        ASSERT_LT(setup, 1e-12);
        worst_setup = std::max(worst_setup, setup);

        HingeCoordinates coords;
        coords.theta = theta0;
        coords.delta = delta0;
        HingeCoefficients b;
        CalcHingeCoefficients(hinge, coords, HingeRates{}, m.xi, VectorXd(), n.xi, VectorXd(),
                              false, &b);
        ASSERT_EQ(b.b_p.rows(), 6);
        ASSERT_EQ(b.b_q.rows(), 6);
        ASSERT_EQ(b.b_p.cols(), 6 + m.xi.size());
        ASSERT_EQ(b.b_q.cols(), 6 + n.xi.size());
        if (m.inertial) {
          EXPECT_EQ(b.b_p.norm(), 0.0);
        }
        const VectorXd predicted = RatesFromCoefficients(b, m, n);

        const MatrixXd beta_dot = Derivative(
            [&](double t) {
              Matrix3d R;
              Vector3d d;
              ReferenceHinge(hinge, m, n, t, &R, &d);
              VectorXd beta(6);
              beta << CalcEulerAngles(row.sequence, R, theta0), d;
              return MatrixXd(beta);
            },
            kStep);
        const double scale = std::max(1.0, predicted.norm());
        const double e_rot = (beta_dot.col(0).head(3) - predicted.head(3)).norm() / scale;
        const double e_trans = (beta_dot.col(0).tail(3) - predicted.tail(3)).norm() / scale;
        EXPECT_LT(e_rot, 1e-9) << "FD " << beta_dot.transpose() << "\nb U "
                               << predicted.transpose();
        EXPECT_LT(e_trans, 1e-9) << "FD " << beta_dot.transpose() << "\nb U "
                                 << predicted.transpose();
        worst_rot = std::max(worst_rot, e_rot);
        worst_trans = std::max(worst_trans, e_trans);
        ++cases;
      }
    }
  }
  std::printf("[worst] Euler hinges (%d cases), b U vs FD of moved bodies: theta_dot %.2e, "
              "delta_dot %.2e (setup %.2e)\n", cases, worst_rot, worst_trans, worst_setup);
}

// Quaternion hinges: the rotational rows give w_PQ_Q with Skew(w_PQ_Q) = R_PQ^T dR_PQ/dt.
TEST(HingeCoefficientsTest, QuaternionRatesMatchFiniteDifferencesOfMovedBodies) {
  Random rng(777);
  double worst_rot = 0, worst_trans = 0, worst_skew = 0;
  for (const BodyConfig& config : kConfigs) {
    for (int trial = 0; trial < 12; ++trial) {
      SCOPED_TRACE(std::string(config.name) + " trial " + std::to_string(trial));
      Hinge hinge;
      hinge.quaternion = true;
      hinge.sequence = kSequences[trial].sequence;  // must not matter
      const Matrix3d R_PQ0 = rng.Rotation();
      const Vector3d delta0 = rng.Vec(1.0);
      Side m, n;
      MakeScenario(config, R_PQ0, delta0, &rng, &hinge, &m, &n);
      HingeCoordinates coords;
      coords.q_PQ = Eigen::Quaterniond(R_PQ0);
      if (trial % 2) coords.q_PQ.coeffs() *= -1.0;  // both signs describe R_PQ0
      coords.theta = rng.Vec(3.0);                 // ignored by quaternion hinges
      coords.delta = delta0;
      EXPECT_LT((CalcHingeRotation(hinge, coords) - R_PQ0).norm(), 1e-14);
      HingeCoefficients b;
      CalcHingeCoefficients(hinge, coords, HingeRates{}, m.xi, VectorXd(), n.xi, VectorXd(),
                            false, &b);
      if (m.inertial) {
        EXPECT_EQ(b.b_p.norm(), 0.0);
      }
      const VectorXd predicted = RatesFromCoefficients(b, m, n);
      const MatrixXd R_dot = Derivative(
          [&](double t) {
            Matrix3d R;
            Vector3d d;
            ReferenceHinge(hinge, m, n, t, &R, &d);
            return MatrixXd(R);
          },
          kStep);
      const MatrixXd delta_dot = Derivative(
          [&](double t) {
            Matrix3d R;
            Vector3d d;
            ReferenceHinge(hinge, m, n, t, &R, &d);
            return MatrixXd(d);
          },
          kStep);
      const Matrix3d W = R_PQ0.transpose() * R_dot;
      const double scale = std::max(1.0, predicted.norm());
      const double e_skew = (W + W.transpose()).norm() / scale;
      const double e_rot = (Vee(W) - predicted.head(3)).norm() / scale;
      const double e_trans = (delta_dot.col(0) - predicted.tail(3)).norm() / scale;
      EXPECT_LT(e_skew, 1e-9);
      EXPECT_LT(e_rot, 1e-9) << "FD " << Vee(W).transpose() << "\nb U " << predicted.transpose();
      EXPECT_LT(e_trans, 1e-9);
      worst_rot = std::max(worst_rot, e_rot);
      worst_trans = std::max(worst_trans, e_trans);
      worst_skew = std::max(worst_skew, e_skew);
    }
  }
  std::printf("[worst] quaternion hinges, b U vs FD of moved bodies: w_PQ_Q %.2e, delta_dot %.2e "
              "(R^T dR/dt symmetric part %.2e)\n", worst_rot, worst_trans, worst_skew);
}

// One random hinge state with rates, for the b_dot test.
struct MotionCase {
  Hinge hinge;
  HingeCoordinates coords;
  HingeRates rates;
  VectorXd xi_p, xi_dot_p, xi_q, xi_dot_q;
};

MotionCase RandomMotion(const SequenceRow& row, const BodyConfig& config, bool quaternion,
                        Random* rng) {
  MotionCase c;
  const bool inertial = config.modes_m < 0;
  const int nm = inertial ? 0 : config.modes_m;
  c.hinge.sequence = row.sequence;
  c.hinge.quaternion = quaternion;
  c.hinge.p = RandomPoint(inertial ? -1 : 0, nm, rng);
  c.hinge.q = RandomPoint(1, config.modes_n, rng);
  c.coords.theta = rng->Angles(row, 0.3);
  c.coords.q_PQ = Eigen::Quaterniond(rng->Rotation());
  c.coords.delta = rng->Vec(1.0);
  c.rates.rot = rng->Vec(1.0);
  c.rates.delta_dot = rng->Vec(1.0);
  c.xi_p = rng->Matrix(nm, 1, 0.5);
  c.xi_dot_p = rng->Matrix(nm, 1, 1.0);
  c.xi_q = rng->Matrix(config.modes_n, 1, 0.5);
  c.xi_dot_q = rng->Matrix(config.modes_n, 1, 1.0);
  return c;
}

// b at time t along the motion: every position quantity advanced with the rates passed in.
HingeCoefficients CoefficientsAlongMotion(const MotionCase& c, double t) {
  HingeCoordinates at = c.coords;
  at.theta = c.coords.theta + t * c.rates.rot;
  at.delta = c.coords.delta + t * c.rates.delta_dot;
  const Vector3d w = c.rates.rot;  // w_PQ_Q: R_PQ(t) = R_PQ exp(Skew(w t))
  at.q_PQ = c.coords.q_PQ * Eigen::Quaterniond(Eigen::AngleAxisd(w.norm() * t, w.normalized()));
  HingeCoefficients b;
  CalcHingeCoefficients(c.hinge, at, c.rates, c.xi_p + t * c.xi_dot_p, VectorXd(),
                        c.xi_q + t * c.xi_dot_q, VectorXd(), false, &b);
  return b;
}

// [b_dot_p], [b_dot_q] against central differences of b along the motion.
TEST(HingeCoefficientsTest, CoefficientRatesMatchFiniteDifferences) {
  Random rng(4242);
  double worst_p = 0, worst_q = 0, worst_value = 0;
  int cases = 0;
  for (bool quaternion : {false, true}) {
    for (const SequenceRow& row : kSequences) {
      for (const BodyConfig& config : kConfigs) {
        for (int trial = 0; trial < 2; ++trial) {
          SCOPED_TRACE(std::string(quaternion ? "quaternion " : "euler ") + row.axes + " " +
                       config.name + " trial " + std::to_string(trial));
          const MotionCase c = RandomMotion(row, config, quaternion, &rng);
          HingeCoefficients with, without;
          CalcHingeCoefficients(c.hinge, c.coords, c.rates, c.xi_p, c.xi_dot_p, c.xi_q,
                                c.xi_dot_q, true, &with);
          CalcHingeCoefficients(c.hinge, c.coords, c.rates, c.xi_p, VectorXd(), c.xi_q,
                                VectorXd(), false, &without);
          ASSERT_EQ(with.b_dot_p.rows(), 6);
          ASSERT_EQ(with.b_dot_p.cols(), with.b_p.cols());
          ASSERT_EQ(with.b_dot_q.cols(), with.b_q.cols());
          const double e_value = std::max((with.b_p - without.b_p).norm(),
                                          (with.b_q - without.b_q).norm());
          EXPECT_LT(e_value, 1e-13);
          worst_value = std::max(worst_value, e_value);
          const MatrixXd fd_p =
              Derivative([&](double t) { return CoefficientsAlongMotion(c, t).b_p; }, kStep);
          const MatrixXd fd_q =
              Derivative([&](double t) { return CoefficientsAlongMotion(c, t).b_q; }, kStep);
          const double scale_p = std::max(1.0, fd_p.norm());
          const double scale_q = std::max(1.0, fd_q.norm());
          const double e_p = (fd_p - with.b_dot_p).norm() / scale_p;
          const double e_q = (fd_q - with.b_dot_q).norm() / scale_q;
          EXPECT_LT(e_p, 1e-8) << "FD\n" << fd_p << "\nb_dot_p\n" << with.b_dot_p;
          EXPECT_LT(e_q, 1e-8) << "FD\n" << fd_q << "\nb_dot_q\n" << with.b_dot_q;
          if (config.modes_m < 0) {
            EXPECT_EQ(with.b_dot_p.norm(), 0.0);
          }
          worst_p = std::max(worst_p, e_p);
          worst_q = std::max(worst_q, e_q);
          ++cases;
        }
      }
    }
  }
  std::printf("[worst] b_dot vs FD of b along the motion (%d cases): b_dot_p %.2e, b_dot_q %.2e "
              "(b with/without derivatives %.2e)\n", cases, worst_p, worst_q, worst_value);
}

// CalcRigidHingeVelocityProduct against [b_dot_p] U_p + [b_dot_q] U_q from the matrices (which
// the test above checks against finite differences of b), for rigid bodies and the inertial frame.
TEST(HingeCoefficientsTest, RigidVelocityProductMatchesCoefficientRates) {
  Random rng(777);
  double worst = 0;
  int cases = 0;
  for (bool quaternion : {false, true}) {
    for (const SequenceRow& row : kSequences) {
      for (const BodyConfig& config : kConfigs) {
        if (config.modes_m > 0 || config.modes_n > 0) continue;  // rigid pairs only
        for (int trial = 0; trial < 3; ++trial) {
          SCOPED_TRACE(std::string(quaternion ? "quaternion " : "euler ") + row.axes + " " +
                       config.name + " trial " + std::to_string(trial));
          const MotionCase c = RandomMotion(row, config, quaternion, &rng);
          HingeCoefficients b;
          CalcHingeCoefficients(c.hinge, c.coords, c.rates, c.xi_p, c.xi_dot_p, c.xi_q,
                                c.xi_dot_q, true, &b);
          const VectorXd U_p = rng.Matrix(6, 1, 1.0);
          const VectorXd U_q = rng.Matrix(6, 1, 1.0);
          VectorXd expected = b.b_dot_q * U_q;
          if (config.modes_m >= 0) expected += b.b_dot_p * U_p;
          HingeRotationTerms rotation;
          CalcHingeRotationTerms(c.hinge, c.coords, &rotation);
          const VectorXd product = CalcRigidHingeVelocityProduct(
              c.hinge, rotation, c.rates, config.modes_m >= 0 ? &U_p : nullptr, U_q);
          const double e = (product - expected).norm() / std::max(1.0, expected.norm());
          EXPECT_LT(e, 1e-13) << "matrices " << expected.transpose() << "\nvector "
                              << product.transpose();
          worst = std::max(worst, e);
          ++cases;
        }
      }
    }
  }
  std::printf("[worst] rigid velocity product vs b_dot U (%d cases): %.2e\n", cases, worst);
}

// CalcPointPose: triad, position and elastic rate matrix of a point against the reference
// exp(Skew(sigma xi)) R_BP0, r + h xi and Skew(w_BP_B) = dR_BP/dt R_BP^T along xi + xi_dot t.
TEST(PointPoseTest, MatchesMatrixExponentialAndItsRate) {
  Random rng(99);
  double worst_pose = 0, worst_rate = 0;
  for (int modes : {0, 1, 4}) {
    for (int trial = 0; trial < 10; ++trial) {
      const HingePoint point = RandomPoint(0, modes, &rng);
      const VectorXd xi = rng.Matrix(modes, 1, trial < 2 ? 1e-7 : 0.6);
      const VectorXd xi_dot = rng.Matrix(modes, 1, 1.0);
      Matrix3d R_BP, R_ref;
      Vector3d rho, rho_ref;
      MatrixXd Jsigma;
      CalcPointPose(point, xi, &R_BP, &rho, &Jsigma);
      ReferencePointOnBody(point, xi, &R_ref, &rho_ref);
      ASSERT_EQ(Jsigma.rows(), 3);
      ASSERT_EQ(Jsigma.cols(), modes);
      const double e_pose = std::max((R_BP - R_ref).norm(), (rho - rho_ref).norm());
      EXPECT_LT(e_pose, 1e-14);
      worst_pose = std::max(worst_pose, e_pose);
      if (modes == 0) continue;
      const MatrixXd R_dot = Derivative(
          [&](double t) {
            Matrix3d R;
            Vector3d r;
            ReferencePointOnBody(point, xi + t * xi_dot, &R, &r);
            return MatrixXd(R);
          },
          kStep);
      const Vector3d w_fd = Vee(R_dot * R_ref.transpose());
      const double e_rate = (Jsigma * xi_dot - w_fd).norm() / std::max(1.0, w_fd.norm());
      EXPECT_LT(e_rate, 1e-9);
      worst_rate = std::max(worst_rate, e_rate);
    }
  }
  std::printf("[worst] point pose vs exp(Skew(sigma xi)) R_BP0: %.2e; J sigma xi_dot vs FD %.2e\n",
              worst_pose, worst_rate);
}

}  // namespace
}  // namespace flexdyn::kinematics
