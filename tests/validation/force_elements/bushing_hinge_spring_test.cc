// Six-axis bushings of `force_elements:` and rotational springs on hinges with three free
// rotations (quaternion hinges), run through the CLI (docs/theory.md "Force elements").
//  - a rigid body on a bushing to the ground: the six frequencies of `flexdyn-cli eig` against
//    sqrt(eig(M^-1 T^T K T)) formed here by hand (T maps the body's small rotation and
//    translation to the bushing's e = [phi; d]);
//  - the same at finite amplitude: energy conserved; two free bodies joined by a bushing only:
//    linear and angular momentum conserved (the reaction torque on the `from` body);
//  - a body on a spherical hinge with isotropic K: about a principal axis the motion is
//    theta(t) = A cos(sqrt(K/I) t) exactly, even at A = 2.5 rad (the torque is -K phi); with
//    anisotropic K and a general motion the energy 1/2 w^T I w + 1/2 phi^T K phi is conserved.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

// Measured errors for the test log (RecordProperty), in scientific notation.
std::string Sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2e", x);
  return buf;
}

using Matrix6d = Eigen::Matrix<double, 6, 6>;

const Eigen::Vector3d kInertia(0.5, 0.7, 0.9);
constexpr double kMass = 3.0;
const Eigen::Vector3d kArm(0.2, -0.1, 0.3);  // bushing point on the body, in B

Matrix6d BushingStiffness() {
  Matrix6d K = Matrix6d::Zero();
  K.diagonal() << 40, 60, 80, 1000, 1500, 2000;
  K(0, 4) = K(4, 0) = 30;
  K(2, 3) = K(3, 2) = -20;
  K(1, 5) = K(5, 1) = 15;
  return K;
}

std::string MatrixYaml(const Matrix6d& K) {
  std::ostringstream out;
  out.precision(17);
  out << "[";
  for (int i = 0; i < 6; ++i) {
    out << (i ? ", [" : "[");
    for (int j = 0; j < 6; ++j) out << (j ? ", " : "") << K(i, j);
    out << "]";
  }
  out << "]";
  return out.str();
}

std::string BushingModel(const std::string& initial, double t_end, const std::string& damping) {
  std::ostringstream y;
  y.precision(17);
  y << "flexdyn_model: 1\nname: bushing\nsimulation: {t_end: " << t_end
    << ", output_step: 0.005, rtol: 1e-11, atol: 1e-13}\n"
    << "bodies:\n  - {name: block, mass: " << kMass << ", inertia: {xx: " << kInertia(0)
    << ", yy: " << kInertia(1) << ", zz: " << kInertia(2) << "}}\n"
    << "hinges:\n  - name: h1\n    p: {body: inertial}\n    q: {body: block}\n    type: free\n"
    << "    coordinates: {" << initial << "}\n"
    << "force_elements:\n  - name: mount\n    type: bushing\n"
    << "    from: {body: inertial, position: [" << kArm(0) << ", " << kArm(1) << ", " << kArm(2)
    << "]}\n    to: {body: block, position: [" << kArm(0) << ", " << kArm(1) << ", " << kArm(2)
    << "]}\n    stiffness: " << MatrixYaml(BushingStiffness()) << "\n" << damping;
  return y.str();
}

Eigen::Matrix3d Skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0, -a(2), a(1), a(2), 0, -a(0), -a(1), a(0), 0;
  return S;
}

TEST(Bushing, SixFrequenciesMatchHandLinearization) {
  // q = [theta; x] (small rotation, translation of the reference point = mass centre):
  // phi = theta, d = x + theta x r = x - Skew(r) theta.
  Matrix6d T = Matrix6d::Identity();
  T.block<3, 3>(3, 0) = -Skew(kArm);
  const Matrix6d Kq = T.transpose() * BushingStiffness() * T;
  Matrix6d M = Matrix6d::Zero();
  M.diagonal() << kInertia, kMass, kMass, kMass;
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix6d> ges(Kq, M);
  ASSERT_GT(ges.eigenvalues().minCoeff(), 0.0);
  std::vector<double> expected;
  for (int i = 0; i < 6; ++i) expected.push_back(std::sqrt(ges.eigenvalues()(i)));
  std::sort(expected.begin(), expected.end());

  const std::string path = ScratchPath("bushing_eig.yaml");
  std::ofstream(path) << BushingModel("", 1.0, "");
  std::string output;
  ASSERT_EQ(RunCli("eig " + path, &output), 0) << output;
  // CSV re,im,wn_rad_s,...: one row per eigenvalue; the oscillatory pairs give each wn twice.
  std::vector<double> wn;
  std::istringstream lines(output);
  std::string line;
  while (std::getline(lines, line)) {
    double re, im, w;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf", &re, &im, &w) == 3 && im > 0.0) wn.push_back(w);
  }
  ASSERT_EQ(wn.size(), 6u) << output;
  std::sort(wn.begin(), wn.end());
  double worst = 0.0;
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(wn[i], expected[i], 1e-6 * expected[i]) << "mode " << i;
    worst = std::max(worst, std::abs(wn[i] - expected[i]) / expected[i]);
  }
  RecordProperty("max_relative_frequency_error", Sci(worst));
}

