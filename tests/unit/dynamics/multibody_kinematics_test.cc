// Unit tests of core/dynamics/multibody_kinematics.{h,cc}: UpdatePositions / UpdateVelocities
// over a 3-body tree compiled from a ModelSpec built in code (CR-144020 eq. II-3 for a tree).
//
// The tree: inertial -(float)-> base (rigid) -(elbow, REVERSED: the child `arm` is on the p side)->
// arm (flexible, FE beam, points at FE nodes) -(wrist)-> tip (flexible, modal integrals, point
// amplitudes given directly). Two variants mix Euler hinges (locked, prescribed and free
// coordinates, asymmetric and symmetric sequences) and quaternion hinges on both the parent and
// the child side.
//
// Independent references (never the code under test):
//  (a) the hinge rates the test itself expects (free ones from u, prescribed ones from the closed
//      form of the time function, locked ones zero) must equal b_p U_m + b_q U_n
//      (CalcHingeCoefficients, checked separately against finite differences in
//      hinge_kinematics_test.cc) at the workspace coordinates and velocities;
//  (b) R_PQ and delta recomputed in the test from the body poses and point frames
//      (exp(Skew(sigma xi)) R_BP0 with Eigen's matrix exponential, r + h xi) must equal the
//      hinge coordinates the test expects from q and the spec (Eigen::AngleAxisd products);
//  (c) central (Richardson) differences of the body poses from UpdatePositions along
//      q(t) = q + q_dot t (quaternions advanced as q exp(w t / 2)) must equal the body velocities
//      U = [w_NB_B, v_NB_B, xi_dot] of UpdateVelocities: the velocity recursion against the
//      position recursion.
// Each test prints its worst error so the margin to the tolerance is visible in the log.

#include "core/dynamics/multibody_kinematics.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <unsupported/Eigen/MatrixFunctions>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <random>
#include <string>

#include "core/dynamics/beam_fe.h"
#include "core/dynamics/workspace.h"
#include "core/io/model_file.h"
#include "core/kinematics/hinge_kinematics.h"
#include "core/model/model.h"
#include "test_paths.h"

