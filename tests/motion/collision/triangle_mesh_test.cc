#include "tracepick/systems/motion/collision/triangle_mesh.h"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::motion {
namespace {

std::string TempPath(const std::string& name) { return ::testing::TempDir() + "tracepick_mesh_" + name; }

void Write(const std::string& path, const std::string& data) {
  std::ofstream out(path, std::ios::binary);
  out << data;
}

// A unit tetrahedron as binary STL (one of the formats CAD tools export).
std::string BinaryStlTetrahedron() {
  const float v[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  std::string data(80, ' ');
  const uint32_t count = 4;
  data.append(reinterpret_cast<const char*>(&count), 4);
  for (const auto& f : faces) {
    const float normal[3] = {0, 0, 0};
    data.append(reinterpret_cast<const char*>(normal), 12);
    for (int k = 0; k < 3; ++k) data.append(reinterpret_cast<const char*>(v[f[k]]), 12);
    data.append(2, '\0');
  }
  return data;
}

TEST(TriangleMeshTest, ReadsBinaryStlWithScale) {
  const std::string path = TempPath("tet.STL");
  Write(path, BinaryStlTetrahedron());
  const TriangleMesh mesh = TriangleMesh::FromFile(path, Eigen::Vector3d(0.001, 0.001, 0.002));
  EXPECT_EQ(mesh.num_triangles(), 4);
  ASSERT_EQ(mesh.vertices().size(), 12u);
  EXPECT_TRUE(mesh.vertices()[1].isApprox(Eigen::Vector3d(0, 0.001, 0)));  // face 0 is (0, 2, 1)
  EXPECT_TRUE(mesh.vertices()[2].isApprox(Eigen::Vector3d(0.001, 0, 0)));
  double top = 0;
  for (const auto& v : mesh.vertices()) top = std::max(top, v.z());
  EXPECT_DOUBLE_EQ(top, 0.002);
}

TEST(TriangleMeshTest, ReadsAsciiStl) {
  const std::string path = TempPath("tri.stl");
  Write(path,
        "solid one\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n"
        "  endloop\n endfacet\nendsolid one\n");
  const TriangleMesh mesh = TriangleMesh::FromFile(path);
  EXPECT_EQ(mesh.num_triangles(), 1);
  EXPECT_TRUE(mesh.vertices()[1].isApprox(Eigen::Vector3d(1, 0, 0)));
}

TEST(TriangleMeshTest, ReadsObjPolygonsAndNegativeIndices) {
  const std::string path = TempPath("quad.obj");
  Write(path, "# a quad and a triangle\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1 4//1\nf -1 -2 -3\n");
  const TriangleMesh mesh = TriangleMesh::FromFile(path);
  EXPECT_EQ(mesh.vertices().size(), 4u);
  ASSERT_EQ(mesh.num_triangles(), 3);  // the quad is fanned into two
  EXPECT_EQ(mesh.triangles()[2], Eigen::Vector3i(3, 2, 1));
}

TEST(TriangleMeshTest, ErrorsNameTheFile) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(TriangleMesh::FromFile(TempPath("missing.stl")), std::runtime_error,
                                  "missing.stl': cannot be opened");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TriangleMesh::FromFile("package://ur_description/meshes/base.stl"), std::runtime_error,
                                  "package:// URIs are not resolved");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TriangleMesh::FromFile(TempPath("base.dae")), std::runtime_error,
                                  "base.dae': unsupported format");
  const std::string empty = TempPath("empty.obj");
  Write(empty, "v 0 0 0\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TriangleMesh::FromFile(empty), std::runtime_error, "contains no triangles");
  const std::string bad = TempPath("bad.obj");
  Write(bad, "v 0 0 0\nv 1 0 0\nf 1 2 5\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TriangleMesh::FromFile(bad), std::runtime_error, "line 3: face index 5 is out of range");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TriangleMesh::FromFile(bad, Eigen::Vector3d(1, 0, 1)), std::runtime_error,
                                  "scale must be positive");
}

TEST(TriangleMeshTest, ConstructorChecksIndices) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(TriangleMesh({Eigen::Vector3d::Zero()}, {Eigen::Vector3i(0, 0, 1)}, "'m'"), std::logic_error,
                                  "triangle 0 has a vertex index out of range");
}

}  // namespace
}  // namespace tracepick::motion
