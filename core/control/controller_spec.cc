// Spellings of the control block types (docs/model-format.md "controllers").
#include "core/control/controller_spec.h"

namespace flexdyn::control {

const std::vector<std::string>& BlockTypeNames() {
  static const std::vector<std::string> kNames = {
      "gain",       "sum",          "constant",          "function",
      "pid",        "saturation",   "rate_limit",        "deadband",
      "transfer_function", "state_space", "discrete_transfer_function", "discrete_state_space",
      "discrete_pid", "on_off",     "pwm",               "plugin"};
  return kNames;
}

const char* BlockTypeName(BlockType type) {
  return BlockTypeNames()[static_cast<size_t>(type)].c_str();
}

}  // namespace flexdyn::control
