#include "core/model/model.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/dynamics/geometric_stiffness.h"
#include "core/dynamics/body_inertia.h"

namespace flexdyn {
namespace {

double Interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (at <= x.front()) {
    const double slope = (y[1] - y[0]) / (x[1] - x[0]);
    return y.front() + slope * (at - x.front());
  }
  if (at >= x.back()) {
    const size_t n = x.size();
    const double slope = (y[n - 1] - y[n - 2]) / (x[n - 1] - x[n - 2]);
    return y.back() + slope * (at - x.back());
  }
  const size_t i = static_cast<size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin()) - 1;
  const double s = (at - x[i]) / (x[i + 1] - x[i]);
  return y[i] + s * (y[i + 1] - y[i]);
}

SpringLaw CompileSpring(const SpringSpec& spec, const std::string& field, Diagnostics* diags) {
  SpringLaw law;
  law.present = spec.present;
  law.stiffness = spec.stiffness;
  law.damping = spec.damping;
  law.neutral = spec.neutral;
  if (!spec.table_x.empty()) {
    if (spec.table_x.size() < 2 || spec.table_x.size() != spec.table_force.size()) {
      diags->Error(spec.loc, field + ".table", "a spring table needs at least two [x, force] rows");
      return law;
    }
    for (size_t i = 1; i < spec.table_x.size(); ++i) {
      if (!(spec.table_x[i] > spec.table_x[i - 1])) {
        diags->Error(spec.loc, field + ".table", "spring table x values must increase",
                     "sort the rows by x");
        return law;
      }
    }
    law.table_x = spec.table_x;
    law.table_force = spec.table_force;
    // Energy of the restoring force, integral of force dx from the neutral point (trapezoid
    // rule is exact for the piecewise-linear characteristic).
    law.table_energy.assign(law.table_x.size(), 0.0);
    for (size_t i = 1; i < law.table_x.size(); ++i)
      law.table_energy[i] = law.table_energy[i - 1] + 0.5 * (law.table_force[i] + law.table_force[i - 1]) *
                                                          (law.table_x[i] - law.table_x[i - 1]);
    const double e0 = Interpolate(law.table_x, law.table_energy, spec.neutral);
    for (double& e : law.table_energy) e -= e0;
  }
  if (!spec.damping_table_rate.empty()) {
    const std::vector<double>& r = spec.damping_table_rate;
    bool ok = r.size() >= 2 && r.size() == spec.damping_table_force.size();
    for (size_t i = 1; ok && i < r.size(); ++i) ok = r[i] > r[i - 1];
    if (!ok) {
      diags->Error(spec.loc, field + ".damping_table",
                   "a damping table needs at least two [rate, force] rows with increasing rates");
      return law;
    }
    law.damping_rate = r;
    law.damping_force = spec.damping_table_force;
  }
  return law;
}

// Checks of a commanded coordinate's servo law (docs/model-format.md "Commanded coordinates").
// The model-file reader makes the same checks at the key's line; these catch specs built in code.
void CompileCommanded(const CoordinateSpec& cs, const std::string& field, Diagnostics* diags) {
  const CommandedSpec& c = cs.commanded;
  const bool rate_servo = c.kind == CommandedSpec::Kind::kRate;
  if (c.rate_limit < 0.0 || c.acceleration_limit < 0.0)
    diags->Error(c.loc, field, "rate_limit and acceleration_limit must not be negative",
                 "0 means no limit");
  if ((rate_servo || c.rate_limit > 0.0) && !(c.servo_time_constant > 0.0))
    diags->Error(c.loc, field + ".servo_time_constant",
                 rate_servo ? "a rate-commanded coordinate needs servo_time_constant > 0"
                            : "a rate_limit on an acceleration-commanded coordinate needs "
                              "servo_time_constant > 0 (the time constant of the approach to the limit)",
                 "add e.g. 'servo_time_constant: 0.05 s' (acceleration = (command - rate) / "
                 "servo_time_constant)");
  if (c.rate_limit > 0.0 && std::abs(cs.rate) > c.rate_limit)
    diags->Warning(c.loc, field + ".rate", "initial rate " + MessageNumber(cs.rate) +
                   " exceeds rate_limit " + MessageNumber(c.rate_limit) +
                   ": the servo brings it back within the limit");
}

}  // namespace

