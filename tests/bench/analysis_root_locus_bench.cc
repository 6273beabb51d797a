// Interactive root locus costs (widgets/analysis/root_locus_widget.h) for a 200-state SISO loop:
// 100 lightly damped modes (wn log-uniform in 0.1..100 rad/s, zeta 0.001..0.02, random input and
// output gains; seed 12). Not pass/fail. Targets (issue 12 section 5):
//   - mouse move of a dragged closed-loop pole to repainted poles: p95 <= 16 ms,
//   - exact closed-loop poles after a pause (worker, eigensolve): <= 100 ms,
//   - full locus recompute (worker, linear::CalcRootLocus): <= 1 s.
// Run: cd build/tests && QT_QPA_PLATFORM=offscreen ./flexdyn_analysis_root_locus_bench
#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QEventLoop>
#include <QTimer>
#include <algorithm>
#include <benchmark/benchmark.h>
#include <chrono>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <qwt_plot_canvas.h>

#include "core/linear/root_locus.h"
#include "widgets/analysis/root_locus_plot.h"
#include "widgets/analysis/root_locus_widget.h"

namespace lin = flexdyn::linear;
using flexdyn::widgets::RootLocusWidget;

namespace {

constexpr int kNumModes = 100;

lin::StateSpace LightlyDampedLoop() {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> log_wn(std::log(0.1), std::log(100.0));
  std::uniform_real_distribution<double> zeta(0.001, 0.02);
  std::normal_distribution<double> gain(0.0, 1.0);
  const int n = 2 * kNumModes;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n), B(n, 1), C(1, n), D = Eigen::MatrixXd::Zero(1, 1);
  for (int i = 0; i < kNumModes; ++i) {
    const double wn = std::exp(log_wn(rng)), z = zeta(rng);
    A(2 * i, 2 * i + 1) = 1.0;
    A(2 * i + 1, 2 * i) = -wn * wn;
    A(2 * i + 1, 2 * i + 1) = -2.0 * z * wn;
    B(2 * i, 0) = 0.0;
    B(2 * i + 1, 0) = gain(rng);
    C(0, 2 * i) = gain(rng);
    C(0, 2 * i + 1) = 0.3 * gain(rng);
  }
  return lin::MakeStateSpace(A, B, C, D);
}

// Runs the event loop until `signal` of `w` arrives or `timeout_ms` passes; false on timeout.
template <typename Signal>
bool WaitFor(RootLocusWidget* w, Signal signal, int timeout_ms) {
  QEventLoop loop;
  bool arrived = false;
  const auto c = QObject::connect(w, signal, &loop, [&]() { arrived = true; loop.quit(); });
  QTimer::singleShot(timeout_ms, &loop, &QEventLoop::quit);
  loop.exec();
  QObject::disconnect(c);
  return arrived;
}

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t i = std::min(v.size() - 1, static_cast<size_t>(std::ceil(p * v.size())) - 1);
  return v[i];
}

// One shown widget with the locus, shared by the benchmarks.
RootLocusWidget* SharedWidget() {
  static RootLocusWidget* widget = [] {
    auto* w = new RootLocusWidget();
    w->resize(1400, 900);
    w->show();
    QTimer::singleShot(0, w, [w]() { w->setLoop(LightlyDampedLoop()); });
    WaitFor(w, &RootLocusWidget::locusShown, 60000);
    WaitFor(w, &RootLocusWidget::exactPolesShown, 5000);
    return w;
  }();
  return widget;
}

void SendMouse(QWidget* canvas, QEvent::Type type, const QPoint& pos, Qt::MouseButton button,
               Qt::MouseButtons buttons) {
  QMouseEvent event(type, QPointF(pos), QPointF(canvas->mapToGlobal(pos)), button, buttons, Qt::NoModifier);
  QApplication::sendEvent(canvas, &event);
}

// Full locus on the worker: setLoop to locusShown.
void BM_FullLocusRecompute(benchmark::State& state) {
  RootLocusWidget* w = SharedWidget();
  const lin::StateSpace loop = LightlyDampedLoop();
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    QTimer::singleShot(0, w, [w, &loop]() { w->setLoop(loop); });
    WaitFor(w, &RootLocusWidget::locusShown, 60000);
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  state.counters["gain_samples"] = static_cast<double>(w->locus()->gains.size());
  state.counters["branches"] = static_cast<double>(w->locus()->roots.cols());
  WaitFor(w, &RootLocusWidget::exactPolesShown, 5000);
}
BENCHMARK(BM_FullLocusRecompute)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

