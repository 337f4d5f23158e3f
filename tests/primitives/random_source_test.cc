#include "tracepick/systems/primitives/random_source.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "primitives_test_util.h"
#include "tracepick/systems/analysis/simulator.h"
#include "tracepick/systems/framework/diagram_builder.h"
#include "tracepick/systems/framework/testing/port_harness.h"
#include "tracepick/systems/primitives/vector_logger.h"

namespace tracepick::systems {
namespace {

using testing::PortHarness;
using testing::VectorNear;

constexpr double kInf = std::numeric_limits<double>::infinity();

bool AllIn(const Eigen::VectorXd& v, double min, double max) {
  return (v.array() >= min).all() && (v.array() < max).all();
}

TEST(RandomSourceTest, DefaultContextIsRandomButDeterministic) {
  RandomSource source(4, RandomSource::Uniform{-1.0, 1.0}, 0.1);
  EXPECT_EQ(source.size(), 4);
  EXPECT_EQ(source.num_input_ports(), 0);
  EXPECT_EQ(source.distribution(), RandomSource::Distribution::kUniform);
  EXPECT_EQ(source.default_seed(), RandomSource::kDefaultSeed);
  PortHarness a(source);
  PortHarness b(source);
  const Eigen::VectorXd y = a.EvalVector("y");
  EXPECT_TRUE(AllIn(y, -1.0, 1.0)) << y.transpose();
  EXPECT_GT((y.array() - y[0]).abs().maxCoeff(), 0.0) << "the elements are independent draws";
  EXPECT_TRUE(VectorNear(b.EvalVector("y"), y, 0.0));

  RandomSource reseeded(4, RandomSource::Uniform{-1.0, 1.0}, 0.1, 1234);
  PortHarness c(reseeded);
  EXPECT_FALSE(VectorNear(c.EvalVector("y"), y));
}

TEST(RandomSourceTest, EachUpdateDrawsANewSample) {
  RandomSource source(2, RandomSource::Uniform{5.0, 6.0}, 0.1);
  PortHarness h(source);
  Eigen::VectorXd previous = h.EvalVector("y");
  for (int i = 0; i < 50; ++i) {
    ASSERT_TRUE(h.UnrestrictedUpdate().succeeded());
    const Eigen::VectorXd y = h.EvalVector("y");
    EXPECT_TRUE(AllIn(y, 5.0, 6.0)) << y.transpose();
    EXPECT_FALSE(VectorNear(y, previous)) << "update " << i;
    previous = y;
  }
  // The engine is state: a cloned context holds the same sample and continues the same sequence.
  auto clone = h.context().Clone();
  EXPECT_TRUE(VectorNear(source.get_output_port(0).Eval(*clone), previous, 0.0));
  Simulator simulator(source, std::move(clone));
  simulator.AdvanceTo(0.1);  // one periodic update, at t = 0
  h.UnrestrictedUpdate();
  EXPECT_TRUE(VectorNear(source.get_output_port(0).Eval(simulator.get_context()), h.EvalVector("y"), 0.0));
  // And a fresh default context replays it.
  PortHarness replay(source);
  for (int i = 0; i < 51; ++i) replay.UnrestrictedUpdate();
  EXPECT_TRUE(VectorNear(replay.EvalVector("y"), h.EvalVector("y"), 0.0));
}

TEST(RandomSourceTest, SetRandomContextReseedsFromTheGenerator) {
  RandomSource source(3, RandomSource::Gaussian{0.0, 1.0}, 0.1);
  const Eigen::VectorXd default_sample = PortHarness(source).EvalVector("y");
  const auto sample_with_seed = [&](std::uint64_t seed) {
    auto context = source.CreateDefaultContext();
    RandomGenerator generator(seed);
    source.SetRandomContext(context.get(), &generator);
    return Eigen::VectorXd(source.get_output_port(0).Eval(*context));
  };
  const Eigen::VectorXd a = sample_with_seed(7);
  EXPECT_TRUE(VectorNear(sample_with_seed(7), a, 0.0));
  EXPECT_FALSE(VectorNear(sample_with_seed(8), a));
  EXPECT_FALSE(VectorNear(a, default_sample));
  // SetDefaultContext goes back to the default seed.
  auto context = source.CreateDefaultContext();
  RandomGenerator generator(7);
  source.SetRandomContext(context.get(), &generator);
  source.SetDefaultContext(context.get());
  EXPECT_TRUE(VectorNear(source.get_output_port(0).Eval(*context), default_sample, 0.0));
}

TEST(RandomSourceTest, OutputDependsOnlyOnState) {
  RandomSource source(1, RandomSource::Uniform{}, 0.1);
  EXPECT_TRUE(source.GetDirectFeedthroughs().empty());
  const auto& prerequisites = test::OutputPrerequisites(source, 0);
  ASSERT_EQ(prerequisites.size(), 1u);
  EXPECT_EQ(prerequisites[0], System::discrete_state_ticket());
  ASSERT_EQ(source.events().size(), 1u);
  EXPECT_EQ(source.events()[0].kind, EventKind::kUnrestrictedUpdate);
  EXPECT_EQ(source.events()[0].trigger, TriggerType::kPeriodic);
  EXPECT_DOUBLE_EQ(source.events()[0].period, 0.1);
  // Time alone does not change the sample.
  PortHarness h(source);
  const Eigen::VectorXd y = h.EvalVector("y");
  h.SetTime(10.0);
  EXPECT_TRUE(VectorNear(h.EvalVector("y"), y, 0.0));
}

TEST(RandomSourceTest, RejectsBadArguments) {
  using U = RandomSource::Uniform;
  using G = RandomSource::Gaussian;
  EXPECT_TRUE(test::ThrowsLogicError([] { RandomSource s(0, U{}, 0.1); }, {"RandomSource", "size must be >= 1, got 0"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { RandomSource s(1, U{}, 0.0); },
                                     {"RandomSource", "sample period must be positive and finite, got 0"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { RandomSource s(1, G{}, kInf); }, {"RandomSource", "sample period", "inf"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { RandomSource s(1, G{}, -1.0); }, {"RandomSource", "sample period", "-1"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { RandomSource s(1, U{2.0, 2.0}, 0.1); },
                                     {"RandomSource", "min < max", "min = 2, max = 2"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { RandomSource s(1, U{3.0, 1.0}, 0.1); }, {"RandomSource", "min < max"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { RandomSource s(1, U{0.0, kInf}, 0.1); },
                                     {"RandomSource", "bounds must be finite", "max = inf"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { RandomSource s(1, U{std::nan(""), 1.0}, 0.1); },
                                     {"RandomSource", "bounds must be finite", "min = nan"}));
  const double big = std::numeric_limits<double>::max();
  EXPECT_TRUE(test::ThrowsLogicError([&] { RandomSource s(1, U{-big, big}, 0.1); }, {"RandomSource", "finite"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { RandomSource s(1, G{0.0, -0.5}, 0.1); },
                                     {"RandomSource", "stddev must be finite and >= 0, got -0.5"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { RandomSource s(1, G{kInf, 1.0}, 0.1); },
                                     {"RandomSource", "mean must be finite, got inf"}));
  // stddev 0 is allowed: a constant at the mean.
  RandomSource constant(2, G{3.0, 0.0}, 0.1);
  PortHarness h(constant);
  EXPECT_TRUE(VectorNear(h.EvalVector("y"), Eigen::Vector2d(3.0, 3.0), 0.0));
}

// Simulates RandomSource -> per-step logger for `num_samples` samples from a context
// randomized with `seed` (or the default context for seed 0).
VectorLog SimulateSamples(const RandomSource::Gaussian* gaussian, const RandomSource::Uniform* uniform, int size,
                          int num_samples, std::uint64_t seed) {
  constexpr double kPeriod = 0.01;
  DiagramBuilder builder;
  RandomSource* source = gaussian != nullptr ? builder.AddSystem<RandomSource>(size, *gaussian, kPeriod)
                                             : builder.AddSystem<RandomSource>(size, *uniform, kPeriod);
  auto* logger = builder.AddSystem<VectorLogger>(size);
  builder.Connect(*source, *logger);
  auto diagram = builder.Build();
  auto context = diagram->CreateDefaultContext();
  if (seed != 0) {
    RandomGenerator generator(seed);
    diagram->SetRandomContext(context.get(), &generator);
  }
  Simulator simulator(*diagram, std::move(context));
  simulator.AdvanceTo(kPeriod * (num_samples - 1));
  return logger->GetLog(diagram->GetSubsystemContext(*logger, simulator.get_context()));
}

TEST(RandomSourceTest, SameSeedSameSequenceDifferentSeedDifferent) {
  const RandomSource::Uniform uniform{-2.0, 3.0};
  const VectorLog a = SimulateSamples(nullptr, &uniform, 2, 200, 42);
  const VectorLog b = SimulateSamples(nullptr, &uniform, 2, 200, 42);
  const VectorLog c = SimulateSamples(nullptr, &uniform, 2, 200, 43);
  ASSERT_EQ(a.num_samples(), 200);
  ASSERT_EQ(c.num_samples(), 200);
  EXPECT_EQ(a.times(), b.times());
  EXPECT_TRUE(a.data() == b.data());
  int equal = 0;
  for (int i = 0; i < 200; ++i) equal += a.sample(i) == c.sample(i) ? 1 : 0;
  EXPECT_EQ(equal, 0);
  // Held between updates: consecutive logged samples (one per period) all differ.
  for (int i = 1; i < 200; ++i) EXPECT_NE(a.sample(i)[0], a.sample(i - 1)[0]) << i;
  // The default context (no randomization) is deterministic too.
  EXPECT_TRUE(SimulateSamples(nullptr, &uniform, 2, 50, 0).data() == SimulateSamples(nullptr, &uniform, 2, 50, 0).data());
}

TEST(RandomSourceTest, UniformSamplesStayInRangeAndFillIt) {
  const RandomSource::Uniform uniform{-2.0, 3.0};
  const VectorLog log = SimulateSamples(nullptr, &uniform, 2, 2000, 11);
  ASSERT_EQ(log.num_samples(), 2000);
  const Eigen::MatrixXd data = log.data();
  EXPECT_GE(data.minCoeff(), -2.0);
  EXPECT_LT(data.maxCoeff(), 3.0);
  EXPECT_LT(data.minCoeff(), -1.9);  // 4000 draws reach both ends of the interval
  EXPECT_GT(data.maxCoeff(), 2.9);
  EXPECT_NEAR(data.mean(), 0.5, 0.1);  // standard error about 0.023
}

TEST(RandomSourceTest, GaussianSampleMeanAndStddev) {
  const RandomSource::Gaussian gaussian{2.0, 0.5};
  const VectorLog log = SimulateSamples(&gaussian, nullptr, 1, 2000, 5);
  ASSERT_EQ(log.num_samples(), 2000);
  const Eigen::VectorXd x = log.data().row(0).transpose();
  const double mean = x.mean();
  const double stddev = std::sqrt((x.array() - mean).square().sum() / (x.size() - 1));
  EXPECT_NEAR(mean, 2.0, 0.05);     // standard error about 0.011
  EXPECT_NEAR(stddev, 0.5, 0.05);   // standard error about 0.008
  EXPECT_GT(x.maxCoeff(), 2.0 + 2 * 0.5);  // tails are reached
  EXPECT_LT(x.minCoeff(), 2.0 - 2 * 0.5);
}

}  // namespace
}  // namespace tracepick::systems
