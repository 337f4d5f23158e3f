#pragma once

#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "tracepick/systems/framework/cache_entry.h"
#include "tracepick/systems/framework/leaf_output_port.h"
#include "tracepick/systems/framework/system.h"

namespace tracepick::systems {

namespace internal {
template <typename T>
struct Identity {
  using type = T;
};
template <typename T>
using NonDeduced = typename Identity<T>::type;
/// Typed Declare* overloads are for plain value types; AbstractValue goes to the untyped ones.
template <typename T>
using IfNotAbstract = std::enable_if_t<!std::is_base_of_v<AbstractValue, T>, int>;
}  // namespace internal

/// Base class of every block. A subclass declares, in its constructor only, its
///  - input ports (vector or abstract, required by default),
///  - output ports with a calc function and the prerequisites the result depends on
///    (default: all sources, i.e. time, state, parameters and every input — conservative for
///    caching, and it makes the output direct-feedthrough from every input),
///  - discrete and abstract state, numeric and abstract parameters, cache entries,
///  - events: initialization, periodic, per-step and forced; publish, discrete update and
///    unrestricted update.
/// Calc and handler functions are const members that read only the context.
///
/// Test a block at its ports: CreateDefaultContext(), FixValue() on inputs, Eval() an output or
/// run an update (see systems/framework/testing/port_harness.h).
class LeafSystem : public System {
 public:
  ~LeafSystem() override;

  const std::vector<Event>& events() const { return events_; }
  int num_cache_entries() const { return static_cast<int>(cache_entries_.size()); }
  const CacheEntry& get_cache_entry(int index) const;
  int num_discrete_state_groups() const { return static_cast<int>(discrete_state_models_.size()); }
  int num_abstract_states() const { return static_cast<int>(abstract_state_models_.size()); }
  int num_numeric_parameters() const { return static_cast<int>(numeric_parameter_models_.size()); }
  int num_abstract_parameters() const { return static_cast<int>(abstract_parameter_models_.size()); }

  /// The cached value of a cache entry in `context` (checked).
  const AbstractValue& EvalCacheEntry(const Context& context, int index) const;
  template <typename T>
  const T& EvalCacheEntry(const Context& context, int index) const {
    return EvalCacheEntry(context, index).get_value<T>();
  }

  std::vector<std::pair<int, int>> GetDirectFeedthroughs() const override;

  /// Runs one event's handler on `context` (whose state it may then commit). Used by the
  /// Simulator; the status carries this system's path.
  EventStatus RunPublish(const Event& event, const Context& context) const;
  EventStatus RunDiscreteUpdate(const Event& event, const Context& context, DiscreteValues* next) const;
  EventStatus RunUnrestrictedUpdate(const Event& event, const Context& context, State* next) const;

  void GetLeafSystemsAndContexts(Context* context,
                                 std::vector<std::pair<const LeafSystem*, Context*>>* leaves) const override;
  std::unique_ptr<Context> AllocateContext() const override;
  void WireContext(Context* context) const override;
  void WriteGraphviz(std::ostream& out) const override;

 protected:
  explicit LeafSystem(std::string name = "");

  // ---------------------------------------------------------------- input ports
  const InputPort& DeclareVectorInputPort(std::string name, int size, InputPortOptions options = {});
  const InputPort& DeclareAbstractInputPort(std::string name, const AbstractValue& model,
                                            InputPortOptions options = {});
  template <typename T, internal::IfNotAbstract<T> = 0>
  const InputPort& DeclareAbstractInputPort(std::string name, const T& model = T{}, InputPortOptions options = {}) {
    return DeclareAbstractInputPort(std::move(name), Value<T>(model), options);
  }

  // --------------------------------------------------------------- output ports
  using VectorCalc = std::function<void(const Context&, Eigen::VectorXd*)>;

