#include "tracepick/systems/framework/diagram_builder.h"

#include <string>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/tests/framework/test_systems.h"

namespace tracepick::systems {
namespace {

using test::Accumulator;
using test::Constant;
using test::CountingGain;
using test::OptionalAdder;
using test::Suffixer;

TEST(DiagramBuilderTest, ConnectChecksSizesAndNamesBothPorts) {
  DiagramBuilder builder("cell");
  auto* source = builder.AddNamedSystem<Constant>("source", Eigen::VectorXd::Zero(3));
  auto* gain = builder.AddNamedSystem<CountingGain>("gain", 1.0, 6);
  TRACEPICK_EXPECT_THROWS_MESSAGE(builder.Connect(source->get_output_port(0), gain->get_input_port(0)),
                                  std::logic_error,
                                  "cannot connect output port 'y' (vector of size 3) of system 'source' to input port "
                                  "'u' (vector of size 6) of system 'gain' in diagram 'cell': the vector sizes differ "
                                  "(3 vs 6)");
  EXPECT_FALSE(builder.IsConnectedOrExported(gain->get_input_port(0)));
}

TEST(DiagramBuilderTest, ConnectChecksVectorVersusAbstractAndValueTypes) {
  DiagramBuilder builder;
  auto* source = builder.AddNamedSystem<Constant>("source", Eigen::VectorXd::Zero(1));
  auto* text = builder.AddNamedSystem<Suffixer>("text", "!");
  TRACEPICK_EXPECT_THROWS_MESSAGE(builder.Connect(source->get_output_port(0), text->get_input_port(0)),
                                  std::logic_error, "a vector port and an abstract port cannot be connected");

  class IntSource final : public LeafSystem {
   public:
    IntSource() {
      DeclareAbstractOutputPort<int>("n", 0, [](const Context&, int* n) { *n = 1; }, {nothing_ticket()});
    }
  };
  auto* ints = builder.AddNamedSystem<IntSource>("ints");
  TRACEPICK_EXPECT_THROWS_MESSAGE(builder.Connect(ints->get_output_port(0), text->get_input_port(0)),
                                  std::logic_error, "the value types differ (int vs std::string)");
}

TEST(DiagramBuilderTest, AnInputHasExactlyOneSource) {
  DiagramBuilder builder;
  auto* a = builder.AddNamedSystem<Constant>("a", Eigen::VectorXd::Zero(1));
  auto* b = builder.AddNamedSystem<Constant>("b", Eigen::VectorXd::Zero(1));
  auto* gain = builder.AddNamedSystem<CountingGain>("gain", 1.0, 1);
  builder.Connect(*a, *gain);
  TRACEPICK_EXPECT_THROWS_MESSAGE(builder.Connect(*b, *gain), std::logic_error,
                                  "input port 'u' (vector of size 1) of system 'gain' is already connected to output "
                                  "port 'y' (vector of size 1) of system 'a'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(builder.ExportInput(gain->get_input_port(0)), std::logic_error,
                                  "is already connected");
  auto* other = builder.AddNamedSystem<CountingGain>("other", 1.0, 1);
  builder.ExportInput(other->get_input_port(0), "u");
  TRACEPICK_EXPECT_THROWS_MESSAGE(builder.Connect(*a, *other), std::logic_error, "already fed by diagram input 'u'");
}

TEST(DiagramBuilderTest, NamesAreUniqueAndUnnamedSystemsGetClassNames) {
  DiagramBuilder builder;
  auto* first = builder.AddSystem<CountingGain>(1.0, 1);
  auto* second = builder.AddSystem<CountingGain>(1.0, 1);
  EXPECT_EQ(first->get_name(), "CountingGain");
  EXPECT_EQ(second->get_name(), "CountingGain_2");
  builder.AddNamedSystem<Constant>("source", Eigen::VectorXd::Zero(1));
  TRACEPICK_EXPECT_THROWS_MESSAGE(builder.AddNamedSystem<Constant>("source", Eigen::VectorXd::Zero(1)),
                                  std::logic_error, "already has a system named 'source'");
  EXPECT_EQ(builder.GetSystems().size(), 3u);
}

TEST(DiagramBuilderTest, SystemsOfAnotherBuilderOrInsideASubdiagramAreRejected) {
  DiagramBuilder inner_builder("inner");
  auto* hidden = inner_builder.AddNamedSystem<CountingGain>("hidden", 1.0, 1);
  inner_builder.ExportInput(hidden->get_input_port(0));
  inner_builder.ExportOutput(hidden->get_output_port(0));
  DiagramBuilder other_builder("other");
  auto* stranger = other_builder.AddNamedSystem<Constant>("stranger", Eigen::VectorXd::Zero(1));

  DiagramBuilder builder("outer");
  auto* inner = builder.AddSystem(inner_builder.Build());
  auto* source = builder.AddNamedSystem<Constant>("source", Eigen::VectorXd::Zero(1));
  TRACEPICK_EXPECT_THROWS_MESSAGE(builder.Connect(source->get_output_port(0), hidden->get_input_port(0)),
                                  std::logic_error, "is inside subdiagram 'inner'; export the port");
  TRACEPICK_EXPECT_THROWS_MESSAGE(builder.Connect(stranger->get_output_port(0), inner->get_input_port(0)),
                                  std::logic_error, "'stranger' was not added to the builder of diagram 'outer'");
  EXPECT_NO_THROW(builder.Connect(source->get_output_port(0), inner->get_input_port(0)));
}

TEST(DiagramBuilderTest, BuildListsEveryMissingRequiredInput) {
  DiagramBuilder builder("cell");
  builder.AddNamedSystem<CountingGain>("g1", 1.0, 2);
  builder.AddNamedSystem<OptionalAdder>("adder", 2);  // 'a' required, 'b' optional
  TRACEPICK_EXPECT_THROWS_MESSAGE(builder.Build(), std::logic_error, "diagram 'cell' has 2 required input port(s)");
  TRACEPICK_EXPECT_THROWS_MESSAGE(builder.Build(), std::logic_error, "input port 'u' (vector of size 2) of system 'g1'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(builder.Build(), std::logic_error, "input port 'a' (vector of size 2) of system 'adder'");
  try {
    builder.Build();
  } catch (const std::logic_error& e) {
    EXPECT_EQ(std::string(e.what()).find("'b'"), std::string::npos) << "optional inputs are not required";
  }
  EXPECT_FALSE(builder.already_built());  // a failed Build leaves the builder usable
}

TEST(DiagramBuilderTest, AlgebraicLoopsAreRejectedNamingTheWholeCycle) {
  DiagramBuilder builder("loop");
  auto* a = builder.AddNamedSystem<CountingGain>("a", 1.0, 1);
  auto* b = builder.AddNamedSystem<CountingGain>("b", 1.0, 1);
  builder.Connect(*a, *b);
  builder.Connect(*b, *a);
  TRACEPICK_EXPECT_THROWS_MESSAGE(builder.Build(), std::logic_error, "algebraic loop in diagram 'loop'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(builder.Build(), std::logic_error,
                                  "input port 'u' (vector of size 1) of system 'a' ->\n  output port 'y' (vector of "
                                  "size 1) of system 'a' ->\n  input port 'u' (vector of size 1) of system 'b' ->\n  "
                                  "output port 'y' (vector of size 1) of system 'b' ->\n  input port 'u' (vector of "
                                  "size 1) of system 'a'");
}

TEST(DiagramBuilderTest, AFeedbackLoopThroughStateIsFine) {
  DiagramBuilder builder("feedback");
  auto* gain = builder.AddNamedSystem<CountingGain>("gain", 0.5, 1);
  auto* integrator = builder.AddNamedSystem<Accumulator>("integrator", 1);
  builder.Connect(*integrator, *gain);
  builder.Connect(*gain, *integrator);
  EXPECT_NO_THROW(builder.Build());
}

TEST(DiagramBuilderTest, ALoopThroughANestedDiagramIsFound) {
  DiagramBuilder inner_builder("inner");
  auto* inner_gain = inner_builder.AddNamedSystem<CountingGain>("g", 1.0, 1);
  inner_builder.ExportInput(inner_gain->get_input_port(0), "in");
  inner_builder.ExportOutput(inner_gain->get_output_port(0), "out");
  DiagramBuilder builder("outer");
  auto* inner = builder.AddSystem(inner_builder.Build());
  EXPECT_TRUE(inner->HasDirectFeedthrough(0, 0));
  auto* gain = builder.AddNamedSystem<CountingGain>("gain", 1.0, 1);
  builder.Connect(*inner, *gain);
  builder.Connect(*gain, *inner);
  TRACEPICK_EXPECT_THROWS_MESSAGE(builder.Build(), std::logic_error, "input port 'in' (vector of size 1) of system 'inner'");
}

TEST(DiagramBuilderTest, ABuilderIsSingleUse) {
  DiagramBuilder builder;
  auto* source = builder.AddNamedSystem<Constant>("source", Eigen::VectorXd::Zero(1));
  builder.ExportOutput(source->get_output_port(0));
  auto diagram = builder.Build();
  EXPECT_TRUE(builder.already_built());
  TRACEPICK_EXPECT_THROWS_MESSAGE(builder.Build(), std::logic_error, "already built; a DiagramBuilder is single-use");
  TRACEPICK_EXPECT_THROWS_MESSAGE(builder.AddSystem<Constant>(Eigen::VectorXd::Zero(1)), std::logic_error,
                                  "single-use");
  TRACEPICK_EXPECT_THROWS_MESSAGE(builder.ExportOutput(source->get_output_port(0), "again"), std::logic_error,
                                  "single-use");
  DiagramBuilder empty;
  TRACEPICK_EXPECT_THROWS_MESSAGE(empty.Build(), std::logic_error, "has no systems");
}

TEST(DiagramBuilderTest, ExportedNamesAndFanOutAreChecked) {
  DiagramBuilder builder("d");
  auto* g1 = builder.AddNamedSystem<CountingGain>("g1", 1.0, 2);
  auto* g2 = builder.AddNamedSystem<CountingGain>("g2", 1.0, 2);
  auto* g3 = builder.AddNamedSystem<CountingGain>("g3", 1.0, 3);
  EXPECT_EQ(builder.ExportInput(g1->get_input_port(0), "u"), 0);
  EXPECT_EQ(builder.ExportInput(g2->get_input_port(0), "u"), 0);  // fan-out
  TRACEPICK_EXPECT_THROWS_MESSAGE(builder.ConnectInput("u", g3->get_input_port(0)), std::logic_error,
                                  "the vector sizes differ (2 vs 3)");
  TRACEPICK_EXPECT_THROWS_MESSAGE(builder.ConnectInput("v", g3->get_input_port(0)), std::logic_error,
                                  "has no input named 'v' (its inputs: 'u')");
  builder.ExportInput(g3->get_input_port(0), "w");
  builder.ExportOutput(g1->get_output_port(0), "y");
  TRACEPICK_EXPECT_THROWS_MESSAGE(builder.ExportOutput(g2->get_output_port(0), "y"), std::logic_error,
                                  "already has an output named 'y'");
  builder.ExportOutput(g2->get_output_port(0), "y2");
  auto diagram = builder.Build();
  EXPECT_EQ(diagram->num_input_ports(), 2);
  EXPECT_EQ(diagram->exported_inputs()[0].size(), 2u);
}

TEST(DiagramBuilderTest, ASystemWithAContextCannotBeAdded) {
  auto gain = std::make_unique<CountingGain>(1.0, 1);
  auto context = gain->CreateDefaultContext();
  DiagramBuilder builder;
  TRACEPICK_EXPECT_THROWS_MESSAGE(builder.AddSystem(std::move(gain)), std::logic_error,
                                  "already belongs to a diagram or has a context");
  EXPECT_TRUE(builder.GetSystems().empty());
}

}  // namespace
}  // namespace tracepick::systems
