#pragma once

#include <vector>

#include <Eigen/Core>

#include "tracepick/common/triangle_mesh.h"

namespace tracepick::rendering::testing {

/// Appends quad (a, b, c, d) as two triangles wound counter-clockwise seen from the side that
/// `outward` points to (the order of a..d around the quad may be either way).
inline void AddQuad(TriangleMesh* m, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                    const Eigen::Vector3d& c, const Eigen::Vector3d& d, const Eigen::Vector3d& outward) {
  const int i = static_cast<int>(m->vertices.size());
  m->vertices.insert(m->vertices.end(), {a, b, c, d});
  if ((b - a).cross(c - a).dot(outward) > 0.0) {
    m->triangles.push_back({i, i + 1, i + 2});
    m->triangles.push_back({i, i + 2, i + 3});
  } else {
    m->triangles.push_back({i, i + 2, i + 1});
    m->triangles.push_back({i, i + 3, i + 2});
  }
}

/// A closed box of full extents `size` centred at the origin, wound outward.
inline TriangleMesh Box(const Eigen::Vector3d& size) {
  TriangleMesh m;
  const Eigen::Vector3d h = size / 2;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {-1, 1}) {
      const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      Eigen::Vector3d corner[4];
      const int s1[4] = {-1, 1, 1, -1}, s2[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        corner[k][axis] = sign * h[axis];
        corner[k][a1] = s1[k] * h[a1];
        corner[k][a2] = s2[k] * h[a2];
      }
      Eigen::Vector3d normal = Eigen::Vector3d::Zero();
      normal[axis] = sign;
      AddQuad(&m, corner[0], corner[1], corner[2], corner[3], normal);
    }
  }
  return m;
}

}  // namespace tracepick::rendering::testing
