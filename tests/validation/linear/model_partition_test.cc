// The report's plant/controller partition (CR-144020 III-29, III-30) and transfer-function types
// (III-49..III-63) of FlexDyn models from their controllers' roles
// (linear::LinearizeModelPlantController + MakeTypedTransferFunction(PlantControllerLoop)).
// References:
//  1. rigid rotor (J = 4 kg m^2) under a PD gain (data/rotor_pd.yaml, feedthrough: B is not a
//     state), a lead + actuator lag (data/rotor_lead_lag.yaml) and a PD split over two
//     controllers (data/rotor_two_controllers.yaml): every type in closed form from
//     G = 1/(2 J s^2) (q_z), 1/(J s) (w_z) and the H written in the model files, with the
//     block-diagram signs of docs/linear-analysis.md "Conventions" (Type I = -G, II = H,
//     III = -HG, V = -HG/(1 - HG) ...): values at test points, poles, zeros, root gains;
//  2. the existing state-space path on the same model: the closed-loop linearization with the
//     hand-written partition data/rotor_lead_lag_partition.yaml (exchange + III-49..III-63) must
//     give the same seven types (an independent algorithm: exchange transformation instead of an
//     interconnection);
//  3. hub + flexible appendage with a non-collocated tip sensor (data/hub_flex_pd.yaml): Type III
//     margins against Octave's `margin` (control 3.4.0) on the plant of data/hub_flex_plant.yaml
//     (linearized by the closed-loop path without controllers) and H written by hand
//     (../peer/model_partition_reference.m, output in ../peer/octave/hub_flex_typeIII_*.txt);
//     the model path's plant against that independent plant linearization;
//  4. the CLI end to end (tf, margins, errors).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/io/state_space_file.h"
#include "core/linear/balance.h"
#include "core/linear/eigen_analysis.h"
#include "core/linear/margins.h"
#include "core/linear/model_linearization.h"
#include "core/linear/plant_controller.h"
#include "core/linear/transfer_function.h"
#include "test_paths.h"
#include "unit/compile_text.h"
#include "unit/linear/linear_test_util.h"

