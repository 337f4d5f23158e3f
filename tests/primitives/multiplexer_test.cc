#include "tracepick/systems/primitives/multiplexer.h"

#include <gtest/gtest.h>

#include "primitives_test_util.h"
#include "tracepick/systems/analysis/simulator.h"
#include "tracepick/systems/framework/diagram_builder.h"
#include "tracepick/systems/framework/testing/port_harness.h"
#include "tracepick/systems/primitives/constant_vector_source.h"
#include "tracepick/systems/primitives/vector_logger.h"

namespace tracepick::systems {
namespace {

using testing::OutputNear;
using testing::PortHarness;
using testing::VectorNear;

TEST(MultiplexerTest, StacksInputsInOrder) {
  Multiplexer mux({2, 1, 3});
  ASSERT_EQ(mux.num_input_ports(), 3);
  EXPECT_EQ(mux.get_input_port(0).get_name(), "u0");
  EXPECT_EQ(mux.get_input_port(1).get_name(), "u1");
  EXPECT_EQ(mux.get_input_port(2).get_name(), "u2");
  EXPECT_EQ(mux.get_input_port(2).size(), 3);
  EXPECT_EQ(mux.get_output_port(0).size(), 6);
  EXPECT_EQ(mux.output_size(), 6);
  PortHarness h(mux);
  h.Fix("u0", Eigen::Vector2d(1, 2)).Fix("u1", 3.0).Fix("u2", Eigen::Vector3d(4, 5, 6));
  Eigen::VectorXd expected(6);
  expected << 1, 2, 3, 4, 5, 6;
  EXPECT_TRUE(OutputNear(h, "y", expected));
  h.Fix("u1", -3.0);
  expected[2] = -3;
  EXPECT_TRUE(OutputNear(h, "y", expected));
}

TEST(MultiplexerTest, OutputDependsOnEveryInput) {
  Multiplexer mux({1, 2});
  EXPECT_TRUE(mux.HasDirectFeedthrough(0, 0));
  EXPECT_TRUE(mux.HasDirectFeedthrough(1, 0));
  EXPECT_EQ(mux.GetDirectFeedthroughs().size(), 2u);
}

TEST(MultiplexerTest, RejectsBadArguments) {
  EXPECT_TRUE(test::ThrowsLogicError([] { Multiplexer mux(std::vector<int>{}); },
                                     {"Multiplexer", "list of input sizes is empty"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { Multiplexer mux({2, 0}); },
                                     {"Multiplexer", "input size 1 must be >= 1, got 0"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { Multiplexer mux({-1}); }, {"Multiplexer", "input size 0", "got -1"}));
  Multiplexer mux({2, 1});
  PortHarness h(mux);
  EXPECT_TRUE(test::ThrowsLogicError([&] { h.Fix("u1", Eigen::Vector2d(1, 2)); }, {"input port 'u1'", "size 2"}));
}

TEST(MultiplexerTest, StacksSourcesInASimulation) {
  DiagramBuilder builder;
  auto* a = builder.AddSystem<ConstantVectorSource>(Eigen::Vector2d(1, 2));
  auto* clock = builder.AddSystem<test::ClockSource>();
  auto* mux = builder.AddSystem<Multiplexer>(std::vector<int>{2, 1});
  auto* logger = builder.AddSystem<VectorLogger>(3, 0.5);
  builder.Connect(a->get_output_port(0), mux->get_input_port(0));
  builder.Connect(clock->get_output_port(0), mux->get_input_port(1));
  builder.Connect(*mux, *logger);
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.AdvanceTo(1.0);
  const VectorLog& log = logger->GetLog(diagram->GetSubsystemContext(*logger, simulator.get_context()));
  ASSERT_EQ(log.num_samples(), 3);
  EXPECT_TRUE(VectorNear(log.sample(0), Eigen::Vector3d(1, 2, 0.0)));
  EXPECT_TRUE(VectorNear(log.sample(1), Eigen::Vector3d(1, 2, 0.5)));
  EXPECT_TRUE(VectorNear(log.sample(2), Eigen::Vector3d(1, 2, 1.0)));
}

}  // namespace
}  // namespace tracepick::systems
