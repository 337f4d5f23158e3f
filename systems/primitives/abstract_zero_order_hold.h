#pragma once

#include "tracepick/systems/framework/leaf_system.h"
#include "tracepick/systems/primitives/primitive_checks.h"

namespace tracepick::systems {

/// ZeroOrderHold for a value of any copyable type T: a periodic unrestricted update copies the
/// abstract input "u" into abstract state, and "y" outputs the held value (state only, so it
/// breaks algebraic loops). Same timing as ZeroOrderHold.
template <typename T>
class AbstractZeroOrderHold final : public LeafSystem {
 public:
  /// Holds `initial_value` until the first sample. Throws std::logic_error for a non-positive or
  /// non-finite period or a negative or non-finite offset.
  explicit AbstractZeroOrderHold(double period, const T& initial_value = T{}, double offset = 0.0)
      : period_(period), offset_(offset) {
    internal::CheckPeriod("AbstractZeroOrderHold", "the period", period);
    internal::CheckOffset("AbstractZeroOrderHold", offset);
    DeclareAbstractInputPort("u", Value<T>(initial_value));
    DeclareAbstractState(Value<T>(initial_value));
    DeclareAbstractStateOutputPort("y", 0);
    DeclarePeriodicUnrestrictedUpdateEvent(period_, offset_, &AbstractZeroOrderHold::Sample);
  }

  double period() const { return period_; }
  double offset() const { return offset_; }

 private:
  void Sample(const Context& context, State* next) const {
    next->abstract.get_mutable_abstract(0).SetFrom(get_input_port(0).EvalAbstract(context));
  }

  double period_;
  double offset_;
};

}  // namespace tracepick::systems
