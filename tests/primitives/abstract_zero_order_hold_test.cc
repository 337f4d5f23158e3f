#include "tracepick/systems/primitives/abstract_zero_order_hold.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "primitives_test_util.h"
#include "tracepick/systems/analysis/simulator.h"
#include "tracepick/systems/framework/diagram_builder.h"
#include "tracepick/systems/framework/testing/port_harness.h"

namespace tracepick::systems {
namespace {

using testing::PortHarness;

TEST(AbstractZeroOrderHoldTest, HoldsTheInitialValueUntilSampled) {
  AbstractZeroOrderHold<std::string> hold(0.1, "none");
  PortHarness h(hold);
  h.Fix("u", std::string("a"));
  EXPECT_EQ(h.Eval<std::string>("y"), "none");
  ASSERT_TRUE(h.UnrestrictedUpdate().succeeded());
  EXPECT_EQ(h.Eval<std::string>("y"), "a");
  h.Fix("u", std::string("b"));
  EXPECT_EQ(h.Eval<std::string>("y"), "a");
  h.DiscreteUpdate();  // the hold uses an unrestricted update: a discrete update changes nothing
  EXPECT_EQ(h.Eval<std::string>("y"), "a");
  h.UnrestrictedUpdate();
  EXPECT_EQ(h.Eval<std::string>("y"), "b");
}

TEST(AbstractZeroOrderHoldTest, DeclaresOnePeriodicUnrestrictedUpdate) {
  AbstractZeroOrderHold<int> hold(0.2, 0, 0.1);
  ASSERT_EQ(hold.events().size(), 1u);
  EXPECT_EQ(hold.events()[0].kind, EventKind::kUnrestrictedUpdate);
  EXPECT_EQ(hold.events()[0].trigger, TriggerType::kPeriodic);
  EXPECT_DOUBLE_EQ(hold.events()[0].period, 0.2);
  EXPECT_DOUBLE_EQ(hold.events()[0].offset, 0.1);
}

TEST(AbstractZeroOrderHoldTest, OutputDependsOnlyOnState) {
  AbstractZeroOrderHold<int> hold(0.1);
  EXPECT_FALSE(hold.HasDirectFeedthrough(0, 0));
  const auto& prerequisites = test::OutputPrerequisites(hold, 0);
  ASSERT_EQ(prerequisites.size(), 1u);
  EXPECT_EQ(prerequisites[0], System::abstract_state_ticket());
}

TEST(AbstractZeroOrderHoldTest, RejectsBadArguments) {
  EXPECT_TRUE(test::ThrowsLogicError([] { AbstractZeroOrderHold<int> h(0.0); },
                                     {"AbstractZeroOrderHold", "period must be positive and finite, got 0"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { AbstractZeroOrderHold<int> h(std::nan("")); },
                                     {"AbstractZeroOrderHold", "period", "nan"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { AbstractZeroOrderHold<int> h(0.1, 0, -0.1); },
                                     {"AbstractZeroOrderHold", "offset must be finite and >= 0, got -0.1"}));
  AbstractZeroOrderHold<int> hold(0.1);
  PortHarness h(hold);
  EXPECT_TRUE(test::ThrowsLogicError([&] { h.Fix("u", std::string("x")); }, {"input port 'u'"}));
}

TEST(AbstractZeroOrderHoldTest, SamplesATimeSignalInASimulation) {
  DiagramBuilder builder;
  auto* ticks = builder.AddSystem<test::TickSource>(0.1);
  auto* hold = builder.AddSystem<AbstractZeroOrderHold<int>>(0.1, -1);
  builder.Connect(*ticks, *hold);
  builder.ExportOutput(hold->get_output_port(0), "held");
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  const auto held = [&] { return diagram->get_output_port(0).Eval<int>(simulator.get_context()); };
  simulator.Initialize();
  EXPECT_EQ(held(), -1);
  simulator.AdvanceTo(0.1);
  EXPECT_EQ(held(), 0);  // sampled at t = 0
  simulator.AdvanceTo(0.2);
  EXPECT_EQ(held(), 1);
  simulator.AdvanceTo(0.35);
  EXPECT_EQ(held(), 3);  // sampled at t = 0.3
  EXPECT_EQ(simulator.get_num_unrestricted_updates(), 4);
}

}  // namespace
}  // namespace tracepick::systems
