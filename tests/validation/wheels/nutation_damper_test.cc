// Nutation damper on a minor-axis spinner (samples/minor_axis_damper.yaml, issue 4 section 7)
// through the real CLI: H is conserved, the energy only falls, and the spin ends on the major
// axis at w_final = |H| / I_max (= w0 I_min / I_max for a pure minor-axis start).
//
// Physics (Kelvin/Thomson major-axis rule; Hughes, "Spacecraft Attitude Dynamics", ch. 5): with
// no external torque H is fixed, and among the motions of a rigid body with that H the energy
// E = |H|^2 / 2I of a pure spin is largest about the minor axis and smallest about the major one.
// A quasi-rigid body with an internal energy sink keeps H and loses E, so a minor-axis spin is
// unstable (any loss grows the nutation: Explorer 1, 1958) and the motion ends, once nothing
// moves inside, as a pure spin about the major axis.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// The numbers of samples/minor_axis_damper.yaml, repeated here so that the references are worked
// out from the model data and not from FlexDyn output (the t = 0 checks below catch a mismatch).
// Bus and damper are principal along the bus axes, both about the bus mass centre, where the
// damper ring is centred: the locked total is their sum, with no parallel-axis terms.
const Eigen::Vector3d kBusInertia(115.0, 90.0, 55.0);  // kg m^2, bus without the damper
const Eigen::Vector3d kDamperInertia(5.0, 10.0, 5.0);  // ring: 10 kg, radius 1 m, axis y
const Eigen::Vector3d kInitialRate(0.02, 0.0, 2.0);    // rad/s: w0 = 2 about z, 1 % kick about x
constexpr double kSpinRate = 2.0;                      // w0, rad/s

struct LockedInertia {
  double I_min = 0.0, I_max = 0.0;
  Eigen::Vector3d minor_axis, major_axis;  // unit principal axes in the bus frame
};

LockedInertia CalcLockedInertia() {
  const Eigen::Matrix3d I = (kBusInertia + kDamperInertia).asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);  // eigenvalues ascending
  LockedInertia li;
  li.I_min = eig.eigenvalues()(0);
  li.I_max = eig.eigenvalues()(2);
  li.minor_axis = eig.eigenvectors().col(0);
  li.major_axis = eig.eigenvectors().col(2);
  return li;
}

// Angle (rad) between the bus angular velocity in row i and the axis (either sense).
double AngleToAxis(const io::ResultsTable& r, int i, const Eigen::Vector3d& axis) {
  const Eigen::Vector3d w(r.column("hinge.float.w_x")[i], r.column("hinge.float.w_y")[i],
                          r.column("hinge.float.w_z")[i]);
  return std::acos(std::min(1.0, std::abs(w.dot(axis)) / w.norm()));
}

