#include "widgets/analysis/pole_design_spec.h"

#include <cmath>

namespace flexdyn::widgets {

bool MeetsDesignSpec(const std::complex<double>& s, const PoleDesignSpec& spec) {
  const double wn_rad_s = std::abs(s);
  if (spec.min_zeta > 0.0) {
    const double zeta = wn_rad_s > 0.0 ? -s.real() / wn_rad_s : 1.0;
    if (zeta < spec.min_zeta) return false;
  }
  if (spec.min_wn_rad_s > 0.0 && wn_rad_s < spec.min_wn_rad_s) return false;
  if (spec.max_settling_time_s > 0.0 && s.real() > -4.0 / spec.max_settling_time_s) return false;
  return true;
}

int CountPolesOutside(const Eigen::VectorXcd& poles, const PoleDesignSpec& spec) {
  int outside = 0;
  for (Eigen::Index i = 0; i < poles.size(); ++i) outside += MeetsDesignSpec(poles(i), spec) ? 0 : 1;
  return outside;
}

}  // namespace flexdyn::widgets
