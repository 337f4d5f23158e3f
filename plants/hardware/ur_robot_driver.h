#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "tracepick/plants/hardware/clock.h"
#include "tracepick/plants/hardware/robot_interface.h"
#include "tracepick/plants/hardware/robot_limits.h"
#include "tracepick/plants/hardware/rtde_client.h"
#include "tracepick/plants/hardware/secondary_interface.h"
#include "tracepick/plants/hardware/ur_script.h"

namespace tracepick::hardware {

struct UrDriverConfig {
  std::string host{"127.0.0.1"};
  int rtde_port{30004};
  double control_period{0.002};     ///< s: 0.002 e-Series (500 Hz), 0.008 CB3 (125 Hz)
  int missed_state_cycles{3};       ///< no state package for this many cycles -> stop
  double command_timeout{0.05};     ///< s without a new command from the diagram -> stop
  double state_wait{0.0};           ///< s a cycle waits for a state package (real loop: ~period)
  double io_timeout{1.0};           ///< s for RTDE replies
  ServoScriptOptions script;        ///< control_period is overwritten with the one above
  RobotLimits limits;
};

/// UR arm over RTDE (state + servo targets in input registers) and the secondary interface (the
/// servo program, and stopj).
///
/// Watchdogs (checked every Cycle, with the injected clock): no state package for
/// `missed_state_cycles` cycles (counted, and by time in case Cycle itself was late), no new
/// command for `command_timeout`, any RTDE/secondary error, a safety mode other than normal or
/// reduced, or a command breaking the limits. Each latches a fault and sends the stop at once,
/// in the same call: sequence register -1 (the servo program then runs stopj) and a stopj
/// program over the secondary interface. While faulted no target is sent; Reset re-arms.
/// Thread-safe: Command may come from the diagram thread while RunInBackground cycles.
class UrRobotDriver final : public RobotInterface {
 public:
  UrRobotDriver(UrDriverConfig config, std::shared_ptr<ScriptSink> script, Clock clock = SteadyClock());
  ~UrRobotDriver() override;

  const UrDriverConfig& config() const { return config_; }
  /// RTDE version 2, output recipe (timestamp, actual_q, actual_qd, actual_TCP_pose,
  /// robot_mode, safety_mode) at 1/control_period, input recipe (6 double registers + the
  /// sequence register), the servo program, start, and the first state package.
  void Connect() override;
  void Command(const plants::ArmVector& q, const plants::ArmVector& qd) override;
  void Cycle() override;
  RobotState state() const override;
  HardwareFault fault() const override;
  void Fault(const std::string& source, const std::string& message) override;
  void Reset() override;

  /// Cycles on a thread every control period (real clock), until StopBackground or destruction.
  void RunInBackground();
  void StopBackground();

  /// For tests and the benchmark: how many stops were sent, and the clock time of the first.
  int stops_sent() const;
  double first_stop_time() const;
  std::int32_t sequence() const;

 private:
  void CycleLocked();
  void LatchLocked(const std::string& source, const std::string& message);
  void SendStopLocked();
  void ParseStateLocked(const std::vector<RtdeValue>& values);

  UrDriverConfig config_;
  std::shared_ptr<ScriptSink> script_;
  Clock clock_;
  mutable std::mutex mutex_;
  std::unique_ptr<RtdeClient> rtde_;
  RtdeRecipe input_recipe_;
  RobotState state_;
  HardwareFault fault_;
  double last_state_time_ = 0;
  double last_cycle_time_ = -1e300;
  int missed_cycles_ = 0;
  bool has_command_ = false;
  double last_command_time_ = 0;
  plants::ArmVector q_target_{plants::ArmVector::Zero()};
  plants::ArmVector v_target_{plants::ArmVector::Zero()};  // finite-difference velocity of targets
  plants::ArmVector q_sent_{plants::ArmVector::Zero()};
  std::int64_t sent_cycles_ = 0;   // targets sent to the controller so far
  std::int64_t change_cycle_ = 0;  // sent_cycles_ when the target last changed
  std::int32_t sequence_ = 0;
  int stops_sent_ = 0;
  double first_stop_time_ = -1;
  std::thread background_;
  std::atomic<bool> background_stop_{false};
};

}  // namespace tracepick::hardware
