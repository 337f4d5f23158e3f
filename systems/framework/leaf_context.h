#pragma once

#include <memory>

#include "tracepick/systems/framework/context.h"

namespace tracepick::systems {

/// The value a cache entry (or leaf output port) holds in one context.
struct CacheEntryValue {
  std::unique_ptr<AbstractValue> value;
  DependencyTracker tracker{true};
  bool in_progress{false};  // set while calculating: catches a calc that needs its own result
  bool depends_on_nothing{false};  // a constant or per-context storage: never invalidated
};

/// The context of a LeafSystem: state, parameters, cached values and the scratch state that
/// discrete and unrestricted updates write into before they are committed.
class LeafContext final : public Context {
 public:
  LeafContext(const System& system, int num_input_slots, State default_state, Parameters default_parameters,
              std::vector<std::unique_ptr<AbstractValue>> cache_models);

  const State& state() const { return state_; }
  /// Invalidates everything that depends on state.
  State& mutable_state();

  const Parameters& parameters() const { return parameters_; }
  /// Invalidates everything that depends on parameters.
  Parameters& mutable_parameters();

  int num_cache_entries() const { return num_cache_entries_; }
  /// Cached values are mutable in a const context: computing them does not change the context.
  CacheEntryValue& cache_value(int index) const { return cache_[index]; }

  DependencyTracker& discrete_state_tracker() { return discrete_tracker_; }
  DependencyTracker& abstract_state_tracker() { return abstract_tracker_; }
  DependencyTracker& parameter_tracker() { return parameter_tracker_; }

  /// Scratch for updates: a copy of the current state that handlers modify.
  DiscreteValues& PrepareDiscreteUpdate();
  State& PrepareUnrestrictedUpdate();
  /// The scratch as last prepared.
  State& scratch() { return scratch_; }
  /// Swaps the scratch in as the new state and invalidates dependents.
  void CommitDiscreteUpdate();
  void CommitUnrestrictedUpdate();

  void NotifyDiscreteStateChanged() { discrete_tracker_.NotifySubscribers(); }
  void NotifyAbstractStateChanged() { abstract_tracker_.NotifySubscribers(); }

 protected:
  void InvalidateAllCaches() override;

 private:
  State state_;
  State scratch_;
  Parameters parameters_;
  int num_cache_entries_;
  std::unique_ptr<CacheEntryValue[]> cache_;
  DependencyTracker discrete_tracker_;
  DependencyTracker abstract_tracker_;
  DependencyTracker parameter_tracker_;
};

}  // namespace tracepick::systems
