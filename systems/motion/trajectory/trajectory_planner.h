#pragma once

#include <vector>

#include <Eigen/Core>

#include "tracepick/systems/motion/trajectory/joint_trajectory.h"
#include "tracepick/systems/motion/trajectory/kinematic_limits.h"
#include "tracepick/systems/motion/trajectory/trajectory_options.h"

namespace tracepick::motion {

/// Plans the rest-to-rest motion from q_start to q_goal within `limits`, all joints starting at
/// t = 0 and stopping together at the trajectory's duration (see Synchronization for the
/// duration and path each mode gives; both are time-optimal in their class). A jerk-limited
/// profile needs limits.max_jerk. Throws std::logic_error, naming the joint and the value, for
/// invalid limits (KinematicLimits::Validate), a size that differs from the limits' or a
/// non-finite position. Allocates only the returned trajectory's storage (three arrays).
JointTrajectory PlanPointToPoint(const Eigen::Ref<const Eigen::VectorXd>& q_start,
                                 const Eigen::Ref<const Eigen::VectorXd>& q_goal,
                                 const KinematicLimits& limits,
                                 ProfileType profile = ProfileType::kTrapezoidal,
                                 Synchronization synchronization = Synchronization::kTime);

/// Same, into `trajectory`, reusing its storage: replanning into the same trajectory with the
/// same number of joints does not allocate. On a throw `trajectory` is left unchanged.
void PlanPointToPoint(const Eigen::Ref<const Eigen::VectorXd>& q_start,
                      const Eigen::Ref<const Eigen::VectorXd>& q_goal, const KinematicLimits& limits,
                      ProfileType profile, Synchronization synchronization, JointTrajectory* trajectory);

/// Plans waypoints[0] -> waypoints[1] -> ... as consecutive point-to-point motions (PlanPointToPoint
/// for each pair), at rest at every waypoint; the duration is the sum of theirs. waypoints[0] is
/// the start: one waypoint gives a zero-duration trajectory that rests there, and a repeated
/// waypoint a zero-duration segment. Throws std::logic_error for an empty list and for what
/// PlanPointToPoint rejects (the message names the waypoint index).
JointTrajectory PlanPath(const std::vector<Eigen::VectorXd>& waypoints, const KinematicLimits& limits,
                         ProfileType profile = ProfileType::kTrapezoidal,
                         Synchronization synchronization = Synchronization::kTime);

/// Same, into `trajectory`, reusing its storage. On a throw `trajectory` is left unchanged.
void PlanPath(const std::vector<Eigen::VectorXd>& waypoints, const KinematicLimits& limits, ProfileType profile,
              Synchronization synchronization, JointTrajectory* trajectory);

}  // namespace tracepick::motion
