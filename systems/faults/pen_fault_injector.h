#pragma once

#include <cstdint>

#include "tracepick/systems/framework/leaf_system.h"
#include "tracepick/systems/tracepen/pen_types.h"

namespace tracepick::faults {

/// Passes a pen source's touch and tracking through, losing the tracking for some touches (the
/// lighthouse stations lose the pen: a hand in the way, a reflection):
///
///   touch (tracepen::PenTouch)             ──▶ ┌──────────────────┐ ──▶ touch (tracepen::PenTouch)
///   tracking_valid (tracepen::PenTracking) ──▶ │ PenFaultInjector │ ──▶ tracking_valid (tracepen::PenTracking)
///                                              └──────────────────┘
///
/// A touch whose sequence is hit reports tracking_valid = false ("tracking dropout (injected)")
/// while it is the latest touch. Which touches are hit is a pure function of the context's seed
/// (SetRandomState) and the touch sequence.
class PenFaultInjector final : public systems::LeafSystem {
 public:
  /// Throws std::invalid_argument for a probability outside [0, 1].
  explicit PenFaultInjector(double dropout_probability, std::uint64_t default_seed = 1);
  double dropout_probability() const { return dropout_probability_; }

 private:
  void SetDefaultState(const systems::Context& context, systems::State* state) const override;
  void SetRandomState(const systems::Context& context, systems::State* state, RandomGenerator* generator) const override;
  bool Dropped(const systems::Context& context) const;

  double dropout_probability_;
  std::uint64_t default_seed_;
};

}  // namespace tracepick::faults