std::string ReadSample() {
  std::ifstream in(SourcePath("samples/minor_axis_damper.yaml"));
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Reference (closed form). The bearing rate starts at zero, so at t = 0 the system spins
// rigidly with the locked inertia I (bus + damper): H = I w(0), E0 = w(0)^T I w(0) / 2; for a
// pure minor-axis start |H| = I_min w0 (here, with the kick, |H| = w0 sqrt(I_min^2 +
// (I_max kick/w0)^2), 2e-4 above it). H is conserved (no external torque, CR-144020 appendix D).
// The bearing dissipates c theta_dot^2 until theta_dot stays zero, i.e. until the system turns
// rigidly with no bearing torque: then the rotor's J w_y is constant, which by Euler's equation
// I_y w_y' = (I_z - I_x) w_z w_x means a steady spin about a principal axis; the minor and the
// intermediate axis are unstable under the energy sink, so the end is the major axis with
// |w_final| = |H| / I_max and E_final = |H|^2 / (2 I_max). The rotor is axisymmetric about its
// bearing axis, so its angle does not change I and the end state is exact.
TEST(NutationDamper, MinorAxisSpinnerEndsOnMajorAxis) {
  const LockedInertia li = CalcLockedInertia();
  ASSERT_GT(li.major_axis.cwiseAbs()(0), 1.0 - 1e-12);  // major x, minor z: as the sample says
  ASSERT_GT(li.minor_axis.cwiseAbs()(2), 1.0 - 1e-12);
  const Eigen::Matrix3d I = (kBusInertia + kDamperInertia).asDiagonal();
  const Eigen::Vector3d H_ref = I * kInitialRate;  // bus frame = N at t = 0
  const double E0_ref = 0.5 * kInitialRate.dot(I * kInitialRate);
  const double w_final_ref = H_ref.norm() / li.I_max;
  const double w_final_pure = kSpinRate * li.I_min / li.I_max;  // issue 4: w0 I_min / I_max
  const double E_final_ref = H_ref.squaredNorm() / (2.0 * li.I_max);

  const io::ResultsTable r = SimulateSample("samples/minor_axis_damper.yaml", "minor_axis_damper");
  ASSERT_GT(r.num_rows(), 1000);
  const int last = r.num_rows() - 1;

  // t = 0: the model is the one the references were computed for.
  const Eigen::Vector3d H0(r.column("H_x").front(), r.column("H_y").front(),
                           r.column("H_z").front());
  EXPECT_LT((H0 - H_ref).norm(), 1e-12 * H_ref.norm());
  const auto& e = r.column("energy");
  EXPECT_NEAR(e.front(), E0_ref, 1e-12 * E0_ref);

  // (a) H conserved.
  const double h_drift = MaxComponentDrift(r, "H_x", "H_y", "H_z") / H_ref.norm();
  // (b) energy non-increasing between output rows, to the integration tolerance (rtol 1e-11).
  double rise = -1e300;
  for (size_t i = 1; i < e.size(); ++i) rise = std::max(rise, e[i] - e[i - 1]);
  // (c) the end state.
  const double angle_major = AngleToAxis(r, last, li.major_axis);
  const double angle_start = AngleToAxis(r, 0, li.major_axis);
  const Eigen::Vector3d w_end(r.column("hinge.float.w_x")[last], r.column("hinge.float.w_y")[last],
                              r.column("hinge.float.w_z")[last]);
  const double bearing_rate = std::abs(r.column("hinge.damper_bearing.theta1_dot")[last]);
  double t_flip = 0.0;  // last time the spin axis was more than 1 deg off the major axis
  for (int i = 0; i < r.num_rows(); ++i)
    if (AngleToAxis(r, i, li.major_axis) > M_PI / 180.0) t_flip = r.column("t")[i];

  std::printf("minor-axis damper: H drift %.3e (relative), largest energy step %+.3e J, energy "
              "%.6f -> %.6f J (loss %.6f J; closed form end %.6f J)\n",
              h_drift, rise, e.front(), e.back(), e.front() - e.back(), E_final_ref);
  std::printf("minor-axis damper: spin axis %.4f deg -> %.3e deg off the major axis (within 1 deg "
              "from t = %.2f s); |w_end| = %.9f rad/s, / (|H|/I_max) - 1 = %.3e, / (w0 I_min/I_max)"
              " - 1 = %.3e; bearing rate %.1e rad/s\n",
              angle_start * kRadToDeg, angle_major * kRadToDeg, t_flip, w_end.norm(),
              w_end.norm() / w_final_ref - 1.0, w_end.norm() / w_final_pure - 1.0, bearing_rate);
  EXPECT_LT(h_drift, 1e-8);
  EXPECT_LT(rise, 1e-10 * E0_ref);
  EXPECT_NEAR(e.back(), E_final_ref, 1e-7 * E0_ref);  // the whole loss E0 - H^2/2I_max went
  EXPECT_LT(angle_major * kRadToDeg, 0.01);
  EXPECT_LT(std::abs(w_end.norm() / w_final_pure - 1.0), 1e-3);
  EXPECT_LT(std::abs(w_end.norm() / w_final_ref - 1.0), 1e-7);
  EXPECT_LT(bearing_rate, 1e-5 * w_final_ref);  // turning rigidly (residual nutation ~1e-6)
  EXPECT_LT(t_flip, 250.0);                     // the transfer is over well before t_end
}

// Reference (control run: the damping is what flips the spin). With the bearing damping set to
// zero the system is conservative; the free rotor keeps its absolute spin J (w_y + theta_dot) = 0,
// so the bus moves as a rigid body of inertia (120, 100 - 10, 60) kg m^2, whose minor axis z is
// still a stable spin axis (an energy maximum for fixed H). The nutation stays at its initial size
// (w starts 0.57 deg off z) and the energy stays constant.
TEST(NutationDamper, UndampedRotorKeepsTheMinorAxisSpin) {
  std::string text = ReadSample();
  const std::string damping = "damping: 6 N m s/rad";
  ASSERT_NE(text.find(damping), std::string::npos);
  text.replace(text.find(damping), damping.size(), "damping: 0");
  const io::ResultsTable r = SimulateText("minor_axis_undamped", text);
  ASSERT_GT(r.num_rows(), 1000);
  const LockedInertia li = CalcLockedInertia();
  double worst = 0.0;
  for (int i = 0; i < r.num_rows(); ++i) worst = std::max(worst, AngleToAxis(r, i, li.minor_axis));
  const double e_drift = MaxRelativeDrift(r.column("energy"));
  std::printf("undamped rotor: spin axis at most %.4f deg off the minor axis, energy drift %.3e\n",
              worst * kRadToDeg, e_drift);
  EXPECT_LT(worst * kRadToDeg, 2.0);
  EXPECT_LT(e_drift, 1e-10);
}

}  // namespace
}  // namespace flexdyn::test
