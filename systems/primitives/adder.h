#pragma once

#include <Eigen/Core>

#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::systems {

/// y = u0 + u1 + ... + u{n-1}, all vectors of one size. The output depends on every input.
class Adder final : public LeafSystem {
 public:
  /// Throws std::logic_error if num_inputs < 1 or size < 1.
  Adder(int num_inputs, int size);

  int size() const { return size_; }

 private:
  void CalcY(const Context& context, Eigen::VectorXd* y) const;

  int size_;
};

}  // namespace tracepick::systems
