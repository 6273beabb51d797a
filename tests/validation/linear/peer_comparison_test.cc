// Peer comparison of the linear analysis against Octave's control package (octave-control 3.4.0,
// SLICOT inside) and SciPy 1.10.1, on the committed systems of tests/validation/linear/data/.
// References: tests/validation/peer/octave/*.txt and tests/validation/peer/scipy/*.txt, made by
// the committed scripts octave_reference.m and scipy_reference.py in tests/validation/peer/.
// Agreement is required to 1e-9 (relative) where the peer is right; where a peer is wrong the
// test asserts that it is (so a peer fix or a regression of ours shows up) and says why.

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "core/io/state_space_file.h"
#include "core/linear/balance.h"
#include "core/linear/frequency_response.h"
#include "core/linear/margins.h"
#include "core/linear/time_response.h"
#include "core/linear/transfer_function.h"
#include "core/linear/zeros.h"
#include "test_paths.h"
#include "unit/linear/linear_test_util.h"

namespace flexdyn::linear {
namespace {

using test::cd;

Eigen::MatrixXd ReadTable(const std::string& path) {
  std::ifstream f(path);
  EXPECT_TRUE(f.good()) << "missing peer file " << path;
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(f, line)) {
    std::istringstream s(line);
    std::vector<double> r;
    std::string token;
    while (s >> token) r.push_back(std::strtod(token.c_str(), nullptr));  // also Inf, NaN
    if (!r.empty()) rows.push_back(r);
  }
  Eigen::MatrixXd M(static_cast<Eigen::Index>(rows.size()), rows.empty() ? 0 : static_cast<Eigen::Index>(rows[0].size()));
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = 0; j < rows[i].size(); ++j) M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = rows[i][j];
  return M;
}

Eigen::VectorXcd ReadRoots(const std::string& path) {
  const Eigen::MatrixXd M = ReadTable(path);
  Eigen::VectorXcd v(M.rows());
  for (Eigen::Index i = 0; i < M.rows(); ++i) v(i) = cd(M(i, 0), M(i, 1));
  return v;
}

std::string Peer(const std::string& tool, const std::string& label, const std::string& what) {
  return test::SourcePath("tests/validation/peer/" + tool + "/" + label + "_" + what + ".txt");
}

StateSpace Load(const std::string& prefix) {
  StateSpace sys;
  Diagnostics d;
  EXPECT_TRUE(io::ReadStateSpaceText(test::SourcePath("tests/validation/linear/data/" + prefix), &sys, &d))
      << d.FormatAll();
  return sys;
}

struct Channel {
  std::string label, prefix;
  int input, output;
};

const std::vector<Channel> kChannels = {
    {"two_mass_F1_x1", "two_mass", 0, 2},        {"two_mass_F1_x1dot", "two_mass", 0, 0},
    {"two_mass_F2_x1", "two_mass", 1, 2},        {"flex_colloc_angle", "flex_colloc", 0, 0},
    {"flex_noncolloc_angle", "flex_noncolloc", 0, 0}, {"flex_colloc_loop", "flex_colloc_loop", 0, 0},
    {"flex_noncolloc_loop", "flex_noncolloc_loop", 0, 0}, {"chain40_x1", "chain40", 0, 0},
    {"chain40_v1", "chain40", 0, 1},             {"chain40_x20", "chain40", 0, 2},
    {"random8_u1_y1", "random8", 0, 0},          {"random8_u2_y2", "random8", 1, 1},
};

