#pragma once

#include <type_traits>

#include <Eigen/Core>

#include "tracepick/systems/framework/context.h"
#include "tracepick/systems/framework/leaf_output_port.h"
#include "tracepick/systems/framework/port_base.h"

namespace tracepick::systems {

struct InputPortOptions {
  /// A required input must be connected or exported when a diagram is built (checked by
  /// DiagramBuilder::Build) and have a value when evaluated. Optional inputs may be left open;
  /// the system then sees HasValue() == false.
  bool required{true};
};

/// An input port of a System. Its value comes from the connected output, from the enclosing
/// diagram's input, or from a value fixed in the context (FixValue) when it is free.
class InputPort final : public PortBase {
 public:
  InputPort(const System& system, std::string name, int index, PortDataType data_type, int size,
            std::unique_ptr<AbstractValue> model, InputPortOptions options);

  bool is_required() const { return required_; }

  /// The value of a vector port. Throws std::logic_error (naming the port) if it has no value or
  /// is not a vector port.
  const Eigen::VectorXd& Eval(const Context& context) const { return Eval<Eigen::VectorXd>(context); }

  /// The value as a T (Eigen::VectorXd for vector ports). Throws if T is not the port's type.
  template <typename T>
  const T& Eval(const Context& context) const {
    const AbstractValue& value = EvalAbstract(context);
    if (!value.is_type<T>()) ThrowEvalTypeMismatch(NiceTypeName<T>());
    return static_cast<const Value<T>&>(value).get_value();
  }

  /// The value, type-erased. Throws if the port has no value.
  const AbstractValue& EvalAbstract(const Context& context) const {
    const AbstractValue* value = MaybeEvalAbstract(context);
    if (value == nullptr) ThrowNoValue(context);
    return *value;
  }

  /// The value, or nullptr if the port is free and nothing is fixed.
  const AbstractValue* MaybeEvalAbstract(const Context& context) const {
    ValidateContext(context);
    const InputSlot& source = context.input_slot(get_index()).source();
    if (source.upstream_port != nullptr) return &source.upstream_port->EvalUnchecked(*source.upstream_context);
    return source.fixed_value.get();
  }

  bool HasValue(const Context& context) const { return MaybeEvalAbstract(context) != nullptr; }

  /// Fixes the value of a free input in `context` (testing a block at its ports, or feeding a
  /// root diagram). Accepts an Eigen vector (or a number for a size-1 vector port) for vector
  /// ports and a T or AbstractValue for abstract ports. Type and size are checked now; a
  /// connected or exported input cannot be fixed (std::logic_error naming the connection).
  template <typename V>
  void FixValue(Context* context, const V& value) const {
    if constexpr (std::is_base_of_v<AbstractValue, V>) {
      FixAbstractValue(context, value);
    } else if constexpr (std::is_base_of_v<Eigen::EigenBase<V>, V>) {
      if (is_vector()) {
        FixVector(context, value);
      } else {
        FixAbstractValue(context, Value<typename V::PlainObject>(value));
      }
    } else if constexpr (std::is_arithmetic_v<V>) {
      if (is_vector()) {
        FixVector(context, Eigen::VectorXd::Constant(1, static_cast<double>(value)));
      } else {
        FixAbstractValue(context, Value<V>(value));
      }
    } else {
      FixAbstractValue(context, Value<V>(value));
    }
  }
  void FixAbstractValue(Context* context, const AbstractValue& value) const;

  /// Removes a fixed value (the port becomes free again).
  void ClearFixedValue(Context* context) const;

 private:
  void FixVector(Context* context, const Eigen::Ref<const Eigen::VectorXd>& value) const;
  InputSlot& SlotForFixing(Context* context, const char* api) const;
  [[noreturn]] void ThrowNotFixable(const InputSlot* slot_or_null, const char* api) const;
  [[noreturn]] void ThrowWrongVectorSize(Eigen::Index size) const;
  [[noreturn]] void ThrowNoValue(const Context& context) const;
  [[noreturn]] void ThrowEvalTypeMismatch(const std::string& requested) const;

  bool required_;
};

}  // namespace tracepick::systems
