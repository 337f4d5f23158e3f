#include "tracepick/systems/framework/event_dispatcher.h"

#include "tracepick/systems/framework/leaf_context.h"
#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::systems {

EventDispatcher::EventDispatcher(const std::vector<std::pair<const LeafSystem*, Context*>>& leaves) {
  for (const auto& [system, context] : leaves) {
    systems_.push_back(system);
    contexts_.push_back(context->as_mutable_leaf());
  }
  prepared_in_.assign(leaves.size(), 0);
  touched_.reserve(leaves.size());
}

EventStatus EventDispatcher::Dispatch(EventKind kind, std::initializer_list<const std::vector<EventRef>*> lists) {
  return Dispatch(kind, lists.begin(), static_cast<int>(lists.size()));
}

EventStatus EventDispatcher::Dispatch(EventKind kind, const std::vector<EventRef>* const* lists, int num_lists) {
  EventStatus status = EventStatus::DidNothing();
  if (kind == EventKind::kPublish) {
    for (int l = 0; l < num_lists; ++l) {
      for (const EventRef& ref : *lists[l]) {
        status.KeepMoreSevere(systems_[ref.leaf]->RunPublish(*ref.event, *contexts_[ref.leaf]));
      }
    }
    return status;
  }
  ++dispatch_number_;
  touched_.clear();
  for (int l = 0; l < num_lists; ++l) {
    for (const EventRef& ref : *lists[l]) {
      LeafContext& context = *contexts_[ref.leaf];
      const bool first = prepared_in_[ref.leaf] != dispatch_number_;
      if (first) {
        prepared_in_[ref.leaf] = dispatch_number_;
        touched_.push_back(ref.leaf);
      }
      if (kind == EventKind::kDiscreteUpdate) {
        DiscreteValues& next = first ? context.PrepareDiscreteUpdate() : context.scratch().discrete;
        status.KeepMoreSevere(systems_[ref.leaf]->RunDiscreteUpdate(*ref.event, context, &next));
      } else {
        State& next = first ? context.PrepareUnrestrictedUpdate() : context.scratch();
        status.KeepMoreSevere(systems_[ref.leaf]->RunUnrestrictedUpdate(*ref.event, context, &next));
      }
    }
  }
  if (status.failed()) return status;
  for (int leaf : touched_) {
    if (kind == EventKind::kDiscreteUpdate) {
      contexts_[leaf]->CommitDiscreteUpdate();
    } else {
      contexts_[leaf]->CommitUnrestrictedUpdate();
    }
  }
  return status;
}

}  // namespace tracepick::systems
