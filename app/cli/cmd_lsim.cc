// flexdyn-cli lsim (docs/linear-analysis.md "Command line"): Linear time response to step, impulse,
// sine or tabulated inputs, CSV t_s,<inputs>,<outputs>.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "app/cli/commands.h"
#include "app/cli/linear_common.h"
#include "app/linear_source/option_values.h"
#include "core/integration/simulator.h"
#include "core/linear/time_response.h"
#include "core/linear/transfer_function.h"

namespace flexdyn::cli {

namespace lin = flexdyn::linear;

namespace {

// --x0 FILE (docs/linear-analysis.md "lsim"): the initial perturbation of the linear state, either
// a plain list of n numbers (whitespace or commas, on one line or several; '#' comments), or a
// CSV header of state names and one row of values (states not named start at 0; t/t_s ignored).
Eigen::VectorXd ReadInitialPerturbation(const std::string& path, const std::vector<std::string>& state_names) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw CommandError("--x0: cannot open '" + path + "'");
  const int n = static_cast<int>(state_names.size());
  std::vector<std::string> lines;
  for (std::string line; std::getline(f, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    if (line.find_first_not_of(" \t,") != std::string::npos) lines.push_back(line);
  }
  auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::string cell;
    for (char ch : line + ",") {
      if (ch == ',' || ch == ' ' || ch == '\t') {
        if (!cell.empty()) cells.push_back(cell);
        cell.clear();
      } else {
        cell += ch;
      }
    }
    return cells;
  };
  auto number = [&path](const std::string& text, int line) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || !std::isfinite(v))
      throw CommandError("--x0 '" + path + "': '" + text + "' on data line " + std::to_string(line) + " is not a finite number");
    return v;
  };
  if (lines.empty()) throw CommandError("--x0 '" + path + "' holds no values");
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(n);
  const std::vector<std::string> first = split(lines[0]);
  char* end = nullptr;
  std::strtod(first[0].c_str(), &end);
  const bool named = end == first[0].c_str() || *end != '\0';
  if (!named) {
    std::vector<double> values;
    for (size_t l = 0; l < lines.size(); ++l)
      for (const std::string& cell : split(lines[l])) values.push_back(number(cell, static_cast<int>(l) + 1));
    if (static_cast<int>(values.size()) != n) {
      std::string names;
      for (int i = 0; i < n; ++i) names += (i ? ", " : "") + state_names[static_cast<size_t>(i)];
      throw CommandError("--x0 '" + path + "' has " + std::to_string(values.size()) + " numbers; the linear system has " +
                         std::to_string(n) + " states (" + names + ")");
    }
    for (int i = 0; i < n; ++i) x0(i) = values[static_cast<size_t>(i)];
    return x0;
  }
  if (lines.size() != 2) {
    throw CommandError("--x0 '" + path + "': a header of state names needs exactly one row of values (found " +
                       std::to_string(lines.size() - 1) + ")");
  }
  const std::vector<std::string> values = split(lines[1]);
  if (values.size() != first.size()) {
    throw CommandError("--x0 '" + path + "': the header has " + std::to_string(first.size()) + " names, the row " +
                       std::to_string(values.size()) + " values");
  }
  for (size_t k = 0; k < first.size(); ++k) {
    if (first[k] == "t" || first[k] == "t_s") continue;
    const auto it = std::find(state_names.begin(), state_names.end(), first[k]);
    if (it == state_names.end()) throw CommandError("--x0 '" + path + "': '" + first[k] + "' is not a state of the linear system");
    x0(it - state_names.begin()) = number(values[k], 1);
  }
  return x0;
}

}  // namespace

