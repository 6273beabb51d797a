// Benchmarks of the linear analysis (docs/performance.md "Linear analysis"). Not pass/fail.
// Run:  <build>/tests/flexdyn_bench --benchmark_filter=Linear
//
// Test systems: n/2 lightly damped modes (zeta 0.005, 0.1..100 rad/s) in 2 x 2 blocks plus a dense
// random coupling of size 1e-3, so that A is dense like a linearized multibody model.

#include <benchmark/benchmark.h>

#include <random>

#include "core/linear/frequency_response.h"
#include "core/linear/linearize.h"
#include "core/linear/root_locus.h"
#include "core/linear/transfer_function.h"
#include "core/linear/zeros.h"

namespace flexdyn::linear {
namespace {

StateSpace DenseModalSystem(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> N(0.0, 1.0);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < n / 2; ++k) {
    const double w = 0.1 * std::pow(1000.0, static_cast<double>(k) / std::max(1, n / 2 - 1));
    A(2 * k, 2 * k + 1) = 1.0;
    A(2 * k + 1, 2 * k) = -w * w;
    A(2 * k + 1, 2 * k + 1) = -2 * 0.005 * w;
  }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) A(i, j) += 1e-3 * N(gen);
  Eigen::MatrixXd B(n, 1), C(1, n);
  for (int i = 0; i < n; ++i) {
    B(i, 0) = N(gen);
    C(0, i) = N(gen);
  }
  return MakeStateSpace(A, B, C, Eigen::MatrixXd::Zero(1, 1));
}

std::vector<double> LogGrid(double a, double b, int count) {
  if (count == 1) return {a};
  std::vector<double> w;
  for (int i = 0; i < count; ++i) w.push_back(a * std::pow(b / a, static_cast<double>(i) / (count - 1)));
  return w;
}

// The whole frequency response: balancing + Hessenberg reduction once, then one O(n^2) solve per
// frequency (the 2000 states x 1000 frequencies).
void BM_LinearFrequencyResponse(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int points = static_cast<int>(state.range(1));
  const StateSpace sys = DenseModalSystem(n, 1);
  const std::vector<double> w = LogGrid(0.01, 1000.0, points);
  for (auto _ : state) {
    const HessenbergFrequencyEvaluator eval(sys);
    std::complex<double> acc = 0.0;
    for (double x : w) acc += eval.Eval(x)(0, 0);
    benchmark::DoNotOptimize(acc);
  }
}
BENCHMARK(BM_LinearFrequencyResponse)->Args({200, 1000})->Args({2000, 1000})->Unit(benchmark::kMillisecond)->Iterations(1);

// What `flexdyn-cli freqresp` computes for a channel, end to end: the poles, zeros and gain that
// put the phase on its branch (CalcTransferFunction), then the Hessenberg evaluation at every
// frequency (linear::CalcFrequencyResponse).
void BM_LinearFrequencyResponseEndToEnd(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int points = static_cast<int>(state.range(1));
  const StateSpace sys = DenseModalSystem(n, 1);
  const std::vector<double> w = LogGrid(0.01, 1000.0, points);
  for (auto _ : state) {
    const FrequencyResponse fr = CalcFrequencyResponse(sys, w);
    benchmark::DoNotOptimize(fr.phase_deg.data());
  }
}
BENCHMARK(BM_LinearFrequencyResponseEndToEnd)
    ->Args({200, 1})->Args({200, 1000})->Args({2000, 1})->Args({2000, 1000})
    ->Unit(benchmark::kMillisecond)->Iterations(1);

// Split of the above: reduction only, and one frequency point.
void BM_LinearHessenbergReduction(benchmark::State& state) {
  const StateSpace sys = DenseModalSystem(static_cast<int>(state.range(0)), 1);
  for (auto _ : state) {
    const HessenbergFrequencyEvaluator eval(sys);
    benchmark::DoNotOptimize(&eval);
  }
}
BENCHMARK(BM_LinearHessenbergReduction)->Arg(500)->Arg(2000)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_LinearFrequencyPoint(benchmark::State& state) {
  const StateSpace sys = DenseModalSystem(static_cast<int>(state.range(0)), 1);
  const HessenbergFrequencyEvaluator eval(sys);
  double w = 0.37;
  for (auto _ : state) {
    benchmark::DoNotOptimize(eval.Eval(w));
    w *= 1.0001;
  }
}
BENCHMARK(BM_LinearFrequencyPoint)->Arg(200)->Arg(2000)->Unit(benchmark::kMillisecond);

