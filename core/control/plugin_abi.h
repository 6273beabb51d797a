/* FlexDyn control-plugin C ABI, version 1 (docs/model-format.md "controllers", block type
 * `plugin`).
 *
 * A plugin is a shared library with user code for a control law (or any other auxiliary equation
 * of CR-144020 eq. II-4: "the user can formulate and code a particular model"). It reads named
 * inputs, writes named outputs and may own continuous auxiliary states:
 *
 *     x' = f(t, x, u),   y = g(t, x, u)        (x: num_states, u: num_inputs, y: num_outputs)
 *
 * The library exports ONE symbol, FLEXDYN_CONTROL_PLUGIN_ENTRY ("flexdyn_control_plugin_api"),
 * a function returning a pointer to a static FlexdynControlPluginApi. FlexDyn loads the library
 * at run time with POSIX dlopen/dlsym (no wrapper library: the two calls are all that is
 * needed; Windows LoadLibrary is not supported) and checks abi_version and struct_size before
 * calling anything.
 *
 * Rules (FlexDyn relies on them):
 *  - All state lives in x; an instance is read-only after create(): outputs() and derivatives()
 *    must be pure functions of (t, x, u) and may be called from several threads at once on the
 *    same instance (two simulations share one compiled model), in any order, and at any t
 *    (variable-step integrators evaluate trial points and step back).
 *  - Units are SI. Strings returned by the name functions stay valid until destroy().
 *  - A non-zero return value of outputs()/derivatives() is an error; FlexDyn stops the
 *    evaluation with an exception that names the block and the code.
 *  - Later versions only append members; struct_size tells FlexDyn which members exist.
 *
 * This header is plain C (C89 + stdint) so that plugins can be written in C or C++.
 */
#ifndef FLEXDYN_CORE_CONTROL_PLUGIN_ABI_H_
#define FLEXDYN_CORE_CONTROL_PLUGIN_ABI_H_

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define FLEXDYN_CONTROL_PLUGIN_ABI_VERSION 1u
#define FLEXDYN_CONTROL_PLUGIN_ENTRY "flexdyn_control_plugin_api"

#if defined(__GNUC__)
#define FLEXDYN_PLUGIN_EXPORT __attribute__((visibility("default")))
#else
#define FLEXDYN_PLUGIN_EXPORT
#endif

typedef struct FlexdynControlPluginApi {
  /* Must be FLEXDYN_CONTROL_PLUGIN_ABI_VERSION. */
  uint32_t abi_version;
  /* sizeof(FlexdynControlPluginApi) as compiled into the plugin. */
  uint32_t struct_size;
  /* Short name of the law, for messages. */
  const char* name;

  /* Creates an instance from the block's `parameters:` (num_parameters name/value pairs, SI).
   * On failure returns NULL and writes a NUL-terminated message of at most error_size bytes
   * into error (e.g. "unknown parameter 'kq'"). */
  void* (*create)(int num_parameters, const char* const* parameter_names,
                  const double* parameter_values, char* error, int error_size);
  void (*destroy)(void* instance);

  int (*num_inputs)(const void* instance);
  int (*num_outputs)(const void* instance);
  int (*num_states)(const void* instance);
  /* Names of input i (0 <= i < num_inputs), output i and state i; used to connect the block's
   * `input:` map and to name the states "control.<controller>.<block>.<state name>". */
  const char* (*input_name)(const void* instance, int i);
  const char* (*output_name)(const void* instance, int i);
  const char* (*state_name)(const void* instance, int i);
  /* Writes num_states initial values into x0. */
  void (*initial_state)(const void* instance, double* x0);
  /* 1 if outputs() reads u (direct feedthrough, used for the evaluation order and the
   * algebraic-loop check), 0 if it depends on (t, x) only. */
  int (*direct_feedthrough)(const void* instance);

  /* y[num_outputs] = g(t, x, u). Returns 0 on success. */
  int (*outputs)(const void* instance, double t, const double* x, const double* u, double* y);
  /* x_dot[num_states] = f(t, x, u). Returns 0 on success. Not called when num_states == 0. */
  int (*derivatives)(const void* instance, double t, const double* x, const double* u,
                     double* x_dot);
} FlexdynControlPluginApi;

/* The entry point every plugin defines. */
typedef const FlexdynControlPluginApi* (*FlexdynControlPluginEntry)(void);

#ifdef __cplusplus
}  /* extern "C" */
#endif

#endif /* FLEXDYN_CORE_CONTROL_PLUGIN_ABI_H_ */
