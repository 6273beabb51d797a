// Point-to-point springs of `force_elements:` (docs/model-format.md "force_elements"), run
// through the CLI and compared with closed forms or with an RK4 integration written here:
//  - a free mass on a linear spring-damper with preload, moving along a skew line from an
//    inertial anchor: the damped oscillator x(t) in closed form; undamped: energy conserved;
//  - a tether (tension_only) with the mass starting slack: free flight, half a spring period,
//    free flight across the anchor, ... in closed form, piece by piece;
//  - tabulated laws: a linear-law table equals the linear closed form; a cubic law tabulated
//    at 401 points equals an RK4 integration of the same interpolated table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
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

constexpr double kMass = 2.0;

// A 2 kg body on a free hinge (all six coordinates) at (0.6 l0, 0.8 l0, 0), its reference point
// tied to the inertial origin by `spring` (the YAML map of one force element's law).
std::string FreeMassModel(double l_initial, double l_rate, const std::string& law,
                          double t_end) {
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "flexdyn_model: 1\nname: point_spring\n"
                "simulation: {t_end: %g, output_step: 0.01, rtol: 1e-11, atol: 1e-13}\n"
                "bodies:\n  - {name: mass, mass: %g, inertia: {xx: 0.1, yy: 0.2, zz: 0.3}}\n"
                "hinges:\n  - name: h1\n    p: {body: inertial}\n    q: {body: mass}\n"
                "    type: free\n    coordinates:\n"
                "      x: {initial: %.17g, rate: %.17g}\n      y: {initial: %.17g, rate: %.17g}\n"
                "force_elements:\n  - name: s1\n    type: spring\n"
                "    from: {body: inertial, position: [0, 0, 0]}\n"
                "    to: {body: mass, position: [0, 0, 0]}\n",
                t_end, kMass, 0.6 * l_initial, 0.6 * l_rate, 0.8 * l_initial, 0.8 * l_rate);
  return buf + law;
}

// Length along the line from the x, y columns.
std::vector<double> Length(const io::ResultsTable& r) {
  const std::vector<double>& x = r.column("hinge.h1.x");
  const std::vector<double>& y = r.column("hinge.h1.y");
  std::vector<double> l(x.size());
  for (size_t i = 0; i < x.size(); ++i) l[i] = std::hypot(x[i], y[i]);
  return l;
}

// m l'' = -k (l - l0) - P - c l': l(t) about the equilibrium l_e = l0 - P/k, underdamped.
double DampedOscillator(double k, double c, double P, double l0, double l_init, double v_init,
                        double t) {
  const double wn = std::sqrt(k / kMass), zeta = c / (2.0 * std::sqrt(k * kMass));
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  const double le = l0 - P / k, y0 = l_init - le;
  return le + std::exp(-zeta * wn * t) *
                  (y0 * std::cos(wd * t) + (v_init + zeta * wn * y0) / wd * std::sin(wd * t));
}

TEST(PointSpring, FreeMassFollowsDampedOscillatorClosedForm) {
  const double k = 50.0, c = 0.8, P = 3.0, l0 = 0.8, l_init = 1.0, v_init = 0.3;
  const io::ResultsTable r = SimulateText(
      "point_spring_damped",
      FreeMassModel(l_init, v_init,
                    "    stiffness: 50 N/m\n    damping: 0.8 N s/m\n    free_length: 80 cm\n"
                    "    preload: 3 N\n",
                    5.0));
  const std::vector<double>& t = r.column("t");
  ASSERT_GT(t.size(), 400u);
  const std::vector<double> l = Length(r);
  const std::vector<double>& z = r.column("hinge.h1.z");
  double err = 0.0;
  for (size_t i = 0; i < t.size(); ++i)
    err = std::max(err, std::abs(l[i] - DampedOscillator(k, c, P, l0, l_init, v_init, t[i])));
  // Amplitude ~0.26 m; rtol 1e-11 over ~4 periods (1.7e-10 measured).
  EXPECT_LT(err, 1e-8) << "max |l - l_closed_form| = " << err;
  EXPECT_LT(MaxAbs(z), 1e-12);
  RecordProperty("max_length_error_m", Sci(err));
}

TEST(PointSpring, UndampedEnergyIsConserved) {
  const io::ResultsTable r = SimulateText(
      "point_spring_energy",
      FreeMassModel(1.0, 0.3, "    stiffness: 50\n    free_length: 0.8\n    preload: 3\n", 5.0));
  const std::vector<double>& e = r.column("energy");
  ASSERT_GT(e.size(), 10u);
  // Initial energy by hand: 1/2 m v^2 + P (l - l0) + 1/2 k (l - l0)^2.
  const double expected = 0.5 * kMass * 0.09 + 3.0 * 0.2 + 0.5 * 50.0 * 0.04;
  EXPECT_NEAR(e.front(), expected, 1e-12);
  const double drift = MaxRelativeDrift(e);
  EXPECT_LT(drift, 1e-8);
  RecordProperty("energy_drift", Sci(drift));
}

// Tether of free length L and stiffness k around the inertial origin; the mass starts slack at
// l = a < L moving outward at v. By hand: free flight to l = L, half a spring period pi/w,
// flight back across the anchor (2 L at speed v, l = |s| along the line), half a period on the
// other side, flight back: period 2 (2L / v) + 2 pi / w ... s(t) along the line, piecewise.
double TetherClosedForm(double a, double v, double L, double k, double t) {
  const double w = std::sqrt(k / kMass), half = M_PI / w, flight = 2.0 * L / v;
  const double t1 = (L - a) / v;
  if (t < t1) return a + v * t;
  t -= t1;
  const double period = 2.0 * (half + flight);
  t = std::fmod(t, period);
  if (t < half) return L + v / w * std::sin(w * t);
  t -= half;
  if (t < flight) return L - v * t;
  t -= flight;
  if (t < half) return -L - v / w * std::sin(w * t);
  t -= half;
  return -L + v * t;
}

