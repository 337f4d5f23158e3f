#include "tracepick/systems/framework/diagram_output_port.h"

#include "tracepick/systems/framework/diagram_context.h"

namespace tracepick::systems {

DiagramOutputPort::DiagramOutputPort(const System& diagram, std::string name, int index, int subsystem_index,
                                     const OutputPort& source)
    : OutputPort("output", diagram, std::move(name), index, source.get_data_type(), source.size(),
                 source.model_value().Clone()),
      subsystem_index_(subsystem_index),
      source_(&source) {}

void DiagramOutputPort::ResolveLeaf(const Context& context, const LeafOutputPort** port,
                                    const Context** leaf_context) const {
  const auto& diagram_context = static_cast<const DiagramContext&>(context);
  source_->ResolveLeaf(diagram_context.subcontext(subsystem_index_), port, leaf_context);
}

const AbstractValue& DiagramOutputPort::DoEvalAbstract(const Context& context) const {
  const auto& diagram_context = static_cast<const DiagramContext&>(context);
  return source_->EvalAbstract(diagram_context.subcontext(subsystem_index_));
}

void DiagramOutputPort::DoCalc(const Context& context, AbstractValue* value) const {
  const auto& diagram_context = static_cast<const DiagramContext&>(context);
  source_->Calc(diagram_context.subcontext(subsystem_index_), value);
}

}  // namespace tracepick::systems
