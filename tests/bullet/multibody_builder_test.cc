#include "tracepick/plants/bullet/multibody_builder.h"

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "tracepick/plants/bullet/cell_world.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"
#include "tracepick/systems/motion/kinematics/ur_kinematics.h"

namespace tracepick::bullet {
namespace {

std::string Ur10Path() { return motion::FindModelFile("ur10/ur10.urdf"); }

// A one-joint URDF whose moving link has the given inertial and collision text.
std::string OneJointUrdf(const std::string& child_body) {
  return R"(<?xml version="1.0"?>
<robot name="probe">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="10"/></joint>
  <link name="arm">)" + child_body + R"(</link>
</robot>)";
}

std::string WriteTemp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("tracepick_bullet_" + name);
  std::ofstream(path) << text;
  return path.string();
}

TEST(MultiBodyBuilderTest, BulletForwardKinematicsMatchesTheUrdfAndDhModel) {
  CellWorld world;
  const motion::RobotModel& model = world.robot_model();
  const motion::UrKinematics kinematics;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int trial = 0; trial < 50; ++trial) {
    plants::ArmVector q;
    for (int i = 0; i < 6; ++i) q[i] = angle(rng);
    world.SetArmPositions(q);
    for (const char* frame : {"tool0", "tcp", "tcp_s", "tcp_c"}) {
      const Eigen::Isometry3d expected = kinematics.CalcFlangePose(q) * model.CalcFixedPose("tool0", frame);
      const Eigen::Isometry3d actual = world.CalcFramePose(frame);
      EXPECT_LT((actual.translation() - expected.translation()).norm(), 1e-9) << frame << " trial " << trial;
      EXPECT_LT((actual.linear() - expected.linear()).norm(), 1e-9) << frame << " trial " << trial;
    }
  }
  // Jaw: each finger moves q along its axis, so the opening is 2 q.
  world.SetJawWidth(0.03);
  EXPECT_NEAR(world.gripper_state().jaw_width_m, 0.03, 1e-12);
  const Eigen::Isometry3d X_WL = world.CalcFramePose("finger_left_link"), X_WR = world.CalcFramePose("finger_right_link");
  EXPECT_NEAR((X_WL.translation() - X_WR.translation()).norm(), 0.03, 1e-9);
}

TEST(MultiBodyBuilderTest, MergesFixedLinksAndReadsLimitsFromTheUrdf) {
  const motion::RobotModel model = motion::RobotModel::FromUrdfFile(Ur10Path());
  const MultiBodyModel mb = BuildMultiBody(model, "URDF 'ur10.urdf'");
  // 6 arm joints + 2 fingers; tool0, the gripper body, pad and camera ride on wrist_3.
  ASSERT_EQ(mb.body->getNumLinks(), 8);
  EXPECT_EQ(mb.frames.at("tcp_s").bullet_link, mb.frames.at("wrist_3_link").bullet_link);
  const MultiBodyJoint& shoulder = mb.joints[mb.JointIndex("shoulder_pan_joint")];
  EXPECT_DOUBLE_EQ(shoulder.velocity_limit, 120.0 * M_PI / 180.0);
  EXPECT_DOUBLE_EQ(shoulder.effort_limit, 330.0);
  const MultiBodyJoint& finger = mb.joints[mb.JointIndex("finger_left_joint")];
  EXPECT_EQ(finger.type, motion::JointType::kPrismatic);
  EXPECT_DOUBLE_EQ(finger.upper, 0.02);
  ASSERT_TRUE(mb.joints[mb.JointIndex("finger_right_joint")].mimic.has_value());
  // Merged mass: the whole robot's mass is in the multibody.
  double mass = mb.body->getBaseMass();
  for (int i = 0; i < mb.body->getNumLinks(); ++i) mass += mb.body->getLinkMass(i);
  EXPECT_NEAR(mass, model.CalcTotalMass(), 1e-9);
  TRACEPICK_EXPECT_THROWS_MESSAGE(mb.JointIndex("elbow"), std::logic_error, "no movable joint named 'elbow'");
}

// The pad link's compound (merged into wrist 3) across the pad's axis: its extent along K's axes.
double CompoundWidth(const MultiBodyModel& mb, int bullet_link) {
  btVector3 lo, hi;
  mb.link_shapes[bullet_link + 1]->getAabb(btTransform::getIdentity(), lo, hi);
  return (hi - lo).length();
}

