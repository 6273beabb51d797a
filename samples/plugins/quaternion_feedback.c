/* Example FlexDyn control plugin (core/control/plugin_abi.h): quaternion-feedback attitude law
 * with integral action (B. Wie, "Space Vehicle Dynamics and Control", 2nd ed., sec. 7.3):
 *
 *   torque = -(kp sign(q_w) q_v + kd w + ki z),   z' = sign(q_w) q_v,
 *
 * each axis clipped to [-torque_limit, torque_limit]. q = (q_w, q_v) is the attitude error
 * quaternion (body relative to target), w the body rate in rad/s; sign(q_w) takes the short way
 * round. The three integrals z are the plugin's auxiliary states.
 *
 * Parameters (model file `parameters:`): kp (N m), kd (N m s/rad), ki (N m/s), torque_limit
 * (N m, default: none). Build: samples/plugins/CMakeLists.txt (libflexdyn_quaternion_feedback.so).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/control/plugin_abi.h"

typedef struct {
  double kp, kd, ki, torque_limit;
} Law;

static const char* const kInputs[] = {"q_w", "q_x", "q_y", "q_z", "w_x", "w_y", "w_z"};
static const char* const kOutputs[] = {"torque_x", "torque_y", "torque_z"};
static const char* const kStates[] = {"int_x", "int_y", "int_z"};

static void* Create(int n, const char* const* names, const double* values, char* error,
                    int error_size) {
  Law law = {0.0, 0.0, 0.0, HUGE_VAL};
  int i;
  for (i = 0; i < n; ++i) {
    if (strcmp(names[i], "kp") == 0) law.kp = values[i];
    else if (strcmp(names[i], "kd") == 0) law.kd = values[i];
    else if (strcmp(names[i], "ki") == 0) law.ki = values[i];
    else if (strcmp(names[i], "torque_limit") == 0) law.torque_limit = values[i];
    else {
      snprintf(error, (size_t)error_size, "unknown parameter '%s' (known: kp, kd, ki, torque_limit)",
               names[i]);
      return NULL;
    }
  }
  if (!(law.torque_limit > 0.0)) {
    snprintf(error, (size_t)error_size, "torque_limit must be positive");
    return NULL;
  }
  {
    Law* p = (Law*)malloc(sizeof(Law));
    if (p != NULL) *p = law;
    return p;
  }
}

static void Destroy(void* instance) { free(instance); }
static int NumInputs(const void* instance) { (void)instance; return 7; }
static int NumOutputs(const void* instance) { (void)instance; return 3; }
static int NumStates(const void* instance) { (void)instance; return 3; }
static const char* InputName(const void* instance, int i) { (void)instance; return kInputs[i]; }
static const char* OutputName(const void* instance, int i) { (void)instance; return kOutputs[i]; }
static const char* StateName(const void* instance, int i) { (void)instance; return kStates[i]; }
static void InitialState(const void* instance, double* x0) {
  (void)instance;
  x0[0] = x0[1] = x0[2] = 0.0;
}
static int Feedthrough(const void* instance) { (void)instance; return 1; }

static int Outputs(const void* instance, double t, const double* x, const double* u, double* y) {
  const Law* law = (const Law*)instance;
  const double s = u[0] < 0.0 ? -1.0 : 1.0;
  int k;
  (void)t;
  for (k = 0; k < 3; ++k) {
    double torque = -(law->kp * s * u[1 + k] + law->kd * u[4 + k] + law->ki * x[k]);
    if (torque > law->torque_limit) torque = law->torque_limit;
    if (torque < -law->torque_limit) torque = -law->torque_limit;
    y[k] = torque;
  }
  return 0;
}

static int Derivatives(const void* instance, double t, const double* x, const double* u,
                       double* x_dot) {
  const double s = u[0] < 0.0 ? -1.0 : 1.0;
  int k;
  (void)instance;
  (void)t;
  (void)x;
  for (k = 0; k < 3; ++k) x_dot[k] = s * u[1 + k];
  return 0;
}

static const FlexdynControlPluginApi kApi = {
    FLEXDYN_CONTROL_PLUGIN_ABI_VERSION,
    (uint32_t)sizeof(FlexdynControlPluginApi),
    "quaternion_feedback",
    Create, Destroy, NumInputs, NumOutputs, NumStates, InputName, OutputName, StateName,
    InitialState, Feedthrough, Outputs, Derivatives};

FLEXDYN_PLUGIN_EXPORT const FlexdynControlPluginApi* flexdyn_control_plugin_api(void) {
  return &kApi;
}
