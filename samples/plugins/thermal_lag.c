/* Example FlexDyn plugin (core/control/plugin_abi.h) for a user-coded thermal model (CR-144020
 * section II.E: "the user can formulate and code a particular model"): the thermal deformation
 * of a flexible body lags the sun angle with the thermal time constant tau of the structure,
 *
 *   xi_thermal' = (xi_sun max(0, n . s) - xi_thermal) / tau,
 *
 * with n an axis of a sensor triad (from its attitude quaternion q_NS, inputs q_w..q_z) and s the
 * sun direction in N. The N thermal amplitudes are the plugin's states and its outputs; a model
 * connects them to the commands thermal.<body>.xi1 .. xiN of a `thermal: {body, model: command}`
 * entry. (The built-in `model: sun_angle` is the same law without the lag.)
 *
 * Parameters: tau (s, > 0), sun_x, sun_y, sun_z (any length, in N), axis (0, 1, 2 = l, m, n;
 * default 2), xi_sun1 .. xi_sun8 (the modal deformation in full normal sun; the highest index given
 * sets N). Build: samples/plugins/CMakeLists.txt (libflexdyn_thermal_lag.so).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/control/plugin_abi.h"

#define kMaxModes 8

typedef struct {
  double tau, sun[3];
  int axis, num_modes;
  double xi_sun[kMaxModes];
} ThermalLag;

static const char* const kInputs[] = {"q_w", "q_x", "q_y", "q_z"};
static const char* const kOutputs[] = {"xi1", "xi2", "xi3", "xi4", "xi5", "xi6", "xi7", "xi8"};
static const char* const kStates[] = {"xi_th1", "xi_th2", "xi_th3", "xi_th4",
                                      "xi_th5", "xi_th6", "xi_th7", "xi_th8"};

static void* Create(int n, const char* const* names, const double* values, char* error,
                    int error_size) {
  ThermalLag law;
  double norm;
  int i, k;
  memset(&law, 0, sizeof law);
  law.axis = 2;
  for (i = 0; i < n; ++i) {
    if (strcmp(names[i], "tau") == 0) law.tau = values[i];
    else if (strcmp(names[i], "sun_x") == 0) law.sun[0] = values[i];
    else if (strcmp(names[i], "sun_y") == 0) law.sun[1] = values[i];
    else if (strcmp(names[i], "sun_z") == 0) law.sun[2] = values[i];
    else if (strcmp(names[i], "axis") == 0) law.axis = (int)values[i];
    else if (sscanf(names[i], "xi_sun%d", &k) == 1 && k >= 1 && k <= kMaxModes) {
      law.xi_sun[k - 1] = values[i];
      if (k > law.num_modes) law.num_modes = k;
    } else {
      snprintf(error, (size_t)error_size,
               "unknown parameter '%s' (known: tau, sun_x, sun_y, sun_z, axis, xi_sun1..xi_sun8)",
               names[i]);
      return NULL;
    }
  }
  norm = sqrt(law.sun[0] * law.sun[0] + law.sun[1] * law.sun[1] + law.sun[2] * law.sun[2]);
  if (!(law.tau > 0.0) || !(norm > 0.0) || law.axis < 0 || law.axis > 2 || law.num_modes == 0) {
    snprintf(error, (size_t)error_size,
             "need tau > 0, a non-zero sun direction, axis 0..2 and at least xi_sun1");
    return NULL;
  }
  for (k = 0; k < 3; ++k) law.sun[k] /= norm;
  {
    ThermalLag* p = (ThermalLag*)malloc(sizeof(ThermalLag));
    if (p != NULL) *p = law;
    return p;
  }
}

static void Destroy(void* instance) { free(instance); }
static int NumInputs(const void* instance) { (void)instance; return 4; }
static int NumModes(const void* instance) { return ((const ThermalLag*)instance)->num_modes; }
static const char* InputName(const void* instance, int i) { (void)instance; return kInputs[i]; }
static const char* OutputName(const void* instance, int i) { (void)instance; return kOutputs[i]; }
static const char* StateName(const void* instance, int i) { (void)instance; return kStates[i]; }
static void InitialState(const void* instance, double* x0) {
  int k;
  for (k = 0; k < NumModes(instance); ++k) x0[k] = 0.0;
}
static int Feedthrough(const void* instance) { (void)instance; return 0; }

static int Outputs(const void* instance, double t, const double* x, const double* u, double* y) {
  int k;
  (void)t;
  (void)u;
  for (k = 0; k < NumModes(instance); ++k) y[k] = x[k];
  return 0;
}

/* Column `axis` of R_NS from the unit quaternion (w, x, y, z), dotted with the sun direction. */
static double CosSunAngle(const ThermalLag* law, const double* q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  double n[3];
  switch (law->axis) {
    case 0: n[0] = 1 - 2 * (y * y + z * z); n[1] = 2 * (x * y + w * z); n[2] = 2 * (x * z - w * y); break;
    case 1: n[0] = 2 * (x * y - w * z); n[1] = 1 - 2 * (x * x + z * z); n[2] = 2 * (y * z + w * x); break;
    default: n[0] = 2 * (x * z + w * y); n[1] = 2 * (y * z - w * x); n[2] = 1 - 2 * (x * x + y * y); break;
  }
  return n[0] * law->sun[0] + n[1] * law->sun[1] + n[2] * law->sun[2];
}

static int Derivatives(const void* instance, double t, const double* x, const double* u,
                       double* x_dot) {
  const ThermalLag* law = (const ThermalLag*)instance;
  const double c = CosSunAngle(law, u);
  const double heat = c > 0.0 ? c : 0.0;
  int k;
  (void)t;
  for (k = 0; k < law->num_modes; ++k) x_dot[k] = (law->xi_sun[k] * heat - x[k]) / law->tau;
  return 0;
}

static const FlexdynControlPluginApi kApi = {
    FLEXDYN_CONTROL_PLUGIN_ABI_VERSION,
    (uint32_t)sizeof(FlexdynControlPluginApi),
    "thermal_lag",
    Create, Destroy, NumInputs, NumModes, NumModes, InputName, OutputName, StateName,
    InitialState, Feedthrough, Outputs, Derivatives};

FLEXDYN_PLUGIN_EXPORT const FlexdynControlPluginApi* flexdyn_control_plugin_api(void) {
  return &kApi;
}
