#pragma once

#include <vector>

#include <Eigen/Core>

#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::systems {

/// Splits the vector input "u" (of the summed size) into consecutive outputs "y0", "y1", ...
/// of the given sizes. Each output depends on the input only.
class Demultiplexer final : public LeafSystem {
 public:
  /// Throws std::logic_error if `output_sizes` is empty or holds a size < 1.
  explicit Demultiplexer(std::vector<int> output_sizes);

  const std::vector<int>& output_sizes() const { return output_sizes_; }
  int input_size() const { return input_size_; }

 private:
  std::vector<int> output_sizes_;
  int input_size_{0};
};

}  // namespace tracepick::systems
