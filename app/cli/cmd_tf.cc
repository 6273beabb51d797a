// flexdyn-cli tf (docs/linear-analysis.md "Command line"): Transfer function of a channel or report
// type (poles, zeros, gains) or MIMO transmission zeros, JSON.
#include <CLI/CLI.hpp>

#include <sstream>

#include "app/cli/commands.h"
#include "app/cli/linear_common.h"
#include "core/io/state_space_file.h"
#include "core/linear/balance.h"
#include "core/linear/transfer_function.h"
#include "core/linear/zeros.h"

namespace flexdyn::cli {

using flexdyn::io::JsonNumber;
using flexdyn::io::JsonString;
namespace lin = flexdyn::linear;

void RegisterTfCommand(CLI::App& app, int* exit_code) {
  auto c = std::make_shared<Common>();
  auto mimo = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("tf", "Transfer function: poles, zeros, root gain, Bode gain, "
                                           "relative degree (JSON)");
  AddSourceOptions(cmd, c.get());
  AddChannelOptions(cmd, c.get());
  cmd->add_flag("--transmission-zeros", *mimo, "multivariable transmission zeros of all inputs/outputs");
  cmd->callback([c, mimo, exit_code]() {
    Run("tf", exit_code, [&]() {
      std::ostringstream s;
      if (*mimo) {
        const lin::StateSpace sys = linear_source::LoadSystem(*c, WarnOnStderr, nullptr);
        const lin::TransmissionZeros tz = lin::CalcTransmissionZeros(sys);
        Eigen::VectorXcd poles = lin::CalcEigenvalues(sys.A);
        lin::SortComplex(&poles);
        s << "{\n  \"inputs\": " << StringListJson(sys.input_names)
          << ",\n  \"outputs\": " << StringListJson(sys.output_names)
          << ",\n  \"poles\": " << ComplexListJson(poles)
          << ",\n  \"transmission_zeros\": " << ComplexListJson(tz.zeros)
          << ",\n  \"normal_rank\": " << tz.normal_rank
          << ",\n  \"degenerate\": " << (tz.degenerate ? "true" : "false") << "\n}\n";
        Emit(*c, s.str());
        return;
      }
      std::vector<std::string> warnings;
      std::string type_name;
      const lin::StateSpace siso = linear_source::LoadSiso(*c, WarnOnStderr, &warnings, &type_name);
      const lin::TransferFunction tf = lin::CalcTransferFunction(siso);
      s << "{\n  \"type\": " << JsonString(type_name) << ",\n  \"input\": " << JsonString(tf.input_name)
        << ",\n  \"output\": " << JsonString(tf.output_name)
        << ",\n  \"poles\": " << ComplexListJson(tf.poles)
        << ",\n  \"zeros\": " << ComplexListJson(tf.zeros)
        << ",\n  \"root_gain\": " << JsonNumber(tf.root_gain)
        << ",\n  \"bode_gain\": " << JsonNumber(tf.bode_gain)
        << ",\n  \"relative_degree\": " << tf.relative_degree
        << ",\n  \"num_origin_poles\": " << tf.num_origin_poles
        << ",\n  \"num_origin_zeros\": " << tf.num_origin_zeros
        << ",\n  \"identically_zero\": " << (tf.identically_zero ? "true" : "false")
        << ",\n  \"feedthrough\": " << JsonNumber(tf.feedthrough)
        << ",\n  \"warnings\": " << StringListJson(warnings) << "\n}\n";
      Emit(*c, s.str());
    });
  });
}

}  // namespace flexdyn::cli