namespace flexdyn::dynamics {
namespace {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using Eigen::VectorXd;
using Vector6d = Eigen::Matrix<double, 6, 1>;

Matrix3d Hat(const Vector3d& a) {
  Matrix3d S;
  S << 0, -a(2), a(1), a(2), 0, -a(0), -a(1), a(0), 0;
  return S;
}
Vector3d Vee(const Matrix3d& W) {
  return 0.5 * Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1));
}
Matrix3d Rot(double angle, const Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// Axes of the sequences used here (CR-144020 Table B-1), transcribed.
const char* AxesOf(kinematics::EulerSequence s) {
  switch (s) {
    case kinematics::EulerSequence::k123: return "123";
    case kinematics::EulerSequence::k231: return "231";
    case kinematics::EulerSequence::k313: return "313";
    case kinematics::EulerSequence::k212: return "212";
    case kinematics::EulerSequence::k321: return "321";
    default: return nullptr;
  }
}
bool Symmetric(kinematics::EulerSequence s) { return AxesOf(s)[0] == AxesOf(s)[2]; }

// R_PQ = R_a1(theta1) R_a2(theta2) R_a3(theta3) (eq. B-6) from Eigen::AngleAxisd.
Matrix3d ReferenceRotation(kinematics::EulerSequence s, const Vector3d& theta) {
  const char* axes = AxesOf(s);
  Matrix3d R = Matrix3d::Identity();
  for (int i = 0; i < 3; ++i) R = R * Rot(theta(i), Vector3d::Unit(axes[i] - '1'));
  return R;
}

CoordinateSpec Free() {
  CoordinateSpec c;
  c.mode = CoordinateMode::kFree;
  return c;
}
CoordinateSpec Locked(double value) {
  CoordinateSpec c;
  c.mode = CoordinateMode::kLocked;
  c.initial = value;
  return c;
}
CoordinateSpec Sinusoid(double offset, double amplitude, double frequency, double phase) {
  CoordinateSpec c;
  c.mode = CoordinateMode::kPrescribed;
  c.prescribed.kind = TimeFunctionSpec::Kind::kSinusoid;
  c.prescribed.offset = offset;
  c.prescribed.amplitude = amplitude;
  c.prescribed.frequency = frequency;
  c.prescribed.phase = phase;
  return c;
}
CoordinateSpec Polynomial(std::vector<double> coefficients) {
  CoordinateSpec c;
  c.mode = CoordinateMode::kPrescribed;
  c.prescribed.kind = TimeFunctionSpec::Kind::kPolynomial;
  c.prescribed.coefficients = std::move(coefficients);
  return c;
}

// Closed forms of the prescribed functions used here, value and rate.
void ReferencePrescribed(const TimeFunctionSpec& f, double t, double* value, double* rate) {
  if (f.kind == TimeFunctionSpec::Kind::kSinusoid) {
    *value = f.offset + f.amplitude * std::sin(f.frequency * t + f.phase);
    *rate = f.amplitude * f.frequency * std::cos(f.frequency * t + f.phase);
    return;
  }
  ASSERT_EQ(f.kind, TimeFunctionSpec::Kind::kPolynomial);
  *value = 0.0;
  *rate = 0.0;
  for (size_t i = 0; i < f.coefficients.size(); ++i) {
    *value += f.coefficients[i] * std::pow(t, static_cast<double>(i));
    if (i > 0) *rate += i * f.coefficients[i] * std::pow(t, static_cast<double>(i) - 1.0);
  }
}

BodySpec RigidBase() {
  BodySpec b;
  b.name = "base";
  b.mass = 12.0;
  const Vector3d cm(0.05, -0.1, 0.02);
  b.first_moment_B = b.mass * cm;
  b.inertia_B = Eigen::Vector3d(3.0, 4.0, 5.0).asDiagonal();
  b.inertia_B += b.mass * (cm.squaredNorm() * Matrix3d::Identity() - cm * cm.transpose());
  b.mass_properties_given = true;
  return b;
}

// Variant 0: float = quaternion + free translations, elbow (reversed) = Euler 231 with one locked
// and one prescribed rotation, wrist = Euler 313 (symmetric). Variant 1: float = Euler 321 with a
// prescribed rotation, elbow (reversed) = quaternion, wrist = Euler 212 (symmetric).
ModelSpec MakeThreeBodyTree(int variant, dynamics::BeamFeModel* beam_out) {
  ModelSpec spec;
  spec.name = "tree3_v" + std::to_string(variant);
  spec.bodies.push_back(RigidBase());

  dynamics::BeamSection section;
  section.length = 2.0;
  section.mass_per_length = 1.5;
  section.EA = 1e6;
  section.EI_y = 80.0;
  section.EI_z = 120.0;
  section.GJ = 60.0;
  section.polar_inertia_per_length = 0.01;
  section.num_elements = 4;
  dynamics::BeamFeOptions options;
  options.num_modes = 3;
  options.root_position_B = Vector3d(0.1, 0.0, -0.05);
  const dynamics::BeamFeModel beam = dynamics::MakeCantileverBeam({section}, options);
  *beam_out = beam;
  BodySpec arm;
  arm.name = "arm";
  FlexibleSpec fe;
  fe.source = FlexibleSpec::Source::kFiniteElement;
  fe.num_modes = 3;
  fe.fe = beam.fe;
  fe.stiffness = beam.modal_stiffness;
  fe.damping = MatrixXd::Zero(3, 3);
  arm.flexible = fe;
  spec.bodies.push_back(arm);

  BodySpec tip;
  tip.name = "tip";
  tip.mass = 3.0;
  tip.first_moment_B = Vector3d(0.3, 0.0, 0.1);
  tip.inertia_B = Eigen::Vector3d(0.5, 0.7, 0.6).asDiagonal();
  tip.mass_properties_given = true;
  FlexibleSpec mi;
  mi.source = FlexibleSpec::Source::kModalIntegrals;
  mi.num_modes = 2;
  mi.integrals.a = (MatrixXd(3, 2) << 0.05, 0.0, -0.02, 0.04, 0.0, 0.01).finished();
  mi.integrals.d0 = (MatrixXd(3, 2) << 0.0, 0.03, 0.02, 0.0, -0.01, 0.02).finished();
  mi.integrals.e = MatrixXd::Identity(2, 2);
  mi.stiffness = Eigen::Vector2d(40.0, 90.0).asDiagonal();
  mi.damping = MatrixXd::Zero(2, 2);
  tip.flexible = mi;
  spec.bodies.push_back(tip);

  HingeSpec fl;
  fl.name = "float";
  fl.p.body = kInertialBodyName;
  fl.p.position_B = Vector3d(0.4, -0.3, 0.2);
  fl.p.R_BP0 = Rot(0.7, Vector3d(1, 2, -1));
  fl.q.body = "base";
  fl.q.position_B = Vector3d(-0.1, 0.2, 0.3);
  fl.q.R_BP0 = Rot(-0.4, Vector3d(0, 1, 3));

  HingeSpec el;
  el.name = "elbow";
  el.p.body = "arm";  // the child is on the p side
  el.p.fe_node = 2;
  el.p.position_B = beam.fe.node_positions_B.row(2).transpose();
  el.p.R_BP0 = Rot(1.1, Vector3d(-1, 1, 0.5));
  el.q.body = "base";
  el.q.position_B = Vector3d(0.5, -0.2, 0.1);
  el.q.R_BP0 = Rot(0.3, Vector3d(2, 0, 1));

  HingeSpec wr;
  wr.name = "wrist";
  wr.p.body = "arm";
  wr.p.fe_node = 4;
  wr.p.position_B = beam.fe.node_positions_B.row(4).transpose();
  wr.p.R_BP0 = Rot(-0.9, Vector3d(1, 1, 1));
  wr.q.body = "tip";
  wr.q.position_B = Vector3d(-0.2, 0.05, 0.1);
  wr.q.R_BP0 = Rot(0.6, Vector3d(0, -1, 2));
  wr.q.modal_translation = (MatrixXd(3, 2) << 0.3, -0.1, 0.2, 0.4, -0.5, 0.1).finished();
  wr.q.modal_rotation = (MatrixXd(3, 2) << 0.7, 0.2, -0.3, 0.5, 0.4, -0.6).finished();

  if (variant == 0) {
    fl.sequence = kinematics::EulerSequence::k123;
    for (int c = 0; c < 6; ++c) fl.coordinates[c] = Free();
    el.sequence = kinematics::EulerSequence::k231;
    el.coordinates = {Free(), Locked(0.4), Sinusoid(0.2, 0.5, 1.3, 0.4),
                      Free(), Locked(0.05), Polynomial({-0.1, 0.3, -0.2})};
    wr.sequence = kinematics::EulerSequence::k313;
    wr.coordinates = {Locked(0.3), Free(), Free(), Locked(-0.02), Locked(0.0), Free()};
    wr.coordinates[1] = Free();
    wr.coordinates[1].initial = 1.0;  // away from the 313 singularity at theta2 = 0
  } else {
    fl.sequence = kinematics::EulerSequence::k321;
    fl.coordinates = {Free(), Sinusoid(0.1, 0.3, 0.8, -0.2), Free(), Free(), Locked(0.2), Free()};
    el.sequence = kinematics::EulerSequence::k123;  // all rotations free: quaternion
    el.coordinates = {Free(), Free(), Free(), Polynomial({0.05, -0.4, 0.1}), Free(), Locked(0.1)};
    wr.sequence = kinematics::EulerSequence::k212;
    wr.coordinates = {Sinusoid(-0.3, 0.2, 2.0, 0.0), Free(), Free(), Free(), Free(), Locked(0.0)};
    wr.coordinates[1].initial = 1.2;
  }
  spec.hinges = {fl, el, wr};
  return spec;
}

int IndexOf(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  EXPECT_NE(it, names.end()) << name;
  return it == names.end() ? 0 : static_cast<int>(it - names.begin());
}

bool AllRotationsFree(const HingeSpec& hs) {
  return hs.coordinates[0].mode == CoordinateMode::kFree &&
         hs.coordinates[1].mode == CoordinateMode::kFree &&
         hs.coordinates[2].mode == CoordinateMode::kFree;
}

// Hinge coordinates and rates the test expects from q, u, t and the spec alone.
struct Expected {
  bool quaternion = false;
  Vector6d beta = Vector6d::Zero(), beta_dot = Vector6d::Zero();  // rot rates: theta_dot or w_PQ_Q
  Quaterniond q_PQ = Quaterniond::Identity();
  Matrix3d R_PQ = Matrix3d::Identity();
};

Expected Expect(const ModelSpec& spec, const Model& model, int k, double t, const VectorXd& q,
                const VectorXd& u, bool homogeneous) {
  const HingeSpec& hs = spec.hinges[k];
  const std::string prefix = "hinge." + hs.name + ".";
  Expected e;
  e.quaternion = AllRotationsFree(hs);
  for (int c = 0; c < 6; ++c) {
    const CoordinateSpec& cs = hs.coordinates[c];
    if (cs.mode == CoordinateMode::kLocked) {
      e.beta(c) = cs.initial;
    } else if (cs.mode == CoordinateMode::kPrescribed) {
      ReferencePrescribed(cs.prescribed, t, &e.beta(c), &e.beta_dot(c));
      if (homogeneous) e.beta_dot(c) = 0.0;
    } else if (!(e.quaternion && c < 3)) {
      e.beta(c) = q(IndexOf(model.position_names(), prefix + kHingeCoordinateNames[c]));
      e.beta_dot(c) =
          u(IndexOf(model.speed_names(), prefix + kHingeCoordinateNames[c] + "_dot"));
    }
  }
  if (e.quaternion) {
    const auto& pn = model.position_names();
    e.q_PQ = Quaterniond(q(IndexOf(pn, prefix + "q_w")), q(IndexOf(pn, prefix + "q_x")),
                         q(IndexOf(pn, prefix + "q_y")), q(IndexOf(pn, prefix + "q_z")))
                 .normalized();
    e.R_PQ = e.q_PQ.toRotationMatrix();
    const auto& sn = model.speed_names();
    e.beta_dot.head<3>() << u(IndexOf(sn, prefix + "w_x")), u(IndexOf(sn, prefix + "w_y")),
        u(IndexOf(sn, prefix + "w_z"));
  } else {
    e.R_PQ = ReferenceRotation(hs.sequence, e.beta.head<3>());
  }
  return e;
}

// Modal coordinates and rates of body b from q and u by name.
VectorXd BodySlice(const Model& model, const std::vector<std::string>& names, int b,
                   const VectorXd& x, const char* suffix) {
  const Body& body = model.body(b);
  VectorXd out(body.num_modes);
  for (int j = 0; j < body.num_modes; ++j)
    out(j) = x(IndexOf(names, "body." + body.name + ".xi" + std::to_string(j + 1) + suffix));
  return out;
}

// Random state: unit quaternions, symmetric-sequence theta2 in [0.6, 2.4], asymmetric in [-1, 1].
void RandomState(const ModelSpec& spec, const Model& model, std::mt19937* gen, VectorXd* q,
                 VectorXd* u) {
  std::uniform_real_distribution<> uni(-1.0, 1.0);
  *q = VectorXd::NullaryExpr(model.num_positions(), [&](Eigen::Index) { return uni(*gen); });
  *u = VectorXd::NullaryExpr(model.num_speeds(), [&](Eigen::Index) { return uni(*gen); });
  for (const HingeSpec& hs : spec.hinges) {
    const std::string prefix = "hinge." + hs.name + ".";
    if (AllRotationsFree(hs)) {
      Eigen::Vector4d quat(uni(*gen), uni(*gen), uni(*gen), uni(*gen));
      quat.normalize();
      const int i = IndexOf(model.position_names(), prefix + "q_w");
      q->segment<4>(i) = quat;  // q_w, q_x, q_y, q_z are consecutive
      EXPECT_EQ(model.position_names()[i + 3], prefix + "q_z");
    } else if (hs.coordinates[1].mode == CoordinateMode::kFree) {
      const int i = IndexOf(model.position_names(), prefix + "theta2");
      (*q)(i) = Symmetric(hs.sequence) ? 1.5 + 0.9 * uni(*gen) : uni(*gen);
    }
  }
}

// Point frame in N from a body pose, computed here (II-75, II-76).
void ReferencePointInN(const HingePoint& point, const BodyWork* body, const VectorXd& xi,
                       Matrix3d* R_NP, Vector3d* p_NP) {
  Matrix3d R_BP = point.R_BP0;
  Vector3d rho = point.r_B;
  if (xi.size() > 0) {
    R_BP = Matrix3d(Hat(point.sigma * xi).exp()) * point.R_BP0;
    rho += point.h * xi;
  }
  if (body == nullptr) {
    *R_NP = R_BP;
    *p_NP = rho;
  } else {
    *R_NP = body->R_NB * R_BP;
    *p_NP = body->p_NB_N + body->R_NB * rho;
  }
}

struct Fixture {
  ModelSpec spec;
  dynamics::BeamFeModel beam;
  std::shared_ptr<const Model> model;
};

Fixture Build(int variant) {
  Fixture f;
  f.spec = MakeThreeBodyTree(variant, &f.beam);
  Diagnostics diags;
  f.model = Compile(f.spec, CompileOptions{}, &diags);
  EXPECT_TRUE(f.model) << diags.FormatAll();
  return f;
}

constexpr double kStep = 1e-3;  // Richardson base step, s

MatrixXd Derivative(const std::function<MatrixXd(double)>& f, double h) {
  auto d = [&](double s) { return MatrixXd((f(s) - f(-s)) / (2.0 * s)); };
  return (4.0 * d(0.5 * h) - d(h)) / 3.0;
}

TEST(MultibodyKinematicsTest, TreeTopologyAsBuilt) {
  for (int variant : {0, 1}) {
    const Fixture f = Build(variant);
    ASSERT_TRUE(f.model);
    const Model& m = *f.model;
    ASSERT_EQ(m.num_bodies(), 3);
    ASSERT_EQ(m.tree_order(), (std::vector<int>{0, 1, 2}));
    EXPECT_FALSE(m.has_loops());
    EXPECT_TRUE(m.hinge(0).p_is_parent);
    EXPECT_FALSE(m.hinge(1).p_is_parent);  // reversed: child `arm` on the p side
    EXPECT_TRUE(m.hinge(2).p_is_parent);
    EXPECT_EQ(m.hinge(variant == 0 ? 0 : 1).quaternion, true);
    EXPECT_EQ(m.hinge(variant == 0 ? 1 : 0).quaternion, false);
    // Compiled point amplitudes: FE node rows of the mode shapes, or the given matrices.
    const MatrixXd& phi = f.beam.fe.mode_shapes;
    EXPECT_EQ((m.hinge(1).p.h - phi.block(12, 0, 3, 3)).norm(), 0.0);
    EXPECT_EQ((m.hinge(1).p.sigma - phi.block(15, 0, 3, 3)).norm(), 0.0);
    EXPECT_EQ((m.hinge(2).p.sigma - phi.block(27, 0, 3, 3)).norm(), 0.0);
    EXPECT_EQ((m.hinge(2).q.h - f.spec.hinges[2].q.modal_translation).norm(), 0.0);
    EXPECT_EQ((m.hinge(2).q.sigma - f.spec.hinges[2].q.modal_rotation).norm(), 0.0);
    EXPECT_GT(m.hinge(2).p.sigma.norm(), 0.1);  // the tip node does rotate elastically
  }
}

// (a) hinge rates and (b) pose consistency on random states.
TEST(MultibodyKinematicsTest, HingeRatesAndPosesMatchTheCoordinates) {
  std::mt19937 gen(31337);
  double worst_rate = 0, worst_rate_h = 0, worst_R = 0, worst_delta = 0, worst_coords = 0;
  double worst_norm = 0;
  for (int variant : {0, 1}) {
    const Fixture f = Build(variant);
    ASSERT_TRUE(f.model);
    const Model& model = *f.model;
    Workspace ws(model), ws_scaled(model);
    for (int trial = 0; trial < 6; ++trial) {
      SCOPED_TRACE("variant " + std::to_string(variant) + " trial " + std::to_string(trial));
      VectorXd q, u;
      RandomState(f.spec, model, &gen, &q, &u);
      const double t = 0.37 * trial;
      UpdatePositions(model, t, q, &ws);
      // A quaternion of any norm in the state stands for the same attitude.
      VectorXd q_scaled = q;
      for (const HingeSpec& hs : f.spec.hinges)
        if (AllRotationsFree(hs))
          q_scaled.segment<4>(IndexOf(model.position_names(), "hinge." + hs.name + ".q_w")) *= 1.7;
      UpdatePositions(model, t, q_scaled, &ws_scaled);
      for (int b = 0; b < model.num_bodies(); ++b) {
        const double e_norm =
            std::max((ws_scaled.bodies[b].R_NB - ws.bodies[b].R_NB).norm(),
                     (ws_scaled.bodies[b].p_NB_N - ws.bodies[b].p_NB_N).norm());
        EXPECT_LT(e_norm, 1e-14);
        worst_norm = std::max(worst_norm, e_norm);
      }
      for (bool homogeneous : {false, true}) {
        UpdateVelocities(model, t, u, homogeneous, &ws);
        for (int k : model.tree_order()) {
          SCOPED_TRACE(model.hinge(k).name + (homogeneous ? " homogeneous" : ""));
          const Hinge& hinge = model.hinge(k);
          const HingeWork& hw = ws.hinges[k];
          const Expected e = Expect(f.spec, model, k, t, q, u, homogeneous);
          const BodyWork* bp = hinge.p.body >= 0 ? &ws.bodies[hinge.p.body] : nullptr;
          const BodyWork& bq = ws.bodies[hinge.q.body];
          // (a) b_p U_m + b_q U_n at the workspace coordinates.
          kinematics::HingeCoefficients b;
          kinematics::CalcHingeCoefficients(hinge, hw.coords, hw.rates,
                                            bp ? bp->xi : VectorXd(), VectorXd(), bq.xi,
                                            VectorXd(), false, &b);
          Vector6d rate = b.b_q * bq.U;
          if (bp) rate += b.b_p * bp->U;
          const double e_rate = (rate - e.beta_dot).norm() / std::max(1.0, e.beta_dot.norm());
          EXPECT_LT(e_rate, 1e-12) << "b U " << rate.transpose() << "\nexpected "
                                   << e.beta_dot.transpose();
          worst_rate = std::max(worst_rate, e_rate);
          // The stored rates themselves.
          const double e_rate_h = (hw.beta_dot - e.beta_dot).norm();
          EXPECT_LT(e_rate_h, 1e-14);
          worst_rate_h = std::max(worst_rate_h, e_rate_h);
          if (homogeneous) continue;
          // (b) relative pose recomputed from the body poses.
          const VectorXd xi_p =
              bp ? BodySlice(model, model.position_names(), hinge.p.body, q, "") : VectorXd();
          const VectorXd xi_q = BodySlice(model, model.position_names(), hinge.q.body, q, "");
          Matrix3d R_NP, R_NQ;
          Vector3d p_NP, p_NQ;
          ReferencePointInN(hinge.p, bp, xi_p, &R_NP, &p_NP);
          ReferencePointInN(hinge.q, &bq, xi_q, &R_NQ, &p_NQ);
          const Matrix3d R_PQ = R_NP.transpose() * R_NQ;
          const Vector3d delta = R_NP.transpose() * (p_NQ - p_NP);
          const double e_R = (R_PQ - e.R_PQ).norm();
          const double e_delta = (delta - e.beta.tail<3>()).norm();
          EXPECT_LT(e_R, 1e-13);
          EXPECT_LT(e_delta, 1e-13);
          worst_R = std::max(worst_R, e_R);
          worst_delta = std::max(worst_delta, e_delta);
          double e_coords = (hw.coords.delta - e.beta.tail<3>()).norm();
          if (!e.quaternion) {
            e_coords = std::max(e_coords, (hw.coords.theta - e.beta.head<3>()).norm());
          } else {
            const Eigen::Vector4d qw = hw.coords.q_PQ.coeffs(), qe = e.q_PQ.coeffs();
            e_coords = std::max(e_coords, std::min((qw - qe).norm(), (qw + qe).norm()));
            // The Euler angles kept for quaternion hinges describe the same attitude.
            e_coords = std::max(
                e_coords, (ReferenceRotation(hinge.sequence, hw.coords.theta) - e.R_PQ).norm());
          }
          EXPECT_LT(e_coords, 1e-13);
          worst_coords = std::max(worst_coords, e_coords);
        }
      }
    }
  }
  std::printf("[worst] (a) b_p U_m + b_q U_n vs expected hinge rates %.2e (stored beta_dot %.2e); "
              "(b) R_PQ from poses %.2e, delta from poses %.2e, workspace coords %.2e, "
              "poses with |q_PQ| = 1.7 %.2e\n",
              worst_rate, worst_rate_h, worst_R, worst_delta, worst_coords, worst_norm);
}

// q(t) along q_dot: Euler angles, translations and xi linearly, quaternions as q exp(w t / 2).
VectorXd AdvancePositions(const ModelSpec& spec, const Model& model, const VectorXd& q,
                          const VectorXd& u, double s) {
  VectorXd out = q;
  for (const HingeSpec& hs : spec.hinges) {
    const std::string prefix = "hinge." + hs.name + ".";
    for (int c = 0; c < 6; ++c) {
      if (hs.coordinates[c].mode != CoordinateMode::kFree) continue;
      if (AllRotationsFree(hs) && c < 3) continue;
      out(IndexOf(model.position_names(), prefix + kHingeCoordinateNames[c])) +=
          s * u(IndexOf(model.speed_names(), prefix + kHingeCoordinateNames[c] + "_dot"));
    }
    if (AllRotationsFree(hs)) {
      const int iq = IndexOf(model.position_names(), prefix + "q_w");
      const int iw = IndexOf(model.speed_names(), prefix + "w_x");
      const Vector3d w = u.segment<3>(iw);  // w_PQ_Q: R_PQ(s) = R_PQ exp(Skew(w s))
      const Quaterniond q0(q(iq), q(iq + 1), q(iq + 2), q(iq + 3));
      const Quaterniond qs = q0 * Quaterniond(Eigen::AngleAxisd(w.norm() * s, w.normalized()));
      out.segment<4>(iq) << qs.w(), qs.x(), qs.y(), qs.z();
    }
  }
  for (int b = 0; b < model.num_bodies(); ++b) {
    const Body& body = model.body(b);
    for (int j = 0; j < body.num_modes; ++j) {
      const std::string name = "body." + body.name + ".xi" + std::to_string(j + 1);
      out(IndexOf(model.position_names(), name)) +=
          s * u(IndexOf(model.speed_names(), name + "_dot"));
    }
  }
  return out;
}

// (c) finite differences of the body poses along q_dot against U from the velocity recursion.
TEST(MultibodyKinematicsTest, VelocityRecursionMatchesDifferencedPositions) {
  std::mt19937 gen(2718);
  double worst_w = 0, worst_v = 0, worst_xi = 0, worst_skew = 0;
  for (int variant : {0, 1}) {
    const Fixture f = Build(variant);
    ASSERT_TRUE(f.model);
    const Model& model = *f.model;
    Workspace ws(model), ws_fd(model);
    for (int trial = 0; trial < 6; ++trial) {
      SCOPED_TRACE("variant " + std::to_string(variant) + " trial " + std::to_string(trial));
      VectorXd q, u;
      RandomState(f.spec, model, &gen, &q, &u);
      const double t = 0.29 * trial;
      UpdatePositions(model, t, q, &ws);
      UpdateVelocities(model, t, u, false, &ws);
      for (int b = 0; b < model.num_bodies(); ++b) {
        SCOPED_TRACE(model.body(b).name);
        const MatrixXd pose_dot = Derivative(
            [&](double s) {
              UpdatePositions(model, t + s, AdvancePositions(f.spec, model, q, u, s), &ws_fd);
              MatrixXd pose(3, 4);
              pose << ws_fd.bodies[b].R_NB, ws_fd.bodies[b].p_NB_N;
              return pose;
            },
            kStep);
        const Matrix3d& R_NB = ws.bodies[b].R_NB;
        const Matrix3d W = R_NB.transpose() * pose_dot.leftCols(3);
        const Vector3d w_fd = Vee(W);
        const Vector3d v_fd = R_NB.transpose() * pose_dot.col(3);
        const VectorXd& U = ws.bodies[b].U;
        const double scale = std::max(1.0, U.head<6>().norm());
        const double e_skew = (W + W.transpose()).norm() / scale;
        const double e_w = (U.head<3>() - w_fd).norm() / scale;
        const double e_v = (U.segment<3>(3) - v_fd).norm() / scale;
        const double e_xi =
            (U.tail(model.body(b).num_modes) -
             BodySlice(model, model.speed_names(), b, u, "_dot")).norm();
        EXPECT_LT(e_skew, 1e-9);
        EXPECT_LT(e_w, 1e-9) << "U " << U.head<3>().transpose() << "\nFD " << w_fd.transpose();
        EXPECT_LT(e_v, 1e-9) << "U " << U.segment<3>(3).transpose() << "\nFD " << v_fd.transpose();
        EXPECT_EQ(e_xi, 0.0);
        worst_w = std::max(worst_w, e_w);
        worst_v = std::max(worst_v, e_v);
        worst_xi = std::max(worst_xi, e_xi);
        worst_skew = std::max(worst_skew, e_skew);
      }
    }
  }
  std::printf("[worst] (c) U vs FD of body poses along q_dot: w_NB_B %.2e, v_NB_B %.2e, xi_dot "
              "%.2e (R^T dR/dt symmetric part %.2e)\n", worst_w, worst_v, worst_xi, worst_skew);
}

}  // namespace
}  // namespace flexdyn::dynamics

