#pragma once

#include "tracepick/systems/framework/cache_entry.h"
#include "tracepick/systems/framework/output_port.h"

namespace tracepick::systems {

/// An output port of a LeafSystem: a face on one of its cache entries.
class LeafOutputPort final : public OutputPort {
 public:
  LeafOutputPort(const System& system, std::string name, int index, PortDataType data_type, int size,
                 const CacheEntry& cache_entry);

  const CacheEntry& cache_entry() const { return *cache_entry_; }

  /// The cached value; `context` must be this port's leaf context (not checked: hot path).
  const AbstractValue& EvalUnchecked(const Context& context) const { return cache_entry_->EvalUnchecked(context); }

  void ResolveLeaf(const Context& context, const LeafOutputPort** port, const Context** leaf_context) const override {
    *port = this;
    *leaf_context = &context;
  }

 private:
  const AbstractValue& DoEvalAbstract(const Context& context) const override {
    return cache_entry_->EvalUnchecked(context);
  }
  void DoCalc(const Context& context, AbstractValue* value) const override;

  const CacheEntry* cache_entry_;
};

}  // namespace tracepick::systems
