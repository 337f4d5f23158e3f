#include "tracepick/systems/framework/state.h"

#include <stdexcept>
#include <string>

namespace tracepick::systems {

int DiscreteValues::CheckGroup(int group) const {
  if (group < 0 || group >= num_groups()) {
    throw std::logic_error("DiscreteValues: group index " + std::to_string(group) + " is out of range; there are " +
                           std::to_string(num_groups()) + " group(s)");
  }
  return group;
}

void DiscreteValues::set_value(int group, const Eigen::Ref<const Eigen::VectorXd>& value) {
  Eigen::VectorXd& target = get_mutable_value(group);
  if (value.size() != target.size()) {
    throw std::logic_error("DiscreteValues::set_value: group " + std::to_string(group) + " has size " +
                           std::to_string(target.size()) + " but the new value has size " +
                           std::to_string(value.size()));
  }
  target = value;
}

void DiscreteValues::SetFrom(const DiscreteValues& other) {
  if (other.num_groups() != num_groups()) {
    throw std::logic_error("DiscreteValues::SetFrom: " + std::to_string(other.num_groups()) +
                           " group(s) given, " + std::to_string(num_groups()) + " expected");
  }
  for (int i = 0; i < num_groups(); ++i) set_value(i, other.groups_[i]);
}

AbstractValues::AbstractValues(const AbstractValues& other) {
  values_.reserve(other.values_.size());
  for (const auto& value : other.values_) values_.push_back(value->Clone());
}

AbstractValues& AbstractValues::operator=(const AbstractValues& other) {
  if (this != &other) {
    AbstractValues copy(other);
    Swap(&copy);
  }
  return *this;
}

int AbstractValues::CheckIndex(int index) const {
  if (index < 0 || index >= size()) {
    throw std::logic_error("AbstractValues: index " + std::to_string(index) + " is out of range; there are " +
                           std::to_string(size()) + " value(s)");
  }
  return index;
}

void AbstractValues::SetFrom(const AbstractValues& other) {
  if (other.size() != size()) {
    throw std::logic_error("AbstractValues::SetFrom: " + std::to_string(other.size()) + " value(s) given, " +
                           std::to_string(size()) + " expected");
  }
  for (int i = 0; i < size(); ++i) values_[i]->SetFrom(*other.values_[i]);
}

}  // namespace tracepick::systems
