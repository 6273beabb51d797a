// Momentum wheels (CR-144020 section II.E.1) through the real CLI, each against an independent
// reference: a closed form, a conservation law, or the same rotor modelled as a hinged body.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "validation/environment/zero_crossings.h"
#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

// Reference: a bus free to turn about z only (I_z, locked wheel included) with a wheel along z
// under a constant motor torque T. H_z = I_z w + J_s theta_dot = 0 and J_s (w_dot + theta_ddot)
// = T give w(t) = -T t / (I_z - J_s), theta_dot(t) = T t I_z / (J_s (I_z - J_s)).
TEST(MomentumWheel, SingleAxisSpinUpMatchesClosedForm) {
  const double I_z = 10.0, J_s = 0.5, T = 0.2;
  const io::ResultsTable r = SimulateText("wheel_single_axis", R"(
flexdyn_model: 1
name: wheel_single_axis
simulation: {t_end: 20 s, output_step: 0.5 s, rtol: 1e-11, atol: 1e-13}
bodies:
  - {name: bus, mass: 50 kg, inertia: {xx: 12, yy: 11, zz: 10}}
hinges:
  - name: pivot
    p: {body: inertial}
    q: {body: bus}
    type: revolute
    axis: 3
sensors:
  - {name: mount, body: bus, position: [0.3, 0.1, 0]}
wheels:
  - {name: rw, sensor: mount, spin_axis: n, spin_inertia: 0.5 kg m^2, transverse_inertia: 0.3 kg m^2,
     torque: 0.2 N m}
)");
  ASSERT_GT(r.num_rows(), 10);
  const auto& t = r.column("t");
  const auto& w = r.column("hinge.pivot.theta3_dot");
  const auto& speed = r.column("wheel.rw.speed");
  double worst = 0.0;
  for (int i = 0; i < r.num_rows(); ++i) {
    const double w_ref = -T * t[i] / (I_z - J_s);
    const double speed_ref = T * t[i] * I_z / (J_s * (I_z - J_s));
    worst = std::max({worst, std::abs(w[i] - w_ref), std::abs(speed[i] - speed_ref) / I_z});
  }
  std::printf("single-axis spin-up: max error %.3e rad/s (theta_dot(20 s) = %.6f rad/s)\n", worst,
              speed.back());
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(r.column("wheel.rw.torque").back(), T, 0.0);
}

// Reference: the same rotor as a separate rigid body on a revolute hinge at the mounting point,
// driven by equal and opposite loads -- the engine's multibody path with no wheel code. The
// wheel model (inertia_in_body: false adds the rotor's mass and locked inertia to the bus) must
// give the same bus motion.
TEST(MomentumWheel, MatchesRotorModelledAsHingedBody) {
  const std::string common = R"(
simulation: {t_end: 30 s, output_step: 0.25 s, rtol: 1e-11, atol: 1e-13}
hinges:
  - name: float
    p: {body: inertial}
    q: {body: bus}
    type: free
    coordinates:
      theta1: {rate: 0.05}
      theta2: {rate: -0.1}
      theta3: {rate: 0.2}
      x: {rate: 0.02}
)";
  const std::string bus = R"(
bodies:
  - {name: bus, mass: 120 kg, center_of_mass: [0.05, 0, -0.02], inertia: {xx: 30, yy: 25, zz: 18, xy: 0.8}}
)";
  const std::string mount = "[0.3, 0.2, 0.1], misalignment: {sequence: \"123\", angles: [20 deg, -35 deg, 10 deg]}";
  const io::ResultsTable wheel = SimulateText("wheel_vs_body_wheel",
      "flexdyn_model: 1\nname: wheel_vs_body_wheel\n" + common + bus + R"(
sensors:
  - {name: imu, body: bus, position: [0, 0, 0]}
  - {name: mount, body: bus, position: )" + mount + R"(}
wheels:
  - {name: rw, sensor: mount, spin_axis: n, spin_inertia: 0.4 kg m^2, transverse_inertia: 0.25 kg m^2,
     mass: 6 kg, inertia_in_body: false, initial_speed: 40 rad/s,
     torque: {type: sinusoid, offset: 0.05 N m, amplitude: 0.1 N m, frequency: 0.1 Hz}}
)");
  const io::ResultsTable hinged = SimulateText("wheel_vs_body_body",
      "flexdyn_model: 1\nname: wheel_vs_body_body\n" + common + R"(
  - name: axle
    p: {body: bus, position: )" + mount + R"(}
    q: {body: rotor}
    type: revolute
    axis: 3
    coordinates:
      theta3: {rate: 40}
)" + bus + R"(
  - {name: rotor, mass: 6 kg, inertia: {xx: 0.25, yy: 0.25, zz: 0.4}}
sensors:
  - {name: imu, body: bus, position: [0, 0, 0]}
  - {name: mount, body: bus, position: )" + mount + R"(}
  - {name: hub, body: rotor, position: [0, 0, 0]}
loads:
  - {name: motor, sensor: hub, torque: [0, 0, {type: sinusoid, offset: 0.05 N m, amplitude: 0.1 N m, frequency: 0.1 Hz}]}
  - {name: reaction, sensor: mount, torque: [0, 0, {type: sinusoid, offset: -0.05 N m, amplitude: -0.1 N m, frequency: 0.1 Hz}]}
)");
  ASSERT_EQ(wheel.num_rows(), hinged.num_rows());
  ASSERT_GT(wheel.num_rows(), 10);
  double worst = 0.0;
  for (const char* c : {"sensor.imu.w_x", "sensor.imu.w_y", "sensor.imu.w_z", "sensor.imu.pos_x",
                        "sensor.imu.pos_y", "sensor.imu.q_x", "sensor.imu.q_y", "H_x", "H_y", "H_z"}) {
    const auto& a = wheel.column(c);
    const auto& b = hinged.column(c);
    for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  }
  const auto& speed_w = wheel.column("wheel.rw.speed");
  const auto& speed_b = hinged.column("hinge.axle.theta3_dot");
  double worst_speed = 0.0;
  for (size_t i = 0; i < speed_w.size(); ++i)
    worst_speed = std::max(worst_speed, std::abs(speed_w[i] - speed_b[i]));
  std::printf("wheel vs hinged rotor body: bus motion %.3e, spin rate %.3e rad/s\n", worst,
              worst_speed);
  EXPECT_LT(worst, 1e-7);
  EXPECT_LT(worst_speed, 1e-7);
  // Energy agrees too (the rotor body's kinetic energy = locked wheel + relative spin terms).
  const auto& e_w = wheel.column("energy");
  const auto& e_b = hinged.column("energy");
  EXPECT_NEAR(e_w.back(), e_b.back(), 1e-7 * std::abs(e_b.back()));
}

