#pragma once

#include <Eigen/Core>

#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::systems {

/// y = u for a vector of fixed size: an adapter port (e.g. to export one signal under another
/// name). The output depends on the input only.
class PassThrough final : public LeafSystem {
 public:
  /// Throws std::logic_error if size < 1.
  explicit PassThrough(int size);

  int size() const { return size_; }

 private:
  void CalcY(const Context& context, Eigen::VectorXd* y) const;

  int size_;
};

}  // namespace tracepick::systems
