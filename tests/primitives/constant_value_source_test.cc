#include "tracepick/systems/primitives/constant_value_source.h"

#include <string>

#include <gtest/gtest.h>

#include "primitives_test_util.h"
#include "tracepick/systems/analysis/simulator.h"
#include "tracepick/systems/framework/diagram_builder.h"
#include "tracepick/systems/framework/testing/port_harness.h"
#include "tracepick/systems/primitives/abstract_zero_order_hold.h"

namespace tracepick::systems {
namespace {

using testing::PortHarness;

struct GraspTarget {
  std::string bin;
  int item{0};
};

TEST(ConstantValueSourceTest, OutputsTheValue) {
  ConstantValueSource<std::string> source("bin-3");
  EXPECT_EQ(source.num_input_ports(), 0);
  ASSERT_EQ(source.num_output_ports(), 1);
  EXPECT_FALSE(source.get_output_port(0).is_vector());
  PortHarness h(source);
  EXPECT_EQ(h.Eval<std::string>("y"), "bin-3");
  h.SetTime(3.0);
  EXPECT_EQ(h.Eval<std::string>("y"), "bin-3");
  EXPECT_EQ(source.value(), "bin-3");
}

TEST(ConstantValueSourceTest, HoldsAStruct) {
  ConstantValueSource<GraspTarget> source(GraspTarget{"left", 7});
  PortHarness h(source);
  const GraspTarget& target = h.Eval<GraspTarget>("y");
  EXPECT_EQ(target.bin, "left");
  EXPECT_EQ(target.item, 7);
  // Asking for the wrong type names the port.
  EXPECT_TRUE(test::ThrowsLogicError([&] { h.Eval<std::string>("y"); }, {"'y'"}));
}

TEST(ConstantValueSourceTest, DependsOnNothing) {
  ConstantValueSource<int> source(5);
  const auto& prerequisites = test::OutputPrerequisites(source, 0);
  ASSERT_EQ(prerequisites.size(), 1u);
  EXPECT_EQ(prerequisites[0], System::nothing_ticket());
  EXPECT_TRUE(source.GetDirectFeedthroughs().empty());
}

TEST(ConstantValueSourceTest, FeedsAnAbstractHoldInASimulation) {
  DiagramBuilder builder;
  auto* source = builder.AddSystem<ConstantValueSource<std::string>>("pick");
  auto* hold = builder.AddSystem<AbstractZeroOrderHold<std::string>>(0.1, std::string("idle"));
  builder.Connect(*source, *hold);
  builder.ExportOutput(hold->get_output_port(0), "command");
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.Initialize();
  EXPECT_EQ(diagram->get_output_port(0).Eval<std::string>(simulator.get_context()), "idle");
  simulator.AdvanceTo(0.1);
  EXPECT_EQ(diagram->get_output_port(0).Eval<std::string>(simulator.get_context()), "pick");
}

}  // namespace
}  // namespace tracepick::systems
