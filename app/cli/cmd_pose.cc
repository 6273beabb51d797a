// flexdyn-cli pose: what the workbench's 3-D view shows at one time, as numbers (body frames,
// hinge point frames, sensor triads, wheel angles, H, optionally the deformed FE nodes), from a
// results CSV row or the model's initial state (core/dynamics/system_pose.h).
#include <Eigen/Geometry>
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/model_loading.h"
#include "app/linear_source/option_values.h"
#include "core/dynamics/system_pose.h"
#include "core/integration/simulator.h"
#include "core/io/model_file.h"
#include "core/io/results_csv.h"

namespace flexdyn::cli {
namespace {

struct PoseArgs {
  std::string model, results;
  double at_s = 0.0;
  bool at_given = false;
  bool fe_nodes = false;
  bool conventional = false;
};

// Quaternion (w >= 0) of a rotation matrix, as the results' sensor q_w..q_z columns give it.
Eigen::Vector4d Quaternion(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  if (q.w() < 0) q.coeffs() *= -1.0;
  return {q.w(), q.x(), q.y(), q.z()};
}

void PrintFrame(const char* kind, const std::string& name, const dynamics::FramePose& pose) {
  const Eigen::Vector4d q = Quaternion(pose.R_NF);
  std::printf("%-7s %-16s p_N = [% .12e % .12e % .12e] m  q_NF = [% .12f % .12f % .12f % .12f]\n",
              kind, name.c_str(), pose.p_NF_N.x(), pose.p_NF_N.y(), pose.p_NF_N.z(), q(0), q(1),
              q(2), q(3));
}

int RunPose(const PoseArgs& args) {
  Diagnostics diags;
  CompileOptions options;
  options.geometric_stiffening = !args.conventional;
  const std::shared_ptr<const Model> model = ReadAndCompileModel(args.model, options, &diags);
  if (!model) {
    std::cerr << diags.FormatAll();
    return 1;
  }
  dynamics::PoseEvaluator poses(model);
  const dynamics::SystemPose* pose = nullptr;
  int row_index = -1;
  if (args.results.empty()) {
    pose = &poses.Evaluate(0.0, model->initial_state());
  } else {
    Diagnostics csv_diags;
    const std::optional<io::ResultsTable> table = io::ReadResultsCsv(args.results, &csv_diags);
    if (!table) {
      std::cerr << csv_diags.FormatAll();
      return 1;
    }
    if (table->names() != integration::OutputColumns(*model)) {
      std::cerr << "flexdyn-cli: error: " << args.results << ": its columns are not the outputs of "
                << args.model << " (a results CSV of flexdyn-cli simulate for this model is needed)\n";
      return 1;
    }
    const std::unique_ptr<integration::TimeHistory> history = io::ToTimeHistory(*table);
    if (history->num_rows() == 0) {
      std::cerr << "flexdyn-cli: error: " << args.results << ": no rows\n";
      return 1;
    }
    // The row the 3-D playback shows at that time: the last one at or before it.
    row_index = args.at_given ? history->RowAtOrBefore(args.at_s) : history->num_rows() - 1;
    pose = &poses.EvaluateRow(history->Row(row_index));
  }
  std::printf("pose of %s at t = %.12g s", model->name().c_str(), pose->t);
  if (row_index >= 0) std::printf(" (row %d of %s)", row_index, args.results.c_str());
  std::printf("\n");
  for (int b = 0; b < model->num_bodies(); ++b) PrintFrame("body", model->body(b).name, pose->bodies[b]);
  for (int h = 0; h < model->num_hinges(); ++h) {
    PrintFrame("hinge.p", model->hinge(h).name, pose->hinge_p[h]);
    PrintFrame("hinge.q", model->hinge(h).name, pose->hinge_q[h]);
  }
  for (int s = 0; s < model->num_sensors(); ++s) PrintFrame("sensor", model->sensor(s).name, pose->sensors[s]);
  for (int w = 0; w < model->num_wheels(); ++w)
    std::printf("wheel   %-16s angle = %.12g rad  speed = %.12g rad/s\n",
                model->wheels()[w].name.c_str(), pose->wheel_angle[w], pose->wheel_speed[w]);
  for (size_t e = 0; e < model->force_elements().size(); ++e) {
    const ForceElement& element = model->force_elements()[e];
    const dynamics::ForceElementPose& fe = pose->force_elements[e];
    PrintFrame("force.a", element.name, fe.from);
    PrintFrame("force.b", element.name, fe.to);
    if (element.type == ForceElementSpec::Type::kSpring)
      std::printf("force   %-16s length = %.12g m  tension = %.12g N%s\n", element.name.c_str(),
                  fe.length, fe.tension, fe.slack ? "  (slack)" : "");
  }
  std::printf("H_N = [% .12e % .12e % .12e] N m s\n", pose->H_N.x(), pose->H_N.y(), pose->H_N.z());
  if (pose->has_orbit) PrintFrame("lvlh", "L", pose->lvlh);
  if (args.fe_nodes) {
    for (int b = 0; b < model->num_bodies(); ++b) {
      const Eigen::MatrixXd& nodes_B = pose->fe_nodes_B[b];
      const dynamics::FramePose& B = pose->bodies[b];
      for (int n = 0; n < nodes_B.rows(); ++n) {
        const Eigen::Vector3d p_N = B.p_NF_N + B.R_NF * nodes_B.row(n).transpose();
        std::printf("node    %-16s %5d p_N = [% .12e % .12e % .12e] m\n", model->body(b).name.c_str(),
                    n, p_N.x(), p_N.y(), p_N.z());
      }
    }
  }
  return 0;
}

}  // namespace

void RegisterPoseCommand(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand(
      "pose", "Body, hinge, sensor, wheel and force-element frames (and deformed FE nodes) at one "
              "time of a run, "
              "as the workbench's 3-D view places them");
  auto args = std::make_shared<PoseArgs>();
  cmd->add_option("MODEL", args->model, "model file (.yaml)")->required();
  cmd->add_option("--results", args->results,
                  "results CSV of `simulate` for this model (default: the initial state)");
  cmd->add_option("--at", args->at_s, "time, s: the last row at or before it (default: last row)")
      ->transform(QuantityValue(io::kTime))  // '2 min' works; nan, inf are errors
      ->each([args](const std::string&) { args->at_given = true; });
  cmd->add_flag("--fe-nodes", args->fe_nodes, "also print every FE node, deformed, in N");
  cmd->add_flag("--conventional", args->conventional, "compile as simulate --conventional did");
  cmd->callback([args, exit_code] { *exit_code = RunPose(*args); });
}

}  // namespace flexdyn::cli
