#pragma once

#include <Eigen/Core>

#include "tracepick/systems/framework/context.h"
#include "tracepick/systems/framework/port_base.h"

namespace tracepick::systems {

class LeafOutputPort;

/// An output port of a System. Its value is computed on demand and cached in the context.
class OutputPort : public PortBase {
 public:
  /// The value of a vector port; throws std::logic_error (naming the port) for an abstract port.
  const Eigen::VectorXd& Eval(const Context& context) const { return Eval<Eigen::VectorXd>(context); }

  /// The value as a T (Eigen::VectorXd for vector ports). Throws if T is not the port's type.
  template <typename T>
  const T& Eval(const Context& context) const {
    const AbstractValue& value = EvalAbstract(context);
    if (!value.is_type<T>()) ThrowEvalTypeMismatch(NiceTypeName<T>());
    return static_cast<const Value<T>&>(value).get_value();
  }

  /// The cached value, recomputed if out of date.
  const AbstractValue& EvalAbstract(const Context& context) const {
    ValidateContext(context);
    return DoEvalAbstract(context);
  }

  /// A new value of this port's type.
  std::unique_ptr<AbstractValue> Allocate() const { return model_value().Clone(); }
  /// Computes the value into `value` without using the cache.
  void Calc(const Context& context, AbstractValue* value) const;

  /// Internal: the leaf output port (and its context) this port ultimately reads.
  virtual void ResolveLeaf(const Context& context, const LeafOutputPort** port, const Context** leaf_context) const = 0;

 protected:
  using PortBase::PortBase;
  virtual const AbstractValue& DoEvalAbstract(const Context& context) const = 0;
  virtual void DoCalc(const Context& context, AbstractValue* value) const = 0;

 private:
  [[noreturn]] void ThrowEvalTypeMismatch(const std::string& requested) const;
};

}  // namespace tracepick::systems
