// Nonlinear dampers on hinge springs (`damping_table:`, docs/model-format.md "Springs"): a 2 kg
// mass on a prismatic hinge with a linear spring, run through the CLI.
//  - a two-row linear damping table equals the viscous damper: the damped-oscillator closed form;
//  - a quadratic damper f = c2 v |v| tabulated at 201 rates vs an RK4 integration (h = 1e-5 s) of
//    the same interpolated table written here; the energy never rises.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "validation/validation_util.h"

namespace flexdyn::test {
namespace {

constexpr double kMass = 2.0, kStiffness = 50.0;

std::string Sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2e", x);
  return buf;
}

std::string SliderModel(const std::string& damping_table) {
  return "flexdyn_model: 1\nname: damper_table\n"
         "simulation: {t_end: 4, output_step: 0.01, rtol: 1e-11, atol: 1e-13}\n"
         "bodies:\n  - {name: mass, mass: 2, inertia: {xx: 1, yy: 1, zz: 1}}\n"
         "hinges:\n  - name: h1\n    p: {body: inertial}\n    q: {body: mass}\n"
         "    type: prismatic\n    axis: 1\n    coordinates:\n"
         "      x: {initial: 0.3, rate: -0.5, spring: {stiffness: 50, damping_table: " +
         damping_table + "}}\n";
}

TEST(HingeDamperTable, LinearTableEqualsViscousDamperClosedForm) {
  const double c = 0.8;
  const io::ResultsTable r =
      SimulateText("damper_table_linear", SliderModel("[[-10 m/s, -8 N], [10 m/s, 8 N]]"));
  const std::vector<double>& t = r.column("t");
  const std::vector<double>& x = r.column("hinge.h1.x");
  ASSERT_GT(t.size(), 300u);
  const double wn = std::sqrt(kStiffness / kMass), zeta = c / (2.0 * std::sqrt(kStiffness * kMass));
  const double wd = wn * std::sqrt(1.0 - zeta * zeta), x0 = 0.3, v0 = -0.5;
  double err = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    const double ref = std::exp(-zeta * wn * t[i]) *
                       (x0 * std::cos(wd * t[i]) + (v0 + zeta * wn * x0) / wd * std::sin(wd * t[i]));
    err = std::max(err, std::abs(x[i] - ref));
  }
  EXPECT_LT(err, 1e-8) << "max |x - x_closed_form| = " << err;
  RecordProperty("max_position_error_m", Sci(err));
}

double Interp(const std::vector<double>& x, const std::vector<double>& y, double at) {
  const size_t i = std::min<size_t>(
      x.size() - 2, static_cast<size_t>(std::max<std::ptrdiff_t>(
                        0, std::upper_bound(x.begin(), x.end(), at) - x.begin() - 1)));
  return y[i] + (y[i + 1] - y[i]) * (at - x[i]) / (x[i + 1] - x[i]);
}

TEST(HingeDamperTable, QuadraticDamperMatchesRk4Reference) {
  const double c2 = 3.0;
  std::vector<double> rate, force;
  std::string table = "[";
  for (int i = 0; i <= 200; ++i) {
    const double v = -2.0 + 0.02 * i;
    rate.push_back(v);
    force.push_back(c2 * v * std::abs(v));
    char row[96];
    std::snprintf(row, sizeof row, "%s[%.17g, %.17g]", i ? ", " : "", v, force.back());
    table += row;
  }
  table += "]";
  const io::ResultsTable r = SimulateText("damper_table_quadratic", SliderModel(table));
  const std::vector<double>& t = r.column("t");
  const std::vector<double>& x = r.column("hinge.h1.x");
  ASSERT_GT(t.size(), 300u);
  double y = 0.3, yd = -0.5, time = 0.0, err = 0.0;
  const double h = 1e-5;
  auto acc = [&](double p, double v) { return (-kStiffness * p - Interp(rate, force, v)) / kMass; };
  size_t next = 0;
  while (next < t.size()) {
    if (std::abs(time - t[next]) < 0.5 * h) {
      err = std::max(err, std::abs(x[next] - y));
      ++next;
      continue;
    }
    const double k1 = yd, a1 = acc(y, yd);
    const double k2 = yd + 0.5 * h * a1, a2 = acc(y + 0.5 * h * k1, k2);
    const double k3 = yd + 0.5 * h * a2, a3 = acc(y + 0.5 * h * k2, k3);
    const double k4 = yd + h * a3, a4 = acc(y + h * k3, k4);
    y += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    yd += h / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4);
    time += h;
  }
  EXPECT_LT(err, 2e-7) << "max |x - x_rk4| = " << err;
  const std::vector<double>& e = r.column("energy");
  for (size_t i = 1; i < e.size(); ++i) ASSERT_LE(e[i], e[i - 1] + 1e-12) << "row " << i;
  EXPECT_LT(e.back(), 0.5 * e.front());  // the damper did work
  RecordProperty("max_position_error_m", Sci(err));
}

}  // namespace
}  // namespace flexdyn::test
