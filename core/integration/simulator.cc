#include "core/integration/simulator.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/control/control_system.h"
#include "core/dynamics/applied_forces.h"
#include "core/dynamics/momentum_wheels.h"
#include "core/dynamics/monitors.h"
#include "core/dynamics/sensor_outputs.h"
#include "core/dynamics/state_derivative.h"
#include "core/dynamics/workspace.h"
#include "core/integration/stiffness_estimate.h"

namespace flexdyn::integration {
namespace {

// Shortest text that reads back to x; nan, inf, -inf.
std::string Num(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buffer[64];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof(buffer), x);
  return std::string(buffer, r.ptr);
}

// Six significant digits, for times in messages.
std::string TimeText(double t) {
  std::ostringstream s;
  s << t;
  return s.str();
}

// Three significant digits, for derived quantities (step sizes, resolutions, step counts).
std::string Approx(double x) {
  std::ostringstream s;
  s.precision(3);
  s << x;
  return s.str();
}

// "state 'name' is nan" for the first entry of v that is not finite; "" if all are finite.
std::string FirstNonFinite(const Eigen::VectorXd& v, const std::vector<std::string>& names,
                           const char* what) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (std::isfinite(v(i))) continue;
    const std::string name = i < static_cast<Eigen::Index>(names.size())
                                 ? names[static_cast<size_t>(i)]
                                 : std::to_string(i);
    return std::string(what) + " '" + name + "' is " + Num(v(i));
  }
  return "";
}

struct RhsContext {
  const Model* model = nullptr;
  dynamics::Workspace* ws = nullptr;
  RunObserver* observer = nullptr;
  Eigen::VectorXd y, ydot;
  std::string last_error;
  bool cancelled = false;
  long evaluations = 0;
};

int Rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* ctx = static_cast<RhsContext*>(user_data);
  const int n = static_cast<int>(NV_LENGTH_S(y));
  ctx->y = Eigen::Map<const Eigen::VectorXd>(NV_DATA_S(y), n);
  ++ctx->evaluations;
  if (ctx->observer != nullptr && (ctx->evaluations % 64) == 0 && ctx->observer->CancelRequested()) {
    ctx->cancelled = true;
    return -1;
  }
  // A state or derivative that overflowed must not reach the results: recoverable, so that
  // CVODE first retries with a smaller step, then fails with this message.
  if (!ctx->y.allFinite()) {
    ctx->last_error = FirstNonFinite(ctx->y, ctx->model->state_names(), "state") +
                      " at t = " + TimeText(t) + " s";
    return 1;
  }
  const dynamics::EvalStatus status =
      dynamics::CalcStateDerivative(*ctx->model, t, ctx->y, ctx->ws, &ctx->ydot);
  if (!status.ok) {
    ctx->last_error = status.message;
    return 1;  // recoverable: CVODE retries with a smaller step, then reports the failure
  }
  if (!ctx->ydot.allFinite()) {
    ctx->last_error =
        FirstNonFinite(ctx->ydot, ctx->model->state_names(), "the derivative of state") +
        " at t = " + TimeText(t) + " s";
    return 1;
  }
  Eigen::Map<Eigen::VectorXd>(NV_DATA_S(ydot), n) = ctx->ydot;
  return 0;
}

// The state that changes fastest relative to its error weight at the last evaluation (the one
// that limits the step size): "fastest state: 'name' (d/dt = x, value y)"; "" if unknown.
std::string FastestState(const Model& model, const SimulationOptions& options,
                         const RhsContext& ctx) {
  if (ctx.y.size() == 0 || ctx.ydot.size() != ctx.y.size() || !ctx.ydot.allFinite()) return "";
  const Eigen::ArrayXd weight = options.rtol * ctx.y.array().abs() + options.atol;
  Eigen::Index i = 0;
  (ctx.ydot.array().abs() / weight).maxCoeff(&i);
  return "fastest state: '" + model.state_names()[static_cast<size_t>(i)] +
         "' (d/dt = " + Approx(ctx.ydot(i)) + ", value " + Approx(ctx.y(i)) + ")";
}

// Keeps CVODE's last error message; warnings (e.g. "t + h = t on the next step") are left to
// the progress checks of Simulate.
void ErrorHandler(int error_code, const char* module, const char* function, char* msg,
                  void* user_data) {
  if (error_code >= 0) return;
  auto* text = static_cast<std::string*>(user_data);
  *text = std::string(function) + ": " + msg;
}