  const OutputPort& DeclareVectorOutputPort(std::string name, int size, VectorCalc calc,
                                            std::vector<DependencyTicket> prerequisites = {all_sources_ticket()});
  /// `calc` is a const member of the subclass: void CalcY(const Context&, Eigen::VectorXd*) const.
  template <class MySystem>
  const OutputPort& DeclareVectorOutputPort(std::string name, int size,
                                            void (MySystem::*calc)(const Context&, Eigen::VectorXd*) const,
                                            std::vector<DependencyTicket> prerequisites = {all_sources_ticket()}) {
    const MySystem* self = Self<MySystem>();
    // One indirection on the hot path: the member is called straight from the cache entry.
    return AddVectorOutputPort(
        std::move(name), size,
        [self, calc, size](const Context& c, AbstractValue* value) {
          Eigen::VectorXd& y = static_cast<Value<Eigen::VectorXd>*>(value)->get_mutable_value();
          (self->*calc)(c, &y);
          if (y.size() != size) self->ThrowOutputResized(c, y.size());
        },
        std::move(prerequisites));
  }

  const OutputPort& DeclareAbstractOutputPort(std::string name, const AbstractValue& model,
                                              CacheEntry::CalcCallback calc,
                                              std::vector<DependencyTicket> prerequisites = {all_sources_ticket()});
  template <typename T, internal::IfNotAbstract<T> = 0>
  const OutputPort& DeclareAbstractOutputPort(std::string name, const T& model,
                                              internal::NonDeduced<std::function<void(const Context&, T*)>> calc,
                                              std::vector<DependencyTicket> prerequisites = {all_sources_ticket()}) {
    return DeclareAbstractOutputPort(std::move(name), Value<T>(model), WrapTypedCalc<T>(std::move(calc)),
                                     std::move(prerequisites));
  }
  /// `calc` is a const member: void CalcY(const Context&, T*) const. The model is T{}.
  template <class MySystem, typename T>
  const OutputPort& DeclareAbstractOutputPort(std::string name, void (MySystem::*calc)(const Context&, T*) const,
                                              std::vector<DependencyTicket> prerequisites = {all_sources_ticket()}) {
    return DeclareAbstractOutputPort(std::move(name), T{}, calc, std::move(prerequisites));
  }
  template <class MySystem, typename T>
  const OutputPort& DeclareAbstractOutputPort(std::string name, const internal::NonDeduced<T>& model,
                                              void (MySystem::*calc)(const Context&, T*) const,
                                              std::vector<DependencyTicket> prerequisites = {all_sources_ticket()}) {
    const MySystem* self = Self<MySystem>();
    return DeclareAbstractOutputPort<T>(
        std::move(name), model, [self, calc](const Context& c, T* y) { (self->*calc)(c, y); },
        std::move(prerequisites));
  }

  /// An output that copies a discrete state group (depends on discrete state only, so it breaks
  /// algebraic loops).
  const OutputPort& DeclareStateOutputPort(std::string name, int discrete_group);
  /// An output that copies an abstract state value.
  const OutputPort& DeclareAbstractStateOutputPort(std::string name, int abstract_index);

  // ------------------------------------------------------- state and parameters
  /// Returns the group index.
  int DeclareDiscreteState(const Eigen::VectorXd& initial_value);
  int DeclareDiscreteState(int size) { return DeclareDiscreteState(Eigen::VectorXd::Zero(size)); }
  int DeclareAbstractState(const AbstractValue& initial_value);
  template <typename T, internal::IfNotAbstract<T> = 0>
  int DeclareAbstractState(const T& initial_value) {
    return DeclareAbstractState(Value<T>(initial_value));
  }
  int DeclareNumericParameter(const Eigen::VectorXd& default_value);
  int DeclareAbstractParameter(const AbstractValue& default_value);
  template <typename T, internal::IfNotAbstract<T> = 0>
  int DeclareAbstractParameter(const T& default_value) {
    return DeclareAbstractParameter(Value<T>(default_value));
  }

  /// A cached intermediate result. Prerequisites may name only earlier cache entries.
  int DeclareCacheEntry(std::string description, const AbstractValue& model, CacheEntry::CalcCallback calc,
                        std::vector<DependencyTicket> prerequisites = {all_sources_ticket()});
  template <typename T, internal::IfNotAbstract<T> = 0>
  int DeclareCacheEntry(std::string description, const T& model,
                        internal::NonDeduced<std::function<void(const Context&, T*)>> calc,
                        std::vector<DependencyTicket> prerequisites = {all_sources_ticket()}) {
    return DeclareCacheEntry(std::move(description), Value<T>(model), WrapTypedCalc<T>(std::move(calc)),
                             std::move(prerequisites));
  }
  /// Per-context storage that a publish handler may write (e.g. a log): a cache entry with no
  /// prerequisites, never recomputed. Only for data that is not state.
  AbstractValue& get_mutable_cache_value(const Context& context, int index) const;

