#pragma once
// Numerical linearization of x_dot = f(t, x, u), y = g(t, x, u) about (t, x0, u0)
// (CR-144020 section III.A, eqs. III-1 to III-17, and III-20 for the auxiliary outputs):
//   A = df/dx, B = df/du, C = dg/dx, D = dg/du.
// Two methods:
//  * kReportQuadratic -- the report's method, faithfully: for each variable q a quadratic is fit
//    through f at eta = 0, 1/2, 1 (III-6 to III-14), f'(0) = e / (q_(i+2) - q_(i)) with
//    e = -3 f(0) + 4 f(1/2) - f(1) (III-15 to III-17). The initial perturbation is 1 % of |q|
//    (1e-5 when q = 0, or when 1 % of |q| is below 1e-3 of that: |q| < 1e-6, a value round-off
//    left near 0); it is halved (reusing f(1/2) as the new f(1): one new evaluation per
//    halving) until two successive estimates of every element agree to `significant_digits`.
//    f(1/2) - f(0) and f(1) - f(0) are formed first (exactly 0 where f does not change). Each
//    element that has agreed follows its estimates while their change shrinks (the last one
//    while truncation dominates, the report's answer; an earlier one for a row that further
//    halvings only add round-off to, e.g. a large angular momentum H_z); without convergence the
//    others take the halving of least change over the column. Values come from the first 26
//    halvings only (steps >= 1.5e-8 of the first); the report's test may halve on to max_halvings.
//  * kRichardson (default) -- central differences with Richardson extrapolation (Ridders'
//    tableau, step ratio 1.4), error estimate per element; about 10 significant digits for smooth f.
// A variable the functions do not depend on gives an exactly zero column with either method.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "core/linear/state_space.h"

namespace flexdyn::linear {

/// The nonlinear model as the linearization sees it. Writes x_dot (n) and y (p); `y` may be
/// ignored when there are no outputs. Must be deterministic (same inputs -> same outputs).
using DynamicsFunction =
    std::function<void(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                       Eigen::VectorXd* x_dot, Eigen::VectorXd* y)>;

struct LinearizationOptions {
  enum class Method { kReportQuadratic, kRichardson };
  Method method = Method::kRichardson;
  // kReportQuadratic
  int significant_digits = 5;          ///< agreement required between successive halvings
  double relative_perturbation = 0.01; ///< initial step = 1 % of |q| ...
  double zero_perturbation = 1e-5;     ///< ... or this when q == 0 (or 1 % of |q| < 1e-3 of this)
  int max_halvings = 40;
  // kRichardson
  /// Initial step for variable j: richardson_initial_step * max(|q_j|, scale_j) with scale_j from
  /// `variable_scale` (n + m entries, x then u) or 1 when empty.
  double richardson_initial_step = 0.05;
  int richardson_table_size = 10;
  Eigen::VectorXd variable_scale;
};

/// What happened, per column (variables x_1..x_n, then u_1..u_m).
struct LinearizationReport {
  bool converged = true;                ///< every column met its accuracy target
  int num_evaluations = 0;              ///< calls of f
  std::vector<int> halvings;            ///< kReportQuadratic: halvings used per column
  std::vector<double> final_step;       ///< last perturbation per column
  Eigen::MatrixXd error_estimate;       ///< ((n + p) x (n + m)) estimated absolute error
  std::vector<std::string> messages;    ///< one per column that did not converge
};

/// Linearizes f about (t, x0, u0). Names may be empty (defaults x1.., u1.., y1..).
/// `report` may be null.
StateSpace Linearize(const DynamicsFunction& f, double t, const Eigen::VectorXd& x0,
                     const Eigen::VectorXd& u0, const std::vector<std::string>& state_names,
                     const std::vector<std::string>& input_names,
                     const std::vector<std::string>& output_names,
                     const LinearizationOptions& options = {},
                     LinearizationReport* report = nullptr);

}  // namespace flexdyn::linear
