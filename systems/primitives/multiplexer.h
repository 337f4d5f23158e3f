#pragma once

#include <vector>

#include <Eigen/Core>

#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::systems {

/// Stacks vector inputs "u0", "u1", ... (sizes given) into one output "y" of the summed size,
/// in input order. The output depends on every input.
class Multiplexer final : public LeafSystem {
 public:
  /// Throws std::logic_error if `input_sizes` is empty or holds a size < 1.
  explicit Multiplexer(std::vector<int> input_sizes);

  const std::vector<int>& input_sizes() const { return input_sizes_; }
  int output_size() const { return output_size_; }

 private:
  void CalcY(const Context& context, Eigen::VectorXd* y) const;

  std::vector<int> input_sizes_;
  int output_size_{0};
};

}  // namespace tracepick::systems
