// Mesh collision geometry: files are read by common/mesh_io and scaled like URDF <mesh scale>.
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "collision_test_util.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::motion {
namespace {

using test::Translation;

// A 200 mm cube as OBJ in millimetres (as CAD tools export), centred on its frame.
std::string WriteMillimetreCube() {
  const std::string path = ::testing::TempDir() + "tracepick_cube_mm.obj";
  std::ofstream out(path);
  for (int i = 0; i < 8; ++i) out << "v " << (i & 1 ? 100 : -100) << " " << (i & 2 ? 100 : -100) << " " << (i & 4 ? 100 : -100) << "\n";
  out << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  return path;
}

std::vector<RobotLink> OneLinkWith(const Geometry& geometry) {
  std::vector<RobotLink> links(1);
  links[0].name = "base";
  links[0].collisions.push_back(Shape{"shell", Eigen::Isometry3d::Identity(), geometry});
  return links;
}

TEST(CollisionMeshTest, AppliesTheMeshScale) {
  Geometry cube = Geometry::Mesh(WriteMillimetreCube());
  cube.mesh_scale = Eigen::Vector3d::Constant(0.001);
  CollisionChecker checker(RobotModel("cube_robot", OneLinkWith(cube), {}));
  checker.AddEnvironmentObject("ball", Geometry::Sphere(0.05), Translation(0.0, 0.0, 0.2));
  // Cube top at z = 0.1 m, ball bottom at 0.15 m.
  EXPECT_NEAR(checker.MinimumDistanceToEnvironment(Eigen::VectorXd()).distance, 0.05, 1e-6);
  checker.SetObjectPose("ball", Translation(0.0, 0.0, 0.14));
  EXPECT_TRUE(checker.IsInCollision(Eigen::VectorXd()));
}

TEST(CollisionMeshTest, ErrorsNameTheLinkShapeAndFile) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(
      CollisionChecker(RobotModel("r", OneLinkWith(Geometry::Mesh("package://ur_description/base.stl")), {})),
      std::runtime_error, "link 'base': shape 'shell': mesh file 'package://ur_description/base.stl': package:// URIs");
  Geometry flat = Geometry::Mesh(WriteMillimetreCube());
  flat.mesh_scale = Eigen::Vector3d(1, 0, 1);
  TRACEPICK_EXPECT_THROWS_MESSAGE(CollisionChecker(RobotModel("r", OneLinkWith(flat), {})), std::runtime_error,
                                  "scale must be positive and finite");
  const std::string dae = ::testing::TempDir() + "tracepick_base.dae";
  std::ofstream(dae) << "<COLLADA/>";
  TRACEPICK_EXPECT_THROWS_MESSAGE(CollisionChecker(RobotModel("r", OneLinkWith(Geometry::Mesh(dae)), {})),
                                  std::runtime_error, "unknown mesh format");
}

}  // namespace
}  // namespace tracepick::motion
