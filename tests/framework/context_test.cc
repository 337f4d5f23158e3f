#include "tracepick/systems/framework/context.h"

#include <limits>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/diagram_builder.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/tests/framework/test_systems.h"

namespace tracepick::systems {
namespace {

using test::Accumulator;
using test::CountingGain;

std::unique_ptr<Diagram> MakeNested(const System** inner_gain, const System** inner) {
  DiagramBuilder inner_builder("inner");
  auto* gain = inner_builder.AddNamedSystem<CountingGain>("gain", 2.0, 1);
  inner_builder.ExportInput(gain->get_input_port(0), "u");
  inner_builder.ExportOutput(gain->get_output_port(0), "y");
  auto inner_diagram = inner_builder.Build();
  *inner = inner_diagram.get();
  *inner_gain = gain;
  DiagramBuilder builder("outer");
  auto* sub = builder.AddSystem(std::move(inner_diagram));
  builder.ExportInput(sub->get_input_port(0), "u");
  builder.ExportOutput(sub->get_output_port(0), "y");
  return builder.Build();
}

TEST(ContextTest, MismatchMessagesSayWhatWasPassed) {
  const System* gain = nullptr;
  const System* inner = nullptr;
  auto diagram = MakeNested(&gain, &inner);
  auto context = diagram->CreateDefaultContext();
  // The root context given to a subsystem.
  TRACEPICK_EXPECT_THROWS_MESSAGE(gain->get_output_port(0).Eval(*context), std::logic_error,
                                  "system '::outer::inner::gain' was given the context of '::outer', a diagram that "
                                  "contains it. Use diagram.GetSubsystemContext");
  // A subsystem's context given to the root.
  const Context& gain_context = diagram->GetSubsystemContext(*gain, *context);
  TRACEPICK_EXPECT_THROWS_MESSAGE(diagram->get_output_port(0).Eval(gain_context), std::logic_error,
                                  "the context of its subsystem '::outer::inner::gain'");
  // Another system's context.
  CountingGain other(1.0, 1);
  auto other_context = other.CreateDefaultContext();
  TRACEPICK_EXPECT_THROWS_MESSAGE(diagram->get_output_port(0).Eval(*other_context), std::logic_error,
                                  "a context created for a different system");
  EXPECT_EQ(&diagram->GetSubsystemContext(*inner, *context).system(), inner);
  TRACEPICK_EXPECT_THROWS_MESSAGE(diagram->GetSubsystemContext(other, *context), std::logic_error,
                                  "is not a subsystem of diagram '::outer'");
}

TEST(ContextTest, TimeIsSharedByTheTreeAndNanIsRejected) {
  const System* gain = nullptr;
  const System* inner = nullptr;
  auto diagram = MakeNested(&gain, &inner);
  auto context = diagram->CreateDefaultContext();
  Context& gain_context = diagram->GetMutableSubsystemContext(*gain, context.get());
  gain_context.SetTime(2.5);
  EXPECT_EQ(context->get_time(), 2.5);
  TRACEPICK_EXPECT_THROWS_MESSAGE(context->SetTime(std::numeric_limits<double>::quiet_NaN()), std::logic_error,
                                  "time is NaN");
  EXPECT_EQ(context->get_time(), 2.5);
}

TEST(ContextTest, DiagramContextsHaveNoStateOfTheirOwn) {
  const System* gain = nullptr;
  const System* inner = nullptr;
  auto diagram = MakeNested(&gain, &inner);
  auto context = diagram->CreateDefaultContext();
  EXPECT_FALSE(context->is_leaf());
  TRACEPICK_EXPECT_THROWS_MESSAGE(context->get_discrete_state(0), std::logic_error,
                                  "'::outer' is a diagram; its context holds no state");
  TRACEPICK_EXPECT_THROWS_MESSAGE(context->get_parameters(), std::logic_error, "GetSubsystemContext");
}

TEST(ContextTest, StateIndexAndSizeErrorsAreClear) {
  Accumulator accumulator(2);
  auto context = accumulator.CreateDefaultContext();
  TRACEPICK_EXPECT_THROWS_MESSAGE(context->get_discrete_state(3), std::logic_error, "group index 3 is out of range");
  TRACEPICK_EXPECT_THROWS_MESSAGE(context->SetDiscreteState(Eigen::Vector3d(1, 2, 3)), std::logic_error,
                                  "group 0 has size 2 but the new value has size 3");
  EXPECT_EQ(context->get_discrete_state(0), Eigen::Vector2d::Zero());
  TRACEPICK_EXPECT_THROWS_MESSAGE(context->get_abstract_state<int>(0), std::logic_error, "index 0 is out of range");
}

TEST(ContextTest, CloneIsDeepAndIndependent) {
  Accumulator accumulator(1);
  auto context = accumulator.CreateDefaultContext();
  accumulator.get_input_port(0).FixValue(context.get(), 4.0);
  context->SetDiscreteState(Eigen::VectorXd::Constant(1, 7.0));
  context->SetTime(1.5);
  auto clone = context->Clone();
  EXPECT_EQ(clone->get_time(), 1.5);
  EXPECT_EQ(accumulator.get_output_port(0).Eval(*clone)[0], 7.0);
  EXPECT_EQ(accumulator.get_input_port(0).Eval(*clone)[0], 4.0);
  clone->SetDiscreteState(Eigen::VectorXd::Constant(1, -1.0));
  accumulator.get_input_port(0).FixValue(clone.get(), 0.0);
  EXPECT_EQ(accumulator.get_output_port(0).Eval(*context)[0], 7.0);
  EXPECT_EQ(accumulator.get_input_port(0).Eval(*context)[0], 4.0);
}

TEST(ContextTest, CloneOfADiagramContextKeepsFixedRootInputs) {
  const System* gain = nullptr;
  const System* inner = nullptr;
  auto diagram = MakeNested(&gain, &inner);
  auto context = diagram->CreateDefaultContext();
  diagram->get_input_port(0).FixValue(context.get(), 3.0);
  auto clone = context->Clone();
  EXPECT_EQ(diagram->get_output_port(0).Eval(*clone)[0], 6.0);
  const Context& inner_context = diagram->GetSubsystemContext(*inner, *clone);
  TRACEPICK_EXPECT_THROWS_MESSAGE(inner_context.Clone(), std::logic_error, "only a root context can be cloned");
}

TEST(ContextTest, OneDiagramManyContextsOnManyThreads) {
  const System* gain = nullptr;
  const System* inner = nullptr;
  auto diagram = MakeNested(&gain, &inner);
  std::vector<double> results(8, 0.0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&, t] {
      auto context = diagram->CreateDefaultContext();
      double sum = 0.0;
      for (int i = 0; i < 1000; ++i) {
        diagram->get_input_port(0).FixValue(context.get(), static_cast<double>(t + i));
        sum += diagram->get_output_port(0).Eval(*context)[0];
      }
      results[t] = sum;
    });
  }
  for (auto& thread : threads) thread.join();
  for (int t = 0; t < 8; ++t) EXPECT_EQ(results[t], 2.0 * (1000.0 * t + 999.0 * 1000.0 / 2.0)) << "thread " << t;
}

}  // namespace
}  // namespace tracepick::systems
