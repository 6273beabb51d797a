#pragma once
// Plot labels for lightly damped modes ("boom mode 2"), for the s-plane of the Eigenvalues dock
// and the resonance peaks of the Bode plot: modes within 2 % in natural frequency share one
// label (symmetric appendages have pairs of modes at one frequency), so labels do not pile up.
#include <QString>
#include <string>
#include <vector>

#include "core/linear/eigen_analysis.h"

namespace flexdyn::workbench {

struct ModeLabel {
  int mode = -1;           ///< index of the first mode of the group (its label's position)
  double wn_rad_s = 0.0;
  QString text;            ///< owners of the group, e.g. "array_p mode 4, array_m mode 4"
};

/// Labels of the modes with Im > 0, zeta < max_zeta and wn >= min_wn_rad_s, grouped as above,
/// in increasing wn.
std::vector<ModeLabel> MakeModeLabels(const std::vector<linear::Mode>& modes,
                                      const std::vector<std::string>& state_names,
                                      double max_zeta = 0.2, double min_wn_rad_s = 0.0);

}  // namespace flexdyn::workbench
