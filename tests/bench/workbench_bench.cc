// Workbench edit latencies on a generated 100-body chain (issue: undo/redo <= 50 ms,
// recompile-and-diagnose <= 100 ms off the GUI thread). Runs the real MainWindow on Qt's
// offscreen platform: an undo or redo includes every view's update (model tree, topology graph,
// property form) that the GUI thread does synchronously.
//   build/tests/bench/flexdyn_workbench_bench --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QUndoStack>

#include "app/workbench/main_window.h"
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

}  // namespace

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
