#pragma once

#include <Eigen/Core>

#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::systems {

/// Outputs a fixed vector on "y". The value is part of the system, not of the context, so the
/// output depends on nothing: it is computed once per context and never invalidated.
class ConstantVectorSource final : public LeafSystem {
 public:
  /// Throws std::logic_error if `value` is empty.
  explicit ConstantVectorSource(const Eigen::VectorXd& value);

  const Eigen::VectorXd& value() const { return value_; }

 private:
  void CalcY(const Context& context, Eigen::VectorXd* y) const;

  Eigen::VectorXd value_;
};

}  // namespace tracepick::systems