TEST(MultiBodyBuilderTest, TheVacuumCupsAreMountedOneAtATime) {
  const motion::RobotModel model = motion::RobotModel::FromUrdfFile(Ur10Path());
  MultiBodyModel mb = BuildMultiBody(model, "URDF 'ur10.urdf'");
  const int link = mb.frames.at("vacuum_pad_link").bullet_link;
  const int cups = static_cast<int>(mb.pad_shapes[static_cast<int>(plants::PadSize::kLarge)][link + 1].size());
  EXPECT_EQ(cups, 1);  // pad_L
  EXPECT_EQ(mb.pad_shapes[static_cast<int>(plants::PadSize::kMedium)][link + 1].size(), 2u);  // cup, fitting
  EXPECT_EQ(mb.pad_shapes[static_cast<int>(plants::PadSize::kSmall)][link + 1].size(), 2u);
  ASSERT_TRUE(mb.mounted_pad.has_value());
  EXPECT_EQ(*mb.mounted_pad, plants::PadSize::kLarge);  // as built
  btCompoundShape& compound = *mb.link_shapes[link + 1];
  const int fixed = static_cast<int>(mb.fixed_shapes[link + 1].size());
  EXPECT_EQ(compound.getNumChildShapes(), fixed + 1);
  const double with_large = CompoundWidth(mb, link);

  EXPECT_TRUE(mb.MountPad(plants::PadSize::kSmall));
  EXPECT_FALSE(mb.MountPad(plants::PadSize::kSmall));  // already on
  EXPECT_EQ(compound.getNumChildShapes(), fixed + 2);
  // The 30 mm cup is off: the compound's box does not grow, and the cup's shape is gone from it.
  EXPECT_LE(CompoundWidth(mb, link), with_large + 1e-12);
  const btCollisionShape* large_cup = mb.pad_shapes[static_cast<int>(plants::PadSize::kLarge)][link + 1][0].shape;
  for (int i = 0; i < compound.getNumChildShapes(); ++i) EXPECT_NE(compound.getChildShape(i), large_cup);
  // Back to L: the same children in the same order as built (worlds restored from a state agree).
  EXPECT_TRUE(mb.MountPad(plants::PadSize::kLarge));
  const MultiBodyModel fresh = BuildMultiBody(model, "URDF 'ur10.urdf'");
  ASSERT_EQ(compound.getNumChildShapes(), fresh.link_shapes[link + 1]->getNumChildShapes());
  for (int i = 0; i < compound.getNumChildShapes(); ++i) {
    EXPECT_EQ(compound.getChildShape(i)->getShapeType(), fresh.link_shapes[link + 1]->getChildShape(i)->getShapeType());
    EXPECT_LT((compound.getChildTransform(i).getOrigin() - fresh.link_shapes[link + 1]->getChildTransform(i).getOrigin()).length(),
              1e-15);
  }
  EXPECT_NEAR(CompoundWidth(mb, link), with_large, 1e-12);

  // A robot without cups has nothing to mount.
  MultiBodyModel plain = BuildMultiBody(motion::RobotModel::FromUrdfFile(WriteTemp("probe_nocups.urdf", OneJointUrdf(
                                            R"(<inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision name="pad_like"><geometry><box size="0.1 0.1 0.1"/></geometry></collision>)"))),
                                        "URDF 'probe.urdf'");
  EXPECT_FALSE(plain.mounted_pad.has_value());
  EXPECT_FALSE(plain.MountPad(plants::PadSize::kSmall));
  EXPECT_EQ(plain.link_shapes[1]->getNumChildShapes(), 1);
}

TEST(MultiBodyBuilderTest, MeshCollisionBecomesAConvexHullAndAMissingMeshIsNamed) {
  const std::string stl = WriteTemp("cube.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const std::string inertial =
      R"(<inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>)";
  const motion::RobotModel ok = motion::RobotModel::FromUrdfString(
      OneJointUrdf(inertial + "<collision><geometry><mesh filename=\"" + stl + "\" scale=\"0.1 0.1 0.1\"/></geometry></collision>"),
      "probe.urdf");
  const MultiBodyModel mb = BuildMultiBody(ok, "URDF 'probe.urdf'");
  ASSERT_TRUE(mb.link_shapes[1]);
  EXPECT_EQ(mb.link_shapes[1]->getNumChildShapes(), 1);
  EXPECT_NEAR(mb.link_shapes[1]->getChildShape(0)->getMargin(), kMeshHullMargin, 1e-12);

  const motion::RobotModel missing = motion::RobotModel::FromUrdfString(
      OneJointUrdf(inertial + R"(<collision name="shell"><geometry><mesh filename="/nonexistent/arm.stl"/></geometry></collision>)"),
      "probe.urdf");
  TRACEPICK_EXPECT_THROWS_MESSAGE(BuildMultiBody(missing, "URDF 'probe.urdf'"), std::runtime_error,
                                  "URDF 'probe.urdf': link 'arm': collision 0 ('shell'): mesh file '/nonexistent/arm.stl' does not exist");
}

TEST(MultiBodyBuilderTest, BadInertiaAndMalformedFilesAreNamed) {
  // A moving link without mass, and one whose inertia is zero.
  const motion::RobotModel massless = motion::RobotModel::FromUrdfString(OneJointUrdf(""), "probe.urdf");
  TRACEPICK_EXPECT_THROWS_MESSAGE(BuildMultiBody(massless, "URDF 'probe.urdf'"), std::runtime_error,
                                  "link 'arm' (on movable joint 'j1'): has no mass");
  const motion::RobotModel flat = motion::RobotModel::FromUrdfString(
      OneJointUrdf(R"(<inertial><mass value="1"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>)"),
      "probe.urdf");
  TRACEPICK_EXPECT_THROWS_MESSAGE(BuildMultiBody(flat, "URDF 'probe.urdf'"), std::runtime_error, "bad inertia");
  // The URDF front end (shared with systems/motion) names file, link and problem.
  const std::string bad_inertia = WriteTemp(
      "bad_inertia.urdf",
      OneJointUrdf(R"(<inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="5"/></inertial>)"));
  CellConfig config;
  config.urdf_path = bad_inertia;
  TRACEPICK_EXPECT_THROWS_MESSAGE(CellWorld{config}, std::runtime_error, "link 'arm': inertia is not physically valid");
  config.urdf_path = WriteTemp("malformed.urdf", "<robot name='x'><link name='a'></robot>");
  TRACEPICK_EXPECT_THROWS_MESSAGE(CellWorld{config}, std::runtime_error, "malformed.urdf");
  // A valid robot that is not an arm with a jaw.
  config.urdf_path = WriteTemp(
      "one_joint.urdf",
      OneJointUrdf(R"(<inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>)"));
  TRACEPICK_EXPECT_THROWS_MESSAGE(CellWorld{config}, std::runtime_error, "has 1 arm joints; the plant needs 6");
}

}  // namespace
}  // namespace tracepick::bullet
