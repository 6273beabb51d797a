// End-to-end tests of the flexdyn-cli linear commands on committed files. References: the
// closed-form values of the systems (stated per test), exact file round trips, and the error
// contract (non-zero exit with a message naming the problem).

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/io/state_space_file.h"
#include "test_paths.h"
#include "unit/linear/linear_test_util.h"

namespace flexdyn::test {
namespace {

std::string Data(const std::string& name) { return SourcePath("tests/validation/linear/data/" + name); }

std::vector<std::vector<double>> ReadCsv(const std::string& text, std::string* header) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, *header);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> r;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) r.push_back(std::strtod(cell.c_str(), nullptr));
    rows.push_back(r);
  }
  return rows;
}

TEST(CliLinear, LinearizeWritesMatAndJsonThatReadBackExactly) {
  const std::string mat = ScratchPath("cli_two_mass.mat");
  std::string out;
  ASSERT_EQ(RunCli("linearize --ss " + Data("two_mass") + " --out " + mat, &out), 0) << out;
  linear::StateSpace a, b;
  Diagnostics d;
  ASSERT_TRUE(io::ReadStateSpaceText(Data("two_mass"), &a, &d));
  ASSERT_TRUE(io::ReadStateSpaceMat(mat, &b, &d)) << d.FormatAll();
  EXPECT_EQ(a.A, b.A);
  EXPECT_EQ(a.B, b.B);
  EXPECT_EQ(b.state_names, a.state_names);
  EXPECT_EQ(b.input_names, (std::vector<std::string>{"F1", "F2"}));
  const std::string json = ScratchPath("cli_two_mass.json");
  ASSERT_EQ(RunCli("linearize --mat " + mat + " --out " + json, &out), 0) << out;
  linear::StateSpace c;
  ASSERT_TRUE(io::ReadStateSpaceJson(json, &c, &d)) << d.FormatAll();
  EXPECT_EQ(c.A, a.A);
  EXPECT_EQ(c.output_names, a.output_names);
  // and the JSON is accepted as a model
  ASSERT_EQ(RunCli("tf --json " + json + " --input F2 --output x2", &out), 0) << out;
  EXPECT_NEAR(YAML::Load(out)["root_gain"].as<double>(), 1.0, 1e-15);  // 1/m2
}

TEST(CliLinear, FreqrespCsvOnUserGridAndAutomaticGrid) {
  // flex_colloc angle/torque at w = 1: G = 1/(J s^2) + pa ps/(s^2 + 2 zeta w s + w^2)
  const std::string wfile = ScratchPath("w.txt");
  std::ofstream(wfile) << "1.0\n0.1\n";
  std::string out;
  ASSERT_EQ(RunCli("freqresp --ss " + Data("flex_colloc") + " --output angle_s --w " + wfile, &out), 0) << out;
  std::string header;
  const auto rows = ReadCsv(out, &header);
  EXPECT_EQ(header, "w_rad_s,re,im,mag_dB,phase_deg");
  ASSERT_EQ(rows.size(), 2u);
  const cd s(0, 1.0);
  const cd G = 1.0 / (100.0 * s * s) + 0.08 * 0.08 / (s * s + 2 * 0.002 * 2.5 * s + 6.25);
  EXPECT_NEAR(rows[0][1], G.real(), 1e-15);
  EXPECT_NEAR(rows[0][2], G.imag(), 1e-15);
  EXPECT_NEAR(rows[0][3], 20 * std::log10(std::abs(G)), 1e-12);
  // below the collocated zero the phase stays near the double integrator's -180 (the branch)
  const double arg_deg = std::arg(G) * 180 / M_PI;
  EXPECT_NEAR(rows[0][4], arg_deg > 0 ? arg_deg - 360 : arg_deg, 1e-10);
  // automatic grid with --wmin/--wmax limits; --points gives exactly that many
  ASSERT_EQ(RunCli("freqresp --ss " + Data("flex_colloc") + " --output 1 --wmin 0.1 --wmax 10 --points 7", &out), 0);
  EXPECT_EQ(ReadCsv(out, &header).size(), 7u);
  ASSERT_EQ(RunCli("freqresp --ss " + Data("flex_colloc") + " --output 1 --wmin 0.1 --wmax 10", &out), 0);
  const auto autogrid = ReadCsv(out, &header);
  EXPECT_GT(autogrid.size(), 100u);
  EXPECT_GE(autogrid.front()[0], 0.1);
  EXPECT_LE(autogrid.back()[0], 10.0);
}