namespace flexdyn::test {
namespace {

using linear::TransferFunctionType;
using T = TransferFunctionType;

std::string Data(const std::string& name) { return SourcePath("tests/validation/linear/data/" + name); }

// The in-memory request of a data file at its initial state.
linear::OperatingPointRequest Request(const std::string& file) {
  Diagnostics d;
  linear::OperatingPointRequest req;
  req.model = CompileModelFile(Data(file), &d);
  EXPECT_TRUE(req.model) << d.FormatAll();
  req.source_name = Data(file);
  return req;
}

linear::PlantControllerLoop LoadLoop(const std::string& file) {
  const linear::OperatingPointRequest req = Request(file);
  linear::PlantControllerLoop loop;
  if (!req.model) return loop;
  linear::LinearizationReport report;
  Diagnostics d;
  EXPECT_TRUE(linear::LinearizeModelPlantController(req, nullptr, &loop, &report, &d)) << d.FormatAll();
  EXPECT_TRUE(report.converged);
  return loop;
}

// c (sI - A)^-1 b + d, also for 0 states.
cd Eval(const linear::StateSpace& siso, const cd& s) {
  cd g = siso.D(0, 0);
  const Eigen::Index n = siso.A.rows();
  if (n == 0) return g;
  const Eigen::MatrixXcd M = s * Eigen::MatrixXcd::Identity(n, n) - siso.A.cast<cd>();
  const Eigen::VectorXcd x = M.fullPivLu().solve(siso.B.col(0).cast<cd>());
  return g + (siso.C.row(0).cast<cd>() * x)(0);
}

const cd kPoints[] = {cd(0, 0.3), cd(0, 2.0), cd(0.5, 1.5), cd(-0.2, 0.7), cd(3.0, -4.0)};

// |G(s) - ref(s)| <= tol |ref(s)| at the test points.
template <class F>
void ExpectMatches(const linear::StateSpace& siso, F ref, double tol, const std::string& what) {
  for (const cd& s : kPoints) {
    const cd r = ref(s);
    EXPECT_LT(std::abs(Eval(siso, s) - r), tol * std::max(std::abs(r), 1e-300)) << what << " at s = " << s;
  }
}

// ---------------------------------------------------------------- 1. closed forms, PD gain

constexpr double kJ = 4.0;

TEST(ModelPartition, RotorPdPartitionFromRoles) {
  const linear::PlantControllerLoop loop = LoadLoop("rotor_pd.yaml");
  EXPECT_EQ(loop.sensor_names(), (std::vector<std::string>{"sensor.enc.q_z", "sensor.enc.w_z"}));
  EXPECT_EQ(loop.control_output_names(), std::vector<std::string>{"load.motor.torque_z"});
  EXPECT_EQ(loop.plant.num_states(), 2);       // theta, theta_dot
  EXPECT_EQ(loop.controller.num_states(), 0);  // a pure gain
  // the controller alone: H = [-4, -3] (feedthrough)
  ASSERT_EQ(loop.controller.D.rows(), 1);
  EXPECT_NEAR(loop.controller.D(0, 0), -4.0, 1e-9);
  EXPECT_NEAR(loop.controller.D(0, 1), -3.0, 1e-9);
  EXPECT_TRUE(loop.warnings.empty());
}

TEST(ModelPartition, RotorPdAllTypesInClosedForm) {
  // G_q = 1/(2 J s^2), G_w = 1/(J s); H_q = -4, H_w = -3; HG = -(3 s + 2)/(4 s^2), L = -HG.
  const linear::PlantControllerLoop loop = LoadLoop("rotor_pd.yaml");
  const std::string B = "load.motor.torque_z", q = "sensor.enc.q_z", w = "sensor.enc.w_z";
  auto Gq = [](cd s) { return 1.0 / (2 * kJ * s * s); };
  auto Gw = [](cd s) { return 1.0 / (kJ * s); };
  auto L = [](cd s) { return (3.0 * s + 2.0) / (4.0 * s * s); };
  const double tol = 1e-8;  // Richardson linearization, ~1e-10 relative
  ExpectMatches(linear::MakeTypedTransferFunction(loop, T::kI, B, q), [&](cd s) { return -Gq(s); }, tol, "I q");
  ExpectMatches(linear::MakeTypedTransferFunction(loop, T::kI, B, w), [&](cd s) { return -Gw(s); }, tol, "I w");
  ExpectMatches(linear::MakeTypedTransferFunction(loop, T::kII, q, B), [](cd) { return cd(-4.0); }, tol, "II q");
  ExpectMatches(linear::MakeTypedTransferFunction(loop, T::kII, w, B), [](cd) { return cd(-3.0); }, tol, "II w");
  const linear::StateSpace t3 = linear::MakeTypedTransferFunction(loop, T::kIII, B, B);
  ExpectMatches(t3, L, tol, "III");
  // IV: X_ss^p / R_s^q = G_p H_q (only R_s reaches the controller)
  ExpectMatches(linear::MakeTypedTransferFunction(loop, T::kIV, q, q), [&](cd s) { return Gq(s) * -4.0; }, tol, "IV qq");
  ExpectMatches(linear::MakeTypedTransferFunction(loop, T::kIV, q, w), [&](cd s) { return Gw(s) * -4.0; }, tol, "IV wq");
  ExpectMatches(linear::MakeTypedTransferFunction(loop, T::kIV, w, q), [&](cd s) { return Gq(s) * -3.0; }, tol, "IV qw");
  // V: closed loop from R_T
  ExpectMatches(linear::MakeTypedTransferFunction(loop, T::kV, B, B), [&](cd s) { return L(s) / (1.0 + L(s)); }, tol, "V B");
  ExpectMatches(linear::MakeTypedTransferFunction(loop, T::kV, B, q), [&](cd s) { return -Gq(s) / (1.0 + L(s)); }, tol, "V q");
  ExpectMatches(linear::MakeTypedTransferFunction(loop, T::kV, B, "hinge.spin.theta3"),
                [&](cd s) { return -2.0 * Gq(s) / (1.0 + L(s)); }, tol, "V theta");
  // VI: closed loop from R_s (the controller sees X_ss + R_s): X = G H_q r/(1 - HG), B = H_q r/(1 - HG)
  ExpectMatches(linear::MakeTypedTransferFunction(loop, T::kVI, q, q), [&](cd s) { return Gq(s) * -4.0 / (1.0 + L(s)); }, tol, "VI q");
  const linear::StateSpace t6b = linear::MakeTypedTransferFunction(loop, T::kVI, q, B);
  ExpectMatches(t6b, [&](cd s) { return -4.0 / (1.0 + L(s)); }, tol, "VI B");
  EXPECT_NEAR(t6b.D(0, 0), -4.0, 1e-9);  // the gain's feedthrough
  // VII with no feedback channel = III; with B feeding back = V's B/R_T
  ExpectMatches(linear::MakeTypedTransferFunction(loop, T::kVII, B, B), L, tol, "VII none");
  linear::PlantControllerLoop fb = loop;
  fb.feedback_channels = {0};
  ExpectMatches(linear::MakeTypedTransferFunction(fb, T::kVII, B, B), [&](cd s) { return L(s) / (1.0 + L(s)); }, tol, "VII B");

  // Poles, zeros, gains of the open loop III: (3 s + 2)/(4 s^2), and of the closed loop V.
  const linear::TransferFunction tf3 = linear::CalcTransferFunction(t3);
  EXPECT_LT(RootSetDistance(tf3.poles, Roots({0.0, 0.0})), 1e-7);
  EXPECT_LT(RootSetDistance(tf3.zeros, Roots({-2.0 / 3.0})), 1e-8);
  EXPECT_NEAR(tf3.root_gain, 0.75, 1e-9);
  EXPECT_EQ(tf3.relative_degree, 1);
  const linear::TransferFunction tf5 = linear::CalcTransferFunction(linear::MakeTypedTransferFunction(loop, T::kV, B, q));
  EXPECT_LT(RootSetDistance(tf5.poles, QuadraticRoots(4, 3, 2)), 1e-9);
  EXPECT_EQ(tf5.zeros.size(), 0);
  EXPECT_NEAR(tf5.root_gain, -0.5 / 4.0, 1e-10);
  // the margins of L: crossover |3 j w + 2| = 4 w^2, PM = atan(3 w / 2) (phase -180 + atan)
  const linear::Margins m = linear::CalcMargins(t3);
  const double wc = std::sqrt((9.0 + std::sqrt(81.0 + 4 * 16 * 4)) / 32.0);
  EXPECT_NEAR(m.w_phase_margin_rad_s, wc, 1e-8);
  EXPECT_NEAR(m.phase_margin_deg, std::atan(1.5 * wc) * 180 / M_PI, 1e-7);
  EXPECT_TRUE(m.closed_loop_stable);
}

TEST(ModelPartition, ClosedLoopOfTheInterconnectionIsTheModelsClosedLoop) {
  // Reference: the engine's closed-loop linearization (LinearizeModel, controllers inside).
  for (const std::string file : {"rotor_pd.yaml", "rotor_lead_lag.yaml", "hub_flex_pd.yaml"}) {
    const linear::PlantControllerLoop loop = LoadLoop(file);
    const linear::StateSpace t5 = linear::MakeTypedTransferFunction(
        loop, T::kV, loop.control_output_names()[0], loop.control_output_names()[0]);
    const linear::OperatingPointRequest req = Request(file);
    ASSERT_TRUE(req.model);
    linear::StateSpace cl;
    linear::LinearizationReport rep;
    Diagnostics d;
    ASSERT_TRUE(linear::LinearizeModel(req, nullptr, &cl, &rep, &d)) << d.FormatAll();
    EXPECT_LT(RootSetDistance(linear::CalcEigenvalues(t5.A), linear::CalcEigenvalues(cl.A)), 1e-7) << file;
  }
}

// ------------------------------------------------------- 1b. lead + lag, two controllers

// H_q = -6 (s + 0.5)/((s + 5)(0.1 s + 1)), G_q = 1/(8 s^2): L = -H_q G_q = 7.5 (s + 0.5)/(s^2 (s + 5)(s + 10)).
cd LeadH(cd s) { return -6.0 * (s + 0.5) / ((s + 5.0) * (0.1 * s + 1.0)); }
cd LeadG(cd s) { return 1.0 / (8.0 * s * s); }

TEST(ModelPartition, RotorLeadLagAllTypesInClosedForm) {
  const linear::PlantControllerLoop loop = LoadLoop("rotor_lead_lag.yaml");
  const std::string B = "load.motor.torque_z", q = "sensor.enc.q_z";
  auto HG = [](cd s) { return LeadH(s) * LeadG(s); };
  const double tol = 1e-8;
  ExpectMatches(linear::MakeTypedTransferFunction(loop, T::kI, B, q), [](cd s) { return -LeadG(s); }, tol, "I");
  const linear::StateSpace t2 = linear::MakeTypedTransferFunction(loop, T::kII, q, B);
  ExpectMatches(t2, LeadH, tol, "II");
  const linear::StateSpace t3 = linear::MakeTypedTransferFunction(loop, T::kIII, B, B);
  ExpectMatches(t3, [&](cd s) { return -HG(s); }, tol, "III");
  ExpectMatches(linear::MakeTypedTransferFunction(loop, T::kIV, q, q), HG, tol, "IV");
  ExpectMatches(linear::MakeTypedTransferFunction(loop, T::kV, B, B), [&](cd s) { return -HG(s) / (1.0 - HG(s)); }, tol, "V B");
  ExpectMatches(linear::MakeTypedTransferFunction(loop, T::kV, B, q), [&](cd s) { return -LeadG(s) / (1.0 - HG(s)); }, tol, "V q");
  ExpectMatches(linear::MakeTypedTransferFunction(loop, T::kVI, q, q), [&](cd s) { return HG(s) / (1.0 - HG(s)); }, tol, "VI q");
  ExpectMatches(linear::MakeTypedTransferFunction(loop, T::kVI, q, B), [&](cd s) { return LeadH(s) / (1.0 - HG(s)); }, tol, "VI B");
  ExpectMatches(linear::MakeTypedTransferFunction(loop, T::kVI, q, "control.acs.act.x1"),
                [&](cd s) { return LeadH(s) / (1.0 - HG(s)); }, tol, "VI act state");
  const linear::TransferFunction tf2 = linear::CalcTransferFunction(t2);
  EXPECT_LT(RootSetDistance(tf2.poles, Roots({-5.0, -10.0})), 1e-9);
  EXPECT_LT(RootSetDistance(tf2.zeros, Roots({-0.5})), 1e-9);
  EXPECT_NEAR(tf2.root_gain, -60.0, 1e-7);
  const linear::TransferFunction tf3 = linear::CalcTransferFunction(t3);
  EXPECT_LT(RootSetDistance(tf3.poles, Roots({0.0, 0.0, -5.0, -10.0})), 1e-7);
  EXPECT_LT(RootSetDistance(tf3.zeros, Roots({-0.5})), 1e-8);
  EXPECT_NEAR(tf3.root_gain, 7.5, 1e-8);
  EXPECT_NEAR(tf3.bode_gain, 7.5 * 0.5 / 50.0, 1e-9);
  EXPECT_EQ(tf3.num_origin_poles, 2);
}

TEST(ModelPartition, TwoControllersRolesTogetherAndTypeSeven) {
  // B = [B_a = -4 q_z, B_b = -3 w_z]; the plant sees B_a + B_b (J = 4).
  const linear::PlantControllerLoop loop = LoadLoop("rotor_two_controllers.yaml");
  EXPECT_EQ(loop.sensor_names(), (std::vector<std::string>{"sensor.enc.q_z", "sensor.enc.w_z"}));
  EXPECT_EQ(loop.control_output_names(),
            (std::vector<std::string>{"load.motor_a.torque_z", "load.motor_b.torque_z"}));
  const std::string a = "load.motor_a.torque_z", b = "load.motor_b.torque_z";
  const double tol = 1e-8;
  // III: every B cut: B_a/R_T^a = kp/(J s^2) = 2/(4 s^2)
  ExpectMatches(linear::MakeTypedTransferFunction(loop, T::kIII, a, a), [](cd s) { return 2.0 / (4.0 * s * s); }, tol, "III aa");
  // cross channel: B_b/R_T^a = kd/(J s) = 3/(4 s)
  ExpectMatches(linear::MakeTypedTransferFunction(loop, T::kIII, a, b), [](cd s) { return 3.0 / (4.0 * s); }, tol, "III ba");
  // VII with the rate loop closed: B_a/R_T^a = kp/(J s^2 + kd s)
  linear::PlantControllerLoop fb = loop;
  fb.feedback_channels = {1};
  ExpectMatches(linear::MakeTypedTransferFunction(fb, T::kVII, a, a), [](cd s) { return 2.0 / (4.0 * s * s + 3.0 * s); }, tol, "VII");
  // V: B_a/R_T^a = kp/(J s^2 + kd s + kp)
  ExpectMatches(linear::MakeTypedTransferFunction(loop, T::kV, a, a), [](cd s) { return 2.0 / (4.0 * s * s + 3.0 * s + 2.0); }, tol, "V");
  // the channel is named by index too (1-based within B)
  ExpectMatches(linear::MakeTypedTransferFunction(fb, T::kVII, "R_T:" + a, "1"), [](cd s) { return 2.0 / (4.0 * s * s + 3.0 * s); }, tol, "VII idx");
}

// --------------------------------------------- 2. the state-space path on the same model

TEST(ModelPartition, SameTypesAsThePartitionFileOnTheClosedLoop) {
  // Lead + actuator lag: B = control.acs.act.x1 is a controller state, so the report's exchange
  // path (closed-loop linearization + rotor_lead_lag_partition.yaml) applies too.
  const linear::PlantControllerLoop loop = LoadLoop("rotor_lead_lag.yaml");
  const linear::OperatingPointRequest req = Request("rotor_lead_lag.yaml");
  ASSERT_TRUE(req.model);
  linear::StateSpace cl;
  linear::LinearizationReport rep;
  Diagnostics d;
  ASSERT_TRUE(linear::LinearizeModel(req, nullptr, &cl, &rep, &d)) << d.FormatAll();
  linear::PartitionSpec spec;
  ASSERT_TRUE(io::ReadPartitionFile(Data("rotor_lead_lag_partition.yaml"), &spec, &d)) << d.FormatAll();
  const linear::PlantControllerModel pc = linear::BuildPlantControllerModel(cl, spec);
  EXPECT_TRUE(pc.warnings.empty()) << pc.warnings.front();
  const std::string Bm = "load.motor.torque_z", qm = "sensor.enc.q_z";
  const std::string Bs = "control.acs.act.x1", qs = "sensor.enc.q_z";
  struct Case {
    T type;
    std::string in_m, out_m, in_s, out_s;
  };
  const Case cases[] = {
      {T::kI, Bm, qm, Bs, qs},   {T::kII, qm, Bm, qs, Bs},  {T::kIII, Bm, Bm, Bs, Bs},
      {T::kIV, qm, qm, qs, qs},  {T::kV, Bm, qm, Bs, qs},   {T::kV, Bm, Bm, Bs, Bs},
      {T::kVI, qm, qm, qs, qs},  {T::kVI, qm, Bm, qs, Bs},  {T::kVII, Bm, Bm, Bs, Bs},
      {T::kV, Bm, "control.acs.lead.x1", Bs, "control.acs.lead.x1"},
      {T::kV, Bm, "hinge.spin.theta3_dot", Bs, "hinge.spin.theta3_dot"},
  };
  for (const Case& c : cases) {
    const linear::StateSpace a = linear::MakeTypedTransferFunction(loop, c.type, c.in_m, c.out_m);
    const linear::StateSpace b = linear::MakeTypedTransferFunction(pc, c.type, c.in_s, c.out_s);
    const std::string what = "type " + linear::ToString(c.type) + " " + c.out_s;
    ExpectMatches(a, [&](cd s) { return Eval(b, s); }, 1e-8, what);
    const linear::TransferFunction ta = linear::CalcTransferFunction(a), tb = linear::CalcTransferFunction(b);
    EXPECT_LT(RootSetDistance(ta.poles, tb.poles), 1e-7) << what;
    EXPECT_LT(RootSetDistance(ta.zeros, tb.zeros), 1e-6) << what;
    EXPECT_NEAR(ta.root_gain, tb.root_gain, 1e-8 * std::abs(tb.root_gain)) << what;
    EXPECT_EQ(ta.relative_degree, tb.relative_degree) << what;
  }
}

// ------------------------------------------------- 3. flexible, non-collocated, vs Octave

std::vector<double> ReadNumbers(const std::string& path) {
  std::ifstream f(path);
  EXPECT_TRUE(f.good()) << path;
  std::vector<double> v;
  std::string tok;
  while (f >> tok) v.push_back(tok == "Inf" ? INFINITY : tok == "-Inf" ? -INFINITY : std::strtod(tok.c_str(), nullptr));
  return v;
}

TEST(ModelPartition, HubFlexPlantMatchesTheLinearizationWithoutControllers) {
  // The model path's plant (controllers cancelled inside the engine) against the ordinary
  // linearization of the same plant without `controllers:` (committed peer input).
  const linear::PlantControllerLoop loop = LoadLoop("hub_flex_pd.yaml");
  linear::StateSpace ref;
  Diagnostics d;
  ASSERT_TRUE(io::ReadStateSpaceMat(SourcePath("tests/validation/peer/hub_flex_plant.mat"), &ref, &d)) << d.FormatAll();
  ASSERT_EQ(ref.state_names, loop.plant.state_names);
  const int in = linear::ResolveChannel(ref.input_names, "load.motor.torque_z", "input");
  for (const std::string& out : loop.sensor_names()) {
    const int r = linear::ResolveChannel(ref.output_names, out, "output");
    const int p = linear::ResolveChannel(loop.plant.output_names, out, "output");
    const linear::StateSpace a = linear::SelectChannel(loop.plant, 0, p), b = linear::SelectChannel(ref, in, r);
    ExpectMatches(a, [&](cd s) { return Eval(b, s); }, 1e-8, out);
  }
  EXPECT_LT((loop.plant.A - ref.A).cwiseAbs().maxCoeff(), 1e-8 * ref.A.cwiseAbs().maxCoeff());
}

TEST(ModelPartition, HubFlexTypeThreeMarginsAgreeWithOctave) {
  const linear::PlantControllerLoop loop = LoadLoop("hub_flex_pd.yaml");
  const linear::StateSpace t3 =
      linear::MakeTypedTransferFunction(loop, T::kIII, "load.motor.torque_z", "load.motor.torque_z");
  const linear::Margins m = linear::CalcMargins(t3);
  const std::string peer = SourcePath("tests/validation/peer/octave/hub_flex_typeIII_");
  // Octave margin: [gm pm wg wp] (gm absolute, pm deg, wg the phase crossover, wp the gain crossover)
  const std::vector<double> om = ReadNumbers(peer + "margin.txt");
  ASSERT_EQ(om.size(), 4u);
  EXPECT_NEAR(m.phase_margin_deg, om[1], 1e-6 * std::abs(om[1]));
  EXPECT_NEAR(m.w_phase_margin_rad_s, om[3], 1e-7 * om[3]);
  EXPECT_NEAR(m.gain_margin, om[0], 1e-6 * om[0]);
  EXPECT_NEAR(m.w_gain_margin_rad_s, om[2], 1e-7 * om[2]);
  // Octave's poles and zeros of L and of the closed loop feedback(L, 1)
  const linear::TransferFunction tf = linear::CalcTransferFunction(t3);
  auto complex_list = [](const std::vector<double>& v) {
    Eigen::VectorXcd c(static_cast<Eigen::Index>(v.size() / 2));
    for (Eigen::Index i = 0; i < c.size(); ++i) c(i) = cd(v[2 * i], v[2 * i + 1]);
    return c;
  };
  EXPECT_LT(RootSetDistance(tf.zeros, complex_list(ReadNumbers(peer + "zeros.txt"))), 1e-6);
  EXPECT_LT(RootSetDistance(linear::CalcEigenvalues(
                                linear::MakeTypedTransferFunction(loop, T::kV, "1", "1").A),
                            complex_list(ReadNumbers(peer + "closed_loop_poles.txt"))),
            1e-7);
  // the non-collocated mode gives a finite phase crossover (a real gain margin)
  int finite = 0;
  for (const linear::PhaseCrossover& pc : m.phase_crossovers) finite += pc.asymptotic ? 0 : 1;
  EXPECT_GE(finite, 1);
}

// ------------------------------------------------------------------------- 4. the CLI

TEST(ModelPartitionCli, TfAndMarginsOnAModel) {
  std::string out;
  ASSERT_EQ(RunCli("tf " + Data("rotor_pd.yaml") +
                       " --type III --input load.motor.torque_z --output load.motor.torque_z",
                   &out), 0) << out;
  YAML::Node j = YAML::Load(out);
  EXPECT_EQ(j["type"].as<std::string>(), "III");
  EXPECT_EQ(j["input"].as<std::string>(), "R_T:load.motor.torque_z");
  EXPECT_NEAR(j["root_gain"].as<double>(), 0.75, 1e-9);  // L = (3 s + 2)/(4 s^2)
  ASSERT_EQ(j["zeros"].size(), 1u);
  EXPECT_NEAR(j["zeros"][0]["re"].as<double>(), -2.0 / 3.0, 1e-8);
  EXPECT_EQ(j["num_origin_poles"].as<int>(), 2);
  ASSERT_EQ(RunCli("margins " + Data("rotor_pd.yaml") + " --equilibrium --type III --input 1 --output 1", &out), 0) << out;
  j = YAML::Load(out);
  const double wc = std::sqrt((9.0 + std::sqrt(81.0 + 4 * 16 * 4)) / 32.0);
  EXPECT_NEAR(j["phase_margin_w_rad_s"].as<double>(), wc, 1e-8);
  EXPECT_TRUE(j["closed_loop_stable"].as<bool>());
  // Type VII with the rate controller's channel feeding back: kp/(J s^2 + kd s), a pole at -3/4
  ASSERT_EQ(RunCli("tf " + Data("rotor_two_controllers.yaml") +
                       " --type VII --feedback load.motor_b.torque_z --input load.motor_a.torque_z"
                       " --output load.motor_a.torque_z",
                   &out), 0) << out;
  j = YAML::Load(out);
  EXPECT_NEAR(j["root_gain"].as<double>(), 0.5, 1e-9);
  Eigen::VectorXcd poles(static_cast<Eigen::Index>(j["poles"].size()));
  for (size_t i = 0; i < j["poles"].size(); ++i)
    poles(static_cast<Eigen::Index>(i)) = cd(j["poles"][i]["re"].as<double>(), j["poles"][i]["im"].as<double>());
  EXPECT_LT(RootSetDistance(poles, Roots({0.0, -0.75})), 1e-8);
  // freqresp of Type I: -1/(8 s^2) = 1/(8 w^2) at s = j w
  ASSERT_EQ(RunCli("freqresp " + Data("rotor_pd.yaml") +
                       " --type I --input load.motor.torque_z --output sensor.enc.q_z --wmin 0.5 --wmax 2 --points 2",
                   &out), 0) << out;
  std::istringstream csv(out);
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header, "w_rad_s,re,im,mag_dB,phase_deg");
  std::getline(csv, row);
  double w = 0, re = 0, im = 0;
  ASSERT_EQ(std::sscanf(row.c_str(), "%lf,%lf,%lf", &w, &re, &im), 3) << out;
  EXPECT_NEAR(w, 0.5, 1e-15);
  EXPECT_NEAR(re, 0.5, 1e-9);  // -1/(8 (0.5 j)^2) = 0.5
  EXPECT_NEAR(im, 0.0, 1e-9);
}

TEST(ModelPartitionCli, SameAnswerAsThePartitionFilePath) {
  // Lead + lag: `tf MODEL --type III` (roles) and `tf MODEL --partition FILE --type III` (the
  // closed-loop linearization with the exchange) print the same poles, zeros and gains.
  std::string a, b;
  ASSERT_EQ(RunCli("tf " + Data("rotor_lead_lag.yaml") + " --type III --input 1 --output 1", &a), 0) << a;
  ASSERT_EQ(RunCli("tf " + Data("rotor_lead_lag.yaml") + " --partition " + Data("rotor_lead_lag_partition.yaml") +
                       " --type III --input 1 --output 1", &b), 0) << b;
  const YAML::Node ja = YAML::Load(a), jb = YAML::Load(b);
  EXPECT_NEAR(ja["root_gain"].as<double>(), jb["root_gain"].as<double>(), 1e-8 * 7.5);
  EXPECT_NEAR(ja["root_gain"].as<double>(), 7.5, 1e-8);
  ASSERT_EQ(ja["zeros"].size(), jb["zeros"].size());
  EXPECT_NEAR(ja["zeros"][0]["re"].as<double>(), jb["zeros"][0]["re"].as<double>(), 1e-8);
  EXPECT_EQ(ja["relative_degree"].as<int>(), 3);
}

TEST(ModelPartitionCli, Errors) {
  std::string out;
  // no controllers
  EXPECT_NE(RunCli("tf " + Data("hub_flex_plant.yaml") + " --type III --input 1 --output 1", &out), 0);
  EXPECT_NE(out.find("the model has no controllers"), std::string::npos) << out;
  // an input that is not a control output
  EXPECT_NE(RunCli("tf " + Data("rotor_pd.yaml") + " --type III --input sensor.enc.q_z --output 1", &out), 0);
  EXPECT_NE(out.find("unknown control output (R_T channel) 'sensor.enc.q_z'"), std::string::npos) << out;
  EXPECT_NE(out.find("load.motor.torque_z"), std::string::npos) << out;  // lists the choices
  // --feedback only with VII
  EXPECT_NE(RunCli("tf " + Data("rotor_pd.yaml") + " --type III --feedback 1 --input 1 --output 1", &out), 0);
  EXPECT_NE(out.find("--feedback is used with --type VII"), std::string::npos) << out;
}

}  // namespace
}  // namespace flexdyn::test