TEST(PointSpring, TensionOnlyTetherBouncesAsByHand) {
  const double a = 0.5, v = 2.0, L = 1.0, k = 200.0;
  char law[256];
  std::snprintf(law, sizeof law, "    stiffness: %g\n    free_length: %g\n    tension_only: true\n",
                k, L);
  const io::ResultsTable r =
      SimulateText("point_spring_tether", FreeMassModel(a, v, law, 4.0), "--max-step 0.005");
  const std::vector<double>& t = r.column("t");
  const std::vector<double>& x = r.column("hinge.h1.x");
  ASSERT_GT(t.size(), 300u);
  double err = 0.0;
  for (size_t i = 0; i < t.size(); ++i)
    err = std::max(err, std::abs(x[i] / 0.6 - TetherClosedForm(a, v, L, k, t[i])));
  // Engagement and release are kinks (a jump in acceleration) the error control steps over.
  EXPECT_LT(err, 1e-6) << "max |s - s_by_hand| = " << err;
  // The tether never pushes: while slack the energy is all kinetic, and it is conserved.
  EXPECT_LT(MaxRelativeDrift(r.column("energy")), 1e-7);
  RecordProperty("max_position_error_m", Sci(err));
}

TEST(PointSpring, LinearLawTableEqualsLinearSpring) {
  // T(l) = 50 (l - 0.8) + 3 as two table rows: the same law as the first test, without damping.
  const io::ResultsTable r = SimulateText(
      "point_spring_linear_table",
      FreeMassModel(1.0, 0.3,
                    "    table: [[0.5 m, -12 N], [1.5 m, 38 N]]\n    free_length: 0.8\n", 5.0));
  const std::vector<double>& t = r.column("t");
  const std::vector<double> l = Length(r);
  double err = 0.0;
  for (size_t i = 0; i < t.size(); ++i)
    err = std::max(err, std::abs(l[i] - DampedOscillator(50.0, 0.0, 3.0, 0.8, 1.0, 0.3, t[i])));
  EXPECT_LT(err, 1e-7);
  EXPECT_LT(MaxRelativeDrift(r.column("energy")), 1e-8);
}

// Piecewise-linear interpolation of a table (rows strictly increasing), linear beyond its ends.
double Interp(const std::vector<double>& x, const std::vector<double>& y, double at) {
  const size_t i = std::min<size_t>(
      x.size() - 2,
      static_cast<size_t>(std::max<std::ptrdiff_t>(
          0, std::upper_bound(x.begin(), x.end(), at) - x.begin() - 1)));
  return y[i] + (y[i + 1] - y[i]) * (at - x[i]) / (x[i + 1] - x[i]);
}

TEST(PointSpring, CubicLawTableMatchesRk4Reference) {
  // T(l) = k (l - l0) + k3 (l - l0)^3, l0 = 0.8, tabulated at 401 points on [0.4, 1.2].
  const double k = 20.0, k3 = 4000.0, l0 = 0.8;
  std::vector<double> tl, tt;
  std::string law = "    free_length: 0.8\n    table: [";
  for (int i = 0; i <= 400; ++i) {
    const double l = 0.4 + 0.002 * i, s = l - l0;
    tl.push_back(l);
    tt.push_back(k * s + k3 * s * s * s);
    char row[96];
    std::snprintf(row, sizeof row, "%s[%.17g, %.17g]", i ? ", " : "", tl.back(), tt.back());
    law += row;
  }
  law += "]\n";
  const double l_init = 1.0, v_init = 0.0, t_end = 3.0;
  const io::ResultsTable r =
      SimulateText("point_spring_cubic_table", FreeMassModel(l_init, v_init, law, t_end));
  const std::vector<double>& t = r.column("t");
  const std::vector<double> l = Length(r);
  ASSERT_GT(t.size(), 200u);
  // RK4 of m l'' = -T(l) on the same interpolated table, step 1e-5 s (error ~ h^4 far below).
  double y = l_init, yd = v_init, time = 0.0, err = 0.0;
  const double h = 1e-5;
  auto acc = [&](double x) { return -Interp(tl, tt, x) / kMass; };
  size_t next = 0;
  while (next < t.size()) {
    if (std::abs(time - t[next]) < 0.5 * h) {
      err = std::max(err, std::abs(l[next] - y));
      ++next;
      continue;
    }
    const double k1 = yd, a1 = acc(y);
    const double k2 = yd + 0.5 * h * a1, a2 = acc(y + 0.5 * h * k1);
    const double k3r = yd + 0.5 * h * a2, a3 = acc(y + 0.5 * h * k2);
    const double k4 = yd + h * a3, a4 = acc(y + h * k3r);
    y += h / 6.0 * (k1 + 2 * k2 + 2 * k3r + k4);
    yd += h / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4);
    time += h;
  }
  // Kinks of the table every 2 mm limit both integrations to ~1e-8 m (1.6e-8 measured).
  EXPECT_LT(err, 2e-7) << "max |l - l_rk4| = " << err;
  EXPECT_LT(MaxRelativeDrift(r.column("energy")), 1e-7);
  RecordProperty("max_length_error_m", Sci(err));
}

}  // namespace
}  // namespace flexdyn::test
