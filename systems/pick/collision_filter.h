#pragma once

#include <memory>
#include <mutex>

#include <Eigen/Core>

#include "tracepick/systems/motion/collision/collision_checker.h"

namespace tracepick::pick {

/// A validity filter for IkBlock and NumericIkBlock that accepts joint solutions that are free of
/// collisions (robot vs table, bin, parts, and self collisions outside the allowed pairs):
///
///   auto checker = std::make_shared<motion::CollisionChecker>(model);  // + table, bin ...
///   IkBlock ik(kinematics, X_ET, limits, CollisionFreeFilter(checker, finger_positions));
///
/// The solution fills the checker's first positions; `held_positions` fills the rest (for the
/// UR10 model the finger joint). One checker may serve several blocks and contexts on several
/// threads: FCL queries mutate the checker, so calls are serialized by a mutex shared by all
/// copies of the filter. Counts of checked and refused solutions help diagnose a scene.
class CollisionFreeFilter {
 public:
  /// Throws std::logic_error for a null checker or when held_positions has more entries than the
  /// checker has positions.
  CollisionFreeFilter(std::shared_ptr<motion::CollisionChecker> checker, Eigen::VectorXd held_positions = {});

  /// True when q (then the held positions) is collision-free. Throws std::logic_error when
  /// q.size() + held_positions.size() differs from the checker's position count.
  bool operator()(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  int num_checked() const;
  int num_refused() const;

 private:
  struct Shared {
    std::shared_ptr<motion::CollisionChecker> checker;
    Eigen::VectorXd held;
    std::mutex mutex;
    Eigen::VectorXd q;  // scratch configuration, guarded by mutex
    int checked = 0;
    int refused = 0;
  };
  std::shared_ptr<Shared> shared_;
};

}  // namespace tracepick::pick
