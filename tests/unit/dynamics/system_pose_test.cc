// PoseEvaluator (core/dynamics/system_pose.h) against closed forms and against the outputs the
// simulator writes by its own path (sensor positions/attitudes, H, wheel states).
#include "core/dynamics/system_pose.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/integration/simulator.h"
#include "core/kinematics/rotation.h"
#include "test_paths.h"
#include "unit/compile_text.h"

namespace flexdyn::dynamics {
namespace {

// A pendulum arm on a revolute hinge about z at p = (1, 0, 0) in N; the arm's reference point
// sits 0.5 m from the hinge along its own -x (q point at +0.5 m along x of the arm).
constexpr char kArm[] = R"(flexdyn_model: 1
name: arm
bodies:
  - {name: arm, mass: 2 kg, inertia: {xx: 0.1, yy: 0.2, zz: 0.2}}
hinges:
  - name: pivot
    p: {body: inertial, position: [1, 0, 0]}
    q: {body: arm, position: [0.5, 0, 0]}
    type: revolute
    axis: 3
    coordinates: {theta3: {mode: free, initial: 0.3, rate: 2}}
sensors:
  - {name: tip, body: arm, position: [-0.5, 0.1, 0]}
)";

TEST(SystemPoseTest, RevoluteArmMatchesClosedForm) {
  Diagnostics diags;
  const auto model = test::CompileModelText(kArm, &diags);
  ASSERT_TRUE(model) << diags.FormatAll();
  PoseEvaluator poses(model);
  Eigen::VectorXd y = model->initial_state();
  const double theta = 1.1;
  y(0) = theta;
  const SystemPose& pose = poses.Evaluate(0.25, y);
  EXPECT_DOUBLE_EQ(pose.t, 0.25);
  // Hinge point P fixed at (1, 0, 0); Q coincides with it, turned by theta about z; the arm's
  // origin is -0.5 m along the arm's x from there: p_NB = P - R_z(theta) (0.5, 0, 0).
  const Eigen::Matrix3d R = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d p_expected = Eigen::Vector3d(1, 0, 0) - R * Eigen::Vector3d(0.5, 0, 0);
  ASSERT_EQ(pose.bodies.size(), 1u);
  EXPECT_TRUE(pose.bodies[0].R_NF.isApprox(R, 1e-14));
  EXPECT_TRUE(pose.bodies[0].p_NF_N.isApprox(p_expected, 1e-14));
  EXPECT_TRUE(pose.hinge_p[0].p_NF_N.isApprox(Eigen::Vector3d(1, 0, 0), 1e-14));
  EXPECT_TRUE(pose.hinge_q[0].p_NF_N.isApprox(Eigen::Vector3d(1, 0, 0), 1e-14));
  EXPECT_TRUE(pose.hinge_q[0].R_NF.isApprox(R, 1e-14));
  // The sensor point rides with the arm.
  EXPECT_TRUE(pose.sensors[0].p_NF_N.isApprox(p_expected + R * Eigen::Vector3d(-0.5, 0.1, 0),
                                              1e-14));
  // H about No of a body spinning at rate 2 about z through the hinge: (I_zz + m d^2) w about
  // the hinge axis (d = 0.5 m), plus r_hinge x (m v_cm) with v_cm perpendicular to the arm.
  const double w = y(1);
  const Eigen::Vector3d r_cm = p_expected;
  const Eigen::Vector3d v_cm = Eigen::Vector3d(0, 0, w).cross(r_cm - Eigen::Vector3d(1, 0, 0));
  const Eigen::Vector3d H = Eigen::Vector3d(0, 0, 0.2 * w) + r_cm.cross(2.0 * v_cm);
  EXPECT_TRUE(pose.H_N.isApprox(H, 1e-12)) << pose.H_N.transpose() << " vs " << H.transpose();
}

// The arm with a spring-damper and a (slack) tether from the ground point G = (0, 1, 0) to the
// arm's point T at (-0.5, 0.1, 0) along the arm, and a bushing at the pivot between a ground
// triad turned 30 deg about z and the arm's q point.
constexpr char kArmForceElements[] = R"(
force_elements:
  - name: strut
    type: spring
    from: {body: inertial, position: [0, 1, 0]}
    to: {body: arm, position: [-0.5, 0.1, 0]}
    stiffness: 100 N/m
    damping: 2 N s/m
    free_length: 0.5 m
    preload: 3 N
  - name: tether
    type: spring
    from: {body: inertial, position: [0, 1, 0]}
    to: {body: arm, position: [-0.5, 0.1, 0]}
    stiffness: 100 N/m
    free_length: 10 m
    tension_only: true
  - name: mount
    type: bushing
    from: {body: inertial, position: [1, 0, 0], orientation: {sequence: "123", angles: [0, 0, 30 deg]}}
    to: {body: arm, position: [0.5, 0, 0]}
    stiffness: [1, 1, 1, 10, 10, 10]
)";

