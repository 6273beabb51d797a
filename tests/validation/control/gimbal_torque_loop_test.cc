// Controllers that read hinge-coordinate signals and command hinge torques (docs/model-format.md
// "controllers", "Hinge actuators") through the real CLI: a rigid platform on a one-axis
// revolute gimbal under a PD torque loop on its own angle and rate.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/state_space_file.h"
#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

constexpr double kJ = 2.0;   // platform inertia about the gimbal axis, kg m^2
constexpr double kKp = 8.0;  // N m/rad
constexpr double kKd = 4.0;  // N m s/rad

// Platform on gimbal theta3 (axis 3, J_zz = kJ), PD loop to the constant reference `ref` (rad);
// `actuator` is the coordinate's actuator spec.
std::string GimbalModel(const std::string& name, double ref, const std::string& actuator,
                        double t_end) {
  return R"(
flexdyn_model: 1
name: )" + name + R"(
simulation: {t_end: )" + std::to_string(t_end) + R"( s, output_step: 0.01 s, rtol: 1e-11, atol: 1e-13}
bodies:
  - {name: platform, mass: 10 kg, inertia: {xx: 1, yy: 1.5, zz: 2}}
hinges:
  - name: gimbal
    p: {body: inertial}
    q: {body: platform}
    type: revolute
    axis: 3
    coordinates:
      theta3: {mode: free, actuator: )" + actuator + R"(}
controllers:
  - name: pointing
    blocks:
      - {name: ref, type: constant, value: )" + std::to_string(ref) + R"(}
      - {name: err, type: sum, input: [ref, hinge.gimbal.theta3], signs: "+-"}
      - {name: p, type: gain, gain: 8, input: err}
      - {name: d, type: gain, gain: 4, input: hinge.gimbal.theta3_dot}
      - {name: torque, type: sum, input: [p, d], signs: "+-"}
    outputs: {hinge.gimbal.theta3.torque: torque}
)";
}

std::string WriteModel(const std::string& name, const std::string& text) {
  const std::string path = ScratchPath(name + ".yaml");
  std::ofstream(path) << text;
  return path;
}

// Reference: J theta'' + kd theta' + kp theta = kp r from rest (no saturation reached: the
// largest torque is kp r = 1.6 N m < 10 N m): with wn = sqrt(kp/J) = 2 rad/s, zeta =
// kd / (2 sqrt(kp J)) = 0.5, wd = wn sqrt(1 - zeta^2),
//   theta = r (1 - exp(-zeta wn t) (cos wd t + zeta/sqrt(1 - zeta^2) sin wd t)).
TEST(GimbalTorqueLoop, StepResponseIsExactSecondOrder) {
  const double r = 0.2;
  const io::ResultsTable res =
      SimulateText("gimbal_pd_step", GimbalModel("gimbal_pd_step", r, "{max_torque: 10 N m}", 6.0));
  ASSERT_GT(res.num_rows(), 500);
  const double wn = std::sqrt(kKp / kJ), zeta = kKd / (2.0 * std::sqrt(kKp * kJ));
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  const auto& t = res.column("t");
  const auto& theta = res.column("hinge.gimbal.theta3");
  const auto& rate = res.column("hinge.gimbal.theta3_dot");
  double e_theta = 0.0, e_rate = 0.0;
  for (int i = 0; i < res.num_rows(); ++i) {
    const double decay = std::exp(-zeta * wn * t[i]);
    const double c = std::cos(wd * t[i]), s = std::sin(wd * t[i]);
    const double exact = r * (1.0 - decay * (c + zeta / std::sqrt(1.0 - zeta * zeta) * s));
    const double exact_rate = r * decay * wn / std::sqrt(1.0 - zeta * zeta) * s;
    e_theta = std::max(e_theta, std::abs(theta[i] - exact));
    e_rate = std::max(e_rate, std::abs(rate[i] - exact_rate));
  }
  std::printf("PD gimbal step: max |theta - closed form| %.2e rad, |theta_dot - ..| %.2e rad/s\n",
              e_theta, e_rate);
  EXPECT_LT(e_theta, 1e-8);
  EXPECT_LT(e_rate, 1e-8);
}