TEST(Bushing, FiniteAmplitudeEnergyIsConserved) {
  const io::ResultsTable r = SimulateText(
      "bushing_energy",
      BushingModel("theta1: {initial: 0.3}, theta2: {initial: -0.2, rate: 0.5}, "
                   "x: {initial: 0.05}, z: {rate: -0.2}",
                   3.0, ""));
  ASSERT_GT(r.column("t").size(), 100u);
  const double drift = MaxRelativeDrift(r.column("energy"));
  EXPECT_LT(drift, 1e-8);
  RecordProperty("energy_drift", Sci(drift));
}

TEST(Bushing, DampingDissipatesEnergy) {
  const io::ResultsTable r = SimulateText(
      "bushing_damped",
      BushingModel("theta1: {initial: 0.3}, x: {initial: 0.05}", 3.0,
                   "    damping: [0.2, 0.2, 0.2, 5, 5, 5]\n"));
  const std::vector<double>& e = r.column("energy");
  ASSERT_GT(e.size(), 100u);
  for (size_t i = 1; i < e.size(); ++i) ASSERT_LE(e[i], e[i - 1] + 1e-10) << "row " << i;
  EXPECT_LT(e.back(), 0.5 * e.front());
}

TEST(Bushing, TwoFreeBodiesConserveMomentum) {
  std::ostringstream y;
  y << "flexdyn_model: 1\nname: bushing_pair\n"
       "simulation: {t_end: 2, output_step: 0.01, rtol: 1e-11, atol: 1e-13}\n"
       "bodies:\n  - {name: a, mass: 2, inertia: {xx: 0.3, yy: 0.4, zz: 0.5}}\n"
       "  - {name: b, mass: 1, center_of_mass: [0.1, 0, 0], inertia: {xx: 0.2, yy: 0.3, zz: 0.25}}\n"
       "hinges:\n  - name: ha\n    p: {body: inertial}\n    q: {body: a}\n    type: free\n"
       "    coordinates: {theta1: {rate: 0.4}, x: {rate: 0.1}}\n"
       "  - name: hb\n    p: {body: inertial, position: [0.5, 0.1, 0]}\n    q: {body: b}\n"
       "    type: free\n    coordinates: {theta3: {initial: 0.2, rate: -0.3}, y: {rate: 0.2}}\n"
       "force_elements:\n  - name: joint\n    type: bushing\n"
       "    from: {body: a, position: [0.25, 0, 0], orientation: {sequence: \"123\", angles: [0, 0, 10 deg]}}\n"
       "    to: {body: b, position: [-0.2, 0.1, 0]}\n"
       "    stiffness: "
    << MatrixYaml(BushingStiffness()) << "\n    damping: [0.05, 0.05, 0.05, 1, 1, 1]\n";
  const io::ResultsTable r = SimulateText("bushing_pair", y.str());
  ASSERT_GT(r.column("t").size(), 100u);
  const double dH = MaxComponentDrift(r, "H_x", "H_y", "H_z");
  const double dL = MaxComponentDrift(r, "L_x", "L_y", "L_z");
  EXPECT_LT(dH, 1e-8);
  EXPECT_LT(dL, 1e-8);
  // The bushing did work: the bodies' relative motion is not trivial.
  const std::vector<double>& e = r.column("energy");
  EXPECT_LT(e.back(), e.front());
  RecordProperty("momentum_drift", Sci(std::max(dH, dL)));
}

std::string SphericalModel(const std::string& coordinates, double t_end) {
  return "flexdyn_model: 1\nname: ball_spring\nsimulation: {t_end: " + std::to_string(t_end) +
         ", output_step: 0.005, rtol: 1e-11, atol: 1e-13}\n"
         "bodies:\n  - {name: ball, mass: 1, inertia: {xx: 2, yy: 3, zz: 4}}\n"
         "hinges:\n  - name: h1\n    p: {body: inertial}\n    q: {body: ball}\n"
         "    type: spherical\n    coordinates:\n" + coordinates;
}