// Reference: conservation of angular momentum (no external torque); the motor torques move
// momentum between the bus and the four wheels (samples/reaction_wheel_bus.yaml).
TEST(MomentumWheel, ReactionWheelBusConservesAngularMomentum) {
  const io::ResultsTable r = SimulateSample("samples/reaction_wheel_bus.yaml", "reaction_wheel_bus");
  ASSERT_GT(r.num_rows(), 100);
  const std::vector<double> H = io::CalcRowNorm(r.column("H_x"), r.column("H_y"), r.column("H_z"));
  const double drift = MaxComponentDrift(r, "H_x", "H_y", "H_z");
  // Momentum moved into or out of the wheels (absolute spin momenta).
  double exchanged = 0.0;
  for (const char* c : {"wheel.rw1.momentum", "wheel.rw2.momentum", "wheel.rw3.momentum",
                        "wheel.rw4.momentum"}) {
    const auto& h = r.column(c);
    exchanged = std::max(exchanged, std::abs(h.back() - h.front()));
  }
  std::printf("reaction wheel bus: |H| = %.6f N m s, max drift %.3e N m s, exchanged %.3f N m s\n",
              H.front(), drift, exchanged);
  EXPECT_LT(drift, 1e-8 * H.front());
  EXPECT_GT(exchanged, 1.0);
  // rw2's 0.2 N m sinusoid is clipped at max_torque = 0.1 N m.
  EXPECT_NEAR(MaxAbs(r.column("wheel.rw2.torque")), 0.1, 1e-12);
}