// A drag of a closed-loop pole: per synthetic mouse move, the time until the moved poles are
// painted (event handled, then the posted repaints processed).
void BM_DragMoveToRepaint(benchmark::State& state) {
  RootLocusWidget* w = SharedWidget();
  const lin::RootLocus& locus = *w->locus();
  QWidget* canvas = w->locusPlot()->canvas();
  // The branch of the highest-frequency pole in view, started at a small gain.
  const int rows = static_cast<int>(locus.roots.rows());
  QTimer::singleShot(0, w, [w, &locus, rows]() { w->setGain(locus.gains[static_cast<size_t>(rows / 4)]); });
  WaitFor(w, &RootLocusWidget::exactPolesShown, 5000);
  const Eigen::VectorXcd start = w->shownClosedLoopPoles();
  int branch = -1;
  for (int b = 0; b < start.size(); ++b) {
    const QPoint p = w->closedLoopPoleCanvasPosition(b);
    if (canvas->rect().contains(p) && start(b).imag() > 0.0 &&
        (branch < 0 || start(b).imag() > start(branch).imag())) {
      branch = b;
    }
  }
  std::vector<QPoint> targets;
  for (int i = rows / 4 + 1; i < rows; ++i) {
    const QPoint p = w->locusPlot()->toCanvas(locus.roots(i, branch)).toPoint();
    if (!canvas->rect().contains(p)) break;
    targets.push_back(p);
  }
  if (targets.size() < 2) {
    state.SkipWithError("no branch points on the canvas");
    return;
  }
  SendMouse(canvas, QEvent::MouseButtonPress, w->closedLoopPoleCanvasPosition(branch), Qt::LeftButton, Qt::LeftButton);
  QApplication::processEvents();
  std::vector<double> latencies_ms;
  size_t next = 0;
  int direction = 1;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    SendMouse(canvas, QEvent::MouseMove, targets[next], Qt::NoButton, Qt::LeftButton);
    QApplication::processEvents();  // the overlay's and the table's repaints
    const double dt_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.SetIterationTime(dt_s);
    latencies_ms.push_back(1e3 * dt_s);
    if (next + 1 >= targets.size()) direction = -1;
    if (next == 0) direction = 1;
    next += direction;
  }
  QTimer::singleShot(0, w, [canvas, &targets, next]() {
    SendMouse(canvas, QEvent::MouseButtonRelease, targets[next], Qt::LeftButton, Qt::NoButton);
  });
  WaitFor(w, &RootLocusWidget::exactPolesShown, 5000);
  state.counters["p50_ms"] = Percentile(latencies_ms, 0.50);
  state.counters["p95_ms"] = Percentile(latencies_ms, 0.95);
  state.counters["max_ms"] = Percentile(latencies_ms, 1.0);
  state.counters["branch_samples"] = rows;
}
BENCHMARK(BM_DragMoveToRepaint)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(300);

// After a pause: the exact closed-loop poles (worker eigensolve, queued back, markers replaced),
// and the closed-loop step response that follows them.
void BM_ExactPolesAfterPause(benchmark::State& state) {
  RootLocusWidget* w = SharedWidget();
  const lin::RootLocus& locus = *w->locus();
  std::vector<double> step_ms;
  size_t row = locus.gains.size() / 3;
  for (auto _ : state) {
    bool step_shown = false;
    const auto c = QObject::connect(w, &RootLocusWidget::stepResponseShown, [&]() { step_shown = true; });
    const auto t0 = std::chrono::steady_clock::now();
    QTimer::singleShot(0, w, [w, &locus, row]() { w->setGain(locus.gains[row]); });
    WaitFor(w, &RootLocusWidget::exactPolesShown, 5000);
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (!step_shown) WaitFor(w, &RootLocusWidget::stepResponseShown, 10000);
    QObject::disconnect(c);
    step_ms.push_back(1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    row = (row + 7) % locus.gains.size();
  }
  state.counters["step_response_p50_ms"] = Percentile(step_ms, 0.5);
}
BENCHMARK(BM_ExactPolesAfterPause)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(10);

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);  // first: the widgets need it (the offscreen platform is fine)
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  delete SharedWidget();
  return 0;
}
