#include "tracepick/systems/framework/cache_entry.h"

#include <stdexcept>

#include "tracepick/systems/framework/system.h"

namespace tracepick::systems {

CacheEntry::CacheEntry(const System& owner, int index, std::string description, std::unique_ptr<AbstractValue> model,
                       CalcCallback calc, std::vector<DependencyTicket> prerequisites)
    : owner_(&owner),
      index_(index),
      description_(std::move(description)),
      model_(std::move(model)),
      calc_(std::move(calc)),
      prerequisites_(std::move(prerequisites)) {}

const AbstractValue& CacheEntry::Recompute(const Context& context, CacheEntryValue* entry) const {
  if (entry->in_progress) ThrowRecursion();
  entry->in_progress = true;
  try {
    calc_(context, entry->value.get());
  } catch (...) {
    entry->in_progress = false;
    throw;
  }
  entry->in_progress = false;
  entry->tracker.set_fresh();
  return *entry->value;
}

void CacheEntry::ThrowRecursion() const {
  throw std::logic_error("CacheEntry '" + description_ + "' of system '" + owner_->GetPathName() +
                         "' was evaluated while it was being calculated: its calc function depends on its own "
                         "result (an undeclared algebraic loop)");
}

}  // namespace tracepick::systems
