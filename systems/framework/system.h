#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tracepick/common/random_generator.h"
#include "tracepick/systems/framework/context.h"
#include "tracepick/systems/framework/dependency_ticket.h"
#include "tracepick/systems/framework/event.h"
#include "tracepick/systems/framework/input_port.h"
#include "tracepick/systems/framework/output_port.h"

namespace tracepick::systems {

class Diagram;
class LeafSystem;

/// Base of every block (LeafSystem) and of Diagram. A System is a const description: ports,
/// state layout, events. Every value lives in a Context created by CreateDefaultContext(), so one
/// System serves many contexts, on many threads at once (one context per thread).
///
/// Errors in use (wrong context, unknown port, bad index) throw std::logic_error naming the
/// system path and port.
class System {
 public:
  virtual ~System();
  System(const System&) = delete;
  System& operator=(const System&) = delete;

  /// The name given at construction or by DiagramBuilder::AddNamedSystem.
  const std::string& get_name() const { return name_; }
  /// "::outer::inner::this", from the root diagram down.
  std::string GetPathName() const;
  /// A process-unique id; every context records the id of the system that created it.
  std::uint64_t id() const { return id_; }
  /// The diagram this system belongs to, or nullptr.
  const Diagram* get_parent() const { return parent_; }
  /// Index of this system among its parent's subsystems (-1 without parent).
  int index_in_parent() const { return index_in_parent_; }

  // --- Ports.
  int num_input_ports() const { return static_cast<int>(input_ports_.size()); }
  int num_output_ports() const { return static_cast<int>(output_ports_.size()); }
  const InputPort& get_input_port(int index) const {
    if (index < 0 || index >= num_input_ports()) ThrowBadInputIndex(index);
    return *input_ports_[index];
  }
  const OutputPort& get_output_port(int index) const {
    if (index < 0 || index >= num_output_ports()) ThrowBadOutputIndex(index);
    return *output_ports_[index];
  }
  /// The only input (output) port; throws if there is not exactly one.
  const InputPort& get_input_port() const;
  const OutputPort& get_output_port() const;
  /// By name; throws listing the valid names if there is none.
  const InputPort& GetInputPort(std::string_view name) const;
  const OutputPort& GetOutputPort(std::string_view name) const;
  bool HasInputPort(std::string_view name) const;
  bool HasOutputPort(std::string_view name) const;

  // --- Contexts.
  /// A new context with default state and parameters, time 0, nothing fixed.
  std::unique_ptr<Context> CreateDefaultContext() const;
  /// Resets state and parameters of `context` (and every subcontext) to their defaults.
  void SetDefaultContext(Context* context) const;
  /// Resets to defaults, then lets each leaf draw its random state and parameters from
  /// `generator`, in subsystem order (deterministic).
  void SetRandomContext(Context* context, RandomGenerator* generator) const;
  /// A deep copy of a root context of this system.
  std::unique_ptr<Context> CloneContext(const Context& context) const;
  /// Throws std::logic_error if `context` was not created for this system, saying what it is.
  void ValidateContext(const Context& context) const {
    if (context.system_id() != id_) ThrowContextMismatch(context);
  }

  // --- Forced events (run explicitly, not by the Simulator).
  EventStatus ForcedPublish(const Context& context) const;
  /// Runs every forced discrete-update handler and commits the result.
  EventStatus ForcedDiscreteUpdate(Context* context) const;
  /// Runs every forced unrestricted-update handler and commits the result.
  EventStatus ForcedUnrestrictedUpdate(Context* context) const;

  // --- Structure.
  /// (input index, output index) pairs where the output depends directly on the input.
  virtual std::vector<std::pair<int, int>> GetDirectFeedthroughs() const = 0;
  bool HasDirectFeedthrough(int input_index, int output_index) const;
  /// Graphviz DOT text of this system (a diagram shows nested diagrams as clusters).
  std::string GetGraphvizString() const;