// Reference: the closed-loop poles are the roots of J s^2 + kd s + kp = 0, s = -1 +- i sqrt(3).
// The linear model's input hinge.gimbal.theta3.torque enters as 1/J in the rate row.
TEST(GimbalTorqueLoop, EigAndLinearizeGiveClosedLoopPoles) {
  const std::string model =
      WriteModel("gimbal_pd_eig", GimbalModel("gimbal_pd_eig", 0.2, "{max_torque: 10 N m}", 1.0));
  std::string out;
  ASSERT_EQ(RunCli("eig " + model, &out), 0) << out;
  std::istringstream csv(out);
  std::string line;
  std::getline(csv, line);
  ASSERT_EQ(line, "re,im,wn_rad_s,freq_Hz,zeta,tau_s");
  const std::complex<double> disc = std::sqrt(std::complex<double>(kKd * kKd - 4.0 * kJ * kKp));
  const std::complex<double> s1 = (-kKd + disc) / (2.0 * kJ);
  int rows = 0;
  double e_pole = 0.0;
  while (std::getline(csv, line)) {
    double re = 0.0, im = 0.0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf", &re, &im), 2) << line;
    ++rows;
    e_pole = std::max(e_pole, std::abs(std::complex<double>(re, std::abs(im)) -
                                       std::complex<double>(s1.real(), std::abs(s1.imag()))));
  }
  std::printf("PD gimbal eig: max |pole - closed form| %.2e 1/s\n", e_pole);
  EXPECT_EQ(rows, 2);
  EXPECT_LT(e_pole, 1e-8);

  const std::string json = ScratchPath("gimbal_pd_eig.json");
  ASSERT_EQ(RunCli("linearize " + model + " --out " + json, &out), 0) << out;
  linear::StateSpace sys;
  Diagnostics d;
  ASSERT_TRUE(io::ReadStateSpaceJson(json, &sys, &d)) << d.FormatAll();
  auto index = [](const std::vector<std::string>& names, const std::string& n) {
    for (size_t i = 0; i < names.size(); ++i)
      if (names[i] == n) return static_cast<int>(i);
    return -1;
  };
  const int th = index(sys.state_names, "hinge.gimbal.theta3");
  const int rt = index(sys.state_names, "hinge.gimbal.theta3_dot");
  const int in = index(sys.input_names, "hinge.gimbal.theta3.torque");
  ASSERT_GE(th, 0);
  ASSERT_GE(rt, 0);
  ASSERT_GE(in, 0) << "the actuator command is an input of the linear model";
  EXPECT_NEAR(sys.A(rt, th), -kKp / kJ, 1e-9);
  EXPECT_NEAR(sys.A(rt, rt), -kKd / kJ, 1e-9);
  EXPECT_NEAR(sys.B(rt, in), 1.0 / kJ, 1e-9);
  EXPECT_NEAR(sys.B(th, in), 0.0, 1e-12);
}

// Reference: a 1 rad step with max_torque 0.5 N m saturates from t = 0 (kp r = 8 N m): the
// platform accelerates at a = T_max / J = 0.25 rad/s^2, theta = a t^2 / 2, theta_dot = a t, until
// the PD torque kp (r - theta) - kd theta_dot falls to T_max: 8 - t^2 - t = 0.5, i.e.
// t_s = (-1 + sqrt(31)) / 2 = 2.284 s. Checked up to 2.2 s; past t_s the torque must leave the
// limit (theta then falls behind a t^2 / 2).
TEST(GimbalTorqueLoop, SaturatedTorqueGivesConstantAccelerationPhase) {
  const double r = 1.0, t_max = 0.5, a = t_max / kJ;
  const io::ResultsTable res = SimulateText(
      "gimbal_pd_saturated", GimbalModel("gimbal_pd_saturated", r, "{max_torque: 0.5 N m}", 4.0));
  ASSERT_GT(res.num_rows(), 300);
  const double t_s = (-1.0 + std::sqrt(31.0)) / 2.0;
  const auto& t = res.column("t");
  const auto& theta = res.column("hinge.gimbal.theta3");
  const auto& rate = res.column("hinge.gimbal.theta3_dot");
  double e_theta = 0.0, e_rate = 0.0, after = 0.0;
  for (int i = 0; i < res.num_rows(); ++i) {
    if (t[i] <= 2.2) {
      e_theta = std::max(e_theta, std::abs(theta[i] - 0.5 * a * t[i] * t[i]));
      e_rate = std::max(e_rate, std::abs(rate[i] - a * t[i]));
    } else if (t[i] >= t_s + 0.5) {
      after = std::max(after, 0.5 * a * t[i] * t[i] - theta[i]);
    }
  }
  std::printf("saturated gimbal: max |theta - a t^2/2| %.2e rad, |theta_dot - a t| %.2e rad/s "
              "(t <= 2.2 s; limit left at %.3f s)\n",
              e_theta, e_rate, t_s);
  EXPECT_LT(e_theta, 1e-9);
  EXPECT_LT(e_rate, 1e-9);
  EXPECT_GT(after, 0.05);
}

