#include "tracepick/systems/analysis/monte_carlo.h"

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/diagram_builder.h"
#include "tracepick/systems/framework/leaf_system.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::systems {
namespace {

struct Record {
  double value{0.0};
  std::int64_t index{0};
  bool operator==(const Record& o) const { return value == o.value && index == o.index; }
};

Record Trial(const TrialInfo& info) {
  if (info.index % 5 == 3) throw std::runtime_error("gripper jammed in trial " + std::to_string(info.index));
  RandomGenerator generator(info.seed);
  double sum = 0.0;
  for (int i = 0; i < 100; ++i) sum += generator.Uniform();
  return {sum, info.index};
}

template <typename R>
void ExpectSame(const std::vector<TrialResult<R>>& a, const std::vector<TrialResult<R>>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].index, b[i].index);
    EXPECT_EQ(a[i].seed, b[i].seed);
    EXPECT_EQ(a[i].ok(), b[i].ok());
    EXPECT_EQ(a[i].error, b[i].error);
    if (a[i].ok() && b[i].ok()) {
      EXPECT_TRUE(*a[i].record == *b[i].record) << "trial " << i;
    }
  }
}

TEST(MonteCarloTest, ResultsDoNotDependOnTheThreadCount) {
  MonteCarloOptions options{40, 1234, 1};
  const auto one = RunMonteCarlo<Record>(options, Trial);
  options.num_threads = 2;
  const auto two = RunMonteCarlo<Record>(options, Trial);
  options.num_threads = 7;
  const auto seven = RunMonteCarlo<Record>(options, Trial);
  ExpectSame(one, two);
  ExpectSame(one, seven);
  EXPECT_NE(one[0].record->value, one[1].record->value);
}

TEST(MonteCarloTest, ATrialCanBeReplayedAlone) {
  const auto all = RunMonteCarlo<Record>({20, 99, 2}, Trial);
  const auto replay = RunTrial<Record>(99, 11, Trial);
  EXPECT_EQ(replay.seed, all[11].seed);
  EXPECT_EQ(replay.seed, DeriveSeed(99, 11));
  EXPECT_TRUE(*replay.record == *all[11].record);
  const auto other_base = RunTrial<Record>(100, 11, Trial);
  EXPECT_NE(other_base.record->value, replay.record->value);
}

TEST(MonteCarloTest, AThrowingTrialIsRecordedAndTheRunGoesOn) {
  const auto results = RunMonteCarlo<Record>({10, 5, 2}, Trial);
  ASSERT_EQ(results.size(), 10u);
  for (const auto& result : results) {
    if (result.index % 5 == 3) {
      EXPECT_FALSE(result.ok());
      EXPECT_EQ(result.error, "gripper jammed in trial " + std::to_string(result.index));
    } else {
      EXPECT_TRUE(result.ok()) << result.error;
      EXPECT_EQ(result.record->index, result.index);
    }
  }
}

TEST(MonteCarloTest, ANonStandardExceptionIsRecordedToo) {
  const auto result = RunTrial<Record>(0, 0, [](const TrialInfo&) -> Record { throw 42; });
  EXPECT_FALSE(result.ok());
  EXPECT_NE(result.error.find("unknown exception"), std::string::npos);
}

TEST(MonteCarloTest, ResultsStreamToTheCallerOncePerTrial) {
  std::multiset<std::int64_t> seen;
  int failures = 0;
  const auto results = RunMonteCarlo<Record>({25, 3, 2}, Trial, [&](const TrialResult<Record>& r) {
    seen.insert(r.index);  // calls are serialized: no lock needed here
    failures += r.ok() ? 0 : 1;
  });
  EXPECT_EQ(seen.size(), 25u);
  for (std::int64_t i = 0; i < 25; ++i) EXPECT_EQ(seen.count(i), 1u);
  EXPECT_EQ(failures, 5);
}

