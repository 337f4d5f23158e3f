// Stepping a diagram must not touch the heap once it is initialized: allocation in the hot loop
// is what made Drake's event dispatch slow (drake issues 14543, 14950). Every malloc counts,
// Eigen's included (tests/test_utilities/allocation_counter.h).

#include <gtest/gtest.h>

#include "tracepick/systems/analysis/simulator.h"
#include "tracepick/systems/framework/diagram_builder.h"
#include "tracepick/tests/framework/test_systems.h"
#include "tracepick/tests/test_utilities/allocation_counter.h"

namespace tracepick::systems {
namespace {

using tracepick::test::CountAllocations;

TEST(SimulatorAllocationTest, AdvanceToDoesNotAllocateAfterInitialize) {
  DiagramBuilder builder("servo");
  auto* gain = builder.AddNamedSystem<test::CountingGain>("gain", -0.1, 6);
  auto* accumulator = builder.AddNamedSystem<test::Accumulator>("acc", 6, 0.001);
  builder.Connect(*gain, *accumulator);
  builder.Connect(*accumulator, *gain);
  builder.ExportOutput(accumulator->get_output_port(0), "x");
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.get_mutable_context().SetTime(0.0);
  simulator.Initialize();
  simulator.AdvanceTo(0.01);  // first steps may size internal buffers
  long allocations = 0;
  {
    CountAllocations guard;
    simulator.AdvanceTo(1.0);
    allocations = guard.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(simulator.get_num_steps_taken(), 1000);
}

}  // namespace
}  // namespace tracepick::systems
