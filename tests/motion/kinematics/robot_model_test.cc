#include "tracepick/systems/motion/kinematics/robot_model.h"

#include <algorithm>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "kinematics_test_util.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"

namespace tracepick::motion {
namespace {

using test::Ur10Model;

constexpr double kPi = M_PI;

TEST(RobotModelTest, Ur10HasTheArmAndTheGripper) {
  const RobotModel& model = Ur10Model();
  EXPECT_EQ(model.name(), "ur10_modular_gripper");
  EXPECT_EQ(model.num_links(), 17);
  EXPECT_EQ(model.num_joints(), 16);
  EXPECT_EQ(model.num_movable_joints(), 8);
  EXPECT_EQ(model.root_link().name, "base_link");
  const std::vector<std::string> movable = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                            "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint",
                                            "finger_left_joint",  "finger_right_joint"};
  EXPECT_EQ(model.GetMovableJointNames(), movable);
  for (const char* frame : {"flange", "tool0", "tcp", "tcp_s", "tcp_c", "gripper_body", "vacuum_pad_link",
                            "camera_mount_link"}) {
    EXPECT_TRUE(model.HasLink(frame)) << frame;
  }
}

TEST(RobotModelTest, Ur10ArmJointLimits) {
  const RobotModel& model = Ur10Model();
  const double velocity[6] = {2 * kPi / 3, 2 * kPi / 3, kPi, kPi, kPi, kPi};  // 120, 120, 180... deg/s
  const double effort[6] = {330, 330, 150, 56, 56, 56};
  const char* names[6] = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                          "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  for (int i = 0; i < 6; ++i) {
    const RobotJoint& joint = model.GetJoint(names[i]);
    EXPECT_EQ(joint.type, JointType::kRevolute) << names[i];
    EXPECT_DOUBLE_EQ(joint.lower, -2 * kPi) << names[i];
    EXPECT_DOUBLE_EQ(joint.upper, 2 * kPi) << names[i];
    EXPECT_NEAR(joint.velocity_limit, velocity[i], 1e-15) << names[i];
    EXPECT_DOUBLE_EQ(joint.effort_limit, effort[i]) << names[i];
    EXPECT_TRUE(joint.axis.isApprox(Eigen::Vector3d::UnitZ())) << names[i];
  }
}

TEST(RobotModelTest, Ur10MassesAndInertias) {
  const RobotModel& model = Ur10Model();
  // ur_description config/ur10/physical_parameters.yaml.
  EXPECT_DOUBLE_EQ(model.GetLink("base_link").mass, 4.0);
  EXPECT_DOUBLE_EQ(model.GetLink("shoulder_link").mass, 7.778);
  EXPECT_DOUBLE_EQ(model.GetLink("upper_arm_link").mass, 12.93);
  EXPECT_DOUBLE_EQ(model.GetLink("forearm_link").mass, 3.87);
  EXPECT_DOUBLE_EQ(model.GetLink("wrist_1_link").mass, 1.96);
  EXPECT_DOUBLE_EQ(model.GetLink("wrist_2_link").mass, 1.96);
  EXPECT_DOUBLE_EQ(model.GetLink("wrist_3_link").mass, 0.202);
  EXPECT_NEAR(model.CalcTotalMass(), 32.7 + 1.172, 1e-12);
  for (const char* frame : {"flange", "tool0", "tcp", "tcp_s", "tcp_c"}) {
    EXPECT_TRUE(model.GetLink(frame).is_massless()) << frame;
    EXPECT_TRUE(model.GetLink(frame).collisions.empty()) << frame;
  }
  // Upper arm: a cylinder along x (its small moment about the tube axis), CoM mid-tube.
  const RobotLink& upper_arm = model.GetLink("upper_arm_link");
  EXPECT_TRUE(upper_arm.p_LLcm.isApprox(Eigen::Vector3d(-0.306, 0, 0.220941)));
  EXPECT_LT(upper_arm.I_Lcm_L(0, 0), upper_arm.I_Lcm_L(1, 1));
  EXPECT_DOUBLE_EQ(upper_arm.I_Lcm_L(1, 1), upper_arm.I_Lcm_L(2, 2));
}

