#include "core/dynamics/system_pose.h"

#include <Eigen/Geometry>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/dynamics/force_elements.h"
#include "core/dynamics/monitors.h"
#include "core/dynamics/reference_orbit.h"
#include "core/dynamics/state_derivative.h"
#include "core/dynamics/workspace.h"
#include "core/kinematics/sensor_kinematics.h"

namespace flexdyn::dynamics {
namespace {

// Frame of a point at rho_B, oriented R_BP, on body `body` (-1: the inertial frame).
FramePose PointPose(const Workspace& ws, int body, const Eigen::Matrix3d& R_BP,
                    const Eigen::Vector3d& rho_B) {
  FramePose pose;
  if (body < 0) {
    pose.R_NF = R_BP;
    pose.p_NF_N = rho_B;
    return pose;
  }
  const BodyWork& bw = ws.bodies[body];
  pose.R_NF = bw.R_NB * R_BP;
  pose.p_NF_N = bw.p_NB_N + bw.R_NB * rho_B;
  return pose;
}

}  // namespace

PoseEvaluator::PoseEvaluator(std::shared_ptr<const Model> model)
    : model_(std::move(model)), ws_(std::make_unique<Workspace>(*model_)) {
  const Model& m = *model_;
  pose_.bodies.resize(m.num_bodies());
  pose_.fe_nodes_B.resize(m.num_bodies());
  pose_.xi.resize(m.num_bodies());
  pose_.hinge_p.resize(m.num_hinges());
  pose_.hinge_q.resize(m.num_hinges());
  pose_.sensors.resize(m.num_sensors());
  pose_.wheels.resize(m.num_wheels());
  pose_.wheel_angle.assign(m.num_wheels(), 0.0);
  pose_.wheel_speed.assign(m.num_wheels(), 0.0);
  pose_.force_elements.resize(m.force_elements().size());
  pose_.has_orbit = m.environment().central_body;
}

PoseEvaluator::~PoseEvaluator() = default;

const SystemPose& PoseEvaluator::Evaluate(double t, const Eigen::VectorXd& y) {
  const Model& model = *model_;
  if (y.size() != model.num_states())
    throw std::invalid_argument("PoseEvaluator: state has " + std::to_string(y.size()) +
                                " entries, model '" + model.name() + "' has " +
                                std::to_string(model.num_states()));
  Workspace& ws = *ws_;
  Eigen::VectorXd ydot;
  const EvalStatus status = CalcStateDerivative(model, t, y, &ws, &ydot);
  if (status.ok) {
    pose_.H_N = CalcMonitors(model, ws).H_N;
  } else {
    // Positions only (CalcAllSpeeds runs the position pass); wheels from the state.
    CalcAllSpeeds(model, t, y, &ws, &ws.u_state);
    pose_.H_N.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  pose_.t = t;

  for (int b = 0; b < model.num_bodies(); ++b) {
    const BodyWork& bw = ws.bodies[b];
    pose_.bodies[b].R_NF = bw.R_NB;
    pose_.bodies[b].p_NF_N = bw.p_NB_N;
    pose_.xi[b] = bw.xi;
    const Body& body = model.body(b);
    if (body.fe_node_positions_B.rows() == 0) continue;
    // node_B = r_node_B + h_node xi: the translation rows (x, y, z) of each node's six.
    Eigen::MatrixXd& nodes = pose_.fe_nodes_B[b];
    nodes = body.fe_node_positions_B;
    if (body.num_modes > 0 && bw.xi.size() == body.num_modes) {
      const Eigen::VectorXd u = body.fe_mode_shapes * bw.xi;  // 6 n_nodes
      const Eigen::Map<const Eigen::Matrix<double, 6, Eigen::Dynamic>> u_nodes(
          u.data(), 6, nodes.rows());
      nodes += u_nodes.topRows<3>().transpose();
    }
  }

  for (int h = 0; h < model.num_hinges(); ++h) {
    const Hinge& hinge = model.hinge(h);
    const HingeWork& hw = ws.hinges[h];
    pose_.hinge_p[h] = PointPose(ws, hinge.p.body, hw.R_BP, hw.rho_p);
    pose_.hinge_q[h] = PointPose(ws, hinge.q.body, hw.R_BQ, hw.rho_q);
  }

  for (int s = 0; s < model.num_sensors(); ++s) {
    const Sensor& sensor = model.sensor(s);
    const BodyWork& bw = ws.bodies[sensor.point.body];
    kinematics::SensorState state;
    kinematics::CalcSensorState(sensor.point, bw.R_NB, bw.p_NB_N, bw.xi, bw.U, &state);
    pose_.sensors[s].R_NF = state.R_NS;
    pose_.sensors[s].p_NF_N = state.p_NS_N;
  }

  for (int w = 0; w < model.num_wheels(); ++w) {
    const MomentumWheel& wheel = model.wheels()[w];
    // The spin angle is a state (aux_index); constant-speed wheels too (docs/model-format.md).
    const int k = model.aux_state_offset() + wheel.aux_index;
    const double angle = y(k);
    const double speed = wheel.constant_speed ? wheel.speed0 : y(k + 1);
    pose_.wheel_angle[w] = angle;
    pose_.wheel_speed[w] = speed;
    const FramePose& s = pose_.sensors[wheel.sensor];
    pose_.wheels[w].R_NF = s.R_NF * Eigen::AngleAxisd(angle, wheel.axis_S).toRotationMatrix();
    pose_.wheels[w].p_NF_N = s.p_NF_N;
  }

  // The points, length and tension the force elements' loads were computed from.
  for (size_t i = 0; i < model.force_elements().size(); ++i) {
    const ForceElement& element = model.force_elements()[i];
    const ForceElementState state = CalcForceElementState(element, ws);
    ForceElementPose& fe = pose_.force_elements[i];
    fe.from.R_NF = state.R_NA;
    fe.from.p_NF_N = state.p_NA_N;
    fe.to.R_NF = state.R_NB;
    fe.to.p_NF_N = state.p_NB_N;
    fe.length = state.length;
    fe.tension = state.tension;
    fe.slack = element.type == ForceElementSpec::Type::kSpring && element.tension_only &&
               !(state.tension > 0.0);
  }

  if (pose_.has_orbit) {
    const OrbitState orbit = CalcReferenceOrbit(model.environment(), t);
    pose_.lvlh.R_NF = orbit.R_NL;
    pose_.lvlh.p_NF_N.setZero();
  }
  return pose_;
}

const SystemPose& PoseEvaluator::EvaluateRow(const Eigen::VectorXd& row) {
  const int n = model_->num_states();
  if (row.size() < 1 + n)
    throw std::invalid_argument("PoseEvaluator: a results row of " + std::to_string(row.size()) +
                                " values, model '" + model_->name() + "' needs t and " +
                                std::to_string(n) + " states");
  return Evaluate(row(0), row.segment(1, n));
}

}  // namespace flexdyn::dynamics
