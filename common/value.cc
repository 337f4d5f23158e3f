#include "tracepick/common/value.h"

namespace tracepick {

void AbstractValue::ThrowTypeMismatch(const std::type_info& requested) const {
  throw std::logic_error("AbstractValue: requested a value of type " + NiceTypeName(requested) +
                         " but the stored value has type " + type_name());
}

}  // namespace tracepick
