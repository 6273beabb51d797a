#pragma once
// Helpers shared by validation tests: run the real CLI on a model and read its results.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/results_csv.h"
#include "test_paths.h"

namespace flexdyn::test {

/// Runs `flexdyn-cli simulate MODEL --out <scratch>/<name>.csv <extra>` on the model file at
/// `model_path` and reads the CSV. Fails the test (ADD_FAILURE) and returns an empty table if the
/// run or the read fails.
inline io::ResultsTable SimulateFile(const std::string& model_path, const std::string& name,
                                     const std::string& extra_args = "", int expected_exit = 0) {
  const std::string csv = ScratchPath(name + ".csv");
  std::string output;
  const int status = RunCli("simulate " + model_path + " --out " + csv + " " + extra_args, &output);
  EXPECT_EQ(status, expected_exit) << output;
  Diagnostics diags;
  std::optional<io::ResultsTable> table = io::ReadResultsCsv(csv, &diags);
  if (!table) {
    ADD_FAILURE() << "cannot read " << csv << ": " << diags.FormatAll() << "\n" << output;
    return io::ResultsTable();
  }
  return *table;
}

/// SimulateFile on a committed sample (path relative to the source tree).
inline io::ResultsTable SimulateSample(const std::string& model_relative, const std::string& name,
                                       const std::string& extra_args = "",
                                       int expected_exit = 0) {
  return SimulateFile(SourcePath(model_relative), name, extra_args, expected_exit);
}

/// SimulateFile on a model given as text (written to <scratch>/<name>.yaml first).
inline io::ResultsTable SimulateText(const std::string& name, const std::string& text,
                                     const std::string& extra_args = "") {
  const std::string model = ScratchPath(name + ".yaml");
  std::ofstream(model) << text;
  return SimulateFile(model, name, extra_args);
}

/// Largest |x_i|.
/// Mean angular frequency (rad/s) of an oscillating series from its upward crossings of its
/// mean, linearly interpolated between samples; 0 with fewer than three crossings.
inline double MeasuredFrequency(const std::vector<double>& t, const std::vector<double>& y) {
  double mean = 0.0;
  for (double v : y) mean += v / static_cast<double>(y.size());
  std::vector<double> crossings;
  for (size_t i = 1; i < y.size(); ++i)
    if (y[i - 1] - mean < 0.0 && y[i] - mean >= 0.0)
      crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * (mean - y[i - 1]) / (y[i] - y[i - 1]));
  if (crossings.size() < 3) return 0.0;
  return 2.0 * M_PI * (crossings.size() - 1) / (crossings.back() - crossings.front());
}

inline double MaxAbs(const std::vector<double>& x) {
  double m = 0.0;
  for (double v : x) m = std::max(m, std::abs(v));
  return m;
}

/// The `flexible:` lines of the FE boom of samples/hub_appendage.yaml (3 m, six clamped modes,
/// samples/data/appendage_boom) with absolute side-file paths, indented for a body item; the
/// caller adds stiffness-dependent extras (damping, initial values) after it.
inline std::string AppendageBoomFlexible() {
  const std::string d = SourcePath("samples/data/appendage_boom/");
  return "    flexible:\n      modes: 6\n      finite_element:\n        nodes: {file: " + d +
         "nodes.txt}\n        mass_matrix: {file: " + d + "mass.txt}\n        mode_shapes: {file: " +
         d + "modes.txt}\n        dof_order: node\n      stiffness: {matrix: {file: " + d +
         "stiffness.txt}}\n";
}

/// Largest |v_i - v_0| over the columns a, b, c (e.g. the components of H).
inline double MaxComponentDrift(const io::ResultsTable& r, const char* a, const char* b,
                                const char* c) {
  double d = 0.0;
  for (const char* name : {a, b, c}) {
    const std::vector<double>& x = r.column(name);
    for (double v : x) d = std::max(d, std::abs(v - x.front()));
  }
  return d;
}

/// Largest |x_i - x_0| / max(|x_0|, floor) of a monitored series.
inline double MaxRelativeDrift(const std::vector<double>& x, double floor = 1e-12) {
  double worst = 0.0;
  const double scale = std::max(std::abs(x.front()), floor);
  for (double v : x) worst = std::max(worst, std::abs(v - x.front()) / scale);
  return worst;
}

/// A root of `flexdyn-cli eig` (its rows: re, im, wn, f_Hz, zeta, tau_s).
struct EigRoot {
  double re, im, wn, zeta;
};

/// `flexdyn-cli eig MODEL`: the oscillatory roots (im > 0), ascending in wn.
inline std::vector<EigRoot> RunEigOscillatory(const std::string& model) {
  std::string out;
  EXPECT_EQ(RunCli("eig " + model, &out), 0) << out;
  std::vector<EigRoot> roots;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || !(std::isdigit(static_cast<unsigned char>(line[0])) || line[0] == '-')) continue;
    std::vector<double> v;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) v.push_back(std::strtod(cell.c_str(), nullptr));
    if (v.size() >= 5 && v[1] > 0) roots.push_back({v[0], v[1], v[2], v[4]});
  }
  std::sort(roots.begin(), roots.end(), [](const EigRoot& a, const EigRoot& b) { return a.wn < b.wn; });
  return roots;
}

}  // namespace flexdyn::test
