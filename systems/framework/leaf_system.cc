#include "tracepick/systems/framework/leaf_system.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "tracepick/systems/framework/leaf_context.h"

namespace tracepick::systems {
namespace {

using Kind = DependencyTicket::Kind;

std::string Number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.9g", value);
  return buffer;
}

void CheckPeriodicTiming(const char* api, const std::string& system, double period, double offset) {
  if (!(period > 0.0) || !std::isfinite(period)) {
    throw std::logic_error(std::string(api) + ": system '" + system + "': the period must be positive and finite, got " +
                           Number(period));
  }
  if (!(offset >= 0.0) || !std::isfinite(offset)) {
    throw std::logic_error(std::string(api) + ": system '" + system +
                           "': the offset must be finite and non-negative, got " + Number(offset));
  }
}

}  // namespace

LeafSystem::LeafSystem(std::string name) : System(std::move(name)) {}

LeafSystem::~LeafSystem() = default;

const CacheEntry& LeafSystem::get_cache_entry(int index) const {
  if (index < 0 || index >= num_cache_entries()) {
    throw std::logic_error("LeafSystem::get_cache_entry: index " + std::to_string(index) +
                           " is out of range for system '" + GetPathName() + "', which has " +
                           std::to_string(num_cache_entries()) + " cache entries");
  }
  return *cache_entries_[index];
}

const AbstractValue& LeafSystem::EvalCacheEntry(const Context& context, int index) const {
  ValidateContext(context);
  return get_cache_entry(index).EvalUnchecked(context);
}

AbstractValue& LeafSystem::get_mutable_cache_value(const Context& context, int index) const {
  ValidateContext(context);
  get_cache_entry(index);
  return *context.as_leaf()->cache_value(index).value;
}

// ------------------------------------------------------------------ ports

const InputPort& LeafSystem::DeclareVectorInputPort(std::string name, int size, InputPortOptions options) {
  CheckNewPortName("DeclareVectorInputPort", true, name);
  if (size < 0) {
    throw std::logic_error("DeclareVectorInputPort: system '" + GetPathName() + "', port '" + name +
                           "': size must be >= 0, got " + std::to_string(size));
  }
  return AddInputPort(std::make_unique<InputPort>(*this, std::move(name), num_input_ports(), PortDataType::kVector,
                                                  size, AbstractValue::Make(Eigen::VectorXd::Zero(size).eval()),
                                                  options));
}

const InputPort& LeafSystem::DeclareAbstractInputPort(std::string name, const AbstractValue& model,
                                                      InputPortOptions options) {
  CheckNewPortName("DeclareAbstractInputPort", true, name);
  return AddInputPort(std::make_unique<InputPort>(*this, std::move(name), num_input_ports(), PortDataType::kAbstract,
                                                  0, model.Clone(), options));
}

const OutputPort& LeafSystem::DeclareVectorOutputPort(std::string name, int size, VectorCalc calc,
                                                      std::vector<DependencyTicket> prerequisites) {
  if (!calc) throw std::logic_error("DeclareVectorOutputPort: system '" + GetPathName() + "': calc is empty");
  return AddVectorOutputPort(
      std::move(name), size,
      [calc = std::move(calc), size, this](const Context& context, AbstractValue* value) {
        Eigen::VectorXd& y = static_cast<Value<Eigen::VectorXd>*>(value)->get_mutable_value();
        calc(context, &y);
        if (y.size() != size) ThrowOutputResized(context, y.size());
      },
      std::move(prerequisites));
}

const OutputPort& LeafSystem::AddVectorOutputPort(std::string name, int size, CacheEntry::CalcCallback calc,
                                                  std::vector<DependencyTicket> prerequisites) {
  CheckNewPortName("DeclareVectorOutputPort", false, name);
  if (size < 0) {
    throw std::logic_error("DeclareVectorOutputPort: system '" + GetPathName() + "', port '" + name +
                           "': size must be >= 0, got " + std::to_string(size));
  }
  const int cache_index = AddCacheEntry("DeclareVectorOutputPort", "output port '" + name + "'",
                                        AbstractValue::Make(Eigen::VectorXd::Zero(size).eval()), std::move(calc),
                                        std::move(prerequisites));
  return AddOutputPort(std::make_unique<LeafOutputPort>(*this, std::move(name), num_output_ports(),
                                                        PortDataType::kVector, size, *cache_entries_[cache_index]));
}