// Root sets agree to 1e-9 relative, except roots within 1e-6 of the origin: there the peers'
// unbalanced QR splits a rigid-body Jordan pair to +-1e-8 and only |root| < 1e-6 is required
// (ours are exactly zero when the structure isolates them, see eigen_analysis_test).
void ExpectSameRoots(const Eigen::VectorXcd& ours, const Eigen::VectorXcd& peer, const std::string& what) {
  ASSERT_EQ(ours.size(), peer.size()) << what;
  std::vector<bool> used(static_cast<size_t>(ours.size()), false);
  for (Eigen::Index i = 0; i < peer.size(); ++i) {
    double best = 1e300;
    Eigen::Index bj = 0;
    for (Eigen::Index j = 0; j < ours.size(); ++j) {
      if (!used[static_cast<size_t>(j)] && std::abs(ours(j) - peer(i)) < best) {
        best = std::abs(ours(j) - peer(i));
        bj = j;
      }
    }
    used[static_cast<size_t>(bj)] = true;
    if (std::abs(peer(i)) < 1e-6) {
      EXPECT_LT(std::abs(ours(bj)), 1e-6) << what << " near-origin root " << peer(i);
    } else {
      EXPECT_LT(best, 1e-9 * std::max(1.0, std::abs(peer(i)))) << what << " root " << peer(i) << " ours " << ours(bj);
    }
  }
}

TEST(PeerOctave, PolesZerosGainsAgree) {
  for (const Channel& c : kChannels) {
    const StateSpace siso = SelectChannel(Load(c.prefix), c.input, c.output);
    const TransferFunction tf = CalcTransferFunction(siso);
    ExpectSameRoots(tf.poles, ReadRoots(Peer("octave", c.label, "poles")), c.label + " poles");
    if (c.label == "chain40_x20") {
      // Ill-posed: x20/F1 of a chain with parallel dashpots has the numerator (c s + k)^19, a
      // 19-fold zero at -k/c = -5000 (relative degree 21, k_R = (c/m)^19 = 5.2e-33). Round-off
      // of 1e-16 moves a 19-fold root by 5000 * 1e-16^(1/19) ~ 700 and the leading coefficient is
      // below the noise level: no algorithm in double precision determines these zeros (Octave
      // returns 5, we return 4, SciPy 39). Only the response is compared (below).
      continue;
    }
    ExpectSameRoots(tf.zeros, ReadRoots(Peer("octave", c.label, "zeros")), c.label + " zeros");
    const double k = ReadTable(Peer("octave", c.label, "gain"))(0, 0);
    EXPECT_NEAR(tf.root_gain, k, 1e-9 * std::abs(k)) << c.label;
  }
}

TEST(PeerOctave, FrequencyResponseAgrees) {
  for (const Channel& c : kChannels) {
    const StateSpace siso = SelectChannel(Load(c.prefix), c.input, c.output);
    const Eigen::MatrixXd ref = ReadTable(Peer("octave", c.label, "freqresp"));
    std::vector<double> w(static_cast<size_t>(ref.rows()));
    for (Eigen::Index i = 0; i < ref.rows(); ++i) w[static_cast<size_t>(i)] = ref(i, 0);
    const FrequencyResponse fr = CalcFrequencyResponse(siso, w);
    // 1e-9 relative, plus an absolute floor of 1e-15 max|G|: below that both evaluations are
    // round-off (chain40_x20 falls to 1e-50 above 35 rad/s, 1e-48 of its low-frequency value).
    double gmax = 0.0;
    for (Eigen::Index i = 0; i < ref.rows(); ++i) gmax = std::max(gmax, std::abs(cd(ref(i, 1), ref(i, 2))));
    for (Eigen::Index i = 0; i < ref.rows(); ++i) {
      const cd peer(ref(i, 1), ref(i, 2));
      EXPECT_LT(std::abs(fr.response[static_cast<size_t>(i)] - peer), 1e-9 * std::abs(peer) + 1e-15 * gmax)
          << c.label << " w = " << w[static_cast<size_t>(i)];
    }
  }
}

