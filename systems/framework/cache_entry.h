#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "tracepick/systems/framework/dependency_ticket.h"
#include "tracepick/systems/framework/leaf_context.h"

namespace tracepick::systems {

/// A value a LeafSystem computes on demand and caches in each context: the storage behind every
/// leaf output port, and available to blocks for expensive intermediate results (kinematics,
/// image pre-processing) that several outputs share.
class CacheEntry {
 public:
  using CalcCallback = std::function<void(const Context&, AbstractValue*)>;

  CacheEntry(const System& owner, int index, std::string description, std::unique_ptr<AbstractValue> model,
             CalcCallback calc, std::vector<DependencyTicket> prerequisites);

  int index() const { return index_; }
  const std::string& description() const { return description_; }
  const std::vector<DependencyTicket>& prerequisites() const { return prerequisites_; }
  const AbstractValue& model_value() const { return *model_; }

  /// The up-to-date value in `context`, recomputed only if something it depends on changed.
  /// `context` must belong to the owner (checked by callers: ports and LeafSystem).
  const AbstractValue& EvalUnchecked(const Context& context) const {
    CacheEntryValue& entry = static_cast<const LeafContext&>(context).cache_value(index_);
    if (!entry.tracker.is_stale() && !context.is_cache_disabled()) return *entry.value;
    return Recompute(context, &entry);
  }

  /// Computes into `value` without touching the cache.
  void Calc(const Context& context, AbstractValue* value) const { calc_(context, value); }

 private:
  const AbstractValue& Recompute(const Context& context, CacheEntryValue* entry) const;
  [[noreturn]] void ThrowRecursion() const;

  const System* owner_;
  int index_;
  std::string description_;
  std::unique_ptr<AbstractValue> model_;
  CalcCallback calc_;
  std::vector<DependencyTicket> prerequisites_;
};

}  // namespace tracepick::systems
