#pragma once
// RootLocusWorker: the root locus widget's background computations, each on its own persistent
// LocusWorkerThread so that a long locus recompute never delays the exact poles of a drag:
//  - the full locus (linear::CalcRootLocus) and its LocusInterpolation;
//  - the exact closed-loop poles at a gain (linear::CalcClosedLoopPoles), then the closed-loop
//    step response at that gain (linear::CalcTimeResponse).
// Each request returns a generation number; only the newest request's results are emitted
// (stale ones waiting are never started; a stale locus running is stopped by the core's cancel
// hook, other stale results are dropped when they finish).
// Results cross threads as shared_ptr<const ...> through queued signals.

#include <QObject>
#include <QString>
#include <atomic>
#include <cstdint>
#include <memory>

#include "core/linear/root_locus.h"
#include "core/linear/state_space.h"
#include "core/linear/time_response.h"
#include "widgets/analysis/locus_interpolation.h"

namespace flexdyn::widgets {

class LocusWorkerThread;

struct LocusResult {
  std::uint64_t generation = 0;
  std::shared_ptr<const linear::RootLocus> locus;                ///< null on error
  std::shared_ptr<const LocusInterpolation> interpolation;       ///< null on error
  QString error;
};

struct ClosedLoopPolesResult {
  std::uint64_t generation = 0;
  double k = 0.0;
  Eigen::VectorXcd poles;  ///< (n) exact, in the branch order of the reference poles
  QString error;
};

struct StepResponseResult {
  std::uint64_t generation = 0;
  double k = 0.0;
  linear::TimeResponse response;  ///< r -> y of the closed loop at k, unit step
  QString error;
};

/// The closed loop u = r - k y of the SISO `loop` (x' = A x + B u, y = C x + D u):
///   A_cl = A - g B C,  B_cl = B / (1 + k D),  C_cl = C / (1 + k D),  D_cl = D / (1 + k D),
/// with g = k / (1 + k D). Throws std::invalid_argument when 1 + k D = 0.
linear::StateSpace MakeClosedLoopAtGain(const linear::StateSpace& loop, double k);

/// Step response duration for closed-loop poles `poles`: 4 / (slowest decay rate) of the stable
/// poles (the 2 % settling time), clamped to [1e-3, 1e4] s; 5 / (fastest growth) when unstable.
double CalcStepDuration_s(const Eigen::VectorXcd& poles);

class RootLocusWorker : public QObject {
  Q_OBJECT

 public:
  explicit RootLocusWorker(QObject* parent = nullptr);
  ~RootLocusWorker() override;  ///< joins both threads

  /// Full locus of `loop` (SISO). Supersedes earlier locus requests.
  std::uint64_t requestLocus(std::shared_ptr<const linear::StateSpace> loop,
                             const linear::RootLocusOptions& options);
  /// Cancels the locus request in flight: the core stops at its next gain step
  /// (RootLocusOptions::cancel_requested) and nothing is emitted. A newer requestLocus() cancels
  /// the older one the same way.
  void cancelLocus();

  /// Exact poles at k, matched to `reference` (the approximate poles shown, branch order), then
  /// the unit step response over `step_duration_s` (0 = CalcStepDuration_s of the exact poles)
  /// in `step_samples` samples. Supersedes earlier requests.
  std::uint64_t requestClosedLoop(std::shared_ptr<const linear::StateSpace> loop, double k,
                                  const Eigen::VectorXcd& reference, double step_duration_s,
                                  int step_samples);

  std::uint64_t latestLocusGeneration() const { return locus_generation_.load(); }
  std::uint64_t latestClosedLoopGeneration() const { return closed_loop_generation_.load(); }
  bool isLocusBusy() const;

 signals:
  void locusReady(std::shared_ptr<const flexdyn::widgets::LocusResult> result);
  void closedLoopPolesReady(std::shared_ptr<const flexdyn::widgets::ClosedLoopPolesResult> result);
  void stepResponseReady(std::shared_ptr<const flexdyn::widgets::StepResponseResult> result);

 private:
  LocusWorkerThread* locus_thread_ = nullptr;
  LocusWorkerThread* closed_loop_thread_ = nullptr;
  std::atomic<std::uint64_t> locus_generation_{0};
  std::atomic<std::uint64_t> closed_loop_generation_{0};
};

}  // namespace flexdyn::widgets

Q_DECLARE_METATYPE(std::shared_ptr<const flexdyn::widgets::LocusResult>)
Q_DECLARE_METATYPE(std::shared_ptr<const flexdyn::widgets::ClosedLoopPolesResult>)
Q_DECLARE_METATYPE(std::shared_ptr<const flexdyn::widgets::StepResponseResult>)