TEST(PeerOctave, StepAndImpulseResponsesAgree) {
  // Steps agree to 1e-9. Octave's impulse() discretizes by impulse invariance and is off by up to
  // 1.2e-5 relative (flex_noncolloc_angle: 0.0251570505 at t = 2.5 s where the closed form
  // t/J + phi_a phi_s e^(-zeta w t) sin(w_d t)/w_d = 0.0251573414); ours is held to 1e-9 against
  // SciPy's C expm(A t) b instead (PeerScipy.StepAndImpulseResponsesAgree) and Octave's impulse
  // only to 1e-4 (its worst case here, flex_colloc_loop, is 5.3e-5); on the 40-state chain it
  // diverges.
  for (const Channel& c : kChannels) {
    const StateSpace siso = SelectChannel(Load(c.prefix), c.input, c.output);
    for (const std::string what : {"step", "impulse"}) {
      const double tol = what == "step" ? 1e-9 : 1e-4;
      if (what == "impulse" && siso.D(0, 0) != 0.0) {
        // Octave's impulse() refuses D != 0 (impulse-invariant c2d: "Order numerator >= order
        // denominator", see *_impulse_error.txt); ours reports y = C x(t) for t > 0.
        std::ifstream err(Peer("octave", c.label, "impulse_error"));
        EXPECT_TRUE(err.good()) << c.label;
        continue;
      }
      const Eigen::MatrixXd ref = ReadTable(Peer("octave", c.label, what));
      if (what == "impulse" && c.prefix == "chain40") {
        // Octave's impulse() diverges on the 40-state chain (|y| reaches 4e43..4e51 by t = 10 s;
        // the true response is bounded by ~1 m/N s). Asserted, not compared.
        EXPECT_GT(ref.col(1).cwiseAbs().maxCoeff(), 1e10) << c.label;
        continue;
      }
      InputSignal sig;
      sig.kind = what == "step" ? InputSignal::Kind::kStep : InputSignal::Kind::kImpulse;
      TimeResponseOptions o;
      o.dt_s = 0.05;
      o.t_final_s = 10.0;
      const TimeResponse r = CalcTimeResponse(siso, {0}, sig, o);
      ASSERT_EQ(r.y.rows(), ref.rows()) << c.label;
      const double scale = std::max(ref.col(1).cwiseAbs().maxCoeff(), 1e-300);
      for (Eigen::Index i = 0; i < ref.rows(); ++i) {
        EXPECT_NEAR(r.y(i, 0), ref(i, 1), tol * scale) << c.label << " " << what << " t = " << ref(i, 0);
      }
    }
  }
}

TEST(PeerOctave, MultivariableZerosAgree) {
  for (const std::string name : {"two_mass", "random8"}) {
    const TransmissionZeros tz = CalcTransmissionZeros(Load(name));
    ExpectSameRoots(tz.zeros, ReadRoots(Peer("octave", name, "mimo_zeros")), name + " MIMO zeros");
  }
}

TEST(PeerOctave, MarginsAgreeWhereOctaveIsRightAndItsRigidBodyFailureIsDocumented) {
  // Octave's margin() reads crossings from the polynomial phase; for loops with a double
  // integrator it reports a phase crossover at w ~ 1e-28 with Gm ~ 3e-17 (the asymptote of
  // -180 deg at w -> 0), and it gives phase margins outside (-180, 180] (265.9 for -94.1 deg).
  for (const std::string label : {"flex_colloc_loop", "flex_noncolloc_loop", "random8_u1_y1"}) {
    const Channel c = *std::find_if(kChannels.begin(), kChannels.end(), [&](const Channel& x) { return x.label == label; });
    const Margins m = CalcMargins(SelectChannel(Load(c.prefix), c.input, c.output));
    const Eigen::MatrixXd ref = ReadTable(Peer("octave", label, "margin"));
    const double gm = ref(0, 0), pm = ref(0, 1), wg = ref(0, 2), wp = ref(0, 3);
    if (std::isfinite(pm)) {
      double d = std::fmod(m.phase_margin_deg - pm, 360.0);
      d = std::min(std::abs(d), 360.0 - std::abs(d));
      EXPECT_LT(d, 1e-9 * std::abs(pm)) << label << " PM ours " << m.phase_margin_deg << " octave " << pm;
      EXPECT_NEAR(m.w_phase_margin_rad_s, wp, 1e-9 * wp) << label;
    }
    if (wg < 1e-10) {
      // the rigid-body artefact: ours lists it as an asymptotic limit, not as a margin
      EXPECT_LT(gm, 1e-10) << label;
      ASSERT_FALSE(m.phase_crossovers.empty());
      EXPECT_TRUE(m.phase_crossovers.front().asymptotic);
      EXPECT_EQ(m.phase_crossovers.front().w_rad_s, 0.0);
    } else if (std::isfinite(gm)) {
      EXPECT_NEAR(m.gain_margin, gm, 1e-9 * gm) << label;
      EXPECT_NEAR(m.w_gain_margin_rad_s, wg, 1e-9 * wg) << label;
    }
  }
}