TEST(RobotModelTest, EveryBodyHasCollisionPrimitives) {
  const RobotModel& model = Ur10Model();
  for (const RobotLink& link : model.links()) {
    if (link.is_massless()) continue;
    ASSERT_FALSE(link.collisions.empty()) << link.name;
    for (const Shape& shape : link.collisions) EXPECT_NE(shape.geometry.type, GeometryType::kMesh) << link.name;
  }
  // The three interchangeable cups (thesis 4.2.1), each named for plants::PadOfCollision; every
  // lip ends at tcp_s, 70 mm from the pad link's origin.
  const std::vector<Shape>& pad_shapes = model.GetLink("vacuum_pad_link").collisions;
  ASSERT_EQ(pad_shapes.size(), 6u);  // tube + L cup + M cup and fitting + S cup and fitting
  const struct {
    const char* name;
    double radius;
  } cups[] = {{"pad_L", 0.015}, {"pad_M", 0.005}, {"pad_S", 0.003}};  // 30, 10, 6 mm
  for (const auto& cup : cups) {
    const auto it = std::find_if(pad_shapes.begin(), pad_shapes.end(), [&](const Shape& s) { return s.name == cup.name; });
    ASSERT_NE(it, pad_shapes.end()) << cup.name;
    EXPECT_EQ(it->geometry.type, GeometryType::kCylinder);
    EXPECT_DOUBLE_EQ(it->geometry.radius, cup.radius) << cup.name;
    EXPECT_NEAR(it->X_LG.translation().z() + 0.5 * it->geometry.length, 0.070, 1e-12) << cup.name;
  }
  const Shape& camera = model.GetLink("camera_mount_link").collisions.at(1);
  EXPECT_EQ(camera.geometry.type, GeometryType::kBox);
  EXPECT_TRUE(camera.geometry.box_size.isApprox(Eigen::Vector3d(0.025, 0.09, 0.025)));
}

TEST(RobotModelTest, FingersArePrismaticAndCoupled) {
  const RobotModel& model = Ur10Model();
  const RobotJoint& left = model.GetJoint("finger_left_joint");
  const RobotJoint& right = model.GetJoint("finger_right_joint");
  EXPECT_EQ(left.type, JointType::kPrismatic);
  EXPECT_DOUBLE_EQ(left.lower, 0.0);
  EXPECT_DOUBLE_EQ(left.upper, 0.02);
  EXPECT_FALSE(left.mimic.has_value());
  ASSERT_TRUE(right.mimic.has_value());
  EXPECT_EQ(right.mimic->joint, "finger_left_joint");
  EXPECT_DOUBLE_EQ(right.mimic->multiplier, 1.0);
  EXPECT_DOUBLE_EQ(right.mimic->offset, 0.0);
  // They move apart: the jaw gap is 2 q.
  EXPECT_TRUE(left.axis.isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(right.axis.isApprox(-Eigen::Vector3d::UnitY()));
  const Eigen::Vector3d gap = left.CalcJointMotion(0.02).translation() - right.CalcJointMotion(0.02).translation();
  EXPECT_NEAR(gap.norm(), 0.04, 1e-15);
}

TEST(RobotModelTest, ToolFramesRelativeToTool0) {
  const RobotModel& model = Ur10Model();
  const Eigen::Isometry3d X_Et = model.CalcFixedPose("tool0", "tcp");
  const Eigen::Isometry3d X_Es = model.CalcFixedPose("tool0", "tcp_s");
  const Eigen::Isometry3d X_Ec = model.CalcFixedPose("tool0", "tcp_c");
  EXPECT_TRUE(X_Et.translation().isApprox(Eigen::Vector3d(0, 0, 0.15)));
  EXPECT_TRUE(X_Et.linear().isIdentity(1e-15));
  EXPECT_TRUE(X_Es.translation().isApprox(Eigen::Vector3d(0.045, 0, 0.16)));
  EXPECT_TRUE(X_Es.linear().isIdentity(1e-15));
  EXPECT_TRUE(X_Ec.translation().isApprox(Eigen::Vector3d(-0.0875, 0, 0.07)));
  // OpenCV optical frame: z forward (tool0 z), x right (-tool0 y), y down (tool0 x).
  EXPECT_TRUE(X_Ec.linear().col(2).isApprox(Eigen::Vector3d::UnitZ(), 1e-15));
  EXPECT_TRUE(X_Ec.linear().col(0).isApprox(-Eigen::Vector3d::UnitY(), 1e-15));
  EXPECT_TRUE(X_Ec.linear().col(1).isApprox(Eigen::Vector3d::UnitX(), 1e-15));
  // tool0 is the wrist_3_link frame; flange has x out of the flange (ROS-Industrial).
  EXPECT_TRUE(model.CalcFixedPose("wrist_3_link", "tool0").isApprox(Eigen::Isometry3d::Identity(), 1e-15));
  EXPECT_TRUE(model.CalcFixedPose("wrist_3_link", "flange").linear().col(0).isApprox(Eigen::Vector3d::UnitZ(), 1e-15));
}

TEST(RobotModelTest, TreeQueries) {
  const RobotModel& model = Ur10Model();
  EXPECT_EQ(model.GetParentJoint("base_link"), nullptr);
  ASSERT_NE(model.GetParentJoint("tcp_s"), nullptr);
  EXPECT_EQ(model.GetParentJoint("tcp_s")->parent_link, "vacuum_pad_link");
  const std::vector<std::string> children = {"finger_left_link", "finger_right_link", "tcp", "vacuum_pad_link",
                                             "camera_mount_link"};
  EXPECT_EQ(model.GetChildLinkNames("gripper_body"), children);
  EXPECT_TRUE(model.IsAncestor("base_link", "tcp_c"));
  EXPECT_TRUE(model.IsAncestor("tcp", "tcp"));
  EXPECT_FALSE(model.IsAncestor("tcp", "tcp_s"));
  EXPECT_FALSE(model.IsAncestor("tool0", "base_link"));
  EXPECT_EQ(model.GetJointPath("base_link", "tool0").size(), 8u);
  EXPECT_TRUE(model.GetJointPath("tcp", "tcp").empty());
  TRACEPICK_EXPECT_THROWS_MESSAGE(model.GetJointPath("tcp", "tcp_s"), std::logic_error,
                                  "link 'tcp' is not an ancestor of 'tcp_s'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(model.GetLink("tcp_x"), std::logic_error, "has no link or frame 'tcp_x'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(model.GetJoint("elbow"), std::logic_error, "has no joint 'elbow'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(model.CalcFixedPose("wrist_2_link", "tcp"), std::logic_error,
                                  "depends on revolute joint 'wrist_3_joint'");
}

TEST(RobotModelTest, BuildsFromPlainTypes) {
  RobotLink base;
  base.name = "base";
  RobotLink arm;
  arm.name = "arm";
  arm.mass = 2.0;
  arm.I_Lcm_L = Eigen::Vector3d(0.1, 0.1, 0.05).asDiagonal();
  arm.collisions.push_back(Shape{"c", Eigen::Isometry3d::Identity(), Geometry::Sphere(0.1)});
  RobotJoint joint;
  joint.name = "j";
  joint.type = JointType::kContinuous;
  joint.parent_link = "base";
  joint.child_link = "arm";
  joint.axis = Eigen::Vector3d(0, 0, 2);  // normalised by the model
  const RobotModel model("two", {base, arm}, {joint});
  EXPECT_EQ(model.num_links(), 2);
  EXPECT_TRUE(model.GetJoint("j").axis.isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(std::isinf(model.GetJoint("j").lower));

  arm.mass = -1.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(RobotModel("two", {base, arm}, {joint}), std::runtime_error,
                                  "robot model 'two': link 'arm': mass must be finite and >= 0, got -1 kg");
  TRACEPICK_EXPECT_THROWS_MESSAGE(RobotModel("none", {}, {}), std::runtime_error, "robot model 'none': has no links");
}

TEST(RobotModelTest, MeshPathsResolveAgainstTheUrdfFolder) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tracepick_robot_model_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "meshes.urdf").string();
  std::ofstream(path) << R"(<robot name="m"><link name="a">
      <collision><geometry><mesh filename="meshes/a.stl" scale="0.001 0.001 0.001"/></geometry></collision>
      <visual><geometry><mesh filename="package://ur10/b.dae"/></geometry></visual>
      <visual><geometry><mesh filename="file:///abs/c.stl"/></geometry></visual></link></robot>)";
  const RobotModel model = RobotModel::FromUrdfFile(path);
  const RobotLink& link = model.GetLink("a");
  EXPECT_EQ(link.collisions.at(0).geometry.mesh_filename, "meshes/a.stl");
  EXPECT_EQ(link.collisions.at(0).geometry.mesh_path, (dir / "meshes/a.stl").string());
  EXPECT_TRUE(link.collisions.at(0).geometry.mesh_scale.isApprox(Eigen::Vector3d::Constant(0.001)));
  EXPECT_EQ(link.visuals.at(0).geometry.mesh_path, "package://ur10/b.dae");
  EXPECT_EQ(link.visuals.at(1).geometry.mesh_path, "/abs/c.stl");
  std::filesystem::remove_all(dir);
}

