#pragma once
// flexdyn-cli subcommands. Each Register* adds one or more subcommands to the CLI11 app; the
// command's callback does the work through the core API and sets *exit_code.

#include <CLI/CLI.hpp>

namespace flexdyn::cli {

void RegisterValidateCommand(CLI::App& app, int* exit_code);
void RegisterSimulateCommand(CLI::App& app, int* exit_code);
void RegisterMakeBeamCommand(CLI::App& app, int* exit_code);
void RegisterPoseCommand(CLI::App& app, int* exit_code);  // what the 3-D view shows
void RegisterInspectCommand(CLI::App& app, int* exit_code);  // compiled mass properties
// Linear analysis (docs/linear-analysis.md), one file each: cmd_linearize.cc .. cmd_lsim.cc.
void RegisterLinearizeCommand(CLI::App& app, int* exit_code);
void RegisterEigCommand(CLI::App& app, int* exit_code);
void RegisterTfCommand(CLI::App& app, int* exit_code);
void RegisterFreqrespCommand(CLI::App& app, int* exit_code);
void RegisterMarginsCommand(CLI::App& app, int* exit_code);
void RegisterRlocusCommand(CLI::App& app, int* exit_code);
void RegisterLsimCommand(CLI::App& app, int* exit_code);

}  // namespace flexdyn::cli