std::string DescribeFlag(int flag) {
  switch (flag) {
    case CV_TOO_MUCH_WORK: return "too many steps before the next output time";
    case CV_TOO_MUCH_ACC: return "the requested accuracy cannot be reached (tolerances too tight)";
    case CV_ERR_FAILURE: return "repeated error-test failures: step-size underflow";
    case CV_CONV_FAILURE: return "repeated corrector convergence failures: step-size underflow";
    case CV_RHSFUNC_FAIL: return "the state derivative could not be evaluated";
    case CV_REPTD_RHSFUNC_ERR: return "repeated failures evaluating the state derivative";
    case CV_UNREC_RHSFUNC_ERR: return "the state derivative failed unrecoverably";
    case CV_FIRST_RHSFUNC_ERR: return "the state derivative failed at the first step";
    case CV_TOO_CLOSE:
      return "the output time is too close to the start time";
    case CV_BAD_T:
      return "an output time outside the last step (the step size broke down)";
    case CV_ILL_INPUT:
      return "CVODE rejected an input";
    default: return "CVODE error " + std::to_string(flag);
  }
}

// One output row from the workspace after an evaluation at (t, y).
// (hinge, coordinate) of every prescribed coordinate, in hinge order: their value, rate and
// acceleration are output columns (they are not states).
std::vector<std::pair<int, int>> PrescribedCoordinates(const Model& model) {
  std::vector<std::pair<int, int>> list;
  for (int k = 0; k < model.num_hinges(); ++k)
    for (int c = 0; c < 6; ++c)
      if (model.hinge(k).coords[c].mode == CoordinateMode::kPrescribed) list.emplace_back(k, c);
  return list;
}

Eigen::VectorXd OutputRow(const Model& model, double t, const Eigen::VectorXd& y,
                          const dynamics::Workspace& ws, int num_columns) {
  Eigen::VectorXd row(num_columns);
  int c = 0;
  row(c++) = t;
  row.segment(c, y.size()) = y;
  if (ws.loops_closed) row.segment(c, model.num_positions()) = ws.q_closed;  // the pose used
  c += static_cast<int>(y.size());
  for (int k : model.tree_order()) {
    if (!model.hinge(k).quaternion) continue;
    row.segment<3>(c) = ws.hinges[k].coords.theta;
    c += 3;
  }
  for (int i : model.dependent_speeds()) row(c++) = ws.u(i);
  const dynamics::Monitors mon = dynamics::CalcMonitors(model, ws);
  row.segment<3>(c) = mon.H_N;
  row.segment<3>(c + 3) = mon.L_N;
  row(c + 6) = mon.energy;
  row(c + 7) = mon.closure_error;
  c += 8;
  row.segment(c, ws.lambda.size()) = ws.lambda;
  c += static_cast<int>(ws.lambda.size());
  Eigen::VectorXd sensors;
  dynamics::CalcSensorOutputs(model, t, ws, &sensors);
  row.segment(c, sensors.size()) = sensors;
  c += static_cast<int>(sensors.size());
  Eigen::VectorXd wheels;
  dynamics::CalcWheelOutputs(model, ws, &wheels);
  row.segment(c, wheels.size()) = wheels;
  c += static_cast<int>(wheels.size());
  for (const auto& [k, i] : PrescribedCoordinates(model)) {
    model.hinge(k).coords[i].prescribed.Eval(t, &row(c), &row(c + 1), &row(c + 2));
    c += 3;
  }
  return row;
}

// CVODE's step counters over a whole run (CVodeReInit at events zeroes CVODE's own).
class StepCounts {
 public:
  explicit StepCounts(void* mem) : mem_(mem) {}
  long steps() const {
    long n = 0;
    CVodeGetNumSteps(mem_, &n);
    return steps_before_ + n;
  }
  long error_test_failures() const {
    long n = 0;
    CVodeGetNumErrTestFails(mem_, &n);
    return failures_before_ + n;
  }
  /// Call just before CVodeReInit.
  void KeepOverRestart() {
    steps_before_ = steps();
    failures_before_ = error_test_failures();
  }

