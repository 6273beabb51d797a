#include "app/plot/analysis_command.h"

#include <CLI/CLI.hpp>

#include <QFileInfo>
#include <QSizeF>
#include <QString>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/linear_source/linear_source.h"
#include "app/plot/analysis_data.h"
#include "app/plot/analysis_figures.h"

namespace flexdyn::plot {
namespace {

namespace src = flexdyn::linear_source;

// One figure command's options: the shared source/channel options plus the figure's own.
struct FigureCommand {
  AnalysisKind kind = AnalysisKind::kBode;
  CLI::App* app = nullptr;
  src::LinearSourceOptions source;
  AnalysisSettings settings;
  std::vector<std::string> out_paths;
  std::string data_path;
  std::string title;
  double width_mm = 170.0;
  double height_mm = 0.0;  // 0 = DefaultAnalysisHeight_mm
  int dpi = 200;
  bool no_margins = false;
};

const char* Description(AnalysisKind kind) {
  switch (kind) {
    case AnalysisKind::kBode: return "Bode diagram (magnitude and phase) of a channel or loop, margins marked";
    case AnalysisKind::kNichols: return "Nichols chart of a loop, margins marked";
    case AnalysisKind::kNyquist: return "Nyquist diagram of a loop, margins marked";
    case AnalysisKind::kRootLocus: return "Root locus of a loop L (1 + k L = 0)";
    case AnalysisKind::kEigenvalues: return "s-plane: eigenvalues (with a channel: its poles and zeros)";
    case AnalysisKind::kStep: return "Unit step response of a channel";
  }
  return "";
}

const char* TitleOf(AnalysisKind kind) {
  switch (kind) {
    case AnalysisKind::kBode: return "Bode diagram";
    case AnalysisKind::kNichols: return "Nichols chart";
    case AnalysisKind::kNyquist: return "Nyquist diagram";
    case AnalysisKind::kRootLocus: return "Root locus";
    case AnalysisKind::kEigenvalues: return "Eigenvalues";
    case AnalysisKind::kStep: return "Step response";
  }
  return "";
}

void AddFigureOptions(FigureCommand* f) {
  CLI::App* cmd = f->app;
  src::AddModelSourceOptions(cmd, &f->source);
  src::AddLinearizationOptions(cmd, &f->source);
  src::AddChannelOptions(cmd, &f->source);
  cmd->add_option("--out", f->out_paths, "figure file: .png, .svg or .pdf (repeatable)")
      ->required()
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--data", f->data_path, "also write the plotted data as the flexdyn-cli command's CSV");
  cmd->add_option("--title", f->title, "figure title (default: kind, source and type)");
  cmd->add_option("--width-mm", f->width_mm, "figure width in millimetres (default 170)")->check(CLI::PositiveNumber);
  cmd->add_option("--height-mm", f->height_mm, "figure height in millimetres (default by kind)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--dpi", f->dpi, "PNG resolution (default 200)")->check(CLI::PositiveNumber);
  AnalysisSettings& s = f->settings;
  switch (f->kind) {
    case AnalysisKind::kBode:
    case AnalysisKind::kNichols:
    case AnalysisKind::kNyquist:
      cmd->add_option("--wmin", s.w_min_rad_s, "lowest frequency, rad/s (default: automatic)");
      cmd->add_option("--wmax", s.w_max_rad_s, "highest frequency, rad/s (default: automatic)");
      cmd->add_option("--points", s.num_points, "exactly this many log-spaced points from --wmin to --wmax");
      cmd->add_flag("--no-margins", f->no_margins, "do not mark the stability margins");
      break;
    case AnalysisKind::kRootLocus:
      cmd->add_option("--kmax", s.k_max, "largest |k| (default: from the zero-pole gain and relative degree)");
      cmd->add_flag("--negative", s.negative_gains, "complementary locus, k from 0 to -inf");
      cmd->add_option("--gain", s.gain, "mark the closed-loop poles at this gain k");
      cmd->add_option("--view", s.view_rad_s, "s-plane view RE_MIN RE_MAX IM_MIN IM_MAX, rad/s (default: fitted)")
          ->expected(4);
      break;
    case AnalysisKind::kStep:
      cmd->add_option("--t-final", s.t_final_s, "end time, s (default 10)");
      cmd->add_option("--dt", s.dt_s, "output step, s (default 0.01)");
      break;
    case AnalysisKind::kEigenvalues:
      cmd->add_option("--view", s.view_rad_s, "s-plane view RE_MIN RE_MAX IM_MIN IM_MAX, rad/s (default: fitted)")
          ->expected(4);
      break;
  }
}

bool HasChannelOptions(const src::LinearSourceOptions& o) {
  return !o.input.empty() || !o.output.empty() || !o.type.empty() || !o.partition_file.empty() ||
         !o.feedback.empty();
}

std::string SourceName(const src::LinearSourceOptions& o) {
  const std::string& path = !o.model.empty()       ? o.model
                            : !o.ss_prefix.empty() ? o.ss_prefix
                            : !o.mat_file.empty()  ? o.mat_file
                                                   : o.json_file;
  return QFileInfo(QString::fromStdString(path)).fileName().toStdString();
}

void Warn(const std::string& message) { std::cerr << "flexdyn-plot: warning: " << message << "\n"; }

// Loads, computes, draws and writes one figure. Throws on any problem.
void RunFigure(const FigureCommand& f) {
  AnalysisSettings settings = f.settings;
  settings.with_margins = !f.no_margins;
  std::vector<std::string> notes;
  std::string type_name;
  // eig without a channel shows the whole system's eigenvalues, as flexdyn-cli eig.
  const bool siso = f.kind != AnalysisKind::kEigenvalues || HasChannelOptions(f.source);
  const linear::StateSpace sys = siso ? src::LoadSiso(f.source, Warn, &notes, &type_name)
                                      : src::LoadSystem(f.source, Warn);
  for (const std::string& n : notes) std::cerr << "flexdyn-plot: note: " << n << "\n";
  const AnalysisData data = CalcAnalysisData(f.kind, sys, settings, siso);

  std::string title = f.title;
  if (title.empty()) {
    // eig of a channel shows its poles and zeros, not the whole system's eigenvalues
    const bool poles_zeros = f.kind == AnalysisKind::kEigenvalues && siso;
    title = std::string(poles_zeros ? "Poles and zeros" : TitleOf(f.kind)) + " · " + SourceName(f.source);
    if (!type_name.empty() && type_name != "channel") title += " · Type " + type_name;
  }
  const AnalysisFigure figure(data, QString::fromStdString(title));
  const QSizeF size_mm(f.width_mm, f.height_mm > 0.0 ? f.height_mm : DefaultAnalysisHeight_mm(f.kind));
  for (const std::string& path : f.out_paths) {
    QString error;
    if (!figure.exportTo(QString::fromStdString(path), size_mm, f.dpi, &error)) {
      throw std::runtime_error(error.toStdString());
    }
    std::cout << "wrote " << path << std::endl;
  }
  if (!f.data_path.empty()) {
    std::ofstream file(f.data_path, std::ios::binary);
    if (!(file << FormatAnalysisCsv(data))) throw std::runtime_error("cannot write '" + f.data_path + "'");
    std::cout << "wrote " << f.data_path << std::endl;
  }
}

}  // namespace

bool IsAnalysisCommand(int argc, char** argv) {
  return argc > 1 && ParseAnalysisKind(argv[1]).has_value();
}

int RunAnalysisCommand(int argc, char** argv) {
  CLI::App app{"flexdyn-plot: linear-analysis figures from a FlexDyn model or state space "
               "(same source options as flexdyn-cli)", "flexdyn-plot"};
  app.require_subcommand(1);
  std::vector<std::unique_ptr<FigureCommand>> commands;
  for (const std::string& name : AnalysisKindNames()) {
    auto f = std::make_unique<FigureCommand>();
    f->kind = *ParseAnalysisKind(name);
    f->app = app.add_subcommand(name, Description(f->kind));
    AddFigureOptions(f.get());
    commands.push_back(std::move(f));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : 2;
  }
  for (const auto& f : commands) {
    if (!f->app->parsed()) continue;
    try {
      RunFigure(*f);
      return 0;
    } catch (const std::exception& e) {
      std::cerr << "flexdyn-plot " << f->app->get_name() << ": error: " << e.what() << "\n";
      return 1;
    }
  }
  return 2;
}

}  // namespace flexdyn::plot
