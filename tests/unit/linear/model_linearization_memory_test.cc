// Unit tests of the in-memory entry points of core/linear/model_linearization.h: a model compiled
// from YAML text (no file) linearizes to the same A, B, C, D as `flexdyn-cli linearize` on the
// same text written to a file (two routes through the program: the test's in-memory request and
// the CLI's file reading, compared per operating-point kind), and a spring-mass against its
// closed form (A = [0 1; -k/m -c/m], B = [0; 1/m], eigenvalues -c/2m +- i sqrt(k/m - (c/2m)^2)).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <memory>
#include <string>
#include <thread>

#include "core/io/state_space_file.h"
#include "core/linear/eigen_analysis.h"
#include "core/linear/model_linearization.h"
#include "core/model/model.h"
#include "test_paths.h"
#include "unit/compile_text.h"

namespace flexdyn::linear {
namespace {

using test::CompileModelText;
using test::RunCli;
using test::ScratchPath;

// Cart of m = 2 kg on a track along x with a spring k = 50 N/m (and a damper c), a sensor on it.
std::string SpringMass(double c) {
  return R"(flexdyn_model: 1
name: spring_mass
bodies:
  - {name: cart, mass: 2 kg, inertia: {xx: 0.01, yy: 0.01, zz: 0.01}}
hinges:
  - name: track
    p: {body: inertial}
    q: {body: cart}
    type: prismatic
    axis: 1
    coordinates:
      x: {initial: 0.1, spring: {stiffness: 50 N/m, damping: )" +
         std::to_string(c) + R"( N s/m}}
sensors:
  - {name: tip, body: cart, position: [0.2, 0, 0]}
)";
}

// Compound pendulum in gravity (as in model_linearization_test.cc), with a sensor on the bob.
const char* kPendulum = R"(flexdyn_model: 1
name: pendulum
bodies:
  - {name: bob, mass: 2 kg, center_of_mass: [0, 0, -0.8], inertia: {xx: 1.38, yy: 1.38, zz: 0.02}}
hinges:
  - name: pivot
    p: {body: inertial}
    q: {body: bob}
    type: revolute
    axis: 1
    coordinates:
      theta1: {initial: 0.3}
sensors:
  - {name: bob_sensor, body: bob, position: [0, 0, -0.8]}
environment:
  uniform_gravity: [0, 0, -9.81]
)";

// Largest entry difference relative to max(1, largest |entry| of a).
double RelativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return 1.0;
  if (a.size() == 0) return 0.0;
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, a.cwiseAbs().maxCoeff());
}

void ExpectSameSystem(const StateSpace& memory, const StateSpace& cli) {
  EXPECT_EQ(memory.state_names, cli.state_names);
  EXPECT_EQ(memory.input_names, cli.input_names);
  EXPECT_EQ(memory.output_names, cli.output_names);
  // The same computation on the same operating point; the JSON numbers round-trip (%.17g), so
  // only the order of floating-point operations could differ: 1e-14 is round-off.
  EXPECT_LE(RelativeDifference(memory.A, cli.A), 1e-14) << memory.A << "\n\n" << cli.A;
  EXPECT_LE(RelativeDifference(memory.B, cli.B), 1e-14);
  EXPECT_LE(RelativeDifference(memory.C, cli.C), 1e-14);
  EXPECT_LE(RelativeDifference(memory.D, cli.D), 1e-14);
}

// `flexdyn-cli linearize FILE <options>` on `text` written to a file, read back from its JSON.
StateSpace LinearizeWithCli(const std::string& name, const std::string& text, const std::string& options) {
  const std::string path = ScratchPath(name + ".yaml");
  std::ofstream(path) << text;
  const std::string json = ScratchPath(name + ".json");
  std::string out;
  EXPECT_EQ(RunCli("linearize " + path + " " + options + " --out " + json, &out), 0) << out;
  StateSpace sys;
  Diagnostics d;
  EXPECT_TRUE(io::ReadStateSpaceJson(json, &sys, &d)) << d.FormatAll();
  return sys;
}

StateSpace LinearizeInMemory(const OperatingPointRequest& request) {
  StateSpace sys;
  Diagnostics d;
  LinearizationReport report;
  EXPECT_TRUE(LinearizeModel(request, nullptr, &sys, &report, &d)) << d.FormatAll();
  EXPECT_TRUE(report.converged);
  return sys;
}

