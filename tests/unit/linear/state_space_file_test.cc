// Tests core/io/state_space_file.cc (kept with the linear tests, which own it). References: exact
// round trips (write, read back, compare bit for bit), hand-built MAT-file bytes in the layout of
// the MATLAB "MAT-File Format" document (small data elements, int8-stored doubles, big-endian
// files, cell arrays of names), and the diagnostics for broken input.

#include "core/io/state_space_file.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "test_paths.h"
#include "unit/linear/linear_test_util.h"

namespace flexdyn::io {
namespace {

void WriteFile(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

linear::StateSpace Sample() {
  linear::StateSpace sys = test::MakeRandomSystem(3, 2, 1, 17);
  sys.A(0, 0) = 1.0 / 3.0;  // needs all 17 digits
  sys.state_names = {"theta", "omega", "eta_1"};
  sys.input_names = {"torque", "force"};
  sys.output_names = {"angle"};
  return sys;
}

void ExpectSame(const linear::StateSpace& a, const linear::StateSpace& b) {
  EXPECT_EQ(a.A, b.A);
  EXPECT_EQ(a.B, b.B);
  EXPECT_EQ(a.C, b.C);
  EXPECT_EQ(a.D, b.D);
  EXPECT_EQ(a.state_names, b.state_names);
  EXPECT_EQ(a.input_names, b.input_names);
  EXPECT_EQ(a.output_names, b.output_names);
}

TEST(StateSpaceFile, TextRoundTripIsExact) {
  const std::string prefix = test::ScratchPath("ssf_text");
  WriteStateSpaceText(prefix, Sample());
  linear::StateSpace back;
  Diagnostics d;
  ASSERT_TRUE(ReadStateSpaceText(prefix, &back, &d)) << d.FormatAll();
  ExpectSame(Sample(), back);
}

TEST(StateSpaceFile, TextDefaultsAndErrors) {
  const std::string prefix = test::ScratchPath("ssf_min");
  WriteFile(prefix + "_A.txt", "% comment\n-1, 0\n0 -2  # trailing\n");
  WriteFile(prefix + "_B.txt", "1\n1\n");
  std::remove((prefix + "_C.txt").c_str());
  std::remove((prefix + "_D.txt").c_str());
  linear::StateSpace sys;
  Diagnostics d;
  ASSERT_TRUE(ReadStateSpaceText(prefix, &sys, &d)) << d.FormatAll();
  EXPECT_EQ(sys.C, Eigen::MatrixXd::Identity(2, 2));  // missing C: all states are outputs
  EXPECT_EQ(sys.D, Eigen::MatrixXd::Zero(2, 1));
  EXPECT_EQ(sys.output_names, (std::vector<std::string>{"y1", "y2"}));
  // ragged row and a bad number, with file:line:col
  WriteFile(prefix + "_A.txt", "-1 0\n0 x\n1\n");
  Diagnostics bad;
  EXPECT_FALSE(ReadStateSpaceText(prefix, &sys, &bad));
  const std::string all = bad.FormatAll();
  EXPECT_NE(all.find("ssf_min_A.txt:2:3: error: 'x' is not a finite number"), std::string::npos) << all;
  EXPECT_NE(all.find(":3:1: error: row has 1 numbers"), std::string::npos) << all;
  // dimension mismatch
  WriteFile(prefix + "_A.txt", "-1 0\n0 -2\n");
  WriteFile(prefix + "_B.txt", "1\n1\n1\n");
  Diagnostics dim;
  EXPECT_FALSE(ReadStateSpaceText(prefix, &sys, &dim));
  EXPECT_NE(dim.FormatAll().find("B must have 2 rows"), std::string::npos) << dim.FormatAll();
  // missing A
  Diagnostics none;
  EXPECT_FALSE(ReadStateSpaceText(test::ScratchPath("no_such_model"), &sys, &none));
  EXPECT_NE(none.FormatAll().find("cannot open the A matrix file"), std::string::npos);
}

TEST(StateSpaceFile, MatRoundTripIsExact) {
  const std::string path = test::ScratchPath("ssf.mat");
  WriteStateSpaceMat(path, Sample(), {{"x0", Eigen::MatrixXd::Constant(3, 1, 0.25)}});
  linear::StateSpace back;
  Diagnostics d;
  ASSERT_TRUE(ReadStateSpaceMat(path, &back, &d)) << d.FormatAll();
  ExpectSame(Sample(), back);
  std::map<std::string, MatVariable> vars;
  ASSERT_TRUE(ReadMatFile(path, &vars, &d));
  EXPECT_EQ(vars.at("x0").value, Eigen::MatrixXd::Constant(3, 1, 0.25));
}

// --- hand-built MAT-file elements (little or big endian) ---
struct Bytes {
  bool big = false;
  std::string s;
  void u32(uint32_t v) {
    for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>(big ? (v >> (24 - 8 * i)) & 0xFF : (v >> (8 * i)) & 0xFF));
  }
  void i8(int8_t v) { s.push_back(static_cast<char>(v)); }
  void pad() {
    while (s.size() % 8) s.push_back('\0');
  }
};

std::string Header(bool big) {
  std::string h = "MATLAB 5.0 MAT-file, hand-built for flexdyn tests";
  h.resize(116, ' ');
  h.append(8, '\0');
  if (big) {
    h += std::string("\x01\x00", 2) + "MI";
  } else {
    h += std::string("\x00\x01", 2) + "IM";
  }
  return h;
}

// matrix `name` (<= 4 chars, small-element name) whose data are int8 values
std::string Int8Matrix(bool big, const std::string& name, int rows, int cols, const std::vector<int8_t>& v) {
  Bytes body{big, ""};
  body.u32(6); body.u32(8); body.u32(6); body.u32(0);           // flags: double class
  body.u32(5); body.u32(8); body.u32(rows); body.u32(cols);     // dims
  body.u32((static_cast<uint32_t>(name.size()) << 16) | 1);     // small element name
  std::string nm = name;
  nm.resize(4, '\0');
  body.s += nm;
  body.u32(1); body.u32(static_cast<uint32_t>(v.size()));       // miINT8 data
  for (int8_t x : v) body.i8(x);
  body.pad();
  Bytes out{big, ""};
  out.u32(14);
  out.u32(static_cast<uint32_t>(body.s.size()));
  return out.s + body.s;
}

TEST(StateSpaceFile, ReadsIntegerStoredDoublesAndBigEndian) {
  for (bool big : {false, true}) {
    std::string file = Header(big);
    file += Int8Matrix(big, "A", 2, 2, {-1, 3, 0, -2});  // column-major: [-1 0; 3 -2]
    file += Int8Matrix(big, "B", 2, 1, {1, 0});
    file += Int8Matrix(big, "C", 1, 2, {0, 1});
    const std::string path = test::ScratchPath(big ? "hand_big.mat" : "hand_little.mat");
    WriteFile(path, file);
    linear::StateSpace sys;
    Diagnostics d;
    ASSERT_TRUE(ReadStateSpaceMat(path, &sys, &d)) << d.FormatAll();
    Eigen::MatrixXd A(2, 2);
    A << -1, 0, 3, -2;
    EXPECT_EQ(sys.A, A) << (big ? "big" : "little");
    EXPECT_EQ(sys.D, Eigen::MatrixXd::Zero(1, 1));
  }
}

TEST(StateSpaceFile, MatErrorsAreDiagnosed) {
  const std::string path = test::ScratchPath("compressed.mat");
  std::string file = Header(false);
  Bytes z{false, ""};
  z.u32(15);
  z.u32(4);
  z.s += "abcd";
  WriteFile(path, file + z.s);
  linear::StateSpace sys;
  Diagnostics d;
  EXPECT_FALSE(ReadStateSpaceMat(path, &sys, &d));
  EXPECT_NE(d.FormatAll().find("compressed"), std::string::npos) << d.FormatAll();
  WriteFile(path, "not a mat file");
  Diagnostics d2;
  EXPECT_FALSE(ReadStateSpaceMat(path, &sys, &d2));
  EXPECT_NE(d2.FormatAll().find("not a MAT-file"), std::string::npos) << d2.FormatAll();
  // A present but not B
  WriteFile(path, Header(false) + Int8Matrix(false, "A", 1, 1, {-1}));
  Diagnostics d3;
  EXPECT_FALSE(ReadStateSpaceMat(path, &sys, &d3));
  EXPECT_NE(d3.FormatAll().find("no variable 'B'"), std::string::npos);
}

TEST(StateSpaceFile, JsonRoundTrip) {
  std::ostringstream s;
  WriteStateSpaceJson(s, Sample());
  const std::string path = test::ScratchPath("ssf.json");
  WriteFile(path, s.str());
  linear::StateSpace back;
  Diagnostics d;
  ASSERT_TRUE(ReadStateSpaceJson(path, &back, &d)) << d.FormatAll();
  ExpectSame(Sample(), back);
  EXPECT_EQ(JsonNumber(std::numeric_limits<double>::infinity()), "\"inf\"");
  EXPECT_EQ(JsonString("a\"b"), "\"a\\\"b\"");
}

TEST(StateSpaceFile, PartitionFile) {
  const std::string path = test::ScratchPath("partition.yaml");
  WriteFile(path, "plant_states: [theta, 2, eta]\ncontroller_states: []\nsensor_outputs: [angle]\n");
  linear::PartitionSpec spec;
  Diagnostics d;
  ASSERT_TRUE(ReadPartitionFile(path, &spec, &d)) << d.FormatAll();
  EXPECT_EQ(spec.plant_states, (std::vector<std::string>{"theta", "2", "eta"}));
  EXPECT_EQ(spec.sensor_outputs, (std::vector<std::string>{"angle"}));
  WriteFile(path, "plant_states: [a]\nsensors: [b]\n");
  Diagnostics bad;
  EXPECT_FALSE(ReadPartitionFile(path, &spec, &bad));
  EXPECT_NE(bad.FormatAll().find("partition.yaml:2:1: error: sensors: unknown key"), std::string::npos)
      << bad.FormatAll();
}

}  // namespace
}  // namespace flexdyn::io