SpringLaw CompileSpringLaw(const SpringSpec& spec, const std::string& field,
                           Diagnostics* diagnostics) {
  return CompileSpring(spec, field, diagnostics);
}

double SpringLaw::Force(double x, double x_dot) const {
  if (!present) return 0.0;
  const double restoring =
      table_x.empty() ? stiffness * (x - neutral) : Interpolate(table_x, table_force, x);
  const double damper = damping_rate.empty() ? damping * x_dot
                                             : Interpolate(damping_rate, damping_force, x_dot);
  return -restoring - damper;
}

double SpringLaw::Energy(double x) const {
  if (!present) return 0.0;
  if (table_x.empty()) return 0.5 * stiffness * (x - neutral) * (x - neutral);
  // Piecewise-linear force -> piecewise-quadratic energy; exact between table points.
  const size_t n = table_x.size();
  size_t i = 0;
  if (x >= table_x.back()) i = n - 2;
  else if (x > table_x.front())
    i = static_cast<size_t>(std::upper_bound(table_x.begin(), table_x.end(), x) - table_x.begin()) - 1;
  const double f0 = table_force[i];
  const double slope = (table_force[i + 1] - f0) / (table_x[i + 1] - table_x[i]);
  const double dx = x - table_x[i];
  return table_energy[i] + f0 * dx + 0.5 * slope * dx * dx;
}

std::vector<std::string> Model::state_names() const {
  std::vector<std::string> names = position_names_;
  for (int i : independent_speeds_) names.push_back(speed_names_[i]);
  names.insert(names.end(), aux_state_names_.begin(), aux_state_names_.end());
  return names;
}

void CompileBodyPoint(const ModelSpec& spec, const Model& model, int body,
                      const HingePointSpec& ps, const std::string& field, HingePoint* point,
                      Diagnostics* diags) {
  point->body = body;
  point->r_B = ps.position_B;
  point->R_BP0 = ps.R_BP0;
  const int n = body >= 0 ? model.body(body).num_modes : 0;
  point->h.setZero(3, n);
  point->sigma.setZero(3, n);
  if (n == 0) return;
  const BodySpec& bs = spec.bodies[body];
  if (ps.fe_node >= 0) {
    const Eigen::MatrixXd& phi = bs.flexible->fe.mode_shapes;
    if (6 * ps.fe_node + 6 > phi.rows() || phi.cols() < n) {
      diags->Error(ps.loc, field + ".fe_node", "FE node " + std::to_string(ps.fe_node) +
                   " does not exist in body '" + bs.name + "'");
      return;
    }
    point->h = phi.block(6 * ps.fe_node, 0, 3, n);
    point->sigma = phi.block(6 * ps.fe_node + 3, 0, 3, n);
    return;
  }
  if (ps.modal_translation.size() == 0 && ps.modal_rotation.size() == 0) {
    diags->Note(ps.loc, field, "no modal amplitudes given on flexible body '" + bs.name +
                "': the point is taken as not moving elastically");
    return;
  }
  if (ps.modal_translation.size()) {
    if (ps.modal_translation.rows() != 3 || ps.modal_translation.cols() != n)
      diags->Error(ps.loc, field + ".modal_translation", "must be 3 x " + std::to_string(n));
    else
      point->h = ps.modal_translation;
  }
  if (ps.modal_rotation.size()) {
    if (ps.modal_rotation.rows() != 3 || ps.modal_rotation.cols() != n)
      diags->Error(ps.loc, field + ".modal_rotation", "must be 3 x " + std::to_string(n));
    else
      point->sigma = ps.modal_rotation;
  }
}

