#include "tracepick/systems/primitives/abstract_pass_through.h"

#include <string>

#include <gtest/gtest.h>

#include "primitives_test_util.h"
#include "tracepick/systems/analysis/simulator.h"
#include "tracepick/systems/framework/diagram_builder.h"
#include "tracepick/systems/framework/testing/port_harness.h"

namespace tracepick::systems {
namespace {

using testing::PortHarness;

TEST(AbstractPassThroughTest, CopiesTheInput) {
  AbstractPassThrough<std::string> pass;
  EXPECT_FALSE(pass.get_input_port(0).is_vector());
  EXPECT_FALSE(pass.get_output_port(0).is_vector());
  PortHarness h(pass);
  h.Fix("u", std::string("gripper open"));
  EXPECT_EQ(h.Eval<std::string>("y"), "gripper open");
  h.Fix("u", std::string("gripper closed"));
  EXPECT_EQ(h.Eval<std::string>("y"), "gripper closed");
}

TEST(AbstractPassThroughTest, OutputDependsOnlyOnTheInput) {
  AbstractPassThrough<int> pass;
  EXPECT_TRUE(pass.HasDirectFeedthrough(0, 0));
  const auto& prerequisites = test::OutputPrerequisites(pass, 0);
  ASSERT_EQ(prerequisites.size(), 1u);
  EXPECT_EQ(prerequisites[0], System::input_port_ticket(0));
}

TEST(AbstractPassThroughTest, RejectsAValueOfTheWrongType) {
  AbstractPassThrough<int> pass;
  PortHarness h(pass);
  EXPECT_TRUE(test::ThrowsLogicError([&] { h.Fix("u", std::string("three")); }, {"input port 'u'"}));
}

TEST(AbstractPassThroughTest, ForwardsATimeSignalInASimulation) {
  DiagramBuilder builder;
  auto* ticks = builder.AddSystem<test::TickSource>(0.1);
  auto* pass = builder.AddSystem<AbstractPassThrough<int>>();
  builder.Connect(*ticks, *pass);
  builder.ExportOutput(pass->get_output_port(0), "ticks");
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.Initialize();
  EXPECT_EQ(diagram->get_output_port(0).Eval<int>(simulator.get_context()), 0);
  simulator.AdvanceTo(0.3);
  EXPECT_EQ(diagram->get_output_port(0).Eval<int>(simulator.get_context()), 3);
}

}  // namespace
}  // namespace tracepick::systems