  /// Default state of a new context: the declared initial values. Override to compute them.
  virtual void SetDefaultState(const Context& context, State* state) const;
  /// Random state for Monte-Carlo trials; the default keeps the default state.
  virtual void SetRandomState(const Context& context, State* state, RandomGenerator* generator) const;
  virtual void SetDefaultParameters(const Context& context, Parameters* parameters) const;
  virtual void SetRandomParameters(const Context& context, Parameters* parameters, RandomGenerator* generator) const;

  // --------------------------------------------------------------------- events
  // Handlers are const members (or callables) returning EventStatus or void (= Succeeded):
  //   publish:             R Handler(const Context&) const
  //   discrete update:     R Handler(const Context&, DiscreteValues* next) const
  //   unrestricted update: R Handler(const Context&, State* next) const
  // Periods must be positive and finite, offsets finite and >= 0.
  template <class MySystem, typename R>
  void DeclarePeriodicPublishEvent(double period, double offset, R (MySystem::*handler)(const Context&) const) {
    AddEvent(EventKind::kPublish, TriggerType::kPeriodic, period, offset, WrapPublish(handler));
  }
  template <class MySystem, typename R>
  void DeclarePeriodicDiscreteUpdateEvent(double period, double offset,
                                          R (MySystem::*handler)(const Context&, DiscreteValues*) const) {
    AddEvent(EventKind::kDiscreteUpdate, TriggerType::kPeriodic, period, offset, WrapDiscrete(handler));
  }
  template <class MySystem, typename R>
  void DeclarePeriodicUnrestrictedUpdateEvent(double period, double offset,
                                              R (MySystem::*handler)(const Context&, State*) const) {
    AddEvent(EventKind::kUnrestrictedUpdate, TriggerType::kPeriodic, period, offset, WrapUnrestricted(handler));
  }
  template <class MySystem, typename R>
  void DeclarePerStepPublishEvent(R (MySystem::*handler)(const Context&) const) {
    AddEvent(EventKind::kPublish, TriggerType::kPerStep, 0, 0, WrapPublish(handler));
  }
  template <class MySystem, typename R>
  void DeclarePerStepDiscreteUpdateEvent(R (MySystem::*handler)(const Context&, DiscreteValues*) const) {
    AddEvent(EventKind::kDiscreteUpdate, TriggerType::kPerStep, 0, 0, WrapDiscrete(handler));
  }
  template <class MySystem, typename R>
  void DeclarePerStepUnrestrictedUpdateEvent(R (MySystem::*handler)(const Context&, State*) const) {
    AddEvent(EventKind::kUnrestrictedUpdate, TriggerType::kPerStep, 0, 0, WrapUnrestricted(handler));
  }
  template <class MySystem, typename R>
  void DeclareInitializationPublishEvent(R (MySystem::*handler)(const Context&) const) {
    AddEvent(EventKind::kPublish, TriggerType::kInitialization, 0, 0, WrapPublish(handler));
  }
  template <class MySystem, typename R>
  void DeclareInitializationDiscreteUpdateEvent(R (MySystem::*handler)(const Context&, DiscreteValues*) const) {
    AddEvent(EventKind::kDiscreteUpdate, TriggerType::kInitialization, 0, 0, WrapDiscrete(handler));
  }
  template <class MySystem, typename R>
  void DeclareInitializationUnrestrictedUpdateEvent(R (MySystem::*handler)(const Context&, State*) const) {
    AddEvent(EventKind::kUnrestrictedUpdate, TriggerType::kInitialization, 0, 0, WrapUnrestricted(handler));
  }
  template <class MySystem, typename R>
  void DeclareForcedPublishEvent(R (MySystem::*handler)(const Context&) const) {
    AddEvent(EventKind::kPublish, TriggerType::kForced, 0, 0, WrapPublish(handler));
  }
  template <class MySystem, typename R>
  void DeclareForcedDiscreteUpdateEvent(R (MySystem::*handler)(const Context&, DiscreteValues*) const) {
    AddEvent(EventKind::kDiscreteUpdate, TriggerType::kForced, 0, 0, WrapDiscrete(handler));
  }
  template <class MySystem, typename R>
  void DeclareForcedUnrestrictedUpdateEvent(R (MySystem::*handler)(const Context&, State*) const) {
    AddEvent(EventKind::kUnrestrictedUpdate, TriggerType::kForced, 0, 0, WrapUnrestricted(handler));
  }

