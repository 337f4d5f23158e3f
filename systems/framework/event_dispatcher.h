#pragma once

#include <cstdint>
#include <initializer_list>
#include <utility>
#include <vector>

#include "tracepick/systems/framework/event.h"

namespace tracepick::systems {

class Context;
class LeafContext;
class LeafSystem;

/// Runs lists of leaf events with the framework's semantics, without allocating:
///  - publishes run in order; all of them run even if one fails;
///  - updates are simultaneous: every handler of the dispatch sees the state as it was before
///    the dispatch (each leaf's handlers share one copy of its state); the copies are committed
///    together only if no handler failed, so a failed update leaves the state unchanged.
/// Used by the Simulator and by System::Forced*.
class EventDispatcher {
 public:
  struct EventRef {
    int leaf;  ///< index into the leaves given at construction
    const Event* event;
  };

  explicit EventDispatcher(const std::vector<std::pair<const LeafSystem*, Context*>>& leaves);

  /// Runs every event of every list (all of `kind`); returns the most severe status.
  EventStatus Dispatch(EventKind kind, std::initializer_list<const std::vector<EventRef>*> lists);
  EventStatus Dispatch(EventKind kind, const std::vector<EventRef>* const* lists, int num_lists);

 private:
  std::vector<const LeafSystem*> systems_;
  std::vector<LeafContext*> contexts_;
  std::vector<std::uint64_t> prepared_in_;  // per leaf: the dispatch number that copied its state
  std::vector<int> touched_;
  std::uint64_t dispatch_number_{0};
};

}  // namespace tracepick::systems
