#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tracepick/systems/motion/collision/collision_checker.h"
#include "tracepick/systems/motion/collision/path_check_result.h"
#include "tracepick/systems/motion/kinematics/joint_limits.h"

namespace tracepick::motion {

/// Options of PlanCollisionFreePath.
struct CollisionFreePathOptions {
  /// Largest motion (m) of any collision geometry between two collision checks along a path
  /// (CollisionChecker::CheckPath), for the straight path, every planner edge and every shortcut.
  double max_check_step = 0.005;
  /// Budget of the sampling planner, in iterations of OMPL's RRTConnect loop (not seconds, so a
  /// plan is the same on a loaded machine as on an idle one).
  int max_planner_iterations = 20000;
  /// Largest joint-space step (rad, Euclidean over the planned joints) of one RRTConnect
  /// extension.
  double planner_range = 0.3;
  /// Random shortcut attempts on the planner's path (0 keeps it raw).
  int shortcut_attempts = 100;
  /// Seeds the sampler and the shortcutting: the same seed and inputs give the same path on any
  /// thread, in any order of calls.
  std::uint64_t seed = 0;
  /// Try the straight joint-space segment first and use the planner only when it collides.
  bool try_straight_first = true;
};

/// The outcome of PlanCollisionFreePath.
struct CollisionFreePathResult {
  bool ok = false;
  /// "straight path is free", "planned around an obstacle with RRTConnect", or why not (naming
  /// what collides or the exhausted budget).
  std::string reason;
  /// Whether the sampling planner was needed.
  bool used_planner = false;
  /// The path from start to goal as configurations of the checker's size (start and goal
  /// included); consecutive waypoints are joined by collision-free straight segments. Empty
  /// unless ok.
  std::vector<Eigen::VectorXd> waypoints;
  int planner_iterations = 0;
  /// Waypoints of the planner's raw path, before shortcutting (0 without the planner).
  int raw_waypoints = 0;
  /// Why the straight path was refused (its first collision), when it was checked and collided;
  /// also the start's or goal's collision when one of them is in collision.
  PathCheckResult straight_check;
};

/// A collision-free joint-space path from q_start to q_goal. The first limits.size() entries of a
/// configuration are planned within `limits`; the rest of the checker's positions (e.g. gripper
/// fingers) are held at q_start's values and must be equal in q_goal. When the straight segment
/// is free it is the answer; otherwise OMPL's RRTConnect (seeded, iteration-bounded, motions
/// validated with `checker`'s CheckPath so no geometry moves more than options.max_check_step
/// between checks) finds a path, which random shortcuts then shorten. Time-parameterize the
/// result with PlanPath.
///
/// Not ok (never an exception) when the start or goal is in collision or outside the limits,
/// or the planner's budget runs out. std::logic_error for sizes that do not match the checker or
/// limits, non-finite positions, unequal held positions or invalid options.
CollisionFreePathResult PlanCollisionFreePath(CollisionChecker* checker, const Eigen::Ref<const Eigen::VectorXd>& q_start,
                                              const Eigen::Ref<const Eigen::VectorXd>& q_goal, const JointLimits& limits,
                                              const CollisionFreePathOptions& options = CollisionFreePathOptions());

}  // namespace tracepick::motion
