#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tracepick/common/triangle_mesh.h"
#include "tracepick/perception/color_image.h"

namespace tracepick::parts {

/// One collision primitive of a part, in the part frame P (origin at the centre of mass, axes =
/// principal axes of inertia, so the inertia below is diagonal).
struct CollisionPrimitive {
  enum class Kind { kBox, kCylinder, kSphere, kConvexHull };
  Kind kind{Kind::kBox};
  /// Primitive frame G in P; cylinders along their z axis.
  Eigen::Isometry3d X_PG{Eigen::Isometry3d::Identity()};
  /// box: full extents; cylinder: (radius, radius, length); sphere: (r, r, r). Unused for hulls.
  Eigen::Vector3d size{Eigen::Vector3d::Zero()};
  /// kConvexHull only: the hull's points in G (the physics engine builds the hull).
  std::vector<Eigen::Vector3d> hull_points;
};

/// "box", "cylinder", "sphere" or "convex_hull".
const char* KindName(CollisionPrimitive::Kind kind);

/// A rigid part type: everything the physics plant, the renderer and the seal test need.
struct PartType {
  std::string name;                            ///< catalogue key, e.g. "housing"
  TriangleMesh visual_mesh;                    ///< exact shape (teeth, bore, curved edge...) in P
  std::vector<CollisionPrimitive> collision;   ///< simplified shape for physics, in P
  double mass{0.0};                            ///< kg (> 0)
  Eigen::Vector3d principal_inertia{Eigen::Vector3d::Zero()};  ///< kg m^2 about the COM along P's axes
  double friction{0.5};                        ///< Coulomb coefficient vs steel/plastic
  double restitution{0.1};                     ///< small
  perception::Rgb color;                       ///< flat shading in the simulated RGB image

  /// Throws std::invalid_argument naming the part and the field: empty name, empty or invalid
  /// mesh, mass / inertia not finite and > 0, friction < 0, restitution outside [0, 1], no
  /// collision primitive, a primitive with a non-positive size or a hull with < 4 points.
  void Validate() const;
};

}  // namespace tracepick::parts
