#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "tracepick/common/value.h"

namespace tracepick::systems {

/// Groups of discrete (vector) values: the discrete state of a leaf system, or its numeric
/// parameters. Each group is an Eigen::VectorXd whose size is fixed at declaration.
class DiscreteValues {
 public:
  DiscreteValues() = default;
  explicit DiscreteValues(std::vector<Eigen::VectorXd> groups) : groups_(std::move(groups)) {}

  int num_groups() const { return static_cast<int>(groups_.size()); }
  const Eigen::VectorXd& value(int group = 0) const { return groups_[CheckGroup(group)]; }
  Eigen::VectorXd& get_mutable_value(int group = 0) { return groups_[CheckGroup(group)]; }
  /// Sets one group; throws std::logic_error naming the group if the size differs.
  void set_value(int group, const Eigen::Ref<const Eigen::VectorXd>& value);

  /// Copies all groups from `other`, which must have the same group sizes (no allocation).
  void SetFrom(const DiscreteValues& other);
  /// Swaps storage with `other` (same layout), used to commit an update without copying.
  void Swap(DiscreteValues* other) { groups_.swap(other->groups_); }

 private:
  int CheckGroup(int group) const;
  std::vector<Eigen::VectorXd> groups_;
};

/// A list of type-erased values: the abstract state of a leaf system, or its abstract parameters.
class AbstractValues {
 public:
  AbstractValues() = default;
  explicit AbstractValues(std::vector<std::unique_ptr<AbstractValue>> values) : values_(std::move(values)) {}
  AbstractValues(const AbstractValues& other);
  AbstractValues& operator=(const AbstractValues& other);
  AbstractValues(AbstractValues&&) = default;
  AbstractValues& operator=(AbstractValues&&) = default;

  int size() const { return static_cast<int>(values_.size()); }
  const AbstractValue& get_abstract(int index) const { return *values_[CheckIndex(index)]; }
  AbstractValue& get_mutable_abstract(int index) { return *values_[CheckIndex(index)]; }
  template <typename T>
  const T& get_value(int index) const {
    return get_abstract(index).get_value<T>();
  }
  template <typename T>
  T& get_mutable_value(int index) {
    return get_mutable_abstract(index).get_mutable_value<T>();
  }

  /// Copies every value from `other` (same types); throws std::logic_error otherwise.
  void SetFrom(const AbstractValues& other);
  void Swap(AbstractValues* other) { values_.swap(other->values_); }

 private:
  int CheckIndex(int index) const;
  std::vector<std::unique_ptr<AbstractValue>> values_;
};

/// The state of a leaf system: discrete vector groups plus abstract values. tracepick has no
/// continuous state: plants that integrate physics (Bullet) step inside discrete updates.
struct State {
  DiscreteValues discrete;
  AbstractValues abstract;

  const Eigen::VectorXd& discrete_value(int group = 0) const { return discrete.value(group); }
  Eigen::VectorXd& get_mutable_discrete_value(int group = 0) { return discrete.get_mutable_value(group); }
  template <typename T>
  const T& abstract_value(int index) const {
    return abstract.get_value<T>(index);
  }
  template <typename T>
  T& get_mutable_abstract_value(int index) {
    return abstract.get_mutable_value<T>(index);
  }
  void SetFrom(const State& other) {
    discrete.SetFrom(other.discrete);
    abstract.SetFrom(other.abstract);
  }
};

/// The parameters of a leaf system: numeric vector groups plus abstract values.
struct Parameters {
  DiscreteValues numeric;
  AbstractValues abstract;
  void SetFrom(const Parameters& other) {
    numeric.SetFrom(other.numeric);
    abstract.SetFrom(other.abstract);
  }
};

}  // namespace tracepick::systems
