// Tests core/linear/plant_controller.cc (CR-144020 III-22..III-30, III-49..III-63). Reference: a
// flexible spacecraft under a filtered PD law with an actuator lag, whose plant G, controller H,
// open loop GH and closed loop G/(1+GH) are written in closed form below; the similarity
// invariance of the spectrum (the report's proof after III-24); and the report's augmented
// determinant as a second zero algorithm on the typed systems.

#include "core/linear/plant_controller.h"

#include <gtest/gtest.h>

#include "core/linear/augmented_determinant.h"
#include "core/linear/balance.h"
#include "core/linear/transfer_function.h"
#include "unit/linear/linear_test_util.h"

namespace flexdyn::linear {
namespace {

using test::cd;

struct Params {
  double J = 5.0, wf = 3.0, zeta = 0.02, pa = 0.6, ps = 0.4;
  double a = 8.0;    // rate filter pole
  double tau = 0.05; // actuator lag
  double Kp = 2.0, Kd = 6.0;
};

// States [theta, theta_dot, eta, eta_dot, delta, B]; outputs angle_s, rate_s.
StateSpace ClosedLoop(const Params& p) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(6, 6);
  A(0, 1) = 1;
  A(1, 5) = 1 / p.J;
  A(2, 3) = 1;
  A(3, 2) = -p.wf * p.wf;
  A(3, 3) = -2 * p.zeta * p.wf;
  A(3, 5) = p.pa;
  A(4, 4) = -p.a;
  A(4, 1) = p.a;
  A(4, 3) = p.a * p.ps;
  A(5, 5) = -1 / p.tau;
  A(5, 0) = -p.Kp / p.tau;
  A(5, 2) = -p.Kp * p.ps / p.tau;
  A(5, 4) = -p.Kd / p.tau;
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(2, 6);
  C(0, 0) = 1;
  C(0, 2) = p.ps;
  C(1, 1) = 1;
  C(1, 3) = p.ps;
  StateSpace sys = MakeStateSpace(A, Eigen::MatrixXd::Zero(6, 0), C, Eigen::MatrixXd::Zero(2, 0));
  sys.state_names = {"theta", "theta_dot", "eta", "eta_dot", "delta", "B"};
  sys.output_names = {"angle_s", "rate_s"};
  return sys;
}

PartitionSpec Spec() {
  PartitionSpec s;
  s.plant_states = {"theta", "theta_dot", "eta", "eta_dot"};
  s.controller_states = {"delta"};
  s.control_output_states = {"B"};
  s.sensor_outputs = {"angle_s", "rate_s"};
  return s;
}

TEST(Exchange, PivotSearchAndSimilarity) {
  const Params p;
  const StateSpace sys = ClosedLoop(p);
  const ExchangeTransformation ex = CalcExchangeTransformation(sys.C);
  // |1| > |ps| in both rows: theta and theta_dot are exchanged, eta and eta_dot survive
  ASSERT_EQ(ex.eliminated.size(), 2u);
  EXPECT_EQ(ex.eliminated[0], 0);
  EXPECT_EQ(ex.eliminated[1], 1);
  EXPECT_EQ(ex.retained, (std::vector<int>{2, 3, 4, 5}));
  EXPECT_LT((ex.R * ex.R_inv - Eigen::MatrixXd::Identity(6, 6)).norm(), 1e-15);
  const Eigen::MatrixXd Az = ex.R_inv * sys.A * ex.R;
  EXPECT_LT(test::RootSetDistance(CalcEigenvalues(Az), CalcEigenvalues(sys.A)), 1e-12);
  // dependent rows are rejected
  Eigen::MatrixXd dep(2, 6);
  dep << sys.C.row(0), 2.0 * sys.C.row(0);
  EXPECT_THROW(CalcExchangeTransformation(dep), std::invalid_argument);
}

TEST(Partition, StructureAndNames) {
  const PlantControllerModel pc = BuildPlantControllerModel(ClosedLoop(Params()), Spec());
  EXPECT_TRUE(pc.exchanged);
  EXPECT_EQ(pc.num_plant, 2);
  EXPECT_EQ(pc.num_sensors, 2);
  EXPECT_EQ(pc.num_controller, 1);
  EXPECT_EQ(pc.num_control_outputs, 1);
  EXPECT_EQ(pc.z.state_names, (std::vector<std::string>{"eta", "eta_dot", "angle_s", "rate_s", "delta", "B"}));
  EXPECT_TRUE(pc.warnings.empty()) << pc.warnings.front();
  // a state in two groups, or in none
  PartitionSpec bad = Spec();
  bad.controller_states.push_back("theta");
  EXPECT_THROW(BuildPlantControllerModel(ClosedLoop(Params()), bad), std::invalid_argument);
  PartitionSpec missing = Spec();
  missing.controller_states.clear();
  EXPECT_THROW(BuildPlantControllerModel(ClosedLoop(Params()), missing), std::invalid_argument);
  // a controller that reads a plant state directly violates III-29 and is reported
  StateSpace direct = ClosedLoop(Params());
  direct.A(4, 2) = 1.0;  // delta depends on eta
  const PlantControllerModel w = BuildPlantControllerModel(direct, Spec());
  EXPECT_FALSE(w.warnings.empty());
}

TEST(TypedTransferFunctions, MatchTheBlockDiagramClosedForm) {
  const Params p;
  const PlantControllerModel pc = BuildPlantControllerModel(ClosedLoop(p), Spec());
  auto G = [&](cd s) { return 1.0 / (p.J * s * s) + p.pa * p.ps / (s * s + 2 * p.zeta * p.wf * s + p.wf * p.wf); };
  auto H1 = [&](cd s) { return -p.Kp / (p.tau * s + 1.0); };                       // B / angle_s
  auto H2 = [&](cd s) { return -p.Kd * p.a / ((s + p.a) * (p.tau * s + 1.0)); };   // B / rate_s
  auto L = [&](cd s) { return -(H1(s) * G(s) + H2(s) * s * G(s)); };               // loop, 1 + L = 0
  struct Case {
    TransferFunctionType type;
    std::string in, out;
    std::function<cd(cd)> ref;
  };
  const std::vector<Case> cases = {
      {TransferFunctionType::kI, "B", "angle_s", [&](cd s) { return -G(s); }},
      {TransferFunctionType::kI, "B", "rate_s", [&](cd s) { return -s * G(s); }},
      {TransferFunctionType::kII, "angle_s", "B", H1},
      {TransferFunctionType::kII, "rate_s", "B", H2},
      {TransferFunctionType::kIII, "B", "B", L},
      {TransferFunctionType::kIV, "angle_s", "angle_s", [&](cd s) { return G(s) * H1(s); }},
      {TransferFunctionType::kV, "B", "angle_s", [&](cd s) { return -G(s) / (1.0 + L(s)); }},
      {TransferFunctionType::kVI, "angle_s", "angle_s", [&](cd s) { return G(s) * H1(s) / (1.0 + L(s)); }},
      {TransferFunctionType::kVII, "B", "B", L},  // no feedback channel given: same as III
  };
  for (const Case& c : cases) {
    const StateSpace siso = MakeTypedTransferFunction(pc, c.type, c.in, c.out);
    const TransferFunction tf = CalcTransferFunction(siso);
    for (const cd s : {cd(0.2, 0.7), cd(-0.5, 3.1), cd(1.0, 9.0)}) {
      const cd ref = c.ref(s);
      EXPECT_LT(std::abs(EvalFactors(tf, s) - ref), 1e-9 * std::abs(ref))
          << ToString(c.type) << " " << c.out << "/" << c.in << " at " << s;
    }
    // the report's augmented determinant gives the same zeros and gain (output = state p)
    Eigen::Index p_state = 0;
    siso.C.row(0).cwiseAbs().maxCoeff(&p_state);
    const AugmentedDeterminantZeros ad =
        CalcAugmentedDeterminantZeros(siso.A, siso.B.col(0), static_cast<int>(p_state));
    EXPECT_LT(test::RootSetDistance(ad.zeros, tf.zeros), 1e-7) << ToString(c.type) << " " << c.out << "/" << c.in << " " << ad.zeros.transpose() << " | " << tf.zeros.transpose();
    EXPECT_NEAR(ad.root_gain, tf.root_gain, 1e-9 * std::abs(tf.root_gain)) << ToString(c.type);
  }
  // Type V poles are the closed-loop eigenvalues
  const TransferFunction v = CalcTransferFunction(MakeTypedTransferFunction(pc, TransferFunctionType::kV, "1", "1"));
  EXPECT_LT(test::RootSetDistance(v.poles, CalcEigenvalues(ClosedLoop(p).A)), 1e-10);
}

TEST(TypedTransferFunctions, QuasiOpenLoopTypeVIIWithOneChannelFeedingBack) {
  // Two rigid axes coupled by a product of inertia, J theta'' = u, each with a PD law through an
  // actuator lag: B_i' = (-B_i - Kp angle_i - Kd rate_i)/tau. Type VII B2/R_T2 with only channel 1
  // feeding back; reference: the block diagram with u = [B1; -R], X = G u, B = H X solved at s.
  const double J11 = 3.0, J12 = 0.8, J22 = 2.0, Kp = 1.5, Kd = 4.0, tau = 0.1;
  Eigen::Matrix2d Jm;
  Jm << J11, J12, J12, J22;
  const Eigen::Matrix2d Ji = Jm.inverse();
  // states theta1, theta2, omega1, omega2, B1, B2
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(6, 6);
  A(0, 2) = 1;
  A(1, 3) = 1;
  A.block(2, 4, 2, 2) = Ji;
  for (int i = 0; i < 2; ++i) {
    A(4 + i, 4 + i) = -1 / tau;
    A(4 + i, i) = -Kp / tau;
    A(4 + i, 2 + i) = -Kd / tau;
  }
  StateSpace sys = MakeStateSpace(A, Eigen::MatrixXd::Zero(6, 0), Eigen::MatrixXd::Identity(6, 6).topRows(4),
                                  Eigen::MatrixXd::Zero(4, 0));
  sys.state_names = {"theta1", "theta2", "omega1", "omega2", "B1", "B2"};
  sys.output_names = {"a1", "a2", "r1", "r2"};
  PartitionSpec spec;
  spec.plant_states = {"theta1", "theta2", "omega1", "omega2"};
  spec.control_output_states = {"B1", "B2"};
  spec.sensor_outputs = {"a1", "a2", "r1", "r2"};
  spec.feedback_channels = {"B1"};
  const PlantControllerModel pc = BuildPlantControllerModel(sys, spec);
  EXPECT_EQ(pc.num_plant, 0);
  EXPECT_TRUE(pc.warnings.empty());
  const TransferFunction tf = CalcTransferFunction(MakeTypedTransferFunction(pc, TransferFunctionType::kVII, "B2", "B2"));
  for (const cd s : {cd(0.4, 0.9), cd(-0.3, 2.5)}) {
    const Eigen::Matrix2cd G = Ji.cast<cd>() / (s * s);                 // torques -> angles
    const cd h = -(Kp + Kd * s) / (tau * s + 1.0);                      // angle_i -> B_i
    // B1 = h (G u)_1, u = [B1; -R]  =>  B1 = -h G12 R / (1 - h G11)
    const cd B1 = -h * G(0, 1) / (1.0 - h * G(0, 0));
    const cd ref = h * (G(1, 0) * B1 - G(1, 1));                        // B2 per unit R
    EXPECT_LT(std::abs(EvalFactors(tf, s) - ref), 1e-10 * std::abs(ref)) << s;
  }
  // with no feedback channel it reduces to the open loop of axis 2 alone (Type III)
  const TransferFunction iii = CalcTransferFunction(MakeTypedTransferFunction(pc, TransferFunctionType::kIII, "B2", "B2"));
  const cd s(0.4, 0.9);
  const cd ref3 = (Kp + Kd * s) / (tau * s + 1.0) * Ji(1, 1) / (s * s);
  EXPECT_LT(std::abs(EvalFactors(iii, s) - ref3), 1e-10 * std::abs(ref3));
}

TEST(TypedTransferFunctions, ParseAndErrors) {
  EXPECT_EQ(ParseTransferFunctionType("IV"), TransferFunctionType::kIV);
  EXPECT_EQ(ParseTransferFunctionType("7"), TransferFunctionType::kVII);
  EXPECT_THROW(ParseTransferFunctionType("VIII"), std::invalid_argument);
  const PlantControllerModel pc = BuildPlantControllerModel(ClosedLoop(Params()), Spec());
  EXPECT_THROW(MakeTypedTransferFunction(pc, TransferFunctionType::kI, "B", "B"), std::invalid_argument);
  EXPECT_THROW(MakeTypedTransferFunction(pc, TransferFunctionType::kII, "nosuch", "B"), std::invalid_argument);
}

}  // namespace
}  // namespace flexdyn::linear
