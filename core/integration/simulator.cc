#include "core/integration/simulator.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "core/control/control_system.h"
#include "core/dynamics/applied_forces.h"
#include "core/dynamics/momentum_wheels.h"
#include "core/dynamics/monitors.h"
#include "core/dynamics/sensor_outputs.h"
#include "core/dynamics/state_derivative.h"
#include "core/dynamics/workspace.h"

namespace flexdyn::integration {
namespace {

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
  const dynamics::EvalStatus status =
      dynamics::CalcStateDerivative(*ctx->model, t, ctx->y, ctx->ws, &ctx->ydot);
  if (!status.ok) {
    ctx->last_error = status.message;
    return 1;  // recoverable: CVODE retries with a smaller step, then reports the failure
  }
  Eigen::Map<Eigen::VectorXd>(NV_DATA_S(ydot), n) = ctx->ydot;
  return 0;
}

void ErrorHandler(int error_code, const char* module, const char* function, char* msg,
                  void* user_data) {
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
    default: return "CVODE error " + std::to_string(flag);
  }
}

// One output row from the workspace after an evaluation at (t, y).
Eigen::VectorXd OutputRow(const Model& model, double t, const Eigen::VectorXd& y,
                          const dynamics::Workspace& ws, int num_columns) {
  Eigen::VectorXd row(num_columns);
  int c = 0;
  row(c++) = t;
  row.segment(c, y.size()) = y;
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
  return row;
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
  return cols;
}

RunResult Simulate(const std::shared_ptr<const Model>& model_ptr, const SimulationOptions& options,
                   TimeHistory* history, RunObserver* observer) {
  const Model& model = *model_ptr;
  RunResult result;
  history->SetColumns(OutputColumns(model));
  const int num_columns = static_cast<int>(history->columns().size());
  dynamics::Workspace ws(model);
  RhsContext ctx;
  ctx.model = &model;
  ctx.ws = &ws;
  ctx.observer = observer;

  const int n = model.num_states();
  Eigen::VectorXd y = model.initial_state();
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
  dynamics::EvalStatus status;
  if (control != nullptr && control->HasSampleHit(0.0)) status = discrete_update(0.0);
  // Row at t = 0 (also checks that the initial state evaluates).
  if (status.ok) status = dynamics::CalcStateDerivative(model, 0.0, y, &ws, &ctx.ydot);
  if (!status.ok) {
    result.status = RunStatus::kFailed;
    result.message = status.message;
    return result;
  }
  history->AppendRow(OutputRow(model, 0.0, y, ws, num_columns));
  if (n == 0 || options.t_end <= 0.0) return result;

  SUNContext sunctx = nullptr;
  SUNContext_Create(nullptr, &sunctx);
  N_Vector nv = N_VNew_Serial(n, sunctx);
  Eigen::Map<Eigen::VectorXd>(NV_DATA_S(nv), n) = y;
  const bool bdf = options.method == IntegrationMethod::kBdf;
  void* mem = CVodeCreate(bdf ? CV_BDF : CV_ADAMS, sunctx);
  std::string cvode_message;
  CVodeSetErrHandlerFn(mem, ErrorHandler, &cvode_message);
  CVodeInit(mem, Rhs, 0.0, nv);
  CVodeSetUserData(mem, &ctx);
  CVodeSStolerances(mem, options.rtol, options.atol);
  CVodeSetMaxNumSteps(mem, options.max_num_steps);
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

  const long num_outputs = static_cast<long>(std::ceil(options.t_end / options.output_step - 1e-9));
  double t = 0.0;
  for (long i = 1; i <= num_outputs; ++i) {
    const double t_out = std::min(options.t_end, static_cast<double>(i) * options.output_step);
    // Integrate to t_out. CVODE's stop time is the next event -- a controller's sample hit or
    // PWM edge, or a jump of an applied load or motor torque (a step, a pulse edge) -- or t_end,
    // so output times are interpolated as usual and every event is landed on exactly: there
    // the discrete states are updated and the integrator restarted past the discontinuity.
    int flag = 0;
    while (flag >= 0 && !ctx.cancelled && status.ok) {
      const double t_control = next_control_event(t);
      const double t_event = std::min(t_control, dynamics::CalcNextLoadJumpTime(model, t));
      const double t_stop = std::min(options.t_end, t_event);
      CVodeSetStopTime(mem, t_stop);
      flag = CVode(mem, std::min(t_out, t_stop), nv, &t, CV_NORMAL);
      if (flag < 0 || ctx.cancelled) break;
      if (t_event <= t_out && t >= t_event) {
        y = Eigen::Map<Eigen::VectorXd>(NV_DATA_S(nv), n);
        if (t >= t_control) status = discrete_update(t);
        if (status.ok) CVodeReInit(mem, t, nv);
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
    history->AppendRow(OutputRow(model, t, y, ws, num_columns));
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
  CVodeGetNumSteps(mem, &result.num_steps);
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
