// Bode phase convention against Octave's bode (octave-control 3.4.0): the committed references
// tests/validation/peer/octave/bode_*_bode.txt were made by tests/validation/peer/bode_phase_reference.m
// from the systems in tests/validation/linear/data/bode_*. Octave's phase is unwrap(arg(H)) on a
// dense grid (1000 points a decade), so it starts at the principal value of its first sample and
// follows the response continuously; ours comes from the Bode-form factors (CalcBodePhase) and
// starts at arg(k_B) - 90 N deg. Where the two rules pick the same branch the phases must agree
// to 1e-6 deg with no re-wrapping; where they do not, the test asserts the exact 360-degree
// offset and says why.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/io/state_space_file.h"
#include "core/linear/frequency_response.h"
#include "core/linear/transfer_function.h"
#include "test_paths.h"

namespace flexdyn::linear {
namespace {

Eigen::MatrixXd ReadTable(const std::string& path) {
  std::ifstream f(path);
  EXPECT_TRUE(f.good()) << "missing peer file " << path;
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::vector<double> r;
    std::string token;
    while (s >> token) r.push_back(std::strtod(token.c_str(), nullptr));
    if (!r.empty()) rows.push_back(r);
  }
  Eigen::MatrixXd M(static_cast<Eigen::Index>(rows.size()), rows.empty() ? 0 : static_cast<Eigen::Index>(rows[0].size()));
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = 0; j < rows[i].size(); ++j) M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = rows[i][j];
  return M;
}

StateSpace Load(const std::string& prefix) {
  StateSpace sys;
  Diagnostics d;
  EXPECT_TRUE(io::ReadStateSpaceText(test::SourcePath("tests/validation/linear/data/" + prefix), &sys, &d))
      << d.FormatAll();
  return sys;
}

struct Case {
  std::string label;
  int n_int;             // net integrators N
  double phase0_deg;     // arg(k_B) - 90 N
  double octave_offset;  // Octave - ours, deg (0: same branch)
  double w_from = 0.0;   // the offset applies from this frequency on (0: everywhere)
  double floor = 0.0;    // absolute error of our |G| relative to max|G| (see below)
};

// Octave's offsets:
// * bode_int2_lag 1/(s^2 (s + 1)) and bode_nmp40_rigid (N = 2, phase just below -180 at the first
//   sample): arg() of the first sample is its principal value, +179.94 / +179.91 deg, where the
//   (-180, 180] - 90 N rule gives -180.06 / -180.09: +360 everywhere.
// * bode_undamped 1/((s^2 + 1.234^2)(s + 1)): Octave's H has an exactly real sign change at the
//   undamped pair, arg() lands on the principal value, and unwrap leaves the 180-degree step as it
//   finds it (it only corrects steps of more than 180): the phase rises by 180. Ours is the limit
//   of light damping (falls by 180), which is what Octave shows for bode_light (zeta = 1e-4, the
//   same pair): +360 above 1.234 rad/s.
const std::vector<Case> kCases = {
    {"bode_nmp3", 0, 0.0, 0.0},          {"bode_integrator", 1, -90.0, 0.0},
    {"bode_int2_lead", 2, -180.0, 0.0},  {"bode_int2_lag", 2, -180.0, 360.0},
    {"bode_negative_dc", 0, 180.0, 0.0}, {"bode_undamped", 0, 0.0, 360.0, 1.234},
    {"bode_light", 0, 0.0, 0.0},         {"bode_nmp40", 0, 0.0, 0.0, 0.0, 1e-13},
    {"bode_nmp40_rigid", 2, -180.0, 360.0, 0.0, 1e-13},
};

TEST(BodePhasePeerOctave, SameBranchAsOctaveBodeOrADocumentedOffset) {
  for (const Case& c : kCases) {
    const StateSpace siso = SelectChannel(Load(c.label), 0, 0);
    const TransferFunction tf = CalcTransferFunction(siso);
    EXPECT_EQ(tf.num_origin_poles - tf.num_origin_zeros, c.n_int) << c.label;
    EXPECT_EQ(CalcBodePhase(tf, 0.0) * 180 / M_PI, c.phase0_deg) << c.label;
    const Eigen::MatrixXd ref = ReadTable(test::SourcePath("tests/validation/peer/octave/" + c.label + "_bode.txt"));
    ASSERT_EQ(ref.rows(), 301) << c.label;
    std::vector<double> w(static_cast<size_t>(ref.rows()));
    for (Eigen::Index i = 0; i < ref.rows(); ++i) w[static_cast<size_t>(i)] = ref(i, 0);
    const FrequencyResponse fr = CalcFrequencyResponse(siso, w);
    // the first sample (w = 1e-3) lies in (-180, 180] - 90 N, near arg(k_B) - 90 N
    EXPECT_GT(fr.phase_deg[0] + 90.0 * c.n_int, -180.0) << c.label;
    EXPECT_LE(fr.phase_deg[0] + 90.0 * c.n_int, 180.0) << c.label;
    EXPECT_NEAR(fr.phase_deg[0], c.phase0_deg, 0.5) << c.label;
    // 1e-6 deg. On the 40-state plants the tolerance widens where |G| is far below its peak: there
    // the Hessenberg evaluation carries an absolute error of up to 1e-13 max|G| (3e-14 measured on
    // bode_nmp40 at -136 dB, where a dense LU solve and Octave agree with the product of the 20
    // sections to 1e-15 relative), i.e. a phase error of 1e-13 max|G|/|G| rad; samples where that
    // exceeds 1 deg (|G| < 6e-12 max|G|, above ~45 rad/s) are round-off and are skipped.
    double gmax_dB = -std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < ref.rows(); ++i) gmax_dB = std::max(gmax_dB, ref(i, 1));
    int compared = 0;
    for (Eigen::Index i = 0; i < ref.rows(); ++i) {
      const size_t k = static_cast<size_t>(i);
      const double floor_rad = c.floor * std::pow(10.0, (gmax_dB - ref(i, 1)) / 20.0);
      if (floor_rad * 180 / M_PI > 1.0) continue;
      ++compared;
      const double offset = w[k] >= c.w_from ? c.octave_offset : 0.0;
      EXPECT_NEAR(fr.phase_deg[k] + offset, ref(i, 2), 1e-6 + floor_rad * 180 / M_PI) << c.label << " w = " << w[k];
      EXPECT_NEAR(fr.mag_dB[k], ref(i, 1), 8.7 * (1e-9 + floor_rad)) << c.label << " w = " << w[k];
    }
    EXPECT_GE(compared, c.floor > 0.0 ? 200 : 301) << c.label;
  }
}