void LeafSystem::ThrowOutputResized(const Context& context, Eigen::Index produced) const {
  // Find which vector output is being computed (the one whose cache entry is in progress).
  std::string port = "a vector output port";
  int size = -1;
  for (int i = 0; i < num_output_ports(); ++i) {
    const auto& output = static_cast<const LeafOutputPort&>(get_output_port(i));
    if (context.as_leaf()->cache_value(output.cache_entry().index()).in_progress) {
      port = "output port '" + output.get_name() + "'";
      size = output.size();
    }
  }
  throw std::logic_error(port + " of system '" + GetPathName() + "' is declared with size " + std::to_string(size) +
                         " but its calc produced a vector of size " + std::to_string(produced));
}

const OutputPort& LeafSystem::DeclareAbstractOutputPort(std::string name, const AbstractValue& model,
                                                        CacheEntry::CalcCallback calc,
                                                        std::vector<DependencyTicket> prerequisites) {
  CheckNewPortName("DeclareAbstractOutputPort", false, name);
  if (!calc) throw std::logic_error("DeclareAbstractOutputPort: system '" + GetPathName() + "': calc is empty");
  const int cache_index = AddCacheEntry("DeclareAbstractOutputPort", "output port '" + name + "'", model.Clone(),
                                        std::move(calc), std::move(prerequisites));
  return AddOutputPort(std::make_unique<LeafOutputPort>(*this, std::move(name), num_output_ports(),
                                                        PortDataType::kAbstract, 0, *cache_entries_[cache_index]));
}

const OutputPort& LeafSystem::DeclareStateOutputPort(std::string name, int discrete_group) {
  if (discrete_group < 0 || discrete_group >= num_discrete_state_groups()) {
    throw std::logic_error("DeclareStateOutputPort: system '" + GetPathName() + "' has no discrete state group " +
                           std::to_string(discrete_group));
  }
  const int size = static_cast<int>(discrete_state_models_[discrete_group].size());
  return DeclareVectorOutputPort(
      std::move(name), size,
      [discrete_group](const Context& context, Eigen::VectorXd* y) {
        *y = context.get_discrete_state(discrete_group);
      },
      {discrete_state_ticket()});
}

const OutputPort& LeafSystem::DeclareAbstractStateOutputPort(std::string name, int abstract_index) {
  if (abstract_index < 0 || abstract_index >= num_abstract_states()) {
    throw std::logic_error("DeclareAbstractStateOutputPort: system '" + GetPathName() + "' has no abstract state " +
                           std::to_string(abstract_index));
  }
  return DeclareAbstractOutputPort(
      std::move(name), *abstract_state_models_[abstract_index],
      [abstract_index](const Context& context, AbstractValue* value) {
        value->SetFrom(context.get_state().abstract.get_abstract(abstract_index));
      },
      {abstract_state_ticket()});
}

// ----------------------------------------------------- state and parameters

int LeafSystem::DeclareDiscreteState(const Eigen::VectorXd& initial_value) {
  ThrowIfFrozen("DeclareDiscreteState");
  discrete_state_models_.push_back(initial_value);
  return num_discrete_state_groups() - 1;
}

int LeafSystem::DeclareAbstractState(const AbstractValue& initial_value) {
  ThrowIfFrozen("DeclareAbstractState");
  abstract_state_models_.push_back(initial_value.Clone());
  return num_abstract_states() - 1;
}

int LeafSystem::DeclareNumericParameter(const Eigen::VectorXd& default_value) {
  ThrowIfFrozen("DeclareNumericParameter");
  numeric_parameter_models_.push_back(default_value);
  return num_numeric_parameters() - 1;
}

