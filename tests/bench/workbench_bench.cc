// Workbench edit latencies on a generated 100-body chain (issue: undo/redo <= 50 ms,
// recompile-and-diagnose <= 100 ms off the GUI thread). Runs the real MainWindow on Qt's
// offscreen platform: an undo or redo includes every view's update (model tree, topology graph,
// property form) that the GUI thread does synchronously.
//   build/tests/bench/flexdyn_workbench_bench --benchmark_repetitions=3
// Runs in the GUI against the same run on the calling thread, and the cancel latency:
//   xvfb-run -a build/tests/flexdyn_workbench_bench --benchmark_filter='Run|Cancel'
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QSurfaceFormat>
#include <QVTKOpenGLNativeWidget.h>
#include <QUndoStack>

#include "app/workbench/main_window.h"
#include "app/workbench/run_docks.h"
#include "app/workbench/run_manager.h"
#include "app/workbench/run_panel.h"
#include "core/integration/simulator.h"
#include "core/io/model_file.h"
#include "app/workbench/spec_commands.h"
#include "core/model/spec_edit.h"

namespace {

using flexdyn::workbench::MainWindow;

flexdyn::ModelSpec MakeChain(int num_bodies) {
  flexdyn::ModelSpec spec;
  spec.name = "chain";
  std::string previous = flexdyn::kInertialBodyName;
  for (int i = 0; i < num_bodies; ++i) {
    const std::string body = "b" + std::to_string(i);
    flexdyn::AddRigidBody(&spec, body);
    flexdyn::AddHinge(&spec, "h" + std::to_string(i), previous, body);
    flexdyn::AddSensor(&spec, "s" + std::to_string(i), body);
    previous = body;
  }
  return spec;
}

MainWindow* Window() {
  static MainWindow* window = [] {
    auto* w = new MainWindow(QString(), 0);
    w->resize(1400, 900);
    w->show();
    w->showStartPage(false);
    w->document()->replaceSpec(MakeChain(100));
    QApplication::processEvents();
    return w;
  }();
  return window;
}

// One field edit undone and redone: each half replaces one value and refreshes every view.
void BM_UndoRedoFieldEdit100(benchmark::State& state) {
  MainWindow* w = Window();
  const auto* mass = flexdyn::io::FindField(flexdyn::io::SpecSection::kBody, "mass");
  w->select({flexdyn::io::SpecSection::kBody, 50});
  flexdyn::workbench::PushFieldEdit(w->document(), {flexdyn::io::SpecSection::kBody, 50}, *mass, 2.0, 0);
  for (auto _ : state) {
    w->document()->undoStack()->undo();
    w->document()->undoStack()->redo();
  }
  state.SetItemsProcessed(2 * state.iterations());  // per undo or redo: time / 2
}
BENCHMARK(BM_UndoRedoFieldEdit100)->Unit(benchmark::kMillisecond);

// A structural edit (add a body) undone and redone: whole-spec snapshots.
void BM_UndoRedoAddBody100(benchmark::State& state) {
  MainWindow* w = Window();
  flexdyn::workbench::PushSpecEdit(w->document(), "add", [](flexdyn::ModelSpec* spec) {
    flexdyn::AddRigidBody(spec, "extra");
    return true;
  });
  for (auto _ : state) {
    w->document()->undoStack()->undo();
    w->document()->undoStack()->redo();
  }
  state.SetItemsProcessed(2 * state.iterations());
}
BENCHMARK(BM_UndoRedoAddBody100)->Unit(benchmark::kMillisecond);

// What the compile worker does after each edit: compile and diagnose the 100-body spec.
void BM_CompileAndDiagnose100(benchmark::State& state) {
  const flexdyn::ModelSpec spec = MakeChain(100);
  for (auto _ : state) {
    flexdyn::Diagnostics diagnostics;
    benchmark::DoNotOptimize(flexdyn::Compile(spec, flexdyn::CompileOptions{}, &diagnostics));
  }
}
BENCHMARK(BM_CompileAndDiagnose100)->Unit(benchmark::kMillisecond);

// A run as flexdyn-cli simulate does it: Simulate on the calling thread (reference for the
// workbench's runs, target: at most 5 % slower in the GUI).
constexpr char kRunSample[] = FLEXDYN_SOURCE_DIR "/samples/three_axis_slew.yaml";

std::shared_ptr<const flexdyn::Model> RunModel() {
  static const std::shared_ptr<const flexdyn::Model> model = [] {
    flexdyn::Diagnostics diagnostics;
    const flexdyn::ModelSpec spec = flexdyn::io::ReadModelFile(kRunSample, &diagnostics);
    return flexdyn::Compile(spec, flexdyn::CompileOptions{}, &diagnostics);
  }();
  return model;
}

void BM_RunLikeTheCli(benchmark::State& state) {
  const auto model = RunModel();
  const auto options = flexdyn::integration::SimulationOptions::FromSpec(model->simulation());
  for (auto _ : state) {
    flexdyn::integration::TimeHistory history;
    flexdyn::integration::Simulate(model, options, &history);
    benchmark::DoNotOptimize(history.num_rows());
  }
}
BENCHMARK(BM_RunLikeTheCli)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same run started from the workbench's Runs dock: worker thread, the GUI's event loop
// turning meanwhile (progress bar, run list, live plots polling the history).
void BM_RunInTheWorkbench(benchmark::State& state) {
  static MainWindow* window = [] {
    auto* w = new MainWindow(QString(), 0);
    w->resize(1400, 900);
    w->show();
    flexdyn::Diagnostics diagnostics;
    w->document()->load(kRunSample, &diagnostics);
    w->showStartPage(false);
    while (w->document()->isCompiling()) QApplication::processEvents(QEventLoop::WaitForMoreEvents);
    return w;
  }();
  flexdyn::workbench::RunPanel* panel = window->runDocks()->runPanel();
  flexdyn::workbench::RunManager* runs = window->runDocks()->runs();
  for (auto _ : state) {
    const int id = panel->startRun();
    while (runs->isRunning(id)) QApplication::processEvents(QEventLoop::WaitForMoreEvents);
    state.PauseTiming();
    runs->remove(id);
    state.ResumeTiming();
  }
}
BENCHMARK(BM_RunInTheWorkbench)->Unit(benchmark::kMillisecond)->UseRealTime();

// Cancel latency: from cancel() to the run's end reaching the GUI thread, mid-run.
void BM_CancelLatency(benchmark::State& state) {
  const auto model = RunModel();
  flexdyn::workbench::RunManager runs;
  auto spec = std::make_shared<const flexdyn::ModelSpec>();
  auto options = flexdyn::workbench::RunOptions{};
  options.simulation = flexdyn::integration::SimulationOptions::FromSpec(model->simulation());
  options.simulation.t_end = 1e5;
  for (auto _ : state) {
    state.PauseTiming();
    const int id = runs.start("cancel", spec, model, options, QString());
    const auto history = runs.run(id)->history;
    while (history->num_rows() < 20) QApplication::processEvents(QEventLoop::AllEvents, 1);
    state.ResumeTiming();
    runs.cancel(id);
    while (runs.isRunning(id)) QApplication::processEvents(QEventLoop::WaitForMoreEvents);
    state.PauseTiming();
    runs.remove(id);
    state.ResumeTiming();
  }
}
BENCHMARK(BM_CancelLatency)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  // Under xvfb-run when there is a display (the 3-D view needs GL); Qt's offscreen otherwise.
  if (qEnvironmentVariableIsEmpty("DISPLAY")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
