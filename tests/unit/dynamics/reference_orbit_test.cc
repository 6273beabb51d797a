// Tests of core/dynamics/reference_orbit.cc. References: the two-body integrals (vis-viva energy,
// angular momentum sqrt(mu a (1 - e^2)), the conic equation r = p / (1 + e cos nu)), the circular
// orbit's closed form, and an independent RK4 integration of r'' = -mu r / |r|^3.
#include "core/dynamics/reference_orbit.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace flexdyn {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kMu = 3.986004418e14;

Environment KeplerianEnvironment(double a, double e, double true_anomaly0) {
  Environment env;
  env.central_body = true;
  env.mu = kMu;
  env.semi_major_axis = a;
  env.eccentricity = e;
  env.inclination = 0.7;
  env.raan = -0.4;
  env.arg_periapsis = 1.1;
  env.mean_anomaly0 = dynamics::MeanAnomalyFromTrue(true_anomaly0, e);
  env.mean_motion = std::sqrt(kMu / (a * a * a));
  return env;
}

TEST(ReferenceOrbit, KeplerEquationSolvedToRoundOff) {
  for (double e : {0.0, 0.01, 0.3, 0.7, 0.95, 0.999}) {
    for (double M = -7.0; M <= 7.0; M += 0.01) {
      const double E = dynamics::SolveKeplerEquation(M, e);
      EXPECT_NEAR(std::remainder(E - e * std::sin(E) - M, 2.0 * M_PI), 0.0, 1e-14)
          << "e = " << e << ", M = " << M;
    }
  }
}

TEST(ReferenceOrbit, EllipseSatisfiesTheTwoBodyIntegrals) {
  const double a = 9.0e6, e = 0.25, nu0 = 0.8;
  const Environment env = KeplerianEnvironment(a, e, nu0);
  const double p = a * (1.0 - e * e);
  const double period = 2.0 * M_PI / env.mean_motion;
  const dynamics::OrbitState o0 = dynamics::CalcReferenceOrbit(env, 0.0);
  EXPECT_NEAR(o0.true_anomaly, nu0, 1e-14);
  for (double t : {0.0, 500.0, 2345.0, 0.5 * period, 7000.0}) {
    const dynamics::OrbitState o = dynamics::CalcReferenceOrbit(env, t);
    const double r = o.r_N.norm();
    EXPECT_NEAR(r, p / (1.0 + e * std::cos(o.true_anomaly)), 1e-8 * r);
    EXPECT_NEAR(o.v_N.squaredNorm(), kMu * (2.0 / r - 1.0 / a), 1e-12 * o.v_N.squaredNorm());
    const Vector3d h = o.r_N.cross(o.v_N);
    EXPECT_NEAR(h.norm(), std::sqrt(kMu * p), 1e-12 * h.norm());
    // The orbit normal is fixed by inclination and raan: W = R_z(raan) R_x(i) z.
    const Vector3d W(std::sin(env.raan) * std::sin(env.inclination),
                     -std::cos(env.raan) * std::sin(env.inclination), std::cos(env.inclination));
    EXPECT_LT((h.normalized() - W).norm(), 1e-14);
    // Velocity is the time derivative of the position (central difference, O(h^2)).
    const double dt = 0.01;
    const Vector3d dr =
        (dynamics::CalcReferenceOrbit(env, t + dt).r_N - dynamics::CalcReferenceOrbit(env, t - dt).r_N) /
        (2 * dt);
    EXPECT_LT((dr - o.v_N).norm(), 1e-7 * o.v_N.norm());
    // LVLH: orthonormal, right-handed, z to nadir, y along -h.
    EXPECT_LT((o.R_NL.transpose() * o.R_NL - Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_NEAR(o.R_NL.determinant(), 1.0, 1e-14);
    EXPECT_LT((o.R_NL.col(2) + o.r_N.normalized()).norm(), 1e-14);
    EXPECT_LT((o.R_NL.col(1) + h.normalized()).norm(), 1e-14);
    EXPECT_GT(o.R_NL.col(0).dot(o.v_N), 0.0);
    // Periodic.
    EXPECT_LT((dynamics::CalcReferenceOrbit(env, t + period).r_N - o.r_N).norm(), 1e-6);
  }
}

TEST(ReferenceOrbit, MatchesAnIndependentIntegrationOfTheTwoBodyProblem) {
  const Environment env = KeplerianEnvironment(8.0e6, 0.4, -2.0);
  const dynamics::OrbitState o0 = dynamics::CalcReferenceOrbit(env, 0.0);
  // Classical RK4 on x = [r; v], 0.25 s steps over 4000 s (error ~1e-6 m at this step).
  auto f = [](const Eigen::Matrix<double, 6, 1>& x) {
    Eigen::Matrix<double, 6, 1> d;
    const double r = x.head<3>().norm();
    d << x.tail<3>(), -kMu / (r * r * r) * x.head<3>();
    return d;
  };
  Eigen::Matrix<double, 6, 1> x;
  x << o0.r_N, o0.v_N;
  const double h = 0.25;
  for (int k = 0; k < 16000; ++k) {
    const auto k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2), k4 = f(x + h * k3);
    x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  const dynamics::OrbitState o = dynamics::CalcReferenceOrbit(env, 4000.0);
  EXPECT_LT((x.head<3>() - o.r_N).norm(), 1e-3);  // m, of ~1e7 m
  EXPECT_LT((x.tail<3>() - o.v_N).norm(), 1e-6);  // m/s
}

TEST(ReferenceOrbit, CircularCaseIsTheClosedForm) {
  Environment env;
  env.central_body = true;
  env.mu = kMu;
  env.semi_major_axis = 7.0e6;
  env.inclination = 1.2;
  env.raan = -0.4;
  env.mean_anomaly0 = 0.9;  // = the argument of latitude u0 when e = 0, arg_periapsis = 0
  env.mean_motion = std::sqrt(kMu / std::pow(7.0e6, 3));
  for (double t : {0.0, 700.0, 3000.0}) {
    const dynamics::OrbitState o = dynamics::CalcReferenceOrbit(env, t);
    const double u = 0.9 + env.mean_motion * t;
    const Matrix3d R_NO = (Eigen::AngleAxisd(env.raan, Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(env.inclination, Vector3d::UnitX()))
                              .toRotationMatrix();
    EXPECT_LT((o.r_N - 7.0e6 * R_NO * Vector3d(std::cos(u), std::sin(u), 0)).norm(), 1e-6);
    EXPECT_NEAR(o.v_N.norm(), std::sqrt(kMu / 7.0e6), 1e-9);
    EXPECT_LT((o.R_NL.col(0) - o.v_N.normalized()).norm(), 1e-14);  // along the velocity
    EXPECT_NEAR(-o.R_NL.col(1).z(), std::cos(env.inclination), 1e-14);
  }
}

}  // namespace
}  // namespace flexdyn
