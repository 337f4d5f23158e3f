#pragma once

#include <Eigen/Core>

#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::systems {

/// y = k .* u, with a scalar gain or one gain per element (a diagonal gain matrix). The output
/// depends on the input only.
class Gain final : public LeafSystem {
 public:
  /// The same gain `k` for each of `size` elements. Throws std::logic_error if size < 1 or k is
  /// not finite.
  Gain(double k, int size);
  /// Element i is scaled by k[i]; the size is k.size(). Throws std::logic_error if k is empty or
  /// holds a non-finite value.
  explicit Gain(const Eigen::VectorXd& k);

  /// The per-element gains.
  const Eigen::VectorXd& k() const { return k_; }
  int size() const { return static_cast<int>(k_.size()); }

 private:
  void CalcY(const Context& context, Eigen::VectorXd* y) const;

  Eigen::VectorXd k_;
};

}  // namespace tracepick::systems
