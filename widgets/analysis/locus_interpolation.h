#pragma once
// LocusInterpolation: the closed-loop poles between the precomputed samples of a root locus, for
// interactive use (a mouse drag, a slider) where an eigensolve per event would be too slow. The
// poles at a gain k are interpolated linearly in k between the two samples around k; a point in
// the s-plane is projected onto a branch's polyline and its gain interpolated along the segment.
// The exact poles come from linear::CalcClosedLoopPoles (see RootLocusWorker).

#include <Eigen/Core>
#include <complex>
#include <memory>

#include "core/linear/root_locus.h"

namespace flexdyn::widgets {

/// A point on one branch: sample segment [sample, sample + 1], fraction t along it.
struct LocusBranchPoint {
  int branch = -1;  ///< 0-based column of RootLocus::roots; -1 = none
  int sample = 0;   ///< row of the segment's first sample
  double t = 0.0;   ///< in [0, 1]
  double k = 0.0;   ///< interpolated gain
  std::complex<double> s;   ///< the point on the branch, rad/s
  double distance = 0.0;    ///< weighted distance from the query point (see scale_x/scale_y)
};

class LocusInterpolation {
 public:
  explicit LocusInterpolation(std::shared_ptr<const linear::RootLocus> locus);

  const linear::RootLocus& locus() const { return *locus_; }
  int numBranches() const { return static_cast<int>(locus_->roots.cols()); }
  int numSamples() const { return static_cast<int>(locus_->roots.rows()); }
  /// Smallest nonzero and largest |k| of the samples (1 and 1 when there are none).
  double minPositiveAbsGain() const { return abs_k_min_; }
  double maxAbsGain() const { return abs_k_max_; }

  /// Closed-loop poles (n, column order of the locus) at gain k, linear in k between the samples
  /// around |k|; clamped to the first/last sample outside the sampled range.
  Eigen::VectorXcd PolesAtGain(double k) const;

  /// Nearest point to s on branch `branch`. Distances are measured as
  /// hypot(scale_x dRe, scale_y dIm) (pass pixels per rad/s to measure on screen).
  LocusBranchPoint NearestOnBranch(int branch, const std::complex<double>& s, double scale_x = 1.0,
                                   double scale_y = 1.0) const;
  /// Nearest point to s over all branches.
  LocusBranchPoint NearestOnAnyBranch(const std::complex<double>& s, double scale_x = 1.0,
                                      double scale_y = 1.0) const;

 private:
  std::shared_ptr<const linear::RootLocus> locus_;
  double abs_k_min_ = 1.0, abs_k_max_ = 1.0;
};

/// `poles` reordered so that entry i is the one nearest `reference(i)` (greedy by increasing
/// distance, as the locus tracks its branches): puts exact poles in branch order.
Eigen::VectorXcd MatchPolesToReference(const Eigen::VectorXcd& reference, const Eigen::VectorXcd& poles);

}  // namespace flexdyn::widgets
