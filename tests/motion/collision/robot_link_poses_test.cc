#include "tracepick/systems/motion/collision/robot_link_poses.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "collision_test_util.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/motion/kinematics/kinematic_chain.h"

namespace tracepick::motion {
namespace {

using test::Q;
using test::Ur10Model;

TEST(RobotLinkPosesTest, PositionsAreTheMovableJointsWithoutMimics) {
  const RobotLinkPoses poses(Ur10Model());
  EXPECT_EQ(poses.model_name(), "ur10_modular_gripper");
  const std::vector<std::string> expected{"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint",
                                          "wrist_2_joint",      "wrist_3_joint",       "finger_left_joint"};
  EXPECT_EQ(poses.position_names(), expected);
  EXPECT_EQ(poses.num_positions(), 7);
  EXPECT_EQ(poses.num_links(), Ur10Model().num_links());
  EXPECT_DOUBLE_EQ(poses.lower_limits()[6], 0.0);
  EXPECT_DOUBLE_EQ(poses.upper_limits()[6], 0.02);
  EXPECT_DOUBLE_EQ(poses.upper_limits()[0], 2 * M_PI);
}

TEST(RobotLinkPosesTest, MatchesTheSerialChainOnEveryArmFrame) {
  const RobotLinkPoses poses(Ur10Model());
  std::mt19937_64 rng(3);
  for (const char* frame : {"shoulder_link", "forearm_link", "wrist_3_link", "tool0", "tcp", "tcp_s", "tcp_c"}) {
    const KinematicChain chain(Ur10Model(), "base_link", frame);
    for (int k = 0; k < 50; ++k) {
      const Eigen::VectorXd q = test::RandomConfiguration(poses, &rng);
      const Eigen::Isometry3d expected = chain.CalcPose(q.head(chain.num_joints()));
      const Eigen::Isometry3d actual = poses.CalcPose(q, frame);
      EXPECT_LT((expected.matrix() - actual.matrix()).cwiseAbs().maxCoeff(), 1e-12) << frame;
    }
  }
}

TEST(RobotLinkPosesTest, RootIsIdentityAndFingersFollowTheMimic) {
  const RobotLinkPoses poses(Ur10Model());
  const auto X = poses.CalcPoses(Q(0.3, -1.0, 1.2, -0.4, 0.8, 2.0, 0.015));
  EXPECT_TRUE(X[poses.GetLinkIndex("base_link")].isApprox(Eigen::Isometry3d::Identity()));
  // Each finger sits 15 mm out from the jaw axis along tool0 +-y.
  const Eigen::Isometry3d& X_body = X[poses.GetLinkIndex("gripper_body")];
  const Eigen::Vector3d left = X_body.inverse() * X[poses.GetLinkIndex("finger_left_link")].translation();
  const Eigen::Vector3d right = X_body.inverse() * X[poses.GetLinkIndex("finger_right_link")].translation();
  EXPECT_TRUE(left.isApprox(Eigen::Vector3d(0, 0.015, 0.09), 1e-12)) << left.transpose();
  EXPECT_TRUE(right.isApprox(Eigen::Vector3d(0, -0.015, 0.09), 1e-12)) << right.transpose();

  const Eigen::VectorXd all = poses.CalcAllJointPositions(Q(1, 2, 3, 4, 5, 6, 0.012));
  ASSERT_EQ(all.size(), 8);
  EXPECT_DOUBLE_EQ(all[6], 0.012);  // finger_left_joint
  EXPECT_DOUBLE_EQ(all[7], 0.012);  // finger_right_joint mimics it
}

TEST(RobotLinkPosesTest, MimicMultiplierAndOffsetAreApplied) {
  // base -> a (prismatic x) and base -> b (prismatic x, mimic of a with q_b = -2 q_a + 0.1).
  std::vector<RobotLink> links(3);
  links[0].name = "base";
  links[1].name = "a";
  links[2].name = "b";
  RobotJoint ja;
  ja.name = "ja";
  ja.type = JointType::kPrismatic;
  ja.parent_link = "base";
  ja.child_link = "a";
  ja.axis = Eigen::Vector3d::UnitX();
  ja.lower = -1;
  ja.upper = 1;
  RobotJoint jb = ja;
  jb.name = "jb";
  jb.child_link = "b";
  jb.mimic = JointMimic{"ja", -2.0, 0.1};
  const RobotModel model("mimic", links, {ja, jb});
  const RobotLinkPoses poses(model);
  ASSERT_EQ(poses.num_positions(), 1);
  const auto X = poses.CalcPoses(Eigen::VectorXd::Constant(1, 0.3));
  EXPECT_NEAR(X[1].translation().x(), 0.3, 1e-15);
  EXPECT_NEAR(X[2].translation().x(), -0.5, 1e-15);
}

TEST(RobotLinkPosesTest, ReusedOutputIsNotReallocated) {
  const RobotLinkPoses poses(Ur10Model());
  std::vector<Eigen::Isometry3d> X(poses.num_links());
  const Eigen::Isometry3d* data = X.data();
  poses.CalcPoses(test::PickPose(), &X);
  poses.CalcPoses(test::Upright(), &X);
  EXPECT_EQ(X.data(), data);
}

TEST(RobotLinkPosesTest, RejectsBadPositions) {
  const RobotLinkPoses poses(Ur10Model());
  TRACEPICK_EXPECT_THROWS_MESSAGE(poses.CalcPoses(Eigen::VectorXd::Zero(6)), std::logic_error,
                                  "q has 6 entries, expected 7 (shoulder_pan_joint");
  Eigen::VectorXd q = test::PickPose();
  q[2] = std::numeric_limits<double>::quiet_NaN();
  TRACEPICK_EXPECT_THROWS_MESSAGE(poses.CalcPoses(q), std::logic_error, "q[2] (elbow_joint) is not finite");
  TRACEPICK_EXPECT_THROWS_MESSAGE(poses.GetLinkIndex("gripper"), std::logic_error, "no link 'gripper'");
}

}  // namespace
}  // namespace tracepick::motion
