#pragma once
// LocusWorkerThread: one persistent thread that runs the newest posted job. A job posted while
// another is waiting replaces it (the stale one never runs); a running job is not interrupted
// (core/linear has no cancel hook) -- its owner drops stale results by a generation counter.

#include <QMutex>
#include <QThread>
#include <QWaitCondition>
#include <functional>

namespace flexdyn::widgets {

class LocusWorkerThread : public QThread {
 public:
  using Job = std::function<void()>;

  explicit LocusWorkerThread(QObject* parent = nullptr);
  ~LocusWorkerThread() override;  ///< stops and joins

  /// Queues `job` in place of any job not yet started; starts the thread on first use.
  void post(Job job);
  /// Drops the waiting job (if any); the running one finishes.
  void clearPending();
  /// True while a job runs or waits.
  bool isBusy() const;

 protected:
  void run() override;

 private:
  mutable QMutex mutex_;
  QWaitCondition wake_;
  Job pending_;
  bool running_job_ = false;
  bool abort_ = false;
};

}  // namespace flexdyn::widgets