// Root locus: 200 states x 500 user gains (matching included), and one gain update (the cost of
// redrawing the closed-loop poles while dragging a gain).
void BM_LinearRootLocus(benchmark::State& state) {
  const StateSpace sys = DenseModalSystem(static_cast<int>(state.range(0)), 2);
  RootLocusOptions o;
  o.gains = LogGrid(1e-3, 1e3, static_cast<int>(state.range(1)));
  for (auto _ : state) benchmark::DoNotOptimize(CalcRootLocus(sys, o).roots.size());
}
BENCHMARK(BM_LinearRootLocus)->Args({200, 500})->Unit(benchmark::kMillisecond)->Iterations(1);

// The full adaptive locus (continuation, break-away points) of the issue-12 loop, the one of
// tests/bench/analysis_root_locus_bench.cc without the widget: 100 modes, wn log-uniform in
// 0.1..100 rad/s, zeta 0.001..0.02, random gains, seed 12. Target <= 1 s (issue 12 section 5).
StateSpace LightlyDampedLoop(int num_modes, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> log_wn(std::log(0.1), std::log(100.0));
  std::uniform_real_distribution<double> zeta(0.001, 0.02);
  std::normal_distribution<double> gain(0.0, 1.0);
  const int n = 2 * num_modes;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n), B(n, 1), C(1, n), D = Eigen::MatrixXd::Zero(1, 1);
  for (int i = 0; i < num_modes; ++i) {
    const double wn = std::exp(log_wn(rng)), z = zeta(rng);
    A(2 * i, 2 * i + 1) = 1.0;
    A(2 * i + 1, 2 * i) = -wn * wn;
    A(2 * i + 1, 2 * i + 1) = -2.0 * z * wn;
    B(2 * i, 0) = 0.0;
    B(2 * i + 1, 0) = gain(rng);
    C(0, 2 * i) = gain(rng);
    C(0, 2 * i + 1) = 0.3 * gain(rng);
  }
  return MakeStateSpace(A, B, C, D);
}

void BM_LinearRootLocusAdaptive(benchmark::State& state) {
  const StateSpace loop = LightlyDampedLoop(static_cast<int>(state.range(0)) / 2, 12);
  RootLocus rl;
  for (auto _ : state) {
    rl = CalcRootLocus(loop);
    benchmark::DoNotOptimize(rl.roots.size());
  }
  state.counters["gain_samples"] = static_cast<double>(rl.gains.size());
  state.counters["eigensolves"] = rl.num_eigensolves;
}
BENCHMARK(BM_LinearRootLocusAdaptive)->Arg(200)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_LinearRootLocusUpdate(benchmark::State& state) {
  const StateSpace sys = DenseModalSystem(static_cast<int>(state.range(0)), 2);
  double k = 1.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(CalcClosedLoopPoles(sys, k));
    k *= 1.01;
  }
}
BENCHMARK(BM_LinearRootLocusUpdate)->Arg(200)->Unit(benchmark::kMillisecond);

void BM_LinearSisoZeros(benchmark::State& state) {
  const StateSpace sys = DenseModalSystem(static_cast<int>(state.range(0)), 3);
  for (auto _ : state) benchmark::DoNotOptimize(CalcSisoZeros(sys).zeros.size());
}
BENCHMARK(BM_LinearSisoZeros)->Arg(40)->Arg(200)->Unit(benchmark::kMillisecond);

// Linearization time vs state count, f = A0 x + 0.01 sin(x) (n^2 flops per call, like a dense model).
void BM_LinearLinearize(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const LinearizationOptions::Method method =
      state.range(1) == 0 ? LinearizationOptions::Method::kRichardson : LinearizationOptions::Method::kReportQuadratic;
  const StateSpace sys = DenseModalSystem(n, 4);
  auto f = [&](double, const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd* xd, Eigen::VectorXd* y) {
    *xd = sys.A * x + 0.01 * x.array().sin().matrix() + sys.B * u;
    *y = sys.C * x;
  };
  const Eigen::VectorXd x0 = Eigen::VectorXd::Constant(n, 0.1);
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(1);
  LinearizationOptions o;
  o.method = method;
  LinearizationReport rep;
  for (auto _ : state) benchmark::DoNotOptimize(Linearize(f, 0.0, x0, u0, {}, {}, {}, o, &rep).A.size());
  state.counters["evaluations"] = rep.num_evaluations;
}
BENCHMARK(BM_LinearLinearize)->Args({10, 0})->Args({50, 0})->Args({200, 0})->Args({10, 1})->Args({50, 1})->Args({200, 1})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace flexdyn::linear
