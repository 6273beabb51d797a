#pragma once
// Named sensor signals for the results (docs/model-format.md "sensors", "Result columns"):
// per sensor point, in this order,
//   sensor.<name>.pos_x, pos_y, pos_z    position of the point from No, along N, m
//   sensor.<name>.vel_x, vel_y, vel_z    velocity in N, along N, m/s
//   sensor.<name>.q_w, q_x, q_y, q_z     attitude R_NS as a unit quaternion (q_w >= 0)
//   sensor.<name>.w_x, w_y, w_z          angular velocity of S in N, along S, rad/s
//   sensor.<name>.theta1..3              (with euler_sequence) Euler angles of R_NS, rad
//   sensor.<name>.lvlh_theta1..3         (central body only) Euler angles (123 or the sensor's
//                                        euler_sequence) of S relative to the LVLH triad, rad
//   sensor.<name>.lvlh_w_x, _y, _z       (central body only) w_LS along S, rad/s
//   sensor.<name>.los_x, los_y, los_z    (with relative_to = sensor R) unit line of sight from
//                                        R's point to this point, along R's triad
//   sensor.<name>.range                  distance from R's point, m
//   sensor.<name>.rel_theta1..3          Euler angles (123 or euler_sequence) of R_RS, the
//                                        attitude in R's triad
//   sensor.<name>.pointing_error         angle between R's boresight and the line of sight, rad
// then, with a central body, orbit.r_x, r_y, r_z (No from the central body's centre, along N, m).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/dynamics/workspace.h"
#include "core/model/model.h"

namespace flexdyn::dynamics {

std::vector<std::string> SensorOutputColumns(const Model& model);

/// Values of SensorOutputColumns(model) at time t from the positions and velocities in ws
/// (after CalcStateDerivative at t). *out is resized to the number of columns. With `wanted`
/// (one flag per sensor) only those sensors' columns are computed, the others are 0 (the
/// controllers' per-evaluation call: Model::control_sensors_read()).
void CalcSensorOutputs(const Model& model, double t, const Workspace& ws, Eigen::VectorXd* out,
                       const std::vector<bool>* wanted = nullptr);

}  // namespace flexdyn::dynamics