 private:
  void* mem_;
  long steps_before_ = 0;
  long failures_before_ = 0;
};

// CVODE returns CV_TOO_MUCH_WORK after this many steps in one call (or max_num_steps, if
// fewer); the guard looks then.
constexpr long kStepsPerCheck = 1000;
// Consecutive checks of a too small step before the run is stopped: the step size gets this
// many steps (after a restart, a transient) to grow before a projection is believed.
constexpr int kSlowChecksToStop = 20;

// Progress of one output interval, looked at every kStepsPerCheck steps: stops a run whose time
// no longer advances, and one whose step size has stayed so small (for kSlowChecksToStop checks)
// that reaching the output time would take more than options.max_num_steps steps -- a stiff
// model under Adams, a very fast motion, a tiny max_step -- instead of grinding on for hours.
class ProgressGuard {
 public:
  ProgressGuard(const SimulationOptions& options, const StepCounts& counts, double t, double t_out)
      : options_(options),
        counts_(counts),
        t_out_(t_out),
        t_check_(t),
        steps_start_(counts.steps()),
        steps_check_(steps_start_) {}

  /// After CVode returned CV_TOO_MUCH_WORK at t with current step size h: "" to go on, else why
  /// the run stops. `evaluation_error`: the last failed evaluation of the state derivative in
  /// these steps ("" if none), the likely cause of a small step then.
  std::string Check(double t, double h, const std::string& evaluation_error,
                    const std::string& fastest_state) {
    evaluation_error_ = evaluation_error;
    fastest_state_ = fastest_state;
    const long steps = counts_.steps();
    const long interval_steps = steps - steps_start_;
    if (!(t > t_check_) || t + h == t) {
      return "time stops advancing at t = " + TimeText(t) + " s: the step size " + Approx(h) +
             " s is lost in round-off (t + h == t) after " + std::to_string(steps) + " steps" +
             Cause(h);
    }
    const double h_mean = (t - t_check_) / static_cast<double>(std::max(1L, steps - steps_check_));
    const double needed = (t_out_ - t) / h_mean;
    if (static_cast<double>(interval_steps) + needed >
        static_cast<double>(options_.max_num_steps)) {
      if (slow_checks_ == 0) {
        t_slow_ = t_check_;
        steps_slow_ = steps_check_;
      }
      ++slow_checks_;
    } else {
      slow_checks_ = 0;
    }
    t_check_ = t;
    steps_check_ = steps;
    if (slow_checks_ < kSlowChecksToStop && interval_steps < options_.max_num_steps) return "";
    const long window = slow_checks_ > 0 ? steps - steps_slow_ : steps - steps_start_;
    const double h_window =
        (t - (slow_checks_ > 0 ? t_slow_ : t_check_)) / static_cast<double>(std::max(1L, window));
    const double h_report = slow_checks_ > 0 ? h_window : h_mean;
    return "the integration is too slow at t = " + TimeText(t) +
           " s: the step size has been about " + Approx(h_report) + " s for the last " +
           std::to_string(window) + " steps; reaching the next output time " + TimeText(t_out_) +
           " s would take about " +
           Approx(static_cast<double>(interval_steps) + (t_out_ - t) / h_report) +
           " steps (limit " + Approx(static_cast<double>(options_.max_num_steps)) +
           " per output interval; " + std::to_string(counts_.error_test_failures()) +
           " error-test failures in " + std::to_string(steps) + " steps)" + Cause(h_report);
  }

 private:
  // Why the step is this small (the state that limits it), and what to do.
  std::string Cause(double h) const {
    return (fastest_state_.empty() ? "" : "; " + fastest_state_) + Hint(h);
  }
  std::string Hint(double h) const {
    if (!evaluation_error_.empty())
      return "; the state derivative failed to evaluate on the way: " + evaluation_error_;
    if (options_.max_step > 0.0 && h >= 0.5 * options_.max_step)
      return "; the step is limited by max_step = " + Num(options_.max_step) +
             " s: raise it, or give 0 for no limit";
    if (options_.method == IntegrationMethod::kAdams)
      return ". The model looks stiff or has a very fast motion (a very stiff spring, a "
             "high-frequency mode, a huge load): try the BDF method (--method bdf, or 'method: "
             "bdf' under "
             "simulation:); if the fast motion is excited, soften or damp it";
    return ". The model has a motion far faster than the output step (a very stiff spring, a "
           "high-frequency mode): soften or damp it, loosen rtol/atol, or shorten the run";
  }

