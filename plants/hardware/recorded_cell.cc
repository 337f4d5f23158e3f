#include "tracepick/plants/hardware/recorded_cell.h"

#include <nlohmann/json.hpp>

#include "tracepick/plants/hardware/port_log_json_impl.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tracepick::hardware {

std::string ReplayDivergence::ToJson() const {
  nlohmann::json j;
  j["diverged"] = diverged();
  j["commands_recorded"] = commands_recorded;
  j["tolerance_rad"] = tolerance;
  j["compared_steps"] = compared;
  j["max_joint_divergence_rad"] = max_joint_magnitude;
  j["joint_diverged_steps"] = joint_diverged_steps;
  if (joint_diverged) {
    j["joint"] = {{"time", joint_time},         {"joint", joint},
                  {"recorded", joint_recorded}, {"replayed", joint_replayed},
                  {"magnitude_rad", joint_magnitude}};
  } else {
    j["joint"] = nullptr;
  }
  if (gripper_diverged) {
    j["gripper"] = {{"time", gripper_time},
                    {"field", gripper_field},
                    {"recorded", gripper_recorded},
                    {"replayed", gripper_replayed}};
  } else {
    j["gripper"] = nullptr;
  }
  return j.dump(2);
}

RecordedCell::RecordedCell(std::vector<PortLogLine> log, double control_period, double tolerance)
    : log_(std::move(log)), h_(control_period) {
  if (log_.empty()) throw std::invalid_argument("RecordedCell: the log has no lines");
  if (!(h_ > 0)) throw std::invalid_argument("RecordedCell: control_period " + std::to_string(h_) + " must be > 0");
  if (!(tolerance >= 0)) throw std::invalid_argument("RecordedCell: tolerance " + std::to_string(tolerance) + " must be >= 0");
  divergence_.tolerance = tolerance;
  divergence_.commands_recorded = log_.front().q_command.has_value();
  step_time_ = log_.front().t;
}

std::size_t RecordedCell::MeasurementIndex(double t) const {
  const double eps = 1e-6 * h_;
  const auto it = std::lower_bound(log_.begin(), log_.end(), t - eps,
                                   [](const PortLogLine& l, double x) { return l.t < x; });
  return it == log_.end() ? log_.size() - 1 : static_cast<std::size_t>(it - log_.begin());
}

std::size_t RecordedCell::ReferenceIndex(double t) const {
  const double eps = 1e-6 * h_;
  const auto it = std::upper_bound(log_.begin(), log_.end(), t + eps,
                                   [](double x, const PortLogLine& l) { return x < l.t; });
  return it == log_.begin() ? 0 : static_cast<std::size_t>(it - log_.begin()) - 1;
}

void RecordedCell::BeginStep(double t) {
  std::lock_guard<std::mutex> lock(mutex_);
  step_time_ = t;
}

void RecordedCell::Command(const plants::ArmVector& q, const plants::ArmVector& qd) {
  (void)qd;  // the log has the position target only (what the driver streams)
  std::lock_guard<std::mutex> lock(mutex_);
  const PortLogLine& ref = log_[ReferenceIndex(step_time_)];
  if (!ref.q_command || step_time_ > log_.back().t + 1e-6 * h_) return;
  ++divergence_.compared;
  int joint = 0;
  const double magnitude = (q - *ref.q_command).cwiseAbs().maxCoeff(&joint);
  divergence_.max_joint_magnitude = std::max(divergence_.max_joint_magnitude, magnitude);
  if (!(magnitude <= divergence_.tolerance)) {
    ++divergence_.joint_diverged_steps;
    if (!divergence_.joint_diverged) {
      divergence_.joint_diverged = true;
      divergence_.joint_time = ref.t;
      divergence_.joint = joint;
      divergence_.joint_recorded = (*ref.q_command)[joint];
      divergence_.joint_replayed = q[joint];
      divergence_.joint_magnitude = magnitude;
    }
  }
}

void RecordedCell::Cycle() {
  std::lock_guard<std::mutex> lock(mutex_);
  measured_ = MeasurementIndex(step_time_ + h_);
}

RobotState RecordedCell::state() const {
  std::lock_guard<std::mutex> lock(mutex_);
  const PortLogLine& l = log_[measured_];
  RobotState s;
  s.q = l.q;
  s.qd = l.qd;
  s.robot_mode = 7;
  s.safety_mode = 1;
  s.controller_time = l.t;
  s.packages = measured_ + 1;
  return s;
}

HardwareFault RecordedCell::fault() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return local_fault_.active ? local_fault_ : log_[measured_].fault;
}

void RecordedCell::Fault(const std::string& source, const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (local_fault_.active || log_[measured_].fault.active) return;  // the first cause stays
  local_fault_ = HardwareFault{true, source, message, step_time_};
}

void RecordedCell::Reset() {
  std::lock_guard<std::mutex> lock(mutex_);
  local_fault_ = HardwareFault{};
}

void RecordedCell::Command(const plants::GripperCommand& command) {
  std::lock_guard<std::mutex> lock(mutex_);
  const PortLogLine& ref = log_[ReferenceIndex(step_time_)];
  if (!ref.gripper_command || divergence_.gripper_diverged || step_time_ > log_.back().t + 1e-6 * h_) return;
  const plants::GripperCommand& r = *ref.gripper_command;
  if (command == r) return;
  const nlohmann::json a = internal::GripperCommandToJson(r), b = internal::GripperCommandToJson(command);
  for (const auto& [key, value] : a.items()) {
    if (b.at(key) != value) {
      divergence_.gripper_diverged = true;
      divergence_.gripper_time = ref.t;
      divergence_.gripper_field = key;
      divergence_.gripper_recorded = value.dump();
      divergence_.gripper_replayed = b.at(key).dump();
      return;
    }
  }
}

plants::GripperState RecordedCell::Poll() {
  std::lock_guard<std::mutex> lock(mutex_);
  return log_[measured_].gripper;
}

ReplayDivergence RecordedCell::divergence() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return divergence_;
}

}  // namespace tracepick::hardware
