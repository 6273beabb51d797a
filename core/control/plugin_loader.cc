// dlopen-based loader of control plugins (see plugin_loader.h).
#include "core/control/plugin_loader.h"

#include <dlfcn.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace flexdyn::control {

std::shared_ptr<PluginLibrary> PluginLibrary::Open(const std::string& path, std::string* error) {
  std::shared_ptr<PluginLibrary> lib(new PluginLibrary());
  lib->path_ = path;
  lib->handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (lib->handle_ == nullptr) {
    const char* why = dlerror();
    *error = "cannot load plugin library '" + path + "': " + (why ? why : "unknown error");
    return nullptr;
  }
  dlerror();  // clear
  void* symbol = dlsym(lib->handle_, FLEXDYN_CONTROL_PLUGIN_ENTRY);
  if (symbol == nullptr) {
    *error = "plugin library '" + path + "' has no symbol '" FLEXDYN_CONTROL_PLUGIN_ENTRY
             "' (is it a FlexDyn control plugin? define it with extern \"C\", see "
             "core/control/plugin_abi.h)";
    return nullptr;
  }
  // POSIX guarantees that a data pointer from dlsym converts to a function pointer.
  FlexdynControlPluginEntry entry;
  static_assert(sizeof(entry) == sizeof(symbol), "function and data pointers differ in size");
  std::memcpy(&entry, &symbol, sizeof(entry));
  const FlexdynControlPluginApi* api = entry();
  if (api == nullptr) {
    *error = "plugin library '" + path + "': " FLEXDYN_CONTROL_PLUGIN_ENTRY "() returned NULL";
    return nullptr;
  }
  if (api->abi_version != FLEXDYN_CONTROL_PLUGIN_ABI_VERSION) {
    *error = "plugin library '" + path + "' was built for control-plugin ABI version " +
             std::to_string(api->abi_version) + ", this FlexDyn needs version " +
             std::to_string(FLEXDYN_CONTROL_PLUGIN_ABI_VERSION) +
             " (rebuild the plugin against this core/control/plugin_abi.h)";
    return nullptr;
  }
  if (api->struct_size < sizeof(FlexdynControlPluginApi)) {
    *error = "plugin library '" + path + "': API struct is " + std::to_string(api->struct_size) +
             " bytes, expected at least " + std::to_string(sizeof(FlexdynControlPluginApi)) +
             " (rebuild the plugin against this core/control/plugin_abi.h)";
    return nullptr;
  }
  std::string missing;
  auto need = [&](const void* f, const char* name) {
    if (f == nullptr) missing += (missing.empty() ? "" : ", ") + std::string(name);
  };
  need(reinterpret_cast<const void*>(api->create), "create");
  need(reinterpret_cast<const void*>(api->destroy), "destroy");
  need(reinterpret_cast<const void*>(api->num_inputs), "num_inputs");
  need(reinterpret_cast<const void*>(api->num_outputs), "num_outputs");
  need(reinterpret_cast<const void*>(api->num_states), "num_states");
  need(reinterpret_cast<const void*>(api->input_name), "input_name");
  need(reinterpret_cast<const void*>(api->output_name), "output_name");
  need(reinterpret_cast<const void*>(api->state_name), "state_name");
  need(reinterpret_cast<const void*>(api->initial_state), "initial_state");
  need(reinterpret_cast<const void*>(api->direct_feedthrough), "direct_feedthrough");
  need(reinterpret_cast<const void*>(api->outputs), "outputs");
  need(reinterpret_cast<const void*>(api->derivatives), "derivatives");
  if (!missing.empty()) {
    *error = "plugin library '" + path + "': API functions not set: " + missing;
    return nullptr;
  }
  lib->api_ = api;
  return lib;
}

PluginLibrary::~PluginLibrary() {
  if (handle_ != nullptr) dlclose(handle_);
}

