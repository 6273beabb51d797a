// Tests of core/control/control_system.cc (compiled from `controllers:` text read by
// core/io/model_file_control.cc). Each test names its independent reference: closed-form
// responses, core/linear/time_response on a different realization, exact difference equations.
// The closed loops are integrated here with a small fixed-step RK4 that stops at the system's
// event times and calls UpdateDiscrete, as documented in control_system.h.
#include "core/control/control_system.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "core/io/model_file_control.h"
#include "core/linear/state_space.h"
#include "core/linear/time_response.h"

namespace flexdyn::control {
namespace {

using Eigen::VectorXd;

std::string Num(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", x);
  return buffer;
}

std::vector<ControllerSpec> Parse(const std::string& text) {
  Diagnostics diags;
  std::vector<ControllerSpec> c = io::ReadControllersText(text, "ctl.yaml", &diags);
  EXPECT_FALSE(diags.has_errors()) << diags.FormatAll();
  return c;
}

std::shared_ptr<const ControlSystem> Build(const std::string& text,
                                           const std::vector<std::string>& signals,
                                           const std::vector<std::string>& commands,
                                           Diagnostics* diags_out = nullptr) {
  Diagnostics diags;
  auto cs = ControlSystem::Compile(Parse(text), signals, commands, &diags);
  if (diags_out != nullptr) *diags_out = diags;
  else EXPECT_TRUE(cs != nullptr) << diags.FormatAll();
  return cs;
}

// Closed loop: plant x_p' = f(t, x_p, commands), signals = g(t, x_p); the controller's x_c joins
// the RK4 state, x_d is updated at event times. `observe` is called after every step.
struct Loop {
  std::shared_ptr<const ControlSystem> cs;
  std::function<void(double, const VectorXd&, const VectorXd&, VectorXd*)> plant =
      [](double, const VectorXd&, const VectorXd&, VectorXd* d) { d->resize(0); };
  std::function<VectorXd(double, const VectorXd&)> signals;
  VectorXd xp, xc, xd;
  double t = 0.0;

