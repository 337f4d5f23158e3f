#pragma once

#include <optional>

#include <Eigen/Core>

#include "tracepick/systems/framework/leaf_system.h"
#include "tracepick/systems/motion/trajectory/joint_trajectory.h"
#include "tracepick/systems/motion/trajectory/kinematic_limits.h"
#include "tracepick/systems/motion/trajectory/path_trajectory.h"
#include "tracepick/systems/pick/joint_motion_request.h"

namespace tracepick::pick {

/// Turns motion requests into joint references over time, like a robot controller's trajectory
/// generator.
///
///   request (JointMotionRequest) ──▶ ┌──────────────────┐ ──▶ q_ref (n, rad)
///                                    │ TrajectoryBlock  │ ──▶ v_ref (n, rad/s)
///                                    └──────────────────┘ ──▶ status (JointMotionStatus)
///
/// Every `period` (e.g. 2 ms, the UR's 500 Hz servo rate) it looks at its input; a request
/// with a new sequence number is planned from the current reference, time-optimally within the
/// velocity/acceleration (/jerk) limits (systems/motion/trajectory), or, with follow_path, timed
/// along its dense path without stopping (motion::PathTrajectory). An invalid request (wrong
/// size, NaN, outside the position limits, no waypoints) is rejected with a message and the
/// reference stays at rest where it is. A request that arrives while a motion is running is
/// rejected too, and the running motion goes on to its end: stopping it dead would need infinite
/// deceleration. So the outputs are never NaN and always within the limits. q_ref and v_ref
/// depend on time and state only (no feedthrough).
class TrajectoryBlock final : public systems::LeafSystem {
 public:
  /// `q_initial` is held until the first request. `lower`/`upper` are position limits (empty:
  /// unlimited). Throws std::logic_error for invalid limits, sizes or period.
  TrajectoryBlock(motion::KinematicLimits limits, const Eigen::VectorXd& q_initial, double period,
                  Eigen::VectorXd lower = {}, Eigen::VectorXd upper = {});

  int num_joints() const { return static_cast<int>(q_initial_.size()); }
  double period() const { return period_; }

 private:
  // The motion being followed (abstract state).
  struct ActiveMotion {
    JointMotionStatus status;            // about the last request seen
    // The last accepted motion: a point-to-point `trajectory`, or a followed `path` (neither
    // before the first).
    motion::JointTrajectory trajectory;
    std::optional<motion::PathTrajectory> path;
    double start_time{0.0};              // when the motion started
    Eigen::VectorXd hold;                // where the reference rests when there is no motion

    bool has_motion() const { return path.has_value() || trajectory.num_joints() > 0; }
    double duration() const { return path ? path->duration() : trajectory.duration(); }
    motion::JointTrajectory::State StateAt(double time) const {
      return path ? path->Evaluate(time - start_time) : trajectory.Evaluate(time - start_time);
    }
    bool RunningAt(double time) const { return has_motion() && time - start_time < duration(); }
  };

  void Update(const systems::Context& context, systems::State* next) const;
  std::string Validate(const JointMotionRequest& request) const;
  Eigen::VectorXd ReferenceAt(const ActiveMotion& motion, double time) const;
  void CalcPosition(const systems::Context& context, Eigen::VectorXd* q) const;
  void CalcVelocity(const systems::Context& context, Eigen::VectorXd* v) const;
  void CalcStatus(const systems::Context& context, JointMotionStatus* status) const;

  motion::KinematicLimits limits_;
  Eigen::VectorXd q_initial_;
  double period_;
  Eigen::VectorXd lower_, upper_;
  int motion_index_{-1};
};

}  // namespace tracepick::pick
