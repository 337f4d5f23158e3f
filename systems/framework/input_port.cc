#include "tracepick/systems/framework/input_port.h"

#include <algorithm>
#include <stdexcept>

#include "tracepick/systems/framework/system.h"

namespace tracepick::systems {

InputPort::InputPort(const System& system, std::string name, int index, PortDataType data_type, int size,
                     std::unique_ptr<AbstractValue> model, InputPortOptions options)
    : PortBase("input", system, std::move(name), index, data_type, size, std::move(model)),
      required_(options.required) {}

void InputPort::ThrowNoValue(const Context& context) const {
  const InputSlot& slot = context.input_slot(get_index());
  std::string message = "InputPort::Eval: " + std::string(required_ ? "required " : "optional ") +
                        GetFullDescription() + " has no value: ";
  if (slot.forward != nullptr && slot.forward->port != nullptr) {
    message += "it is exported from " + slot.forward->port->GetFullDescription() +
               ", which is neither connected nor fixed. Fix that input with FixValue().";
  } else if (required_) {
    message += "it is not connected and no value is fixed. Fix it with FixValue() or connect it in a diagram.";
  } else {
    message += "it is not connected and no value is fixed. Check HasValue() before evaluating an optional input.";
  }
  throw std::logic_error(message);
}

void InputPort::ThrowEvalTypeMismatch(const std::string& requested) const {
  throw std::logic_error("InputPort::Eval: requested a " + requested + " from " + GetFullDescription());
}

InputSlot& InputPort::SlotForFixing(Context* context, const char* api) const {
  if (context == nullptr) ThrowNotFixable(nullptr, api);
  ValidateContext(*context);
  InputSlot& slot = context->mutable_input_slot(get_index());
  if (slot.is_wired()) ThrowNotFixable(&slot, api);
  return slot;
}

void InputPort::ThrowNotFixable(const InputSlot* slot_or_null, const char* api) const {
  if (slot_or_null == nullptr) throw std::logic_error(std::string("InputPort::") + api + ": context is null");
  const InputSlot& slot = *slot_or_null;
  if (slot.upstream_port != nullptr) {
    throw std::logic_error(std::string("InputPort::") + api + ": " + GetFullDescription() + " is connected to " +
                           slot.upstream_port->GetFullDescription() +
                           "; a connected input cannot be fixed. Test the system in its own context, or fix an "
                           "input of the root diagram.");
  }
  if (slot.forward != nullptr) {
    throw std::logic_error(std::string("InputPort::") + api + ": " + GetFullDescription() +
                           " is exported from its diagram; fix the diagram's input instead.");
  }
  throw std::logic_error(std::string("InputPort::") + api + ": " + GetFullDescription() + " cannot be fixed");
}

void InputPort::ThrowWrongVectorSize(Eigen::Index size) const {
  throw std::logic_error("InputPort::FixValue: " + GetFullDescription() + " cannot take a vector of size " +
                         std::to_string(size));
}

void InputPort::FixAbstractValue(Context* context, const AbstractValue& value) const {
  InputSlot& slot = SlotForFixing(context, "FixValue");
  if (!value.is_same_type(model_value())) {
    throw std::logic_error("InputPort::FixValue: " + GetFullDescription() + " cannot take a value of type " +
                           value.type_name());
  }
  if (is_vector()) {
    const auto& vector = value.get_value<Eigen::VectorXd>();
    if (vector.size() != size()) ThrowWrongVectorSize(vector.size());
  }
  if (slot.fixed_value != nullptr) {
    slot.fixed_value->SetFrom(value);  // same type: reuses storage, no allocation
  } else {
    slot.fixed_value = value.Clone();
  }
  slot.tracker.NotifySubscribers();
}

void InputPort::FixVector(Context* context, const Eigen::Ref<const Eigen::VectorXd>& value) const {
  InputSlot& slot = SlotForFixing(context, "FixValue");
  if (value.size() != size()) ThrowWrongVectorSize(value.size());
  if (slot.fixed_value != nullptr) {
    // A vector port's fixed value is always a Value<VectorXd> of the port's size: copy in place.
    Eigen::VectorXd& target = static_cast<Value<Eigen::VectorXd>&>(*slot.fixed_value).get_mutable_value();
    std::copy_n(value.data(), value.size(), target.data());
  } else {
    slot.fixed_value = std::make_unique<Value<Eigen::VectorXd>>(Eigen::VectorXd(value));
  }
  slot.tracker.NotifySubscribers();
}

void InputPort::ClearFixedValue(Context* context) const {
  InputSlot& slot = SlotForFixing(context, "ClearFixedValue");
  if (slot.fixed_value == nullptr) return;
  slot.fixed_value.reset();
  slot.tracker.NotifySubscribers();
}

}  // namespace tracepick::systems
