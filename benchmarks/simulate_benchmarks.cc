// Throughput of `tracepick simulate` (issue #8: >= 2 simulated trials per second headless on
// this 2-core machine): one whole pick trial of the default scenario per iteration, the scene
// pool already settled (as in a long run), on one thread. Trials per second on 2 cores is about
// twice 1 / this time (trials are independent).
#include <benchmark/benchmark.h>

#include "tracepick/diagrams/pick_simulation.h"
#include "tracepick/perception/fcn/torch_runtime.h"

namespace tracepick::diagrams {
namespace {

void RunPickTrials(benchmark::State& state, ProposerPolicy policy) {
  perception::TuneMallocForLibtorch();
  PickSimulationConfig config;
  config.policy = policy;
  config.scene_pool = 4;
  const PickSimulation simulation(config, parts::PartCatalogue::LoadDefault(), 1);
  for (int j = 0; j < config.scene_pool; ++j) simulation.SceneForTrial(j);  // settle the pool first
  std::int64_t i = 0;
  double simulated = 0.0;
  for (auto _ : state) {
    const PickTrialRecord record = simulation.RunTrial(systems::TrialInfo{i, DeriveSeed(1, i)});
    simulated += record.cycle_time_s;
    ++i;
    benchmark::DoNotOptimize(record);
  }
  state.counters["sim_s_per_trial"] = simulated / static_cast<double>(i);
}

void BM_PickTrialPen(benchmark::State& state) { RunPickTrials(state, ProposerPolicy::kPen); }
void BM_PickTrialFcn(benchmark::State& state) { RunPickTrials(state, ProposerPolicy::kFcn); }
BENCHMARK(BM_PickTrialPen)->Unit(benchmark::kMillisecond)->Iterations(8);
BENCHMARK(BM_PickTrialFcn)->Unit(benchmark::kMillisecond)->Iterations(8);

}  // namespace
}  // namespace tracepick::diagrams

BENCHMARK_MAIN();
