// Regression tests of the bad-input defects of the model file and of `flexdyn-cli simulate`'s
// command-line values (the MODEL-FILE and SIMULATE classes of /work/shared/reproducers): a second
// YAML document, steps below the time resolution of t_end, an empty side file, and non-finite or
// out-of-range command-line values. Each must give an error naming the file, line and field (or
// the option), never a silent one-row run or a run that does not end.
// Reference: the expected lines, columns and fields are read off the data files by hand
// (tests/unit/io/data/README.md); the time resolution is 100 x 2.2e-16 x t_end (simulator.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/integration/simulator.h"
#include "core/io/model_file.h"
#include "core/io/yaml_section.h"
#include "test_paths.h"

namespace flexdyn::io {
namespace {

std::string DataPath(const std::string& name) {
  return test::SourcePath("tests/unit/io/data/" + name);
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The error at file:line (column when > 0) with `field` whose message holds `message`, or null.
const Diagnostic* FindError(const Diagnostics& d, const std::string& file, int line, int column,
                            const std::string& field, const std::string& message) {
  for (const Diagnostic& x : d.items()) {
    if (x.severity != Severity::kError || x.loc.file != file || x.loc.line != line) continue;
    if (column > 0 && x.loc.column != column) continue;
    if (x.field == field && x.message.find(message) != std::string::npos) return &x;
  }
  return nullptr;
}

#define EXPECT_ERROR(d, file, line, column, field, message)                             \
  EXPECT_NE(FindError(d, file, line, column, field, message), nullptr)                  \
      << "no error " << (file) << ":" << (line) << ": " << (field) << ": " << (message) \
      << "\namong:\n"                                                                   \
      << (d).FormatAll()

Diagnostics ReadFile(const std::string& name) {
  Diagnostics d;
  ReadModelFile(DataPath(name), &d);
  return d;
}

// samples/rigid_tumbler.yaml (simulation: on lines 6-11) with its simulation block replaced by
// `block` (lines from 7 on), read as "model.yaml".
const char* kTextPath = "model.yaml";
Diagnostics ReadTumblerWith(const std::string& block) {
  std::string text = ReadText(test::SourcePath("samples/rigid_tumbler.yaml"));
  const size_t begin = text.find("simulation:\n") + 12;
  const size_t end = text.find("bodies:\n");
  text.replace(begin, end - begin, block);
  Diagnostics d;
  ReadModelText(text, kTextPath, &d);
  return d;
}

// ---------------------------------------------------------------------------------------------
// A second YAML document

TEST(BadInputTest, SecondDocumentIsAnErrorAtItsMarker) {
  const Diagnostics d = ReadFile("bad_two_documents.yaml");
  EXPECT_EQ(d.num_errors(), 1) << d.FormatAll();
  EXPECT_ERROR(d, DataPath("bad_two_documents.yaml"), 29, 1, "", "a second YAML document");
}

TEST(BadInputTest, SecondDocumentVariants) {
  const std::string model = ReadText(test::SourcePath("samples/rigid_tumbler.yaml"));
  const int lines = static_cast<int>(std::count(model.begin(), model.end(), '\n'));
  struct Case {
    std::string text;
    int line;  // of the second document's marker; 0: no error expected
  };
  const std::vector<Case> cases = {
      {model, 0},
      {"---\n" + model, 0},                                // an explicit start is one document
      {"---\n" + model + "...\n# trailing comment\n", 0},  // an explicit end too
      {model + "---\n", lines + 1},                        // an empty second document
      {"---\n" + model + "--- # more\nname: x\n", lines + 2},
      {model + "...\n---\nname: x\n", lines + 2},
      {model + "---\n---\n", lines + 1},  // the first of the extra markers
  };
  for (const Case& c : cases) {
    Diagnostics d;
    ReadModelText(c.text, kTextPath, &d);
    if (c.line == 0) {
      EXPECT_FALSE(d.has_errors()) << c.text << d.FormatAll();
      continue;
    }
    EXPECT_ERROR(d, kTextPath, c.line, 1, "", "a second YAML document");
  }
}

// ---------------------------------------------------------------------------------------------
// Steps below the time resolution of t_end

TEST(BadInputTest, OutputStepBelowTimeResolution) {
  const Diagnostics d = ReadFile("bad_output_step_resolution.yaml");
  EXPECT_EQ(d.num_errors(), 1) << d.FormatAll();
  EXPECT_ERROR(d, DataPath("bad_output_step_resolution.yaml"), 13, 16, "simulation.output_step",
               "output_step 1e-30 s is below the time resolution at t_end = 10 s");
}

TEST(BadInputTest, MaxStepBelowTimeResolution) {
  const Diagnostics d = ReadFile("bad_max_step_resolution.yaml");
  EXPECT_EQ(d.num_errors(), 1) << d.FormatAll();
  const Diagnostic* e = FindError(d, DataPath("bad_max_step_resolution.yaml"), 12, 13,
                                  "simulation.max_step", "max_step 1e-300 s is below the time");
  ASSERT_NE(e, nullptr) << d.FormatAll();
  EXPECT_NE(e->hint.find("or 0 for no limit"), std::string::npos) << e->hint;
}

TEST(BadInputTest, StepsAtTheTimeResolutionAreAccepted) {
  // t_end = 10 s: the resolution is 100 eps 10 s; exactly it passes, the next double below fails.
  const double resolution = integration::TimeResolution(10.0);
  EXPECT_DOUBLE_EQ(resolution, 100.0 * std::numeric_limits<double>::epsilon() * 10.0);
  const double below = std::nextafter(resolution, 0.0);
  // (output_step meets the row bound first: see OutputRowsAreBounded; below the resolution it
  // is the resolution that is reported, as for max_step.)
  for (const char* key : {"max_step"}) {
    const std::string at =
        std::string("  t_end: 10\n  ") + key + ": " + FormatNumber(resolution) + "\n";
    const Diagnostics ok = ReadTumblerWith(at);
    EXPECT_FALSE(ok.has_errors()) << ok.FormatAll();
    const std::string under =
        std::string("  t_end: 10\n  ") + key + ": " + FormatNumber(below) + "\n";
    const Diagnostics bad = ReadTumblerWith(under);
    EXPECT_ERROR(bad, kTextPath, 8, 0, std::string("simulation.") + key,
                 "below the time resolution");
  }
  const Diagnostics tiny = ReadTumblerWith("  t_end: 10\n  output_step: " + FormatNumber(below) + "\n");
  EXPECT_ERROR(tiny, kTextPath, 8, 0, "simulation.output_step", "below the time resolution");
}

TEST(BadInputTest, OutputRowsAreBounded) {
  // t_end / output_step <= kMaxOutputRows (1e8): 1 s / 1e-8 s is exactly 1e8 rows, accepted; the
  // next double below 1e-8 s gives 1e8 rows and a bit: refused at output_step, with the smallest
  // acceptable step in the hint.
  ASSERT_EQ(integration::kMaxOutputRows, 1e8);
  EXPECT_FALSE(ReadTumblerWith("  t_end: 1\n  output_step: 1e-8\n").has_errors());
  const double below = std::nextafter(1e-8, 0.0);
  const Diagnostics d = ReadTumblerWith("  t_end: 1\n  output_step: " + FormatNumber(below) + "\n");
  EXPECT_EQ(d.num_errors(), 1) << d.FormatAll();
  const Diagnostic* e = FindError(d, kTextPath, 8, 16, "simulation.output_step",
                                  "output rows up to t_end = 1 s, more than the 1e+08");
  ASSERT_NE(e, nullptr) << d.FormatAll();
  EXPECT_NE(e->hint.find("give output_step >= 1e-08 s"), std::string::npos) << e->hint;
  // A long t_end with the default step: reported at t_end.
  const Diagnostics long_run = ReadTumblerWith("  t_end: 1e7 s\n  output_step: 0.01\n");
  EXPECT_ERROR(long_run, kTextPath, 8, 16, "simulation.output_step", "1e+09 output rows");
  const Diagnostics default_step = ReadTumblerWith("  t_end: 1e7 s\n");
  EXPECT_ERROR(default_step, kTextPath, 7, 10, "simulation.t_end", "output_step 0.01 s gives");
}

TEST(BadInputTest, HugeTEndWithTheDefaultOutputStepIsAnErrorAtTEnd) {
  // The default output_step (0.01 s) is below the resolution of t_end = 1e18 s (2.2e4 s).
  const Diagnostics d = ReadTumblerWith("  t_end: 1e18 s\n");
  EXPECT_EQ(d.num_errors(), 1) << d.FormatAll();
  EXPECT_ERROR(d, kTextPath, 7, 10, "simulation.t_end",
               "output_step 0.01 s is below the time resolution at t_end = 1e+18 s");
  // Given steps long enough: accepted.
  EXPECT_FALSE(ReadTumblerWith("  t_end: 1e18 s\n  output_step: 1e11 s\n").has_errors());
  // A wrong t_end is reported once, not again through the steps.
  const Diagnostics wrong = ReadTumblerWith("  t_end: -1e18 s\n  output_step: 1e-30\n");
  EXPECT_EQ(wrong.num_errors(), 1) << wrong.FormatAll();
  EXPECT_ERROR(wrong, kTextPath, 7, 10, "simulation.t_end", "t_end must be positive, got -1e+18 s");
}

// One wrong value at a time in the simulation section (line 7): error at 7:col with the field.
TEST(BadInputTest, SimulationValueMutations) {
  struct Case {
    std::string line;  // the simulation block (one line)
    std::string field;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"  t_end: nan", "simulation.t_end", "'nan' is not"},
      {"  t_end: .nan", "simulation.t_end", "'.nan' is not"},
      {"  t_end: .inf", "simulation.t_end", "'.inf' is not"},
      {"  t_end: 1e999", "simulation.t_end", "not a finite number"},
      {"  t_end: -5", "simulation.t_end", "t_end must be positive, got -5 s"},
      {"  t_end: 0 s", "simulation.t_end", "t_end must be positive, got 0 s"},
      {"  output_step: -0.1", "simulation.output_step", "output_step must be positive"},
      {"  output_step: 1e-300", "simulation.output_step", "below the time resolution"},
      {"  rtol: nan", "simulation.rtol", "'nan' is not"},
      {"  rtol: 2", "simulation.rtol", "rtol must be below 1, got 2"},
      {"  rtol: 1", "simulation.rtol", "rtol must be below 1, got 1"},
      {"  atol: inf", "simulation.atol", "'inf' is not"},
      {"  atol: 0", "simulation.atol", "atol must be positive, got 0"},
      {"  max_step: nan", "simulation.max_step", "'nan' is not"},
      {"  max_step: -1 s", "simulation.max_step", "max_step must not be negative, got -1 s"},
      {"  max_step: 1e-300", "simulation.max_step", "below the time resolution"},
      {"  max_step: 5 kg", "simulation.max_step", "unit 'kg' is mass"},
  };
  for (const Case& c : cases) {
    const Diagnostics d = ReadTumblerWith(c.line + "\n");
    EXPECT_EQ(d.num_errors(), 1) << c.line << "\n" << d.FormatAll();
    const int column = static_cast<int>(c.line.find(':')) + 3;
    EXPECT_ERROR(d, kTextPath, 7, column, c.field, c.message);
  }
  // Still fine: max_step 0 (no limit), units.
  EXPECT_FALSE(
      ReadTumblerWith("  max_step: 0\n  t_end: 2 min\n  output_step: 500 ms\n").has_errors());
}

// The reader and Simulate share one set of checks (integration::CheckSimulationOptions).
TEST(BadInputTest, SimulatorRejectsWhatTheReaderRejects) {
  integration::SimulationOptions o;
  EXPECT_EQ(integration::CheckSimulationOptions(o), "");
  o.output_step = 1e-30;
  EXPECT_NE(integration::CheckSimulationOptions(o).find("output_step 1e-30 s is below"),
            std::string::npos);
  o = {};
  o.t_end = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(integration::CheckSimulationOptions(o).find("t_end must be a number, got nan"),
            std::string::npos);
  o = {};
  o.max_step = std::numeric_limits<double>::infinity();
  EXPECT_NE(integration::CheckSimulationOptions(o).find("max_step must be finite"),
            std::string::npos);
  o = {};
  o.atol = std::numeric_limits<double>::infinity();
  EXPECT_NE(integration::CheckSimulationOptions(o).find("atol must be finite"), std::string::npos);
  EXPECT_THROW(integration::CheckSimulationSetting("t_start", 1.0), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// An empty side file

TEST(BadInputTest, EmptySideFileIsReportedAtTheModelLine) {
  const Diagnostics d = ReadFile("bad_empty_side_file.yaml");
  EXPECT_EQ(d.num_errors(), 1) << d.FormatAll();
  EXPECT_ERROR(
      d, DataPath("bad_empty_side_file.yaml"), 15, 28, "bodies[bus].center_of_mass",
      "side file 'bad_empty.txt' (" + DataPath("bad_empty.txt") + "): side file holds no numbers");
  for (const Diagnostic& x : d.items()) EXPECT_GT(x.loc.line, 0) << Diagnostics::Format(x);
}

TEST(BadInputTest, CommentOnlySideFileStaysAtTheSideFile) {
  // A side file with lines but no numbers has a line of its own: reported there, naming the
  // model line (as every other side-file problem).
  const std::string dir = test::ScratchPath("bad_input_side");
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/comments.txt") << "# no numbers\n\n";
  std::string text = ReadText(DataPath("bad_empty_side_file.yaml"));
  text.replace(text.find("{file: bad_empty.txt}"), 21, "{file: comments.txt}");
  Diagnostics d;
  ReadModelText(text, dir + "/model.yaml", &d);
  EXPECT_ERROR(d, dir + "/comments.txt", 1, 1, "bodies[bus].center_of_mass",
               "side file holds no numbers; side file referenced at " + dir + "/model.yaml:15");
}

// ---------------------------------------------------------------------------------------------
// The real CLI on the files

std::string Quoted(const std::string& path) { return "'" + path + "'"; }

TEST(BadInputTest, CliReportsModelFileErrorsWithFileAndLine) {
  struct Case {
    std::string file;
    std::string where;  // "file:line:column: error: field"
  };
  const std::vector<Case> cases = {
      {"bad_two_documents.yaml", ":29:1: error: a second YAML document"},
      {"bad_output_step_resolution.yaml",
       ":13:16: error: simulation.output_step: output_step 1e-30 s"},
      {"bad_max_step_resolution.yaml", ":12:13: error: simulation.max_step: max_step 1e-300 s"},
      {"bad_empty_side_file.yaml",
       ":15:28: error: bodies[bus].center_of_mass: side file 'bad_empty.txt'"},
  };
  for (const Case& c : cases) {
    const std::string out = Quoted(test::ScratchPath("bad_input_" + c.file + ".csv"));
    for (const std::string& args : {"validate " + Quoted(DataPath(c.file)),
                                    "simulate " + Quoted(DataPath(c.file)) + " --out " + out}) {
      std::string output;
      EXPECT_EQ(test::RunCli(args, &output), 1) << args << "\n" << output;
      EXPECT_NE(output.find(DataPath(c.file) + c.where), std::string::npos) << args << "\n"
                                                                            << output;
      EXPECT_EQ(output.find("rows written"), std::string::npos) << args << "\n" << output;
    }
  }
}

// A deterministic set of mutated `simulate` command lines on a good model: every one is refused
// with exit status 2 and a message naming the option, before any simulation.
TEST(BadInputTest, CliRejectsBadSimulateValues) {
  const std::string model = Quoted(test::SourcePath("samples/rigid_tumbler.yaml"));
  const std::string out = Quoted(test::ScratchPath("bad_input_values.csv"));
  struct Case {
    std::string args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"--t-end nan", "--t-end: 'nan' is not a finite number"},
      {"--t-end -5", "--t-end: t_end must be positive, got -5 s"},
      {"--t-end=-5", "--t-end: t_end must be positive, got -5 s"},
      {"--t-end 0", "--t-end: t_end must be positive, got 0 s"},
      {"--t-end inf", "--t-end: 'inf' is not a finite number"},
      {"--t-end -inf", "--t-end: '-inf' is not a finite number"},
      {"--t-end 1e400", "--t-end: '1e400' is not a finite number"},
      {"--t-end 1e18",
       "--t-end: output_step 0.1 s is below the time resolution at t_end = 1e+18 s"},
      {"--t-end ''", "--t-end: '' is not a number"},
      {"--t-end 0x10", "--t-end: unknown unit"},
      {"--t-end '5 kg'", "--t-end: unit 'kg' is mass"},
      {"--output-step 1e-300", "--output-step: output_step 1e-300 s is below the time resolution"},
      {"--output-step 0", "--output-step: output_step must be positive, got 0 s"},
      {"--output-step nan", "--output-step: 'nan' is not a finite number"},
      {"--rtol nan", "--rtol: 'nan' is not a finite number"},
      {"--rtol 2", "--rtol: rtol must be below 1, got 2"},
      {"--rtol 0", "--rtol: rtol must be positive, got 0"},
      {"--rtol '1e-8 s'", "--rtol: expected a plain number"},
      {"--atol inf", "--atol: 'inf' is not a finite number"},
      {"--atol -1e-10", "--atol: atol must be positive, got -1e-10"},
      {"--max-step nan", "--max-step: 'nan' is not a finite number"},
      {"--max-step -1", "--max-step: max_step must not be negative, got -1 s"},
      {"--max-step 1e-300", "--max-step: max_step 1e-300 s is below the time resolution"},
      {"--t-end 1e6 --max-step 1e-12", "--max-step: max_step 1e-12 s is below the time resolution"},
      // More than integration::kMaxOutputRows (1e8) rows, blamed on the option given.
      {"--t-end 100 --output-step 1e-7", "--output-step: output_step 1e-07 s gives 1e+09 output rows"},
      {"--t-end 1e8", "--t-end: output_step 0.1 s gives 1e+09 output rows up to t_end = 1e+08 s"},
  };
  for (const Case& c : cases) {
    std::string output;
    const int status = test::RunCli("simulate " + model + " " + c.args + " --out " + out, &output);
    EXPECT_EQ(status, 2) << c.args << "\n" << output;
    EXPECT_NE(output.find("flexdyn-cli: error: " + c.message), std::string::npos) << c.args << "\n"
                                                                                  << output;
    EXPECT_EQ(output.find("rows written"), std::string::npos) << c.args << "\n" << output;
  }
  // Two bad values: both reported.
  std::string output;
  EXPECT_EQ(test::RunCli("simulate " + model + " --rtol 2 --atol inf --out " + out, &output), 2);
  EXPECT_NE(output.find("--rtol:"), std::string::npos) << output;
  EXPECT_NE(output.find("--atol:"), std::string::npos) << output;
}

TEST(BadInputTest, CliAcceptsGoodValuesWithUnits) {
  std::string output;
  const int status =
      test::RunCli("simulate " + Quoted(test::SourcePath("samples/rigid_tumbler.yaml")) +
                       " --t-end '2 s' --output-step '500 ms' --max-step 0 --rtol 1e-9"
                       " --atol 1e-11 --out " +
                       Quoted(test::ScratchPath("bad_input_units.csv")),
                   &output);
  EXPECT_EQ(status, 0) << output;
  EXPECT_NE(output.find("simulate: 5 rows written"), std::string::npos) << output;  // 0 .. 2 s
}

}  // namespace
}  // namespace flexdyn::io
