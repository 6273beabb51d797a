#pragma once
// flexdyn-plot KIND ...: the linear-analysis figures (bode, nichols, nyquist, rlocus, eig, step)
// from the same MODEL / --ss / --mat / --json source and --input/--output/--type channel options
// as flexdyn-cli's analysis commands (app/linear_source), written to --out files.

namespace flexdyn::plot {

/// True when argv[1] names an analysis figure kind (then RunAnalysisCommand handles the call).
bool IsAnalysisCommand(int argc, char** argv);

/// Parses the command line, loads the system, computes, draws and writes the figure (and --data).
/// Needs a QApplication. Returns 0 when written, 1 for an input or output problem, 2 for a bad
/// command line (messages on standard error).
int RunAnalysisCommand(int argc, char** argv);

}  // namespace flexdyn::plot
