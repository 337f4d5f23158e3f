#include "tracepick/systems/primitives/demultiplexer.h"

#include <gtest/gtest.h>

#include "primitives_test_util.h"
#include "tracepick/systems/analysis/simulator.h"
#include "tracepick/systems/framework/diagram_builder.h"
#include "tracepick/systems/framework/testing/port_harness.h"
#include "tracepick/systems/primitives/multiplexer.h"
#include "tracepick/systems/primitives/vector_logger.h"

namespace tracepick::systems {
namespace {

using testing::OutputNear;
using testing::PortHarness;
using testing::VectorNear;

TEST(DemultiplexerTest, SplitsTheInput) {
  Demultiplexer demux({1, 3, 2});
  EXPECT_EQ(demux.input_size(), 6);
  EXPECT_EQ(demux.get_input_port(0).size(), 6);
  ASSERT_EQ(demux.num_output_ports(), 3);
  EXPECT_EQ(demux.get_output_port(0).get_name(), "y0");
  EXPECT_EQ(demux.get_output_port(1).get_name(), "y1");
  EXPECT_EQ(demux.get_output_port(2).get_name(), "y2");
  PortHarness h(demux);
  Eigen::VectorXd u(6);
  u << 10, 20, 30, 40, 50, 60;
  h.Fix("u", u);
  EXPECT_TRUE(OutputNear(h, "y0", Eigen::VectorXd::Constant(1, 10)));
  EXPECT_TRUE(OutputNear(h, "y1", Eigen::Vector3d(20, 30, 40)));
  EXPECT_TRUE(OutputNear(h, "y2", Eigen::Vector2d(50, 60)));
}

TEST(DemultiplexerTest, EveryOutputDependsOnlyOnTheInput) {
  Demultiplexer demux({2, 2});
  EXPECT_TRUE(demux.HasDirectFeedthrough(0, 0));
  EXPECT_TRUE(demux.HasDirectFeedthrough(0, 1));
  for (int i = 0; i < 2; ++i) {
    const auto& prerequisites = test::OutputPrerequisites(demux, i);
    ASSERT_EQ(prerequisites.size(), 1u);
    EXPECT_EQ(prerequisites[0], System::input_port_ticket(0));
  }
}

TEST(DemultiplexerTest, RejectsBadArguments) {
  EXPECT_TRUE(test::ThrowsLogicError([] { Demultiplexer demux(std::vector<int>{}); },
                                     {"Demultiplexer", "list of output sizes is empty"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { Demultiplexer demux({3, 1, -2}); },
                                     {"Demultiplexer", "output size 2 must be >= 1, got -2"}));
  Demultiplexer demux({1, 1});
  PortHarness h(demux);
  EXPECT_TRUE(test::ThrowsLogicError([&] { h.Fix("u", Eigen::Vector3d(1, 2, 3)); }, {"input port 'u'", "size 3"}));
}

// Mux -> Demux round trip inside a simulated diagram, with a time signal in the middle slot.
TEST(DemultiplexerTest, UndoesAMultiplexerInASimulation) {
  DiagramBuilder builder;
  auto* clock = builder.AddSystem<test::ClockSource>();
  auto* mux = builder.AddSystem<Multiplexer>(std::vector<int>{1, 1});
  auto* demux = builder.AddSystem<Demultiplexer>(std::vector<int>{1, 1});
  auto* first = builder.AddSystem<VectorLogger>(1, 0.25);
  auto* second = builder.AddSystem<VectorLogger>(1, 0.25);
  builder.Connect(clock->get_output_port(0), mux->get_input_port(0));
  builder.ExportInput(mux->get_input_port(1), "constant");
  builder.Connect(*mux, *demux);
  builder.Connect(demux->get_output_port(0), first->get_input_port(0));
  builder.Connect(demux->get_output_port(1), second->get_input_port(0));
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  diagram->get_input_port(0).FixValue(&simulator.get_mutable_context(), 9.0);
  simulator.AdvanceTo(0.5);
  const VectorLog& a = first->GetLog(diagram->GetSubsystemContext(*first, simulator.get_context()));
  const VectorLog& b = second->GetLog(diagram->GetSubsystemContext(*second, simulator.get_context()));
  ASSERT_EQ(a.num_samples(), 3);
  ASSERT_EQ(b.num_samples(), 3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(a.sample(i)[0], 0.25 * i, 1e-12);
    EXPECT_EQ(b.sample(i)[0], 9.0);
  }
}

}  // namespace
}  // namespace tracepick::systems
