#include "core/linear/transfer_function.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/linear/balance.h"
#include "core/linear/zeros.h"

namespace flexdyn::linear {

TransferFunction CalcTransferFunction(const StateSpace& siso, const TransferFunctionOptions& options) {
  ValidateStateSpace(siso, "transfer function");
  if (siso.num_inputs() != 1 || siso.num_outputs() != 1) {
    throw std::invalid_argument("transfer function: select one input and one output (the system has " +
                                std::to_string(siso.num_inputs()) + " inputs and " +
                                std::to_string(siso.num_outputs()) + " outputs)");
  }
  TransferFunction tf;
  tf.input_name = siso.input_names.at(0);
  tf.output_name = siso.output_names.at(0);
  tf.feedthrough = siso.D(0, 0);
  tf.poles = CalcEigenvalues(siso.A);
  SortComplex(&tf.poles);
  const SisoZeros z = CalcSisoZeros(siso, options.rank_tolerance);
  tf.zeros = z.zeros;
  tf.root_gain = z.root_gain;
  tf.relative_degree = z.relative_degree;
  tf.identically_zero = z.identically_zero;
  const double amax = siso.A.size() > 0 ? siso.A.cwiseAbs().maxCoeff() : 0.0;
  tf.origin_tolerance =
      options.origin_tolerance >= 0.0 ? options.origin_tolerance : 1e-9 * std::max(1.0, amax);
  // k_B = k_R prod(-z) / prod(-p) over the roots away from the origin, accumulated in logarithms so
  // that 100+ factors neither overflow nor underflow.
  std::complex<double> log_sum = 0.0;
  for (Eigen::Index i = 0; i < tf.zeros.size(); ++i) {
    if (std::abs(tf.zeros(i)) <= tf.origin_tolerance) {
      ++tf.num_origin_zeros;
    } else {
      log_sum += std::log(-tf.zeros(i));
    }
  }
  for (Eigen::Index i = 0; i < tf.poles.size(); ++i) {
    if (std::abs(tf.poles(i)) <= tf.origin_tolerance) {
      ++tf.num_origin_poles;
    } else {
      log_sum -= std::log(-tf.poles(i));
    }
  }
  tf.bode_gain = tf.identically_zero ? 0.0 : tf.root_gain * std::exp(log_sum).real();
  return tf;
}

namespace {

// Bode factors of the roots away from the origin (see CalcBodeForm).
std::vector<BodeFactor> MakeBodeFactors(const Eigen::VectorXcd& roots, double origin_tolerance,
                                        double imag_tolerance) {
  std::vector<BodeFactor> factors;
  for (Eigen::Index i = 0; i < roots.size(); ++i) {
    const std::complex<double> r = roots(i);
    const double mag = std::abs(r);
    if (mag <= origin_tolerance) continue;
    BodeFactor f;
    if (std::abs(r.imag()) <= imag_tolerance * std::max(1.0, mag)) {
      // (s - r) = -r (1 + s tau), tau = -1/r
      f.order = 1;
      f.root = r.real();
      f.tau_s = -1.0 / r.real();
      f.corner_rad_s = std::abs(r.real());
    } else if (r.imag() > 0.0) {
      // (s - r)(s - r*) = wn^2 (1 + 2 zeta s/wn + s^2/wn^2)
      f.order = 2;
      f.root = r;
      f.wn_rad_s = mag;
      f.corner_rad_s = mag;
      f.zeta = -r.real() / mag;
    } else {
      continue;  // the conjugate of a listed pair
    }
    factors.push_back(f);
  }
  std::stable_sort(factors.begin(), factors.end(), [](const BodeFactor& a, const BodeFactor& b) {
    return a.corner_rad_s < b.corner_rad_s;
  });
  return factors;
}

std::string G6(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

std::string FactorProduct(const std::vector<BodeFactor>& factors, int origin) {
  std::string s;
  if (origin == 1) s += "s";
  if (origin > 1) s += "s^" + std::to_string(origin);
  for (const BodeFactor& f : factors) {
    if (f.order == 1) {
      s += "(1 " + std::string(f.tau_s < 0 ? "- " : "+ ") + G6(std::abs(f.tau_s)) + " s)";
    } else {
      s += "(1 " + std::string(f.zeta < 0 ? "- " : "+ ") + G6(std::abs(2.0 * f.zeta / f.wn_rad_s)) +
           " s + s^2/" + G6(f.wn_rad_s * f.wn_rad_s) + ")";
    }
  }
  return s;
}

}  // namespace

BodeForm CalcBodeForm(const TransferFunction& tf, double imag_tolerance) {
  BodeForm form;
  form.gain = tf.bode_gain;
  form.num_origin_zeros = tf.num_origin_zeros;
  form.num_origin_poles = tf.num_origin_poles;
  if (tf.identically_zero) return form;
  form.numerator = MakeBodeFactors(tf.zeros, tf.origin_tolerance, imag_tolerance);
  form.denominator = MakeBodeFactors(tf.poles, tf.origin_tolerance, imag_tolerance);
  return form;
}

std::string FormatBodeForm(const BodeForm& form) {
  const std::string num = FactorProduct(form.numerator, form.num_origin_zeros);
  const std::string den = FactorProduct(form.denominator, form.num_origin_poles);
  std::string s = G6(form.gain);
  if (!num.empty()) s += " " + num;
  if (!den.empty()) s += " / (" + den + ")";
  return s;
}

std::complex<double> EvalFactors(const TransferFunction& tf, const std::complex<double>& s) {
  if (tf.identically_zero) return 0.0;
  std::complex<double> g = tf.root_gain;
  // interleave numerator and denominator factors to limit overflow
  const Eigen::Index nz = tf.zeros.size();
  const Eigen::Index np = tf.poles.size();
  for (Eigen::Index i = 0; i < std::max(nz, np); ++i) {
    if (i < nz) g *= (s - tf.zeros(i));
    if (i < np) g /= (s - tf.poles(i));
  }
  return g;
}

double FactorArgument(const std::complex<double>& root, double w_rad_s) {
  const double y = w_rad_s - root.imag();
  if (root.real() < 0.0) return std::atan2(y, -root.real());
  if (root.real() == 0.0) {
    // imaginary-axis root: limit of light damping, arg in (-pi/2, pi/2]
    return y > 0.0 ? M_PI / 2 : (y < 0.0 ? -M_PI / 2 : 0.0);
  }
  const double a = std::atan2(y, -root.real());  // in (pi/2, pi] or (-pi, -pi/2)
  return a < 0.0 ? a + 2.0 * M_PI : a;
}

double CalcFactorPhase(const TransferFunction& tf, double w_rad_s) {
  double phase = tf.root_gain < 0.0 ? -M_PI : 0.0;
  for (Eigen::Index i = 0; i < tf.zeros.size(); ++i) {
    phase += std::abs(tf.zeros(i)) <= tf.origin_tolerance ? M_PI / 2
                                                          : FactorArgument(tf.zeros(i), w_rad_s);
  }
  for (Eigen::Index i = 0; i < tf.poles.size(); ++i) {
    phase -= std::abs(tf.poles(i)) <= tf.origin_tolerance ? M_PI / 2
                                                          : FactorArgument(tf.poles(i), w_rad_s);
  }
  return phase;
}

}  // namespace flexdyn::linear