  const SimulationOptions& options_;
  const StepCounts& counts_;
  double t_out_;
  double t_check_;
  long steps_start_;
  long steps_check_;
  std::string evaluation_error_;
  std::string fastest_state_;
  int slow_checks_ = 0;
  double t_slow_ = 0.0;
  long steps_slow_ = 0;
};

// Adams-Moulton with fixed-point iteration converges and is stable only for h |lambda| below ~2
// (the iteration's contraction h beta_0 |lambda| < 1, beta_0 <= 1/2 from order 2): taken as 10,
// so that the predicted step count is a generous lower bound.
constexpr double kAdamsStepTimesRadius = 10.0;

// Why a run under Adams from (t0, y) cannot reach its first output time t_out within
// options.max_num_steps steps, predicted from the fastest eigenvalue of the state Jacobian there
// (stiffness_estimate.h; ~24 evaluations of f); "" when it can, or the estimate is unusable. The
// progress guard would stop such a run after ~2e4 steps with the same advice; this says so at
// once, and names the motion.
std::string AdamsStiffnessProblem(const Model& model, const SimulationOptions& options, double t0,
                                  double t_out, const Eigen::VectorXd& y,
                                  const Eigen::VectorXd& ydot, const Eigen::VectorXd& control_discrete) {
  const SpectralRadiusEstimate estimate = EstimateSpectralRadius(model, t0, y, ydot, control_discrete);
  if (!estimate.valid || !(estimate.radius_per_s > 0.0)) return "";
  const double h_limit = kAdamsStepTimesRadius / estimate.radius_per_s;
  const double steps = (t_out - t0) / h_limit;
  if (!(steps > static_cast<double>(options.max_num_steps))) return "";
  std::string motion;
  for (int i : estimate.dominant_states)
    motion += (motion.empty() ? "'" : ", '") + model.state_names()[static_cast<size_t>(i)] + "'";
  return "the model is too stiff for the Adams method: at t = " + TimeText(t0) +
         " s the state Jacobian has an eigenvalue of magnitude about " + Approx(estimate.radius_per_s) +
         " 1/s (a motion mostly of " + motion + "), which keeps Adams' steps below about " +
         Approx(h_limit) + " s: reaching the next output time " + TimeText(t_out) +
         " s would take more than " +
         Approx(steps) + " steps (limit " + Approx(static_cast<double>(options.max_num_steps)) +
         " per output interval); try the BDF method (--method bdf, or 'method: bdf' under "
         "simulation:); if the fast motion is excited, soften or damp it";
}

}  // namespace

SimulationOptions SimulationOptions::FromSpec(const SimulationSpec& spec) {
  SimulationOptions o;
  o.t_end = spec.t_end;
  o.output_step = spec.output_step;
  o.rtol = spec.rtol;
  o.atol = spec.atol;
  o.max_step = spec.max_step;
  o.method = spec.method;
  return o;
}

double TimeResolution(double t_end) {
  return 100.0 * std::numeric_limits<double>::epsilon() * std::abs(t_end);
}

std::optional<SettingProblem> CheckSimulationSetting(const std::string& name, double value,
                                                     const std::string& label) {
  const bool time = name == "t_end" || name == "output_step" || name == "max_step";
  if (!time && name != "rtol" && name != "atol")
    throw std::invalid_argument("CheckSimulationSetting: unknown setting '" + name + "'");
  const std::string what = label.empty() ? name : label;
  const std::string got = ", got " + Num(value) + (time && std::isfinite(value) ? " s" : "");
  if (std::isnan(value))
    return SettingProblem{what + " must be a number" + got, "give a finite value"};
  if (name == "max_step") {
    if (value < 0.0)
      return SettingProblem{what + " must not be negative" + got,
                            "give a value > 0, or 0 for no limit"};
    if (std::isinf(value))
      return SettingProblem{what + " must be finite" + got, "give a value > 0, or 0 for no limit"};
    return std::nullopt;
  }
  if (!(value > 0.0)) return SettingProblem{what + " must be positive" + got, "give a value > 0"};
  if (name == "rtol" && value >= 1.0)
    return SettingProblem{what + " must be below 1" + got,
                          "rtol is a relative tolerance such as 1e-8"};
  if (std::isinf(value))
    return SettingProblem{what + " must be finite" + got, "give a finite value > 0"};
  return std::nullopt;
}

