#include "tracepick/systems/framework/system.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "tracepick/systems/framework/diagram.h"
#include "tracepick/systems/framework/event_dispatcher.h"
#include "tracepick/systems/framework/leaf_system.h"

namespace tracepick::systems {
namespace {

std::atomic<std::uint64_t> g_next_system_id{1};

template <typename PortPtr>
std::string ListNames(const std::vector<PortPtr>& ports) {
  if (ports.empty()) return "(none)";
  std::string names;
  for (const auto& port : ports) names += (names.empty() ? "'" : ", '") + port->get_name() + "'";
  return names;
}

// True if `maybe_ancestor` is `system` or one of the diagrams that contain it.
bool Contains(const System& maybe_ancestor, const System& system) {
  for (const System* s = &system; s != nullptr; s = s->get_parent()) {
    if (s == &maybe_ancestor) return true;
  }
  return false;
}

}  // namespace

System::System(std::string name) : name_(std::move(name)), id_(g_next_system_id.fetch_add(1)) {}

System::~System() = default;

std::string System::GetPathName() const {
  std::string path;
  for (const System* s = this; s != nullptr; s = s->get_parent()) path = "::" + s->name_ + path;
  return path;
}

void System::set_name(std::string name) {
  ThrowIfFrozen("set_name");
  name_ = std::move(name);
}

void System::ThrowIfFrozen(const char* api) const {
  if (is_frozen()) {
    throw std::logic_error(std::string(api) + ": system '" + GetPathName() +
                           "' can no longer change: it was added to a DiagramBuilder or has a context. Declare "
                           "ports, state and events in the constructor.");
  }
}

void System::CheckNewPortName(const char* api, bool input, const std::string& name) const {
  ThrowIfFrozen(api);
  if (name.empty()) {
    throw std::logic_error(std::string(api) + ": system '" + GetPathName() + "': a port name must not be empty");
  }
  if (input ? HasInputPort(name) : HasOutputPort(name)) {
    throw std::logic_error(std::string(api) + ": system '" + GetPathName() + "' already has an " +
                           (input ? "input" : "output") + " port named '" + name + "'");
  }
}

const InputPort& System::AddInputPort(std::unique_ptr<InputPort> port) {
  input_ports_.push_back(std::move(port));
  return *input_ports_.back();
}

const OutputPort& System::AddOutputPort(std::unique_ptr<OutputPort> port) {
  output_ports_.push_back(std::move(port));
  return *output_ports_.back();
}

void System::ThrowBadInputIndex(int index) const {
  throw std::logic_error("System::get_input_port: index " + std::to_string(index) + " is out of range for system '" +
                         GetPathName() + "', which has " + std::to_string(num_input_ports()) +
                         " input port(s): " + ListNames(input_ports_));
}

void System::ThrowBadOutputIndex(int index) const {
  throw std::logic_error("System::get_output_port: index " + std::to_string(index) + " is out of range for system '" +
                         GetPathName() + "', which has " + std::to_string(num_output_ports()) +
                         " output port(s): " + ListNames(output_ports_));
}

const InputPort& System::get_input_port() const {
  if (num_input_ports() != 1) {
    throw std::logic_error("System::get_input_port(): system '" + GetPathName() + "' has " +
                           std::to_string(num_input_ports()) + " input ports (" + ListNames(input_ports_) +
                           "), not exactly one; name the port");
  }
  return *input_ports_[0];
}

const OutputPort& System::get_output_port() const {
  if (num_output_ports() != 1) {
    throw std::logic_error("System::get_output_port(): system '" + GetPathName() + "' has " +
                           std::to_string(num_output_ports()) + " output ports (" + ListNames(output_ports_) +
                           "), not exactly one; name the port");
  }
  return *output_ports_[0];
}

bool System::HasInputPort(std::string_view name) const {
  return std::any_of(input_ports_.begin(), input_ports_.end(), [&](const auto& p) { return p->get_name() == name; });
}

bool System::HasOutputPort(std::string_view name) const {
  return std::any_of(output_ports_.begin(), output_ports_.end(), [&](const auto& p) { return p->get_name() == name; });
}

const InputPort& System::GetInputPort(std::string_view name) const {
  for (const auto& port : input_ports_) {
    if (port->get_name() == name) return *port;
  }
  throw std::logic_error("System::GetInputPort: system '" + GetPathName() + "' has no input port named '" +
                         std::string(name) + "'; its input ports are " + ListNames(input_ports_));
}

const OutputPort& System::GetOutputPort(std::string_view name) const {
  for (const auto& port : output_ports_) {
    if (port->get_name() == name) return *port;
  }
  throw std::logic_error("System::GetOutputPort: system '" + GetPathName() + "' has no output port named '" +
                         std::string(name) + "'; its output ports are " + ListNames(output_ports_));
}

void System::InitializeInputSlots(Context* context) const {
  for (int i = 0; i < num_input_ports(); ++i) context->mutable_input_slot(i).port = input_ports_[i].get();
}

std::unique_ptr<Context> System::CreateDefaultContext() const {
  Freeze();
  std::unique_ptr<Context> context = AllocateContext();
  WireContext(context.get());
  DoSetDefaultContext(context.get());
  return context;
}

void System::SetDefaultContext(Context* context) const {
  if (context == nullptr) throw std::logic_error("System::SetDefaultContext: context is null");
  ValidateContext(*context);
  DoSetDefaultContext(context);
}

void System::SetRandomContext(Context* context, RandomGenerator* generator) const {
  if (context == nullptr || generator == nullptr) {
    throw std::logic_error("System::SetRandomContext: context and generator must not be null");
  }
  ValidateContext(*context);
  DoSetRandomContext(context, generator);
}

std::unique_ptr<Context> System::CloneContext(const Context& context) const {
  ValidateContext(context);
  std::unique_ptr<Context> clone = CreateDefaultContext();
  clone->SetTime(context.get_time());
  DoCopyContext(context, clone.get());
  if (context.is_cache_disabled()) clone->DisableCaching();
  return clone;
}

EventStatus System::RunForcedEvents(EventKind kind, Context* context) const {
  std::vector<std::pair<const LeafSystem*, Context*>> leaves;
  GetLeafSystemsAndContexts(context, &leaves);
  EventDispatcher dispatcher(leaves);
  std::vector<EventDispatcher::EventRef> forced;
  for (int i = 0; i < static_cast<int>(leaves.size()); ++i) {
    for (const Event& event : leaves[i].first->events()) {
      if (event.trigger == TriggerType::kForced && event.kind == kind) forced.push_back({i, &event});
    }
  }
  return dispatcher.Dispatch(kind, {&forced});
}

EventStatus System::ForcedPublish(const Context& context) const {
  ValidateContext(context);
  return RunForcedEvents(EventKind::kPublish, const_cast<Context*>(&context));
}

EventStatus System::ForcedDiscreteUpdate(Context* context) const {
  if (context == nullptr) throw std::logic_error("System::ForcedDiscreteUpdate: context is null");
  ValidateContext(*context);
  return RunForcedEvents(EventKind::kDiscreteUpdate, context);
}

EventStatus System::ForcedUnrestrictedUpdate(Context* context) const {
  if (context == nullptr) throw std::logic_error("System::ForcedUnrestrictedUpdate: context is null");
  ValidateContext(*context);
  return RunForcedEvents(EventKind::kUnrestrictedUpdate, context);
}

bool System::HasDirectFeedthrough(int input_index, int output_index) const {
  get_input_port(input_index);
  get_output_port(output_index);
  const auto pairs = GetDirectFeedthroughs();
  return std::find(pairs.begin(), pairs.end(), std::make_pair(input_index, output_index)) != pairs.end();
}

std::string System::GetGraphvizString() const {
  std::ostringstream out;
  out << "digraph \"" << name_ << "\" {\n"
      << "  rankdir=LR;\n"
      << "  node [fontname=\"Helvetica\", fontsize=10];\n"
      << "  edge [fontname=\"Helvetica\", fontsize=9];\n";
  WriteGraphviz(out);
  out << "}\n";
  return out.str();
}

void System::ThrowContextMismatch(const Context& context) const {
  const System& owner = context.system();
  std::string message = "Context mismatch: system '" + GetPathName() + "' was given ";
  if (Contains(owner, *this)) {
    message += "the context of '" + owner.GetPathName() +
               "', a diagram that contains it. Use diagram.GetSubsystemContext(system, context) to get the "
               "subsystem's own context.";
  } else if (Contains(*this, owner)) {
    message += "the context of its subsystem '" + owner.GetPathName() + "'. Pass the context of '" +
               GetPathName() + "' itself (the root context, or GetSubsystemContext of it).";
  } else {
    message += "a context created for a different system, '" + owner.GetPathName() + "'.";
  }
  throw std::logic_error(message);
}

}  // namespace tracepick::systems
