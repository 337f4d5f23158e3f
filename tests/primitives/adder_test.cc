#include "tracepick/systems/primitives/adder.h"

#include <gtest/gtest.h>

#include "primitives_test_util.h"
#include "tracepick/systems/analysis/simulator.h"
#include "tracepick/systems/framework/diagram_builder.h"
#include "tracepick/systems/framework/testing/port_harness.h"
#include "tracepick/systems/primitives/constant_vector_source.h"
#include "tracepick/systems/primitives/zero_order_hold.h"

namespace tracepick::systems {
namespace {

using testing::OutputNear;
using testing::PortHarness;
using testing::VectorNear;

TEST(AdderTest, SumsItsInputs) {
  Adder adder(3, 2);
  ASSERT_EQ(adder.num_input_ports(), 3);
  EXPECT_EQ(adder.get_input_port(0).get_name(), "u0");
  EXPECT_EQ(adder.get_input_port(2).get_name(), "u2");
  PortHarness h(adder);
  h.Fix("u0", Eigen::Vector2d(1, 2)).Fix("u1", Eigen::Vector2d(10, 20)).Fix("u2", Eigen::Vector2d(-100, 0.5));
  EXPECT_TRUE(OutputNear(h, "y", Eigen::Vector2d(-89, 22.5)));
  h.Fix("u1", Eigen::Vector2d(0, 0));
  EXPECT_TRUE(OutputNear(h, "y", Eigen::Vector2d(-99, 2.5)));
}

TEST(AdderTest, OneInputIsACopy) {
  Adder adder(1, 3);
  PortHarness h(adder);
  h.Fix("u0", Eigen::Vector3d(1, -2, 3));
  EXPECT_TRUE(OutputNear(h, "y", Eigen::Vector3d(1, -2, 3)));
}

TEST(AdderTest, OutputDependsOnEveryInput) {
  Adder adder(2, 1);
  EXPECT_TRUE(adder.HasDirectFeedthrough(0, 0));
  EXPECT_TRUE(adder.HasDirectFeedthrough(1, 0));
}

TEST(AdderTest, RejectsBadArguments) {
  EXPECT_TRUE(test::ThrowsLogicError([] { Adder a(0, 2); }, {"Adder", "number of inputs must be >= 1, got 0"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { Adder a(2, 0); }, {"Adder", "size must be >= 1, got 0"}));
  Adder adder(2, 2);
  PortHarness h(adder);
  EXPECT_TRUE(test::ThrowsLogicError([&] { h.Fix("u1", Eigen::Vector3d(1, 2, 3)); }, {"input port 'u1'", "size 3"}));
  h.Fix("u0", Eigen::Vector2d(1, 2));
  EXPECT_TRUE(test::ThrowsLogicError([&] { h.EvalVector("y"); }, {"input port 'u1'", "has no value"}));
}

// A counter: x[k+1] = x[k] + 1 through Adder(x, 1) -> ZOH -> back to the adder.
TEST(AdderTest, CountsInAFeedbackLoop) {
  DiagramBuilder builder;
  auto* one = builder.AddSystem<ConstantVectorSource>(Eigen::VectorXd::Ones(1));
  auto* adder = builder.AddSystem<Adder>(2, 1);
  auto* hold = builder.AddSystem<ZeroOrderHold>(0.1, 1);
  builder.Connect(hold->get_output_port(0), adder->get_input_port(0));
  builder.Connect(one->get_output_port(0), adder->get_input_port(1));
  builder.Connect(*adder, *hold);
  builder.ExportOutput(hold->get_output_port(0), "count");
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.AdvanceTo(0.5);
  EXPECT_TRUE(VectorNear(diagram->get_output_port(0).Eval(simulator.get_context()), Eigen::VectorXd::Constant(1, 5)));
}

}  // namespace
}  // namespace tracepick::systems