TEST(ModelLinearizationInMemory, SameSystemAsTheCliOnTheSameText) {
  Diagnostics d;
  OperatingPointRequest req;
  // Initial state.
  const std::string spring_mass = SpringMass(0.4);
  req.model = CompileModelText(spring_mass, &d, "spring_mass.yaml");
  ASSERT_TRUE(req.model) << d.FormatAll();
  ExpectSameSystem(LinearizeInMemory(req), LinearizeWithCli("memory_spring_mass", spring_mass, ""));
  // Equilibrium (the pendulum hangs down; the search moves the state).
  req.model = CompileModelText(kPendulum, &d, "pendulum.yaml");
  ASSERT_TRUE(req.model) << d.FormatAll();
  req.kind = OperatingPointRequest::Kind::kEquilibrium;
  const StateSpace eq = LinearizeInMemory(req);
  ExpectSameSystem(eq, LinearizeWithCli("memory_pendulum", kPendulum, "--equilibrium"));
  // A given state (in memory) and the same state in a --state file.
  req.kind = OperatingPointRequest::Kind::kGivenState;
  req.state = Eigen::Vector2d(0.7, -0.2);
  const std::string state_file = ScratchPath("memory_pendulum_state.txt");
  std::ofstream(state_file) << "0.7\n-0.2\n";
  const StateSpace given = LinearizeInMemory(req);
  ExpectSameSystem(given, LinearizeWithCli("memory_pendulum", kPendulum, "--state " + state_file));
  EXPECT_GT(RelativeDifference(given.A, eq.A), 1e-3);  // a different operating point indeed
  // A time of the nonlinear run of the in-memory model.
  req.kind = OperatingPointRequest::Kind::kAtTime;
  req.at_time_s = 0.5;
  ExpectSameSystem(LinearizeInMemory(req), LinearizeWithCli("memory_pendulum", kPendulum, "--at-time 0.5"));
}

TEST(ModelLinearizationInMemory, SpringMassMatchesClosedForm) {
  const double m = 2.0, k = 50.0;
  for (const double c : {0.0, 0.4}) {
    Diagnostics d;
    OperatingPointRequest req;
    req.model = CompileModelText(SpringMass(c), &d, "spring_mass.yaml");
    ASSERT_TRUE(req.model) << d.FormatAll();
    const StateSpace sys = LinearizeInMemory(req);
    ASSERT_EQ(sys.num_states(), 2);
    ASSERT_EQ(sys.state_names, (std::vector<std::string>{"hinge.track.x", "hinge.track.x_dot"}));
    Eigen::Matrix2d A_ref;
    A_ref << 0, 1, -k / m, -c / m;
    // Richardson extrapolation of a linear f: exact to round-off (~1e-12 of k/m = 25).
    EXPECT_LT((sys.A - A_ref).cwiseAbs().maxCoeff(), 1e-9 * (k / m)) << sys.A;
    const auto it = std::find(sys.input_names.begin(), sys.input_names.end(), "force.hinge.track.x");
    ASSERT_NE(it, sys.input_names.end());
    const Eigen::Index u = it - sys.input_names.begin();
    EXPECT_NEAR(sys.B(0, u), 0.0, 1e-12);
    EXPECT_NEAR(sys.B(1, u), 1.0 / m, 1e-10);
    // Eigenvalues: -c/2m +- i sqrt(k/m - (c/2m)^2), i.e. +-i sqrt(k/m) undamped.
    const double sigma = c / (2 * m), wd = std::sqrt(k / m - sigma * sigma);
    std::vector<Mode> modes = CalcModes(sys, false);
    ASSERT_EQ(modes.size(), 2u);
    std::sort(modes.begin(), modes.end(),
              [](const Mode& a, const Mode& b) { return a.eigenvalue.imag() < b.eigenvalue.imag(); });
    EXPECT_NEAR(modes[0].eigenvalue.real(), -sigma, 1e-9);
    EXPECT_NEAR(modes[0].eigenvalue.imag(), -wd, 1e-9 * wd);
    EXPECT_NEAR(modes[1].eigenvalue.real(), -sigma, 1e-9);
    EXPECT_NEAR(modes[1].eigenvalue.imag(), wd, 1e-9 * wd);
    EXPECT_NEAR(modes[1].wn_rad_s, std::sqrt(k / m), 1e-9);
  }
}

TEST(ModelLinearizationInMemory, TwoThreadsShareOneModel) {
  // The request holds a shared immutable Model; two linearizations of it may run at once.
  Diagnostics d;
  OperatingPointRequest req;
  req.model = CompileModelText(kPendulum, &d, "pendulum.yaml");
  ASSERT_TRUE(req.model) << d.FormatAll();
  req.kind = OperatingPointRequest::Kind::kEquilibrium;
  StateSpace a, b;
  Diagnostics da, db;
  bool ok_a = false, ok_b = false;
  std::thread ta([&]() { ok_a = LinearizeModel(req, nullptr, &a, nullptr, &da); });
  std::thread tb([&]() { ok_b = LinearizeModel(req, nullptr, &b, nullptr, &db); });
  ta.join();
  tb.join();
  ASSERT_TRUE(ok_a) << da.FormatAll();
  ASSERT_TRUE(ok_b) << db.FormatAll();
  EXPECT_EQ(a.A, b.A);
  EXPECT_EQ(a.C, b.C);
}

}  // namespace
}  // namespace flexdyn::linear
