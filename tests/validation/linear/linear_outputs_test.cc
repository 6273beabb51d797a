// The linear model's signal outputs (docs/linear-analysis.md "FlexDyn models as plants"): the
// monitors H_x..H_z, L_x..L_z, energy, and of quaternion hinges the components q_w..q_z, the Euler
// angles theta1..3 and the rotation vector phi_x..phi_z. Reference: fourth-order central
// differences of the nonlinear output function y = g(t, z, u) at the same operating point (the
// engine's own function, in memory), against the C and D rows that `flexdyn-cli linearize MODEL
// --at-time T --method M` writes, for both methods. The points are off equilibrium (a flexible
// beam spinning on a prescribed hub at t = 0.7 s, a rigid body tumbling near its intermediate
// axis at t = 2 s), so that the energy row is not zero to first order.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/io/state_space_file.h"
#include "core/linear/model_linearization.h"
#include "test_paths.h"
#include "unit/compile_text.h"

namespace flexdyn::test {
namespace {

struct Case {
  const char* model;
  double at_time_s;
  std::vector<std::string> required_outputs;
};

// d g / d [z; u] by the five-point central difference, h = 1e-3 max(1, |v_j|) (truncation
// h^4 f^(5) / 30 ~ 1e-12 relative, round-off ~ 1e-13 / h).
Eigen::MatrixXd CentralDifferences(const linear::ModelLinearizationProblem& p) {
  const Eigen::Index n = p.x0.size(), m = p.u0.size();
  Eigen::VectorXd v0(n + m);
  v0 << p.x0, p.u0;
  auto g = [&](const Eigen::VectorXd& v) {
    Eigen::VectorXd x_dot, y;
    p.f(p.t, v.head(n), v.tail(m), &x_dot, &y);
    return y;
  };
  const Eigen::Index ny = g(v0).size();
  Eigen::MatrixXd J(ny, n + m);
  for (Eigen::Index j = 0; j < n + m; ++j) {
    const double h = 1e-3 * std::max(1.0, std::abs(v0(j)));
    auto at = [&](double k) {
      Eigen::VectorXd v = v0;
      v(j) += k * h;
      return g(v);
    };
    J.col(j) = (at(-2) - 8.0 * at(-1) + 8.0 * at(1) - at(2)) / (12.0 * h);
  }
  return J;
}

void CheckSignalRows(const Case& c) {
  SCOPED_TRACE(c.model);
  const std::string path = SourcePath(std::string("samples/") + c.model + ".yaml");
  Diagnostics d;
  linear::OperatingPointRequest request;
  request.model = CompileModelFile(path, &d);
  ASSERT_TRUE(request.model) << d.FormatAll();
  request.kind = linear::OperatingPointRequest::Kind::kAtTime;
  request.at_time_s = c.at_time_s;
  linear::ModelLinearizationProblem p;
  ASSERT_TRUE(linear::MakeModelLinearizationProblem(request, &p, &d)) << d.FormatAll();
  const Eigen::MatrixXd ref = CentralDifferences(p);
  const Eigen::Index n = p.x0.size();
  for (const std::string& name : c.required_outputs)
    EXPECT_NE(std::find(p.output_names.begin(), p.output_names.end(), name), p.output_names.end()) << name;
  // Off equilibrium: the energy changes to first order.
  const auto energy = std::find(p.output_names.begin(), p.output_names.end(), "energy");
  ASSERT_NE(energy, p.output_names.end());
  EXPECT_GT(ref.row(energy - p.output_names.begin()).cwiseAbs().maxCoeff(), 1.0);
  // Measured worst row (relative to the row's largest entry): Richardson 4e-11 (rigid tumbler
  // H_z, the five-point reference's own error is ~1e-12), the report's method 5e-8 (spinning
  // beam energy and H_z; 1e2 to 1e6 off before its per-element step choice).
  const struct {
    const char* method;
    double tolerance;
  } methods[] = {{"richardson", 1e-8}, {"report", 1e-6}};
  for (const auto& method : methods) {
    SCOPED_TRACE(method.method);
    const std::string json = ScratchPath(std::string("linear_outputs_") + c.model + "_" + method.method + ".json");
    std::string out;
    ASSERT_EQ(RunCli("linearize " + path + " --at-time " + std::to_string(c.at_time_s) + " --method " +
                         method.method + " --out " + json,
                     &out),
              0)
        << out;
    linear::StateSpace sys;
    ASSERT_TRUE(io::ReadStateSpaceJson(json, &sys, &d)) << d.FormatAll();
    ASSERT_EQ(sys.output_names, p.output_names);
    ASSERT_EQ(sys.C.cols(), n);
    Eigen::MatrixXd CD(sys.C.rows(), sys.C.cols() + sys.D.cols());
    CD << sys.C, sys.D;
    ASSERT_EQ(CD.rows(), ref.rows());
    ASSERT_EQ(CD.cols(), ref.cols());
    double worst = 0.0;
    for (Eigen::Index i = n; i < CD.rows(); ++i) {  // the signal rows, after z itself
      const double scale = std::max(ref.row(i).cwiseAbs().maxCoeff(), 1e-12);
      const double dev = (CD.row(i) - ref.row(i)).cwiseAbs().maxCoeff() / scale;
      worst = std::max(worst, dev);
      EXPECT_LT(dev, method.tolerance) << sys.output_names[static_cast<size_t>(i)] << ": C/D row "
                                       << CD.row(i) << "\n  central differences " << ref.row(i);
    }
    char worst_text[32];
    std::snprintf(worst_text, sizeof worst_text, "%.3g", worst);
    ::testing::Test::RecordProperty(std::string(c.model) + "_" + method.method + "_worst_row", worst_text);
  }
}

TEST(LinearOutputs, SpinningBeamMonitorRowsMatchCentralDifferences) {
  CheckSignalRows({"spinning_beam", 0.7, {"H_x", "H_y", "H_z", "L_x", "L_y", "L_z", "energy"}});
}

TEST(LinearOutputs, TumblerAttitudeAndMonitorRowsMatchCentralDifferences) {
  CheckSignalRows({"rigid_tumbler",
                   2.0,
                   {"hinge.orbit.q_w", "hinge.orbit.theta2", "hinge.orbit.phi_x", "hinge.orbit.phi_y",
                    "hinge.orbit.phi_z", "H_x", "H_z", "L_y", "energy"}});
}

}  // namespace
}  // namespace flexdyn::test