TEST(ModelsDirectoryTest, FindsTheModelsAndHonoursTheEnvironment) {
  const std::string dir = ModelsDirectory();
  EXPECT_TRUE(std::filesystem::is_regular_file(dir + "/ur10/ur10.urdf")) << dir;
  EXPECT_EQ(FindModelFile("ur10/ur10.urdf"), dir + "/ur10/ur10.urdf");
  TRACEPICK_EXPECT_THROWS_MESSAGE(FindModelFile("ur10/nothing.urdf"), std::runtime_error,
                                  "model file '" + dir + "/ur10/nothing.urdf' does not exist");

  const char* original = std::getenv("TRACEPICK_MODELS_DIR");
  const std::optional<std::string> saved = original ? std::optional<std::string>(original) : std::nullopt;
  const std::string temp = std::filesystem::temp_directory_path().string();
  ASSERT_EQ(setenv("TRACEPICK_MODELS_DIR", temp.c_str(), 1), 0);
  EXPECT_EQ(ModelsDirectory(), temp);
  ASSERT_EQ(setenv("TRACEPICK_MODELS_DIR", "/no/such/models", 1), 0);
  TRACEPICK_EXPECT_THROWS_MESSAGE(ModelsDirectory(), std::runtime_error,
                                  "TRACEPICK_MODELS_DIR='/no/such/models' is not an existing directory");
  if (saved) {
    setenv("TRACEPICK_MODELS_DIR", saved->c_str(), 1);
  } else {
    unsetenv("TRACEPICK_MODELS_DIR");
  }
  EXPECT_EQ(ModelsDirectory(), dir);
}

}  // namespace
}  // namespace tracepick::motion
