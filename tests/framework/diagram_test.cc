#include "tracepick/systems/framework/diagram.h"

#include <atomic>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/diagram_builder.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/framework/testing/port_harness.h"
#include "tracepick/tests/framework/test_systems.h"

namespace tracepick::systems {
namespace {

using test::Accumulator;
using test::CountingGain;
using test::Suffixer;

// outer: u -> [inner: u -> g2 (x2) -> y] -> g3 (x3) -> y ; u also fans out to g5 (x5) -> z
struct Nested {
  std::unique_ptr<Diagram> diagram;
  const CountingGain* g2{};
  const CountingGain* g3{};
  const CountingGain* g5{};
  const Diagram* inner{};
  std::atomic<int> calls{0};

  Nested() {
    DiagramBuilder inner_builder("inner");
    g2 = inner_builder.AddNamedSystem<CountingGain>("g2", 2.0, 2, &calls);
    inner_builder.ExportInput(g2->get_input_port(0), "u");
    inner_builder.ExportOutput(g2->get_output_port(0), "y");
    DiagramBuilder builder("outer");
    inner = builder.AddSystem(inner_builder.Build());
    g3 = builder.AddNamedSystem<CountingGain>("g3", 3.0, 2, &calls);
    g5 = builder.AddNamedSystem<CountingGain>("g5", 5.0, 2, &calls);
    builder.Connect(*inner, *g3);
    builder.ExportInput(inner->get_input_port(0), "u");
    builder.ConnectInput("u", g5->get_input_port(0));
    builder.ExportOutput(g3->get_output_port(0), "y");
    builder.ExportOutput(g5->get_output_port(0), "z");
    diagram = builder.Build();
  }
};

TEST(DiagramTest, EvaluatesThroughNestedDiagramsAndFanOut) {
  Nested n;
  testing::PortHarness h(*n.diagram);
  h.Fix("u", Eigen::Vector2d(1, -2));
  EXPECT_TRUE(testing::OutputNear(h, "y", Eigen::Vector2d(6, -12)));
  EXPECT_TRUE(testing::OutputNear(h, "z", Eigen::Vector2d(5, -10)));
  EXPECT_EQ(n.g2->GetPathName(), "::outer::inner::g2");
  EXPECT_EQ(n.diagram->num_subsystems(), 3);
  EXPECT_EQ(&n.diagram->GetSubsystemByName("g3"), n.g3);
  TRACEPICK_EXPECT_THROWS_MESSAGE(n.diagram->GetSubsystemByName("g4"), std::logic_error,
                                  "no subsystem named 'g4'; its subsystems are 'inner', 'g3', 'g5'");
  EXPECT_TRUE(n.diagram->HasDirectFeedthrough(0, 0));
  EXPECT_TRUE(n.diagram->HasDirectFeedthrough(0, 1));
}

TEST(DiagramTest, InvalidationReachesOnlyWhatDependsOnTheChange) {
  Nested n;
  auto context = n.diagram->CreateDefaultContext();
  n.diagram->get_input_port(0).FixValue(context.get(), Eigen::Vector2d(1, 1));
  n.diagram->get_output_port(0).Eval(*context);
  EXPECT_EQ(n.calls, 2);  // g2, g3
  n.diagram->get_output_port(0).Eval(*context);
  n.diagram->get_output_port(0).Eval(*context);
  EXPECT_EQ(n.calls, 2);  // cached
  n.diagram->get_output_port(1).Eval(*context);
  EXPECT_EQ(n.calls, 3);  // g5
  n.diagram->get_input_port(0).FixValue(context.get(), Eigen::Vector2d(2, 2));
  EXPECT_EQ(n.diagram->get_output_port(0).Eval(*context), Eigen::Vector2d(12, 12));
  EXPECT_EQ(n.calls, 5);
  // A subsystem output is cached in the subsystem's context too.
  const Context& g2_context = n.diagram->GetSubsystemContext(*n.g2, *context);
  EXPECT_EQ(n.g2->get_output_port(0).Eval(g2_context), Eigen::Vector2d(4, 4));
  EXPECT_EQ(n.calls, 5);
}

TEST(DiagramTest, SubsystemStateIsReachedThroughItsContext) {
  DiagramBuilder builder("loop");
  auto* gain = builder.AddNamedSystem<CountingGain>("gain", -0.5, 1);
  auto* accumulator = builder.AddNamedSystem<Accumulator>("acc", 1);
  builder.Connect(*accumulator, *gain);
  builder.Connect(*gain, *accumulator);
  builder.ExportOutput(accumulator->get_output_port(0), "x");
  auto diagram = builder.Build();
  for (bool disable : {false, true}) {
    testing::PortHarness h(*diagram);
    if (disable) h.context().DisableCaching();
    diagram->GetMutableSubsystemContext(*accumulator, &h.context())
        .SetDiscreteState(Eigen::VectorXd::Constant(1, 8.0));
    h.DiscreteUpdate();  // x += -0.5 x
    EXPECT_TRUE(testing::OutputNear(h, "x", Eigen::VectorXd::Constant(1, 4.0))) << "caching disabled: " << disable;
    h.DiscreteUpdate();
    EXPECT_TRUE(testing::OutputNear(h, "x", Eigen::VectorXd::Constant(1, 2.0))) << "caching disabled: " << disable;
  }
}

TEST(DiagramTest, AChangeUpstreamReachesLeavesInsideASubdiagram) {
  // acc (state) -> [inner: in -> gain -> out] -> y; changing acc's state must invalidate gain.
  std::atomic<int> calls{0};
  DiagramBuilder inner_builder("inner");
  auto* gain = inner_builder.AddNamedSystem<CountingGain>("gain", 10.0, 1, &calls);
  inner_builder.ExportInput(gain->get_input_port(0), "in");
  inner_builder.ExportOutput(gain->get_output_port(0), "out");
  DiagramBuilder builder("outer");
  auto* acc = builder.AddNamedSystem<Accumulator>("acc", 1);
  auto* inner = builder.AddSystem(inner_builder.Build());
  builder.Connect(*acc, *inner);
  builder.ExportInput(acc->get_input_port(0), "u");
  builder.ExportOutput(inner->get_output_port(0), "y");
  auto diagram = builder.Build();
  auto context = diagram->CreateDefaultContext();
  diagram->get_input_port(0).FixValue(context.get(), 1.0);
  EXPECT_EQ(diagram->get_output_port(0).Eval(*context)[0], 0.0);
  diagram->GetMutableSubsystemContext(*acc, context.get()).SetDiscreteState(Eigen::VectorXd::Constant(1, 2.0));
  EXPECT_EQ(diagram->get_output_port(0).Eval(*context)[0], 20.0);
  EXPECT_EQ(calls, 2);
  // The diagram input feeds only acc's update, not its output: no recomputation of gain.
  diagram->get_input_port(0).FixValue(context.get(), 5.0);
  EXPECT_EQ(diagram->get_output_port(0).Eval(*context)[0], 20.0);
  EXPECT_EQ(calls, 2);
}

TEST(DiagramTest, AbstractValuesFlowThroughDiagrams) {
  DiagramBuilder builder("text");
  auto* first = builder.AddNamedSystem<Suffixer>("first", "-a");
  auto* second = builder.AddNamedSystem<Suffixer>("second", "-b");
  builder.Connect(*first, *second);
  builder.ExportInput(first->get_input_port(0), "in");
  builder.ExportOutput(second->get_output_port(0), "out");
  auto diagram = builder.Build();
  testing::PortHarness h(*diagram);
  h.Fix("in", std::string("part"));
  EXPECT_EQ(h.Eval<std::string>("out"), "part-a-b");
  h.Fix("in", std::string("gear"));
  EXPECT_EQ(h.Eval<std::string>("out"), "gear-a-b");
  TRACEPICK_EXPECT_THROWS_MESSAGE(h.Fix("in", 1.0), std::logic_error, "input port 'in' (value of type std::string)");
}

TEST(DiagramTest, AnUnfixedRootInputNamesTheDiagramPort) {
  Nested n;
  auto context = n.diagram->CreateDefaultContext();
  TRACEPICK_EXPECT_THROWS_MESSAGE(n.diagram->get_output_port(0).Eval(*context), std::logic_error,
                                  "it is exported from input port 'u' (vector of size 2) of system '::outer'");
}

}  // namespace
}  // namespace tracepick::systems
