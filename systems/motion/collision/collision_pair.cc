#include "tracepick/systems/motion/collision/collision_pair.h"

namespace tracepick::motion {

const char* to_string(CollisionBodyKind kind) {
  switch (kind) {
    case CollisionBodyKind::kRobotLink: return "robot link";
    case CollisionBodyKind::kAttached: return "attached";
    case CollisionBodyKind::kEnvironment: return "environment";
  }
  return "?";
}

}  // namespace tracepick::motion
