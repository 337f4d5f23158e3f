#pragma once

namespace tracepick::test {

/// Counts heap allocations made while it is alive, on any thread: every malloc, which is what
/// operator new and Eigen both end up calling. Hot loops (simulator steps, replanning, collision
/// queries) must not allocate; this is how tests prove it (Drake's LimitMalloc idea).
///
/// Link the test executable with `tracepick_allocation_counter`: it interposes malloc for the
/// whole executable (glibc only).
class CountAllocations {
 public:
  CountAllocations();
  ~CountAllocations();
  CountAllocations(const CountAllocations&) = delete;
  CountAllocations& operator=(const CountAllocations&) = delete;

  long count() const;
};

}  // namespace tracepick::test
