// Bad state-space files (`--mat F`, `--json F`, `--ss PREFIX`) end with a non-zero exit and a
// message naming the file and the variable -- never a crash, an allocation failure or a model
// built from garbage (issue 13 section 8; the reproducers of shared/reproducers/state-space/ are
// copied into state_space/, make_bad_mat_files.m wrote the Octave ones; README.md there).
// Every CLI run is bounded by `timeout`, so a hang fails instead of blocking ctest.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/state_space_file.h"
#include "test_paths.h"

namespace flexdyn::io {
namespace {

std::string Data(const std::string& name) {
  return test::SourcePath("tests/validation/bad_input/state_space/" + name);
}

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

struct CliRun {
  int status = 0;
  std::string output;
};

// `flexdyn-cli COMMAND ARGS` under timeout 60 (status 124 on a hang, 128+n on a signal).
CliRun Cli(const std::string& command_and_args) {
  CliRun r;
  const std::string cmd = "timeout 60 " + test::CliPath() + " " + command_and_args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof(buf), pipe)) > 0) r.output.append(buf, n);
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  return r;
}

// The contract: exit status 1 (the CLI's "cannot read the model"), no crash/hang, and the
// message names the file and the variable (`file: error: VAR: ...`) and says `what`.
void ExpectRefused(const std::string& source_option, const std::string& path,
                   const std::string& file_shown, const std::string& variable, const std::string& what) {
  for (const std::string command : {"eig", "tf", "linearize"}) {
    const CliRun r = Cli(command + " " + source_option + " " + path);
    EXPECT_EQ(r.status, 1) << command << " " << path << "\n" << r.output;
    EXPECT_NE(r.output.find(file_shown + ": error: " + variable + ": "), std::string::npos)
        << command << " " << path << ": no 'FILE: error: " << variable << ":'\n" << r.output;
    EXPECT_NE(r.output.find(what), std::string::npos) << command << " " << path << "\n" << r.output;
    EXPECT_EQ(r.output.find("bad_alloc"), std::string::npos) << r.output;
  }
  // the library says the same, without the CLI
  linear::StateSpace sys;
  Diagnostics d;
  EXPECT_FALSE(ReadStateSpaceAuto(path, &sys, &d)) << path;
  EXPECT_NE(d.FormatAll().find(what), std::string::npos) << d.FormatAll();
}

void ExpectMatRefused(const std::string& file, const std::string& variable, const std::string& what) {
  ExpectRefused("--mat", Data(file), Data(file), variable, what);
}

// --- MAT-files: the reproducers ------------------------------------------------------------

