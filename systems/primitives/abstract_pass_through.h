#pragma once

#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::systems {

/// y = u for a value of any copyable type T (abstract ports "u" and "y"). The output depends on
/// the input only.
template <typename T>
class AbstractPassThrough final : public LeafSystem {
 public:
  /// `model` is the value type's model (ports compare types, not values).
  explicit AbstractPassThrough(const T& model = T{}) {
    DeclareAbstractInputPort("u", Value<T>(model));
    DeclareAbstractOutputPort(
        "y", Value<T>(model),
        [this](const Context& context, AbstractValue* y) { y->SetFrom(get_input_port(0).EvalAbstract(context)); },
        {input_port_ticket(0)});
  }
};

}  // namespace tracepick::systems