TEST(SystemPoseTest, ForceElementPointsLengthAndTensionMatchClosedForm) {
  Diagnostics diags;
  const auto model = test::CompileModelText(std::string(kArm) + kArmForceElements, &diags);
  ASSERT_TRUE(model) << diags.FormatAll();
  ASSERT_EQ(model->force_elements().size(), 3u);
  PoseEvaluator poses(model);
  Eigen::VectorXd y = model->initial_state();
  const double theta = 1.1, w = 2.0;
  y(0) = theta;
  y(1) = w;
  const SystemPose& pose = poses.Evaluate(0.0, y);
  ASSERT_EQ(pose.force_elements.size(), 3u);
  // T = Bo + R (-0.5, 0.1, 0) with Bo = (1, 0, 0) - R (0.5, 0, 0): T = (1, 0, 0) + R (-1, 0.1, 0).
  const Eigen::Matrix3d R = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d p_G(0, 1, 0);
  const Eigen::Vector3d p_T = Eigen::Vector3d(1, 0, 0) + R * Eigen::Vector3d(-1, 0.1, 0);
  const double l = (p_T - p_G).norm();
  // T turns about the pivot: v_T = w z x (T - pivot); l_dot = u . v_T.
  const Eigen::Vector3d v_T = Eigen::Vector3d(0, 0, w).cross(p_T - Eigen::Vector3d(1, 0, 0));
  const double l_dot = (p_T - p_G).normalized().dot(v_T);
  const ForceElementPose& strut = pose.force_elements[0];
  EXPECT_TRUE(strut.from.p_NF_N.isApprox(p_G, 1e-14));
  EXPECT_LT((strut.to.p_NF_N - p_T).norm(), 1e-14);
  EXPECT_NEAR(strut.length, l, 1e-14);
  EXPECT_NEAR(strut.tension, 3.0 + 100.0 * (l - 0.5) + 2.0 * l_dot, 1e-12);
  EXPECT_FALSE(strut.slack);
  // The same points with a 10 m free length and tension_only: slack, no tension.
  const ForceElementPose& tether = pose.force_elements[1];
  EXPECT_NEAR(tether.length, l, 1e-14);
  EXPECT_EQ(tether.tension, 0.0);
  EXPECT_TRUE(tether.slack);
  // The bushing's triads: the ground triad R_z(30 deg) and the arm's q triad R_z(theta), both at
  // the pivot.
  const ForceElementPose& mount = pose.force_elements[2];
  const Eigen::Matrix3d R_NA = Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_TRUE(mount.from.R_NF.isApprox(R_NA, 1e-14));
  EXPECT_TRUE(mount.to.R_NF.isApprox(R, 1e-14));
  EXPECT_LT((mount.from.p_NF_N - Eigen::Vector3d(1, 0, 0)).norm(), 1e-14);
  EXPECT_LT((mount.to.p_NF_N - Eigen::Vector3d(1, 0, 0)).norm(), 1e-14);
  EXPECT_NEAR(mount.length, 0.0, 1e-14);
  EXPECT_EQ(mount.tension, 0.0);
  EXPECT_FALSE(mount.slack);
}

TEST(SystemPoseTest, WrongStateSizeIsRejected) {
  Diagnostics diags;
  const auto model = test::CompileModelText(kArm, &diags);
  ASSERT_TRUE(model);
  PoseEvaluator poses(model);
  EXPECT_THROW(poses.Evaluate(0.0, Eigen::VectorXd::Zero(7)), std::invalid_argument);
  EXPECT_THROW(poses.EvaluateRow(Eigen::VectorXd::Zero(2)), std::invalid_argument);
}

