#include "tracepick/systems/framework/leaf_output_port.h"

namespace tracepick::systems {

LeafOutputPort::LeafOutputPort(const System& system, std::string name, int index, PortDataType data_type, int size,
                               const CacheEntry& cache_entry)
    : OutputPort("output", system, std::move(name), index, data_type, size, cache_entry.model_value().Clone()),
      cache_entry_(&cache_entry) {}

void LeafOutputPort::DoCalc(const Context& context, AbstractValue* value) const { cache_entry_->Calc(context, value); }

}  // namespace tracepick::systems