// The reproducer's generator (make_nested_cells.py) in C++: a Level 5 file whose variable A is a
// cell holding a cell ... `depth` deep, holding 'A'. matio's own reader recurses per level and
// overflows the stack beyond ~50 000 levels.
std::string NestedCells(int depth) {
  auto u32 = [](uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  auto el = [&](uint32_t type, const std::string& data) {
    std::string out = u32(type) + u32(static_cast<uint32_t>(data.size())) + data;
    out.append((8 - data.size() % 8) % 8, '\0');
    return out;
  };
  const std::string flags = el(6, u32(1) + u32(0));  // mxCELL
  const std::string dims = el(5, u32(1) + u32(1));
  const std::string char_body = el(6, u32(4) + u32(0)) + el(5, u32(1) + u32(1)) + el(1, "") +
                                el(4, std::string("A\0", 2));
  const std::string inner = u32(14) + u32(static_cast<uint32_t>(char_body.size())) + char_body;
  std::vector<std::string> pre;
  size_t length = inner.size();
  for (int k = 0; k < depth; ++k) {
    const std::string name = el(1, k == depth - 1 ? "A" : "");
    const size_t body = flags.size() + dims.size() + name.size() + length;
    pre.push_back(u32(14) + u32(static_cast<uint32_t>(body)) + flags + dims + name);
    length = 8 + body;
  }
  std::string header = "MATLAB 5.0 MAT-file, nested cells";
  header.resize(116, ' ');
  header.append(8, '\0');
  header += std::string("\x00\x01", 2) + "IM";
  std::string file = header;
  for (auto it = pre.rbegin(); it != pre.rend(); ++it) file += *it;
  return file + inner;
}

TEST(StateSpaceBadInput, CellsNested30000And200000DeepAreRefusedNotACrash) {
  for (int depth : {30000, 200000}) {
    const std::string path = test::ScratchPath("nested_cells_" + std::to_string(depth) + ".mat");
    WriteBytes(path, NestedCells(depth));
    ExpectRefused("--mat", path, path, "A", "variable 'A' nests cells or structs more than 8 deep");
  }
  // a cell of cells only 2 deep passes the depth limit, and is refused as a name list
  ExpectRefused("--mat", Data("names_cell_of_cells.mat"), Data("names_cell_of_cells.mat"),
                "state_names", "element 1 is not a string");
}

TEST(StateSpaceBadInput, BDeclared0x1ForTwoStates) {
  ExpectMatRefused("B_declared_0x1.mat", "B", "B is 0 x 1, but A is 2 x 2: B must have 2 rows");
}

TEST(StateSpaceBadInput, NegativeDimensions) {
  ExpectMatRefused("neg_dims.mat", "A", "variable 'A' declares negative dimensions (-1 x -1)");
}

TEST(StateSpaceBadInput, HugeDimensionsAreRefusedBeforeAllocation) {
  ExpectMatRefused("A_dims_1e5x1e5.mat", "A", "declares 100000 x 100000 (10000000000 entries) but stores 1 numbers");
}

TEST(StateSpaceBadInput, V73CyclicCellAndStructAreRefusedBeforeMatio) {
  // matio follows v7.3 cell references recursively: a cell that refers to itself crashed it
  ExpectMatRefused("cyclic_cell_v73.mat", "A", "variable 'A' is a cell array whose element 1 is a cell, not a string");
  ExpectMatRefused("struct_A_v73.mat", "A", "variable 'A' is a struct (an HDF5 group)");
}

// --- MAT-files: classes and shapes FlexDyn does not take ----------------------------------

TEST(StateSpaceBadInput, MatClassesOtherThanRealFullMatrices) {
  ExpectMatRefused("sparse_A.mat", "A", "variable 'A' is a sparse matrix");
  ExpectMatRefused("complex_A.mat", "A", "variable 'A' is a complex matrix");
  ExpectMatRefused("struct_A.mat", "A", "variable 'A' is a struct");
  ExpectMatRefused("A_char.mat", "A", "variable 'A' is a char array");
  ExpectMatRefused("A_three_dims.mat", "A", "variable 'A' is an array with 3 dimensions");
  ExpectMatRefused("names_cell_of_numbers.mat", "state_names", "element 1 is not a string");
}

TEST(StateSpaceBadInput, MatShapesAreCheckedAgainstA) {
  ExpectMatRefused("A_not_square.mat", "A", "A is 2 x 3: it must be square");
  ExpectMatRefused("B_three_rows.mat", "B", "B is 3 x 1, but A is 2 x 2: B must have 2 rows");
  ExpectMatRefused("D_wrong_size.mat", "D", "D is 1 x 2: it must be 1 x 1");
  ExpectMatRefused("names_count.mat", "state_names", "1 names for 2 states");
}

TEST(StateSpaceBadInput, TruncatedAndCorruptedFiles) {
  // a Level 5 file cut short, and a compressed one with a damaged zlib stream
  const std::string v6 = ReadBytes(test::SourcePath("tests/validation/peer/octave_written.mat"));
  const std::string cut = test::ScratchPath("truncated_v6.mat");
  WriteBytes(cut, v6.substr(0, 200));
  const CliRun r1 = Cli("eig --mat " + cut);
  EXPECT_EQ(r1.status, 1) << r1.output;
  EXPECT_NE(r1.output.find(cut + ": error: "), std::string::npos) << r1.output;
  EXPECT_NE(r1.output.find("runs past the end of the file (the file is truncated)"), std::string::npos)
      << r1.output;
  std::string v7 = ReadBytes(test::SourcePath("tests/validation/peer/octave_written_v7.mat"));
  ASSERT_GT(v7.size(), 200u);
  for (size_t i = 150; i < 190; ++i) v7[i] = static_cast<char>(v7[i] ^ 0x5A);
  const std::string damaged = test::ScratchPath("damaged_v7.mat");
  WriteBytes(damaged, v7);
  const CliRun r2 = Cli("eig --mat " + damaged);
  EXPECT_EQ(r2.status, 1) << r2.output;
  EXPECT_NE(r2.output.find(damaged + ": error: "), std::string::npos) << r2.output;
  EXPECT_NE(r2.output.find("corrupt"), std::string::npos) << r2.output;
  // not a MAT-file at all
  const std::string junk = test::ScratchPath("junk.mat");
  WriteBytes(junk, "this is not a MAT-file");
  const CliRun r3 = Cli("eig --mat " + junk);
  EXPECT_EQ(r3.status, 1) << r3.output;
  EXPECT_NE(r3.output.find(junk + ": error: not a MAT-file"), std::string::npos) << r3.output;
}

// --- JSON -----------------------------------------------------------------------------------

void ExpectJsonRefused(const std::string& file, const std::string& where, const std::string& variable,
                       const std::string& what) {
  ExpectRefused("--json", Data(file), Data(file) + where, variable, what);
}

TEST(StateSpaceBadInput, JsonShapes) {
  ExpectJsonRefused("B_empty_two_inputs.json", ":1:34", "B", "B is empty, but input_names lists 2 inputs");
  ExpectJsonRefused("B_flat_list.json", ":1:57", "B", "row 1 is not a list of numbers");
  ExpectJsonRefused("names_not_strings.json", ":1:18", "state_names", "name 1 is not a string");
  const CliRun r = Cli("eig --json " + Data("scalar_root.json"));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find(Data("scalar_root.json") + ":1:1: error: a state-space JSON file is an object"),
            std::string::npos) << r.output;
}

TEST(StateSpaceBadInput, JsonRaggedAndNonNumericEntries) {
  const std::string ragged = test::ScratchPath("ragged.json");
  WriteBytes(ragged, "{\"A\": [[0, 1],\n [-4]], \"B\": [[0], [1]]}");
  ExpectRefused("--json", ragged, ragged + ":2:2", "A", "row 2 has 1 numbers, row 1 has 2");
  const std::string text = test::ScratchPath("text_entry.json");
  WriteBytes(text, "{\"A\": [[0, 1], [-4, \"x\"]], \"B\": [[0], [1]]}");
  ExpectRefused("--json", text, text + ":1:21", "A", "entry (2, 2) is not a number");
  const std::string d_empty = test::ScratchPath("d_empty.json");
  WriteBytes(d_empty, "{\"A\": [[-1]], \"B\": [[1]], \"C\": [[1]], \"D\": []}");
  ExpectRefused("--json", d_empty, d_empty + ":1:44", "D", "D is empty: it must be 1 x 1");
}

// --- text (--ss) ----------------------------------------------------------------------------

TEST(StateSpaceBadInput, EmptyDTextFile) {
  // emptyD_D.txt is empty while C is 3 x 2 and B 2 x 2: not silently a D of garbage
  ExpectRefused("--ss", Data("emptyD"), Data("emptyD_D.txt"), "D", "D is empty: it must be 3 x 2");
}

}  // namespace
}  // namespace flexdyn::io
