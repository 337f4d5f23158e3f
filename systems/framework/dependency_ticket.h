#pragma once

namespace tracepick::systems {

/// Names one thing a computed value may depend on. Output ports and cache entries declare a list
/// of these ("prerequisites"); the context uses them to invalidate cached values, and the
/// DiagramBuilder uses them to decide direct feedthrough (and so algebraic loops).
/// The conservative default is all_sources(): time, all state, all parameters and all inputs.
class DependencyTicket {
 public:
  enum class Kind {
    kNothing,        ///< depends on nothing (a constant)
    kTime,           ///< context time
    kDiscreteState,  ///< all discrete state groups
    kAbstractState,  ///< all abstract state values
    kAllState,       ///< discrete + abstract state
    kParameters,     ///< numeric and abstract parameters
    kAllInputPorts,  ///< every input port
    kAllSources,     ///< time, state, parameters and every input port
    kInputPort,      ///< one input port (index)
    kCacheEntry,     ///< one cache entry of the same system (index)
  };

  constexpr DependencyTicket(Kind kind, int index = -1) : kind_(kind), index_(index) {}

  constexpr Kind kind() const { return kind_; }
  constexpr int index() const { return index_; }
  constexpr bool operator==(const DependencyTicket& o) const { return kind_ == o.kind_ && index_ == o.index_; }

 private:
  Kind kind_;
  int index_;
};

}  // namespace tracepick::systems
