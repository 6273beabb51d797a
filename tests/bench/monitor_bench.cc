// Live monitor costs (widgets/decimated_curve.h, widgets/run_series.h): the repaint of a plot of
// 4 curves x N samples, decimated vs drawn sample by sample, at a typical canvas size; and the
// rate at which rows go through RunSeries::update() plus a replot. Not pass/fail.
// Run: cd build/tests && QT_QPA_PLATFORM=offscreen ./flexdyn_monitor_bench
#include <QApplication>
#include <benchmark/benchmark.h>
#include <cmath>
#include <cstdlib>
#include <memory>

#include <qwt_plot_canvas.h>

#include "widgets/monitor_plot.h"
#include "widgets/run_series.h"

using namespace flexdyn;
using namespace flexdyn::widgets;

namespace {

std::shared_ptr<integration::TimeHistory> MakeHistory(int rows) {
  auto history = std::make_shared<integration::TimeHistory>(
      std::vector<std::string>{"t", "a", "b", "c", "d"});
  Eigen::VectorXd row(5);
  for (int i = 0; i < rows; ++i) {
    const double t = 1e-3 * i;
    row << t, std::sin(t), std::cos(3 * t), 0.1 * std::sin(50 * t), std::sin(t) * std::cos(200 * t);
    history->AppendRow(row);
  }
  return history;
}

// 4 curves x rows samples on a shown 1000 x 300 canvas; state.range(1): decimated or not.
void BM_Repaint(benchmark::State& state) {
  const int rows = static_cast<int>(state.range(0));
  const bool decimated = state.range(1) != 0;
  auto series = std::make_shared<RunSeries>(MakeHistory(rows));
  MonitorPlot plot;
  plot.resize(1100, 380);
  for (const char* y : {"a", "b", "c", "d"}) {
    plot.addCurve(0, series, "t", y, QString::fromLatin1(y), QPen(Qt::blue))->setDecimationEnabled(decimated);
  }
  plot.show();
  plot.rescale();
  QApplication::processEvents();
  auto* canvas = static_cast<QwtPlotCanvas*>(plot.canvas());
  for (auto _ : state) {
    canvas->invalidateBackingStore();  // else the repaint only copies the cached pixmap
    canvas->repaint();                 // synchronous paint of every curve
  }
  // FLEXDYN_BENCH_GRAB=DIR: keep a picture of what was timed, to look at.
  if (const char* dir = std::getenv("FLEXDYN_BENCH_GRAB"))
    plot.grab().save(QString::fromLocal8Bit(dir) + QStringLiteral("/repaint_%1_%2.png").arg(rows).arg(decimated));
  state.counters["canvas_px"] = plot.canvas()->width();
  state.counters["samples"] = 4.0 * rows;
}
BENCHMARK(BM_Repaint)
    ->ArgsProduct({{100000, 1000000}, {1, 0}})
    ->ArgNames({"rows", "decimated"})
    ->Unit(benchmark::kMillisecond);

// Rows per second through the live path: a writer appends `batch` rows, RunSeries::update copies
// them, the plot follows the data and repaints (as one poll of RunSeriesSet does), on top of a
// history that already holds 100k rows.
void BM_AppendAndReplot(benchmark::State& state) {
  const int batch = static_cast<int>(state.range(0));
  auto history = MakeHistory(100000);
  auto series = std::make_shared<RunSeries>(history);
  MonitorPlot plot;
  plot.resize(1100, 380);
  for (const char* y : {"a", "b", "c", "d"}) plot.addCurve(0, series, "t", y, QString::fromLatin1(y), QPen(Qt::blue));
  plot.show();
  QApplication::processEvents();
  Eigen::VectorXd row(5);
  int i = history->num_rows();
  long long rows = 0;
  for (auto _ : state) {
    state.PauseTiming();
    for (int k = 0; k < batch; ++k, ++i) {
      const double t = 1e-3 * i;
      row << t, std::sin(t), std::cos(3 * t), 0.1 * std::sin(50 * t), std::sin(t);
      history->AppendRow(row);
    }
    state.ResumeTiming();
    rows += series->update();
    plot.refresh();  // follows the data; invalidates the canvas' backing store
    plot.canvas()->repaint();
  }
  state.counters["rows_per_s"] = benchmark::Counter(static_cast<double>(rows), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_AppendAndReplot)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);  // first: the plots need it (the offscreen platform is fine)
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