std::optional<SettingProblem> CheckStepResolution(const std::string& name, double step,
                                                  double t_end, const std::string& label,
                                                  const std::string& t_end_label) {
  // Values that fail their own checks are reported by CheckSimulationSetting.
  if (!(step > 0.0) || !std::isfinite(step) || !(t_end > 0.0) || !std::isfinite(t_end))
    return std::nullopt;
  const std::string what = label.empty() ? name : label;
  const std::string end = t_end_label.empty() ? std::string("t_end") : t_end_label;
  // Rounded up to two digits, for the hints.
  auto round_up = [](double x) {
    const double scale = std::pow(10.0, std::floor(std::log10(x)) - 1.0);
    return std::ceil(x / scale - 1e-9) * scale;
  };
  const double resolution = TimeResolution(t_end);
  if (step < resolution) {
    return SettingProblem{
        what + " " + Num(step) + " s is below the time resolution at " + end + " = " + Num(t_end) +
            " s (" + Approx(resolution) + " s): near " + end + ", t + " + what +
            " rounds to t or nearly, so steps this small are lost in round-off",
        "give " + what + " >= " + Approx(round_up(resolution)) + " s" +
            (name == "max_step" ? ", or 0 for no limit" : "") + ", or a shorter " + end};
  }
  if (name == "output_step" && t_end / step > kMaxOutputRows) {
    return SettingProblem{
        what + " " + Num(step) + " s gives " + Approx(t_end / step) + " output rows up to " + end +
            " = " + Num(t_end) + " s, more than the " + Approx(kMaxOutputRows) +
            " a run may write (8 GB per 10 columns)",
        "give " + what + " >= " + Approx(round_up(t_end / kMaxOutputRows)) + " s, or a shorter " +
            end};
  }
  return std::nullopt;
}

std::string CheckSimulationOptions(const SimulationOptions& options) {
  std::string problems;
  auto add = [&](const std::optional<SettingProblem>& p) {
    if (p) problems += (problems.empty() ? "" : "\n") + p->message + " (" + p->hint + ")";
  };
  add(CheckSimulationSetting("t_end", options.t_end));
  add(CheckSimulationSetting("output_step", options.output_step));
  add(CheckSimulationSetting("rtol", options.rtol));
  add(CheckSimulationSetting("atol", options.atol));
  add(CheckSimulationSetting("max_step", options.max_step));
  add(CheckStepResolution("output_step", options.output_step, options.t_end));
  if (options.max_step > 0.0) add(CheckStepResolution("max_step", options.max_step, options.t_end));
  if (options.max_num_steps <= 0)
    add(SettingProblem{
        "max_num_steps must be positive, got " + std::to_string(options.max_num_steps),
        "give a step budget per output interval > 0"});
  return problems;
}

std::vector<std::string> OutputColumns(const Model& model) {
  std::vector<std::string> cols = {"t"};
  for (const std::string& s : model.state_names()) cols.push_back(s);
  for (int k : model.tree_order()) {
    const Hinge& h = model.hinge(k);
    if (!h.quaternion) continue;
    for (int i = 0; i < 3; ++i) cols.push_back("hinge." + h.name + "." + kHingeCoordinateNames[i]);
  }
  for (int i : model.dependent_speeds()) cols.push_back(model.speed_names()[i]);
  for (const char* m : {"H_x", "H_y", "H_z", "L_x", "L_y", "L_z", "energy", "closure_error"})
    cols.push_back(m);
  for (const Hinge& h : model.hinges())
    for (int c : h.constrained_coords)
      cols.push_back("lambda." + h.name + "." + kHingeCoordinateNames[c]);
  for (const std::string& s : dynamics::SensorOutputColumns(model)) cols.push_back(s);
  for (const std::string& s : dynamics::WheelOutputColumns(model)) cols.push_back(s);
  for (const auto& [k, i] : PrescribedCoordinates(model)) {
    const std::string name = "hinge." + model.hinge(k).name + "." + kHingeCoordinateNames[i];
    for (const char* suffix : {"", "_dot", "_ddot"}) cols.push_back(name + suffix);
  }
  return cols;
}

