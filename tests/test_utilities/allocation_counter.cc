#include "tracepick/tests/test_utilities/allocation_counter.h"

#include <atomic>
#include <cstddef>

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

// glibc's real allocator; this definition of malloc takes precedence for the whole executable.
extern "C" void* __libc_malloc(std::size_t size) noexcept;
extern "C" void* malloc(std::size_t size) noexcept {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}

namespace tracepick::test {

CountAllocations::CountAllocations() {
  g_allocations = 0;
  g_counting = true;
}

CountAllocations::~CountAllocations() { g_counting = false; }

long CountAllocations::count() const { return g_allocations.load(); }

}  // namespace tracepick::test
