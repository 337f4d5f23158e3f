#pragma once

// Simple part types for the Bullet tests (the catalogue's thesis parts are tested as well where
// they exist).
#include <memory>
#include <string>

#include <Eigen/Core>

#include "tracepick/plants/parts/part_meshes.h"
#include "tracepick/plants/parts/part_type.h"

namespace tracepick::bullet::testing {

/// A solid box of full extents `size` (m) and `mass` (kg), one box primitive.
inline std::shared_ptr<const parts::PartType> MakeBoxPart(const Eigen::Vector3d& size, double mass,
                                                         double friction = 0.5, const std::string& name = "box") {
  parts::PartType t;
  t.name = name;
  t.visual_mesh = parts::BoxMesh(size);
  parts::CollisionPrimitive box;
  box.kind = parts::CollisionPrimitive::Kind::kBox;
  box.size = size;
  t.collision.push_back(box);
  t.mass = mass;
  const Eigen::Vector3d s2 = size.cwiseProduct(size);
  t.principal_inertia = mass / 12.0 * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y());
  t.friction = friction;
  t.restitution = 0.0;
  t.color = {200, 50, 50};
  return std::make_shared<const parts::PartType>(t);
}

}  // namespace tracepick::bullet::testing
