#include "widgets/analysis/locus_worker_thread.h"

#include <QMutexLocker>
#include <utility>

namespace flexdyn::widgets {

LocusWorkerThread::LocusWorkerThread(QObject* parent) : QThread(parent) {}

LocusWorkerThread::~LocusWorkerThread() {
  {
    QMutexLocker lock(&mutex_);
    abort_ = true;
    pending_ = nullptr;
    wake_.wakeOne();
  }
  wait();
}

void LocusWorkerThread::post(Job job) {
  QMutexLocker lock(&mutex_);
  pending_ = std::move(job);
  if (!isRunning()) {
    start(QThread::LowPriority);
  } else {
    wake_.wakeOne();
  }
}

void LocusWorkerThread::clearPending() {
  QMutexLocker lock(&mutex_);
  pending_ = nullptr;
}

bool LocusWorkerThread::isBusy() const {
  QMutexLocker lock(&mutex_);
  return running_job_ || static_cast<bool>(pending_);
}

void LocusWorkerThread::run() {
  for (;;) {
    Job job;
    {
      QMutexLocker lock(&mutex_);
      while (!abort_ && !pending_) wake_.wait(&mutex_);
      if (abort_) return;
      job = std::move(pending_);
      pending_ = nullptr;
      running_job_ = true;
    }
    job();  // jobs catch their own exceptions
    QMutexLocker lock(&mutex_);
    running_job_ = false;
  }
}

}  // namespace flexdyn::widgets
