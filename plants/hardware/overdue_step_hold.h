#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "tracepick/plants/hardware/robot_interface.h"

namespace tracepick::hardware {

/// Keeps the robot served while a real-time diagram step runs long. Some steps take far longer
/// than a control period (the pick diagram's capture runs the proposer and the grasp planner in
/// one update: ~50 ms measured on the development machine), and the robot must not starve
/// meanwhile: the command watchdog would stop a driver that cycles itself, and the servo program
/// ends when the command sequence stalls for a few controller cycles. Between Begin and End,
/// once the step is `grace` overdue, a thread commands the step's target every period, and
/// cycles the driver when the plant would have. Only at rest (Begin's `at_rest`: the reference
/// did not move over the last step): holding a moving reference would stop the arm dead for a
/// cycle, a jerk the driver's acceleration check rightly refuses when the motion resumes; a
/// long step in motion is left to the watchdogs. Bounded: after `max_hold` the hold gives up, so
/// a hung diagram still trips the watchdogs and stops the arm.
class OverdueStepHold {
 public:
  /// Throws std::invalid_argument for a period, grace or max_hold not positive.
  OverdueStepHold(RobotInterface& robot, bool cycle_robot, double period, double grace, double max_hold);
  ~OverdueStepHold();
  OverdueStepHold(const OverdueStepHold&) = delete;
  OverdueStepHold& operator=(const OverdueStepHold&) = delete;

  /// A diagram step starts; `q` is its target, `at_rest` whether it equals the previous one.
  void Begin(const plants::ArmVector& q, bool at_rest = true);
  /// The step returned: no more holds until the next Begin.
  void End();
  /// Holds sent so far (for tests and diagnostics).
  long holds() const { return holds_; }

 private:
  void Run();
  RobotInterface& robot_;
  bool cycle_robot_;
  std::chrono::steady_clock::duration period_, grace_, max_hold_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool in_step_ = false;  // a step that may be held
  bool stop_ = false;
  std::chrono::steady_clock::time_point step_start_;
  plants::ArmVector q_last_{plants::ArmVector::Zero()};
  std::atomic<long> holds_{0};
  std::thread thread_;
};

}  // namespace tracepick::hardware
