#pragma once

#include <limits>

#include <Eigen/Core>

#include "tracepick/systems/motion/collision/collision_pair.h"

namespace tracepick::motion {

/// The outcome of CollisionChecker::MinimumDistance: the smallest distance (m) between any two
/// shapes that would be checked for collision, and which. 0 when some pair is in collision
/// (penetration depth is not computed); +inf (and no pair) when there is nothing to check.
struct DistanceResult {
  double distance = std::numeric_limits<double>::infinity();
  bool has_pair = false;
  CollisionPair pair;
  /// The nearest points on shape a and shape b, in the root frame R. In collision (distance 0)
  /// they are the two shapes' frame origins instead: FCL gives no witness points then.
  Eigen::Vector3d p_R_a = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_R_b = Eigen::Vector3d::Zero();
};

}  // namespace tracepick::motion
