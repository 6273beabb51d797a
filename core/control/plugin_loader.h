#pragma once
// Run-time loading of control plugins (core/control/plugin_abi.h) with POSIX dlopen/dlsym.
// No library wraps this: dlopen, dlsym, dlerror and dlclose are the whole interface we need.

#include <memory>
#include <string>
#include <vector>

#include "core/control/plugin_abi.h"

namespace flexdyn::control {

/// An open plugin library; dlclose on destruction. Shared by the instances created from it.
class PluginLibrary {
 public:
  /// Opens `path` and checks the entry point, abi_version, struct_size and that every function
  /// pointer is set. Returns nullptr with a readable *error otherwise ("... has no symbol
  /// 'flexdyn_control_plugin_api' (is it a FlexDyn control plugin?)", "... ABI version 7, this
  /// FlexDyn needs 1").
  static std::shared_ptr<PluginLibrary> Open(const std::string& path, std::string* error);
  ~PluginLibrary();
  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;

  const FlexdynControlPluginApi& api() const { return *api_; }
  const std::string& path() const { return path_; }

 private:
  PluginLibrary() = default;
  void* handle_ = nullptr;
  const FlexdynControlPluginApi* api_ = nullptr;
  std::string path_;
};

/// One plugin instance with its cached signature; destroy() on destruction.
class PluginInstance {
 public:
  /// Calls api.create with the parameters. Returns nullptr with *error on failure.
  static std::unique_ptr<PluginInstance> Create(
      std::shared_ptr<PluginLibrary> library,
      const std::vector<std::pair<std::string, double>>& parameters, std::string* error);
  ~PluginInstance();
  PluginInstance(const PluginInstance&) = delete;
  PluginInstance& operator=(const PluginInstance&) = delete;

  const std::vector<std::string>& input_names() const { return input_names_; }
  const std::vector<std::string>& output_names() const { return output_names_; }
  const std::vector<std::string>& state_names() const { return state_names_; }
  bool direct_feedthrough() const { return feedthrough_; }
  std::vector<double> InitialState() const;
  /// Return the plugin's status code (0 = success).
  int CalcOutputs(double t, const double* x, const double* u, double* y) const;
  int CalcDerivatives(double t, const double* x, const double* u, double* x_dot) const;
  const PluginLibrary& library() const { return *library_; }

 private:
  PluginInstance() = default;
  std::shared_ptr<PluginLibrary> library_;
  void* instance_ = nullptr;
  std::vector<std::string> input_names_, output_names_, state_names_;
  bool feedthrough_ = true;
};

/// Where a plugin `library:` entry is looked for: the name as given if absolute; else next to
/// the model file (`model_file`'s directory), then the working directory, then each directory of
/// the environment variable FLEXDYN_PLUGIN_PATH (':'-separated). A bare name without '/' and
/// '.' ("quaternion_feedback") also tries "lib<name>.so". Returns the first existing file, or ""
/// with *tried listing the candidates.
std::string FindPluginLibrary(const std::string& library, const std::string& model_file,
                              std::vector<std::string>* tried);

}  // namespace flexdyn::control