TEST(PeerScipy, PolynomialRouteFailsOnLargeLightlyDampedSystemsWhereOursAgreesWithOctave) {
  // scipy.signal.ss2zpk goes through polynomial coefficients (ss2tf, then roots). On the 40-state
  // chain its zeros are off by up to 0.2 rad/s on the 20 rad/s modes (|damping| 0.04) and for x1
  // it returns a zero at -4e13 with k = 2.4e-14 (true k = c b = 1, relative degree 2); ours agree
  // with Octave/SLICOT to 1e-9 there (PeerOctave.PolesZerosGainsAgree). On the small systems
  // SciPy is right to ~1e-14 and must agree to 1e-9.
  for (const Channel& c : kChannels) {
    const StateSpace siso = SelectChannel(Load(c.prefix), c.input, c.output);
    const TransferFunction tf = CalcTransferFunction(siso);
    const Eigen::VectorXcd peer = ReadRoots(Peer("scipy", c.label, "zeros"));
    const double k = ReadTable(Peer("scipy", c.label, "gain"))(0, 0);
    ExpectSameRoots(tf.poles, ReadRoots(Peer("scipy", c.label, "poles")), c.label + " scipy poles");
    if (c.prefix == "chain40") {
      if (c.label == "chain40_x20") continue;  // ill-posed, see PeerOctave.PolesZerosGainsAgree
      EXPECT_GT(test::RootSetDistance(tf.zeros, peer), 1e-5) << c.label << ": SciPy's zeros are expected to be wrong";
      EXPECT_NEAR(tf.root_gain, 1.0, 1e-12) << c.label;  // c b = 1 for x1 (c A b) and v1 (c b)
      if (c.label == "chain40_x1") {
        EXPECT_LT(k, 1e-10) << "SciPy's gain is expected to be wrong";
      }
      continue;
    }
    ExpectSameRoots(tf.zeros, peer, c.label + " scipy zeros");
    EXPECT_NEAR(tf.root_gain, k, 1e-9 * std::abs(k)) << c.label;
  }
}

TEST(PeerScipy, StepAndImpulseResponsesAgree) {
  // scipy.signal.lsim with first-order hold of a constant input, and C expm(A t) b: both exact.
  for (const Channel& c : kChannels) {
    const StateSpace siso = SelectChannel(Load(c.prefix), c.input, c.output);
    for (const std::string what : {"step", "impulse"}) {
      const Eigen::MatrixXd ref = ReadTable(Peer("scipy", c.label, what));
      InputSignal sig;
      sig.kind = what == "step" ? InputSignal::Kind::kStep : InputSignal::Kind::kImpulse;
      TimeResponseOptions o;
      o.dt_s = 0.05;
      o.t_final_s = 10.0;
      const TimeResponse r = CalcTimeResponse(siso, {0}, sig, o);
      const double scale = std::max(ref.col(1).cwiseAbs().maxCoeff(), 1e-300);
      for (Eigen::Index i = 0; i < ref.rows(); ++i) {
        EXPECT_NEAR(r.y(i, 0), ref(i, 1), 1e-9 * scale) << c.label << " " << what << " t = " << ref(i, 0);
      }
    }
  }
}

}  // namespace
}  // namespace flexdyn::linear
