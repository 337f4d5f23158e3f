#pragma once

#include <memory>
#include <vector>

#include "tracepick/systems/framework/context.h"

namespace tracepick::systems {

/// The context of a Diagram: one subcontext per subsystem, in the diagram's subsystem order,
/// plus the diagram's own input slots.
class DiagramContext final : public Context {
 public:
  DiagramContext(const System& system, int num_input_slots, std::vector<std::unique_ptr<Context>> subcontexts);

  int num_subcontexts() const { return static_cast<int>(subcontexts_.size()); }
  const Context& subcontext(int index) const { return *subcontexts_[index]; }
  Context& mutable_subcontext(int index) { return *subcontexts_[index]; }

 protected:
  void SetParent(const Context* parent) override;
  void PropagateCaching(bool disabled) override;
  void InvalidateAllCaches() override;

 private:
  std::vector<std::unique_ptr<Context>> subcontexts_;
};

}  // namespace tracepick::systems
