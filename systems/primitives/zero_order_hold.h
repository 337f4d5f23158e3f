#pragma once

#include <Eigen/Core>

#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::systems {

/// Samples the vector input "u" every `period` seconds (at offset + k * period) into its discrete
/// state and outputs the held sample on "y". The output depends on the state only, so a
/// ZeroOrderHold breaks algebraic loops. With the Simulator's timing, the sample taken at t is
/// the output from the next step on: at a publish at offset + k * period the output is
/// u(offset + (k - 1) * period), and the initial value before the first sample.
class ZeroOrderHold final : public LeafSystem {
 public:
  /// Holds zeros until the first sample. Throws std::logic_error for a non-positive or
  /// non-finite period, a negative or non-finite offset, or size < 1.
  ZeroOrderHold(double period, int size, double offset = 0.0);
  /// Holds `initial_value` (its size is the port size) until the first sample.
  ZeroOrderHold(double period, const Eigen::VectorXd& initial_value, double offset = 0.0);

  double period() const { return period_; }
  double offset() const { return offset_; }
  int size() const { return static_cast<int>(initial_value_.size()); }
  const Eigen::VectorXd& initial_value() const { return initial_value_; }

 private:
  void Sample(const Context& context, DiscreteValues* next) const;

  double period_;
  double offset_;
  Eigen::VectorXd initial_value_;
};

}  // namespace tracepick::systems