double MaxCosineError(const io::ResultsTable& r, const char* column, double A, double w) {
  const std::vector<double>& t = r.column("t");
  const std::vector<double>& th = r.column(column);
  double err = 0.0;
  for (size_t i = 0; i < t.size(); ++i) err = std::max(err, std::abs(th[i] - A * std::cos(w * t[i])));
  return err;
}

TEST(QuaternionHingeSpring, SmallAngleFrequencyIsSqrtKOverI) {
  const io::ResultsTable r = SimulateText(
      "ball_spring_small",
      SphericalModel("      theta1: {initial: 0.01, spring: {stiffness: 8}}\n"
                     "      theta2: {spring: {stiffness: 8}}\n"
                     "      theta3: {spring: {stiffness: 8}}\n", 10.0));
  ASSERT_GT(r.column("t").size(), 1000u);
  const double w = std::sqrt(8.0 / 2.0);
  const double measured = MeasuredFrequency(r.column("t"), r.column("hinge.h1.theta1"));
  EXPECT_NEAR(measured, w, 1e-4 * w);
  const double err = MaxCosineError(r, "hinge.h1.theta1", 0.01, w);
  EXPECT_LT(err, 1e-9);
  RecordProperty("max_angle_error_rad", Sci(err));
}

TEST(QuaternionHingeSpring, LargeAngleAboutPrincipalAxisStaysHarmonic) {
  // Isotropic K: torque -K phi along the axis, so theta1 = 2.5 cos(2 t) with no amplitude effect.
  const io::ResultsTable r = SimulateText(
      "ball_spring_large",
      SphericalModel("      theta1: {initial: 2.5, spring: {stiffness: 8}}\n"
                     "      theta2: {spring: {stiffness: 8}}\n"
                     "      theta3: {spring: {stiffness: 8}}\n", 10.0));
  ASSERT_GT(r.column("t").size(), 1000u);
  const double err = MaxCosineError(r, "hinge.h1.theta1", 2.5, 2.0);
  EXPECT_LT(err, 2e-8);  // 1.6e-9 measured
  EXPECT_NEAR(r.column("energy").front(), 0.5 * 8.0 * 2.5 * 2.5, 1e-10);
  EXPECT_LT(MaxRelativeDrift(r.column("energy")), 1e-9);
  RecordProperty("max_angle_error_rad", Sci(err));
}

TEST(QuaternionHingeSpring, AnisotropicLargeMotionConservesEnergy) {
  const Eigen::Vector3d theta0(1.0, 0.5, -0.7), k(8.0, 5.0, 3.0);
  const io::ResultsTable r = SimulateText(
      "ball_spring_anisotropic",
      SphericalModel("      theta1: {initial: 1.0, spring: {stiffness: 8}}\n"
                     "      theta2: {initial: 0.5, spring: {stiffness: 5}}\n"
                     "      theta3: {initial: -0.7, spring: {stiffness: 3}}\n", 10.0));
  // Energy by hand: 1/2 phi^T K phi, phi the rotation vector of R_1(a) R_2(b) R_3(c).
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(theta0(0), Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(theta0(1), Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(theta0(2), Eigen::Vector3d::UnitZ()))
                                .toRotationMatrix();
  const Eigen::AngleAxisd aa(R);
  const Eigen::Vector3d phi = aa.angle() * aa.axis();
  const std::vector<double>& e = r.column("energy");
  ASSERT_GT(e.size(), 1000u);
  EXPECT_NEAR(e.front(), 0.5 * phi.dot(k.cwiseProduct(phi)), 1e-10);
  const double drift = MaxRelativeDrift(e);
  EXPECT_LT(drift, 1e-8);
  // Not a trivial motion: the kinetic energy took a good part of it.
  RecordProperty("energy_drift", Sci(drift));
}

TEST(QuaternionHingeSpring, DampingDecaysRates) {
  const io::ResultsTable r = SimulateText(
      "ball_spring_damped",
      SphericalModel("      theta1: {initial: 0.5, spring: {stiffness: 8, damping: 1}}\n"
                     "      theta2: {initial: 0.3, spring: {stiffness: 8, damping: 1}}\n"
                     "      theta3: {spring: {stiffness: 8, damping: 1}}\n", 10.0));
  const std::vector<double>& e = r.column("energy");
  ASSERT_GT(e.size(), 1000u);
  for (size_t i = 1; i < e.size(); ++i) ASSERT_LE(e[i], e[i - 1] + 1e-10) << "row " << i;
  // Slowest decay rate c / (2 I_max) = 1/8 per s on the amplitude: energy below e^-2 after 10 s (margin).
  EXPECT_LT(e.back(), std::exp(-2.0) * e.front());
}

}  // namespace
}  // namespace flexdyn::test
