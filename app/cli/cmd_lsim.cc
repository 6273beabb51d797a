// flexdyn-cli lsim (docs/linear-analysis.md "Command line"): Linear time response to step, impulse,
// sine or tabulated inputs, CSV t_s,<inputs>,<outputs>.
#include <CLI/CLI.hpp>

#include "app/cli/commands.h"
#include "app/cli/linear_common.h"
#include "core/linear/time_response.h"
#include "core/linear/transfer_function.h"

namespace flexdyn::cli {

namespace lin = flexdyn::linear;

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
  cmd->add_option("--amplitude", *amplitude, "step/impulse/sine amplitude (default 1)");
  cmd->add_option("--frequency", *frequency, "sine frequency, rad/s (default 1)");
  cmd->add_option("--t-final", *t_final, "end time, s (default 10)");
  cmd->add_option("--dt", *dt, "output step, s (default 0.01)");
  cmd->add_option("--integrator", *method, "exact (matrix exponential, default) or adams (CR-144020 III-76)")
      ->check(CLI::IsMember({"exact", "adams"}));
  cmd->callback([c, signal, amplitude, frequency, t_final, dt, method, exit_code]() {
    Run("lsim", exit_code, [&]() {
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
