#include "app/linear_source/option_values.h"

#include <cstdio>

#include "core/integration/simulator.h"

namespace flexdyn::cli {

CLI::Validator QuantityValue(const io::Dimension& dimension,
                             std::function<std::string(double)> check) {
  return CLI::Validator(
      [dimension, check](std::string& text) -> std::string {
        double value = 0.0;
        std::string error, hint;
        if (!io::ParseQuantity(text, dimension, &value, &error, &hint))
          return error + (hint.empty() ? "" : " (" + hint + ")");
        if (check) {
          const std::string problem = check(value);
          if (!problem.empty()) return problem;
        }
        char buffer[40];
        std::snprintf(buffer, sizeof(buffer), "%.17g", value);
        text = buffer;
        return "";
      },
      "");
}

std::function<std::string(double)> LikeSetting(const std::string& setting) {
  return [setting](double value) -> std::string {
    // CLI11 puts the option's name in front: "--t-final: the value must be positive, got -5 s".
    const auto problem = integration::CheckSimulationSetting(setting, value, "the value");
    return problem ? problem->message + " (" + problem->hint + ")" : "";
  };
}

std::function<std::string(double)> NotNegative(const std::string& zero_means) {
  return [zero_means](double value) -> std::string {
    if (value >= 0.0) return "";
    char buffer[40];
    std::snprintf(buffer, sizeof(buffer), "%.17g", value);
    return std::string("the value must not be negative, got ") + buffer + " (give a value > 0, or 0 for " +
           zero_means + ")";
  };
}

}  // namespace flexdyn::cli