TEST(CliLinear, RlocusCsvAndInfo) {
  // flex_colloc_loop: 4 branches; at k = 1 the closed-loop poles are those of the PD loop
  const std::string kfile = ScratchPath("k.txt");
  std::ofstream(kfile) << "0\n1\n";
  const std::string info = ScratchPath("rl_info.json");
  std::string out;
  ASSERT_EQ(RunCli("rlocus --ss " + Data("flex_colloc_loop") + " --k " + kfile + " --info " + info, &out), 0) << out;
  std::string header;
  const auto rows = ReadCsv(out, &header);
  EXPECT_EQ(header, "k,branch,re,im");
  ASSERT_EQ(rows.size(), 8u);
  EXPECT_EQ(rows[0][0], 0.0);
  EXPECT_EQ(rows[0][2], 0.0);  // a rigid-body pole, exactly at the origin
  const YAML::Node j = YAML::LoadFile(info);
  EXPECT_EQ(j["relative_degree"].as<int>(), 1);  // (Kp + Kd s) G: one zero more than G
  // gain at a point on the real axis between the two rigid-body branch ends
  ASSERT_EQ(RunCli("rlocus --ss " + Data("flex_colloc_loop") + " --point -0.1 0", &out), 0) << out;
  EXPECT_NEAR(YAML::Load(out)["angle_error_deg"].as<double>(), 0.0, 1e-9);
}

TEST(CliLinear, RlocusPointAtTheOriginHasNoDampingRatio) {
  // zeta is undefined at s = 0 exactly: "nan" (the JSON writer's NaN), not -1, which reads as
  // "unstable"; eig leaves the same value empty in its CSV.
  std::string out;
  ASSERT_EQ(RunCli("rlocus --ss " + Data("flex_colloc_loop") + " --point 0 0", &out), 0) << out;
  const YAML::Node j = YAML::Load(out);
  EXPECT_EQ(j["wn_rad_s"].as<double>(), 0.0) << out;
  EXPECT_EQ(j["zeta"].as<std::string>(), "nan") << out;
  ASSERT_EQ(RunCli("rlocus --ss " + Data("flex_colloc_loop") + " --point -0.1 0", &out), 0) << out;
  EXPECT_NEAR(YAML::Load(out)["zeta"].as<double>(), 1.0, 1e-15) << out;
}

TEST(CliLinear, AtTimeIsCheckedLikeTheOtherTimeOptions) {
  // --at-time of every linear command: nan, inf, negative are errors naming the option, exit
  // status 2, before anything runs (a negative value used to be taken for "not given").
  const std::string model = SourcePath("samples/pendulum_chain.yaml");  // t_end 10 s
  std::string out;
  for (const char* command : {"eig", "linearize", "tf", "freqresp", "margins", "lsim", "rlocus"}) {
    for (const char* bad : {"nan", "inf", "-inf", "=-1", "=-1e-300", "'-2 min'", "1e999"}) {
      const std::string arg = bad[0] == '=' ? std::string("--at-time") + bad : std::string("--at-time ") + bad;
      EXPECT_EQ(RunCli(std::string(command) + " " + model + " " + arg, &out), 2) << command << " " << arg << ": " << out;
      EXPECT_NE(out.find("--at-time"), std::string::npos) << command << " " << arg << ": " << out;
    }
  }
  ASSERT_EQ(RunCli("tf " + model + " --at-time=-1 --input 1 --output 1", &out), 2) << out;
  EXPECT_NE(out.find("flexdyn-cli: error: --at-time: the value must not be negative, got -1"), std::string::npos)
      << out;
  // 0 is the initial state; units are read; within t_end there is no warning.
  ASSERT_EQ(RunCli("eig " + model + " --at-time 0", &out), 0) << out;
  std::string at_start;
  ASSERT_EQ(RunCli("eig " + model, &at_start), 0) << at_start;
  EXPECT_EQ(out, at_start);
  ASSERT_EQ(RunCli("eig " + model + " --at-time '500 ms'", &out), 0) << out;
  EXPECT_EQ(out.find("warning"), std::string::npos) << out;
  // Past t_end the run continues to T (it ends at T whatever t_end is): a result and a warning.
  std::string past;
  ASSERT_EQ(RunCli("eig " + model + " --at-time 10.5", &past), 0) << past;
  EXPECT_NE(past.find("warning: --at-time 10.5 s is past the model's t_end = 10 s"), std::string::npos) << past;
  EXPECT_NE(past.find("re,im,wn_rad_s"), std::string::npos) << past;
}

