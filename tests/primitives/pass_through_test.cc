#include "tracepick/systems/primitives/pass_through.h"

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

TEST(PassThroughTest, CopiesTheInput) {
  PassThrough pass(3);
  EXPECT_EQ(pass.size(), 3);
  PortHarness h(pass);
  h.Fix("u", Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(OutputNear(h, "y", Eigen::Vector3d(1, 2, 3)));
  h.Fix("u", Eigen::Vector3d(-4, 5, 0));  // a new input invalidates the cached output
  EXPECT_TRUE(OutputNear(h, "y", Eigen::Vector3d(-4, 5, 0)));
}

TEST(PassThroughTest, OutputDependsOnlyOnTheInput) {
  PassThrough pass(2);
  EXPECT_TRUE(pass.HasDirectFeedthrough(0, 0));
  const auto& prerequisites = test::OutputPrerequisites(pass, 0);
  ASSERT_EQ(prerequisites.size(), 1u);
  EXPECT_EQ(prerequisites[0], System::input_port_ticket(0));
}

TEST(PassThroughTest, RejectsBadArguments) {
  EXPECT_TRUE(test::ThrowsLogicError([] { PassThrough pass(0); }, {"PassThrough", "size must be >= 1, got 0"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { PassThrough pass(-2); }, {"PassThrough", "got -2"}));
  PassThrough pass(2);
  PortHarness h(pass);
  EXPECT_TRUE(test::ThrowsLogicError([&] { h.Fix("u", Eigen::Vector3d(1, 2, 3)); },
                                     {"input port 'u'", "size 3"}));
  EXPECT_TRUE(test::ThrowsLogicError([&] { h.EvalVector("y"); }, {"input port 'u'", "has no value"}));
}

TEST(PassThroughTest, ForwardsATimeSignalInASimulation) {
  DiagramBuilder builder;
  auto* clock = builder.AddSystem<test::ClockSource>();
  auto* pass = builder.AddSystem<PassThrough>(1);
  auto* logger = builder.AddSystem<VectorLogger>(1, 0.1);
  builder.Connect(*clock, *pass);
  builder.Connect(*pass, *logger);
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.AdvanceTo(0.5);
  const VectorLog& log = logger->GetLog(diagram->GetSubsystemContext(*logger, simulator.get_context()));
  ASSERT_EQ(log.num_samples(), 6);
  for (int i = 0; i < log.num_samples(); ++i) {
    EXPECT_NEAR(log.times()[i], 0.1 * i, 1e-12);
    EXPECT_DOUBLE_EQ(log.sample(i)[0], log.times()[i]);
  }
}

TEST(PassThroughTest, LoopThroughPassThroughsIsAnAlgebraicLoop) {
  DiagramBuilder builder;
  auto* a = builder.AddSystem<PassThrough>(1);
  auto* b = builder.AddSystem<PassThrough>(1);
  builder.Connect(*a, *b);
  builder.Connect(*b, *a);
  EXPECT_TRUE(test::ThrowsLogicError([&] { builder.Build(); }, {"algebraic loop"}));
}

}  // namespace
}  // namespace tracepick::systems
