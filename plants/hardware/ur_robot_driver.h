#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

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
  double movej_tolerance{1e-3};     ///< rad: a movej arrived when every joint is this close ...
  double movej_rest_speed{1e-2};    ///< rad/s: ... and slower than this ...
  /// s: ... for this long, while the sequence still advances: the controller's movej() returns
  /// only at the end of its profile, up to rest_speed / a later, and the program's stall
  /// watchdog spares only a movej that has returned.
  double movej_settle_time{0.1};
};

/// Where a movej (UrRobotDriver::StartMoveJ) stands.
enum class MoveJStatus { kNone, kMoving, kArrived, kFailed };

/// UR arm over RTDE (state + servo / movej targets in input registers) and the secondary
/// interface (the motion program of ur_script.h, and stopj).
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

  /// Starts a movej (joint-space move of the controller, for long moves the streamed targets
  /// must not make in one step, e.g. to the cell's home before a run) to `q` at
  /// `speed_fraction` (0, 1] of the limits: v = fraction x min v_max, a = fraction x min a_max
  /// (movej's v and a are the leading joint's, so no joint exceeds its limits). Checked before
  /// anything is written: q within the joint position limits and the tool within the workspace
  /// box along the joint-space path (sampled); a violation latches a "limits" fault (stop sent)
  /// and the status is kFailed. Then every Cycle keeps the targets, v, a and a movej number in
  /// the registers with an advancing sequence (so the program's stall watchdog still guards the
  /// move), runs the state / safety watchdogs as when streaming, and ends the move when the arm
  /// is within movej_tolerance and slower than movej_rest_speed (kArrived: nothing more is
  /// written; the program holds the arm at rest). A fault or stop during it sends stopj, as
  /// always. A streamed Command during a movej is refused with a fault. Throws
  /// std::invalid_argument for a fraction outside (0, 1], a non-finite q or acceleration limit.
  void StartMoveJ(const plants::ArmVector& q, double speed_fraction);
  MoveJStatus movej_status() const;
  /// StartMoveJ, then cycles (or, with RunInBackground, waits) until it arrived. Throws
  /// std::runtime_error naming the fault when one latched (the stop went out), and latches a
  /// "watchdog" fault and throws when the arm has not arrived within twice the move's profile
  /// time plus 1 s (clock time). `interrupt` (optional, e.g. set by a SIGINT handler): when set
  /// during the move, latches an "interrupted" fault (stopj goes out) and throws.
  void MoveJ(const plants::ArmVector& q, double speed_fraction, const std::atomic<bool>* interrupt = nullptr);
  /// The v, a a movej at `speed_fraction` gets (rad/s, rad/s^2).
  std::pair<double, double> MoveJSpeeds(double speed_fraction) const;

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
  void SendRegistersLocked(const plants::ArmVector& q, std::int32_t sequence, std::int32_t mode, double v, double a);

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
  MoveJStatus movej_status_ = MoveJStatus::kNone;
  plants::ArmVector movej_q_{plants::ArmVector::Zero()};
  double movej_v_ = 0, movej_a_ = 0;
  double movej_deadline_ = 0;      // clock time
  double movej_rest_since_ = -1;   // clock time the arm came to rest at the target; < 0: moving
  std::int32_t movej_id_ = 0;      // the mode register value of the current movej
  int stops_sent_ = 0;
  double first_stop_time_ = -1;
  std::thread background_;
  std::atomic<bool> background_stop_{false};
};

}  // namespace tracepick::hardware
