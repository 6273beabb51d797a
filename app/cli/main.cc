// flexdyn-cli: the headless FlexDyn program (README "Command line").
#include <exception>
#include <iostream>

#include "app/cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"FlexDyn: dynamics and control of flexible spacecraft with rotating parts"};
  app.require_subcommand(1);
  int exit_code = 0;
  flexdyn::cli::RegisterValidateCommand(app, &exit_code);
  flexdyn::cli::RegisterSimulateCommand(app, &exit_code);
  flexdyn::cli::RegisterMakeBeamCommand(app, &exit_code);
  flexdyn::cli::RegisterPoseCommand(app, &exit_code);
  flexdyn::cli::RegisterLinearizeCommand(app, &exit_code);
  flexdyn::cli::RegisterEigCommand(app, &exit_code);
  flexdyn::cli::RegisterTfCommand(app, &exit_code);
  flexdyn::cli::RegisterFreqrespCommand(app, &exit_code);
  flexdyn::cli::RegisterMarginsCommand(app, &exit_code);
  flexdyn::cli::RegisterRlocusCommand(app, &exit_code);
  flexdyn::cli::RegisterLsimCommand(app, &exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "flexdyn-cli: error: " << e.what() << "\n";
    return 2;
  }
  return exit_code;
}
