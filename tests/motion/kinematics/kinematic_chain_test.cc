#include "tracepick/systems/motion/kinematics/kinematic_chain.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "kinematics_test_util.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/motion/kinematics/joint_limits.h"
#include "tracepick/systems/motion/kinematics/ur_kinematics.h"

namespace tracepick::motion {
namespace {

using test::PositionError;
using test::RandomIn;
using test::RotationError;
using test::Ur10Model;

TEST(KinematicChainTest, ArmChainJointsAndLimits) {
  const KinematicChain chain(Ur10Model(), "base_link", "tcp_s");
  EXPECT_EQ(chain.root(), "base_link");
  EXPECT_EQ(chain.tip(), "tcp_s");
  ASSERT_EQ(chain.num_joints(), 6);
  EXPECT_EQ(chain.joint_names().front(), "shoulder_pan_joint");
  EXPECT_EQ(chain.joint_names().back(), "wrist_3_joint");
  EXPECT_TRUE(chain.lower_limits().isApprox(Eigen::VectorXd::Constant(6, -2 * M_PI)));
  EXPECT_TRUE(chain.upper_limits().isApprox(Eigen::VectorXd::Constant(6, 2 * M_PI)));
  EXPECT_NEAR(chain.velocity_limits()[0], 2 * M_PI / 3, 1e-15);
  EXPECT_NEAR(chain.velocity_limits()[5], M_PI, 1e-15);
  EXPECT_DOUBLE_EQ(chain.effort_limits()[2], 150.0);
  const JointLimits limits = JointLimits::FromChain(chain);
  EXPECT_EQ(limits.size(), 6);
  EXPECT_TRUE(std::isinf(limits.acceleration()[0]));
}

// The URDF was built from the DH table: base_link -> tool0 must be the DH product exactly.
TEST(KinematicChainTest, UrdfForwardKinematicsEqualsDh) {
  const KinematicChain chain(Ur10Model(), "base_link", "tool0");
  const UrKinematics ur(DhParameters::Ur10());
  const JointLimits limits = JointLimits::Ur10Default();
  std::mt19937_64 rng(1);
  double worst_p = 0, worst_r = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Vector6d q = RandomIn(limits, &rng);
    const Eigen::Isometry3d urdf = chain.CalcPose(q);
    const Eigen::Isometry3d dh = ur.CalcFlangePose(q);
    worst_p = std::max(worst_p, PositionError(urdf, dh));
    worst_r = std::max(worst_r, RotationError(urdf, dh));
  }
  EXPECT_LT(worst_p, 1e-9);
  EXPECT_LT(worst_r, 1e-9);
  // The zero pose: arm stretched along -x of the base, tool0 at (a2 + a3, -d4, d1 - d5),
  // pointing along -y of the base (DH frame 6 at q = 0).
  const Eigen::Isometry3d X0 = chain.CalcPose(Vector6d::Zero());
  EXPECT_TRUE(X0.translation().isApprox(Eigen::Vector3d(-1.1843, -0.256141, 0.0116), 1e-12)) << X0.translation().transpose();
  EXPECT_TRUE(X0.linear().col(2).isApprox(-Eigen::Vector3d::UnitY(), 1e-12));
}

TEST(KinematicChainTest, ToolChainsAddTheFixedOffsets) {
  const RobotModel& model = Ur10Model();
  const KinematicChain flange(model, "base_link", "tool0");
  std::mt19937_64 rng(2);
  for (const char* tool : {"tcp", "tcp_s", "tcp_c"}) {
    const KinematicChain chain(model, "base_link", tool);
    const Eigen::Isometry3d X_ET = model.CalcFixedPose("tool0", tool);
    for (int trial = 0; trial < 50; ++trial) {
      const Vector6d q = RandomIn(JointLimits::Ur10Default(), &rng);
      const Eigen::Isometry3d expected = flange.CalcPose(q) * X_ET;
      EXPECT_LT(PositionError(chain.CalcPose(q), expected), 1e-12) << tool;
      EXPECT_LT(RotationError(chain.CalcPose(q), expected), 1e-12) << tool;
    }
  }
}

TEST(KinematicChainTest, PrismaticFingerChain) {
  const KinematicChain chain(Ur10Model(), "gripper_body", "finger_right_link");
  ASSERT_EQ(chain.num_joints(), 1);
  EXPECT_EQ(chain.joint_types()[0], JointType::kPrismatic);
  Eigen::VectorXd q(1);
  q << 0.015;
  EXPECT_TRUE(chain.CalcPose(q).translation().isApprox(Eigen::Vector3d(0, -0.015, 0.09)));
  const Eigen::MatrixXd J = chain.CalcJacobian(q);
  EXPECT_TRUE(J.col(0).isApprox((Eigen::VectorXd(6) << 0, 0, 0, 0, -1, 0).finished()));
  // A chain without movable joints is a constant.
  const KinematicChain fixed(Ur10Model(), "tool0", "tcp_s");
  EXPECT_EQ(fixed.num_joints(), 0);
  EXPECT_TRUE(fixed.CalcPose(Eigen::VectorXd(0)).isApprox(Ur10Model().CalcFixedPose("tool0", "tcp_s")));
}

// Central differences of the pose: angular rows from the rotation, linear from the position.
Eigen::MatrixXd NumericJacobian(const KinematicChain& chain, const Eigen::VectorXd& q) {
  const double h = 1e-6;
  Eigen::MatrixXd J(6, chain.num_joints());
  for (int i = 0; i < chain.num_joints(); ++i) {
    Eigen::VectorXd plus = q, minus = q;
    plus[i] += h;
    minus[i] -= h;
    const Eigen::Isometry3d Xp = chain.CalcPose(plus), Xm = chain.CalcPose(minus);
    const Eigen::AngleAxisd dR(Xp.linear() * Xm.linear().transpose());
    J.col(i) << dR.angle() * dR.axis() / (2 * h), (Xp.translation() - Xm.translation()) / (2 * h);
  }
  return J;
}

TEST(KinematicChainTest, JacobianMatchesFiniteDifferences) {
  const RobotModel& model = Ur10Model();
  const UrKinematics ur;
  std::mt19937_64 rng(3);
  for (const char* tip : {"tool0", "tcp_s", "tcp_c"}) {
    const KinematicChain chain(model, "base_link", tip);
    for (int trial = 0; trial < 100; ++trial) {
      const Vector6d q = RandomIn(JointLimits::Ur10Default(), &rng);
      const Eigen::MatrixXd J = chain.CalcJacobian(q);
      EXPECT_LT((J - NumericJacobian(chain, q)).cwiseAbs().maxCoeff(), 1e-8) << tip;
      if (std::string(tip) == "tool0") {
        EXPECT_LT((J - ur.CalcFlangeJacobian(q)).cwiseAbs().maxCoeff(), 1e-12);
      }
    }
  }
}

TEST(KinematicChainTest, PoseAndJacobianWithoutAllocation) {
  const KinematicChain chain(Ur10Model(), "base_link", "tcp");
  const Vector6d q = (Vector6d() << 0.1, -1.2, 1.4, -1.7, -1.5, 0.3).finished();
  Eigen::Matrix<double, 6, 6> J;
  Eigen::Isometry3d X;
  chain.CalcPoseAndJacobian(q, &X, J);
  EXPECT_TRUE(X.isApprox(chain.CalcPose(q), 1e-15));
  EXPECT_TRUE(J.isApprox(chain.CalcJacobian(q), 1e-15));
}

TEST(KinematicChainTest, RejectsBadFramesAndInputs) {
  const RobotModel& model = Ur10Model();
  TRACEPICK_EXPECT_THROWS_MESSAGE(KinematicChain(model, "tool0", "base_link"), std::logic_error,
                                  "link 'tool0' is not an ancestor of 'base_link'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(KinematicChain(model, "base_link", "tcp_z"), std::logic_error,
                                  "has no link or frame 'tcp_z'");
  const KinematicChain chain(model, "base_link", "tool0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(chain.CalcPose(Eigen::VectorXd::Zero(5)), std::logic_error,
                                  "q has 5 entries, the chain has 6 joints");
  Vector6d q = Vector6d::Zero();
  q[2] = std::nan("");
  TRACEPICK_EXPECT_THROWS_MESSAGE(chain.CalcPose(q), std::logic_error, "q[2] (elbow_joint) is not finite");
  Eigen::MatrixXd J(6, 5);
  Eigen::Isometry3d X;
  TRACEPICK_EXPECT_THROWS_MESSAGE(chain.CalcPoseAndJacobian(Vector6d::Zero(), &X, J), std::logic_error,
                                  "the Jacobian must be 6 x 6, got 6 x 5");
}

}  // namespace
}  // namespace tracepick::motion