TEST(BodePhasePeerOctave, TheTwelvePeerChannelsOnOctavesCoarseGrid) {
  // The *_bode.txt files of octave_reference.m (81 points, logspace(-2, 2)): equal with no
  // re-wrapping on 9 channels; +360 on Octave's side for two_mass F2/x1 and flex_noncolloc angle
  // (N = 2, the first sample just above -180, so its principal value is +180-); chain40 x20/F1 the
  // same +360 up to 10 rad/s, above which 81 points cannot follow its lightly damped modes (Octave's
  // unwrap skips whole turns, then |G| falls below 1e-15 of its peak into round-off).
  struct Channel {
    std::string label, prefix;
    int input, output;
    double offset, w_max;
  };
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<Channel> channels = {
      {"two_mass_F1_x1", "two_mass", 0, 2, 0.0, inf},
      {"two_mass_F1_x1dot", "two_mass", 0, 0, 0.0, inf},
      {"two_mass_F2_x1", "two_mass", 1, 2, 360.0, inf},
      {"flex_colloc_angle", "flex_colloc", 0, 0, 0.0, inf},
      {"flex_noncolloc_angle", "flex_noncolloc", 0, 0, 360.0, inf},
      {"flex_colloc_loop", "flex_colloc_loop", 0, 0, 0.0, inf},
      {"flex_noncolloc_loop", "flex_noncolloc_loop", 0, 0, 0.0, inf},
      {"chain40_x1", "chain40", 0, 0, 0.0, inf},
      {"chain40_v1", "chain40", 0, 1, 0.0, inf},
      {"chain40_x20", "chain40", 0, 2, 360.0, 10.0},
      {"random8_u1_y1", "random8", 0, 0, 0.0, inf},
      {"random8_u2_y2", "random8", 1, 1, 0.0, inf},
  };
  for (const Channel& c : channels) {
    const StateSpace siso = SelectChannel(Load(c.prefix), c.input, c.output);
    const Eigen::MatrixXd ref = ReadTable(test::SourcePath("tests/validation/peer/octave/" + c.label + "_bode.txt"));
    ASSERT_EQ(ref.rows(), 81) << c.label;
    std::vector<double> w;
    for (Eigen::Index i = 0; i < ref.rows() && ref(i, 0) <= c.w_max * (1 + 1e-12); ++i) w.push_back(ref(i, 0));
    const FrequencyResponse fr = CalcFrequencyResponse(siso, w);
    for (size_t k = 0; k < w.size(); ++k) {
      EXPECT_NEAR(fr.phase_deg[k] + c.offset, ref(static_cast<Eigen::Index>(k), 2), 1e-6) << c.label << " w = " << w[k];
    }
  }
}

TEST(BodePhaseCli, FreqrespPrintsTheBodeBranch) {
  // flexdyn-cli freqresp on (s - 1)(s - 2)/(s + 1)^3: -(4 atan(w) + atan(w/2)) deg, -0.2578 at
  // w = 1e-3 (the factor branch printed +359.74 before); and -1/(s + 1) at 180 - atan(w).
  const std::string wfile = test::ScratchPath("bode_phase_w.txt");
  std::ofstream(wfile) << "0.001\n0.01\n1\n1000\n";
  for (const std::string label : {"bode_nmp3", "bode_negative_dc"}) {
    std::string out;
    ASSERT_EQ(test::RunCli("freqresp --ss " + test::SourcePath("tests/validation/linear/data/" + label) +
                               " --w " + wfile, &out), 0) << out;
    std::istringstream csv(out);
    std::string line;
    std::getline(csv, line);
    EXPECT_EQ(line, "w_rad_s,re,im,mag_dB,phase_deg");
    int rows = 0;
    while (std::getline(csv, line)) {
      double w = 0, re = 0, im = 0, mag = 0, phase = 0;
      ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf", &w, &re, &im, &mag, &phase), 5) << line;
      const double ref = label == "bode_nmp3" ? -(4 * std::atan(w) + std::atan(w / 2)) : M_PI - std::atan(w);
      EXPECT_NEAR(phase, ref * 180 / M_PI, 1e-9) << label << " " << line;
      ++rows;
    }
    EXPECT_EQ(rows, 4) << label;
  }
}

}  // namespace
}  // namespace flexdyn::linear
