// flexdyn-cli: the headless FlexDyn program (README "Command line").
#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>

#include "app/cli/commands.h"

namespace {

// Standard output must have reached its file or pipe: a full disk or a closed pipe is an error
// (exit status 1), not a silent success.
int CheckStdout(int exit_code) {
  std::cout.flush();
  if (std::cout && std::fflush(stdout) == 0 && !std::ferror(stdout)) return exit_code;
  if (exit_code != 0) return exit_code;  // the command has said what went wrong
  std::cerr << "flexdyn-cli: error: cannot write to standard output\n";
  return exit_code == 0 ? 1 : exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  // A closed stdout/stderr pipe must not kill the program before its files are written: writes
  // then fail with EPIPE, which is checked.
  std::signal(SIGPIPE, SIG_IGN);
  CLI::App app{"FlexDyn: dynamics and control of flexible spacecraft with rotating parts"};
  app.require_subcommand(1);
  int exit_code = 0;
  flexdyn::cli::RegisterValidateCommand(app, &exit_code);
  flexdyn::cli::RegisterSimulateCommand(app, &exit_code);
  flexdyn::cli::RegisterMakeBeamCommand(app, &exit_code);
  flexdyn::cli::RegisterPoseCommand(app, &exit_code);
  flexdyn::cli::RegisterInspectCommand(app, &exit_code);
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
    // --help/--version: CLI11 prints them (exit 0). A bad command line (unknown option, a value
    // that does not convert or fails its check): the message and exit status 2.
    if (e.get_exit_code() == 0) return CheckStdout(app.exit(e));
    std::cerr << "flexdyn-cli: error: " << e.what() << "\nRun with --help for more information.\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "flexdyn-cli: error: " << e.what() << "\n";
    return 2;
  }
  return CheckStdout(exit_code);
}
