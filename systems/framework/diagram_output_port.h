#pragma once

#include "tracepick/systems/framework/output_port.h"

namespace tracepick::systems {

/// An output port of a Diagram: an exported output port of one of its subsystems.
class DiagramOutputPort final : public OutputPort {
 public:
  DiagramOutputPort(const System& diagram, std::string name, int index, int subsystem_index, const OutputPort& source);

  int subsystem_index() const { return subsystem_index_; }
  const OutputPort& source() const { return *source_; }

  void ResolveLeaf(const Context& context, const LeafOutputPort** port, const Context** leaf_context) const override;

 private:
  const AbstractValue& DoEvalAbstract(const Context& context) const override;
  void DoCalc(const Context& context, AbstractValue* value) const override;

  int subsystem_index_;
  const OutputPort* source_;
};

}  // namespace tracepick::systems
