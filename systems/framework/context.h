#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "tracepick/common/value.h"
#include "tracepick/systems/framework/dependency_tracker.h"
#include "tracepick/systems/framework/state.h"

namespace tracepick::systems {

class System;
class Context;
class InputPort;
class LeafContext;
class LeafOutputPort;

/// Where an input port of one context gets its value. Resolved once when a root context is
/// created, so evaluating an input is two pointer hops, whatever the diagram nesting.
struct InputSlot {
  /// A value fixed by the user (only for inputs that are not connected or exported).
  std::unique_ptr<AbstractValue> fixed_value;
  /// Set when the port is connected: the leaf output that feeds it and that leaf's context.
  const LeafOutputPort* upstream_port{nullptr};
  const Context* upstream_context{nullptr};
  /// Set when the port is exported from an enclosing diagram: the outermost slot that holds the
  /// value (that slot is itself connected, or fixed, or left empty).
  const InputSlot* forward{nullptr};
  /// Notified when a value is fixed here. Cache entries that read a port subscribe to its
  /// source(): this tracker for a free slot, the upstream cache entry for a connected one.
  DependencyTracker tracker;
  /// The port this slot belongs to (for error messages).
  const InputPort* port{nullptr};

  bool is_wired() const { return upstream_port != nullptr || forward != nullptr; }

  /// The slot that holds this port's value: itself, or the outermost exporting slot.
  const InputSlot& source() const { return forward != nullptr ? *forward : *this; }
};

/// All the values of one System: time, state, parameters, fixed inputs and cached outputs.
/// Systems are const; everything that changes lives here, so one diagram can run many contexts
/// on many threads (one thread per context at a time). A context refers to its System, which
/// must outlive it.
///
/// Leaf contexts hold state and parameters; diagram contexts hold one subcontext per subsystem
/// (use Diagram::GetSubsystemContext). The state accessors below work on leaf contexts and throw
/// std::logic_error on a diagram context.
class Context {
 public:
  virtual ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  /// Time is shared by the whole context tree (it is stored in the root).
  double get_time() const { return root_->time_; }
  /// Sets the time of the whole tree (may be called on any subcontext); throws on NaN.
  void SetTime(double time);

  /// Turns output caching off for the whole tree: every Eval recomputes. Results must be
  /// identical with caching on and off; this mode exists to prove it.
  void DisableCaching();
  void EnableCaching();
  bool is_cache_disabled() const { return caching_disabled_; }

  /// A deep copy (time, state, parameters, fixed inputs) of this root context.
  std::unique_ptr<Context> Clone() const;

  bool is_root() const { return parent_ == nullptr; }
  bool is_leaf() const { return leaf_ != nullptr; }
  /// Id of the System this context belongs to (see System::id()).
  std::uint64_t system_id() const { return system_id_; }
  const System& system() const { return *system_; }
  const Context* parent() const { return parent_; }

  // --- State (leaf contexts only). Mutable access invalidates everything that depends on it:
  // do not keep the returned reference across an Eval.
  const State& get_state() const;
  State& get_mutable_state();
  int num_discrete_state_groups() const;
  const Eigen::VectorXd& get_discrete_state(int group = 0) const;
  Eigen::VectorXd& get_mutable_discrete_state(int group = 0);
  /// Sets one discrete group; throws std::logic_error if the size differs.
  void SetDiscreteState(int group, const Eigen::Ref<const Eigen::VectorXd>& value);
  void SetDiscreteState(const Eigen::Ref<const Eigen::VectorXd>& value) { SetDiscreteState(0, value); }
  int num_abstract_states() const;
  template <typename T>
  const T& get_abstract_state(int index) const {
    return get_state().abstract.get_value<T>(index);
  }
  template <typename T>
  T& get_mutable_abstract_state(int index) {
    return get_mutable_state_abstract().get_mutable_value<T>(index);
  }

  // --- Parameters (leaf contexts only).
  const Parameters& get_parameters() const;
  Parameters& get_mutable_parameters();
  const Eigen::VectorXd& get_numeric_parameter(int index) const;
  Eigen::VectorXd& get_mutable_numeric_parameter(int index);
  template <typename T>
  const T& get_abstract_parameter(int index) const {
    return get_parameters().abstract.get_value<T>(index);
  }
  template <typename T>
  T& get_mutable_abstract_parameter(int index) {
    return get_mutable_parameters().abstract.get_mutable_value<T>(index);
  }

  /// Internal (framework) accessors.
  int num_input_slots() const { return num_input_slots_; }
  const InputSlot& input_slot(int index) const { return input_slots_[index]; }
  InputSlot& mutable_input_slot(int index) { return input_slots_[index]; }
  DependencyTracker& time_tracker() const { return root_->time_tracker_; }
  const Context& root() const { return *root_; }
  const LeafContext* as_leaf() const { return leaf_; }
  LeafContext* as_mutable_leaf() { return leaf_; }

 protected:
  Context(const System& system, int num_input_slots, LeafContext* leaf);

  /// Called on each context of a new tree, parent first.
  virtual void SetParent(const Context* parent);
  /// Applies `disabled` to this context and every subcontext.
  virtual void PropagateCaching(bool disabled);
  /// Marks every cache entry of this tree stale.
  virtual void InvalidateAllCaches() = 0;

 private:
  friend class System;
  friend class DiagramContext;

  const LeafContext& RequireLeaf(const char* what) const;
  LeafContext& RequireMutableLeaf(const char* what);
  AbstractValues& get_mutable_state_abstract();

  const System* system_;
  std::uint64_t system_id_;
  const Context* parent_{nullptr};
  Context* root_{this};
  LeafContext* leaf_;
  double time_{0.0};
  mutable DependencyTracker time_tracker_;
  bool caching_disabled_{false};
  int num_input_slots_;
  std::unique_ptr<InputSlot[]> input_slots_;
};

}  // namespace tracepick::systems
