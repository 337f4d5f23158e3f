#include "tracepick/systems/framework/port_base.h"

#include <stdexcept>

#include "tracepick/systems/framework/context.h"
#include "tracepick/systems/framework/system.h"

namespace tracepick::systems {

PortBase::PortBase(const char* kind, const System& system, std::string name, int index, PortDataType data_type,
                   int size, std::unique_ptr<AbstractValue> model)
    : kind_(kind),
      system_(&system),
      system_id_(system.id()),
      name_(std::move(name)),
      index_(index),
      data_type_(data_type),
      size_(size),
      model_(std::move(model)) {}

std::string PortBase::DescribeType() const {
  if (is_vector()) return "vector of size " + std::to_string(size_);
  return "value of type " + model_->type_name();
}

std::string PortBase::GetFullDescription() const {
  return std::string(kind_) + " port '" + name_ + "' (" + DescribeType() + ") of system '" + system_->GetPathName() +
         "'";
}

void PortBase::ThrowContextMismatch(const Context& context) const {
  system_->ValidateContext(context);  // throws the detailed message
  throw std::logic_error("context mismatch for " + GetFullDescription());
}

}  // namespace tracepick::systems