TEST(MonteCarloTest, StreamingGivesTheSameResultsAndKeepsNone) {
  const auto all = RunMonteCarlo<Record>({30, 8, 2}, Trial);
  std::vector<TrialResult<Record>> streamed(30);
  int calls = 0;
  StreamMonteCarlo<Record>({30, 8, 2}, Trial, [&](const TrialResult<Record>& r) {
    ++calls;
    streamed[static_cast<size_t>(r.index)] = r;
  });
  EXPECT_EQ(calls, 30);
  ExpectSame(all, streamed);
  TRACEPICK_EXPECT_THROWS_MESSAGE(
      StreamMonteCarlo<Record>({4, 0, 2}, Trial, [](const TrialResult<Record>&) { throw std::runtime_error("disk full"); }),
      std::runtime_error, "disk full");
  TRACEPICK_EXPECT_THROWS_MESSAGE(StreamMonteCarlo<Record>({4, 0, 2}, Trial, nullptr), std::invalid_argument,
                                  "on_result is empty");
}

TEST(MonteCarloTest, BadOptionsAndCallbackErrorsAreReported) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(RunMonteCarlo<Record>({-1, 0, 1}, Trial), std::logic_error,
                                  "num_trials must be >= 0, got -1");
  TRACEPICK_EXPECT_THROWS_MESSAGE(RunMonteCarlo<Record>({1, 0, -2}, Trial), std::logic_error,
                                  "num_threads must be >= 0");
  EXPECT_TRUE(RunMonteCarlo<Record>({0, 0, 2}, Trial).empty());
  TRACEPICK_EXPECT_THROWS_MESSAGE(
      RunMonteCarlo<Record>({4, 0, 2}, Trial, [](const TrialResult<Record>&) { throw std::runtime_error("disk full"); }),
      std::runtime_error, "disk full");
}

// A block whose initial state is drawn from the trial's generator.
class RandomStart final : public LeafSystem {
 public:
  RandomStart() {
    DeclareDiscreteState(1);
    DeclareStateOutputPort("x", 0);
    DeclarePeriodicDiscreteUpdateEvent(0.1, 0.0, &RandomStart::Double);
  }

 private:
  void SetRandomState(const Context&, State* state, RandomGenerator* generator) const override {
    state->get_mutable_discrete_value(0)[0] = generator->Gaussian();
  }
  void Double(const Context& c, DiscreteValues* next) const { next->get_mutable_value(0) = 2 * c.get_discrete_state(0); }
};

TEST(MonteCarloTest, SimulationTrialsAreSeededFromTheTrialOnly) {
  DiagramBuilder builder("random");
  auto* a = builder.AddNamedSystem<RandomStart>("a");
  auto* b = builder.AddNamedSystem<RandomStart>("b");
  builder.ExportOutput(a->get_output_port(0), "a");
  builder.ExportOutput(b->get_output_port(0), "b");
  auto diagram = builder.Build();
  using Pair = std::pair<double, double>;
  const auto trial = MakeSimulationTrial<Pair>(*diagram, 0.3, [&](const Context& c, const SimulatorStatus& status) {
    EXPECT_FALSE(status.reached_termination());
    return Pair{diagram->get_output_port(0).Eval(c)[0], diagram->get_output_port(1).Eval(c)[0]};
  });
  const auto serial = RunMonteCarlo<Pair>({12, 7, 1}, trial);
  const auto parallel = RunMonteCarlo<Pair>({12, 7, 2}, trial);
  for (int i = 0; i < 12; ++i) {
    ASSERT_TRUE(serial[i].ok()) << serial[i].error;
    EXPECT_EQ(*serial[i].record, *parallel[i].record);
    EXPECT_NE(serial[i].record->first, serial[i].record->second);  // each block draws its own value
  }
  EXPECT_NE(serial[0].record->first, serial[1].record->first);
  // Replay of trial 5 alone; the state was doubled three times (updates at 0, 0.1, 0.2).
  const auto replay = RunTrial<Pair>(7, 5, trial);
  EXPECT_EQ(*replay.record, *serial[5].record);
  RandomGenerator generator(DeriveSeed(7, 5));
  EXPECT_DOUBLE_EQ(replay.record->first, 8 * generator.Gaussian());
}

}  // namespace
}  // namespace tracepick::systems
