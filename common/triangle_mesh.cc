#include "tracepick/common/triangle_mesh.h"

#include <stdexcept>

namespace tracepick {

void TriangleMesh::Validate(const std::string& what) const {
  if (triangles.empty()) throw std::invalid_argument(what + ": mesh has no triangles");
  for (size_t i = 0; i < vertices.size(); ++i) {
    if (!vertices[i].allFinite()) {
      throw std::invalid_argument(what + ": vertex " + std::to_string(i) + " is not finite");
    }
  }
  const int n = static_cast<int>(vertices.size());
  for (size_t t = 0; t < triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int index = triangles[t][k];
      if (index < 0 || index >= n) {
        throw std::invalid_argument(what + ": triangle " + std::to_string(t) + " uses vertex " +
                                    std::to_string(index) + " but the mesh has " + std::to_string(n) +
                                    " vertices");
      }
    }
  }
}

Eigen::AlignedBox3d TriangleMesh::Bounds() const {
  Eigen::AlignedBox3d box;
  for (const auto& v : vertices) box.extend(v);
  return box;
}

namespace {
// Signed volume (times 6) and first moment (times 24) of the tetrahedra (0, a, b, c).
void VolumeIntegrals(const TriangleMesh& mesh, double* six_volume, Eigen::Vector3d* moment) {
  *six_volume = 0.0;
  moment->setZero();
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d& b = mesh.vertices[t[1]];
    const Eigen::Vector3d& c = mesh.vertices[t[2]];
    const double det = a.dot(b.cross(c));
    *six_volume += det;
    *moment += det * (a + b + c);
  }
}
}  // namespace

double TriangleMesh::Volume() const {
  double six_volume = 0.0;
  Eigen::Vector3d moment;
  VolumeIntegrals(*this, &six_volume, &moment);
  const double volume = six_volume / 6.0;
  if (!(volume > 0.0)) {
    throw std::invalid_argument("mesh volume is " + std::to_string(volume) +
                                " m^3: the mesh is open or its triangles wind inward");
  }
  return volume;
}

Eigen::Vector3d TriangleMesh::VolumeCentroid() const {
  double six_volume = 0.0;
  Eigen::Vector3d moment;
  VolumeIntegrals(*this, &six_volume, &moment);
  if (!(six_volume > 0.0)) {
    throw std::invalid_argument("mesh centroid undefined: the mesh is open or its triangles wind inward");
  }
  return moment / (4.0 * six_volume);
}

void TriangleMesh::Append(const TriangleMesh& other, const Eigen::Isometry3d& X_MO) {
  const int offset = static_cast<int>(vertices.size());
  vertices.reserve(vertices.size() + other.vertices.size());
  for (const auto& v : other.vertices) vertices.push_back(X_MO * v);
  triangles.reserve(triangles.size() + other.triangles.size());
  for (const auto& t : other.triangles) triangles.push_back(t + Eigen::Vector3i::Constant(offset));
}

TriangleMesh TriangleMesh::Transformed(const Eigen::Isometry3d& X, const Eigen::Vector3d& scale) const {
  TriangleMesh out;
  out.vertices.reserve(vertices.size());
  for (const auto& v : vertices) out.vertices.push_back(X * v.cwiseProduct(scale).eval());
  out.triangles = triangles;
  // A negative scale along an odd number of axes mirrors the mesh: rewind to keep normals outward.
  if (scale.prod() < 0.0) {
    for (auto& t : out.triangles) std::swap(t[1], t[2]);
  }
  return out;
}

}  // namespace tracepick
