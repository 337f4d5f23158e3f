#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "rtde_test_server.h"
#include "script_recorder.h"
#include "tracepick/plants/hardware/ur_robot_driver.h"

namespace tracepick::hardware::testing {

/// A UR controller on loopback for driver tests: the RTDE server with the variables the driver
/// uses, the secondary-interface recorder, and a manual clock.
struct UrTestRobot {
  UrTestRobot();
  /// A driver config pointing at the peers (500 Hz, waits up to 0.2 s for expected packages).
  UrDriverConfig Config() const;
  /// Sends one state package.
  void SendState(const plants::ArmVector& q, std::int32_t safety_mode = 1,
                 const plants::ArmVector& qd = plants::ArmVector::Zero());
  /// A driver connected to the peers (the test thread answers the first state package), on
  /// `driver_clock` (empty: clock()).
  std::unique_ptr<UrRobotDriver> ConnectDriver(UrDriverConfig config,
                                               const plants::ArmVector& q0 = plants::ArmVector::Zero(),
                                               Clock driver_clock = {});

  RtdeTestServer rtde;
  ScriptRecorder secondary;
  std::shared_ptr<double> time = std::make_shared<double>(0.0);
  Clock clock() const {
    auto t = time;
    return [t] { return *t; };
  }
  double controller_time = 0;
};

/// A movej the controller executed.
struct MoveJSeen {
  plants::ArmVector start{plants::ArmVector::Zero()};
  plants::ArmVector target{plants::ArmVector::Zero()};
  double v{0}, a{0};             ///< from the registers
  std::int64_t start_step{0};    ///< controller step it began at
  std::int64_t end_step{-1};     ///< ... and reached the target at (-1: not (yet))
};

/// The controller side of the motion program on top of UrTestRobot, executed honestly: every
/// step (one control period of controller time) it reads the newest register package and moves
/// the arm: mode 0 with an advancing sequence: to the streamed target (servoj); a new mode
/// k > 0: a movej from where the arm is to the target registers, every joint on the leading
/// joint's trapezoidal profile at the registers' v and a; a negative sequence (the stop): the
/// arm stops where it is. Then it sends the state package (actual_q, actual_qd) and advances its
/// clock (clock(): give it to the driver) by one period. Run() steps on a thread: each step waits
/// up to 2 ms for the driver's next package, so it is lock-step while the driver writes and keeps
/// state flowing when it does not.
class UrTestController {
 public:
  UrTestController(UrTestRobot* robot, const plants::ArmVector& q0);
  ~UrTestController();
  void Step();
  void Run();
  void Stop();
  /// From this step on, report a protective stop (safety mode 3) and hold the arm.
  void ProtectiveStopAt(std::int64_t step) { protective_stop_at_ = step; }
  /// The controller's time (s), one period per step; thread-safe, unlike UrTestRobot::time.
  Clock clock() const {
    auto t = time_;
    return [t] { return t->load(); };
  }

  plants::ArmVector q() const;
  std::vector<MoveJSeen> movejs() const;
  std::int64_t steps() const;
  bool stop_seen() const;

 private:
  UrTestRobot* robot_;
  mutable std::mutex mutex_;
  plants::ArmVector q_, qd_;
  std::int64_t step_ = 0;
  std::size_t inputs_seen_ = 0;
  std::int32_t mode_ = 0;
  bool stopped_ = false;
  std::vector<MoveJSeen> movejs_;
  double movej_time_ = 0;  // s into the current movej
  std::atomic<std::int64_t> protective_stop_at_{-1};
  std::atomic<bool> stop_{false};
  std::shared_ptr<std::atomic<double>> time_ = std::make_shared<std::atomic<double>>(0.0);
  std::thread thread_;
};

}  // namespace tracepick::hardware::testing
