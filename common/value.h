#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <typeinfo>
#include <utility>

#include "tracepick/common/nice_type_name.h"

namespace tracepick {

template <typename T>
class Value;

/// A type-erased, copyable value: the currency of abstract ports, abstract state, parameters and
/// cache entries. Access is type-checked: asking for the wrong type throws std::logic_error naming
/// both types, never a silent reinterpretation.
class AbstractValue {
 public:
  virtual ~AbstractValue() = default;

  /// Wraps a copy of `value`.
  template <typename T>
  static std::unique_ptr<AbstractValue> Make(const T& value);

  /// The stored value; throws std::logic_error if it is not a T.
  template <typename T>
  const T& get_value() const {
    return checked_cast<T>().get_value();
  }
  template <typename T>
  T& get_mutable_value() {
    return const_cast<Value<T>&>(checked_cast<T>()).get_mutable_value();
  }
  /// The stored value, or nullptr if it is not a T.
  template <typename T>
  const T* maybe_get_value() const {
    return is_type<T>() ? &static_cast<const Value<T>&>(*this).get_value() : nullptr;
  }
  template <typename T>
  void set_value(const T& value) {
    get_mutable_value<T>() = value;
  }

  /// True if this holds exactly a T.
  template <typename T>
  bool is_type() const {
    return SameType(type_info(), typeid(T));
  }
  /// True if both hold the same type.
  bool is_same_type(const AbstractValue& other) const { return SameType(type_info(), other.type_info()); }

  virtual std::unique_ptr<AbstractValue> Clone() const = 0;
  /// Copies `other` into this value; throws std::logic_error if the types differ.
  virtual void SetFrom(const AbstractValue& other) = 0;
  /// The stored type (kept in the base, so type checks on hot paths are one load and compare).
  const std::type_info& type_info() const { return *type_; }
  std::string type_name() const { return NiceTypeName(type_info()); }

 protected:
  explicit AbstractValue(const std::type_info& type) : type_(&type) {}
  AbstractValue(const AbstractValue&) = default;
  AbstractValue& operator=(const AbstractValue&) = default;

  [[noreturn]] void ThrowTypeMismatch(const std::type_info& requested) const;

 private:
  // Pointer comparison first (the common case within one binary), name comparison otherwise.
  static bool SameType(const std::type_info& a, const std::type_info& b) { return &a == &b || a == b; }

  template <typename T>
  const Value<T>& checked_cast() const {
    if (!is_type<T>()) ThrowTypeMismatch(typeid(T));
    return static_cast<const Value<T>&>(*this);
  }

  const std::type_info* type_;
};

/// The concrete holder of a T. T must be copy-constructible and copy-assignable.
template <typename T>
class Value final : public AbstractValue {
  static_assert(std::is_copy_constructible_v<T>, "Value<T> needs a copy-constructible T");
  static_assert(!std::is_base_of_v<AbstractValue, T>, "Value<AbstractValue> makes no sense");

 public:
  Value() : AbstractValue(typeid(T)), value_() {}
  explicit Value(const T& value) : AbstractValue(typeid(T)), value_(value) {}
  explicit Value(T&& value) : AbstractValue(typeid(T)), value_(std::move(value)) {}

  const T& get_value() const { return value_; }
  T& get_mutable_value() { return value_; }

  std::unique_ptr<AbstractValue> Clone() const override { return std::make_unique<Value<T>>(value_); }
  void SetFrom(const AbstractValue& other) override {
    if (!other.is_type<T>()) {
      throw std::logic_error("AbstractValue::SetFrom: cannot copy a value of type " + other.type_name() +
                             " into a value of type " + NiceTypeName<T>());
    }
    value_ = static_cast<const Value<T>&>(other).value_;
  }

 private:
  T value_;
};

template <typename T>
std::unique_ptr<AbstractValue> AbstractValue::Make(const T& value) {
  return std::make_unique<Value<T>>(value);
}

}  // namespace tracepick
