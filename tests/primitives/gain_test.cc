#include "tracepick/systems/primitives/gain.h"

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

using testing::OutputNear;
using testing::PortHarness;

TEST(GainTest, ScalarGain) {
  Gain gain(2.0, 3);
  EXPECT_EQ(gain.size(), 3);
  EXPECT_TRUE(testing::VectorNear(gain.k(), Eigen::Vector3d::Constant(2.0)));
  PortHarness h(gain);
  h.Fix("u", Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(OutputNear(h, "y", Eigen::Vector3d(2, 4, 6)));
  h.Fix("u", Eigen::Vector3d(-1, 0, 0.5));
  EXPECT_TRUE(OutputNear(h, "y", Eigen::Vector3d(-2, 0, 1)));
}

TEST(GainTest, DiagonalGain) {
  Gain gain(Eigen::Vector3d(1.0, -2.0, 0.5));
  EXPECT_EQ(gain.size(), 3);
  PortHarness h(gain);
  h.Fix("u", Eigen::Vector3d(4, 4, 4));
  EXPECT_TRUE(OutputNear(h, "y", Eigen::Vector3d(4, -8, 2)));
}

TEST(GainTest, OutputDependsOnlyOnTheInput) {
  Gain gain(3.0, 2);
  EXPECT_TRUE(gain.HasDirectFeedthrough(0, 0));
  const auto& prerequisites = test::OutputPrerequisites(gain, 0);
  ASSERT_EQ(prerequisites.size(), 1u);
  EXPECT_EQ(prerequisites[0], System::input_port_ticket(0));
}

TEST(GainTest, RejectsBadArguments) {
  EXPECT_TRUE(test::ThrowsLogicError([] { Gain g(1.0, 0); }, {"Gain", "size must be >= 1, got 0"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { Gain g(std::nan(""), 2); }, {"Gain", "gain must be finite, got nan"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { Gain g(Eigen::VectorXd(0)); },
                                     {"Gain", "gain vector size must be >= 1, got 0"}));
  EXPECT_TRUE(test::ThrowsLogicError(
      [] { Gain g(Eigen::Vector2d(1.0, std::numeric_limits<double>::infinity())); },
      {"Gain", "gain element 1 must be finite, got inf"}));
  Gain gain(1.0, 2);
  PortHarness h(gain);
  EXPECT_TRUE(test::ThrowsLogicError([&] { h.Fix("u", 1.0); }, {"input port 'u'", "size 1"}));
}

TEST(GainTest, ScalesATimeSignalInASimulation) {
  DiagramBuilder builder;
  auto* clock = builder.AddSystem<test::ClockSource>();
  auto* gain = builder.AddSystem<Gain>(-3.0, 1);
  auto* logger = builder.AddSystem<VectorLogger>(1, 0.5);
  builder.Connect(*clock, *gain);
  builder.Connect(*gain, *logger);
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.AdvanceTo(1.0);
  const VectorLog& log = logger->GetLog(diagram->GetSubsystemContext(*logger, simulator.get_context()));
  ASSERT_EQ(log.num_samples(), 3);
  EXPECT_DOUBLE_EQ(log.sample(0)[0], 0.0);
  EXPECT_DOUBLE_EQ(log.sample(1)[0], -1.5);
  EXPECT_DOUBLE_EQ(log.sample(2)[0], -3.0);
}

TEST(GainTest, FeedbackThroughAGainAloneIsAnAlgebraicLoop) {
  DiagramBuilder builder("loop");
  auto* gain = builder.AddSystem<Gain>(0.5, 1);
  builder.Connect(*gain, *gain);
  EXPECT_TRUE(test::ThrowsLogicError([&] { builder.Build(); }, {"algebraic loop", "'u'", "'y'"}));
}

}  // namespace
}  // namespace tracepick::systems
