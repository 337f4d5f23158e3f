#include <gtest/gtest.h>

#include <cmath>

#include "tracepick/common/triangle_mesh.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick {
namespace {

// The unit cube [0, 1]^3, wound outward.
TriangleMesh UnitCube() {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.vertices.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m.triangles.emplace_back(f[0], f[1], f[2]);
    m.triangles.emplace_back(f[0], f[2], f[3]);
  }
  return m;
}

TEST(TriangleMeshTest, VolumeCentroidAndBoundsOfACube) {
  const TriangleMesh cube = UnitCube();
  EXPECT_NO_THROW(cube.Validate("cube"));
  EXPECT_NEAR(cube.Volume(), 1.0, 1e-12);
  EXPECT_TRUE(cube.VolumeCentroid().isApprox(Eigen::Vector3d(0.5, 0.5, 0.5), 1e-12));
  EXPECT_TRUE(cube.Bounds().max().isApprox(Eigen::Vector3d::Ones()));
}

TEST(TriangleMeshTest, TransformedScalesMovesAndKeepsOutwardWinding) {
  const Eigen::Isometry3d X(Eigen::Translation3d(1, 2, 3) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  const TriangleMesh box = UnitCube().Transformed(X, Eigen::Vector3d(2, 3, 4));
  EXPECT_NEAR(box.Volume(), 24.0, 1e-9);
  EXPECT_TRUE(box.VolumeCentroid().isApprox(X * Eigen::Vector3d(1, 1.5, 2), 1e-9));
  // A mirror (one negative axis) is rewound so the volume stays positive.
  const TriangleMesh mirrored = UnitCube().Transformed(Eigen::Isometry3d::Identity(), Eigen::Vector3d(-1, 1, 1));
  EXPECT_NEAR(mirrored.Volume(), 1.0, 1e-12);
}

TEST(TriangleMeshTest, AppendOffsetsIndices) {
  TriangleMesh two = UnitCube();
  two.Append(UnitCube(), Eigen::Isometry3d(Eigen::Translation3d(5, 0, 0)));
  EXPECT_EQ(two.vertices.size(), 16u);
  EXPECT_EQ(two.triangles[12], (two.triangles[0] + Eigen::Vector3i::Constant(8)).eval());
  EXPECT_NEAR(two.Volume(), 2.0, 1e-12);
  EXPECT_NO_THROW(two.Validate("two cubes"));
}

TEST(TriangleMeshTest, ValidateNamesTheProblem) {
  TriangleMesh bad = UnitCube();
  bad.triangles[3] = Eigen::Vector3i(0, 1, 8);
  TRACEPICK_EXPECT_THROWS_MESSAGE(bad.Validate("part.stl"), std::invalid_argument,
                                  "part.stl: triangle 3 uses vertex 8 but the mesh has 8 vertices");
  bad = UnitCube();
  bad.vertices[2].x() = std::nan("");
  TRACEPICK_EXPECT_THROWS_MESSAGE(bad.Validate("m"), std::invalid_argument, "vertex 2 is not finite");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TriangleMesh{}.Validate("empty"), std::invalid_argument, "no triangles");
  TriangleMesh inverted = UnitCube();
  for (auto& t : inverted.triangles) std::swap(t[1], t[2]);
  TRACEPICK_EXPECT_THROWS_MESSAGE(inverted.Volume(), std::invalid_argument, "wind inward");
}

}  // namespace
}  // namespace tracepick
