#include "tracepick/systems/framework/output_port.h"

#include <stdexcept>

namespace tracepick::systems {

void OutputPort::Calc(const Context& context, AbstractValue* value) const {
  ValidateContext(context);
  if (value == nullptr || !value->is_same_type(model_value())) {
    throw std::logic_error("OutputPort::Calc: " + GetFullDescription() + " needs a value of type " +
                           model_value().type_name() + " but got " +
                           (value == nullptr ? std::string("nullptr") : value->type_name()));
  }
  DoCalc(context, value);
}

void OutputPort::ThrowEvalTypeMismatch(const std::string& requested) const {
  throw std::logic_error("OutputPort::Eval: requested a " + requested + " from " + GetFullDescription());
}

}  // namespace tracepick::systems
