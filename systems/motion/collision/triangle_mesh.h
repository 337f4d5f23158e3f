#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace tracepick::motion {

/// A triangle soup read from a mesh file, for collision geometry. SI units: the file's numbers
/// times `scale` are metres (URDF <mesh scale>; STL files exported in millimetres need 0.001).
class TriangleMesh {
 public:
  TriangleMesh() = default;
  /// Checks that every vertex is finite and every triangle's indices are in range (and that
  /// there is at least one triangle): std::logic_error naming `source` otherwise.
  TriangleMesh(std::vector<Eigen::Vector3d> vertices, std::vector<Eigen::Vector3i> triangles,
               const std::string& source = "<mesh>");

  /// Reads binary or ASCII STL (.stl) or Wavefront OBJ (.obj: v and f lines; polygons are
  /// fanned into triangles, negative indices count from the end). The format is chosen by the
  /// extension, case-insensitively. std::runtime_error naming the file for a missing or
  /// unreadable file, an unsupported extension (e.g. .dae: convert it), a package:// URI (no
  /// ROS here: resolve it first), a malformed file or one without triangles.
  static TriangleMesh FromFile(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

  const std::vector<Eigen::Vector3d>& vertices() const { return vertices_; }
  const std::vector<Eigen::Vector3i>& triangles() const { return triangles_; }
  int num_triangles() const { return static_cast<int>(triangles_.size()); }

 private:
  std::vector<Eigen::Vector3d> vertices_;
  std::vector<Eigen::Vector3i> triangles_;
};

}  // namespace tracepick::motion
