// One state-derivative evaluation of an N-body revolute chain (issue: must scale linearly in N).
// Run: build/tests/flexdyn_bench --benchmark_filter=StateDerivative
// Results: docs/performance.md.
#include <benchmark/benchmark.h>

#include "core/dynamics/state_derivative.h"
#include "core/model/model.h"
#include "chain_models.h"

namespace flexdyn {
namespace {

void BM_StateDerivative(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int modes = static_cast<int>(state.range(1));
  Diagnostics diags;
  auto model = Compile(bench::MakeRevoluteChain(n, modes), CompileOptions{}, &diags);
  if (!model) {
    state.SkipWithError(diags.FormatAll().c_str());
    return;
  }
  dynamics::Workspace ws(*model);
  Eigen::VectorXd ydot;
  const Eigen::VectorXd y = model->initial_state();
  // One evaluation outside the timing: the first one sizes ydot and settles the solver's path.
  const dynamics::EvalStatus first = dynamics::CalcStateDerivative(*model, 0.1, y, &ws, &ydot);
  if (!first.ok) {
    state.SkipWithError(first.message.c_str());
    return;
  }
  for (auto _ : state) {
    dynamics::EvalStatus s = dynamics::CalcStateDerivative(*model, 0.1, y, &ws, &ydot);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(ydot.data());
  }
  state.counters["bodies"] = n;
  state.counters["states"] = model->num_states();
  state.SetComplexityN(n);
}

BENCHMARK(BM_StateDerivative)
    ->ArgsProduct({{1, 2, 5, 10, 20, 50, 100}, {0, 5}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace flexdyn
