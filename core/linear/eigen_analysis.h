#pragma once
// System resonance properties (CR-144020 section III.B, eqs. III-18, III-19): eigenvalues of the
// state matrix with natural frequency, damping ratio and time constant, and eigenvectors mapped
// back to the named states (for mode tables and, later, mode animation in the GUI).

#include <Eigen/Core>
#include <complex>
#include <string>
#include <vector>

#include "core/linear/state_space.h"

namespace flexdyn::linear {

/// One eigenvalue lambda of A (1/s) with its derived quantities.
struct Mode {
  std::complex<double> eigenvalue;  ///< lambda = re + j im, rad/s
  double wn_rad_s = 0.0;            ///< natural frequency |lambda|, rad/s
  double freq_Hz = 0.0;             ///< wn / (2 pi), Hz
  /// Damping ratio zeta = -re / |lambda| = -cos(arg lambda); NaN for lambda = 0 exactly (a
  /// direction-less root has no damping ratio; MATLAB's damp gives -1 there).
  double zeta = 0.0;
  /// Time constant tau = -1 / re, s, of a decaying mode (re < 0); NaN for re >= 0 (neutral or
  /// growing modes have no decay time).
  double time_constant_s = 0.0;
  Eigen::VectorXcd eigenvector;     ///< (n) right eigenvector, unit 2-norm, largest entry real > 0
};

/// Component of a mode shape on one named state.
struct ModeComponent {
  int state = 0;                    ///< 0-based state index
  std::string state_name;
  std::complex<double> value;       ///< eigenvector entry
  double magnitude = 0.0;           ///< |value|
  double phase_deg = 0.0;           ///< arg(value), degrees in (-180, 180]
};

/// Derived quantities of one eigenvalue (no eigenvector).
Mode MakeMode(const std::complex<double>& eigenvalue);

/// All n modes of sys.A, sorted by (wn, re, im); eigenvectors when `with_vectors`.
/// Rigid-body poles that the state structure isolates (a zero column or row of A) are exactly 0.
std::vector<Mode> CalcModes(const StateSpace& sys, bool with_vectors = true);

/// The components of `mode` on the named states, largest magnitude first, those with magnitude
/// >= `relative_threshold` * max magnitude.
std::vector<ModeComponent> CalcModeShape(const Mode& mode,
                                         const std::vector<std::string>& state_names,
                                         double relative_threshold = 0.0);

/// What a mode belongs to, from its dominant state (the largest eigenvector entry), for plot
/// labels: "boom mode 2" for body.boom.xi2 or xi2_dot, "hinge spin theta3" for
/// hinge.spin.theta3(_dot), "wheel rw1", "controller acs"; otherwise the state name ("" if the
/// mode has no eigenvector of state_names' size).
std::string DescribeModeOwner(const Mode& mode, const std::vector<std::string>& state_names);

}  // namespace flexdyn::linear
