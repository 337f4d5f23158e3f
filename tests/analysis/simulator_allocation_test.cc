// Stepping a diagram must not touch the heap once it is initialized: allocation in the hot loop
// is what made Drake's event dispatch slow (drake issues 14543, 14950). This executable replaces
// the global operator new to count allocations while a guard is active.

#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "tracepick/systems/analysis/simulator.h"
#include "tracepick/systems/framework/diagram_builder.h"
#include "tracepick/tests/framework/test_systems.h"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace tracepick::systems {
namespace {

class CountAllocations {
 public:
  CountAllocations() {
    g_allocations = 0;
    g_counting = true;
  }
  ~CountAllocations() { g_counting = false; }
  long count() const { return g_allocations.load(); }
};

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