// Reference: with slew_rate S = 2 N m/s the applied torque (the state
// hinge.gimbal.theta3.applied_torque) ramps from 0 as F = S t while the saturated command is more
// than S tau above it (here for t <= 0.3 s: command >= 1.38 N m, F <= 0.6 N m), so
// theta = S t^3 / (6 J), theta_dot = S t^2 / (2 J).
TEST(GimbalTorqueLoop, SlewRateLimitsTheAppliedTorque) {
  const double S = 2.0;
  const io::ResultsTable res = SimulateText(
      "gimbal_pd_slew",
      GimbalModel("gimbal_pd_slew", 0.2, "{max_torque: 10 N m, slew_rate: 2 N m/s}", 0.5));
  ASSERT_GT(res.num_rows(), 40);
  const auto& t = res.column("t");
  const auto& F = res.column("hinge.gimbal.theta3.applied_torque");
  const auto& theta = res.column("hinge.gimbal.theta3");
  double e_F = 0.0, e_theta = 0.0;
  for (int i = 0; i < res.num_rows(); ++i) {
    if (t[i] > 0.3) continue;
    e_F = std::max(e_F, std::abs(F[i] - S * t[i]));
    e_theta = std::max(e_theta, std::abs(theta[i] - S * t[i] * t[i] * t[i] / (6.0 * kJ)));
  }
  std::printf("slew-limited gimbal: max |F - S t| %.2e N m, |theta - S t^3/(6J)| %.2e rad\n", e_F,
              e_theta);
  EXPECT_LT(e_F, 1e-9);
  EXPECT_LT(e_theta, 1e-10);
}

// Motors of hinges with three free rotations act along Q's axes, limited by theta1..3's
// actuator: specs. Two bodies on spherical hinges, at rest, each driven about one principal axis
// (so the motion stays about that axis and w' = T / I exactly): a commanded 5 N m about z
// clamped to 2 N m, w_z = 2 t / I_zz; a commanded 3 N m about x with slew_rate 2 N m/s, applied
// F = 2 t while 3 - F > S tau (t < 1.49 s), w_x = t^2 / I_xx.
TEST(GimbalTorqueLoop, QuaternionHingeMotorsAreLimitedAlongQ) {
  const io::ResultsTable res = SimulateText("ball_motors", R"(
flexdyn_model: 1
name: ball_motors
simulation: {t_end: 1.4 s, output_step: 0.01 s, rtol: 1e-11, atol: 1e-13}
bodies:
  - {name: a, mass: 1 kg, inertia: {xx: 1, yy: 1.5, zz: 2}}
  - {name: b, mass: 1 kg, inertia: {xx: 1, yy: 1.5, zz: 2}}
hinges:
  - name: ball_a
    p: {body: inertial}
    q: {body: a}
    type: spherical
    coordinates: {theta3: {actuator: {max_torque: 2 N m}}}
  - name: ball_b
    p: {body: inertial, position: [5, 0, 0]}
    q: {body: b}
    type: spherical
    coordinates: {theta1: {actuator: {max_torque: 10 N m, slew_rate: 2 N m/s}}}
controllers:
  - name: motors
    blocks:
      - {name: tz, type: constant, value: 5}
      - {name: tx, type: constant, value: 3}
    outputs: {hinge.ball_a.w_z.torque: tz, hinge.ball_b.w_x.torque: tx}
)");
  ASSERT_GT(res.num_rows(), 100);
  const auto& t = res.column("t");
  const auto& w_az = res.column("hinge.ball_a.w_z");
  const auto& w_bx = res.column("hinge.ball_b.w_x");
  const auto& F_b = res.column("hinge.ball_b.w_x.applied_torque");
  double e_a = 0.0, e_b = 0.0, e_F = 0.0, off_axis = 0.0;
  for (int i = 0; i < res.num_rows(); ++i) {
    e_a = std::max(e_a, std::abs(w_az[i] - 2.0 * t[i] / 2.0));
    e_b = std::max(e_b, std::abs(w_bx[i] - t[i] * t[i] / 1.0));
    e_F = std::max(e_F, std::abs(F_b[i] - 2.0 * t[i]));
    for (const char* c : {"hinge.ball_a.w_x", "hinge.ball_a.w_y", "hinge.ball_b.w_y", "hinge.ball_b.w_z"})
      off_axis = std::max(off_axis, std::abs(res.column(c)[i]));
  }
  std::printf("spherical-hinge motors: |w_z - T_max t / I| %.2e, |w_x - S t^2 / (2 I)| %.2e rad/s, "
              "|F - S t| %.2e N m, off-axis rates %.2e rad/s\n", e_a, e_b, e_F, off_axis);
  EXPECT_LT(e_a, 1e-9);
  EXPECT_LT(e_b, 1e-9);
  EXPECT_LT(e_F, 1e-9);
  EXPECT_LT(off_axis, 1e-12);
}

