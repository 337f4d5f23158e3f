#include "tracepick/plants/parts/part_type.h"

#include <cmath>
#include <stdexcept>

namespace tracepick::parts {

const char* KindName(CollisionPrimitive::Kind kind) {
  switch (kind) {
    case CollisionPrimitive::Kind::kBox: return "box";
    case CollisionPrimitive::Kind::kCylinder: return "cylinder";
    case CollisionPrimitive::Kind::kSphere: return "sphere";
    case CollisionPrimitive::Kind::kConvexHull: return "convex_hull";
  }
  return "unknown";
}

void PartType::Validate() const {
  const std::string what = "part '" + name + "'";
  if (name.empty()) throw std::invalid_argument("part: name is empty");
  visual_mesh.Validate(what + " visual_mesh");
  if (!(std::isfinite(mass) && mass > 0.0)) {
    throw std::invalid_argument(what + ": mass must be finite and > 0, got " + std::to_string(mass));
  }
  if (!(principal_inertia.allFinite() && (principal_inertia.array() > 0.0).all())) {
    throw std::invalid_argument(what + ": principal_inertia must be finite and > 0");
  }
  if (!(std::isfinite(friction) && friction >= 0.0)) {
    throw std::invalid_argument(what + ": friction must be finite and >= 0, got " + std::to_string(friction));
  }
  if (!(restitution >= 0.0 && restitution <= 1.0)) {
    throw std::invalid_argument(what + ": restitution must be in [0, 1], got " + std::to_string(restitution));
  }
  if (collision.empty()) throw std::invalid_argument(what + ": no collision primitive");
  for (size_t i = 0; i < collision.size(); ++i) {
    const CollisionPrimitive& g = collision[i];
    const std::string where = what + ": collision " + std::to_string(i) + " (" + KindName(g.kind) + ")";
    if (!g.X_PG.matrix().allFinite()) throw std::invalid_argument(where + ": pose is not finite");
    if (g.kind == CollisionPrimitive::Kind::kConvexHull) {
      if (g.hull_points.size() < 4) {
        throw std::invalid_argument(where + ": needs >= 4 hull points, got " + std::to_string(g.hull_points.size()));
      }
      for (const auto& p : g.hull_points) {
        if (!p.allFinite()) throw std::invalid_argument(where + ": hull point is not finite");
      }
    } else if (!(g.size.allFinite() && (g.size.array() > 0.0).all())) {
      throw std::invalid_argument(where + ": size must be finite and > 0");
    }
  }
}

}  // namespace tracepick::parts
