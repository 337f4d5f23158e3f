#include "tracepick/systems/framework/context.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "tracepick/systems/framework/leaf_context.h"
#include "tracepick/systems/framework/system.h"

namespace tracepick::systems {

Context::Context(const System& system, int num_input_slots, LeafContext* leaf)
    : system_(&system),
      system_id_(system.id()),
      leaf_(leaf),
      num_input_slots_(num_input_slots),
      input_slots_(std::make_unique<InputSlot[]>(num_input_slots)) {}

Context::~Context() = default;

void Context::SetParent(const Context* parent) {
  parent_ = parent;
  root_ = parent->root_;
  caching_disabled_ = parent->caching_disabled_;
}

void Context::SetTime(double time) {
  if (std::isnan(time)) {
    throw std::logic_error("Context::SetTime: time is NaN (context of system '" + system_->GetPathName() + "')");
  }
  if (root_->time_ == time) return;
  root_->time_ = time;
  root_->time_tracker_.NotifySubscribers();
}

void Context::PropagateCaching(bool disabled) { caching_disabled_ = disabled; }

void Context::DisableCaching() { root_->PropagateCaching(true); }

void Context::EnableCaching() {
  root_->PropagateCaching(false);
  root_->InvalidateAllCaches();
}

std::unique_ptr<Context> Context::Clone() const {
  if (!is_root()) {
    throw std::logic_error("Context::Clone: only a root context can be cloned (this is the context of subsystem '" +
                           system_->GetPathName() + "')");
  }
  return system_->CloneContext(*this);
}

const LeafContext& Context::RequireLeaf(const char* what) const {
  if (leaf_ == nullptr) {
    throw std::logic_error(std::string("Context::") + what + ": '" + system_->GetPathName() +
                           "' is a diagram; its context holds no state or parameters of its own. Use "
                           "Diagram::GetSubsystemContext(subsystem, context) to reach a leaf system's context.");
  }
  return *leaf_;
}

LeafContext& Context::RequireMutableLeaf(const char* what) {
  RequireLeaf(what);
  return *leaf_;
}

const State& Context::get_state() const { return RequireLeaf("get_state").state(); }
State& Context::get_mutable_state() { return RequireMutableLeaf("get_mutable_state").mutable_state(); }

int Context::num_discrete_state_groups() const {
  return RequireLeaf("num_discrete_state_groups").state().discrete.num_groups();
}

const Eigen::VectorXd& Context::get_discrete_state(int group) const {
  return RequireLeaf("get_discrete_state").state().discrete.value(group);
}

Eigen::VectorXd& Context::get_mutable_discrete_state(int group) {
  LeafContext& leaf = RequireMutableLeaf("get_mutable_discrete_state");
  Eigen::VectorXd& value = const_cast<State&>(leaf.state()).discrete.get_mutable_value(group);
  leaf.NotifyDiscreteStateChanged();
  return value;
}

void Context::SetDiscreteState(int group, const Eigen::Ref<const Eigen::VectorXd>& value) {
  LeafContext& leaf = RequireMutableLeaf("SetDiscreteState");
  try {
    const_cast<State&>(leaf.state()).discrete.set_value(group, value);
  } catch (const std::logic_error& e) {
    throw std::logic_error("Context::SetDiscreteState of system '" + system_->GetPathName() + "': " + e.what());
  }
  leaf.NotifyDiscreteStateChanged();
}

int Context::num_abstract_states() const { return RequireLeaf("num_abstract_states").state().abstract.size(); }

AbstractValues& Context::get_mutable_state_abstract() {
  LeafContext& leaf = RequireMutableLeaf("get_mutable_abstract_state");
  leaf.NotifyAbstractStateChanged();
  return const_cast<State&>(leaf.state()).abstract;
}

const Parameters& Context::get_parameters() const { return RequireLeaf("get_parameters").parameters(); }
Parameters& Context::get_mutable_parameters() {
  return RequireMutableLeaf("get_mutable_parameters").mutable_parameters();
}

const Eigen::VectorXd& Context::get_numeric_parameter(int index) const {
  return get_parameters().numeric.value(index);
}

Eigen::VectorXd& Context::get_mutable_numeric_parameter(int index) {
  return get_mutable_parameters().numeric.get_mutable_value(index);
}

}  // namespace tracepick::systems