  // --- Dependency tickets for Declare* prerequisites.
  static DependencyTicket nothing_ticket() { return {DependencyTicket::Kind::kNothing}; }
  static DependencyTicket time_ticket() { return {DependencyTicket::Kind::kTime}; }
  static DependencyTicket discrete_state_ticket() { return {DependencyTicket::Kind::kDiscreteState}; }
  static DependencyTicket abstract_state_ticket() { return {DependencyTicket::Kind::kAbstractState}; }
  static DependencyTicket all_state_ticket() { return {DependencyTicket::Kind::kAllState}; }
  static DependencyTicket all_parameters_ticket() { return {DependencyTicket::Kind::kParameters}; }
  static DependencyTicket all_input_ports_ticket() { return {DependencyTicket::Kind::kAllInputPorts}; }
  static DependencyTicket all_sources_ticket() { return {DependencyTicket::Kind::kAllSources}; }
  static DependencyTicket input_port_ticket(int index) { return {DependencyTicket::Kind::kInputPort, index}; }
  static DependencyTicket cache_entry_ticket(int index) { return {DependencyTicket::Kind::kCacheEntry, index}; }

  // --- Internal hooks used by Diagram, DiagramBuilder and the Simulator.
  /// Allocates an unwired context tree with default-constructed values.
  virtual std::unique_ptr<Context> AllocateContext() const = 0;
  /// Resolves input sources and dependency subscriptions; called parent first.
  virtual void WireContext(Context* context) const = 0;
  /// Every leaf system with its context, depth first in subsystem order.
  virtual void GetLeafSystemsAndContexts(Context* context,
                                         std::vector<std::pair<const LeafSystem*, Context*>>* leaves) const = 0;
  /// Writes one node (leaf) or cluster (diagram) of the Graphviz drawing.
  virtual void WriteGraphviz(std::ostream& out) const = 0;
  /// Graphviz node id of this system.
  std::string graphviz_id() const { return "s" + std::to_string(id_); }

 protected:
  explicit System(std::string name);

  /// Sets the name; only before the system is added to a builder or has a context.
  void set_name(std::string name);
  /// Throws std::logic_error if the system can no longer be changed (`api` names the caller).
  void ThrowIfFrozen(const char* api) const;
  bool is_frozen() const { return frozen_.load(std::memory_order_relaxed); }

  const InputPort& AddInputPort(std::unique_ptr<InputPort> port);
  const OutputPort& AddOutputPort(std::unique_ptr<OutputPort> port);
  /// Throws std::logic_error unless `name` is a valid new port name for `kind` ports.
  void CheckNewPortName(const char* api, bool input, const std::string& name) const;

  /// Sets slot owners of a freshly allocated context.
  void InitializeInputSlots(Context* context) const;

  virtual void DoSetDefaultContext(Context* context) const = 0;
  virtual void DoSetRandomContext(Context* context, RandomGenerator* generator) const = 0;
  /// Copies values (not time) from `source` into `target`; both belong to this system.
  virtual void DoCopyContext(const Context& source, Context* target) const = 0;

  /// For subclasses that forward to subsystems.
  static void SetDefaultContextOf(const System& system, Context* context) { system.DoSetDefaultContext(context); }
  static void SetRandomContextOf(const System& system, Context* context, RandomGenerator* generator) {
    system.DoSetRandomContext(context, generator);
  }
  static void CopyContextOf(const System& system, const Context& source, Context* target) {
    system.DoCopyContext(source, target);
  }

 private:
  friend class Diagram;
  friend class DiagramBuilder;

  [[noreturn]] void ThrowContextMismatch(const Context& context) const;
  [[noreturn]] void ThrowBadInputIndex(int index) const;
  [[noreturn]] void ThrowBadOutputIndex(int index) const;
  EventStatus RunForcedEvents(EventKind kind, Context* context) const;
  void Freeze() const { frozen_.store(true, std::memory_order_relaxed); }

  std::string name_;
  std::uint64_t id_;
  const Diagram* parent_{nullptr};
  int index_in_parent_{-1};
  mutable std::atomic<bool> frozen_{false};
  std::vector<std::unique_ptr<InputPort>> input_ports_;
  std::vector<std::unique_ptr<OutputPort>> output_ports_;
};

}  // namespace tracepick::systems
