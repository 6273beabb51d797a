// `flexdyn-cli make-beam`: generates a uniform clamped Euler-Bernoulli beam FE model
// (core/dynamics/beam_fe.h) and writes the side files a model file's FE body can reference.
#include <Eigen/Core>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "app/cli/commands.h"
#include "core/dynamics/beam_fe.h"
#include "core/io/atomic_file.h"

namespace flexdyn::cli {
namespace {

struct MakeBeamArgs {
  dynamics::BeamSection section;
  dynamics::BeamFeOptions options;
  std::vector<double> root{0.0, 0.0, 0.0};
  std::string out_dir;
};

// Writes `header` and A (one row per line, %.17g) atomically (core/io/atomic_file.h).
bool WriteMatrix(const std::string& path, const std::string& header, const Eigen::MatrixXd& A,
                 std::string* error) {
  std::string text = header;
  char buf[32];
  for (int i = 0; i < A.rows(); ++i) {
    for (int j = 0; j < A.cols(); ++j) {
      std::snprintf(buf, sizeof(buf), "%.17g", A(i, j));
      if (j) text += ' ';
      text += buf;
    }
    text += '\n';
  }
  return io::WriteFileAtomically(path, text, error);
}

int RunMakeBeam(const MakeBeamArgs& args) {
  dynamics::BeamFeOptions options = args.options;
  options.root_position_B = Eigen::Vector3d(args.root[0], args.root[1], args.root[2]);
  const dynamics::BeamFeModel beam = dynamics::MakeCantileverBeam({args.section}, options);
  const FiniteElementSpec& fe = beam.fe;
  const int num_nodes = static_cast<int>(fe.node_positions_B.rows());
  const int N = static_cast<int>(beam.frequencies.size());

  std::error_code ec;
  std::filesystem::create_directories(args.out_dir, ec);
  if (ec) {
    std::cerr << "flexdyn-cli make-beam: error: cannot create '" << args.out_dir
              << "': " << ec.message() << "\n";
    return 1;
  }
  const dynamics::BeamSection& s = args.section;
  char desc[512];
  std::snprintf(desc, sizeof(desc),
                "# cantilever beam along +x of B, clamped at node 0: L = %.9g m, mu = %.9g kg/m, "
                "EA = %.9g N, EI_y = %.9g N m^2, EI_z = %.9g N m^2, GJ = %.9g N m^2, "
                "I_p = %.9g kg m, %d elements, %s mass\n",
                s.length, s.mass_per_length, s.EA, s.EI_y, s.EI_z, s.GJ,
                s.polar_inertia_per_length, s.num_elements, options.lumped ? "lumped" : "consistent");
  const std::string d(desc);
  const std::string dofs = "# DOFs node by node: x, y, z (m), rx, ry, rz (rad)\n";
  Eigen::MatrixXd elements(fe.beam_elements.size(), 2);
  for (size_t e = 0; e < fe.beam_elements.size(); ++e) {
    elements(e, 0) = fe.beam_elements[e][0];
    elements(e, 1) = fe.beam_elements[e][1];
  }
  const std::filesystem::path dir(args.out_dir);
  struct Out {
    const char* name;
    std::string header;
    const Eigen::MatrixXd* matrix;
  };
  const Eigen::MatrixXd freq = beam.frequencies;
  const Out outs[] = {
      {"nodes.txt", d + "# node positions in B (" + std::to_string(num_nodes) + " x 3), m\n",
       &fe.node_positions_B},
      {"mass.txt",
       d + "# FE mass matrix (" + std::to_string(6 * num_nodes) + " x " +
           std::to_string(6 * num_nodes) + "), kg and kg m^2\n" + dofs,
       &fe.mass_matrix},
      {"modes.txt",
       d + "# clamped mode shapes, mass-normalized (" + std::to_string(6 * num_nodes) + " x " +
           std::to_string(N) + "), one column per mode; root-node rows are zero\n" + dofs,
       &fe.mode_shapes},
      {"stiffness.txt",
       d + "# modal stiffness diag(omega^2) (" + std::to_string(N) + " x " + std::to_string(N) +
           "), (rad/s)^2 = N m per unit modal coordinate\n",
       &beam.modal_stiffness},
      {"frequencies.txt",
       d + "# clamped natural frequencies omega (" + std::to_string(N) + " x 1), rad/s\n", &freq},
      {"elements.txt",
       d + "# beam elements (" + std::to_string(elements.rows()) +
           " x 2): 0-based node indices, root node 0\n",
       &elements},
  };
  for (const Out& o : outs) {
    const std::string path = (dir / o.name).string();
    std::string error;
    if (!WriteMatrix(path, o.header, *o.matrix, &error)) {
      std::cerr << "flexdyn-cli make-beam: error: " << error << "\n";
      return 1;
    }
  }
  std::cout << "make-beam: " << num_nodes << " nodes, " << N << " modes written to "
            << args.out_dir << "\n";
  for (int k = 0; k < N; ++k) {
    std::printf("  mode %2d  omega = %.8g rad/s  (%.8g Hz)\n", k + 1, beam.frequencies(k),
                beam.frequencies(k) / (2.0 * 3.14159265358979323846));
  }
  return 0;
}

}  // namespace

void RegisterMakeBeamCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<MakeBeamArgs>();
  CLI::App* cmd = app.add_subcommand(
      "make-beam", "Generate a uniform cantilever beam FE model and write its side files");
  dynamics::BeamSection& s = args->section;
  s.num_elements = 20;
  cmd->add_option("--length", s.length, "Beam length, m")->required()->check(CLI::PositiveNumber);
  cmd->add_option("--mass-per-length", s.mass_per_length, "Mass per length, kg/m")
      ->required()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--EA", s.EA, "Axial stiffness, N")->required()->check(CLI::PositiveNumber);
  cmd->add_option("--EI-y", s.EI_y, "Bending stiffness about y (deflection along z), N m^2")
      ->required()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--EI-z", s.EI_z, "Bending stiffness about z (deflection along y), N m^2")
      ->required()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--GJ", s.GJ, "Torsional stiffness, N m^2")->required()->check(CLI::PositiveNumber);
  cmd->add_option("--polar-inertia", s.polar_inertia_per_length,
                  "Torsional rotary inertia per length, kg m (default 0)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--elements", s.num_elements, "Number of elements")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--modes", args->options.num_modes, "Number of clamped modes kept")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--lumped", args->options.lumped, "Lumped mass matrix (default consistent)");
  cmd->add_option("--root", args->root, "Root point in the body frame x y z, m")->expected(3);
  cmd->add_option("--out-dir", args->out_dir, "Directory for the side files")->required();
  cmd->callback([args, exit_code]() { *exit_code = RunMakeBeam(*args); });
}

}  // namespace flexdyn::cli