RunResult Simulate(const std::shared_ptr<const Model>& model_ptr, const SimulationOptions& options,
                   TimeHistory* history, RunObserver* observer) {
  const Model& model = *model_ptr;
  RunResult result;
  // A caller that set the columns beforehand (a GUI plotting the run from another thread) keeps
  // them untouched here, so its reads never race with this write.
  std::vector<std::string> output_columns = OutputColumns(model);
  if (history->columns() != output_columns || history->num_rows() > 0)
    history->SetColumns(std::move(output_columns));
  const std::vector<std::string> columns = history->columns();
  const int num_columns = static_cast<int>(columns.size());
  if (const std::string invalid = CheckSimulationOptions(options); !invalid.empty()) {
    result.status = RunStatus::kFailed;
    result.message = "invalid simulation settings: " + invalid;
    return result;
  }
  dynamics::Workspace ws(model);
  RhsContext ctx;
  ctx.model = &model;
  ctx.ws = &ws;
  ctx.observer = observer;

  const int n = model.num_states();
  if (options.initial_state.size() != 0 && options.initial_state.size() != n) {
    result.status = RunStatus::kFailed;
    result.message = "the initial state has " + std::to_string(options.initial_state.size()) +
                     " values, the model has " + std::to_string(n) + " states";
    return result;
  }
  if (!(std::isfinite(options.t_start) && options.t_start < options.t_end)) {
    result.status = RunStatus::kFailed;
    result.message = "the run must start before t_end = " + TimeText(options.t_end) +
                     " s (t_start = " + TimeText(options.t_start) + " s)";
    return result;
  }
  for (const auto& [k, i] : PrescribedCoordinates(model)) {  // after_end: error
    const double until = model.hinge(k).coords[i].prescribed.ValidUntil();
    if (options.t_end > until) {
      result.status = RunStatus::kFailed;
      result.message = "hinges[" + model.hinge(k).name + "].coordinates." + kHingeCoordinateNames[i] +
                       ".prescribed: the table ends at t = " + TimeText(until) +
                       " s (after_end: error) and the run goes to t_end = " +
                       TimeText(options.t_end) + " s; extend the table or end the run there";
      return result;
    }
  }
  const double t0 = options.t_start;
  Eigen::VectorXd y = options.initial_state.size() == n ? options.initial_state : model.initial_state();
  // Discrete controller update at t (sample hits, PWM pulse ends): evaluates the signals at
  // (t, y) and replaces the held states; the integrator is restarted afterwards.
  const control::ControlSystem* control = model.control();
  auto discrete_update = [&](double t_hit) {
    dynamics::EvalStatus s = dynamics::CalcStateDerivative(model, t_hit, y, &ws, &ctx.ydot);
    if (!s.ok) return s;
    Eigen::VectorXd x_d_next;
    const Eigen::VectorXd x_c =
        y.segment(model.control_state_offset(), control->num_continuous_states());
    control->UpdateDiscrete(t_hit, x_c, ws.control_discrete, ws.control_signals, &x_d_next);
    ws.control_discrete = x_d_next;
    return s;
  };
  auto next_control_event = [&](double t_now) {
    return control != nullptr ? control->NextEventTime(t_now, ws.control_discrete)
                              : std::numeric_limits<double>::infinity();
  };
  // The output row at (t_row, y) from the workspace of the evaluation there. A row with a value
  // that is not finite (an overflow) is not kept: the run fails with its name and time.
  auto append_row = [&](double t_row) {
    const Eigen::VectorXd row = OutputRow(model, t_row, y, ws, num_columns);
    if (row.allFinite()) {
      history->AppendRow(row);
      return true;
    }
    std::string message =
        FirstNonFinite(row, columns, "output") + " at t = " + TimeText(t_row) + " s";
    if (y.allFinite() && y.size() > 0) {
      Eigen::Index largest = 0;
      y.cwiseAbs().maxCoeff(&largest);
      message += " (largest state: '" + model.state_names()[static_cast<size_t>(largest)] +
                 "' = " + Num(y(largest)) + ")";
    }
    result.status = RunStatus::kFailed;
    result.message = message + "; the results stop before this row";
    return false;
  };
  dynamics::EvalStatus status;
  if (control != nullptr && control->HasSampleHit(t0)) status = discrete_update(t0);
  // Row at t0 (also checks that the initial state evaluates).
  if (status.ok) status = dynamics::CalcStateDerivative(model, t0, y, &ws, &ctx.ydot);
  if (status.ok && !(y.allFinite() && ctx.ydot.allFinite())) {
    status.ok = false;
    status.message = y.allFinite()
                         ? FirstNonFinite(ctx.ydot, model.state_names(), "the derivative of state")
                         : FirstNonFinite(y, model.state_names(), "state");
    status.message += " at t = " + TimeText(t0) + " s";
  }
  if (!status.ok) {
    result.status = RunStatus::kFailed;
    result.message = status.message;
    return result;
  }
  if (!append_row(t0)) return result;
  // At most kMaxOutputRows outputs (CheckStepResolution bounds output_step below), and at least
  // one: the last row is at t_end even when output_step is far longer.
  const long num_outputs =
      std::max(1L, static_cast<long>(std::ceil(options.t_end / options.output_step - 1e-9)));
  // A restart continues on the grid of the run from 0: the first output after t0.
  const long first_output =
      std::max(1L, static_cast<long>(std::floor(t0 / options.output_step + 1e-9)) + 1);
  auto output_time = [&](long i) {
    return std::min(options.t_end, static_cast<double>(i) * options.output_step);
  };
  if (n == 0) {  // nothing to integrate (every coordinate locked or prescribed): sample the motion
    result.t_reached = t0;
    for (long i = first_output; i <= num_outputs; ++i) {
      const double t_out = output_time(i);
      status = dynamics::CalcStateDerivative(model, t_out, y, &ws, &ctx.ydot);
      if (!status.ok) {
        result.status = RunStatus::kFailed;
        result.message = status.message;
        break;
      }
      if (!append_row(t_out)) break;
      result.t_reached = t_out;
      if (observer != nullptr) {
        observer->OnProgress(t_out, options.t_end);
        if (observer->CancelRequested()) {
          result.status = RunStatus::kCancelled;
          result.message = "cancelled at t = " + std::to_string(t_out);
          break;
        }
      }
    }
    return result;
  }
  // A model clearly too stiff for Adams is refused before the first step, not after the
  // progress guard has watched it crawl (docs/theory.md "Stiffness check at the start").
  if (options.method == IntegrationMethod::kAdams) {
    const std::string stiff = AdamsStiffnessProblem(model, options, t0, output_time(first_output), y,
                                                    ctx.ydot, ws.control_discrete);
    if (!stiff.empty()) {
      result.status = RunStatus::kFailed;
      result.t_reached = t0;
      result.message = stiff;
      return result;
    }
  }

  SUNContext sunctx = nullptr;
  SUNContext_Create(nullptr, &sunctx);
  N_Vector nv = N_VNew_Serial(n, sunctx);
  Eigen::Map<Eigen::VectorXd>(NV_DATA_S(nv), n) = y;
  const bool bdf = options.method == IntegrationMethod::kBdf;
  void* mem = CVodeCreate(bdf ? CV_BDF : CV_ADAMS, sunctx);
  std::string cvode_message;
  CVodeSetErrHandlerFn(mem, ErrorHandler, &cvode_message);
  CVodeInit(mem, Rhs, t0, nv);
  CVodeSetUserData(mem, &ctx);
  CVodeSStolerances(mem, options.rtol, options.atol);
  // CVODE returns every kStepsPerCheck steps, so that the progress guard can look;
  // options.max_num_steps (per output interval) is enforced by the guard.
  CVodeSetMaxNumSteps(mem, std::min(kStepsPerCheck, options.max_num_steps));
  if (options.max_step > 0.0) CVodeSetMaxStep(mem, options.max_step);
  CVodeSetStopTime(mem, options.t_end);
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  SUNNonlinearSolver NLS = nullptr;
  if (bdf) {
    A = SUNDenseMatrix(n, n, sunctx);
    LS = SUNLinSol_Dense(nv, A, sunctx);
    CVodeSetLinearSolver(mem, LS, A);
  } else {
    NLS = SUNNonlinSol_FixedPoint(nv, 0, sunctx);
    CVodeSetNonlinearSolver(mem, NLS);
  }
  StepCounts counts(mem);

  double t = t0;
  std::string guard_message;
  for (long i = first_output; i <= num_outputs; ++i) {
    const double t_out = output_time(i);
    ProgressGuard guard(options, counts, t, t_out);
    // Integrate to t_out. CVODE's stop time is the next event -- a controller's sample hit or
    // PWM edge, or a jump of an applied load or motor torque (a step, a pulse edge) -- or t_end,
    // so output times are interpolated as usual and every event is landed on exactly: there
    // the discrete states are updated and the integrator restarted past the discontinuity.
    int flag = 0;
    int calls_without_progress = 0;
    while (flag >= 0 && !ctx.cancelled && status.ok) {
      const double t_control = next_control_event(t);
      const double t_event = std::min(t_control, dynamics::CalcNextLoadJumpTime(model, t));
      const double t_stop = std::min(options.t_end, t_event);
      const double t_before = t;
      CVodeSetStopTime(mem, t_stop);
      ctx.last_error.clear();
      flag = CVode(mem, std::min(t_out, t_stop), nv, &t, CV_NORMAL);
      if (ctx.cancelled) break;
      if (flag == CV_TOO_MUCH_WORK) {
        // kStepsPerCheck steps in this call: go on unless the run makes (almost) no progress.
        double h = 0.0;
        CVodeGetCurrentStep(mem, &h);
        guard_message = guard.Check(t, h, ctx.last_error, FastestState(model, options, ctx));
        if (!guard_message.empty()) break;
        cvode_message.clear();
        flag = 0;
        continue;
      }
      if (flag < 0) break;
      // Returns that do not advance time (events at one instant, over and over) stop the run.
      calls_without_progress = t > t_before ? 0 : calls_without_progress + 1;
      if (calls_without_progress > 100) {
        guard_message = "time stops advancing at t = " + TimeText(t) +
                        " s: the integrator returns there again and again (events at one time?)";
        break;
      }
      if (t_event <= t_out && t >= t_event) {
        y = Eigen::Map<Eigen::VectorXd>(NV_DATA_S(nv), n);
        if (t >= t_control) status = discrete_update(t);
        if (status.ok) {
          counts.KeepOverRestart();
          CVodeReInit(mem, t, nv);
        }
      }
      // At (or within round-off of) the output time: CVODE cannot restart to a t_out this close.
      if (t >= t_out - 1e-12 * std::max(1.0, std::abs(t_out))) break;
    }
    if (!status.ok) {
      result.status = RunStatus::kFailed;
      result.message = status.message;
      break;
    }
    if (ctx.cancelled) {
      result.status = RunStatus::kCancelled;
      result.message = "cancelled at t = " + std::to_string(t);
      break;
    }
    if (!guard_message.empty()) {
      result.status = RunStatus::kFailed;
      result.message = guard_message;
      break;
    }
    if (flag < 0) {
      result.status = RunStatus::kFailed;
      std::ostringstream msg;
      msg << "integration failed at t = " << t << ": " << DescribeFlag(flag);
      if (!ctx.last_error.empty()) msg << "; last evaluation error: " << ctx.last_error;
      else if (!cvode_message.empty()) msg << " (" << cvode_message << ")";
      result.message = msg.str();
      break;
    }
    y = Eigen::Map<Eigen::VectorXd>(NV_DATA_S(nv), n);
    status = dynamics::CalcStateDerivative(model, t, y, &ws, &ctx.ydot);
    if (!status.ok) {
      result.status = RunStatus::kFailed;
      result.message = status.message;
      break;
    }
    if (!append_row(t)) break;
    if (observer != nullptr) {
      observer->OnProgress(t, options.t_end);
      if (observer->CancelRequested()) {
        result.status = RunStatus::kCancelled;
        result.message = "cancelled at t = " + std::to_string(t);
        break;
      }
    }
  }
  result.t_reached = t;
  result.num_steps = counts.steps();
  result.num_rhs_evaluations = ctx.evaluations;
  result.redundant_constraints = ws.redundant_constraints_seen;
  CVodeFree(&mem);
  if (NLS) SUNNonlinSolFree(NLS);
  if (LS) SUNLinSolFree(LS);
  if (A) SUNMatDestroy(A);
  N_VDestroy(nv);
  SUNContext_Free(&sunctx);
  return result;
}

}  // namespace flexdyn::integration