// Reference: the gyrostat criterion. A rigid body (I1 > I2 > I3, locked wheel included) spinning
// at Omega about its intermediate axis 2 with a wheel of relative momentum h along 2:
// linearized Euler equations give eps1'' = -(I2 Omega + h - I3 Omega)(I2 Omega + h - I1 Omega)
// / (I1 I3) eps1, unstable for 0 <= h < (I1 - I2) Omega, stable (nutation at the square root of
// that product over I1 I3) above it (Hughes, Spacecraft Attitude Dynamics, ch. 7).
TEST(MomentumWheel, GyrostatIntermediateAxisCriterion) {
  const double I1 = 400.0, I2 = 300.0, I3 = 200.0, Omega = 0.5, J_s = 0.5;
  const double h_crit = (I1 - I2) * Omega;
  auto run = [&](const std::string& name, double h) {
    char text[2048];
    std::snprintf(text, sizeof(text), R"(
flexdyn_model: 1
name: %s
simulation: {t_end: 150 s, output_step: 0.1 s, rtol: 1e-11, atol: 1e-13}
bodies:
  - {name: bus, mass: 500 kg, inertia: {xx: %g, yy: %g, zz: %g}}
hinges:
  - name: float
    p: {body: inertial}
    q: {body: bus}
    type: free
    coordinates:
      theta1: {rate: 1e-4}
      theta2: {rate: %g}
sensors:
  - {name: mount, body: bus, position: [0, 0, 0]}
wheels:
  - {name: rw, sensor: mount, spin_axis: m, spin_inertia: %g kg m^2, transverse_inertia: 0.3 kg m^2,
     constant_speed: true, initial_speed: %.17g rad/s}
)", name.c_str(), I1, I2, I3, Omega, J_s, h / J_s);
    return SimulateText(name, text);
  };
  const io::ResultsTable below = run("gyrostat_below", 0.5 * h_crit);
  const io::ResultsTable above = run("gyrostat_above", 2.0 * h_crit);
  ASSERT_GT(below.num_rows(), 100);
  ASSERT_GT(above.num_rows(), 100);
  const double grow_below = MaxAbs(below.column("sensor.mount.w_x")) / 1e-4;
  const double grow_above = MaxAbs(above.column("sensor.mount.w_x")) / 1e-4;
  // Nutation frequency above the critical momentum.
  const double h = 2.0 * h_crit;
  const double w_n = std::sqrt((I2 * Omega + h - I3 * Omega) * (I2 * Omega + h - I1 * Omega) / (I1 * I3));
  const std::vector<double> zeros = ZeroCrossings(above.column("t"), above.column("sensor.mount.w_x"));
  ASSERT_GE(zeros.size(), 6u);
  const double period = 2.0 * (zeros.back() - zeros.front()) / static_cast<double>(zeros.size() - 1);
  std::printf("gyrostat: growth %.3g below h_crit, %.3g above; nutation period %.6f s "
              "(closed form %.6f s)\n", grow_below, grow_above, period, 2.0 * M_PI / w_n);
  EXPECT_GT(grow_below, 1000.0);  // exponential growth at 0.15 /s for 150 s
  EXPECT_LT(grow_above, 3.0);     // bounded nutation
  EXPECT_NEAR(period, 2.0 * M_PI / w_n, 1e-5 * period);
}

// Reference: conservation laws on a flexible body. An undamped FE boom (no geometric stiffness,
// so the equations are exactly Lagrangian) with a variable-speed wheel at its tip node: the
// elastic terms of the coupling (Jsigma, b^_dot U of II-107) must keep H constant under any
// motor torque and, with zero torque, the energy too.
TEST(MomentumWheel, WheelOnFlexibleBoomConservesMomentumAndEnergy) {
  auto model = [](const std::string& name, const std::string& torque) {
    return "flexdyn_model: 1\nname: " + name + R"(
simulation: {t_end: 40 s, output_step: 0.05 s, rtol: 1e-11, atol: 1e-13}
bodies:
  - {name: hub, mass: 150 kg, center_of_mass: [0.02, -0.01, 0.05], inertia: {xx: 40, yy: 35, zz: 25, xy: 0.5}}
  - name: boom
)" + AppendageBoomFlexible() + R"(      initial: {xi: [0.01, -0.01, 0, 0, 0, 0], xi_dot: [0, 0.02, 0, 0, 0, 0]}
hinges:
  - name: float
    p: {body: inertial}
    q: {body: hub}
    type: free
    coordinates:
      theta1: {rate: 0.02}
      theta2: {rate: -0.05}
      theta3: {rate: 0.1}
  - name: boom_root
    p: {body: hub, position: [0.6, 0, 0]}
    q: {body: boom, fe_node: 0}
    type: fixed
sensors:
  - {name: tip, body: boom, fe_node: 12}   # spin axis n = z: across the boom (bending slopes)
wheels:
  - {name: rw, sensor: tip, spin_axis: n, spin_inertia: 0.002 kg m^2, transverse_inertia: 0.001 kg m^2,
     initial_speed: 150 rad/s, torque: )" + torque + "}\n";
  };
  const io::ResultsTable free = SimulateText("wheel_boom_free", model("wheel_boom_free", "0"));
  const io::ResultsTable driven = SimulateText(
      "wheel_boom_driven",
      model("wheel_boom_driven", "{type: sinusoid, amplitude: 0.01 N m, frequency: 0.3 Hz}"));
  ASSERT_GT(free.num_rows(), 100);
  ASSERT_GT(driven.num_rows(), 100);
  auto h_drift = [](const io::ResultsTable& r) {
    const double H0 = std::hypot(r.column("H_x").front(), r.column("H_y").front(),
                                 r.column("H_z").front());
    return MaxComponentDrift(r, "H_x", "H_y", "H_z") / H0;
  };
  const double energy_drift = MaxRelativeDrift(free.column("energy"));
  double speed_change = 0.0;
  const auto& s = driven.column("wheel.rw.speed");
  for (double v : s) speed_change = std::max(speed_change, std::abs(v - s.front()));
  std::printf("wheel on flexible boom: H drift %.3e (free), %.3e (driven); energy drift %.3e; "
              "driven speed change %.3f rad/s\n", h_drift(free), h_drift(driven), energy_drift,
              speed_change);
  EXPECT_LT(h_drift(free), 1e-8);
  EXPECT_LT(h_drift(driven), 1e-8);
  EXPECT_LT(energy_drift, 1e-10);
  EXPECT_GT(speed_change, 1.0);
}

}  // namespace
}  // namespace flexdyn::test
