#pragma once

#include <memory>
#include <string>

#include "tracepick/common/value.h"
#include "tracepick/systems/framework/context.h"

namespace tracepick::systems {

class System;

/// Vector ports carry an Eigen::VectorXd of a size fixed at declaration; abstract ports carry
/// any copyable C++ type.
enum class PortDataType { kVector, kAbstract };

/// What input and output ports share: owner, name, index, data type and a model value.
class PortBase {
 public:
  virtual ~PortBase() = default;
  PortBase(const PortBase&) = delete;
  PortBase& operator=(const PortBase&) = delete;

  const System& get_system() const { return *system_; }
  const std::string& get_name() const { return name_; }
  int get_index() const { return index_; }
  PortDataType get_data_type() const { return data_type_; }
  bool is_vector() const { return data_type_ == PortDataType::kVector; }
  /// Number of elements of a vector port; 0 for an abstract port.
  int size() const { return size_; }
  /// A value of the port's type (a zero vector of the right size for vector ports).
  const AbstractValue& model_value() const { return *model_; }

  /// "vector of size 6" or "value of type tracepick::Foo".
  std::string DescribeType() const;
  /// "input port 'u' (vector of size 6) of system '::pick::gain'".
  std::string GetFullDescription() const;

 protected:
  PortBase(const char* kind, const System& system, std::string name, int index, PortDataType data_type, int size,
           std::unique_ptr<AbstractValue> model);

  /// Throws std::logic_error if `context` does not belong to this port's system.
  void ValidateContext(const Context& context) const {
    if (context.system_id() != system_id_) ThrowContextMismatch(context);
  }

 private:
  [[noreturn]] void ThrowContextMismatch(const Context& context) const;

  const char* kind_;
  const System* system_;
  std::uint64_t system_id_;
  std::string name_;
  int index_;
  PortDataType data_type_;
  int size_;
  std::unique_ptr<AbstractValue> model_;
};

}  // namespace tracepick::systems
