#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tracepick/systems/motion/trajectory/trajectory_options.h"

namespace tracepick::pick {

/// What the sequencer asks of a TrajectoryBlock: move through `waypoints` (the start is the
/// block's current reference, so it is not listed). A request is identified by its sequence
/// number: a new number starts a new motion; 0 means "no request".
///
/// By default the motion rests at each waypoint (point-to-point, `profile` and
/// `synchronization` apply). With `follow_path` the waypoints are a dense path, such as the IK
/// samples of a Cartesian approach (motion::PlanCartesianLine), followed without stopping
/// (motion::PathTrajectory, trapezoidal timing along the path); `profile` must then be
/// trapezoidal.
struct JointMotionRequest {
  std::uint64_t sequence{0};
  std::vector<Eigen::VectorXd> waypoints;
  motion::ProfileType profile{motion::ProfileType::kTrapezoidal};
  motion::Synchronization synchronization{motion::Synchronization::kTime};
  bool follow_path{false};
  /// Slows the motion down uniformly, in (0, 1]: velocity limits x s, acceleration x s^2 and jerk
  /// x s^3 (the same path, s times slower), e.g. for a gentle approach to a part.
  double speed_scale{1.0};
  /// Brake the running followed path to rest along it at the limits
  /// (motion::PathTrajectory::BrakedAt) instead of starting a motion; `waypoints` are ignored.
  /// For a guarded move: the sensor fired before the path's end. A running point-to-point motion
  /// is not braked (rejected); with nothing running the block is at rest already (done at once).
  bool stop{false};
};

/// What a TrajectoryBlock reports about the last request it saw.
struct JointMotionStatus {
  enum class State {
    kIdle,      ///< no request yet: holding the initial configuration
    kMoving,    ///< following the planned trajectory
    kDone,      ///< reached the last waypoint (at rest)
    kRejected,  ///< the request was invalid or arrived while moving; holding position
  };
  std::uint64_t sequence{0};  ///< the request this status is about
  State state{State::kIdle};
  std::string message;        ///< why a request was rejected
  double start_time{0.0};     ///< when the motion started (s, context time)
  double duration{0.0};       ///< planned duration (s)
  /// Where the reference comes to rest: the end of the running or last motion (short of its last
  /// waypoint when it was braked), or where it holds. Plan the next motion from here, not from the
  /// measured joints, which lag the reference (or a pressed tool holds them short of it).
  Eigen::VectorXd rest_position;

  bool done() const { return state == State::kDone; }
};

const char* to_string(JointMotionStatus::State state);

}  // namespace tracepick::pick
