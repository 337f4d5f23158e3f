#include "tracepick/plants/parts/part_meshes.h"

#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "tracepick/common/mesh_io.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"

namespace tracepick::parts {
namespace {

Eigen::Vector3d Extents(const TriangleMesh& mesh) { return mesh.Bounds().sizes(); }

// Bounding boxes of thesis table 3.1 (mm), within 0.5 mm.
TEST(PartMeshesTest, ThesisDimensions) {
  struct Expected {
    const char* name;
    Eigen::Vector3d mm;
  };
  const Expected expected[] = {{"housing", {78, 40, 30}},
                               {"gearwheel", {130, 130, 25}},
                               {"support_gearwheel", {108, 108, 4}},
                               {"baseplate", {190, 140, 5}},
                               {"motor", {28, 28, 45}}};
  const auto parts = ThesisPartMeshes();
  ASSERT_EQ(parts.size(), 5u);
  for (size_t i = 0; i < parts.size(); ++i) {
    SCOPED_TRACE(parts[i].name);
    EXPECT_EQ(parts[i].name, expected[i].name);
    const Eigen::Vector3d mm = 1000.0 * Extents(parts[i].mesh_M);
    EXPECT_LE((mm - expected[i].mm).cwiseAbs().maxCoeff(), 0.5) << mm.transpose();
    EXPECT_GT(parts[i].mesh_M.Volume(), 0.0);  // closed and outward wound
    EXPECT_NO_THROW(parts[i].mesh_M.Validate(parts[i].name));
  }
}

// Every directed edge has its reverse: closed, consistently wound, no cracks between faces.
void ExpectClosedManifold(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  }
  int bad = 0;
  for (const auto& [e, count] : edges) {
    const auto it = edges.find({e.second, e.first});
    if (count != 1 || it == edges.end() || it->second != 1) ++bad;
  }
  EXPECT_EQ(bad, 0);
}

TEST(PartMeshesTest, GeneratedMeshesAreClosedManifolds) {
  ExpectClosedManifold(BoxMesh(Eigen::Vector3d(1, 2, 3)));
  ExpectClosedManifold(CylinderMesh(1, 2, 17));
  ExpectClosedManifold(SphereMesh(1, 5, 7));
  for (const auto& part : ThesisPartMeshes()) {
    SCOPED_TRACE(part.name);
    if (part.name == "motor") continue;  // three shells touching face to face (each closed)
    ExpectClosedManifold(part.mesh_M);
  }
  EXPECT_NEAR(MotorMesh().Volume(),
              M_PI * 0.014 * 0.014 * 0.035 * (48 / (2 * M_PI)) * std::sin(2 * M_PI / 48) + 0.028 * 0.028 * 0.004 +
                  M_PI * 0.0025 * 0.0025 * 0.006 * (24 / (2 * M_PI)) * std::sin(2 * M_PI / 24),
              1e-12);
}

TEST(PartMeshesTest, PrimitiveVolumes) {
  EXPECT_NEAR(BoxMesh(Eigen::Vector3d(0.1, 0.2, 0.3)).Volume(), 0.006, 1e-15);
  EXPECT_NEAR(CylinderMesh(0.1, 0.2, 400).Volume(), M_PI * 0.01 * 0.2, 1e-4 * M_PI * 0.01 * 0.2);
  EXPECT_NEAR(SphereMesh(0.1, 64, 128).Volume(), 4.0 / 3.0 * M_PI * 1e-3, 2e-3 * 4.0 / 3.0 * M_PI * 1e-3);
  TRACEPICK_EXPECT_THROWS_MESSAGE(BoxMesh(Eigen::Vector3d(1, 0, 1)), std::invalid_argument, "BoxMesh");
  TRACEPICK_EXPECT_THROWS_MESSAGE(CylinderMesh(1, 1, 2), std::invalid_argument, "segments must be >= 3");
  TRACEPICK_EXPECT_THROWS_MESSAGE(SphereMesh(-1), std::invalid_argument, "SphereMesh");
}

TEST(PartMeshesTest, GearHasRealTeethAndABore) {
  const TriangleMesh gear = GearwheelMesh();
  // Radii of the top-face outline: tip 65 mm, root 59.375 mm (module 2.5, 50 teeth), bore 15 mm.
  double r_max = 0.0, r_min = 1.0;
  int tips = 0;
  for (const auto& v : gear.vertices) {
    const double r = v.head<2>().norm();
    if (v.z() < 0.0125 - 1e-9 || r < 1e-9) continue;
    r_max = std::max(r_max, r);
    r_min = std::min(r_min, r);
    if (std::abs(r - 0.065) < 1e-9) ++tips;
  }
  EXPECT_NEAR(r_max, 0.065, 1e-9);
  EXPECT_NEAR(r_min, 0.015, 1e-9);
  // Three outline points per tooth on the tip circle (both flank ends + the middle).
  EXPECT_EQ(tips, 50 * 3);
  int root_points = 0;
  for (const auto& v : gear.vertices) {
    if (v.z() > 0.0125 - 1e-9 && std::abs(v.head<2>().norm() - 0.059375) < 1e-9) ++root_points;
  }
  EXPECT_EQ(root_points, 50 * 5);  // two flank feet + three root-land points per gap
  // Volume between tip-cylinder and root-cylinder annuli: teeth fill about half of the ring.
  const double ring = M_PI * (0.065 * 0.065 - 0.059375 * 0.059375) * 0.025;
  const double core = M_PI * (0.059375 * 0.059375 - 0.015 * 0.015) * 0.025;
  const double teeth_fraction = (gear.Volume() - core) / ring;
  EXPECT_GT(teeth_fraction, 0.35);
  EXPECT_LT(teeth_fraction, 0.65);
  GearParams bad;
  bad.bore_diameter = 0.12;
  TRACEPICK_EXPECT_THROWS_MESSAGE(GearMesh(bad), std::invalid_argument, "leaves no rim");
}

// models/parts holds exactly what generate_part_meshes writes (in mm): rerun it after changing a
// generator, or this fails.
TEST(PartMeshesTest, CommittedFilesMatchTheGenerators) {
  const std::string dir = motion::ModelsDirectory() + "/parts/";
  for (const auto& part : ThesisPartMeshes()) {
    SCOPED_TRACE(part.file);
    const TriangleMesh file = ReadMesh(dir + part.file);
    ASSERT_EQ(file.triangles.size(), part.mesh_M.triangles.size());
    double worst = 0.0;
    for (size_t t = 0; t < file.triangles.size(); ++t) {
      for (int k = 0; k < 3; ++k) {
        worst = std::max(worst, (0.001 * file.vertices[file.triangles[t][k]] -
                                 part.mesh_M.vertices[part.mesh_M.triangles[t][k]])
                                    .norm());
      }
    }
    EXPECT_LT(worst, 1e-8);  // float32 STL in mm: ~4e-6 mm
  }
}

}  // namespace
}  // namespace tracepick::parts
