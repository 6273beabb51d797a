// Tests the PlantControllerLoop form of the report's types in core/linear/plant_controller.cc
// (CR-144020 III-49..III-63 by interconnection). References: the exchange/partition path of the
// same file on the same closed loop written as one state space (an independent algorithm), and
// block-diagram closed forms for a controller with direct feedthrough, where that path does not
// apply.

#include <gtest/gtest.h>

#include <functional>

#include "core/linear/plant_controller.h"
#include "core/linear/transfer_function.h"
#include "unit/linear/linear_test_util.h"

namespace flexdyn::linear {
namespace {

using test::cd;
using T = TransferFunctionType;

// Rigid body + one flexible mode (sensor angle theta + ps eta), rate filter a, actuator lag tau,
// PD gains: the system of plant_controller_test.cc.
constexpr double J = 5.0, WF = 3.0, ZETA = 0.02, PA = 0.6, PS = 0.4, FA = 8.0, TAU = 0.05, KP = 2.0, KD = 6.0;

cd Eval(const StateSpace& siso, const cd& s) {
  cd g = siso.D(0, 0);
  const Eigen::Index n = siso.A.rows();
  if (n == 0) return g;
  const Eigen::MatrixXcd M = s * Eigen::MatrixXcd::Identity(n, n) - siso.A.cast<cd>();
  return g + (siso.C.row(0).cast<cd>() * M.fullPivLu().solve(siso.B.col(0).cast<cd>()))(0);
}

StateSpace Plant() {
  StateSpace p = test::MakeFlexibleSpacecraft(J, WF, ZETA, PA, PS);
  p.input_names = {"B"};
  p.output_names = {"angle_s", "rate_s"};
  return p;
}

// The controller with its actuator lag: B is a state (delta' = -a delta + a rate,
// B' = (-B - Kp angle - Kd delta)/tau).
StateSpace LaggedController() {
  Eigen::MatrixXd A(2, 2), B(2, 2), C(1, 2), D = Eigen::MatrixXd::Zero(1, 2);
  A << -FA, 0, -KD / TAU, -1 / TAU;
  B << 0, FA, -KP / TAU, 0;
  C << 0, 1;
  StateSpace k = MakeStateSpace(A, B, C, D);
  k.state_names = {"delta", "B_state"};
  k.input_names = {"angle_s", "rate_s"};
  k.output_names = {"B"};
  return k;
}

// The same loop as one state space [theta, theta_dot, eta, eta_dot, delta, B] with its partition.
StateSpace ClosedLoop() {
  const StateSpace p = Plant(), k = LaggedController();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(6, 6);
  A.topLeftCorner(4, 4) = p.A;
  A.block(0, 5, 4, 1) = p.B;
  A.bottomLeftCorner(2, 4) = k.B * p.C;
  A.bottomRightCorner(2, 2) = k.A;
  StateSpace sys = MakeStateSpace(A, Eigen::MatrixXd::Zero(6, 0),
                                  (Eigen::MatrixXd(2, 6) << p.C, Eigen::MatrixXd::Zero(2, 2)).finished(),
                                  Eigen::MatrixXd::Zero(2, 0));
  sys.state_names = {"theta", "theta_dot", "eta", "eta_dot", "delta", "B"};
  sys.output_names = {"angle_s", "rate_s"};
  return sys;
}

PlantControllerLoop Loop(const StateSpace& controller) {
  PlantControllerLoop loop;
  loop.plant = Plant();
  loop.controller = controller;
  loop.num_sensors = 2;
  loop.num_control_outputs = 1;
  return loop;
}

TEST(PlantControllerLoop, SameTypesAsTheExchangePathWhenBIsAState) {
  PartitionSpec spec;
  spec.plant_states = {"theta", "theta_dot", "eta", "eta_dot"};
  spec.controller_states = {"delta"};
  spec.control_output_states = {"B"};
  spec.sensor_outputs = {"angle_s", "rate_s"};
  const PlantControllerModel pc = BuildPlantControllerModel(ClosedLoop(), spec);
  ASSERT_TRUE(pc.warnings.empty());
  PlantControllerLoop loop = Loop(LaggedController());
  struct Case {
    T type;
    std::string in, out;
  };
  const std::vector<Case> cases = {
      {T::kI, "B", "angle_s"},        {T::kI, "B", "rate_s"},          {T::kII, "angle_s", "B"},
      {T::kII, "rate_s", "B"},        {T::kIII, "B", "B"},             {T::kIV, "angle_s", "angle_s"},
      {T::kIV, "rate_s", "angle_s"},  {T::kV, "B", "angle_s"},         {T::kV, "B", "B"},
      {T::kV, "B", "delta"},          {T::kVI, "angle_s", "angle_s"},  {T::kVI, "rate_s", "B"},
      {T::kVII, "B", "B"},
  };
  for (const Case& c : cases) {
    const StateSpace a = MakeTypedTransferFunction(loop, c.type, c.in, c.out);
    const StateSpace b = MakeTypedTransferFunction(pc, c.type, c.in, c.out);
    for (const cd s : {cd(0.2, 0.7), cd(-0.5, 3.1), cd(1.0, 9.0), cd(0.0, 2.9)}) {
      const cd ref = Eval(b, s);
      EXPECT_LT(std::abs(Eval(a, s) - ref), 1e-11 * std::abs(ref)) << ToString(c.type) << " " << c.out << "/" << c.in;
    }
    const TransferFunction ta = CalcTransferFunction(a), tb = CalcTransferFunction(b);
    EXPECT_LT(test::RootSetDistance(ta.poles, tb.poles), 1e-10) << ToString(c.type);
    EXPECT_NEAR(ta.root_gain, tb.root_gain, 1e-10 * std::abs(tb.root_gain)) << ToString(c.type);
  }
  // VII with the only channel feeding back is the closed loop's B/R_T
  loop.feedback_channels = {0};
  const StateSpace v7 = MakeTypedTransferFunction(loop, T::kVII, "R_T:B", "B");
  const StateSpace v5 = MakeTypedTransferFunction(pc, T::kV, "B", "B");
  EXPECT_LT(std::abs(Eval(v7, cd(0.3, 1.1)) - Eval(v5, cd(0.3, 1.1))), 1e-11 * std::abs(Eval(v5, cd(0.3, 1.1))));
}

TEST(PlantControllerLoop, FeedthroughControllerMatchesTheBlockDiagram) {
  // A PD gain without states: H = [-Kp, -Kd]; G = 1/(J s^2) + PA PS/(s^2 + 2 zeta w s + w^2).
  StateSpace k = MakeStateSpace(Eigen::MatrixXd::Zero(0, 0), Eigen::MatrixXd::Zero(0, 2),
                                Eigen::MatrixXd::Zero(1, 0), (Eigen::MatrixXd(1, 2) << -KP, -KD).finished());
  k.input_names = {"angle_s", "rate_s"};
  k.output_names = {"B"};
  const PlantControllerLoop loop = Loop(k);
  auto G = [](cd s) { return 1.0 / (J * s * s) + PA * PS / (s * s + 2 * ZETA * WF * s + WF * WF); };
  auto L = [&](cd s) { return (KP + KD * s) * G(s); };  // -H G
  const std::vector<std::tuple<T, std::string, std::string, std::function<cd(cd)>>> cases = {
      {T::kI, "B", "rate_s", [&](cd s) { return -s * G(s); }},
      {T::kII, "rate_s", "B", [](cd) { return cd(-KD); }},
      {T::kIII, "B", "B", L},
      {T::kIV, "angle_s", "rate_s", [&](cd s) { return -KP * s * G(s); }},
      {T::kV, "B", "B", [&](cd s) { return L(s) / (1.0 + L(s)); }},
      {T::kV, "B", "theta", [&](cd s) { return -1.0 / (J * s * s) / (1.0 + L(s)); }},
      {T::kVI, "angle_s", "B", [&](cd s) { return -KP / (1.0 + L(s)); }},
      {T::kVI, "angle_s", "angle_s", [&](cd s) { return -KP * G(s) / (1.0 + L(s)); }},
  };
  for (const auto& [type, in, out, ref] : cases) {
    const StateSpace siso = MakeTypedTransferFunction(loop, type, in, out);
    for (const cd s : {cd(0.2, 0.7), cd(-0.5, 3.1), cd(1.0, 9.0)}) {
      EXPECT_LT(std::abs(Eval(siso, s) - ref(s)), 1e-12 * std::abs(ref(s))) << ToString(type) << " " << out << "/" << in;
    }
  }
  // closed-loop poles: J s^2 D + (Kp + Kd s) N (the quartic of flexible_spacecraft_test.cc)
  const StateSpace v = MakeTypedTransferFunction(loop, T::kV, "B", "B");
  for (const cd& p : CalcTransferFunction(v).poles) EXPECT_LT(std::abs(1.0 + L(p)), 1e-8) << p;
}

TEST(PlantControllerLoop, SideLoopsStayClosedExceptInTypesOneAndTwo) {
  // The rate feedback as a second command outside B (a side loop): Type III then is the angle
  // loop around the rate-damped plant G/(1 + Kd s G), Type I the bare plant.
  PlantControllerLoop loop;
  loop.plant = Plant();
  loop.plant.B = (Eigen::MatrixXd(4, 2) << loop.plant.B, loop.plant.B).finished();  // both torques add
  loop.plant.D = Eigen::MatrixXd::Zero(2, 2);
  loop.plant.input_names = {"B", "rate_torque"};
  loop.controller = MakeStateSpace(Eigen::MatrixXd::Zero(0, 0), Eigen::MatrixXd::Zero(0, 2),
                                   Eigen::MatrixXd::Zero(2, 0),
                                   (Eigen::MatrixXd(2, 2) << -KP, 0, 0, -KD).finished());
  loop.controller.input_names = {"angle_s", "rate_s"};
  loop.controller.output_names = {"B", "rate_torque"};
  loop.num_sensors = 1;
  loop.num_control_outputs = 1;
  auto G = [](cd s) { return 1.0 / (J * s * s) + PA * PS / (s * s + 2 * ZETA * WF * s + WF * WF); };
  auto Gd = [&](cd s) { return G(s) / (1.0 + KD * s * G(s)); };
  const cd s(0.3, 1.7);
  const cd l3 = Eval(MakeTypedTransferFunction(loop, T::kIII, "B", "B"), s);
  EXPECT_LT(std::abs(l3 - KP * Gd(s)), 1e-12 * std::abs(l3));
  const cd g1 = Eval(MakeTypedTransferFunction(loop, T::kI, "B", "angle_s"), s);
  EXPECT_LT(std::abs(g1 + G(s)), 1e-12 * std::abs(g1));
}

TEST(PlantControllerLoop, Errors) {
  PlantControllerLoop loop = Loop(LaggedController());
  EXPECT_THROW(MakeTypedTransferFunction(loop, T::kIII, "angle_s", "B"), std::invalid_argument);
  EXPECT_THROW(MakeTypedTransferFunction(loop, T::kI, "B", "B"), std::invalid_argument);
  loop.feedback_channels = {1};
  EXPECT_THROW(MakeTypedTransferFunction(loop, T::kVII, "B", "B"), std::invalid_argument);
  // sizes that do not fit
  PlantControllerLoop bad = Loop(LaggedController());
  bad.num_control_outputs = 2;
  EXPECT_THROW(ValidatePlantControllerLoop(bad), std::invalid_argument);
  // an algebraic loop: plant feedthrough 1, controller gain 1
  PlantControllerLoop alg;
  alg.plant = MakeStateSpace(Eigen::MatrixXd::Constant(1, 1, -1.0), Eigen::MatrixXd::Ones(1, 1),
                             Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Ones(1, 1));
  alg.controller = MakeStateSpace(Eigen::MatrixXd::Zero(0, 0), Eigen::MatrixXd::Zero(0, 1),
                                  Eigen::MatrixXd::Zero(1, 0), Eigen::MatrixXd::Ones(1, 1));
  alg.num_sensors = 1;
  alg.num_control_outputs = 1;
  EXPECT_THROW(MakeTypedTransferFunction(alg, T::kV, "1", "1"), std::invalid_argument);
  EXPECT_NO_THROW(MakeTypedTransferFunction(alg, T::kIII, "1", "1"));  // B cut: no loop
}

}  // namespace
}  // namespace flexdyn::linear
