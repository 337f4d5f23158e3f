#include "tracepick/systems/primitives/vector_logger.h"

#include <limits>
#include <sstream>

#include <gtest/gtest.h>

#include "primitives_test_util.h"
#include "tracepick/systems/analysis/simulator.h"
#include "tracepick/systems/framework/diagram_builder.h"
#include "tracepick/systems/framework/testing/port_harness.h"
#include "tracepick/systems/primitives/zero_order_hold.h"

namespace tracepick::systems {
namespace {

using testing::PortHarness;
using testing::VectorNear;

TEST(VectorLoggerTest, RecordsAtEachPublish) {
  VectorLogger logger(2);
  EXPECT_EQ(logger.num_output_ports(), 0);
  EXPECT_DOUBLE_EQ(logger.publish_period(), 0.0);
  PortHarness h(logger);
  EXPECT_EQ(logger.GetLog(h.context()).num_samples(), 0);
  h.Fix("u", Eigen::Vector2d(1, 2)).SetTime(0.3);
  ASSERT_TRUE(h.Publish().succeeded());
  h.Fix("u", Eigen::Vector2d(3, 4)).SetTime(0.7);
  h.Publish();
  const VectorLog& log = logger.GetLog(h.context());
  ASSERT_EQ(log.num_samples(), 2);
  EXPECT_EQ(log.times(), (std::vector<double>{0.3, 0.7}));
  EXPECT_TRUE(VectorNear(log.sample(0), Eigen::Vector2d(1, 2)));
  EXPECT_TRUE(VectorNear(log.sample(1), Eigen::Vector2d(3, 4)));
  logger.ClearLog(h.context());
  EXPECT_EQ(logger.GetLog(h.context()).num_samples(), 0);
}

TEST(VectorLoggerTest, DeclaresPerStepOrPeriodicPublish) {
  VectorLogger per_step(1);
  ASSERT_EQ(per_step.events().size(), 1u);
  EXPECT_EQ(per_step.events()[0].kind, EventKind::kPublish);
  EXPECT_EQ(per_step.events()[0].trigger, TriggerType::kPerStep);
  VectorLogger periodic(1, 0.2);
  ASSERT_EQ(periodic.events().size(), 1u);
  EXPECT_EQ(periodic.events()[0].kind, EventKind::kPublish);
  EXPECT_EQ(periodic.events()[0].trigger, TriggerType::kPeriodic);
  EXPECT_DOUBLE_EQ(periodic.events()[0].period, 0.2);
  EXPECT_DOUBLE_EQ(periodic.publish_period(), 0.2);
}

TEST(VectorLoggerTest, EachContextHasItsOwnLog) {
  VectorLogger logger(1);
  PortHarness a(logger);
  PortHarness b(logger);
  a.Fix("u", 1.0);
  b.Fix("u", 2.0);
  a.Publish();
  a.Publish();
  b.Publish();
  EXPECT_EQ(logger.GetLog(a.context()).num_samples(), 2);
  ASSERT_EQ(logger.GetLog(b.context()).num_samples(), 1);
  EXPECT_EQ(logger.GetLog(b.context()).sample(0)[0], 2.0);
  // A clone starts with an empty log: the log is not state.
  auto clone = a.context().Clone();
  EXPECT_EQ(logger.GetLog(*clone).num_samples(), 0);
  // A context of another system is rejected.
  VectorLogger other(1);
  PortHarness c(other);
  EXPECT_THROW(logger.GetLog(c.context()), std::logic_error);
}

TEST(VectorLoggerTest, LogSurvivesCacheInvalidation) {
  VectorLogger logger(1);
  PortHarness h(logger);
  h.Fix("u", 5.0);
  h.Publish();
  h.context().DisableCaching();
  h.context().EnableCaching();  // marks every cache entry stale
  h.Fix("u", 6.0);
  h.SetTime(1.0);
  EXPECT_EQ(logger.GetLog(h.context()).num_samples(), 1);
  h.Publish();
  ASSERT_EQ(logger.GetLog(h.context()).num_samples(), 2);
  EXPECT_EQ(logger.GetLog(h.context()).sample(1)[0], 6.0);
}

TEST(VectorLoggerTest, RejectsBadArguments) {
  EXPECT_TRUE(test::ThrowsLogicError([] { VectorLogger l(0); }, {"VectorLogger", "size must be >= 1, got 0"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { VectorLogger l(1, 0.0); },
                                     {"VectorLogger", "publish period must be positive and finite, got 0"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { VectorLogger l(1, std::numeric_limits<double>::infinity()); },
                                     {"VectorLogger", "publish period", "inf"}));
  VectorLogger logger(2);
  PortHarness h(logger);
  EXPECT_TRUE(test::ThrowsLogicError([&] { h.Fix("u", 1.0); }, {"input port 'u'", "size 1"}));
  EXPECT_TRUE(test::ThrowsLogicError([&] { h.Publish(); }, {"input port 'u'", "has no value"}));
}

// A per-step logger records every step: the initialization publish and each event time.
TEST(VectorLoggerTest, PerStepLoggingRecordsEveryStep) {
  DiagramBuilder builder;
  auto* clock = builder.AddSystem<test::ClockSource>();
  auto* hold = builder.AddSystem<ZeroOrderHold>(0.25, 1);  // makes steps at k * 0.25
  auto* logger = builder.AddSystem<VectorLogger>(1);
  builder.Connect(*clock, *hold);
  builder.Connect(*clock, *logger);
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.AdvanceTo(0.6);
  const VectorLog& log = logger->GetLog(diagram->GetSubsystemContext(*logger, simulator.get_context()));
  const std::vector<double> expected = {0.0, 0.25, 0.5, 0.6};
  ASSERT_EQ(log.num_samples(), 4);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(log.times()[i], expected[i], 1e-12);
    EXPECT_EQ(log.sample(i)[0], log.times()[i]);
  }
}

// A periodic logger records only at its own times, not at other systems' steps or the boundary.
TEST(VectorLoggerTest, PeriodicLoggingRecordsAtItsPeriod) {
  DiagramBuilder builder;
  auto* clock = builder.AddSystem<test::ClockSource>();
  auto* hold = builder.AddSystem<ZeroOrderHold>(0.03, 1);  // extra steps in between
  auto* logger = builder.AddSystem<VectorLogger>(1, 0.1);
  builder.Connect(*clock, *hold);
  builder.Connect(*clock, *logger);
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.AdvanceTo(0.55);
  const Context& logger_context = diagram->GetSubsystemContext(*logger, simulator.get_context());
  const VectorLog& log = logger->GetLog(logger_context);
  ASSERT_EQ(log.num_samples(), 6);  // 0, 0.1, ..., 0.5
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(log.times()[i], 0.1 * i, 1e-12);
    EXPECT_NEAR(log.sample(i)[0], 0.1 * i, 1e-12);
  }
  std::ostringstream csv;
  log.WriteCsv(csv, {"t_signal"});
  EXPECT_EQ(csv.str().substr(0, csv.str().find('\n')), "time,t_signal");

  // Clearing between runs: a second run from t = 0.55 records only its own samples (a boundary
  // that falls on a publish time is recorded).
  logger->ClearLog(logger_context);
  simulator.AdvanceTo(0.8);
  ASSERT_EQ(log.num_samples(), 3);
  EXPECT_NEAR(log.times()[0], 0.6, 1e-12);
  EXPECT_NEAR(log.times()[1], 0.7, 1e-12);
  EXPECT_NEAR(log.times()[2], 0.8, 1e-12);
}

}  // namespace
}  // namespace tracepick::systems
