// Framework overhead: the numbers in README.md ("Performance"). Run:
//   build/benchmarks/framework_benchmarks --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <memory>

#include <benchmark/benchmark.h>
#include <Eigen/Core>

#include "tracepick/systems/analysis/simulator.h"
#include "tracepick/systems/framework/diagram_builder.h"
#include "tracepick/systems/primitives/constant_vector_source.h"
#include "tracepick/systems/primitives/gain.h"
#include "tracepick/systems/primitives/pass_through.h"
#include "tracepick/systems/primitives/zero_order_hold.h"

namespace tracepick::systems {
namespace {

constexpr int kVectorSize = 6;

// u -> PassThrough -> ... -> PassThrough -> y, `length` blocks, 6-vectors.
std::unique_ptr<Diagram> PassThroughChain(int length) {
  DiagramBuilder builder("chain");
  const System* previous = nullptr;
  for (int i = 0; i < length; ++i) {
    auto* block = builder.AddSystem<PassThrough>(kVectorSize);
    if (previous == nullptr) {
      builder.ExportInput(block->get_input_port(0), "u");
    } else {
      builder.Connect(*previous, *block);
    }
    previous = block;
  }
  builder.ExportOutput(previous->get_output_port(0), "y");
  return builder.Build();
}

// A constant feeding `length` ZeroOrderHolds in a chain, all sampling every millisecond.
std::unique_ptr<Diagram> HoldChain(int length) {
  DiagramBuilder builder("holds");
  const System* previous = builder.AddSystem<ConstantVectorSource>(Eigen::VectorXd::Ones(kVectorSize));
  for (int i = 0; i < length; ++i) {
    auto* hold = builder.AddSystem<ZeroOrderHold>(0.001, kVectorSize);
    builder.Connect(*previous, *hold);
    previous = hold;
  }
  builder.ExportOutput(previous->get_output_port(0), "y");
  return builder.Build();
}

// Evaluates the end of the chain after changing the diagram input, so every hop recomputes.
void BM_PassThroughChain(benchmark::State& state) {
  auto diagram = PassThroughChain(static_cast<int>(state.range(0)));
  auto context = diagram->CreateDefaultContext();
  const InputPort& input = diagram->get_input_port(0);
  const OutputPort& output = diagram->get_output_port(0);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(kVectorSize);
  for (auto _ : state) {
    u[0] += 1.0;
    input.FixValue(context.get(), u);
    benchmark::DoNotOptimize(output.Eval(*context).data());
  }
  if (output.Eval(*context)[0] != u[0]) state.SkipWithError("wrong result");
}
BENCHMARK(BM_PassThroughChain)->Arg(1)->Arg(3)->Arg(10);

// Evaluates a diagram output whose value is already cached.
void BM_CachedOutputEval(benchmark::State& state) {
  auto diagram = PassThroughChain(3);
  auto context = diagram->CreateDefaultContext();
  diagram->get_input_port(0).FixValue(context.get(), Eigen::VectorXd::Ones(kVectorSize));
  const OutputPort& output = diagram->get_output_port(0);
  output.Eval(*context);
  for (auto _ : state) benchmark::DoNotOptimize(output.Eval(*context).data());
}
BENCHMARK(BM_CachedOutputEval);

// Evaluates a leaf's cached output in its own context (no diagram indirection).
void BM_CachedLeafOutputEval(benchmark::State& state) {
  Gain gain(2.0, kVectorSize);
  auto context = gain.CreateDefaultContext();
  gain.get_input_port(0).FixValue(context.get(), Eigen::VectorXd::Ones(kVectorSize));
  const OutputPort& output = gain.get_output_port(0);
  output.Eval(*context);
  for (auto _ : state) benchmark::DoNotOptimize(output.Eval(*context).data());
}
BENCHMARK(BM_CachedLeafOutputEval);

// One simulator step of a diagram with N discrete blocks that all update at that step.
void BM_SimulatorStep(benchmark::State& state) {
  auto diagram = HoldChain(static_cast<int>(state.range(0)));
  Simulator simulator(*diagram);
  simulator.Initialize();
  double t = 0.0;
  for (auto _ : state) {
    t += 0.001;
    simulator.AdvanceTo(t);
  }
  state.counters["block_steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * state.range(0)), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulatorStep)->Arg(10)->Arg(100);

// Creating a default context for a diagram of N blocks.
void BM_CreateContext(benchmark::State& state) {
  auto diagram = HoldChain(static_cast<int>(state.range(0)) - 1);  // + the constant source
  for (auto _ : state) benchmark::DoNotOptimize(diagram->CreateDefaultContext());
}
BENCHMARK(BM_CreateContext)->Arg(20)->Arg(100);

}  // namespace
}  // namespace tracepick::systems

BENCHMARK_MAIN();
