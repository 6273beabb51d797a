// Peer benchmark: Simbody 3.7 on the rigid revolute chain of chain_models.h
// MakeRevoluteChain(n, 0), the reference for the state-derivative target in docs/performance.md.
// Optional executable flexdyn_simbody_bench (built only when find_package(Simbody) succeeds).
// Run: build/tests/flexdyn_simbody_bench --benchmark_min_time=0.5
//
// Before the benchmarks, main() checks the model once: Simbody's udot for N = 3 must match
// FlexDyn's CalcStateDerivative on MakeRevoluteChain(3, 0) (peer tool as the independent
// reference); both are printed and the program exits 1 if they differ by more than 1e-12.
#include <Simbody.h>
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "core/dynamics/state_derivative.h"
#include "core/model/model.h"
#include "chain_models.h"

namespace flexdyn {
namespace {

constexpr double kAngle = 0.1;  // rad, as MakeRevoluteChain
constexpr double kRate = 0.2;   // rad/s

/// The Simbody twin of MakeRevoluteChain(n, 0). Each link's body frame B has its origin at the
/// inboard hinge, exactly FlexDyn's body reference point, so FlexDyn's inertia "about the
/// reference point" diag(1e-3, 1/3, 1/3) is Simbody's inertia about the body origin (what
/// MassProperties takes) without a parallel-axis shift; mass centre at (0.5, 0, 0) in B.
/// Pin joints rotate about the common z of F (on the parent) and M (= B here). No gravity.
struct SimbodyChain {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::State state;

  explicit SimbodyChain(int n) {
    const SimTK::Body::Rigid link(SimTK::MassProperties(
        1.0, SimTK::Vec3(0.5, 0, 0), SimTK::Inertia(1e-3, 1.0 / 3.0, 1.0 / 3.0)));
    SimTK::MobilizedBody parent = matter.Ground();
    for (int i = 0; i < n; ++i) {
      const SimTK::Vec3 p_PF = i == 0 ? SimTK::Vec3(0) : SimTK::Vec3(1, 0, 0);
      SimTK::MobilizedBody::Pin pin(parent, SimTK::Transform(p_PF), link, SimTK::Transform());
      parent = pin;
    }
    state = system.realizeTopology();
    system.realizeModel(state);
    SetState(&state);
  }