TEST(CliLinear, LsimStepMatchesClosedForm) {
  // flex_colloc step in torque: angle = t^2/(2J) + pa ps (1 - e^(-zeta w t)(cos + ...))/w^2 ~;
  // checked at t = 0 and against the rigid-body part, which dominates at t = 2 s.
  std::string out;
  ASSERT_EQ(RunCli("lsim --ss " + Data("flex_colloc") + " --input-signal step --t-final 2 --dt 0.5", &out), 0) << out;
  std::string header;
  const auto rows = ReadCsv(out, &header);
  EXPECT_EQ(header, "t_s,torque,angle_s,rate_s");
  ASSERT_EQ(rows.size(), 5u);
  const double t = 2.0, J = 100, w = 2.5, z = 0.002, p2 = 0.0064;
  const double wd = w * std::sqrt(1 - z * z);
  const double flex = p2 / (w * w) * (1 - std::exp(-z * w * t) * (std::cos(wd * t) + z / std::sqrt(1 - z * z) * std::sin(wd * t)));
  EXPECT_NEAR(rows[4][2], t * t / (2 * J) + flex, 1e-14);
  EXPECT_EQ(rows[0][2], 0.0);
  // a tabulated input file with columns t,u; and the Adams option
  const std::string ufile = ScratchPath("u.txt");
  std::ofstream(ufile) << "0 1\n10 1\n";
  std::string out2;
  ASSERT_EQ(RunCli("lsim --ss " + Data("flex_colloc") + " --input-signal " + ufile + " --t-final 2 --dt 0.5", &out2), 0) << out2;
  EXPECT_NEAR(ReadCsv(out2, &header)[4][2], rows[4][2], 1e-14);
  ASSERT_EQ(RunCli("lsim --ss " + Data("flex_colloc") + " --t-final 2 --dt 0.01 --integrator adams", &out2), 0) << out2;
  EXPECT_NEAR(ReadCsv(out2, &header).back()[2], rows[4][2], 1e-9);
}

TEST(CliLinear, BadInputGivesNonZeroExitAndAMessage) {
  std::string out;
  EXPECT_NE(RunCli("eig --ss " + Data("no_such_model"), &out), 0);
  EXPECT_NE(out.find("cannot open the A matrix file"), std::string::npos) << out;
  EXPECT_NE(RunCli("tf --ss " + Data("two_mass") + " --input F3 --output x1", &out), 0);
  EXPECT_NE(out.find("unknown input 'F3'"), std::string::npos) << out;
  EXPECT_NE(out.find("F1 F2"), std::string::npos) << out;  // lists the valid names
  EXPECT_NE(RunCli("tf --ss " + Data("two_mass") + " --output x1", &out), 0);
  EXPECT_NE(out.find("choose one with --input"), std::string::npos) << out;
  EXPECT_NE(RunCli("eig --ss " + Data("two_mass") + " --mat x.mat", &out), 0);
  EXPECT_NE(out.find("exactly one model"), std::string::npos) << out;
  EXPECT_NE(RunCli("tf --ss " + Data("pd_closed_loop") + " --type III --input B --output B", &out), 0);
  EXPECT_NE(out.find("--type needs --partition"), std::string::npos) << out;
  EXPECT_NE(RunCli("eig " + Data("model.yaml"), &out), 0);
  EXPECT_NE(out.find("cannot open"), std::string::npos) << out;  // no such model file
  const std::string bad = ScratchPath("bad_A.txt");
  std::ofstream(bad) << "1 2\n3\n";
  std::ofstream(ScratchPath("bad_B.txt")) << "1\n1\n";
  EXPECT_NE(RunCli("eig --ss " + ScratchPath("bad"), &out), 0);
  EXPECT_NE(out.find("bad_A.txt:2:1: error: row has 1 numbers"), std::string::npos) << out;
}

}  // namespace
}  // namespace flexdyn::test
