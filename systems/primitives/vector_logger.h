#pragma once

#include "tracepick/systems/framework/leaf_system.h"
#include "tracepick/systems/primitives/vector_log.h"

namespace tracepick::systems {

/// A sink that records its vector input "u" with the time of each publish: at every simulator
/// step (including the one at initialization), or every `publish_period` seconds (offset 0, so
/// t = 0 too). The log lives in the context (a cache entry that only the publish handler
/// writes), so every context has its own log and one logger serves many parallel simulations.
class VectorLogger final : public LeafSystem {
 public:
  /// Logs at every simulator step. Throws std::logic_error if size < 1.
  explicit VectorLogger(int size);
  /// Logs every `publish_period` seconds. Throws std::logic_error if size < 1 or the period is
  /// not positive and finite.
  VectorLogger(int size, double publish_period);

  int size() const { return size_; }
  /// The publish period, or 0 when logging at every step.
  double publish_period() const { return publish_period_; }

  /// The log recorded in `logger_context` (the logger's own context: in a diagram use
  /// Diagram::GetSubsystemContext). The reference is valid until the next publish or ClearLog.
  const VectorLog& GetLog(const Context& logger_context) const;
  /// Empties the log of `logger_context` (keeping its capacity).
  void ClearLog(const Context& logger_context) const;

 private:
  VectorLogger(int size, double publish_period, bool per_step);
  VectorLog& MutableLog(const Context& context) const;
  void Record(const Context& context) const;

  int size_;
  double publish_period_;
  int log_index_{-1};
};

}  // namespace tracepick::systems
