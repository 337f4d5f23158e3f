// cell.yaml's `cell:` section (table, bin) as the motion planner's collision model: parsed onto
// bullet::CellConfig, strict keys, and a bin placed elsewhere moves what the checker refuses.

#include <gtest/gtest.h>

#include <sstream>

#include "tracepick/diagrams/pick_setup.h"
#include "tracepick/plants/hardware/cell_config_yaml.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/motion/kinematics/kinematic_chain.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"

namespace tracepick::hardware {
namespace {

TEST(CellGeometryTest, WithoutTheSectionTheSimulatedCellsLayoutStays) {
  const CellHardwareConfig c = ParseCellConfig("robot: {host: a}", "cell.yaml");
  EXPECT_FALSE(c.has_geometry);
  const bullet::CellConfig d;
  EXPECT_EQ(c.geometry.bin.X_RB.matrix(), d.bin.X_RB.matrix());
  EXPECT_EQ(c.geometry.bin.inner_size, d.bin.inner_size);
  EXPECT_EQ(c.geometry.table.size, d.table.size);
}

TEST(CellGeometryTest, ParsesTableAndBin) {
  const CellHardwareConfig c = ParseCellConfig(
      "robot: {host: a}\n"
      "cell:\n"
      "  table: {size: [1.5, 1.2, 0.04], centre_xy: [0.2, -0.1]}\n"
      "  bin: {inner_size: [0.5, 0.3, 0.15], wall_thickness: 0.02, position: [0.1, 0.8, 0.02], rpy: [0, 0, 1.5707963267948966]}\n",
      "cell.yaml");
  EXPECT_TRUE(c.has_geometry);
  EXPECT_EQ(c.geometry.table.size, Eigen::Vector3d(1.5, 1.2, 0.04));
  EXPECT_EQ(c.geometry.table.centre_xy, Eigen::Vector2d(0.2, -0.1));
  EXPECT_EQ(c.geometry.bin.inner_size, Eigen::Vector3d(0.5, 0.3, 0.15));
  EXPECT_DOUBLE_EQ(c.geometry.bin.wall_thickness, 0.02);
  EXPECT_LT((c.geometry.bin.X_RB.translation() - Eigen::Vector3d(0.1, 0.8, 0.02)).norm(), 1e-15);
  // Yaw 90 deg: the bin's x axis along R's y.
  EXPECT_LT((c.geometry.bin.X_RB.rotation() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-12);
}

TEST(CellGeometryTest, MistakesNameTheFileAndKey) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseCellConfig("robot: {host: a}\ncell: {bin: {size: [1, 1, 1]}}", "cell.yaml"),
                                  std::invalid_argument, "cell.yaml: cell.bin.size: unknown key");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseCellConfig("robot: {host: a}\ncell: {tabel: {}}", "cell.yaml"), std::invalid_argument,
                                  "cell.yaml: cell.tabel: unknown key");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseCellConfig("robot: {host: a}\ncell: {bin: {position: [1, 1]}}", "cell.yaml"),
                                  std::invalid_argument, "cell.bin.position: expected 3 numbers, got 2");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseCellConfig("robot: {host: a}\ncell: {bin: {wall_thickness: 0}}", "cell.yaml"),
                                  std::invalid_argument, "cell.bin.wall_thickness: 0.000000 must be > 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseCellConfig("robot: {host: a}\ncell: {table: {centre_xy: [1, 2, 3]}}", "cell.yaml"),
                                  std::invalid_argument, "cell.table.centre_xy: expected 2 numbers, got 3");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseCellConfig("robot: {host: a}\ncell: {bin: {inner_size: [0.5, -1, 0.2]}}", "cell.yaml"),
                                  std::invalid_argument, "cell.bin.inner_size[1]");
}

TEST(CellGeometryTest, ABinPlacedElsewhereMakesTheCheckerRefuseAConfigurationInsideIt) {
  const motion::RobotModel model = motion::RobotModel::FromUrdfFile(motion::FindModelFile("ur10/ur10.urdf"));
  const motion::KinematicChain tcp(model, "base_link", "tcp");
  // The simulated cell's home pose: free in the default cell.
  const Eigen::VectorXd q6 = bullet::CellConfig{}.initial_q;
  Eigen::VectorXd q(7);  // the checker's model has the finger joint too
  q << q6, 0.02;
  motion::CollisionChecker default_checker = diagrams::MakeCellChecker(model, bullet::CellConfig{}, 0.0);
  ASSERT_FALSE(default_checker.IsInCollision(q));
  // A bin whose +x wall (5 cm thick) passes through the tool at that pose.
  const Eigen::Vector3d p = tcp.CalcPose(q6).translation();
  const Eigen::Vector3d bin = p - Eigen::Vector3d(0.3 + 0.025, 0.0, 0.1);
  std::ostringstream yaml;
  yaml << "robot: {host: a}\ncell:\n  bin: {inner_size: [0.6, 0.4, 0.2], wall_thickness: 0.05, position: [" << bin.x() << ", "
       << bin.y() << ", " << bin.z() << "]}\n";
  const CellHardwareConfig c = ParseCellConfig(yaml.str(), "cell.yaml");
  motion::CollisionChecker checker = diagrams::MakeCellChecker(model, c.geometry, 0.0);
  EXPECT_TRUE(checker.IsInCollision(q));
  const motion::CollisionResult result = checker.CheckConfiguration(q);
  EXPECT_TRUE(result.Involves("bin")) << result.ToString();
}

TEST(CellHomeTest, RobotHomeAndMovejSpeedAreReadAndChecked) {
  const CellHardwareConfig none = ParseCellConfig("robot: {host: a}", "cell.yaml");
  EXPECT_FALSE(none.home_q.has_value());
  EXPECT_DOUBLE_EQ(none.movej_speed, 0.25);
  const CellHardwareConfig c =
      ParseCellConfig("robot: {host: a, joint_limits: ur10_default, home: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0], movej_speed: 0.1}", "cell.yaml");
  ASSERT_TRUE(c.home_q.has_value());
  EXPECT_DOUBLE_EQ((*c.home_q)[1], -1.5708);
  EXPECT_DOUBLE_EQ(c.movej_speed, 0.1);
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseCellConfig("robot: {host: a, home: [0, 1, 2]}", "cell.yaml"), std::invalid_argument,
                                  "cell.yaml: robot.home: expected 6 joint positions in rad, got 3");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseCellConfig("robot: {host: a, home: {q: 1}}", "cell.yaml"), std::invalid_argument,
                                  "cell.yaml: robot.home: expected 6 joint positions in rad");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseCellConfig("robot: {host: a, joint_limits: ur10_default, home: [0, 0, 9, 0, 0, 0]}", "cell.yaml"),
                                  std::invalid_argument, "cell.yaml: robot.home: joint 2 = 9.000000 rad is outside the ur10_default limits");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseCellConfig("robot: {host: a, movej_speed: 1.5}", "cell.yaml"), std::invalid_argument,
                                  "cell.yaml: robot.movej_speed: 1.500000 is outside (0, 1]");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseCellConfig("robot: {host: a, double_register_base: 41}", "cell.yaml"),
                                  std::invalid_argument, "double_register_base = 41 is outside [0, 40]");
}

}  // namespace
}  // namespace tracepick::hardware