std::shared_ptr<const Model> Compile(const ModelSpec& user_spec, const CompileOptions& options,
                                     Diagnostics* diags) {
  const int errors_before = diags->num_errors();
  const ModelSpec spec = AddWheelMassToBodies(user_spec, diags);  // compile_wheels.cc
  auto model = std::shared_ptr<Model>(new Model());
  Model& M = *model;
  M.name_ = spec.name;
  M.simulation_ = spec.simulation;
  M.options_ = options;

  // ---- Bodies -----------------------------------------------------------------------------
  std::map<std::string, int> body_index;
  for (size_t i = 0; i < spec.bodies.size(); ++i) {
    const BodySpec& bs = spec.bodies[i];
    const std::string field = "bodies[" + bs.name + "]";
    if (bs.name == kInertialBodyName) {
      diags->Error(bs.loc, field + ".name", "'inertial' is reserved for the inertial frame",
                   "rename the body");
      continue;
    }
    if (body_index.count(bs.name)) {
      diags->Error(bs.loc, field + ".name", "duplicate body name '" + bs.name + "'",
                   "body names must be unique");
      continue;
    }
    body_index[bs.name] = static_cast<int>(M.bodies_.size());
    Body body;
    body.name = bs.name;
    try {
      if (bs.flexible && bs.flexible->source == FlexibleSpec::Source::kFiniteElement) {
        body.inertia = dynamics::MakeInertiaFromFiniteElements(bs.flexible->fe);
        body.fe_node_positions_B = bs.flexible->fe.node_positions_B;
        body.fe_mode_shapes = bs.flexible->fe.mode_shapes;
        if (bs.mass_properties_given && std::abs(bs.mass - body.inertia.mass()) > 1e-3 * bs.mass)
          diags->Warning(bs.loc, field + ".mass",
                         "given mass " + MessageNumber(bs.mass) + " kg differs from the FE mass " +
                             MessageNumber(body.inertia.mass()) + " kg; the FE value is used");
      } else if (bs.flexible) {
        body.inertia = dynamics::MakeInertiaFromModalIntegrals(bs.mass, bs.first_moment_B,
                                                               bs.inertia_B, bs.flexible->integrals);
      } else {
        body.inertia = dynamics::MakeRigidInertia(bs.mass, bs.first_moment_B, bs.inertia_B);
      }
    } catch (const std::exception& e) {
      diags->Error(bs.flexible ? bs.flexible->loc : bs.loc, field, e.what());
      M.bodies_.push_back(body);
      continue;
    }
    body.num_modes = body.inertia.num_modes;
    if (body.fe_mode_shapes.cols() > body.num_modes)
      body.fe_mode_shapes = body.fe_mode_shapes.leftCols(body.num_modes).eval();
    const int n = body.num_modes;
    if (!(body.inertia.size() > 0) || !(body.inertia.mass() > 0.0)) {
      diags->Error(bs.loc, field + ".mass", "mass must be positive");
    } else {
      // A real mass distribution has principal moments about its mass centre that satisfy the
      // triangle inequalities (J1 <= J2 + J3, ...); a matrix can be positive definite without.
      const double mass = body.inertia.mass();
      const Eigen::Vector3d c = body.inertia.CalcFirstMoment(Eigen::VectorXd::Zero(n)) / mass;
      const Eigen::Matrix3d J_cm = body.inertia.m0.topLeftCorner<3, 3>() -
                                   mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
      const Eigen::Vector3d J = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(J_cm).eigenvalues();
      const double tol = 1e-9 * J.cwiseAbs().maxCoeff();
      if (J(0) <= tol || J(2) > J(0) + J(1) + tol)
        diags->Error(bs.loc, field + ".inertia",
                     "inertia is not physically realizable: principal moments about the mass "
                     "centre " + MessageNumber(J(0)) + ", " + MessageNumber(J(1)) + ", " + MessageNumber(J(2)) + " kg m^2 "
                     "(each must be positive and no larger than the sum of the other two)",
                     "check the inertia about the reference point and the centre of mass");

      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(body.inertia.m0);
      const double lmin = eig.eigenvalues().minCoeff();
      const double lmax = eig.eigenvalues().maxCoeff();
      if (!(lmin > 1e-12 * lmax)) {
        diags->Error(bs.loc, field + ".inertia",
                     "mass matrix is not positive definite (smallest eigenvalue " + MessageNumber(lmin) + ")",
                     "check the inertia about the reference point: principal moments must be "
                     "positive and satisfy the triangle inequality, and the first moment must fit "
                     "the mass");
      }
    }
    if (bs.flexible) {
      const FlexibleSpec& fs = *bs.flexible;
      body.stiffness = fs.stiffness.size() ? fs.stiffness : Eigen::MatrixXd::Zero(n, n);
      body.damping = fs.damping.size() ? fs.damping : Eigen::MatrixXd::Zero(n, n);
      if (body.stiffness.rows() != n || body.stiffness.cols() != n)
        diags->Error(fs.loc, field + ".flexible.stiffness", "stiffness must be " +
                     std::to_string(n) + " x " + std::to_string(n));
      if (body.damping.rows() != n || body.damping.cols() != n)
        diags->Error(fs.loc, field + ".flexible.damping", "damping must be " +
                     std::to_string(n) + " x " + std::to_string(n));
      if (fs.geometric_stiffness.present && fs.geometric_stiffness.from_fe) {
        if (fs.source != FlexibleSpec::Source::kFiniteElement || fs.fe.beam_elements.empty()) {
          diags->Error(fs.loc, field + ".flexible.geometric_stiffness.from_fe",
                       "geometric stiffness from FE data needs a finite_element body with "
                       "beam_elements", "give beam_elements, or the 9 load-case matrices");
        } else {
          try {
            body.geometric_stiffness = dynamics::CalcGeometricStiffnessFromBeams(fs.fe);
          } catch (const std::exception& e) {
            diags->Error(fs.loc, field + ".flexible.geometric_stiffness", e.what());
          }
        }
      } else if (fs.geometric_stiffness.present) {
        body.geometric_stiffness = fs.geometric_stiffness.cases;
        // The 9 cases of older specs (no angular acceleration cases): those are zero.
        if (body.geometric_stiffness.size() == 9)
          body.geometric_stiffness.resize(kGeometricLoadCases.size(), Eigen::MatrixXd::Zero(n, n));
        bool sizes_ok = body.geometric_stiffness.size() == kGeometricLoadCases.size();
        for (const Eigen::MatrixXd& K : body.geometric_stiffness)
          sizes_ok = sizes_ok && K.rows() == n && K.cols() == n;
        if (!sizes_ok)
          diags->Error(fs.loc, field + ".flexible.geometric_stiffness",
                       "geometric stiffness needs " + std::to_string(kGeometricLoadCases.size()) +
                           " (or 9) load cases of " + std::to_string(n) + " x " +
                           std::to_string(n));
      }
    }
    M.bodies_.push_back(body);
  }

  // ---- Hinges -----------------------------------------------------------------------------
  std::map<std::string, int> hinge_index;
  auto resolve_body = [&](const HingePointSpec& ps, const std::string& field, int* index) {
    if (ps.body == kInertialBodyName) {
      *index = -1;
      return true;
    }
    auto it = body_index.find(ps.body);
    if (it == body_index.end()) {
      diags->Error(ps.loc, field + ".body", "unknown body '" + ps.body + "'",
                   "use the name of a body in 'bodies' or 'inertial'");
      return false;
    }
    *index = it->second;
    return true;
  };
  auto compile_point = [&](const HingePointSpec& ps, int body, const std::string& field,
                           HingePoint* point) {
    CompileBodyPoint(spec, M, body, ps, field, point, diags);
  };


  for (size_t i = 0; i < spec.hinges.size(); ++i) {
    const HingeSpec& hs = spec.hinges[i];
    const std::string field = "hinges[" + hs.name + "]";
    if (hinge_index.count(hs.name)) {
      diags->Error(hs.loc, field + ".name", "duplicate hinge name '" + hs.name + "'");
      continue;
    }
    hinge_index[hs.name] = static_cast<int>(M.hinges_.size());
    Hinge hinge;
    hinge.name = hs.name;
    hinge.sequence = hs.sequence;
    int pb = -1, qb = -1;
    const bool ok_p = resolve_body(hs.p, field + ".p", &pb);
    const bool ok_q = resolve_body(hs.q, field + ".q", &qb);
    if (!ok_p || !ok_q) continue;
    if (qb < 0) {
      diags->Error(hs.q.loc, field + ".q.body", "the q point must be on a body",
                   "put the inertial frame on the p side");
      continue;
    }
    if (pb == qb) {
      diags->Error(hs.loc, field, "both points are on body '" + hs.q.body + "'");
      continue;
    }
    if (i == 0 && pb >= 0)
      diags->Error(hs.p.loc, field + ".p.body",
                   "hinge 1 must join the inertial frame (p) to body 1 (CR-144020 ITOPOL)",
                   "set p.body: inertial on the first hinge");
    compile_point(hs.p, pb, field + ".p", &hinge.p);
    compile_point(hs.q, qb, field + ".q", &hinge.q);
    int free_rotations = 0;
    for (int c = 0; c < 6; ++c) {
      const CoordinateSpec& cs = hs.coordinates[c];
      const std::string cfield = field + ".coordinates." + kHingeCoordinateNames[c];
      CompiledCoordinate& cc = hinge.coords[c];
      cc.mode = cs.mode;
      cc.initial = cs.initial;
      cc.rate = cs.rate;
      if (cs.mode == CoordinateMode::kPrescribed) {
        try {
          cc.prescribed = TimeFunction(cs.prescribed);
        } catch (const std::exception& e) {
          diags->Error(cs.prescribed.loc, cfield + ".prescribed", e.what());
        }
        cc.initial = cc.prescribed.Value(0.0);
        const TimeFunctionSpec& f = cs.prescribed;
        if (f.kind == TimeFunctionSpec::Kind::kTable && !f.table_time.empty() &&
            f.after_end == TimeFunctionSpec::AfterEnd::kUnspecified &&
            spec.simulation.t_end > f.table_time.back())
          diags->Warning(f.loc, cfield + ".prescribed",
                         "the table ends at t = " + MessageNumber(f.table_time.back()) +
                             " s, before the simulation's t_end = " +
                             MessageNumber(spec.simulation.t_end) +
                             " s: from then on the coordinate holds its last value (rate 0)",
                         "say what happens after the last row: 'after_end: hold_value', "
                         "'hold_rate' (on at the end rate) or 'error'");
      }
      if (cs.mode == CoordinateMode::kCommanded) {
        CompileCommanded(cs, cfield, diags);
        cc.commanded = cs.commanded;
      }
      cc.spring = CompileSpring(cs.spring, cfield + ".spring", diags);
      if (cs.spring.present && cs.mode != CoordinateMode::kFree)
        diags->Warning(cs.spring.loc, cfield + ".spring",
                       "a spring on a locked, prescribed or commanded coordinate does nothing");
      if (cs.mode == CoordinateMode::kFree) {
        hinge.free_coords.push_back(c);
        if (c < 3) ++free_rotations;
      } else {
        hinge.constrained_coords.push_back(c);
      }
    }
    hinge.quaternion = free_rotations == 3;
    if (hinge.quaternion) {
      // Rotational spring on the rotation vector (core/dynamics/force_elements.h): linear,
      // about the identity.
      for (int c = 0; c < 3; ++c) {
        const SpringSpec& sp = hs.coordinates[c].spring;
        const std::string sfield = field + ".coordinates." + kHingeCoordinateNames[c] + ".spring";
        if (sp.present && (!sp.table_x.empty() || !sp.damping_table_rate.empty()))
          diags->Error(sp.loc, sfield + ".table",
                       "a hinge with three free rotations takes linear springs only",
                       "give stiffness and damping: K acts on the rotation vector");
        if (sp.present && sp.neutral != 0.0)
          diags->Error(sp.loc, sfield + ".neutral",
                       "a hinge with three free rotations has its spring neutral at zero rotation",
                       "remove neutral, or misalign the hinge points to move the neutral attitude");
      }
    } else if (kinematics::SingularityMeasure(hs.sequence, hinge.coords[1].initial) < 1e-6) {
      diags->Error(hs.coordinates[1].loc, field + ".coordinates.theta2",
                   "initial theta2 is at the singularity of Euler sequence " +
                       kinematics::ToString(hs.sequence),
                   "choose another sequence or free all three rotations");
    }
    M.hinges_.push_back(hinge);
  }
  if (spec.hinges.empty()) diags->Error(SourceLoc{spec.source_file}, "hinges", "a model needs at least one hinge");
  if (diags->num_errors() > errors_before) return nullptr;

  // ---- Topology (ITOPOL): spanning tree from the inertial frame, loops from the rest ---------
  std::vector<char> placed(M.bodies_.size(), 0);
  std::vector<char> used(M.hinges_.size(), 0);
  bool progress = true;
  while (progress) {
    progress = false;
    for (size_t k = 0; k < M.hinges_.size(); ++k) {
      if (used[k]) continue;
      Hinge& h = M.hinges_[k];
      const bool p_in = h.p.body < 0 || placed[h.p.body];
      const bool q_in = placed[h.q.body];
      if (p_in == q_in) continue;
      used[k] = 1;
      h.in_tree = true;
      h.p_is_parent = p_in;
      const int child = p_in ? h.q.body : h.p.body;
      placed[child] = 1;
      M.bodies_[child].parent_hinge = static_cast<int>(k);
      M.tree_order_.push_back(static_cast<int>(k));
      progress = true;
      break;  // restart so that lower-numbered hinges are preferred for the tree
    }
  }
  for (size_t b = 0; b < M.bodies_.size(); ++b) {
    if (!placed[b])
      diags->Error(spec.bodies[b].loc, "bodies[" + M.bodies_[b].name + "]",
                   "body is not connected to the inertial frame by any chain of hinges",
                   "add a hinge (free, if it floats) joining it to the rest of the system");
  }
  for (size_t k = 0; k < M.hinges_.size(); ++k) {
    if (used[k]) continue;
    M.hinges_[k].in_tree = false;
    M.loop_hinges_.push_back(static_cast<int>(k));
  }
  if (diags->num_errors() > errors_before) return nullptr;

  // ---- State layout -------------------------------------------------------------------------
  for (int k : M.tree_order_) {
    Hinge& h = M.hinges_[k];
    const std::string prefix = "hinge." + h.name + ".";
    h.q_offset = M.num_q_;
    h.u_offset = M.num_u_;
    if (h.quaternion) {
      for (const char* c : {"q_w", "q_x", "q_y", "q_z"}) M.position_names_.push_back(prefix + c);
      for (const char* c : {"w_x", "w_y", "w_z"}) M.speed_names_.push_back(prefix + c);
    }
    for (int c : h.free_coords) {
      if (h.quaternion && c < 3) continue;
      M.position_names_.push_back(prefix + kHingeCoordinateNames[c]);
      M.speed_names_.push_back(prefix + kHingeCoordinateNames[c] + "_dot");
    }
    h.num_q = static_cast<int>(M.position_names_.size()) - h.q_offset;
    h.num_u = static_cast<int>(M.speed_names_.size()) - h.u_offset;
    M.num_q_ = static_cast<int>(M.position_names_.size());
    M.num_u_ = static_cast<int>(M.speed_names_.size());
  }
  for (Body& b : M.bodies_) {
    b.xi_offset = M.num_q_;
    b.xidot_offset = M.num_u_;
    for (int j = 0; j < b.num_modes; ++j) {
      M.position_names_.push_back("body." + b.name + ".xi" + std::to_string(j + 1));
      M.speed_names_.push_back("body." + b.name + ".xi" + std::to_string(j + 1) + "_dot");
    }
    M.num_q_ = static_cast<int>(M.position_names_.size());
    M.num_u_ = static_cast<int>(M.speed_names_.size());
    M.max_body_size_ = std::max(M.max_body_size_, 6 + b.num_modes);
  }
  for (Hinge& h : M.hinges_) {
    h.lambda_offset = M.num_constraints_;
    M.num_constraints_ += static_cast<int>(h.constrained_coords.size());
  }

  CompileEnvironment(spec, &M, diags);  // sensors, loads, environment (compile_environment.cc)
  CompileWheels(spec, &M, diags);       // momentum wheels: auxiliary states (compile_wheels.cc)
  CompileForceElements(spec, &M, diags);  // springs, tethers, bushings (compile_force_elements.cc)
  // Commanded hinge coordinates: target value and rate as auxiliary states after the wheels'.
  for (int k = 0; k < M.num_hinges(); ++k) {
    Hinge& h = M.hinges_[k];
    for (int c : h.constrained_coords) {
      CompiledCoordinate& cc = h.coords[c];
      if (cc.mode != CoordinateMode::kCommanded) continue;
      cc.aux_index = static_cast<int>(M.aux_state_names_.size());
      const std::string name = "hinge." + h.name + "." + kHingeCoordinateNames[c];
      M.aux_state_names_.push_back(name);
      M.aux_state_names_.push_back(name + "_dot");
      M.aux_state_is_speed_.push_back(false);
      M.aux_state_is_speed_.push_back(true);
      Eigen::VectorXd aux(M.aux_initial_state_.size() + 2);
      aux << M.aux_initial_state_, cc.initial, cc.rate;
      M.aux_initial_state_ = aux;
      M.commanded_coordinates_.push_back({k, c});
    }
  }
  CompileControllers(spec, &M, diags);  // controller states (compile_controllers.cc)

  // ---- Initial state as the user thinks of it (CR-144020 p. II-6) ----------------------------
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(M.num_q_);
  Eigen::VectorXd u0 = Eigen::VectorXd::Zero(M.num_u_);
  for (int k : M.tree_order_) {
    const Hinge& h = M.hinges_[k];
    int qs = h.q_offset, us = h.u_offset;
    const HingeSpec& hs = spec.hinges[static_cast<size_t>(k)];
    if (!h.quaternion && (hs.initial_quaternion || hs.initial_rates_Q)) {
      diags->Error(hs.loc, "hinges[" + h.name + "]." +
                               (hs.initial_quaternion ? "initial_attitude" : "initial_rates"),
                   "only a hinge with three free rotations (spherical, free: quaternion "
                   "attitude) takes an initial attitude or body rates",
                   "give theta1..3 initial and rate for this hinge");
    }
    if (h.quaternion) {
      const Eigen::Vector3d theta(h.coords[0].initial, h.coords[1].initial, h.coords[2].initial);
      const Eigen::Vector3d rate(h.coords[0].rate, h.coords[1].rate, h.coords[2].rate);
      const Eigen::Quaterniond q(kinematics::CalcRotationMatrix<double>(h.sequence, theta));
      q0.segment<4>(qs) << q.w(), q.x(), q.y(), q.z();
      u0.segment<3>(us) = kinematics::CalcPi<double>(h.sequence, theta) * rate;
      // Given directly: no Euler angles, so no gimbal lock (HingeSpec::initial_quaternion).
      if (hs.initial_quaternion) q0.segment<4>(qs) = *hs.initial_quaternion;
      if (hs.initial_rates_Q) u0.segment<3>(us) = *hs.initial_rates_Q;
      qs += 4;
      us += 3;
    }
    for (int c : h.free_coords) {
      if (h.quaternion && c < 3) continue;
      q0(qs++) = h.coords[c].initial;
      u0(us++) = h.coords[c].rate;
    }
  }
  for (size_t b = 0; b < M.bodies_.size(); ++b) {
    const Body& body = M.bodies_[b];
    const BodySpec& bs = spec.bodies[b];
    if (body.num_modes == 0 || !bs.flexible) continue;
    const FlexibleSpec& fs = *bs.flexible;
    if (fs.xi0.size() == body.num_modes) q0.segment(body.xi_offset, body.num_modes) = fs.xi0;
    else if (fs.xi0.size() != 0)
      diags->Error(fs.loc, "bodies[" + body.name + "].flexible.initial.xi",
                   "needs " + std::to_string(body.num_modes) + " values");
    if (fs.xi_dot0.size() == body.num_modes) u0.segment(body.xidot_offset, body.num_modes) = fs.xi_dot0;
    else if (fs.xi_dot0.size() != 0)
      diags->Error(fs.loc, "bodies[" + body.name + "].flexible.initial.xi_dot",
                   "needs " + std::to_string(body.num_modes) + " values");
  }
  if (diags->num_errors() > errors_before) return nullptr;

  for (int i = 0; i < M.num_u_; ++i) M.independent_speeds_.push_back(i);
  if (M.has_loops() && !CompileLoopInitialState(spec, &M, &q0, &u0, diags)) return nullptr;
  M.initial_state_.resize(M.num_states());
  M.initial_state_.head(M.num_q_) = q0;
  for (size_t i = 0; i < M.independent_speeds_.size(); ++i)
    M.initial_state_(M.num_q_ + static_cast<int>(i)) = u0(M.independent_speeds_[i]);
  M.initial_state_.tail(M.num_aux_states()) = M.aux_initial_state_;
  return model;
}

}  // namespace flexdyn
