#include "tracepick/systems/framework/leaf_context.h"

namespace tracepick::systems {

LeafContext::LeafContext(const System& system, int num_input_slots, State default_state,
                         Parameters default_parameters, std::vector<std::unique_ptr<AbstractValue>> cache_models)
    : Context(system, num_input_slots, this),
      state_(std::move(default_state)),
      parameters_(std::move(default_parameters)),
      num_cache_entries_(static_cast<int>(cache_models.size())),
      cache_(std::make_unique<CacheEntryValue[]>(cache_models.size())) {
  scratch_.discrete = state_.discrete;
  scratch_.abstract = state_.abstract;
  for (int i = 0; i < num_cache_entries_; ++i) cache_[i].value = std::move(cache_models[i]);
}

State& LeafContext::mutable_state() {
  discrete_tracker_.NotifySubscribers();
  abstract_tracker_.NotifySubscribers();
  return state_;
}

Parameters& LeafContext::mutable_parameters() {
  parameter_tracker_.NotifySubscribers();
  return parameters_;
}

DiscreteValues& LeafContext::PrepareDiscreteUpdate() {
  scratch_.discrete.SetFrom(state_.discrete);
  return scratch_.discrete;
}

State& LeafContext::PrepareUnrestrictedUpdate() {
  scratch_.SetFrom(state_);
  return scratch_;
}

void LeafContext::CommitDiscreteUpdate() {
  state_.discrete.Swap(&scratch_.discrete);
  discrete_tracker_.NotifySubscribers();
}

void LeafContext::CommitUnrestrictedUpdate() {
  state_.discrete.Swap(&scratch_.discrete);
  state_.abstract.Swap(&scratch_.abstract);
  discrete_tracker_.NotifySubscribers();
  abstract_tracker_.NotifySubscribers();
}

void LeafContext::InvalidateAllCaches() {
  for (int i = 0; i < num_cache_entries_; ++i) {
    if (!cache_[i].depends_on_nothing) cache_[i].tracker.set_stale();
  }
}

}  // namespace tracepick::systems
