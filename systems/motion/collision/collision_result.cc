#include "tracepick/systems/motion/collision/collision_result.h"

namespace tracepick::motion {

bool CollisionResult::HasPair(const std::string& x, const std::string& y) const {
  for (const CollisionPair& pair : pairs) {
    if (pair.Is(x, y)) return true;
  }
  return false;
}

bool CollisionResult::Involves(const std::string& name) const {
  for (const CollisionPair& pair : pairs) {
    if (pair.Involves(name)) return true;
  }
  return false;
}

std::string CollisionResult::ToString() const {
  if (!in_collision) return "free";
  std::string out;
  for (const CollisionPair& pair : pairs) out += (out.empty() ? "" : "\n") + pair.ToString();
  return out;
}

}  // namespace tracepick::motion
