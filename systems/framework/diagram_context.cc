#include "tracepick/systems/framework/diagram_context.h"

namespace tracepick::systems {

DiagramContext::DiagramContext(const System& system, int num_input_slots,
                               std::vector<std::unique_ptr<Context>> subcontexts)
    : Context(system, num_input_slots, nullptr), subcontexts_(std::move(subcontexts)) {
  for (auto& sub : subcontexts_) sub->SetParent(this);
}

void DiagramContext::SetParent(const Context* parent) {
  Context::SetParent(parent);
  for (auto& sub : subcontexts_) sub->SetParent(this);
}

void DiagramContext::PropagateCaching(bool disabled) {
  Context::PropagateCaching(disabled);
  for (auto& sub : subcontexts_) sub->PropagateCaching(disabled);
}

void DiagramContext::InvalidateAllCaches() {
  for (auto& sub : subcontexts_) sub->InvalidateAllCaches();
}

}  // namespace tracepick::systems
