// MAT-file interoperability with Octave, SciPy and MATLAB v7.3 writers (core/io/mat_file.h over
// matio). References, all made by the scripts beside the files in tests/validation/peer/
// (make_flexdyn_mat_files.sh, mat_interop.m, mat_interop.py) and committed:
//  * files written by Octave 7 (`save -v6`, `save -v7` compressed), SciPy (`savemat`, with and
//    without compression) and hdf5storage (MATLAB v7.3 / HDF5) with known contents;
//  * the eigenvalues of the 4-state peer system by Octave's eig() and numpy.linalg.eigvals, and
//    in closed form (proportional damping: lambda = -0.01 w^2 +- i w sqrt(1 - (0.01 w)^2) with
//    w^2 = 15 -+ sqrt(75));
//  * what Octave, SciPy and hdf5storage saw when they loaded files written by flexdyn-cli
//    (peer/{octave,scipy}/flexdyn_*_as_read.txt).
// The committed tests run only FlexDyn; the scripts say how to redo the peer side.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <unistd.h>

#include <fstream>
#include <iostream>
#include <sstream>

#include "core/integration/time_history.h"
#include "core/io/mat_file.h"
#include "core/io/results_csv.h"
#include "core/io/results_mat.h"
#include "core/io/state_space_file.h"
#include "test_paths.h"