  /// Writes q, u (invalidates every stage from Position on, so the next realize recomputes).
  static void SetState(SimTK::State* s) {
    s->updQ() = kAngle;
    s->updU() = kRate;
  }
};

// Full path: what a Simbody integrator asks for per step evaluation (state -> udot through the
// Acceleration stage: positions, velocities, force elements, articulated inertias, forward
// dynamics with constraints, qdotdot, cache bookkeeping).
void BM_SimbodyRealizeAcceleration(benchmark::State& state) {
  SimbodyChain chain(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    SimbodyChain::SetState(&chain.state);
    chain.system.realize(chain.state, SimTK::Stage::Acceleration);
    const SimTK::Vector& udot = chain.state.getUDot();
    benchmark::DoNotOptimize(&udot[0]);
  }
  state.counters["bodies"] = static_cast<double>(state.range(0));
  state.SetComplexityN(state.range(0));
}

// Operator path: realize to Dynamics (positions, velocities, zero force elements, velocity-
// dependent inertial terms), then the O(n) tree forward-dynamics operator with no applied forces
// (calcAccelerationIgnoringConstraints; the chain has no constraints, so it is the same udot).
void BM_SimbodyTreeForwardDynamics(benchmark::State& state) {
  SimbodyChain chain(static_cast<int>(state.range(0)));
  SimTK::Vector udot;
  SimTK::Vector_<SimTK::SpatialVec> A_GB;
  const SimTK::Vector no_mobility_forces(chain.matter.getNumMobilities(), 0.0);
  const SimTK::Vector_<SimTK::SpatialVec> no_body_forces(chain.matter.getNumBodies(),
                                                         SimTK::SpatialVec(SimTK::Vec3(0)));
  for (auto _ : state) {
    SimbodyChain::SetState(&chain.state);
    chain.system.realize(chain.state, SimTK::Stage::Dynamics);
    chain.matter.calcAccelerationIgnoringConstraints(chain.state, no_mobility_forces,
                                                     no_body_forces, udot, A_GB);
    benchmark::DoNotOptimize(&udot[0]);
  }
  state.counters["bodies"] = static_cast<double>(state.range(0));
  state.SetComplexityN(state.range(0));
}

BENCHMARK(BM_SimbodyRealizeAcceleration)
    ->Arg(1)->Arg(2)->Arg(5)->Arg(10)->Arg(20)->Arg(50)->Arg(100)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SimbodyTreeForwardDynamics)
    ->Arg(1)->Arg(2)->Arg(5)->Arg(10)->Arg(20)->Arg(50)->Arg(100)
    ->Unit(benchmark::kMicrosecond);

/// Prints Simbody's and FlexDyn's udot (and the operator path's) for N = 3; false if any pair
/// differs by more than 1e-12 or FlexDyn's state is not [q(3); u(3)].
bool CheckAgainstFlexDyn() {
  constexpr int kN = 3;
  constexpr double kTol = 1e-12;
  Diagnostics diags;
  auto model = Compile(bench::MakeRevoluteChain(kN, 0), CompileOptions{}, &diags);
  if (!model) {
    std::printf("FlexDyn compile failed: %s\n", diags.FormatAll().c_str());
    return false;
  }
  if (model->num_positions() != kN || model->num_independent_speeds() != kN ||
      model->num_states() != 2 * kN) {
    std::printf("unexpected FlexDyn state layout: %d q, %d u, %d states\n",
                model->num_positions(), model->num_independent_speeds(), model->num_states());
    return false;
  }
  dynamics::Workspace ws(*model);
  Eigen::VectorXd ydot;
  const Eigen::VectorXd y = model->initial_state();
  const dynamics::EvalStatus status = dynamics::CalcStateDerivative(*model, 0.0, y, &ws, &ydot);
  if (!status.ok) {
    std::printf("FlexDyn evaluation failed: %s\n", status.message.c_str());
    return false;
  }

  SimbodyChain chain(kN);
  chain.system.realize(chain.state, SimTK::Stage::Acceleration);
  const SimTK::Vector& udot = chain.state.getUDot();
  const SimTK::Vector& qdot = chain.state.getQDot();
  SimTK::Vector udot_op;
  SimTK::Vector_<SimTK::SpatialVec> A_GB;
  chain.matter.calcAccelerationIgnoringConstraints(
      chain.state, SimTK::Vector(chain.matter.getNumMobilities(), 0.0),
      SimTK::Vector_<SimTK::SpatialVec>(chain.matter.getNumBodies(),
                                        SimTK::SpatialVec(SimTK::Vec3(0))),
      udot_op, A_GB);

  bool ok = true;
  double max_diff = 0.0;
  std::printf("Check, rigid chain N = %d (q = %.1f rad, u = %.1f rad/s, no gravity):\n", kN,
              kAngle, kRate);
  std::printf("  %-6s %-10s %24s %24s %24s %10s\n", "i", "state", "FlexDyn", "Simbody realize",
              "Simbody operator", "max |diff|");
  for (int i = 0; i < kN; ++i) {
    std::printf("  %-6d %-10s %24.16e %24.16e %24s %10.1e\n", i, "q", y[i],
                chain.state.getQ()[i], "", std::abs(y[i] - chain.state.getQ()[i]));
  }
  for (int i = 0; i < kN; ++i) {
    const double d = std::abs(ydot[i] - qdot[i]);
    max_diff = std::max(max_diff, d);
    std::printf("  %-6d %-10s %24.16e %24.16e %24s %10.1e\n", i, "qdot", ydot[i], qdot[i], "", d);
  }
  for (int i = 0; i < kN; ++i) {
    const double f = ydot[kN + i];
    const double d = std::max(std::abs(f - udot[i]), std::abs(f - udot_op[i]));
    max_diff = std::max(max_diff, d);
    std::printf("  %-6d %-10s %24.16e %24.16e %24.16e %10.1e\n", i, "udot", f, udot[i],
                udot_op[i], d);
  }
  for (int i = 0; i < kN; ++i) {
    // The two models must have been given the same state.
    if (y[i] != chain.state.getQ()[i] || y[kN + i] != chain.state.getU()[i]) ok = false;
  }
  if (max_diff > kTol) ok = false;
  std::printf("  max |FlexDyn - Simbody| = %.2e (tolerance %.0e): %s\n", max_diff, kTol,
              ok ? "agree" : "DISAGREE");
  return ok;
}

}  // namespace
}  // namespace flexdyn

int main(int argc, char** argv) {
  if (!flexdyn::CheckAgainstFlexDyn()) return 1;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
