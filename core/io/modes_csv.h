#pragma once
// The eigenvalue table as CSV, as `flexdyn-cli eig` prints it and `flexdyn-plot eig --data`
// writes it: re,im,wn_rad_s,freq_Hz,zeta,tau_s with 17 significant digits; the undefined
// zeta (an eigenvalue at 0) and tau_s (Re >= 0) are empty cells (core/linear/eigen_analysis.h).

#include <string>
#include <vector>

#include "core/linear/eigen_analysis.h"

namespace flexdyn::io {

std::string ModesCsv(const std::vector<linear::Mode>& modes);

}  // namespace flexdyn::io