void RegisterLsimCommand(CLI::App& app, int* exit_code) {
  auto c = std::make_shared<Common>();
  auto signal = std::make_shared<std::string>("step");
  auto amplitude = std::make_shared<double>(1.0);
  auto frequency = std::make_shared<double>(1.0);
  auto t_final = std::make_shared<double>(10.0);
  auto dt = std::make_shared<double>(0.01);
  auto method = std::make_shared<std::string>("exact");
  CLI::App* cmd = app.add_subcommand("lsim", "Linear time response: CSV t_s,<inputs>,<outputs>");
  AddSourceOptions(cmd, c.get());
  cmd->add_option("--input", c->input, "driven input by name or 1-based index (default: all inputs)");
  cmd->add_option("--input-signal", *signal, "step, impulse, sine, or a file with columns t,u (or t,u1..um)");
  // Values read and checked as the model file's (option_values.h): --t-final as a t_end, --dt
  // as an output_step.
  cmd->add_option("--amplitude", *amplitude, "step/impulse/sine amplitude (default 1)")
      ->transform(QuantityValue(io::kDimensionless));
  cmd->add_option("--frequency", *frequency, "sine frequency, rad/s (default 1)")
      ->transform(QuantityValue(io::kAngularRate));
  cmd->add_option("--t-final", *t_final, "end time, s (default 10)")
      ->transform(QuantityValue(io::kTime, LikeSetting("t_end")));
  cmd->add_option("--dt", *dt, "output step, s (default 0.01)")
      ->transform(QuantityValue(io::kTime, LikeSetting("output_step")));
  auto x0_file = std::make_shared<std::string>();
  cmd->add_option("--x0", *x0_file,
                  "initial perturbation of the linear state: n numbers, or a CSV header of state names "
                  "and one row (unnamed states 0); default 0");
  cmd->add_option("--integrator", *method, "exact (matrix exponential, default) or adams (CR-144020 III-76)")
      ->check(CLI::IsMember({"exact", "adams"}));
  cmd->callback([c, signal, amplitude, frequency, t_final, dt, method, x0_file, exit_code]() {
    Run("lsim", exit_code, [&]() {
      if (const auto problem = integration::CheckStepResolution("output_step", *dt, *t_final,
                                                                "--dt", "--t-final"))
        throw UsageError(problem->message + " (" + problem->hint + ")");
      const lin::StateSpace sys = linear_source::LoadSystem(*c, WarnOnStderr, nullptr);
      std::vector<int> inputs;
      if (!c->input.empty()) {
        inputs.push_back(lin::ResolveChannel(sys.input_names, c->input, "input"));
      } else {
        for (int i = 0; i < sys.num_inputs(); ++i) inputs.push_back(i);
      }
      lin::InputSignal sig;
      sig.amplitude = *amplitude;
      sig.frequency_rad_s = *frequency;
      if (*signal == "step") {
        sig.kind = lin::InputSignal::Kind::kStep;
      } else if (*signal == "impulse") {
        sig.kind = lin::InputSignal::Kind::kImpulse;
      } else if (*signal == "sine") {
        sig.kind = lin::InputSignal::Kind::kSinusoid;
      } else {
        sig.kind = lin::InputSignal::Kind::kTable;
        int cols = 0;
        std::vector<std::vector<double>> rows;
        ReadColumnFile(*signal, &cols, &rows);
        if (cols != static_cast<int>(inputs.size()) + 1) {
          if (cols == sys.num_inputs() + 1) {
            inputs.clear();
            for (int i = 0; i < sys.num_inputs(); ++i) inputs.push_back(i);
          } else {
            throw CommandError("input file '" + *signal + "' has " + std::to_string(cols) +
                               " columns; expected t and one column per driven input (" +
                               std::to_string(inputs.size()) + ")");
          }
        }
        sig.table_value.resize(static_cast<Eigen::Index>(rows.size()), cols - 1);
        for (size_t r = 0; r < rows.size(); ++r) {
          sig.table_time.push_back(rows[r][0]);
          for (int k = 1; k < cols; ++k) sig.table_value(static_cast<Eigen::Index>(r), k - 1) = rows[r][static_cast<size_t>(k)];
        }
      }
      lin::TimeResponseOptions options;
      options.t_final_s = *t_final;
      if (!x0_file->empty()) options.x0 = ReadInitialPerturbation(*x0_file, sys.state_names);
      options.dt_s = *dt;
      options.method = *method == "adams" ? lin::TimeResponseOptions::Method::kAdams
                                          : lin::TimeResponseOptions::Method::kExact;
      const lin::TimeResponse r = lin::CalcTimeResponse(sys, inputs, sig, options);
      std::string text = "t_s";
      for (const std::string& n : sys.input_names) text += "," + n;
      for (const std::string& n : sys.output_names) text += "," + n;
      text += "\n";
      for (size_t k = 0; k < r.t_s.size(); ++k) {
        text += Num(r.t_s[k]);
        for (Eigen::Index i = 0; i < r.u.cols(); ++i) text += "," + Num(r.u(static_cast<Eigen::Index>(k), i));
        for (Eigen::Index i = 0; i < r.y.cols(); ++i) text += "," + Num(r.y(static_cast<Eigen::Index>(k), i));
        text += "\n";
      }
      Emit(*c, text);
    });
  });
}

}  // namespace flexdyn::cli
