#include "widgets/analysis/root_locus_worker.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <utility>

#include "widgets/analysis/locus_worker_thread.h"

namespace flexdyn::widgets {

linear::StateSpace MakeClosedLoopAtGain(const linear::StateSpace& loop, double k) {
  return linear::MakeClosedLoop(loop, k);  // core/linear/root_locus.h
}

double CalcStepDuration_s(const Eigen::VectorXcd& poles) {
  double slowest_decay = HUGE_VAL, fastest_growth = 0.0;
  for (Eigen::Index i = 0; i < poles.size(); ++i) {
    const double re = poles(i).real();
    if (!std::isfinite(re)) continue;
    if (re < 0.0) slowest_decay = std::min(slowest_decay, -re);
    if (re > 0.0) fastest_growth = std::max(fastest_growth, re);
  }
  double t_s = 10.0;
  if (fastest_growth > 0.0) {
    t_s = 5.0 / fastest_growth;
  } else if (std::isfinite(slowest_decay)) {
    t_s = 4.0 / slowest_decay;
  }
  return std::clamp(t_s, 1e-3, 1e4);
}

RootLocusWorker::RootLocusWorker(QObject* parent)
    : QObject(parent),
      locus_thread_(new LocusWorkerThread(this)),
      closed_loop_thread_(new LocusWorkerThread(this)) {
  qRegisterMetaType<std::shared_ptr<const LocusResult>>();
  qRegisterMetaType<std::shared_ptr<const ClosedLoopPolesResult>>();
  qRegisterMetaType<std::shared_ptr<const StepResponseResult>>();
}

RootLocusWorker::~RootLocusWorker() {
  // Join before the signals' sender goes away.
  delete closed_loop_thread_;
  delete locus_thread_;
}

std::uint64_t RootLocusWorker::requestLocus(std::shared_ptr<const linear::StateSpace> loop,
                                            const linear::RootLocusOptions& options) {
  const std::uint64_t generation = ++locus_generation_;
  locus_thread_->post([this, loop = std::move(loop), options = options, generation]() mutable {
    // A newer request or cancelLocus() bumps the generation: the core then stops between two gain
    // steps instead of finishing a result nobody will see.
    const auto user_cancel = options.cancel_requested;
    options.cancel_requested = [this, generation, user_cancel]() {
      return generation != locus_generation_.load() || (user_cancel && user_cancel());
    };
    auto result = std::make_shared<LocusResult>();
    result->generation = generation;
    try {
      auto locus = std::make_shared<const linear::RootLocus>(linear::CalcRootLocus(*loop, options));
      if (locus->cancelled) return;  // superseded or cancelled: nothing to show
      result->interpolation = std::make_shared<const LocusInterpolation>(locus);
      result->locus = std::move(locus);
    } catch (const std::exception& e) {
      result->error = QString::fromStdString(e.what());
    }
    if (generation == locus_generation_.load()) emit locusReady(std::move(result));
  });
  return generation;
}

void RootLocusWorker::cancelLocus() {
  ++locus_generation_;
  locus_thread_->clearPending();
}

bool RootLocusWorker::isLocusBusy() const { return locus_thread_->isBusy(); }

std::uint64_t RootLocusWorker::requestClosedLoop(std::shared_ptr<const linear::StateSpace> loop,
                                                 double k, const Eigen::VectorXcd& reference,
                                                 double step_duration_s, int step_samples) {
  const std::uint64_t generation = ++closed_loop_generation_;
  closed_loop_thread_->post([this, loop = std::move(loop), k, reference, step_duration_s,
                             step_samples, generation]() {
    auto poles = std::make_shared<ClosedLoopPolesResult>();
    poles->generation = generation;
    poles->k = k;
    try {
      poles->poles = MatchPolesToReference(reference, linear::CalcClosedLoopPoles(*loop, k));
    } catch (const std::exception& e) {
      poles->error = QString::fromStdString(e.what());
    }
    const Eigen::VectorXcd exact = poles->poles;
    const bool ok = poles->error.isEmpty();
    if (generation != closed_loop_generation_.load()) return;
    emit closedLoopPolesReady(std::move(poles));
    if (!ok) return;

    // The step response only while this request is still the newest.
    auto step = std::make_shared<StepResponseResult>();
    step->generation = generation;
    step->k = k;
    try {
      const double t_final_s = step_duration_s > 0.0 ? step_duration_s : CalcStepDuration_s(exact);
      linear::TimeResponseOptions options;
      options.t_final_s = t_final_s;
      options.dt_s = t_final_s / std::max(step_samples - 1, 1);
      linear::InputSignal signal;
      signal.kind = linear::InputSignal::Kind::kStep;
      step->response = linear::CalcTimeResponse(MakeClosedLoopAtGain(*loop, k), {0}, signal, options);
    } catch (const std::exception& e) {
      step->error = QString::fromStdString(e.what());
    }
    if (generation == closed_loop_generation_.load()) emit stepResponseReady(std::move(step));
  });
  return generation;
}

}  // namespace flexdyn::widgets