int LeafSystem::DeclareAbstractParameter(const AbstractValue& default_value) {
  ThrowIfFrozen("DeclareAbstractParameter");
  abstract_parameter_models_.push_back(default_value.Clone());
  return num_abstract_parameters() - 1;
}

int LeafSystem::DeclareCacheEntry(std::string description, const AbstractValue& model, CacheEntry::CalcCallback calc,
                                  std::vector<DependencyTicket> prerequisites) {
  if (!calc) throw std::logic_error("DeclareCacheEntry: system '" + GetPathName() + "': calc is empty");
  return AddCacheEntry("DeclareCacheEntry", std::move(description), model.Clone(), std::move(calc),
                       std::move(prerequisites));
}

int LeafSystem::AddCacheEntry(const char* api, std::string description, std::unique_ptr<AbstractValue> model,
                              CacheEntry::CalcCallback calc, std::vector<DependencyTicket> prerequisites) {
  ThrowIfFrozen(api);
  ValidatePrerequisites(api, description, prerequisites);
  const int index = num_cache_entries();
  cache_entries_.push_back(std::make_unique<CacheEntry>(*this, index, std::move(description), std::move(model),
                                                        std::move(calc), std::move(prerequisites)));
  return index;
}

void LeafSystem::ValidatePrerequisites(const char* api, const std::string& what,
                                       const std::vector<DependencyTicket>& prerequisites) const {
  const std::string where = std::string(api) + ": system '" + GetPathName() + "', " + what + ": ";
  if (prerequisites.empty()) {
    throw std::logic_error(where + "the prerequisite list is empty; use {nothing_ticket()} for a value that "
                                   "depends on nothing");
  }
  for (const DependencyTicket& ticket : prerequisites) {
    if (ticket.kind() == Kind::kInputPort && (ticket.index() < 0 || ticket.index() >= num_input_ports())) {
      throw std::logic_error(where + "input_port_ticket(" + std::to_string(ticket.index()) +
                             ") names no declared input port (declare inputs before outputs)");
    }
    if (ticket.kind() == Kind::kCacheEntry && (ticket.index() < 0 || ticket.index() >= num_cache_entries())) {
      throw std::logic_error(where + "cache_entry_ticket(" + std::to_string(ticket.index()) +
                             ") names no earlier cache entry");
    }
  }
}

void LeafSystem::SetDefaultState(const Context&, State* state) const {
  for (int i = 0; i < num_discrete_state_groups(); ++i) state->discrete.set_value(i, discrete_state_models_[i]);
  for (int i = 0; i < num_abstract_states(); ++i) state->abstract.get_mutable_abstract(i).SetFrom(*abstract_state_models_[i]);
}

void LeafSystem::SetRandomState(const Context&, State*, RandomGenerator*) const {}

void LeafSystem::SetDefaultParameters(const Context&, Parameters* parameters) const {
  for (int i = 0; i < num_numeric_parameters(); ++i) parameters->numeric.set_value(i, numeric_parameter_models_[i]);
  for (int i = 0; i < num_abstract_parameters(); ++i) {
    parameters->abstract.get_mutable_abstract(i).SetFrom(*abstract_parameter_models_[i]);
  }
}

void LeafSystem::SetRandomParameters(const Context&, Parameters*, RandomGenerator*) const {}

// --------------------------------------------------------------------- events

void LeafSystem::AddEvent(Event event) {
  ThrowIfFrozen("LeafSystem::AddEvent");
  const bool handler_matches = (event.kind == EventKind::kPublish && event.publish) ||
                               (event.kind == EventKind::kDiscreteUpdate && event.discrete_update) ||
                               (event.kind == EventKind::kUnrestrictedUpdate && event.unrestricted_update);
  if (!handler_matches) {
    throw std::logic_error(std::string("LeafSystem::AddEvent: system '") + GetPathName() + "': a " +
                           to_string(event.kind) + " event needs a " + to_string(event.kind) + " handler");
  }
  if (event.trigger == TriggerType::kPeriodic) {
    CheckPeriodicTiming("LeafSystem::AddEvent (periodic)", GetPathName(), event.period, event.offset);
  }
  events_.push_back(std::move(event));
}

