#pragma once

#include <Eigen/Core>

#include "tracepick/systems/motion/collision/collision_result.h"

namespace tracepick::motion {

/// The outcome of CollisionChecker::CheckPath / CheckTrajectory: whether the densely sampled
/// motion is free and, if not, the first colliding sample and its pairs.
struct PathCheckResult {
  bool in_collision = false;
  /// Configurations checked (endpoints included), until the first collision.
  int num_checks = 0;
  /// Sub-steps the whole motion was divided into (summed over segments), from the motion bound.
  int num_steps = 0;
  /// The first colliding sample: its segment (0 for CheckPath; for CheckTrajectory segment k
  /// runs from column k to k + 1), its fraction s in [0, 1] along that segment, and q there.
  /// segment is -1 when the motion is free.
  int segment = -1;
  double fraction = 0.0;
  Eigen::VectorXd q;
  /// The pairs in collision at that sample.
  CollisionResult collision;
};

}  // namespace tracepick::motion
