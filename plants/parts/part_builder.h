#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tracepick/plants/parts/part_type.h"

namespace tracepick::parts {

/// A part as a user describes it, in its mesh frame M (metres, already scaled).
struct PartSpec {
  std::string name;
  TriangleMesh mesh_M;
  std::optional<double> density;  ///< kg/m^3; exactly one of density and mass
  std::optional<double> mass;     ///< kg
  /// Collision shape in M. Empty: one convex hull of the mesh vertices.
  std::vector<CollisionPrimitive> collision_M;
  double friction{0.5};
  double restitution{0.1};
  perception::Rgb color{128, 128, 128};
};

/// Computes mass and inertia from the mesh, moves mesh and collision shape into the principal
/// frame P and validates the result. Throws std::invalid_argument naming the part and the field.
PartType BuildPartType(const PartSpec& spec);

/// The distinct vertices of `mesh` (exact duplicates removed), e.g. as convex-hull points.
std::vector<Eigen::Vector3d> DistinctVertices(const TriangleMesh& mesh);

}  // namespace tracepick::parts