namespace flexdyn::dynamics {
namespace {

// SolveDependentSpeeds on the planar four-bar of samples/four_bar.yaml (crank a = 1, coupler
// b = 3, rocker c = 2, ground d = 3 m). Reference: the time derivative of the loop equation
// a e^{i th2} + b e^{i th3} - c e^{i th4} - d = 0 with the absolute link angles read from the body
// rotations, i (a w2 e^{i th2} + b w3 e^{i th3} - c w4 e^{i th4}) = 0 (Uicker, Pennock & Shigley,
// Theory of Machines and Mechanisms, ch. 3), and the ground pivot's relative rate w4.
TEST(MultibodyKinematicsTest, DependentSpeedsCloseTheFourBarLoop) {
  Diagnostics diags;
  const std::shared_ptr<const Model> model =
      Compile(io::ReadModelFile(test::SourcePath("samples/four_bar.yaml"), &diags), CompileOptions{},
              &diags);
  ASSERT_TRUE(model) << diags.FormatAll();
  ASSERT_TRUE(model->has_loops());
  ASSERT_EQ(model->num_independent_speeds(), 1);
  const Eigen::VectorXd y = model->initial_state();
  Workspace ws(*model);
  UpdatePositions(*model, 0.0, y.head(model->num_positions()), &ws);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> rate(-2.0, 2.0);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(model->num_speeds());
    const int independent = model->independent_speeds()[0];
    u(independent) = rate(gen);
    for (int d : model->dependent_speeds()) u(d) = rate(gen);  // garbage to be overwritten
    const double residual = SolveDependentSpeeds(*model, 0.0, &u, &ws);
    EXPECT_LT(residual, 1e-12);
    EXPECT_LT(CalcLoopVelocityResidual(*model, false, &ws).norm(), 1e-12);
    // Absolute angles and rates of crank, coupler, rocker (bodies 0, 1, 2) about z.
    double th[3], w[3];
    for (int j = 0; j < 3; ++j) {
      const Matrix3d& R = ws.bodies[j].R_NB;
      th[j] = std::atan2(R(1, 0), R(0, 0));
      w[j] = ws.bodies[j].U(2);  // w_NB along B: z of B is z of N (planar)
    }
    const std::complex<double> I(0.0, 1.0);
    const std::complex<double> loop_rate = I * (1.0 * w[0] * std::exp(I * th[0]) +
                                                3.0 * w[1] * std::exp(I * th[1]) -
                                                2.0 * w[2] * std::exp(I * th[2]));
    EXPECT_LT(std::abs(loop_rate), 1e-12) << "trial " << trial;
    // The independent speed is kept; the loop's relative rates are the differences of w.
    const auto& names = model->speed_names();
    auto speed = [&](const std::string& name) {
      const auto it = std::find(names.begin(), names.end(), name);
      EXPECT_NE(it, names.end()) << name;
      return u(static_cast<int>(it - names.begin()));
    };
    EXPECT_NEAR(speed("hinge.crank_pivot.theta3_dot"), w[0], 1e-14);
    EXPECT_NEAR(speed("hinge.crank_coupler.theta3_dot"), w[1] - w[0], 1e-12);
    EXPECT_NEAR(speed("hinge.coupler_rocker.theta3_dot"), w[2] - w[1], 1e-12);
    EXPECT_GT(std::abs(w[2]), 1e-3 * std::abs(w[0]));  // the rocker does move
  }
}

// Position-level closure (CloseLoopPositions): from dependent angles off the loop, Newton on
// the dependent positions alone. Reference: the planar loop equation of the four-bar solved by
// hand (two circles) for the coupler's tip at the crank angle held.
TEST(MultibodyKinematicsTest, CloseLoopPositionsHoldsTheCrankAndClosesTheFourBar) {
  Diagnostics diags;
  const std::shared_ptr<const Model> model =
      Compile(io::ReadModelFile(test::SourcePath("samples/four_bar.yaml"), &diags), CompileOptions{},
              &diags);
  ASSERT_TRUE(model) << diags.FormatAll();
  const auto& names = model->position_names();
  auto position = [&](const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    EXPECT_NE(it, names.end()) << name;
    return static_cast<int>(it - names.begin());
  };
  const int crank = position("hinge.crank_pivot.theta3");
  const int coupler = position("hinge.crank_coupler.theta3");
  const int rocker = position("hinge.coupler_rocker.theta3");
  Workspace ws(*model);
  Eigen::VectorXd q = model->initial_state().head(model->num_positions());
  for (const double phi : {1.8, 2.5, 3.3, 4.0, 4.8, 5.5}) {
    // From the closed pose of the crank angle before (the assembly branch kept), the crank
    // turned and the dependent angles pushed off the loop.
    q(crank) = phi;
    q(coupler) += 0.02;
    q(rocker) -= 0.03;
    UpdatePositions(*model, 0.0, q, &ws);
    const double left = CloseLoopPositions(*model, 0.0, q, &ws);
    ASSERT_TRUE(ws.loops_closed) << "phi " << phi;
    EXPECT_LT(left, 1e-14);
    EXPECT_EQ(ws.q_closed(crank), phi);  // the independent position is held exactly
    // Hand solution: the coupler's tip R lies on |R - C| = b and |R - D| = c.
    const double a = 1.0, b = 3.0, c = 2.0, d = 3.0;
    const Eigen::Vector2d C(a * std::cos(phi), a * std::sin(phi)), D(d, 0.0);
    const double L = (D - C).norm();
    const double x = (L * L + b * b - c * c) / (2.0 * L);
    const Eigen::Vector2d e = (D - C) / L, n(-e(1), e(0));
    const Eigen::Vector2d R1 = C + x * e + std::sqrt(b * b - x * x) * n;
    const Eigen::Vector2d R2 = C + x * e - std::sqrt(b * b - x * x) * n;
    const double gamma = ws.q_closed(crank) + ws.q_closed(coupler);
    const Eigen::Vector2d R = C + b * Eigen::Vector2d(std::cos(gamma), std::sin(gamma));
    EXPECT_LT(std::min((R - R1).norm(), (R - R2).norm()), 1e-13) << "phi " << phi;
    const double psi = gamma + ws.q_closed(rocker);
    EXPECT_LT((D + c * Eigen::Vector2d(std::cos(psi), std::sin(psi)) - R).norm(), 1e-13);
    // The workspace holds the closed pose: the rocker body's frame is at psi.
    const Matrix3d& R_N_rocker = ws.bodies[2].R_NB;
    EXPECT_NEAR(std::remainder(std::atan2(R_N_rocker(1, 0), R_N_rocker(0, 0)) - psi, 2 * M_PI),
                0.0, 1e-13);
    q = ws.q_closed;
  }
}

}  // namespace
}  // namespace flexdyn::dynamics
