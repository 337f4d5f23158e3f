#include "tracepick/common/mesh_io.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "tracepick/plants/parts/part_meshes.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "scratch_dir.h"

namespace tracepick {
namespace {

using parts::testing::ScratchDir;
using parts::testing::WriteText;

// Corner positions per triangle: file formats keep the triangle order but may renumber vertices.
void ExpectSameTriangles(const TriangleMesh& a, const TriangleMesh& b, double tolerance) {
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  double worst = 0.0;
  for (size_t t = 0; t < a.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      worst = std::max(worst, (a.vertices[a.triangles[t][k]] - b.vertices[b.triangles[t][k]]).norm());
    }
  }
  EXPECT_LE(worst, tolerance);
}

class MeshIoTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = ScratchDir(::testing::UnitTest::GetInstance()->current_test_info()->name()); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
  // Millimetre-sized like a CAD file, with non-round coordinates.
  TriangleMesh mesh_ = parts::GearwheelMesh().Transformed(Eigen::Isometry3d::Identity(), Eigen::Vector3d::Constant(1000.0));
};

TEST_F(MeshIoTest, BinaryStlRoundTripWithinFloatPrecisionAndWelded) {
  WriteStlBinary(mesh_, Path("a.stl"));
  EXPECT_EQ(std::filesystem::file_size(Path("a.stl")), 84 + 50 * mesh_.triangles.size());
  const TriangleMesh back = ReadMesh(Path("a.stl"));
  ExpectSameTriangles(mesh_, back, 1e-4);  // float32 at 65 mm: ~4e-6 mm
  EXPECT_EQ(back.vertices.size(), mesh_.vertices.size());  // identical corners welded back together
  EXPECT_NEAR(back.Volume(), mesh_.Volume(), 1e-6 * mesh_.Volume());
}

TEST_F(MeshIoTest, AsciiStlRoundTripIsExact) {
  WriteStlAscii(mesh_, Path("a.STL"), "gear");
  const TriangleMesh back = ReadMesh(Path("a.STL"));  // extension in any case
  ExpectSameTriangles(mesh_, back, 0.0);
  EXPECT_EQ(back.vertices.size(), mesh_.vertices.size());
}

TEST_F(MeshIoTest, ObjRoundTripIsExact) {
  WriteObj(mesh_, Path("a.obj"));
  const TriangleMesh back = ReadMesh(Path("a.obj"));
  ASSERT_EQ(back.vertices.size(), mesh_.vertices.size());
  EXPECT_EQ(back.triangles, mesh_.triangles);
  for (size_t i = 0; i < mesh_.vertices.size(); ++i) EXPECT_EQ(back.vertices[i], mesh_.vertices[i]);
}

TEST_F(MeshIoTest, ObjPolygonsSlashFormsAndNegativeIndices) {
  WriteText(dir_ / "q.obj",
            "# a unit square as one quad, then a triangle with relative indices\n"
            "mtllib none.mtl\no square\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\n"
            "f 1/1/1 2/2/1 3//1 4\nv 0 0 1\nf -1 -5 -4\n");
  const TriangleMesh m = ReadObj(Path("q.obj"));
  ASSERT_EQ(m.triangles.size(), 3u);
  EXPECT_EQ(m.triangles[0], Eigen::Vector3i(0, 1, 2));
  EXPECT_EQ(m.triangles[1], Eigen::Vector3i(0, 2, 3));
  EXPECT_EQ(m.triangles[2], Eigen::Vector3i(4, 0, 1));
}

TEST_F(MeshIoTest, BinaryStlWhoseHeaderStartsWithSolidIsStillBinary) {
  WriteStlBinary(parts::BoxMesh(Eigen::Vector3d(1, 2, 3)), Path("b.stl"));
  {
    std::fstream f(Path("b.stl"), std::ios::in | std::ios::out | std::ios::binary);
    f.write("solid box", 9);  // some exporters do this
  }
  EXPECT_NEAR(ReadStl(Path("b.stl")).Volume(), 6.0, 1e-9);
}

TEST_F(MeshIoTest, TruncatedBinaryStlNamesFileAndTriangle) {
  WriteStlBinary(parts::BoxMesh(Eigen::Vector3d(1, 1, 1)), Path("t.stl"));
  std::filesystem::resize_file(Path("t.stl"), 84 + 50 * 5 + 20);
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadMesh(Path("t.stl")), std::runtime_error, "t.stl");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadMesh(Path("t.stl")), std::runtime_error,
                                  "header says 16 triangles");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadMesh(Path("t.stl")), std::runtime_error, "at triangle 5");
  std::filesystem::resize_file(Path("t.stl"), 40);
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadMesh(Path("t.stl")), std::runtime_error, "too short");
}

TEST_F(MeshIoTest, MalformedAsciiStlNamesLine) {
  WriteText(dir_ / "m.stl",
            "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n  endloop\n"
            " endfacet\nendsolid x\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadMesh(Path("m.stl")), std::runtime_error, "m.stl: line 7: facet has 2 vertices");
  WriteText(dir_ / "n.stl", "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 zero 0\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadMesh(Path("n.stl")), std::runtime_error, "line 4: 'vertex' needs three numbers");
  WriteText(dir_ / "o.stl", "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadMesh(Path("o.stl")), std::runtime_error, "truncated");
}

TEST_F(MeshIoTest, BadObjIndexNamesLine) {
  WriteText(dir_ / "bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n\nf 1 2 7\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadMesh(Path("bad.obj")), std::runtime_error,
                                  "bad.obj: line 6: face index 7 is out of range (3 vertices");
  WriteText(dir_ / "zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadMesh(Path("zero.obj")), std::runtime_error, "line 4: face index 0");
  WriteText(dir_ / "word.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 two 3\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadMesh(Path("word.obj")), std::runtime_error, "'two' is not a vertex index");
  WriteText(dir_ / "v.obj", "v 0 0\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadMesh(Path("v.obj")), std::runtime_error, "line 1: 'v' needs three numbers");
  WriteText(dir_ / "empty.obj", "# nothing\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadMesh(Path("empty.obj")), std::runtime_error, "OBJ has no faces");
}

TEST_F(MeshIoTest, MissingFileAndUnknownFormat) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadMesh(Path("nope.stl")), std::runtime_error, "nope.stl: cannot open");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadMesh(Path("nope.obj")), std::runtime_error, "nope.obj: cannot open");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ReadMesh(Path("part.ply")), std::runtime_error, "unknown mesh format '.ply'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(WriteMesh(mesh_, Path("part.step")), std::runtime_error, "unknown mesh format");
  TRACEPICK_EXPECT_THROWS_MESSAGE(WriteMesh(mesh_, Path("no/such/dir/a.stl")), std::runtime_error,
                                  "cannot open for writing");
  TRACEPICK_EXPECT_THROWS_MESSAGE(WriteMesh(TriangleMesh{}, Path("e.obj")), std::runtime_error, "no triangles");
}

}  // namespace
}  // namespace tracepick
