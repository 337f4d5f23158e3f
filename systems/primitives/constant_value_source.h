#pragma once

#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::systems {

/// Outputs a fixed value of any copyable type T on the abstract port "y" (a grasp target, a
/// configuration struct). Depends on nothing, so it is computed once per context.
template <typename T>
class ConstantValueSource final : public LeafSystem {
 public:
  explicit ConstantValueSource(const T& value) : value_(value) {
    DeclareAbstractOutputPort(
        "y", Value<T>(value_), [this](const Context&, AbstractValue* y) { y->set_value<T>(value_); },
        {nothing_ticket()});
  }

  const T& value() const { return value_; }

 private:
  T value_;
};

}  // namespace tracepick::systems
