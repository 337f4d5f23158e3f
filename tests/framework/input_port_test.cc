#include "tracepick/systems/framework/input_port.h"

#include <string>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/diagram_builder.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/tests/framework/test_systems.h"

namespace tracepick::systems {
namespace {

using test::CountingGain;
using test::OptionalAdder;
using test::Suffixer;

TEST(InputPortTest, FixValueChecksSizeAndTypeImmediately) {
  CountingGain gain(1.0, 3);
  auto context = gain.CreateDefaultContext();
  const InputPort& u = gain.get_input_port(0);
  TRACEPICK_EXPECT_THROWS_MESSAGE(u.FixValue(context.get(), Eigen::Vector2d(1, 2)), std::logic_error,
                                  "input port 'u' (vector of size 3) of system '::");
  TRACEPICK_EXPECT_THROWS_MESSAGE(u.FixValue(context.get(), Eigen::Vector2d(1, 2)), std::logic_error,
                                  "cannot take a vector of size 2");
  TRACEPICK_EXPECT_THROWS_MESSAGE(u.FixValue(context.get(), std::string("x")), std::logic_error,
                                  "cannot take a value of type std::string");
  EXPECT_FALSE(u.HasValue(*context));  // nothing was stored by the failed calls
  u.FixValue(context.get(), Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(u.HasValue(*context));
  EXPECT_EQ(u.Eval(*context), Eigen::Vector3d(1, 2, 3));
}

TEST(InputPortTest, AbstractPortsTakeTheirTypeOnly) {
  Suffixer suffixer("!");
  auto context = suffixer.CreateDefaultContext();
  const InputPort& text = suffixer.get_input_port(0);
  TRACEPICK_EXPECT_THROWS_MESSAGE(text.FixValue(context.get(), 3.0), std::logic_error,
                                  "(value of type std::string) of system");
  text.FixValue(context.get(), std::string("grip"));
  EXPECT_EQ(suffixer.get_output_port(0).Eval<std::string>(*context), "grip!");
  TRACEPICK_EXPECT_THROWS_MESSAGE(suffixer.get_output_port(0).Eval(*context), std::logic_error,
                                  "requested a Eigen::VectorXd from output port 'text'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(text.Eval<int>(*context), std::logic_error, "requested a int from input port 'text'");
}

TEST(InputPortTest, AnUnfixedRequiredInputSaysHowToFixIt) {
  CountingGain gain(1.0, 2);
  auto context = gain.CreateDefaultContext();
  TRACEPICK_EXPECT_THROWS_MESSAGE(gain.get_output_port(0).Eval(*context), std::logic_error,
                                  "required input port 'u' (vector of size 2)");
  TRACEPICK_EXPECT_THROWS_MESSAGE(gain.get_output_port(0).Eval(*context), std::logic_error, "Fix it with FixValue()");
}

TEST(InputPortTest, OptionalInputsMayStayOpen) {
  OptionalAdder adder(1);
  auto context = adder.CreateDefaultContext();
  adder.get_input_port(0).FixValue(context.get(), 2.0);
  EXPECT_EQ(adder.get_output_port(0).Eval(*context)[0], 2.0);
  adder.get_input_port(1).FixValue(context.get(), 5.0);
  EXPECT_EQ(adder.get_output_port(0).Eval(*context)[0], 7.0);
  adder.get_input_port(1).ClearFixedValue(context.get());
  EXPECT_FALSE(adder.get_input_port(1).HasValue(*context));
  EXPECT_EQ(adder.get_output_port(0).Eval(*context)[0], 2.0);
  TRACEPICK_EXPECT_THROWS_MESSAGE(adder.get_input_port(1).Eval(*context), std::logic_error,
                                  "Check HasValue() before evaluating an optional input");
}

TEST(InputPortTest, AConnectedInputCannotBeFixed) {
  DiagramBuilder builder("d");
  auto* source = builder.AddNamedSystem<test::Constant>("source", Eigen::VectorXd::Ones(2));
  auto* gain = builder.AddNamedSystem<CountingGain>("gain", 3.0, 2);
  builder.Connect(*source, *gain);
  builder.ExportOutput(gain->get_output_port(0));
  auto diagram = builder.Build();
  auto context = diagram->CreateDefaultContext();
  Context& gain_context = diagram->GetMutableSubsystemContext(*gain, context.get());
  TRACEPICK_EXPECT_THROWS_MESSAGE(gain->get_input_port(0).FixValue(&gain_context, Eigen::Vector2d(9, 9)),
                                  std::logic_error, "is connected to output port 'y' (vector of size 2) of system '::d::source'");
  EXPECT_EQ(diagram->get_output_port(0).Eval(*context), Eigen::Vector2d(3, 3));
}

TEST(InputPortTest, FixValueNeedsAContextOfTheRightSystem) {
  CountingGain a(1.0, 1), b(1.0, 1);
  auto context = b.CreateDefaultContext();
  TRACEPICK_EXPECT_THROWS_MESSAGE(a.get_input_port(0).FixValue(context.get(), 1.0), std::logic_error,
                                  "a context created for a different system");
  TRACEPICK_EXPECT_THROWS_MESSAGE(a.get_input_port(0).FixValue(static_cast<Context*>(nullptr), 1.0), std::logic_error,
                                  "context is null");
}

}  // namespace
}  // namespace tracepick::systems
