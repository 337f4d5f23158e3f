#pragma once

#include <string>
#include <vector>

#include "tracepick/systems/motion/collision/collision_pair.h"

namespace tracepick::motion {

/// The outcome of CollisionChecker::CheckConfiguration: every shape pair in collision, self
/// collisions (link vs link) first in a fixed order, then robot vs environment.
struct CollisionResult {
  bool in_collision = false;
  std::vector<CollisionPair> pairs;

  /// Whether some pair is between bodies x and y (either order).
  bool HasPair(const std::string& x, const std::string& y) const;
  /// Whether some pair involves body `name`.
  bool Involves(const std::string& name) const;
  /// "free", or the pairs, one "a/shape vs b/shape" per line.
  std::string ToString() const;
  /// Empties it, keeping the storage (for reuse without allocation).
  void Clear() {
    in_collision = false;
    pairs.clear();
  }
};

}  // namespace tracepick::motion
