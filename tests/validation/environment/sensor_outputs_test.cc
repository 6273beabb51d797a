// Sensor outputs of a rigid body spinning torque-free about its symmetry axis while its centre
// drifts (samples/spinning_sensor_body.yaml), run through the CLI.
//
// Reference: rigid-body kinematics in closed form. Spin W about z (a principal axis of an
// axisymmetric body stays fixed), centre at p0 + v t, sensor at r with triad R_BS0 = R_x(30 deg):
//   p_S = p0 + v t + R_z(W t) r,   v_S = v + W e_z x R_z(W t) r,
//   R_NS = R_z(W t) R_BS0,          w_S = R_BS0^T (0, 0, W).
// A second sensor on a non-rotating body drifting at constant velocity is seen from the first:
//   line of sight u = R_NS^T (p_B - p_S) / |p_B - p_S|, range |p_B - p_S|, relative attitude
//   R_NS^T (123 Euler angles, recomposed with Eigen::AngleAxis), pointing error of the tracker's
//   x axis = atan2(|x x u|, x . u).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

TEST(SensorOutputs, SpinningRigidBodyMatchesClosedForm) {
  const io::ResultsTable r =
      SimulateSample("samples/spinning_sensor_body.yaml", "spinning_sensor_body");
  ASSERT_GT(r.num_rows(), 150);
  const double W = 2.0;
  const Eigen::Vector3d p0(1, 2, 3), v(0.1, -0.2, 0.05), rs(0.5, 0.2, -0.3);
  const Eigen::Matrix3d R_BS0 =
      Eigen::AngleAxisd(30.0 * M_PI / 180.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const std::string s = "sensor.star_tracker.";
  double err_p = 0, err_v = 0, err_R = 0, err_w = 0, err_q = 0, err_rel = 0;
  const std::string b = "sensor.beacon.";
  for (int i = 0; i < r.num_rows(); ++i) {
    const double t = r.column("t")[i];
    const Eigen::Matrix3d Rz = Eigen::AngleAxisd(W * t, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d p_ref = p0 + v * t + Rz * rs;
    const Eigen::Vector3d v_ref = v + Eigen::Vector3d(0, 0, W).cross(Rz * rs);
    const Eigen::Matrix3d R_ref = Rz * R_BS0;
    const Eigen::Vector3d w_ref = R_BS0.transpose() * Eigen::Vector3d(0, 0, W);
    auto col3 = [&](const std::string& prefix) {
      return Eigen::Vector3d(r.column(s + prefix + "x")[i], r.column(s + prefix + "y")[i],
                             r.column(s + prefix + "z")[i]);
    };
    const Eigen::Quaterniond q(r.column(s + "q_w")[i], r.column(s + "q_x")[i],
                               r.column(s + "q_y")[i], r.column(s + "q_z")[i]);
    err_p = std::max(err_p, (col3("pos_") - p_ref).norm());
    err_v = std::max(err_v, (col3("vel_") - v_ref).norm());
    err_w = std::max(err_w, (col3("w_") - w_ref).norm());
    err_R = std::max(err_R, (q.toRotationMatrix() - R_ref).norm());
    err_q = std::max({err_q, std::abs(q.norm() - 1.0), q.w() < 0 ? 1.0 : 0.0});
    // Relative outputs of the beacon seen from the star tracker.
    const Eigen::Vector3d p_beacon(20.0 - 0.5 * t, -5.0, 4.0);
    const Eigen::Vector3d d = R_ref.transpose() * (p_beacon - p_ref);
    const Eigen::Vector3d u = d.normalized();
    const Eigen::Vector3d los(r.column(b + "los_x")[i], r.column(b + "los_y")[i],
                              r.column(b + "los_z")[i]);
    err_rel = std::max(err_rel, (los - u).norm());
    err_rel = std::max(err_rel, std::abs(r.column(b + "range")[i] - d.norm()));
    const double pointing = std::atan2(Eigen::Vector3d::UnitX().cross(u).norm(), u.x());
    err_rel = std::max(err_rel, std::abs(r.column(b + "pointing_error")[i] - pointing));
    const Eigen::Matrix3d R_rel =
        (Eigen::AngleAxisd(r.column(b + "rel_theta1")[i], Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(r.column(b + "rel_theta2")[i], Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(r.column(b + "rel_theta3")[i], Eigen::Vector3d::UnitZ()))
            .toRotationMatrix();
    err_rel = std::max(err_rel, (R_rel - R_ref.transpose()).norm());
  }
  std::printf("spinning sensor body: max error position %.2e m, velocity %.2e m/s, attitude "
              "%.2e, rate %.2e rad/s, quaternion norm/sign %.2e, relative (line of sight, range, "
              "attitude, pointing error) %.2e\n", err_p, err_v, err_R, err_w, err_q, err_rel);
  EXPECT_LT(err_p, 1e-9);
  EXPECT_LT(err_v, 1e-9);
  EXPECT_LT(err_R, 1e-9);
  EXPECT_LT(err_w, 1e-9);
  EXPECT_LT(err_q, 1e-12);
  EXPECT_LT(err_rel, 1e-9);
}

}  // namespace
}  // namespace flexdyn::test
