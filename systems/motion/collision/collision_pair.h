#pragma once

#include <string>

namespace tracepick::motion {

/// What a collision body is.
enum class CollisionBodyKind {
  kRobotLink,    ///< a link of the robot model (moves with q)
  kAttached,     ///< an object attached to a link (a held part: moves with the link)
  kEnvironment,  ///< a static object in the robot's root frame (table, bin, parts in the bin)
};

/// "robot link", "attached" or "environment".
const char* to_string(CollisionBodyKind kind);

/// Two shapes of two bodies that are in collision (or, in a DistanceResult, nearest). Body a
/// is a robot link or attached object; b is the other body. Of two moving bodies, a comes
/// first in the order links (model order), then attached objects (in the order added). Shapes
/// are named as in the URDF (<collision name>), or "#i" (the i-th shape of the body) when
/// unnamed.
struct CollisionPair {
  std::string body_a;
  std::string shape_a;
  CollisionBodyKind kind_a = CollisionBodyKind::kRobotLink;
  std::string body_b;
  std::string shape_b;
  CollisionBodyKind kind_b = CollisionBodyKind::kRobotLink;

  /// Whether the pair is {x, y} in either order (body names).
  bool Is(const std::string& x, const std::string& y) const {
    return (body_a == x && body_b == y) || (body_a == y && body_b == x);
  }
  bool Involves(const std::string& body) const { return body_a == body || body_b == body; }
  /// "wrist_3_link/flange_disc vs table/#0".
  std::string ToString() const { return body_a + "/" + shape_a + " vs " + body_b + "/" + shape_b; }
};

}  // namespace tracepick::motion
