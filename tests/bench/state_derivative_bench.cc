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
  Eigen::VectorXd y = model->initial_state();
  if (state.range(2) != 0) {  // deformed and vibrating: the xi-dependent terms are not skipped
    for (int j = 0; j < model->num_bodies(); ++j) {
      const Body& body = model->body(j);
      for (int k = 0; k < body.num_modes; ++k) y(body.xi_offset + k) = 1e-3 / (k + 1);
    }
    const std::vector<int>& independent = model->independent_speeds();
    for (size_t i = 0; i < independent.size(); ++i)
      for (int j = 0; j < model->num_bodies(); ++j) {
        const Body& body = model->body(j);
        const int k = independent[i] - body.xidot_offset;
        if (k >= 0 && k < body.num_modes) y(model->num_positions() + static_cast<int>(i)) = 1e-2 / (k + 1);
      }
  }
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

// Args: bodies, modes per body, deformed (xi, xi_dot != 0; 0 = the undeformed initial state).
BENCHMARK(BM_StateDerivative)
    ->ArgsProduct({{1, 2, 5, 10, 20, 50, 100}, {0}, {0}})
    ->ArgsProduct({{1, 2, 5, 10, 20, 50, 100}, {5}, {0, 1}})
    ->ArgNames({"bodies", "modes", "deformed"})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace flexdyn
