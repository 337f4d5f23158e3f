#include <string>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/diagram_builder.h"
#include "tracepick/tests/framework/test_systems.h"

namespace tracepick::systems {
namespace {

using test::Accumulator;
using test::CountingGain;

bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(GraphvizTest, DrawsLeavesWithPortFieldsAndNestedDiagramsAsClusters) {
  DiagramBuilder inner_builder("controller");
  auto* gain = inner_builder.AddNamedSystem<CountingGain>("gain", 1.0, 1);
  inner_builder.ExportInput(gain->get_input_port(0), "error");
  inner_builder.ExportOutput(gain->get_output_port(0), "command");
  DiagramBuilder builder("servo");
  auto* controller = builder.AddSystem(inner_builder.Build());
  auto* plant = builder.AddNamedSystem<Accumulator>("plant", 1);
  builder.Connect(*controller, *plant);
  builder.Connect(*plant, *controller);
  builder.ExportOutput(plant->get_output_port(0), "position");
  auto diagram = builder.Build();

  const std::string dot = diagram->GetGraphvizString();
  EXPECT_TRUE(Contains(dot, "digraph \"servo\" {")) << dot;
  EXPECT_TRUE(Contains(dot, "subgraph cluster_" + diagram->graphviz_id())) << dot;
  EXPECT_TRUE(Contains(dot, "subgraph cluster_" + controller->graphviz_id())) << dot;
  EXPECT_TRUE(Contains(dot, "label=\"controller\"")) << dot;
  // The leaf record: input field, name and class, output field.
  EXPECT_TRUE(Contains(dot, plant->graphviz_id() + " [shape=record, label=\"{{<u0> u}|plant\\n")) << dot;
  // Edges attach to the named port fields; exported ports are border nodes.
  EXPECT_TRUE(Contains(dot, controller->graphviz_id() + "_out0 -> " + plant->graphviz_id() + ":u0:w;")) << dot;
  EXPECT_TRUE(Contains(dot, plant->graphviz_id() + ":y0:e -> " + controller->graphviz_id() + "_in0;")) << dot;
  EXPECT_TRUE(Contains(dot, controller->graphviz_id() + "_in0 -> " + gain->graphviz_id() + ":u0:w [color=blue];"))
      << dot;
  EXPECT_TRUE(Contains(dot, "label=\"position\"")) << dot;
  EXPECT_EQ(dot.back(), '\n');
}

TEST(GraphvizTest, EscapesRecordCharactersInNames) {
  DiagramBuilder builder("d");
  builder.AddNamedSystem<test::Constant>("a|b {c}", Eigen::VectorXd::Zero(1));
  auto diagram = builder.Build();
  const std::string dot = diagram->GetGraphvizString();
  EXPECT_TRUE(Contains(dot, "a\\|b\\ \\{c\\}")) << dot;
}

}  // namespace
}  // namespace tracepick::systems