  /// Adds an event with any handler already wrapped (exactly the member matching `kind` set).
  void AddEvent(Event event);

 private:
  void DoSetDefaultContext(Context* context) const override;
  void DoSetRandomContext(Context* context, RandomGenerator* generator) const override;
  void DoCopyContext(const Context& source, Context* target) const override;

  template <class MySystem>
  const MySystem* Self() const {
    static_assert(std::is_base_of_v<LeafSystem, MySystem>, "the handler must be a member of a LeafSystem");
    return static_cast<const MySystem*>(this);
  }
  template <typename R, typename Call>
  static EventStatus ToStatus(Call&& call) {
    if constexpr (std::is_void_v<R>) {
      call();
      return EventStatus::Succeeded();
    } else {
      static_assert(std::is_same_v<R, EventStatus>, "event handlers return void or EventStatus");
      return call();
    }
  }
  template <class MySystem, typename R>
  PublishHandler WrapPublish(R (MySystem::*handler)(const Context&) const) const {
    const MySystem* self = Self<MySystem>();
    return [self, handler](const Context& c) { return ToStatus<R>([&] { return (self->*handler)(c); }); };
  }
  template <class MySystem, typename R>
  DiscreteUpdateHandler WrapDiscrete(R (MySystem::*handler)(const Context&, DiscreteValues*) const) const {
    const MySystem* self = Self<MySystem>();
    return [self, handler](const Context& c, DiscreteValues* x) {
      return ToStatus<R>([&] { return (self->*handler)(c, x); });
    };
  }
  template <class MySystem, typename R>
  UnrestrictedUpdateHandler WrapUnrestricted(R (MySystem::*handler)(const Context&, State*) const) const {
    const MySystem* self = Self<MySystem>();
    return [self, handler](const Context& c, State* x) { return ToStatus<R>([&] { return (self->*handler)(c, x); }); };
  }
  void AddEvent(EventKind kind, TriggerType trigger, double period, double offset, PublishHandler handler);
  void AddEvent(EventKind kind, TriggerType trigger, double period, double offset, DiscreteUpdateHandler handler);
  void AddEvent(EventKind kind, TriggerType trigger, double period, double offset, UnrestrictedUpdateHandler handler);
  template <typename T>
  static CacheEntry::CalcCallback WrapTypedCalc(std::function<void(const Context&, T*)> calc) {
    return [calc = std::move(calc)](const Context& c, AbstractValue* value) {
      calc(c, &value->get_mutable_value<T>());
    };
  }

  const OutputPort& AddVectorOutputPort(std::string name, int size, CacheEntry::CalcCallback calc,
                                        std::vector<DependencyTicket> prerequisites);
  [[noreturn]] void ThrowOutputResized(const Context& context, Eigen::Index produced) const;
  int AddCacheEntry(const char* api, std::string description, std::unique_ptr<AbstractValue> model,
                    CacheEntry::CalcCallback calc, std::vector<DependencyTicket> prerequisites);
  void ValidatePrerequisites(const char* api, const std::string& what,
                             const std::vector<DependencyTicket>& prerequisites) const;
  void SubscribeToPrerequisite(LeafContext* context, const DependencyTicket& ticket,
                               DependencyTracker* subscriber) const;
  void SubscribeToInput(LeafContext* context, int index, DependencyTracker* subscriber) const;
  void CollectInputDependencies(int cache_index, std::vector<bool>* inputs) const;
  EventStatus WithPath(EventStatus status) const;

  std::vector<std::unique_ptr<CacheEntry>> cache_entries_;
  std::vector<Eigen::VectorXd> discrete_state_models_;
  std::vector<std::unique_ptr<AbstractValue>> abstract_state_models_;
  std::vector<Eigen::VectorXd> numeric_parameter_models_;
  std::vector<std::unique_ptr<AbstractValue>> abstract_parameter_models_;
  std::vector<Event> events_;
};

}  // namespace tracepick::systems
