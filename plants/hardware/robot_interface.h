#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "tracepick/plants/hardware/hardware_fault.h"
#include "tracepick/plants/plant_ports.h"

namespace tracepick::hardware {

/// What the robot reports each controller cycle.
struct RobotState {
  plants::ArmVector q{plants::ArmVector::Zero()};   ///< actual_q (rad)
  plants::ArmVector qd{plants::ArmVector::Zero()};  ///< actual_qd (rad/s)
  Eigen::Matrix<double, 6, 1> tcp_pose{Eigen::Matrix<double, 6, 1>::Zero()};  ///< actual_TCP_pose x y z rx ry rz
  std::int32_t robot_mode{-1};   ///< UR robot mode (7: running)
  std::int32_t safety_mode{-1};  ///< UR safety mode (1: normal, 2: reduced)
  double controller_time{0.0};   ///< s, the controller's timestamp
  std::uint64_t packages{0};     ///< state packages received so far
};

/// The arm as the hardware plant sees it (the UR driver, or a fake in tests).
class RobotInterface {
 public:
  virtual ~RobotInterface() = default;
  /// Sets up the connection and the motion program; throws on failure.
  virtual void Connect() = 0;
  /// A new joint target from the diagram (rad, rad/s feed-forward). Checked against the limits
  /// at once; a bad one latches a fault instead of reaching the robot.
  virtual void Command(const plants::ArmVector& q, const plants::ArmVector& qd) = 0;
  /// One control cycle: read state, run the watchdogs, send the target (or the stop).
  virtual void Cycle() = 0;
  virtual RobotState state() const = 0;
  virtual HardwareFault fault() const = 0;
  /// Latches a fault from outside (another driver failed) and stops the arm.
  virtual void Fault(const std::string& source, const std::string& message) = 0;
  /// Clears a latched fault and re-arms motion; the next Command starts from the measured q.
  virtual void Reset() = 0;
};

}  // namespace tracepick::hardware