  void Init(const VectorXd& xp0) {
    xp = xp0;
    xc = cs->InitialContinuousState();
    xd = cs->InitialDiscreteState();
    if (cs->HasSampleHit(t)) Update();
  }
  void Update() {
    VectorXd next;
    cs->UpdateDiscrete(t, xc, xd, signals(t, xp), &next);
    xd = next;
  }
  void Rhs(double tt, const VectorXd& z, VectorXd* dz) const {
    const int np = static_cast<int>(xp.size());
    const VectorXd p = z.head(np), c = z.tail(z.size() - np);
    VectorXd commands = VectorXd::Zero(static_cast<int>(cs->command_names().size()));
    VectorXd c_dot, p_dot;
    cs->CalcOutputsAndDerivatives(tt, c, xd, signals(tt, p), &commands, &c_dot);
    plant(tt, p, commands, &p_dot);
    dz->resize(z.size());
    *dz << p_dot, c_dot;
  }
  void RunTo(double t_end, double h) {
    while (t < t_end - 1e-12) {
      const double t_stop = std::min(t_end, cs->NextEventTime(t, xd));
      const int n = std::max(1, static_cast<int>(std::ceil((t_stop - t) / h - 1e-9)));
      const double dt = (t_stop - t) / n;
      VectorXd z(xp.size() + xc.size());
      z << xp, xc;
      for (int i = 0; i < n; ++i) {
        VectorXd k1, k2, k3, k4;
        const double ti = t + i * dt;
        Rhs(ti, z, &k1);
        Rhs(ti + dt / 2, z + dt / 2 * k1, &k2);
        Rhs(ti + dt / 2, z + dt / 2 * k2, &k3);
        Rhs(ti + dt, z + dt * k3, &k4);
        z += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      }
      t = t_stop;
      xp = z.head(xp.size());
      xc = z.tail(xc.size());
      Update();  // harmless when nothing is due
    }
  }
  VectorXd Commands() const {
    VectorXd commands = VectorXd::Zero(static_cast<int>(cs->command_names().size()));
    cs->CalcOutputs(t, xc, xd, signals(t, xp), &commands);
    return commands;
  }
};

// Reference: with ki/kp = 1/tau the PI zero cancels the plant pole K/(tau s + 1), so the closed
// loop is 1/((tau/(kp K)) s + 1): y(t) = 1 - exp(-kp K t / tau) for a unit reference.
TEST(ControlSystem, PiControlOfFirstOrderPlantMatchesClosedForm) {
  const double K = 2.0, tau = 0.5, kp = 1.5;
  Loop loop;
  loop.cs = Build(R"(controllers:
  - name: speed
    blocks:
      - {name: ref, type: constant, value: 1}
      - {name: err, type: sum, input: [ref, sensor.plant.y], signs: "+-"}
      - {name: pi, type: pid, input: err, kp: 1.5, ki: 3, anti_windup: none}
    outputs:
      load.plant.u: pi
)", {"time", "sensor.plant.y"}, {"load.plant.u"});
  ASSERT_TRUE(loop.cs);
  EXPECT_EQ(loop.cs->num_continuous_states(), 1);
  EXPECT_EQ(loop.cs->continuous_state_names()[0], "control.speed.pi.integral");
  loop.plant = [&](double, const VectorXd& x, const VectorXd& u, VectorXd* d) {
    d->resize(1);
    (*d)(0) = (-x(0) + K * u(0)) / tau;
  };
  loop.signals = [](double t, const VectorXd& x) {
    VectorXd s(2);
    s << t, x(0);
    return s;
  };
  loop.Init(VectorXd::Zero(1));
  for (double t_check : {0.05, 0.2, 0.5, 1.0}) {
    loop.RunTo(t_check, 1e-3);
    EXPECT_NEAR(loop.xp(0), 1.0 - std::exp(-kp * K * t_check / tau), 1e-10) << "t = " << t_check;
  }
}

// Reference: kd s/(tf s + 1) applied to e = t gives kd (1 - exp(-t/tf)).
TEST(ControlSystem, PidDerivativeFilterRampResponse) {
  Loop loop;
  loop.cs = Build(R"(controllers:
  - name: d
    blocks:
      - {name: pd, type: pid, input: time, kd: 0.4, derivative_time_constant: 100 ms}
    outputs: {cmd: pd}
)", {}, {"cmd"});
  ASSERT_TRUE(loop.cs);
  loop.signals = [](double, const VectorXd&) { return VectorXd(); };
  loop.Init(VectorXd());
  for (double t_check : {0.05, 0.1, 0.3}) {
    loop.RunTo(t_check, 1e-4);
    EXPECT_NEAR(loop.Commands()(0), 0.4 * (1.0 - std::exp(-t_check / 0.1)), 1e-11);
  }
}

// Reference: core/linear/time_response (exact matrix-exponential discretization) on the
// CONTROLLABLE canonical realization written here; the block uses the observer form of
// CR-144020 eqs. III-64..III-68.
void CheckTransferFunction(const std::vector<double>& num, const std::vector<double>& den) {
  // den = [1, a1, a0] (s^2 + a1 s + a0), num = [b2, b1, b0].
  const double a1 = den[1], a0 = den[2], b2 = num[0], b1 = num[1], b0 = num[2];
  Eigen::MatrixXd A(2, 2), B(2, 1), C(1, 2), D(1, 1);
  A << 0, 1, -a0, -a1;
  B << 0, 1;
  C << b0 - b2 * a0, b1 - b2 * a1;
  D << b2;
  const linear::StateSpace sys = linear::MakeStateSpace(A, B, C, D);
  linear::InputSignal step;
  linear::TimeResponseOptions options;
  options.t_final_s = 3.0;
  options.dt_s = 0.5;
  const linear::TimeResponse ref = linear::CalcTimeResponse(sys, {0}, step, options);

  auto list = [](const std::vector<double>& v) {
    std::string s;
    for (double x : v) s += (s.empty() ? "" : ", ") + std::to_string(x);
    return "[" + s + "]";
  };
  Loop loop;
  loop.cs = Build("controllers:\n  - name: c\n    blocks:\n"
                  "      - {name: u, type: function, function: {type: step, time: 0, after: 1}}\n"
                  "      - {name: g, type: transfer_function, input: u, numerator: " + list(num) +
                      ", denominator: " + list(den) + "}\n    outputs: {y: g}\n",
                  {}, {"y"});
  ASSERT_TRUE(loop.cs);
  EXPECT_EQ(loop.cs->num_continuous_states(), 2);
  loop.signals = [](double, const VectorXd&) { return VectorXd(); };
  loop.Init(VectorXd());
  for (size_t k = 1; k < ref.t_s.size(); ++k) {
    loop.RunTo(ref.t_s[k], 1e-3);
    EXPECT_NEAR(loop.Commands()(0), ref.y(static_cast<Eigen::Index>(k), 0), 1e-10)
        << "t = " << ref.t_s[k];
  }
}

TEST(ControlSystem, StrictlyProperTransferFunctionMatchesLsim) {
  CheckTransferFunction({0, 2, 3}, {1, 0.8, 4});
}

// Reference: the analytic step response of (2 s + 3)/(s^2 + 0.8 s + 4) by partial fractions,
// y = 3/4 + exp(-0.4 t) (A cos wd t + B sin wd t), wd = sqrt(4 - 0.16), y(0) = 0 gives A = -3/4
// and y'(0+) = 2 (the leading numerator coefficient) gives B = (2 + 0.4 A)/wd.
TEST(ControlSystem, TransferFunctionStepMatchesPartialFractions) {
  Loop loop;
  loop.cs = Build("controllers:\n  - name: c\n    blocks:\n"
                  "      - {name: u, type: function, function: {type: step, time: 0, after: 1}}\n"
                  "      - {name: g, type: transfer_function, input: u, numerator: [2, 3], "
                  "denominator: [1, 0.8, 4]}\n    outputs: {y: g}\n",
                  {}, {"y"});
  ASSERT_TRUE(loop.cs);
  loop.signals = [](double, const VectorXd&) { return VectorXd(); };
  loop.Init(VectorXd());
  const double wd = std::sqrt(4.0 - 0.16), A = -0.75, B = (2.0 + 0.4 * A) / wd;
  for (double t : {0.3, 1.0, 2.5, 6.0}) {
    loop.RunTo(t, 1e-3);
    EXPECT_NEAR(loop.Commands()(0),
                0.75 + std::exp(-0.4 * t) * (A * std::cos(wd * t) + B * std::sin(wd * t)), 1e-9)
        << "t = " << t;
  }
}

TEST(ControlSystem, ProperTransferFunctionMatchesLsim) {
  CheckTransferFunction({1, 0, 1}, {1, 2, 5});
}

TEST(ControlSystem, ImproperTransferFunctionIsDiagnosedAtTheNumerator) {
  Diagnostics diags;
  auto cs = Build(R"(controllers:
  - name: c
    blocks:
      - name: g
        type: transfer_function
        input: time
        numerator: [1, 0, 0]
        denominator: [1, 1]
)", {}, {}, &diags);
  EXPECT_EQ(cs, nullptr);
  ASSERT_EQ(diags.num_errors(), 1) << diags.FormatAll();
  const Diagnostic& d = diags.items()[0];
  EXPECT_EQ(d.loc.line, 7);
  EXPECT_NE(d.message.find("improper"), std::string::npos) << d.message;
  EXPECT_EQ(d.field, "controllers[c].blocks[g].numerator");
}

// Reference: the difference equation of H(z) = (0.5 z + 0.2)/(z^2 - 1.2 z + 0.5):
// y[k] = 1.2 y[k-1] - 0.5 y[k-2] + 0.5 u[k-1] + 0.2 u[k-2], u[k] = sin(k T); the block holds
// y[k] on [kT, (k+1)T).
TEST(ControlSystem, DiscreteTransferFunctionMatchesDifferenceEquation) {
  const double T = 0.1;
  Loop loop;
  loop.cs = Build(R"(controllers:
  - name: c
    blocks:
      - {name: h, type: discrete_transfer_function, input: sensor.u, numerator: [0.5, 0.2],
         denominator: [1, -1.2, 0.5], sample_period: 100 ms}
    outputs: {y: h}
)", {"sensor.u"}, {"y"});
  ASSERT_TRUE(loop.cs);
  EXPECT_EQ(loop.cs->num_continuous_states(), 0);
  EXPECT_EQ(loop.cs->num_discrete_states(), 3);  // 2 states + the held output
  ASSERT_EQ(loop.cs->sample_times().size(), 1u);
  loop.signals = [](double t, const VectorXd&) { return VectorXd::Constant(1, std::sin(t)); };
  loop.Init(VectorXd());
  std::vector<double> y = {0.0}, u = {std::sin(0.0)};
  EXPECT_NEAR(loop.Commands()(0), 0.0, 1e-15);
  for (int k = 1; k <= 40; ++k) {
    const double yk = 1.2 * y[k - 1] - (k >= 2 ? 0.5 * y[k - 2] : 0.0) + 0.5 * u[k - 1] +
                      (k >= 2 ? 0.2 * u[k - 2] : 0.0);
    y.push_back(yk);
    u.push_back(std::sin(k * T));
    loop.RunTo(k * T + 0.05, 0.01);  // mid-interval: the held value
    EXPECT_NEAR(loop.Commands()(0), yk, 1e-12) << "k = " << k;
  }
}

// Reference: the ZOH equivalent of 1/(s + a) is H(z) = ((1 - e^-aT)/a)/(z - e^-aT), exact at the
// samples for a step input: y(kT) = (1 - e^(-a k T))/a; here the block samples the continuous
// plant's input and the continuous plant is integrated alongside as a second check.
TEST(ControlSystem, DiscreteStateSpaceZohEquivalentIsExactForSteps) {
  const double a = 2.0, T = 0.25, p = std::exp(-a * T);
  Loop loop;
  loop.cs = Build("controllers:\n  - name: c\n    blocks:\n"
                  "      - {name: one, type: constant, value: 1}\n"
                  "      - {name: h, type: discrete_state_space, input: one, A: [[" +
                      Num(p) + "]], B: [[" + Num((1 - p) / a) +
                      "]], C: [[1]], sample_period: 0.25}\n    outputs: {y: h}\n",
                  {}, {"y"});
  ASSERT_TRUE(loop.cs);
  loop.signals = [](double, const VectorXd&) { return VectorXd(); };
  loop.Init(VectorXd());
  for (int k = 1; k <= 8; ++k) {
    loop.RunTo(k * T, 0.05);
    EXPECT_NEAR(loop.Commands()(0), (1 - std::exp(-a * k * T)) / a, 1e-14) << "k = " << k;
  }
}

// Reference: PI with constant e = 1: u[k] = kp + I[k], I[k] = k T ki (forward Euler, eq. in
// controller_spec.h), clipped at 0.9.
TEST(ControlSystem, DiscretePidRecurrenceAndLimit) {
  Loop loop;
  loop.cs = Build(R"(controllers:
  - name: c
    blocks:
      - {name: pid, type: discrete_pid, input: sensor.e, kp: 0.5, ki: 0.4, sample_period: 0.5,
         limits: [-0.9, 0.9]}
    outputs: {u: pid}
)", {"sensor.e"}, {"u"});
  ASSERT_TRUE(loop.cs);
  loop.signals = [](double, const VectorXd&) { return VectorXd::Constant(1, 1.0); };
  loop.Init(VectorXd());
  for (int k = 0; k <= 6; ++k) {
    loop.RunTo(k * 0.5 + 0.25, 0.05);
    EXPECT_NEAR(loop.Commands()(0), std::min(0.5 + k * 0.5 * 0.4, 0.9), 1e-14) << "k = " << k;
  }
}

TEST(ControlSystem, SaturationAndDeadbandAreElementwise) {
  auto cs = Build(R"(controllers:
  - name: c
    blocks:
      - {name: v, type: gain, input: [sensor.a, sensor.b, sensor.c], gain: 1}
      - {name: sat, type: saturation, input: v, limits: [-1, 2]}
      - {name: dz, type: deadband, input: v, band: [-0.5, 0.5]}
    outputs: {s0: "sat[0]", s1: "sat[1]", s2: "sat[2]", d0: "dz[0]", d1: "dz[1]", d2: "dz[2]"}
)", {"sensor.a", "sensor.b", "sensor.c"}, {"s0", "s1", "s2", "d0", "d1", "d2"});
  ASSERT_TRUE(cs);
  VectorXd signals(3), commands;
  signals << -3.0, 0.3, 2.5;
  cs->CalcOutputs(0.0, VectorXd(), VectorXd(), signals, &commands);
  EXPECT_DOUBLE_EQ(commands(0), -1.0);
  EXPECT_DOUBLE_EQ(commands(1), 0.3);
  EXPECT_DOUBLE_EQ(commands(2), 2.0);
  EXPECT_DOUBLE_EQ(commands(3), -2.5);
  EXPECT_DOUBLE_EQ(commands(4), 0.0);
  EXPECT_DOUBLE_EQ(commands(5), 2.0);
}

// Reference: y' = min((1 - y)/T, r): a ramp r t until y = 1 - r T at t1 = (1 - r T)/r, then
// y = 1 - r T exp(-(t - t1)/T).
TEST(ControlSystem, RateLimitRampsThenTracks) {
  const double r = 2.0, T = 0.01, t1 = (1 - r * T) / r;
  Loop loop;
  loop.cs = Build(R"(controllers:
  - name: c
    blocks:
      - {name: one, type: constant, value: 1}
      - {name: rl, type: rate_limit, input: one, rising: 2, time_constant: 10 ms}
    outputs: {y: rl}
)", {}, {"y"});
  ASSERT_TRUE(loop.cs);
  loop.signals = [](double, const VectorXd&) { return VectorXd(); };
  loop.Init(VectorXd());
  loop.RunTo(0.25, 1e-4);
  EXPECT_NEAR(loop.Commands()(0), r * 0.25, 1e-12);
  loop.RunTo(t1, 1e-4);
  loop.RunTo(0.55, 1e-4);
  EXPECT_NEAR(loop.Commands()(0), 1 - r * T * std::exp(-(0.55 - t1) / T), 1e-9);
}

// Reference: constant e = 1 then -0.2 from t = 1 s, PI kp = 1, ki = 2, limits +-0.5.
//   none:  I(1) = 2, u stays at +0.5 (wound up) at t = 1.5;
//   clamp: I frozen at 0 while saturated, so at 1.5 s u = -0.2 + 2 (-0.2)(0.5) = -0.4;
//   back_calculation (kt = 5, e = 1): I -> I_ss = 0.5 - 1 + 2/5 = -0.1 as I_ss (1 - e^(-5 t)).
TEST(ControlSystem, AntiWindupModes) {
  auto run = [](const std::string& mode, double t_end, double* u, double* integral) {
    Loop loop;
    loop.cs = Build(R"(controllers:
  - name: c
    blocks:
      - {name: e, type: function, function: {type: step, time: 1 s, before: 1, after: -0.2}}
      - {name: pi, type: pid, input: e, kp: 1, ki: 2, limits: [-0.5, 0.5], tracking_gain: 5,
         anti_windup: )" + mode + R"(}
    outputs: {u: pi}
)", {}, {"u"});
    ASSERT_TRUE(loop.cs);
    loop.signals = [](double, const VectorXd&) { return VectorXd(); };
    loop.Init(VectorXd());
    loop.RunTo(std::min(1.0, t_end), 1e-4);
    loop.RunTo(t_end, 1e-4);
    *u = loop.Commands()(0);
    *integral = loop.xc(0);
  };
  double u = 0, I = 0;
  // The RK4 step that ends on the jump at t = 1 s sees the new error in its last stage: a local
  // error of about h/6 * |jump of I'| = 4e-5, hence 1e-4 below (the modes differ by O(1)).
  run("none", 1.5, &u, &I);
  EXPECT_NEAR(u, 0.5, 1e-12);
  EXPECT_NEAR(I, 2.0 - 0.4 * 0.5, 1e-4);
  run("clamp", 1.5, &u, &I);
  EXPECT_NEAR(u, -0.4, 1e-4);
  run("back_calculation", 0.5, &u, &I);
  EXPECT_NEAR(I, -0.1 * (1 - std::exp(-5 * 0.5)), 1e-9);
  EXPECT_NEAR(u, 0.5, 1e-12);
}

// Reference: PWM duty |u|/level over the period, pulses below min_on_time dropped.
TEST(ControlSystem, PwmPulseWidthAndMinimumImpulse) {
  Loop loop;
  double level_in = 0.3;
  loop.cs = Build(R"(controllers:
  - name: c
    blocks:
      - {name: jet, type: pwm, input: sensor.u, level: 2 N, sample_period: 1 s, min_on_time: 50 ms}
    outputs: {f: jet}
)", {"sensor.u"}, {"f"});
  ASSERT_TRUE(loop.cs);
  loop.signals = [&](double, const VectorXd&) { return VectorXd::Constant(1, level_in); };
  loop.Init(VectorXd());
  EXPECT_DOUBLE_EQ(loop.Commands()(0), 2.0);
  EXPECT_NEAR(loop.cs->NextEventTime(0.0, loop.xd), 0.15, 1e-15);  // 0.3/2 of 1 s
  loop.RunTo(0.1, 0.01);
  EXPECT_DOUBLE_EQ(loop.Commands()(0), 2.0);
  loop.RunTo(0.2, 0.01);
  EXPECT_DOUBLE_EQ(loop.Commands()(0), 0.0);
  level_in = -0.08;  // 0.04 s < 50 ms: no pulse
  loop.RunTo(1.02, 0.01);
  EXPECT_DOUBLE_EQ(loop.Commands()(0), 0.0);
  level_in = -1.0;  // 0.5 s negative pulse
  loop.RunTo(2.3, 0.01);
  EXPECT_DOUBLE_EQ(loop.Commands()(0), -2.0);
  loop.RunTo(2.6, 0.01);
  EXPECT_DOUBLE_EQ(loop.Commands()(0), 0.0);
}

// Reference: the Schmitt-trigger truth table of controller_spec.h (on 1, off 0.3).
TEST(ControlSystem, OnOffHysteresis) {
  Loop loop;
  const std::vector<double> inputs = {0.5, 1.2, 0.5, 0.2, -1.5, -0.4, -0.2};
  const std::vector<double> expected = {0, 3, 3, 0, -3, -3, 0};
  loop.cs = Build(R"(controllers:
  - name: c
    blocks:
      - {name: relay, type: on_off, input: sensor.u, on_threshold: 1, off_threshold: 0.3,
         level: 3, sample_period: 1}
    outputs: {f: relay}
)", {"sensor.u"}, {"f"});
  ASSERT_TRUE(loop.cs);
  loop.signals = [&](double t, const VectorXd&) {
    return VectorXd::Constant(1, inputs[std::min<size_t>(static_cast<size_t>(t + 1e-9), inputs.size() - 1)]);
  };
  loop.Init(VectorXd());
  for (size_t k = 0; k < inputs.size(); ++k) {
    loop.RunTo(k + 0.5, 0.1);
    EXPECT_DOUBLE_EQ(loop.Commands()(0), expected[k]) << "k = " << k;
  }
  Diagnostics diags;
  Build(R"(controllers:
  - name: c
    blocks:
      - {name: relay, type: on_off, input: sensor.u, on_threshold: 1, off_threshold: 0.3}
)", {"sensor.u"}, {}, &diags);
  EXPECT_NE(diags.FormatAll().find("needs a sample period"), std::string::npos) << diags.FormatAll();
}

TEST(ControlSystem, AlgebraicLoopIsReportedWithTheCycle) {
  Diagnostics diags;
  auto cs = Build(R"(controllers:
  - name: c
    blocks:
      - {name: a, type: sum, input: [sensor.x, b]}
      - {name: b, type: gain, input: a, gain: 0.5}
)", {"sensor.x"}, {}, &diags);
  EXPECT_EQ(cs, nullptr);
  ASSERT_EQ(diags.num_errors(), 1) << diags.FormatAll();
  const Diagnostic& d = diags.items()[0];
  EXPECT_NE(d.message.find("algebraic loop"), std::string::npos) << d.message;
  EXPECT_TRUE(d.message.find("a -> b -> a") != std::string::npos ||
              d.message.find("b -> a -> b") != std::string::npos) << d.message;
  EXPECT_TRUE(d.loc.line == 4 || d.loc.line == 5) << d.loc.line;
  // The same loop through a strictly proper transfer function is fine.
  EXPECT_TRUE(Build(R"(controllers:
  - name: c
    blocks:
      - {name: a, type: sum, input: [sensor.x, b]}
      - {name: b, type: transfer_function, input: a, numerator: [1], denominator: [1, 1]}
)", {"sensor.x"}, {}));
}

TEST(ControlSystem, UnknownNamesAndSizeMismatchAreDiagnosedWithLines) {
  Diagnostics diags;
  auto cs = Build(R"(controllers:
  - name: c
    blocks:
      - {name: k, type: gain, input: [sensor.st.w_x, sensor.st.w_q], gain: 2}
      - {name: m, type: gain, input: [sensor.st.w_x, sensor.st.w_y], gain: [[1, 2, 3]]}
    outputs:
      wheel.rw1.torqe: "k[0]"
)", {"sensor.st.w_x", "sensor.st.w_y", "sensor.st.w_z"}, {"wheel.rw1.torque"}, &diags);
  EXPECT_EQ(cs, nullptr);
  const std::string all = diags.FormatAll();
  EXPECT_NE(all.find("ctl.yaml:4:54: error: controllers[c].blocks[k].input[1]: unknown signal "
                     "'sensor.st.w_q'"), std::string::npos) << all;
  EXPECT_NE(all.find("did you mean 'sensor.st.w_"), std::string::npos) << all;
  // The unknown signal stops compilation before sizes are checked; check them separately.
  Diagnostics d2;
  Build(R"(controllers:
  - name: c
    blocks:
      - {name: m, type: gain, input: [sensor.st.w_x, sensor.st.w_y], gain: [[1, 2, 3]]}
    outputs:
      wheel.rw1.torqe: "m[0]"
)", {"sensor.st.w_x", "sensor.st.w_y"}, {"wheel.rw1.torque"}, &d2);
  const std::string all2 = d2.FormatAll();
  EXPECT_NE(all2.find("ctl.yaml:4:"), std::string::npos) << all2;
  EXPECT_NE(all2.find("gain matrix is 1 x 3 but the input is 2 wide"), std::string::npos) << all2;
  EXPECT_NE(all2.find("ctl.yaml:6:7: error: controllers[c].outputs.wheel.rw1.torqe: unknown "
                      "command 'wheel.rw1.torqe'"), std::string::npos) << all2;
  EXPECT_NE(all2.find("did you mean 'wheel.rw1.torque'"), std::string::npos) << all2;
}

// Reference: eq. III-30 injections by hand: the plant sees B - R_T, the controller X_ss + R_s.
TEST(ControlSystem, RolesAndExogenousInputs) {
  auto cs = Build(R"(controllers:
  - name: att
    blocks:
      - {name: k, type: gain, input: sensor.st.theta, gain: -3}
      - {name: late, type: gain, input: control.rate.kr, gain: 1}
    outputs: {wheel.rw1.torque: k, wheel.rw2.torque: late}
    roles:
      sensor_signals: [sensor.st.theta]
      control_outputs: [wheel.rw1.torque]
      plant_inputs: [wheel.rw1.torque]
      sensor_noise: [sensor.st.theta]
  - name: rate
    blocks:
      - {name: kr, type: gain, input: sensor.st.w, gain: 2}
)", {"time", "sensor.st.theta", "sensor.st.w"}, {"wheel.rw1.torque", "wheel.rw2.torque", "x"});
  ASSERT_TRUE(cs);
  ASSERT_EQ(cs->exogenous_input_names().size(), 2u);
  EXPECT_EQ(cs->exogenous_input_names()[0], "R_T:wheel.rw1.torque");
  EXPECT_EQ(cs->exogenous_input_names()[1], "R_s:sensor.st.theta");
  ASSERT_EQ(cs->roles().size(), 2u);
  EXPECT_EQ(cs->roles()[0].sensor_signals, std::vector<int>{1});
  EXPECT_EQ(cs->roles()[0].control_outputs, std::vector<int>{0});
  EXPECT_EQ(cs->roles()[1].sensor_signals, std::vector<int>{2});  // default: what it reads
  EXPECT_EQ(cs->used_signals(), (std::vector<int>{1, 2}));
  EXPECT_EQ(cs->driven_commands(), (std::vector<int>{0, 1}));
  VectorXd signals(3), commands = VectorXd::Constant(3, 7.0), exo(2);
  signals << 0.0, 0.1, 0.5;
  exo << 0.01, 0.02;
  cs->CalcOutputs(0.0, VectorXd(), VectorXd(), signals, &commands, &exo);
  EXPECT_DOUBLE_EQ(commands(0), -3.0 * (0.1 + 0.02) - 0.01);
  EXPECT_DOUBLE_EQ(commands(1), 1.0);   // cross-controller reference, evaluated first
  EXPECT_DOUBLE_EQ(commands(2), 7.0);   // not driven: untouched
  EXPECT_EQ(cs->block_output_names()[0], "control.att.k");
}

// Thread safety by construction: two evaluations with different states share the system.
TEST(ControlSystem, StateNamesAndInitialValues) {
  auto cs = Build(R"(controllers:
  - name: c
    blocks:
      - {name: pid, type: pid, input: [sensor.a, sensor.b], kp: 1, ki: 1, kd: 1,
         derivative_time_constant: 0.1, integral0: 0.25}
      - {name: ss, type: state_space, input: "pid[0]", A: [[-1, 0], [0, -2]], B: [[1], [0]],
         C: [[1, 1]], x0: [3, 4]}
      - {name: z, type: discrete_state_space, input: "pid[1]", A: [[0.5]], B: [[1]], C: [[2]],
         x0: [1], sample_period: 0.1, offset: 0.05}
)", {"sensor.a", "sensor.b"}, {});
  ASSERT_TRUE(cs);
  const std::vector<std::string> expected = {
      "control.c.pid.integral[0]", "control.c.pid.integral[1]", "control.c.pid.filter[0]",
      "control.c.pid.filter[1]", "control.c.ss.x1", "control.c.ss.x2"};
  EXPECT_EQ(cs->continuous_state_names(), expected);
  EXPECT_EQ(cs->InitialContinuousState()(0), 0.25);
  EXPECT_EQ(cs->InitialContinuousState()(5), 4.0);
  EXPECT_EQ(cs->discrete_state_names(),
            (std::vector<std::string>{"control.c.z.xk1", "control.c.z.hold1"}));
  EXPECT_EQ(cs->InitialDiscreteState()(1), 2.0);  // C x0
  EXPECT_FALSE(cs->HasSampleHit(0.0));
  EXPECT_TRUE(cs->HasSampleHit(0.35));
  EXPECT_NEAR(cs->NextSampleTime(0.0), 0.05, 1e-15);
  EXPECT_NEAR(cs->NextSampleTime(0.05), 0.15, 1e-15);
}

}  // namespace
}  // namespace flexdyn::control
