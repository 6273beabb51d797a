#pragma once
// Number options of the flexdyn-cli commands (and of flexdyn-plot's model options, which share
// app/linear_source), read and checked like the model file's values:
// a plain SI number or "<number> <unit>" (io::ParseQuantity: 'nan', 'inf' and overflow are
// errors), then the range check of the setting the value plays (integration::
// CheckSimulationSetting). A bad value is a CLI11 validation error, which main() prints as
// "flexdyn-cli: error: --dt: ..." with exit status 2 (README "Command line").

#include <CLI/CLI.hpp>

#include <functional>
#include <stdexcept>
#include <string>

#include "core/io/units.h"

namespace flexdyn::cli {

/// A bad combination of option values found after parsing (e.g. lsim's --dt below the time
/// resolution of --t-final): linear_common's Run() reports it with exit status 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A CLI11 transform for a number option of `dimension`: parses the text (with units), applies
/// `check` to the SI value ("" if acceptable, else the message, hint in parentheses), and
/// replaces the text by the SI value (%.17g) for the option's double.
CLI::Validator QuantityValue(const io::Dimension& dimension,
                             std::function<std::string(double)> check = {});

/// `check`s for QuantityValue: the value takes the checks of the simulation setting `setting`
/// ("t_end", "output_step", ...; integration::CheckSimulationSetting).
std::function<std::string(double)> LikeSetting(const std::string& setting);
/// >= 0 (0 meaning what `zero_means` says in the hint, e.g. "the default").
std::function<std::string(double)> NotNegative(const std::string& zero_means);

}  // namespace flexdyn::cli
