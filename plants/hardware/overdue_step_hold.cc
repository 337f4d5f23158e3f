#include "tracepick/plants/hardware/overdue_step_hold.h"

#include <stdexcept>
#include <string>

namespace tracepick::hardware {
namespace {
std::chrono::steady_clock::duration Seconds(double s, const char* what) {
  if (!(s > 0)) throw std::invalid_argument(std::string("OverdueStepHold: ") + what + " " + std::to_string(s) + " must be > 0");
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(s));
}
}  // namespace

OverdueStepHold::OverdueStepHold(RobotInterface& robot, bool cycle_robot, double period, double grace, double max_hold)
    : robot_(robot),
      cycle_robot_(cycle_robot),
      period_(Seconds(period, "period")),
      grace_(Seconds(grace, "grace")),
      max_hold_(Seconds(max_hold, "max_hold")) {
  thread_ = std::thread([this] { Run(); });
}

OverdueStepHold::~OverdueStepHold() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void OverdueStepHold::Begin(const plants::ArmVector& q, bool at_rest) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    in_step_ = at_rest;
    step_start_ = std::chrono::steady_clock::now();
    q_last_ = q;
  }
  cv_.notify_all();
}

void OverdueStepHold::End() {
  std::lock_guard<std::mutex> lock(mutex_);
  in_step_ = false;
}

void OverdueStepHold::Run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    if (!in_step_) {
      cv_.wait(lock, [&] { return stop_ || in_step_; });
      continue;
    }
    const auto start = step_start_;
    const auto now = std::chrono::steady_clock::now();
    if (now < start + grace_) {
      cv_.wait_until(lock, start + grace_);
      continue;
    }
    if (now > start + max_hold_) {  // given up: let the watchdogs judge this step
      cv_.wait(lock, [&] { return stop_ || !in_step_ || step_start_ != start; });
      continue;
    }
    const plants::ArmVector q = q_last_;
    lock.unlock();
    robot_.Command(q, plants::ArmVector::Zero());
    if (cycle_robot_) robot_.Cycle();
    ++holds_;
    lock.lock();
    cv_.wait_until(lock, now + period_, [&] { return stop_ || !in_step_ || step_start_ != start; });
  }
}

}  // namespace tracepick::hardware