void LeafSystem::AddEvent(EventKind kind, TriggerType trigger, double period, double offset, PublishHandler handler) {
  Event event{kind, trigger, period, offset, std::move(handler), {}, {}};
  AddEvent(std::move(event));
}

void LeafSystem::AddEvent(EventKind kind, TriggerType trigger, double period, double offset,
                          DiscreteUpdateHandler handler) {
  Event event{kind, trigger, period, offset, {}, std::move(handler), {}};
  AddEvent(std::move(event));
}

void LeafSystem::AddEvent(EventKind kind, TriggerType trigger, double period, double offset,
                          UnrestrictedUpdateHandler handler) {
  Event event{kind, trigger, period, offset, {}, {}, std::move(handler)};
  AddEvent(std::move(event));
}

EventStatus LeafSystem::WithPath(EventStatus status) const {
  if (status.severity() >= EventStatus::Severity::kReachedTermination) status.set_system_path(GetPathName());
  return status;
}

EventStatus LeafSystem::RunPublish(const Event& event, const Context& context) const {
  return WithPath(event.publish(context));
}

EventStatus LeafSystem::RunDiscreteUpdate(const Event& event, const Context& context, DiscreteValues* next) const {
  return WithPath(event.discrete_update(context, next));
}

EventStatus LeafSystem::RunUnrestrictedUpdate(const Event& event, const Context& context, State* next) const {
  return WithPath(event.unrestricted_update(context, next));
}

void LeafSystem::GetLeafSystemsAndContexts(Context* context,
                                           std::vector<std::pair<const LeafSystem*, Context*>>* leaves) const {
  ValidateContext(*context);
  leaves->emplace_back(this, context);
}

// ------------------------------------------------------------------ contexts

std::unique_ptr<Context> LeafSystem::AllocateContext() const {
  State state;
  state.discrete = DiscreteValues(discrete_state_models_);
  std::vector<std::unique_ptr<AbstractValue>> abstract;
  for (const auto& model : abstract_state_models_) abstract.push_back(model->Clone());
  state.abstract = AbstractValues(std::move(abstract));
  Parameters parameters;
  parameters.numeric = DiscreteValues(numeric_parameter_models_);
  std::vector<std::unique_ptr<AbstractValue>> abstract_parameters;
  for (const auto& model : abstract_parameter_models_) abstract_parameters.push_back(model->Clone());
  parameters.abstract = AbstractValues(std::move(abstract_parameters));
  std::vector<std::unique_ptr<AbstractValue>> cache_models;
  cache_models.reserve(cache_entries_.size());
  for (const auto& entry : cache_entries_) cache_models.push_back(entry->model_value().Clone());
  auto context = std::make_unique<LeafContext>(*this, num_input_ports(), std::move(state), std::move(parameters),
                                               std::move(cache_models));
  InitializeInputSlots(context.get());
  return context;
}

void LeafSystem::SubscribeToPrerequisite(LeafContext* context, const DependencyTicket& ticket,
                                         DependencyTracker* subscriber) const {
  switch (ticket.kind()) {
    case Kind::kNothing: break;
    case Kind::kTime: context->time_tracker().Subscribe(subscriber); break;
    case Kind::kDiscreteState: context->discrete_state_tracker().Subscribe(subscriber); break;
    case Kind::kAbstractState: context->abstract_state_tracker().Subscribe(subscriber); break;
    case Kind::kAllState:
      context->discrete_state_tracker().Subscribe(subscriber);
      context->abstract_state_tracker().Subscribe(subscriber);
      break;
    case Kind::kParameters: context->parameter_tracker().Subscribe(subscriber); break;
    case Kind::kAllInputPorts:
      for (int i = 0; i < num_input_ports(); ++i) SubscribeToInput(context, i, subscriber);
      break;
    case Kind::kAllSources:
      for (Kind kind : {Kind::kTime, Kind::kAllState, Kind::kParameters, Kind::kAllInputPorts}) {
        SubscribeToPrerequisite(context, DependencyTicket(kind), subscriber);
      }
      break;
    case Kind::kInputPort: SubscribeToInput(context, ticket.index(), subscriber); break;
    case Kind::kCacheEntry: context->cache_value(ticket.index()).tracker.Subscribe(subscriber); break;
  }
}

