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

namespace {

// CR-144020 III-69: {"gain", "origin_zeros", "origin_poles", "numerator": [...],
// "denominator": [...], "text"}; first-order factors {order 1, root, tau_s, corner_rad_s},
// second-order {order 2, root (Im > 0), zeta, wn_rad_s}.
std::string BodeFactorsJson(const std::vector<lin::BodeFactor>& factors) {
  std::string s = "[";
  for (size_t i = 0; i < factors.size(); ++i) {
    const lin::BodeFactor& f = factors[i];
    s += (i ? ",\n      " : "\n      ") + std::string("{\"order\": ") + std::to_string(f.order) +
         ", \"root\": {\"re\": " + JsonNumber(f.root.real()) + ", \"im\": " + JsonNumber(f.root.imag()) + "}";
    if (f.order == 1) {
      s += ", \"tau_s\": " + JsonNumber(f.tau_s) + ", \"corner_rad_s\": " + JsonNumber(f.corner_rad_s) + "}";
    } else {
      s += ", \"zeta\": " + JsonNumber(f.zeta) + ", \"wn_rad_s\": " + JsonNumber(f.wn_rad_s) + "}";
    }
  }
  return s + "]";
}

std::string BodeFormJson(const lin::BodeForm& form) {
  return "{\"gain\": " + JsonNumber(form.gain) + ", \"origin_zeros\": " +
         std::to_string(form.num_origin_zeros) + ", \"origin_poles\": " +
         std::to_string(form.num_origin_poles) + ",\n    \"numerator\": " +
         BodeFactorsJson(form.numerator) + ",\n    \"denominator\": " + BodeFactorsJson(form.denominator) +
         ",\n    \"text\": " + JsonString(lin::FormatBodeForm(form)) + "}";
}

}  // namespace

void RegisterTfCommand(CLI::App& app, int* exit_code) {
  auto c = std::make_shared<Common>();
  auto mimo = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("tf", "Transfer function: poles, zeros, root gain, Bode gain, "
                                           "relative degree, Bode-form factors (JSON)");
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
        << ",\n  \"bode_form\": " << BodeFormJson(lin::CalcBodeForm(tf))
        << ",\n  \"warnings\": " << StringListJson(warnings) << "\n}\n";
      Emit(*c, s.str());
    });
  });
}

}  // namespace flexdyn::cli
