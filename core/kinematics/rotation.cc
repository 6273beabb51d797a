#include "core/kinematics/rotation.h"

#include <unsupported/Eigen/AutoDiff>
#include <algorithm>
#include <cctype>

namespace flexdyn::kinematics {

std::array<int, 3> SequenceAxes(EulerSequence sequence) {
  // CR-144020 Table B-1, indexed by the type number. A table rather than a switch: called a few
  // times per hinge per evaluation, the switch showed at ~3 % of a rigid-chain evaluation.
  static constexpr std::array<std::array<int, 3>, 13> kAxes = {{
      {0, 1, 2},                                      // (no type 0)
      {0, 1, 2}, {0, 1, 0}, {0, 2, 0}, {0, 2, 1},     // 123 121 131 132
      {1, 2, 0}, {1, 2, 1}, {1, 0, 1}, {1, 0, 2},     // 231 232 212 213
      {2, 0, 1}, {2, 0, 2}, {2, 1, 2}, {2, 1, 0}}};   // 312 313 323 321
  const int type = static_cast<int>(sequence);
  return type >= 1 && type <= 12 ? kAxes[type] : kAxes[0];
}

bool IsSymmetricSequence(EulerSequence sequence) {
  const std::array<int, 3> a = SequenceAxes(sequence);
  return a[0] == a[2];
}

std::optional<EulerSequence> ParseEulerSequence(const std::string& text) {
  if (text.size() != 3) return std::nullopt;
  std::array<int, 3> axes{};
  for (int i = 0; i < 3; ++i) {
    const char c = static_cast<char>(std::tolower(static_cast<unsigned char>(text[i])));
    if (c >= '1' && c <= '3') axes[i] = c - '1';
    else if (c >= 'x' && c <= 'z') axes[i] = c - 'x';
    else return std::nullopt;
  }
  for (int type = 1; type <= 12; ++type) {
    const auto sequence = static_cast<EulerSequence>(type);
    if (SequenceAxes(sequence) == axes) return sequence;
  }
  return std::nullopt;
}

std::string ToString(EulerSequence sequence) {
  const std::array<int, 3> a = SequenceAxes(sequence);
  return {static_cast<char>('1' + a[0]), static_cast<char>('1' + a[1]),
          static_cast<char>('1' + a[2])};
}

double SingularityMeasure(EulerSequence sequence, double theta2) {
  // Exact values at a zero angle (the usual locked one) without the sin/cos call.
  if (theta2 == 0.0) return IsSymmetricSequence(sequence) ? 0.0 : 1.0;
  return IsSymmetricSequence(sequence) ? std::abs(std::sin(theta2)) : std::abs(std::cos(theta2));
}

namespace {
using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;

Vec3<Dual> MakeDual(const Eigen::Vector3d& value, const Eigen::Vector3d& rate) {
  Vec3<Dual> x;
  for (int i = 0; i < 3; ++i) {
    x(i).value() = value(i);
    x(i).derivatives() = Eigen::Matrix<double, 1, 1>(rate(i));
  }
  return x;
}

double WrapNear(double angle, double near) {
  const double two_pi = 2.0 * M_PI;
  return angle + two_pi * std::round((near - angle) / two_pi);
}

// Sign of the permutation (i, j, k) of (0, 1, 2): +1 cyclic, -1 anticyclic.
double PermutationSign(int i, int j) { return ((j - i + 3) % 3 == 1) ? 1.0 : -1.0; }
}  // namespace

Eigen::Matrix3d CalcPiDot(EulerSequence sequence, const Eigen::Vector3d& theta,
                          const Eigen::Vector3d& theta_dot) {
  const Mat3<Dual> pi = CalcPi<Dual>(sequence, MakeDual(theta, theta_dot));
  Eigen::Matrix3d pi_dot;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) pi_dot(r, c) = pi(r, c).derivatives()(0);
  return pi_dot;
}

Eigen::Matrix3d CalcPiInverseDot(EulerSequence sequence, const Eigen::Vector3d& theta,
                                 const Eigen::Vector3d& theta_dot) {
  const Eigen::Matrix3d pi_inv = CalcPiInverse<double>(sequence, theta);
  return -pi_inv * CalcPiDot(sequence, theta, theta_dot) * pi_inv;
}

Eigen::Vector3d CalcEulerAngles(EulerSequence sequence, const Eigen::Matrix3d& R,
                                const Eigen::Vector3d& near) {
  const std::array<int, 3> ax = SequenceAxes(sequence);
  const int i = ax[0];
  const int j = ax[1];
  const double s = PermutationSign(i, j);
  // theta2 from atan2 of the row-i entries (|cos theta2| or |sin theta2| from a hypot), not from
  // asin/acos: those lose half the digits near the singularity and, where R(i,i) or R(i,k) rounds
  // to 1 - eps, gave theta2 ~ 1.5e-8 with theta1, theta3 taken from rounding noise.
  double a_free, b, measure;  // measure = |cos theta2| or |sin theta2|
  if (ax[0] != ax[2]) {
    const int k = ax[2];
    measure = std::hypot(R(i, i), R(i, j));
    b = std::atan2(s * R(i, k), measure);
    a_free = std::atan2(-s * R(j, k), R(k, k));
  } else {
    const int m = 3 - i - j;
    measure = std::hypot(R(i, j), R(i, m));
    b = std::atan2(measure, R(i, i));
    a_free = std::atan2(R(j, i), -s * R(m, i));
  }
  // Near gimbal lock only theta1 +/- theta3 is defined and a_free is rounding noise. Keep theta1 at
  // `near` whenever that changes the rebuilt R by no more than rounding (error ~ measure * shift).
  const double shift = std::abs(WrapNear(a_free - near(0), 0.0));
  const double a = (measure * shift <= 1e-14) ? near(0) : a_free;
  // theta3 from the residual R_a3(theta3) = (R_a1(theta1) R_a2(theta2))^T R, so that it is
  // consistent with theta1 even where theta1 is ill-conditioned.
  const Eigen::Matrix3d Rc =
      (ElementaryRotation<double>(ax[0], a) * ElementaryRotation<double>(ax[1], b)).transpose() * R;
  const int k1 = (ax[2] + 1) % 3;
  const int k2 = (ax[2] + 2) % 3;
  const double c = std::atan2(Rc(k2, k1) - Rc(k1, k2), Rc(k1, k1) + Rc(k2, k2));
  Eigen::Vector3d first(a, b, c), second;
  if (ax[0] != ax[2]) {
    second << a + M_PI, M_PI - b, c + M_PI;
  } else {
    second << a + M_PI, -b, c + M_PI;
  }
  for (Eigen::Vector3d* candidate : {&first, &second}) {
    for (int n = 0; n < 3; ++n) (*candidate)(n) = WrapNear((*candidate)(n), near(n));
  }
  return (first - near).squaredNorm() <= (second - near).squaredNorm() ? first : second;
}

}  // namespace flexdyn::kinematics
