#pragma once
// PoleDesignSpec: the usual s-plane design region for closed-loop poles -- a minimum damping
// cone, a minimum natural frequency disc and a maximum settling time, Ts = 4 / (zeta wn) (2 %
// criterion), i.e. Re(s) <= -4 / Ts. A zero entry switches that requirement off.

#include <Eigen/Core>
#include <complex>

namespace flexdyn::widgets {

struct PoleDesignSpec {
  double min_zeta = 0.0;             ///< zeta = -Re(s) / |s| >= min_zeta; 0 = off
  double min_wn_rad_s = 0.0;         ///< |s| >= min_wn_rad_s, rad/s; 0 = off
  double max_settling_time_s = 0.0;  ///< Re(s) <= -4 / max_settling_time_s, s; 0 = off

  bool isActive() const { return min_zeta > 0.0 || min_wn_rad_s > 0.0 || max_settling_time_s > 0.0; }
};

/// True when pole s (rad/s) lies in the region `spec` asks for.
bool MeetsDesignSpec(const std::complex<double>& s, const PoleDesignSpec& spec);

/// Number of `poles` outside the region.
int CountPolesOutside(const Eigen::VectorXcd& poles, const PoleDesignSpec& spec);

}  // namespace flexdyn::widgets
