#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tracepick {

/// An indexed triangle mesh in its own frame M (metres). Triangles list vertex indices counter-
/// clockwise seen from outside (outward normals by the right-hand rule), as STL and OBJ expect.
/// Shared by the parts catalogue, the Bullet plant (convex hulls / seal tests) and the depth
/// renderer, so a part is described once.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;

  bool empty() const { return triangles.empty(); }
  /// Throws std::invalid_argument naming `what` and the first problem: an index out of range, a
  /// vertex that is not finite, or no triangles.
  void Validate(const std::string& what) const;
  /// Axis-aligned bounds of the vertices (empty box for no vertices).
  Eigen::AlignedBox3d Bounds() const;
  /// Volume by the divergence theorem (positive for a closed mesh wound outward) and centroid of
  /// that volume; used for mass from density. Throws std::invalid_argument for a mesh whose signed
  /// volume is not positive (open or inverted), naming `what`.
  double Volume() const;
  Eigen::Vector3d VolumeCentroid() const;
  /// Appends `other` transformed by X_MO (pose of other's frame O in this frame M).
  void Append(const TriangleMesh& other, const Eigen::Isometry3d& X_MO = Eigen::Isometry3d::Identity());
  /// This mesh with every vertex scaled by `scale` (per axis) and then transformed.
  TriangleMesh Transformed(const Eigen::Isometry3d& X, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones()) const;
};

}  // namespace tracepick