std::unique_ptr<PluginInstance> PluginInstance::Create(
    std::shared_ptr<PluginLibrary> library,
    const std::vector<std::pair<std::string, double>>& parameters, std::string* error) {
  const FlexdynControlPluginApi& api = library->api();
  std::vector<const char*> names;
  std::vector<double> values;
  for (const auto& [name, value] : parameters) {
    names.push_back(name.c_str());
    values.push_back(value);
  }
  char message[512] = {0};
  void* handle = api.create(static_cast<int>(names.size()), names.data(), values.data(), message,
                            static_cast<int>(sizeof(message)));
  if (handle == nullptr) {
    message[sizeof(message) - 1] = '\0';
    *error = std::string("plugin '") + (api.name ? api.name : "?") + "' (" + library->path() +
             ") refused its parameters: " + (message[0] ? message : "no reason given");
    return nullptr;
  }
  std::unique_ptr<PluginInstance> p(new PluginInstance());
  p->library_ = std::move(library);
  p->instance_ = handle;
  const int ni = api.num_inputs(handle), no = api.num_outputs(handle), ns = api.num_states(handle);
  if (ni < 0 || no < 0 || ns < 0) {
    *error = "plugin '" + p->library_->path() + "' reports a negative number of inputs, outputs or states";
    return nullptr;
  }
  auto name_or = [](const char* s, const std::string& fallback) {
    return s != nullptr && s[0] != '\0' ? std::string(s) : fallback;
  };
  for (int i = 0; i < ni; ++i)
    p->input_names_.push_back(name_or(api.input_name(handle, i), "u" + std::to_string(i + 1)));
  for (int i = 0; i < no; ++i)
    p->output_names_.push_back(name_or(api.output_name(handle, i), "y" + std::to_string(i + 1)));
  for (int i = 0; i < ns; ++i)
    p->state_names_.push_back(name_or(api.state_name(handle, i), "x" + std::to_string(i + 1)));
  p->feedthrough_ = api.direct_feedthrough(handle) != 0;
  return p;
}

PluginInstance::~PluginInstance() {
  if (instance_ != nullptr) library_->api().destroy(instance_);
}

std::vector<double> PluginInstance::InitialState() const {
  std::vector<double> x0(state_names_.size(), 0.0);
  if (!x0.empty()) library_->api().initial_state(instance_, x0.data());
  return x0;
}

int PluginInstance::CalcOutputs(double t, const double* x, const double* u, double* y) const {
  return library_->api().outputs(instance_, t, x, u, y);
}

int PluginInstance::CalcDerivatives(double t, const double* x, const double* u,
                                    double* x_dot) const {
  if (state_names_.empty()) return 0;
  return library_->api().derivatives(instance_, t, x, u, x_dot);
}

std::string FindPluginLibrary(const std::string& library, const std::string& model_file,
                              std::vector<std::string>* tried) {
  namespace fs = std::filesystem;
  std::vector<std::string> names = {library};
  if (library.find('/') == std::string::npos && library.find('.') == std::string::npos)
    names.push_back("lib" + library + ".so");
  std::vector<fs::path> dirs;
  if (fs::path(library).is_absolute()) {
    dirs.push_back(fs::path());
  } else {
    if (!model_file.empty()) dirs.push_back(fs::path(model_file).parent_path());
    dirs.push_back(fs::current_path());
    if (const char* env = std::getenv("FLEXDYN_PLUGIN_PATH")) {
      std::string all = env;
      size_t start = 0;
      while (start <= all.size()) {
        const size_t colon = all.find(':', start);
        const std::string dir = all.substr(start, colon == std::string::npos ? std::string::npos
                                                                             : colon - start);
        if (!dir.empty()) dirs.push_back(fs::path(dir));
        if (colon == std::string::npos) break;
        start = colon + 1;
      }
    }
  }
  for (const fs::path& dir : dirs) {
    for (const std::string& name : names) {
      const fs::path candidate = dir.empty() ? fs::path(name) : dir / name;
      std::error_code ec;
      if (fs::is_regular_file(candidate, ec)) return fs::absolute(candidate).string();
      if (tried != nullptr) tried->push_back(candidate.string());
    }
  }
  return "";
}

}  // namespace flexdyn::control
