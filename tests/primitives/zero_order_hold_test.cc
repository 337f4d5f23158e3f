#include "tracepick/systems/primitives/zero_order_hold.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "primitives_test_util.h"
#include "tracepick/systems/analysis/simulator.h"
#include "tracepick/systems/framework/diagram_builder.h"
#include "tracepick/systems/framework/testing/port_harness.h"
#include "tracepick/systems/primitives/gain.h"
#include "tracepick/systems/primitives/multiplexer.h"
#include "tracepick/systems/primitives/vector_logger.h"

namespace tracepick::systems {
namespace {

using testing::OutputNear;
using testing::PortHarness;
using testing::VectorNear;

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(ZeroOrderHoldTest, HoldsTheInitialValueUntilSampled) {
  ZeroOrderHold zeros(0.1, 2);
  PortHarness hz(zeros);
  EXPECT_TRUE(OutputNear(hz, "y", Eigen::Vector2d::Zero()));

  ZeroOrderHold hold(0.1, Eigen::Vector2d(7, -7));
  EXPECT_EQ(hold.size(), 2);
  EXPECT_DOUBLE_EQ(hold.period(), 0.1);
  EXPECT_DOUBLE_EQ(hold.offset(), 0.0);
  PortHarness h(hold);
  h.Fix("u", Eigen::Vector2d(1, 2));
  EXPECT_TRUE(OutputNear(h, "y", Eigen::Vector2d(7, -7)));  // the input alone changes nothing
  ASSERT_TRUE(h.DiscreteUpdate().succeeded());
  EXPECT_TRUE(OutputNear(h, "y", Eigen::Vector2d(1, 2)));
  h.Fix("u", Eigen::Vector2d(3, 4));
  EXPECT_TRUE(OutputNear(h, "y", Eigen::Vector2d(1, 2)));  // held until the next sample
  h.DiscreteUpdate();
  EXPECT_TRUE(OutputNear(h, "y", Eigen::Vector2d(3, 4)));
}

TEST(ZeroOrderHoldTest, DeclaresOnePeriodicDiscreteUpdate) {
  ZeroOrderHold hold(0.25, 1, 0.05);
  ASSERT_EQ(hold.events().size(), 1u);
  const Event& event = hold.events()[0];
  EXPECT_EQ(event.kind, EventKind::kDiscreteUpdate);
  EXPECT_EQ(event.trigger, TriggerType::kPeriodic);
  EXPECT_DOUBLE_EQ(event.period, 0.25);
  EXPECT_DOUBLE_EQ(event.offset, 0.05);
}

TEST(ZeroOrderHoldTest, OutputDependsOnlyOnState) {
  ZeroOrderHold hold(0.1, 3);
  EXPECT_FALSE(hold.HasDirectFeedthrough(0, 0));
  EXPECT_TRUE(hold.GetDirectFeedthroughs().empty());
  const auto& prerequisites = test::OutputPrerequisites(hold, 0);
  ASSERT_EQ(prerequisites.size(), 1u);
  EXPECT_EQ(prerequisites[0], System::discrete_state_ticket());
}

TEST(ZeroOrderHoldTest, RejectsBadArguments) {
  EXPECT_TRUE(test::ThrowsLogicError([] { ZeroOrderHold h(0.0, 1); },
                                     {"ZeroOrderHold", "period must be positive and finite, got 0"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { ZeroOrderHold h(-0.5, 1); }, {"ZeroOrderHold", "period", "-0.5"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { ZeroOrderHold h(kInf, 1); }, {"ZeroOrderHold", "period", "inf"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { ZeroOrderHold h(std::nan(""), 1); }, {"ZeroOrderHold", "period", "nan"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { ZeroOrderHold h(0.1, 1, -1.0); },
                                     {"ZeroOrderHold", "offset must be finite and >= 0, got -1"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { ZeroOrderHold h(0.1, 1, kInf); }, {"ZeroOrderHold", "offset"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { ZeroOrderHold h(0.1, 0); }, {"ZeroOrderHold", "size must be >= 1, got 0"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { ZeroOrderHold h(0.1, -3); }, {"ZeroOrderHold", "size", "got -3"}));
  EXPECT_TRUE(test::ThrowsLogicError([] { ZeroOrderHold h(0.1, Eigen::VectorXd(0)); },
                                     {"ZeroOrderHold", "initial value size must be >= 1, got 0"}));
}

TEST(ZeroOrderHoldTest, RejectsAWrongSizeInput) {
  ZeroOrderHold hold(0.1, 2);
  PortHarness h(hold);
  EXPECT_TRUE(test::ThrowsLogicError([&] { h.Fix("u", Eigen::Vector3d(1, 2, 3)); }, {"input port 'u'", "size 3"}));
  // Sampling an input that has no value fails naming the port.
  EXPECT_TRUE(test::ThrowsLogicError([&] { h.DiscreteUpdate(); }, {"input port 'u'", "has no value"}));
}

// Clock -> ZOH; a per-step logger records [t, held] at every step: the held value at each
// sample time is the input one period earlier (the update at t holds from the next step on).
TEST(ZeroOrderHoldTest, ProducesTheHeldStaircaseInASimulation) {
  DiagramBuilder builder;
  auto* clock = builder.AddSystem<test::ClockSource>();
  auto* hold = builder.AddSystem<ZeroOrderHold>(0.1, Eigen::VectorXd::Constant(1, -1.0));
  auto* mux = builder.AddSystem<Multiplexer>(std::vector<int>{1, 1});
  auto* logger = builder.AddSystem<VectorLogger>(2);
  builder.Connect(*clock, *hold);
  builder.Connect(clock->get_output_port(0), mux->get_input_port(0));
  builder.Connect(hold->get_output_port(0), mux->get_input_port(1));
  builder.Connect(*mux, *logger);
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.AdvanceTo(0.5);
  EXPECT_EQ(simulator.get_num_discrete_updates(), 5);  // at 0, 0.1, 0.2, 0.3, 0.4

  const VectorLog& log = logger->GetLog(diagram->GetSubsystemContext(*logger, simulator.get_context()));
  ASSERT_EQ(log.num_samples(), 6);
  const double expected_held[] = {-1.0, 0.0, 0.1, 0.2, 0.3, 0.4};
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(log.times()[i], 0.1 * i, 1e-12);
    EXPECT_NEAR(log.sample(i)[0], 0.1 * i, 1e-12);
    EXPECT_NEAR(log.sample(i)[1], expected_held[i], 1e-12) << "at t = " << log.times()[i];
  }
}

TEST(ZeroOrderHoldTest, OffsetShiftsTheSampleTimes) {
  DiagramBuilder builder;
  auto* clock = builder.AddSystem<test::ClockSource>();
  auto* hold = builder.AddSystem<ZeroOrderHold>(0.1, Eigen::VectorXd::Constant(1, -1.0), 0.05);
  auto* logger = builder.AddSystem<VectorLogger>(1);
  builder.Connect(*clock, *hold);
  builder.Connect(*hold, *logger);
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.AdvanceTo(0.3);
  const VectorLog& log = logger->GetLog(diagram->GetSubsystemContext(*logger, simulator.get_context()));
  const std::vector<double> times = {0.0, 0.05, 0.15, 0.25, 0.3};
  const std::vector<double> held = {-1.0, -1.0, 0.05, 0.15, 0.25};
  ASSERT_EQ(log.num_samples(), 5);
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(log.times()[i], times[i], 1e-12);
    EXPECT_NEAR(log.sample(i)[0], held[i], 1e-12) << "at t = " << times[i];
  }
}

// x[k+1] = 0.5 x[k] through a ZOH -> Gain loop: it builds (the ZOH breaks the loop) and decays.
TEST(ZeroOrderHoldTest, BreaksAFeedbackLoop) {
  DiagramBuilder builder;
  auto* hold = builder.AddSystem<ZeroOrderHold>(0.1, Eigen::VectorXd::Constant(1, 1.0));
  auto* gain = builder.AddSystem<Gain>(0.5, 1);
  builder.Connect(*hold, *gain);
  builder.Connect(*gain, *hold);
  builder.ExportOutput(hold->get_output_port(0), "x");
  std::unique_ptr<Diagram> diagram;
  ASSERT_NO_THROW(diagram = builder.Build());
  EXPECT_TRUE(diagram->GetDirectFeedthroughs().empty());
  Simulator simulator(*diagram);
  simulator.AdvanceTo(0.3);
  EXPECT_TRUE(VectorNear(diagram->get_output_port(0).Eval(simulator.get_context()), Eigen::VectorXd::Constant(1, 0.125)));
}

}  // namespace
}  // namespace tracepick::systems