// Reference: samples/gimbal_torque_loop.yaml adds the slew-limited actuator's state; away from
// its limits (at rest before the step at t = 1 s, and at t = 6 s when the step has settled) it is
// the lag F' = (u - F) / tau, so the poles are the roots of J s^2 (tau s + 1) + kd s + kp = 0
// (tau = 10 ms), found here by Newton's method.
TEST(GimbalTorqueLoop, SampleWithActuatorLagHasTheCubicsPoles) {
  for (const char* at : {"", " --at-time 6"}) {
  SCOPED_TRACE(at);
  std::string out;
  ASSERT_EQ(RunCli("eig " + SourcePath("samples/gimbal_torque_loop.yaml") + at, &out), 0)
      << out;
  const double tau = 0.01;
  auto p = [&](std::complex<double> s) { return kJ * tau * s * s * s + kJ * s * s + kKd * s + kKp; };
  auto dp = [&](std::complex<double> s) { return 3.0 * kJ * tau * s * s + 2.0 * kJ * s + kKd; };
  std::vector<std::complex<double>> roots;
  for (std::complex<double> s : {std::complex<double>(-1.0 / tau, 0.0), std::complex<double>(-1.0, 1.7)}) {
    for (int i = 0; i < 100; ++i) s -= p(s) / dp(s);
    roots.push_back(s);
  }
  std::istringstream csv(out);
  std::string line;
  std::getline(csv, line);
  int rows = 0;
  double e_pole = 0.0;
  while (std::getline(csv, line)) {
    double re = 0.0, im = 0.0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf", &re, &im), 2) << line;
    ++rows;
    double best = 1e300;
    for (const std::complex<double>& r : roots)
      best = std::min(best, std::abs(std::complex<double>(re, std::abs(im)) - std::complex<double>(r.real(), std::abs(r.imag()))));
    e_pole = std::max(e_pole, best);
  }
  std::printf("sample with actuator lag: max |pole - cubic root| %.2e 1/s (roots %.6f%+.6fi, %.6f)\n",
              e_pole, roots[1].real(), roots[1].imag(), roots[0].real());
  EXPECT_EQ(rows, 3);
  EXPECT_LT(e_pole, 1e-7);
  }
}

// The constraint forces depend on the commands of the same instant: reading one is refused.
TEST(GimbalTorqueLoop, ConstraintForceSignalIsRefused) {
  std::string text = GimbalModel("gimbal_lambda", 0.2, "{max_torque: 10 N m}", 1.0);
  const std::string from = "input: hinge.gimbal.theta3_dot}";
  text.replace(text.find(from), from.size(), "input: lambda.gimbal.theta1}");
  std::string out;
  EXPECT_EQ(RunCli("validate " + WriteModel("gimbal_lambda", text), &out), 1) << out;
  EXPECT_NE(out.find("algebraic loop"), std::string::npos) << out;
  EXPECT_NE(out.find("lambda.gimbal.theta1"), std::string::npos) << out;
}

}  // namespace
}  // namespace flexdyn::test
