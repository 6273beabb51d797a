// The signal outputs of a model's linearization (core/linear/model_linearization.cc): the rotation
// vector hinge.<h>.phi_x..z of a quaternion hinge (reference: phi = angle * axis of the quaternion
// given, by construction), and the Euler angles of a quaternion hinge left out at the sequence's
// gimbal lock only (reference: a symmetric sequence is singular at theta2 = 0), and a PD law on phi
// (reference: the poles of I s^2 + kd s + kp).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>

#include "core/linear/model_linearization.h"
#include "test_paths.h"
#include "unit/compile_text.h"

namespace flexdyn::linear {
namespace {

using test::CompileModelText;

std::string Body(const std::string& attitude) {
  return R"(flexdyn_model: 1
name: free_body
bodies:
  - {name: b, mass: 3 kg, inertia: {xx: 3, yy: 4, zz: 5}}
hinges:
  - name: f
    p: {body: inertial}
    q: {body: b}
    type: free
    sequence: "313"
)" + attitude;
}

int Find(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

// phi of q_PQ = (cos(a/2), sin(a/2) n) read from the linear model's output function at x0.
Eigen::Vector3d RotationVectorOutput(double a, const Eigen::Vector3d& n, double sign) {
  Diagnostics d;
  const Eigen::Vector4d q = sign * Eigen::Vector4d(std::cos(a / 2), std::sin(a / 2) * n(0),
                                                   std::sin(a / 2) * n(1), std::sin(a / 2) * n(2));
  char text[256];
  std::snprintf(text, sizeof text, "    initial_attitude: {quaternion: [%.17g, %.17g, %.17g, %.17g]}\n",
                q(0), q(1), q(2), q(3));
  OperatingPointRequest req;
  req.model = CompileModelText(Body(text), &d, "free_body.yaml");
  EXPECT_TRUE(req.model) << d.FormatAll();
  if (!req.model) return Eigen::Vector3d::Constant(NAN);
  ModelLinearizationProblem p;
  EXPECT_TRUE(MakeModelLinearizationProblem(req, &p, &d)) << d.FormatAll();
  Eigen::VectorXd x_dot, y;
  p.f(p.t, p.x0, p.u0, &x_dot, &y);
  const int i = Find(p.output_names, "hinge.f.phi_x");
  EXPECT_GE(i, 0);
  if (i < 0) return Eigen::Vector3d::Constant(NAN);
  EXPECT_EQ(p.output_names[static_cast<size_t>(i) + 2], "hinge.f.phi_z");
  return y.segment<3>(i);
}

TEST(ModelLinearOutputs, RotationVectorIsAngleTimesAxis) {
  const Eigen::Vector3d n(1.0 / 3, 2.0 / 3, 2.0 / 3);
  for (double a : {1e-9, 0.3, 2.5, 3.1}) {
    SCOPED_TRACE(a);
    EXPECT_LT((RotationVectorOutput(a, n, 1.0) - a * n).norm(), 1e-14 * std::max(a, 1.0));
    // -q is the same attitude
    EXPECT_LT((RotationVectorOutput(a, n, -1.0) - a * n).norm(), 1e-14 * std::max(a, 1.0));
  }
  // an angle beyond pi is the shorter rotation the other way round: |phi| <= pi
  EXPECT_LT((RotationVectorOutput(4.0, n, 1.0) + (2 * M_PI - 4.0) * n).norm(), 1e-14);
  EXPECT_EQ(RotationVectorOutput(0.0, n, 1.0), Eigen::Vector3d::Zero());
}

TEST(ModelLinearOutputs, EulerAnglesOfQuaternionHingesOnlyAwayFromGimbalLock) {
  for (const bool locked : {true, false}) {
    SCOPED_TRACE(locked);
    Diagnostics d;
    OperatingPointRequest req;
    // 313 at theta2 = 0 is the sequence's singularity; theta2 = 0.5 rad is far from it.
    req.model = CompileModelText(
        Body(locked ? "    coordinates: {theta3: {rate: 0.2}}\n"
                    : "    coordinates: {theta2: {initial: 0.5}, theta3: {rate: 0.2}}\n"),
        &d, "free_body.yaml");
    ASSERT_TRUE(req.model) << d.FormatAll();
    ModelLinearizationProblem p;
    ASSERT_TRUE(MakeModelLinearizationProblem(req, &p, &d)) << d.FormatAll();
    for (const char* c : {"theta1", "theta2", "theta3"})
      EXPECT_EQ(Find(p.output_names, std::string("hinge.f.") + c) >= 0, !locked) << c;
    // the attitude outputs that have no singularity there
    for (const char* name : {"hinge.f.phi_x", "hinge.f.q_w", "H_x", "energy"})
      EXPECT_GE(Find(p.output_names, name), 0) << name;
    EXPECT_LT(Find(p.output_names, "closure_error"), 0);  // an RMS, no derivative at 0
  }
}

// A PD law on the rotation vector, torque = -kp phi - kd w_PQ_Q (kp = 1 N m/rad, kd = 2 N m s/rad),
// on a body with I = diag(3, 4, 5) kg m^2 started 45 deg away: the controller reads phi, the
// equilibrium search brings the attitude to phi = 0, and there the closed loop's attitude poles
// are the roots of I s^2 + kd s + kp per axis (phi = dtheta to first order at q_PQ = 1).
TEST(ModelLinearOutputs, ControllerOnRotationVectorHasThePdPoles) {
  const char* kText = R"(flexdyn_model: 1
name: phi_pd
bodies:
  - {name: b, mass: 3 kg, inertia: {xx: 3, yy: 4, zz: 5}}
hinges:
  - name: f
    p: {body: inertial}
    q: {body: b}
    type: free
    initial_attitude: {quaternion: [0.9233805168766388, 0.3077935056255463, 0.20519567041703084, 0.10259783520851542]}
controllers:
  - name: pd
    blocks:
      - {name: p, type: gain, gain: -1, input: [hinge.f.phi_x, hinge.f.phi_y, hinge.f.phi_z]}
      - {name: d, type: gain, gain: -2, input: [hinge.f.w_x, hinge.f.w_y, hinge.f.w_z]}
      - {name: u, type: sum, input: [p, d], signs: "++"}
    outputs:
      hinge.f.w_x.torque: "u[0]"
      hinge.f.w_y.torque: "u[1]"
      hinge.f.w_z.torque: "u[2]"
)";
  Diagnostics d;
  OperatingPointRequest req;
  req.model = CompileModelText(kText, &d, "phi_pd.yaml");
  ASSERT_TRUE(req.model) << d.FormatAll();
  req.kind = OperatingPointRequest::Kind::kEquilibrium;
  StateSpace sys;
  ASSERT_TRUE(LinearizeModel(req, nullptr, &sys, nullptr, &d)) << d.FormatAll();
  Eigen::EigenSolver<Eigen::MatrixXd> es(sys.A);
  std::vector<std::complex<double>> poles;
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i)
    if (std::abs(es.eigenvalues()(i)) > 1e-9) poles.push_back(es.eigenvalues()(i));  // not translation
  ASSERT_EQ(poles.size(), 6u);
  for (double inertia : {3.0, 4.0, 5.0}) {
    const std::complex<double> s = (-2.0 + std::sqrt(std::complex<double>(4.0 - 4.0 * inertia))) / (2.0 * inertia);
    for (const std::complex<double> root : {s, std::conj(s)}) {
      double nearest = 1e300;
      for (const std::complex<double>& p : poles) nearest = std::min(nearest, std::abs(p - root));
      EXPECT_LT(nearest, 1e-9) << "I = " << inertia << ": root " << root;  // measured ~1e-16
    }
  }
}

}  // namespace
}  // namespace flexdyn::linear
