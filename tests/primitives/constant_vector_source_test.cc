#include "tracepick/systems/primitives/constant_vector_source.h"

#include <gtest/gtest.h>

#include "primitives_test_util.h"
#include "tracepick/systems/analysis/simulator.h"
#include "tracepick/systems/framework/diagram_builder.h"
#include "tracepick/systems/framework/testing/port_harness.h"
#include "tracepick/systems/primitives/vector_logger.h"

namespace tracepick::systems {
namespace {

using testing::OutputNear;
using testing::PortHarness;
using testing::VectorNear;

TEST(ConstantVectorSourceTest, OutputsTheValueAtAnyTime) {
  ConstantVectorSource source(Eigen::Vector3d(1.5, -2.0, 3.0));
  EXPECT_EQ(source.num_input_ports(), 0);
  ASSERT_EQ(source.num_output_ports(), 1);
  EXPECT_EQ(source.get_output_port(0).get_name(), "y");
  EXPECT_EQ(source.get_output_port(0).size(), 3);
  PortHarness h(source);
  EXPECT_TRUE(OutputNear(h, "y", Eigen::Vector3d(1.5, -2.0, 3.0)));
  h.SetTime(42.0);
  EXPECT_TRUE(OutputNear(h, "y", Eigen::Vector3d(1.5, -2.0, 3.0)));
}

TEST(ConstantVectorSourceTest, DependsOnNothing) {
  ConstantVectorSource source(Eigen::VectorXd::Ones(2));
  const auto& prerequisites = test::OutputPrerequisites(source, 0);
  ASSERT_EQ(prerequisites.size(), 1u);
  EXPECT_EQ(prerequisites[0], System::nothing_ticket());
  EXPECT_TRUE(source.GetDirectFeedthroughs().empty());
}

TEST(ConstantVectorSourceTest, RejectsAnEmptyValue) {
  EXPECT_TRUE(test::ThrowsLogicError([] { ConstantVectorSource source(Eigen::VectorXd(0)); },
                                     {"ConstantVectorSource", "value size must be >= 1, got 0"}));
}

TEST(ConstantVectorSourceTest, FeedsALoggerInASimulation) {
  DiagramBuilder builder;
  auto* source = builder.AddSystem<ConstantVectorSource>(Eigen::Vector2d(4.0, -1.0));
  auto* logger = builder.AddSystem<VectorLogger>(2, 0.25);
  builder.Connect(*source, *logger);
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.AdvanceTo(1.0);
  const VectorLog& log = logger->GetLog(diagram->GetSubsystemContext(*logger, simulator.get_context()));
  ASSERT_EQ(log.num_samples(), 5);  // t = 0, 0.25, 0.5, 0.75, 1
  for (int i = 0; i < log.num_samples(); ++i) {
    EXPECT_NEAR(log.times()[i], 0.25 * i, 1e-12);
    EXPECT_TRUE(VectorNear(log.sample(i), Eigen::Vector2d(4.0, -1.0)));
  }
}

}  // namespace
}  // namespace tracepick::systems