// Along a real run, the poses of sensor triads equal the sensor outputs the simulator wrote,
// and H the monitor columns: two independent paths through the core.
void ExpectRowsAgreeWithOutputs(const std::string& sample, double t_end) {
  Diagnostics diags;
  const auto model = test::CompileModelFile(test::SourcePath(sample), &diags);
  ASSERT_TRUE(model) << diags.FormatAll();
  integration::SimulationOptions options = integration::SimulationOptions::FromSpec(model->simulation());
  options.t_end = t_end;
  integration::TimeHistory history;
  const integration::RunResult result = integration::Simulate(model, options, &history);
  ASSERT_EQ(result.status, integration::RunStatus::kCompleted) << result.message;
  PoseEvaluator poses(model);
  const int H_x = history.ColumnIndex("H_x");
  ASSERT_GE(H_x, 0);
  for (int i : {0, history.num_rows() / 2, history.num_rows() - 1}) {
    const Eigen::VectorXd row = history.Row(i);
    const SystemPose& pose = poses.EvaluateRow(row);
    EXPECT_TRUE(pose.H_N.isApprox(row.segment<3>(H_x), 1e-12)) << sample << " row " << i;
    for (int s = 0; s < model->num_sensors(); ++s) {
      const std::string prefix = "sensor." + model->sensor(s).name + ".";
      const int pos = history.ColumnIndex(prefix + "pos_x");
      const int q = history.ColumnIndex(prefix + "q_w");
      ASSERT_GE(pos, 0);
      ASSERT_GE(q, 0);
      EXPECT_LT((pose.sensors[s].p_NF_N - row.segment<3>(pos)).norm(), 1e-12) << prefix;
      const Eigen::Quaterniond q_NS(row(q), row(q + 1), row(q + 2), row(q + 3));
      EXPECT_LT((pose.sensors[s].R_NF - q_NS.toRotationMatrix()).norm(), 1e-12) << prefix;
    }
    for (int w = 0; w < model->num_wheels(); ++w) {
      const MomentumWheel& wheel = model->wheels()[w];
      // The wheel frame is the sensor triad turned by the spin angle about the spin axis.
      const Eigen::Matrix3d R_SW = pose.sensors[wheel.sensor].R_NF.transpose() * pose.wheels[w].R_NF;
      EXPECT_LT((R_SW * wheel.axis_S - wheel.axis_S).norm(), 1e-12);
      EXPECT_NEAR(Eigen::AngleAxisd(R_SW).angle(),
                  std::abs(std::remainder(pose.wheel_angle[w], 2.0 * M_PI)), 1e-9);
    }
  }
}

TEST(SystemPoseTest, AgreesWithSimulatorOutputsOnSamples) {
  ExpectRowsAgreeWithOutputs("samples/reaction_wheel_bus.yaml", 2.0);
  ExpectRowsAgreeWithOutputs("samples/spinning_beam.yaml", 0.5);
  ExpectRowsAgreeWithOutputs("samples/four_bar.yaml", 0.5);
}

// FE nodes: undeformed nodes plus the translation rows of the mode shapes times xi.
TEST(SystemPoseTest, FiniteElementNodesFollowTheModes) {
  Diagnostics diags;
  const auto model = test::CompileModelFile(test::SourcePath("samples/spin_up_beam.yaml"), &diags);
  ASSERT_TRUE(model) << diags.FormatAll();
  int fe_body = -1;
  for (int b = 0; b < model->num_bodies(); ++b)
    if (model->body(b).fe_node_positions_B.rows() > 0) fe_body = b;
  ASSERT_GE(fe_body, 0);
  const Body& body = model->body(fe_body);
  ASSERT_GT(body.num_modes, 0);
  Eigen::VectorXd y = model->initial_state();
  Eigen::VectorXd xi(body.num_modes);
  for (int k = 0; k < body.num_modes; ++k) xi(k) = 0.01 * (k + 1) * (k % 2 ? -1 : 1);
  y.segment(body.xi_offset, body.num_modes) = xi;
  PoseEvaluator poses(model);
  const SystemPose& pose = poses.Evaluate(0.0, y);
  const Eigen::MatrixXd& nodes = pose.fe_nodes_B[fe_body];
  ASSERT_EQ(nodes.rows(), body.fe_node_positions_B.rows());
  double worst = 0.0;
  for (int n = 0; n < nodes.rows(); ++n) {
    Eigen::Vector3d expected = body.fe_node_positions_B.row(n).transpose();
    for (int k = 0; k < body.num_modes; ++k)
      for (int d = 0; d < 3; ++d) expected(d) += body.fe_mode_shapes(6 * n + d, k) * xi(k);
    worst = std::max(worst, (nodes.row(n).transpose() - expected).norm());
  }
  EXPECT_LT(worst, 1e-15);
  EXPECT_TRUE(pose.xi[fe_body].isApprox(xi));
}

}  // namespace
}  // namespace flexdyn::dynamics