// Subscribes straight to whatever produces the input's value — the upstream leaf's cache entry,
// or the slot where a value can be fixed — so a change reaches dependents in one hop, whatever
// the diagram nesting. (Diagrams wire their slots before their children, so sources are known.)
void LeafSystem::SubscribeToInput(LeafContext* context, int index, DependencyTracker* subscriber) const {
  const InputSlot& source = context->input_slot(index).source();
  if (source.upstream_port != nullptr) {
    source.upstream_context->as_leaf()->cache_value(source.upstream_port->cache_entry().index()).tracker.Subscribe(
        subscriber);
  } else {
    const_cast<InputSlot&>(source).tracker.Subscribe(subscriber);
  }
}

void LeafSystem::WireContext(Context* context) const {
  LeafContext* leaf = context->as_mutable_leaf();
  for (const auto& entry : cache_entries_) {
    CacheEntryValue& value = leaf->cache_value(entry->index());
    value.depends_on_nothing = true;
    for (const DependencyTicket& ticket : entry->prerequisites()) {
      if (ticket.kind() != Kind::kNothing) value.depends_on_nothing = false;
      SubscribeToPrerequisite(leaf, ticket, &value.tracker);
    }
  }
}

void LeafSystem::DoSetDefaultContext(Context* context) const {
  LeafContext& leaf = *context->as_mutable_leaf();
  SetDefaultState(leaf, &leaf.mutable_state());
  SetDefaultParameters(leaf, &leaf.mutable_parameters());
}

void LeafSystem::DoSetRandomContext(Context* context, RandomGenerator* generator) const {
  DoSetDefaultContext(context);
  LeafContext& leaf = *context->as_mutable_leaf();
  SetRandomState(leaf, &leaf.mutable_state(), generator);
  SetRandomParameters(leaf, &leaf.mutable_parameters(), generator);
}

void LeafSystem::DoCopyContext(const Context& source, Context* target) const {
  LeafContext& to = *target->as_mutable_leaf();
  const LeafContext& from = *source.as_leaf();
  to.mutable_state().SetFrom(from.state());
  to.mutable_parameters().SetFrom(from.parameters());
  for (int i = 0; i < num_input_ports(); ++i) {
    const InputSlot& slot = from.input_slot(i);
    if (!slot.is_wired() && slot.fixed_value != nullptr) get_input_port(i).FixAbstractValue(&to, *slot.fixed_value);
  }
}

// ------------------------------------------------------------------ structure

void LeafSystem::CollectInputDependencies(int cache_index, std::vector<bool>* inputs) const {
  for (const DependencyTicket& ticket : cache_entries_[cache_index]->prerequisites()) {
    switch (ticket.kind()) {
      case Kind::kAllInputPorts:
      case Kind::kAllSources: inputs->assign(inputs->size(), true); break;
      case Kind::kInputPort: (*inputs)[ticket.index()] = true; break;
      case Kind::kCacheEntry: CollectInputDependencies(ticket.index(), inputs); break;
      default: break;
    }
  }
}

std::vector<std::pair<int, int>> LeafSystem::GetDirectFeedthroughs() const {
  std::vector<std::pair<int, int>> pairs;
  for (int out = 0; out < num_output_ports(); ++out) {
    const auto& port = static_cast<const LeafOutputPort&>(get_output_port(out));
    std::vector<bool> inputs(num_input_ports(), false);
    CollectInputDependencies(port.cache_entry().index(), &inputs);
    for (int in = 0; in < num_input_ports(); ++in) {
      if (inputs[in]) pairs.emplace_back(in, out);
    }
  }
  return pairs;
}

}  // namespace tracepick::systems
