#pragma once
// flexdyn-cli subcommands. Each Register* adds one or more subcommands to the CLI11 app; the
// command's callback does the work through the core API and sets *exit_code.

#include <CLI/CLI.hpp>

namespace flexdyn::cli {

void RegisterValidateCommand(CLI::App& app, int* exit_code);
void RegisterSimulateCommand(CLI::App& app, int* exit_code);
void RegisterMakeBeamCommand(CLI::App& app, int* exit_code);
void RegisterPoseCommand(CLI::App& app, int* exit_code);  // what the 3-D view shows
void RegisterLinearCommands(CLI::App& app, int* exit_code);  // linearize eig tf freqresp margins rlocus lsim

}  // namespace flexdyn::cli
