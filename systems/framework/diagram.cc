#include "tracepick/systems/framework/diagram.h"

#include <stdexcept>

#include "tracepick/systems/framework/diagram_output_port.h"
#include "tracepick/systems/framework/leaf_context.h"
#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::systems {

Diagram::Diagram(std::string name, std::vector<std::unique_ptr<System>> systems, std::vector<Connection> connections,
                 std::vector<ExportedInput> inputs, std::vector<ExportedOutput> outputs,
                 std::vector<std::pair<int, int>> feedthroughs)
    : System(std::move(name)),
      systems_(std::move(systems)),
      connections_(std::move(connections)),
      feedthroughs_(std::move(feedthroughs)) {
  for (int i = 0; i < num_subsystems(); ++i) {
    systems_[i]->parent_ = this;
    systems_[i]->index_in_parent_ = i;
  }
  for (auto& input : inputs) {
    // The diagram port takes its type from the first inner port; it is required if any target is.
    const InputPort& first = systems_[input.targets[0].system]->get_input_port(input.targets[0].port);
    bool required = false;
    for (const PortLocator& target : input.targets) {
      required = required || systems_[target.system]->get_input_port(target.port).is_required();
    }
    AddInputPort(std::make_unique<InputPort>(*this, input.name, num_input_ports(), first.get_data_type(), first.size(),
                                             first.model_value().Clone(), InputPortOptions{required}));
    exported_inputs_.push_back(std::move(input.targets));
  }
  for (auto& output : outputs) {
    const OutputPort& source = systems_[output.source.system]->get_output_port(output.source.port);
    AddOutputPort(std::make_unique<DiagramOutputPort>(*this, output.name, num_output_ports(), output.source.system,
                                                      source));
    exported_outputs_.push_back(output.source);
  }
}

Diagram::~Diagram() = default;

const System& Diagram::get_subsystem(int index) const {
  if (index < 0 || index >= num_subsystems()) {
    throw std::logic_error("Diagram::get_subsystem: index " + std::to_string(index) + " is out of range for diagram '" +
                           GetPathName() + "' with " + std::to_string(num_subsystems()) + " subsystems");
  }
  return *systems_[index];
}

bool Diagram::HasSubsystemNamed(std::string_view name) const {
  for (const auto& system : systems_) {
    if (system->get_name() == name) return true;
  }
  return false;
}

const System& Diagram::GetSubsystemByName(std::string_view name) const {
  std::string names;
  for (const auto& system : systems_) {
    if (system->get_name() == name) return *system;
    names += (names.empty() ? "'" : ", '") + system->get_name() + "'";
  }
  throw std::logic_error("Diagram::GetSubsystemByName: diagram '" + GetPathName() + "' has no subsystem named '" +
                         std::string(name) + "'; its subsystems are " + names);
}

std::vector<int> Diagram::PathTo(const System& subsystem) const {
  std::vector<int> path;
  const System* s = &subsystem;
  while (s != nullptr && s != this) {
    path.push_back(s->index_in_parent());
    s = s->get_parent();
  }
  if (s != this) {
    throw std::logic_error("Diagram::GetSubsystemContext: system '" + subsystem.GetPathName() +
                           "' is not a subsystem of diagram '" + GetPathName() + "'");
  }
  return {path.rbegin(), path.rend()};
}

const Context& Diagram::GetSubsystemContext(const System& subsystem, const Context& context) const {
  ValidateContext(context);
  const Context* current = &context;
  for (int index : PathTo(subsystem)) current = &static_cast<const DiagramContext&>(*current).subcontext(index);
  return *current;
}

Context& Diagram::GetMutableSubsystemContext(const System& subsystem, Context* context) const {
  if (context == nullptr) throw std::logic_error("Diagram::GetMutableSubsystemContext: context is null");
  return const_cast<Context&>(GetSubsystemContext(subsystem, *context));
}

void Diagram::GetLeafSystemsAndContexts(Context* context,
                                        std::vector<std::pair<const LeafSystem*, Context*>>* leaves) const {
  ValidateContext(*context);
  auto& diagram_context = static_cast<DiagramContext&>(*context);
  for (int i = 0; i < num_subsystems(); ++i) {
    systems_[i]->GetLeafSystemsAndContexts(&diagram_context.mutable_subcontext(i), leaves);
  }
}

std::unique_ptr<Context> Diagram::AllocateContext() const {
  std::vector<std::unique_ptr<Context>> subcontexts;
  subcontexts.reserve(systems_.size());
  for (const auto& system : systems_) subcontexts.push_back(system->AllocateContext());
  auto context = std::make_unique<DiagramContext>(*this, num_input_ports(), std::move(subcontexts));
  InitializeInputSlots(context.get());
  return context;
}

void Diagram::WireContext(Context* context) const {
  auto& diagram_context = static_cast<DiagramContext&>(*context);
  for (const Connection& connection : connections_) {
    const OutputPort& output = systems_[connection.source.system]->get_output_port(connection.source.port);
    const LeafOutputPort* leaf_port = nullptr;
    const Context* leaf_context = nullptr;
    output.ResolveLeaf(diagram_context.subcontext(connection.source.system), &leaf_port, &leaf_context);
    InputSlot& slot = diagram_context.mutable_subcontext(connection.destination.system)
                          .mutable_input_slot(connection.destination.port);
    slot.upstream_port = leaf_port;
    slot.upstream_context = leaf_context;
  }
  for (int i = 0; i < num_input_ports(); ++i) {
    const InputSlot* outermost = &diagram_context.input_slot(i).source();
    for (const PortLocator& target : exported_inputs_[i]) {
      diagram_context.mutable_subcontext(target.system).mutable_input_slot(target.port).forward = outermost;
    }
  }
  // Parents first: a subdiagram's exports read the slots resolved above.
  for (int i = 0; i < num_subsystems(); ++i) systems_[i]->WireContext(&diagram_context.mutable_subcontext(i));
}

void Diagram::DoSetDefaultContext(Context* context) const {
  auto& diagram_context = static_cast<DiagramContext&>(*context);
  for (int i = 0; i < num_subsystems(); ++i) SetDefaultContextOf(*systems_[i], &diagram_context.mutable_subcontext(i));
}

void Diagram::DoSetRandomContext(Context* context, RandomGenerator* generator) const {
  auto& diagram_context = static_cast<DiagramContext&>(*context);
  for (int i = 0; i < num_subsystems(); ++i) {
    SetRandomContextOf(*systems_[i], &diagram_context.mutable_subcontext(i), generator);
  }
}

void Diagram::DoCopyContext(const Context& source, Context* target) const {
  const auto& from = static_cast<const DiagramContext&>(source);
  auto& to = static_cast<DiagramContext&>(*target);
  for (int i = 0; i < num_input_ports(); ++i) {
    const InputSlot& slot = from.input_slot(i);
    if (!slot.is_wired() && slot.fixed_value != nullptr) get_input_port(i).FixAbstractValue(&to, *slot.fixed_value);
  }
  for (int i = 0; i < num_subsystems(); ++i) CopyContextOf(*systems_[i], from.subcontext(i), &to.mutable_subcontext(i));
}

}  // namespace tracepick::systems
