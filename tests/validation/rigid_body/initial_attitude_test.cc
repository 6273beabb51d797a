// Initial attitude of a quaternion hinge given as a quaternion or a rotation matrix, and initial
// rates as relative body rates (docs/model-format.md "Initial attitude"): a start at theta2 =
// 90 deg, where the hinge's 1-2-3 Euler rates are singular. Reference: a torque-free body with a
// spherical inertia keeps w_PQ_Q constant, so R_PQ(t) = R0 exp([w]x t), i.e.
// q(t) = q0 (x) [cos(|w| t/2), sin(|w| t/2) w/|w|] (Hamilton product, body-fixed rates).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <string>

#include "core/io/model_file.h"
#include "test_paths.h"
#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

std::string SphereModel(const std::string& hinge_extra) {
  return R"(flexdyn_model: 1
name: initial_attitude
simulation: {t_end: 4 s, output_step: 0.5 s, rtol: 1e-12, atol: 1e-14, method: adams}
bodies:
  - {name: ball, mass: 2 kg, inertia: {xx: 5, yy: 5, zz: 5}}
hinges:
  - name: free
    p: {body: inertial}
    q: {body: ball}
    type: free
)" + hinge_extra;
}

const Eigen::Vector3d kW(0.1, 0.2, -0.3);  // rad/s along Q

void ExpectFollowsClosedForm(const io::ResultsTable& r, const Eigen::Quaterniond& q0) {
  ASSERT_GT(r.num_rows(), 8);
  double worst = 0.0;
  for (int i = 0; i < r.num_rows(); ++i) {
    const double t = r.column("t")[i];
    const double a = kW.norm() * t;
    const Eigen::Quaterniond dq(Eigen::AngleAxisd(a, kW.normalized()));
    const Eigen::Quaterniond q = q0 * dq;
    Eigen::Vector4d expected(q.w(), q.x(), q.y(), q.z());
    Eigen::Vector4d got(r.column("hinge.free.q_w")[i], r.column("hinge.free.q_x")[i],
                        r.column("hinge.free.q_y")[i], r.column("hinge.free.q_z")[i]);
    worst = std::max(worst, std::min((got - expected).norm(), (got + expected).norm()));
    EXPECT_NEAR(r.column("hinge.free.w_x")[i], kW.x(), 1e-12);
    EXPECT_NEAR(r.column("hinge.free.w_y")[i], kW.y(), 1e-12);
    EXPECT_NEAR(r.column("hinge.free.w_z")[i], kW.z(), 1e-12);
  }
  EXPECT_LT(worst, 1e-9);
  std::printf("initial attitude: max |q - closed form| %.2e\n", worst);
}

// R_PQ = 90 deg about y: theta = (0, 90 deg, 0) of the 1-2-3 sequence, its gimbal lock.
const Eigen::Quaterniond kQ0(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));

TEST(InitialAttitude, QuaternionAndBodyRatesAtTheGimbalLock) {
  const io::ResultsTable r = SimulateText(
      "initial_attitude_quaternion",
      SphereModel("    initial_attitude: {quaternion: [0.70710678118654752, 0, 0.70710678118654752, 0]}\n"
                  "    initial_rates: [0.1 rad/s, 0.2, -0.3]\n"));
  ExpectFollowsClosedForm(r, kQ0);
}

TEST(InitialAttitude, RotationMatrixGivesTheSameStart) {
  const io::ResultsTable r = SimulateText(
      "initial_attitude_matrix",
      SphereModel("    initial_attitude: {matrix: [[0, 0, 1], [0, 1, 0], [-1, 0, 0]]}\n"
                  "    initial_rates: [0.1, 0.2, -0.3]\n"));
  ExpectFollowsClosedForm(r, kQ0);
}

TEST(InitialAttitude, RoundTripAndErrors) {
  Diagnostics diags;
  const std::string text = SphereModel(
      "    initial_attitude: {quaternion: [0.5, 0.5, -0.5, 0.5]}\n    initial_rates: [1, 2, 3]\n");
  const ModelSpec spec = io::ReadModelText(text, "a.yaml", &diags);
  ASSERT_FALSE(diags.has_errors()) << diags.FormatAll();
  const ModelSpec again = io::ReadModelText(io::FormatModelText(spec), "b.yaml", &diags);
  ASSERT_FALSE(diags.has_errors()) << diags.FormatAll();
  ASSERT_TRUE(again.hinges[0].initial_quaternion && again.hinges[0].initial_rates_Q);
  EXPECT_EQ(*again.hinges[0].initial_quaternion, Eigen::Vector4d(0.5, 0.5, -0.5, 0.5));
  EXPECT_EQ(*again.hinges[0].initial_rates_Q, Eigen::Vector3d(1, 2, 3));

  struct Bad {
    std::string extra, message;
  } cases[] = {
      {"    initial_attitude: {quaternion: [1, 1, 0, 0]}\n", "has norm 1.41421"},
      {"    initial_attitude: {quaternion: [1, 0, 0, 0], angles: [0, 0, 0]}\n", "not both"},
      {"    initial_attitude: {matrix: [[1, 0, 0], [0, 1, 0], [0, 0, -1]]}\n", "not a rotation"},
      {"    coordinates: {theta1: {initial: 10 deg}}\n    initial_attitude: {quaternion: [1, 0, 0, 0]}\n",
       "initial_attitude and theta initial values both given"},
      {"    initial_rates: [1 m, 0, 0]\n", "initial_rates"},
  };
  for (const Bad& b : cases) {
    std::string out;
    const std::string model = ScratchPath("initial_attitude_bad.yaml");
    std::ofstream(model) << SphereModel(b.extra);
    EXPECT_EQ(RunCli("validate " + model, &out), 1) << b.extra << out;
    EXPECT_NE(out.find(b.message), std::string::npos) << b.extra << out;
    EXPECT_NE(out.find("initial_attitude_bad.yaml:"), std::string::npos) << out;  // file:line
  }
  // Only hinges with three free rotations take them.
  std::string revolute = SphereModel("");
  revolute.replace(revolute.find("type: free"), 10, "type: revolute\n    axis: 3\n    initial_rates: [0, 0, 1]");
  std::string out;
  const std::string model = ScratchPath("initial_attitude_revolute.yaml");
  std::ofstream(model) << revolute;
  EXPECT_EQ(RunCli("validate " + model, &out), 1) << out;
  EXPECT_NE(out.find("three free rotations"), std::string::npos) << out;
}

}  // namespace
}  // namespace flexdyn::test