namespace flexdyn::io {
namespace {

std::string Peer(const std::string& file) { return test::SourcePath("tests/validation/peer/" + file); }

std::string ReadText(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

void ExpectSmallSystem(const std::string& file) {
  linear::StateSpace sys;
  Diagnostics d;
  ASSERT_TRUE(ReadStateSpaceMat(Peer(file), &sys, &d)) << d.FormatAll();
  Eigen::MatrixXd A(2, 2);
  A << -1, 2, 0, -3;
  EXPECT_EQ(sys.A, A) << file;
  EXPECT_EQ(sys.B(1, 0), 0.5) << file;
  EXPECT_EQ(sys.C, Eigen::MatrixXd::Ones(1, 2)) << file;
  EXPECT_EQ(sys.D, Eigen::MatrixXd::Zero(1, 1)) << file;
  EXPECT_EQ(sys.state_names, (std::vector<std::string>{"first", "second"})) << file;  // cell / char
  EXPECT_EQ(sys.input_names, (std::vector<std::string>{"u"})) << file;
  EXPECT_EQ(sys.output_names, (std::vector<std::string>{"sum"})) << file;
}

TEST(MatInterop, ReadsOctaveSaveV6) { ExpectSmallSystem("octave_written.mat"); }
TEST(MatInterop, ReadsOctaveSaveV7Compressed) { ExpectSmallSystem("octave_written_v7.mat"); }
TEST(MatInterop, ReadsScipySavemat) { ExpectSmallSystem("scipy_written.mat"); }
TEST(MatInterop, ReadsScipySavematCompressed) { ExpectSmallSystem("scipy_written_compressed.mat"); }

TEST(MatInterop, FileFormatsAreWhatTheScriptsSay) {
  // guards against a regenerated file silently changing format (the tests above would then not
  // cover compressed or HDF5 reading any more)
  auto head = [](const std::string& file, size_t n) { return ReadText(Peer(file)).substr(0, n); };
  EXPECT_EQ(head("hdf5storage_peer_system_v73.mat", 19), "MATLAB 7.3 MAT-file");
  EXPECT_EQ(head("flexdyn_two_mass_v73.mat", 19), "MATLAB 7.3 MAT-file");
  const std::string v7 = ReadText(Peer("octave_written_v7.mat"));
  ASSERT_GT(v7.size(), 136u);
  EXPECT_EQ(static_cast<unsigned char>(v7[128]), 15u);  // miCOMPRESSED
  const std::string scipy = ReadText(Peer("scipy_written_compressed.mat"));
  ASSERT_GT(scipy.size(), 136u);
  EXPECT_EQ(static_cast<unsigned char>(scipy[128]), 15u);
  const std::string v6 = ReadText(Peer("octave_written.mat"));
  EXPECT_EQ(static_cast<unsigned char>(v6[128]), 14u);  // miMATRIX, uncompressed
}

// eigenvalues, sorted by imaginary then real part
std::vector<std::complex<double>> Sorted(std::vector<std::complex<double>> v) {
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) {
    return a.imag() != b.imag() ? a.imag() < b.imag() : a.real() < b.real();
  });
  return v;
}

std::vector<std::complex<double>> ReadEigReference(const std::string& file) {
  std::istringstream in(ReadText(Peer(file)));
  std::vector<std::complex<double>> out;
  double re, im;
  while (in >> re >> im) out.emplace_back(re, im);
  return Sorted(out);
}

// flexdyn-cli eig --mat FILE: re, im columns
std::vector<std::complex<double>> CliEigenvalues(const std::string& file, std::string* output) {
  const int status = test::RunCli("eig --mat " + Peer(file), output);
  EXPECT_EQ(status, 0) << *output;
  std::istringstream in(*output);
  std::string line;
  std::vector<std::complex<double>> out;
  while (std::getline(in, line)) {
    if (line.empty() || !(std::isdigit(static_cast<unsigned char>(line[0])) || line[0] == '-')) continue;
    std::stringstream s(line);
    std::string re, im;
    std::getline(s, re, ',');
    std::getline(s, im, ',');
    out.emplace_back(std::stod(re), std::stod(im));
  }
  return Sorted(out);
}

TEST(MatInterop, PeerSystemEigenvaluesMatchOctaveNumpyAndClosedForm) {
  std::vector<std::complex<double>> closed;
  for (double w2 : {15.0 - std::sqrt(75.0), 15.0 + std::sqrt(75.0)}) {
    const double w = std::sqrt(w2), zeta = 0.01 * w;
    for (double sign : {-1.0, 1.0}) closed.emplace_back(-zeta * w, sign * w * std::sqrt(1 - zeta * zeta));
  }
  closed = Sorted(closed);
  const std::vector<std::complex<double>> octave = ReadEigReference("octave/peer_system_eig.txt");
  const std::vector<std::complex<double>> numpy = ReadEigReference("scipy/peer_system_eig.txt");
  ASSERT_EQ(octave.size(), 4u);
  ASSERT_EQ(numpy.size(), 4u);
  struct Case {
    const char* file;
    const std::vector<std::complex<double>>* reference;
  };
  double worst = 0.0;
  for (const Case& c : {Case{"octave_peer_system_v7.mat", &octave},
                        Case{"scipy_peer_system_compressed.mat", &numpy},
                        Case{"hdf5storage_peer_system_v73.mat", &numpy}}) {
    std::string output;
    const std::vector<std::complex<double>> ours = CliEigenvalues(c.file, &output);
    ASSERT_EQ(ours.size(), 4u) << c.file << "\n" << output;
    for (size_t i = 0; i < 4; ++i) {
      // relative to |lambda|: eigensolvers agree to a few ulps of the largest entry of A (20)
      const double err_peer = std::abs(ours[i] - (*c.reference)[i]) / std::abs((*c.reference)[i]);
      const double err_closed = std::abs(ours[i] - closed[i]) / std::abs(closed[i]);
      worst = std::max({worst, err_peer, err_closed});
      EXPECT_LT(err_peer, 1e-13) << c.file << " eigenvalue " << i << ": " << ours[i] << " vs "
                                 << (*c.reference)[i];
      EXPECT_LT(err_closed, 1e-13) << c.file << " eigenvalue " << i;
    }
  }
  std::cout << "[ measured ] worst relative eigenvalue error vs Octave/numpy/closed form: " << worst << "\n";
}

TEST(MatInterop, PeerSystemClassesAndNamesConvert) {
  // C stored as int8 (Octave) / int32 (SciPy), D as logical / float32; names as char matrix or cells
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(2, 4);
  C(0, 0) = C(1, 1) = 1.0;
  for (const std::string file : {"octave_peer_system_v7.mat", "scipy_peer_system_compressed.mat",
                                 "hdf5storage_peer_system_v73.mat"}) {
    linear::StateSpace sys;
    Diagnostics d;
    ASSERT_TRUE(ReadStateSpaceMat(Peer(file), &sys, &d)) << d.FormatAll();
    EXPECT_EQ(sys.C, C) << file;
    EXPECT_EQ(sys.D, Eigen::MatrixXd::Zero(2, 1)) << file;
    EXPECT_EQ(sys.A(2, 0), -20.0) << file;  // -K11/m1
    EXPECT_EQ(sys.B(2, 0), 0.5) << file;
    EXPECT_EQ(sys.state_names, (std::vector<std::string>{"x1", "x2", "x1_dot", "x2_dot"})) << file;
    EXPECT_EQ(sys.input_names, (std::vector<std::string>{"F1"})) << file;
    EXPECT_EQ(sys.output_names, (std::vector<std::string>{"x1", "x2"})) << file;
  }
}

TEST(MatInterop, OctaveNestedCellIsRefusedWithTheVariableNamed) {
  std::string output;
  EXPECT_NE(test::RunCli("eig --mat " + Peer("octave_nested_cells_v7.mat"), &output), 0);
  EXPECT_NE(output.find("octave_nested_cells_v7.mat"), std::string::npos) << output;
  EXPECT_NE(output.find("variable 'A' nests cells"), std::string::npos) << output;
}

TEST(MatInterop, OctaveScipyAndHdf5ReadOurFiles) {
  // what the peers saw in flexdyn_two_mass.mat (Level 5) and flexdyn_two_mass_v73.mat (v7.3)
  for (const std::string seen_file :
       {"octave/flexdyn_two_mass_as_read.txt", "scipy/flexdyn_two_mass_as_read.txt",
        "octave/flexdyn_two_mass_v73_as_read.txt", "scipy/flexdyn_two_mass_v73_as_read.txt"}) {
    const std::string seen = ReadText(Peer(seen_file));
    EXPECT_NE(seen.find("state_names x1_dot,x2_dot,x1,x2"), std::string::npos) << seen_file << "\n" << seen;
    EXPECT_NE(seen.find("input_names F1,F2"), std::string::npos) << seen_file;
    EXPECT_NE(seen.find("output_names x1_dot,x2_dot,x1,x2"), std::string::npos) << seen_file;
    EXPECT_NE(seen.find("D s"), std::string::npos) << seen_file;
    EXPECT_NE(seen.find("4 2"), std::string::npos) << seen_file;  // D is 4 x 2
    EXPECT_NE(seen.find("-1.5"), std::string::npos) << seen_file;
    EXPECT_TRUE(seen.find("class A double") != std::string::npos ||
                seen.find("dtype A float64") != std::string::npos)
        << seen_file;  // class / dtype of A
  }
  // and the committed files are exactly what the CLI writes today
  linear::StateSpace text;
  Diagnostics d;
  ASSERT_TRUE(ReadStateSpaceText(test::SourcePath("tests/validation/linear/data/two_mass"), &text, &d));
  for (const std::string file : {"flexdyn_two_mass.mat", "flexdyn_two_mass_v73.mat"}) {
    linear::StateSpace committed, fresh;
    ASSERT_TRUE(ReadStateSpaceMat(Peer(file), &committed, &d)) << d.FormatAll();
    const std::string out = test::ScratchPath("fresh_" + file);
    std::string output;
    ASSERT_EQ(test::RunCli("linearize --ss " + test::SourcePath("tests/validation/linear/data/two_mass") +
                               " --out " + out + (file.find("v73") != std::string::npos ? " --mat-version 7.3" : ""),
                           &output),
              0)
        << output;
    ASSERT_TRUE(ReadStateSpaceMat(out, &fresh, &d)) << d.FormatAll();
    EXPECT_EQ(ReadText(out).substr(0, 19), file.find("v73") != std::string::npos ? "MATLAB 7.3 MAT-file"
                                                                                : "MATLAB 5.0 MAT-file");
    for (const linear::StateSpace* s : {&committed, &fresh}) {
      EXPECT_EQ(s->A, text.A) << file;
      EXPECT_EQ(s->B, text.B) << file;
      EXPECT_EQ(s->C, text.C) << file;
      EXPECT_EQ(s->D, text.D) << file;
      EXPECT_EQ(s->state_names, text.state_names) << file;
      EXPECT_EQ(s->output_names, text.output_names) << file;
    }
  }
}

linear::StateSpace Awkward() {
  // non-square B, empty-free but with values that need all 17 digits, and an extra matrix
  linear::StateSpace sys;
  sys.A = Eigen::MatrixXd::Random(5, 5);
  sys.B = Eigen::MatrixXd::Random(5, 3);
  sys.C = Eigen::MatrixXd::Random(2, 5);
  sys.D = Eigen::MatrixXd::Random(2, 3);
  sys.A(0, 0) = 1e-300;
  sys.A(1, 1) = -1.7976931348623157e308;
  sys.state_names = {"hinge.h1.theta1", "a", "bb", "ccc", "x"};
  sys.input_names = {"force.hinge.h1.theta1", "u2", "u3"};
  sys.output_names = {"sensor.tip.pos_y", "y2"};
  return sys;
}

TEST(MatInterop, WriteReadRoundTripIsExactInBothVersions) {
  for (MatVersion version : {MatVersion::kV5, MatVersion::kV73}) {
    const std::string path = test::ScratchPath(version == MatVersion::kV5 ? "rt_v5.mat" : "rt_v73.mat");
    const linear::StateSpace sys = Awkward();
    WriteStateSpaceMat(path, sys, {{"x0", Eigen::MatrixXd::Constant(5, 1, 0.1)}}, version);
    linear::StateSpace back;
    Diagnostics d;
    ASSERT_TRUE(ReadStateSpaceMat(path, &back, &d)) << d.FormatAll();
    EXPECT_EQ(back.A, sys.A);
    EXPECT_EQ(back.B, sys.B);
    EXPECT_EQ(back.C, sys.C);
    EXPECT_EQ(back.D, sys.D);
    EXPECT_EQ(back.state_names, sys.state_names);
    EXPECT_EQ(back.input_names, sys.input_names);
    EXPECT_EQ(back.output_names, sys.output_names);
    std::map<std::string, MatVariable> vars;
    ASSERT_TRUE(ReadMatFile(path, &vars, &d)) << d.FormatAll();
    EXPECT_EQ(vars.at("x0").value, Eigen::MatrixXd::Constant(5, 1, 0.1));
    // no temporary left beside it
    EXPECT_EQ(ReadText(path + ".tmp-" + std::to_string(::getpid())), "");
  }
}

TEST(MatInterop, SimulateOutMatEqualsTheCsv) {
  const std::string model = test::SourcePath("samples/rigid_tumbler.yaml");
  const std::string csv = test::ScratchPath("tumbler_results.csv");
  const std::string mat = test::ScratchPath("tumbler_results.mat");
  std::string output;
  ASSERT_EQ(test::RunCli("simulate " + model + " --t-end 1 --output-step 0.25 --out " + csv, &output), 0) << output;
  ASSERT_EQ(test::RunCli("simulate " + model + " --t-end 1 --output-step 0.25 --out " + mat, &output), 0) << output;
  EXPECT_EQ(ReadText(mat).substr(0, 19), "MATLAB 5.0 MAT-file");
  Diagnostics d;
  const std::optional<ResultsTable> table = ReadResultsCsv(csv, &d);
  ASSERT_TRUE(table) << d.FormatAll();
  std::map<std::string, MatVariable> vars;
  ASSERT_TRUE(ReadMatFile(mat, &vars, &d)) << d.FormatAll();
  ASSERT_EQ(vars.count("results"), 1u);
  const Eigen::MatrixXd& results = vars.at("results").value;
  ASSERT_EQ(results.rows(), table->num_rows());
  ASSERT_EQ(results.cols(), table->num_columns());
  ASSERT_EQ(results.rows(), 5);
  for (int c = 0; c < table->num_columns(); ++c)
    for (int r = 0; r < table->num_rows(); ++r)
      EXPECT_EQ(results(r, c), table->column(c)[r]) << table->names()[c] << " row " << r;  // 17 digits
  EXPECT_EQ(vars.at("columns").kind, MatVariable::Kind::kCell);
  EXPECT_EQ(vars.at("columns").strings, table->names());
  EXPECT_EQ(vars.at("column_names").kind, MatVariable::Kind::kChar);
  EXPECT_EQ(vars.at("column_names").strings, table->names());
  // what Octave and SciPy saw in the committed flexdyn_results.mat of the same run
  for (const std::string seen_file : {"octave/flexdyn_results_as_read.txt", "scipy/flexdyn_results_as_read.txt"}) {
    const std::string seen = ReadText(Peer(seen_file));
    std::string names;
    for (const std::string& n : table->names()) names += (names.empty() ? "" : ",") + n;
    EXPECT_NE(seen.find("columns " + names + "\n"), std::string::npos) << seen_file << "\n" << seen;
    EXPECT_NE(seen.find("column_names " + names + "\n"), std::string::npos) << seen_file;
    EXPECT_NE(seen.find("5 25"), std::string::npos) << seen_file;  // rows x columns
    // the last row, parsed back from the peer's text
    std::string last = seen.substr(seen.find("last row ") + 9);
    last = last.substr(0, last.find('\n'));
    for (char& ch : last)
      if (ch == '[' || ch == ']' || ch == ',') ch = ' ';
    std::istringstream in(last);
    std::vector<double> values;
    double v;
    while (in >> v) values.push_back(v);
    ASSERT_EQ(static_cast<int>(values.size()), table->num_columns()) << seen_file;
    for (int c = 0; c < table->num_columns(); ++c) {
      const double ours = table->column(c).back();
      EXPECT_NEAR(values[c], ours, 1e-12 * std::max(1.0, std::abs(ours))) << seen_file << " " << table->names()[c];
    }
  }
}

TEST(MatInterop, ResultsMatV73ReadsBack) {
  integration::TimeHistory history({"t", "hinge.h.theta1", "energy"});
  for (int i = 0; i < 7; ++i) history.AppendRow(Eigen::Vector3d(0.1 * i, std::sin(i), 1.0 / (i + 3)));
  for (MatVersion version : {MatVersion::kV5, MatVersion::kV73}) {
    const std::string path = test::ScratchPath(version == MatVersion::kV5 ? "hist_v5.mat" : "hist_v73.mat");
    std::string error;
    ASSERT_TRUE(WriteResultsMat(history, path, &error, version)) << error;
    std::map<std::string, MatVariable> vars;
    Diagnostics d;
    ASSERT_TRUE(ReadMatFile(path, &vars, &d)) << d.FormatAll();
    EXPECT_EQ(vars.at("results").value, history.Snapshot());
    EXPECT_EQ(vars.at("columns").strings, history.columns());
    EXPECT_EQ(vars.at("column_names").strings, history.columns());
  }
  // an unwritable path is an error naming it, and leaves nothing behind
  std::string error;
  EXPECT_FALSE(WriteResultsMat(history, "/proc/no/such/dir/r.mat", &error));
  EXPECT_NE(error.find("/proc/no/such/dir/r.mat"), std::string::npos) << error;
}

}  // namespace
}  // namespace flexdyn::io
