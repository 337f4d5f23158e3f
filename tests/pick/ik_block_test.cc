#include "tracepick/systems/pick/ik_block.h"

#include <atomic>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/framework/testing/port_harness.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"

namespace tracepick::pick {
namespace {

using motion::Vector6d;
using systems::testing::PortHarness;

class IkBlockTest : public ::testing::Test {
 protected:
  IkBlockTest()
      : model_(motion::RobotModel::FromUrdfFile(motion::FindModelFile("ur10/ur10.urdf"))),
        X_ET_(model_.CalcFixedPose("tool0", "tcp_s")) {}

  // FK of the suction TCP, for targets that are reachable by construction.
  Eigen::Isometry3d ToolPose(const Vector6d& q) const { return kinematics_.CalcFlangePose(q) * X_ET_; }

  motion::RobotModel model_;
  Eigen::Isometry3d X_ET_;
  motion::UrKinematics kinematics_;
};

TEST_F(IkBlockTest, SolvesReachableTargetsNearestTheSeed) {
  IkBlock block(kinematics_, X_ET_, motion::JointLimits::Ur10Default());
  PortHarness h(block);
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int trial = 0; trial < 200; ++trial) {
    Vector6d q;
    for (int i = 0; i < 6; ++i) q[i] = angle(random);
    const Eigen::Isometry3d target = ToolPose(q);
    Vector6d seed = q;
    seed.array() += 0.05;  // near the original: the original branch must come first
    h.Fix("X_RT", target).Fix("q_seed", Eigen::VectorXd(seed));
    const IkAnswer& answer = h.Eval<IkAnswer>("answer");
    ASSERT_TRUE(answer.ok) << answer.reason;
    EXPECT_GE(answer.num_solutions, 1);
    EXPECT_LT((ToolPose(answer.q).translation() - target.translation()).norm(), 1e-9);
    EXPECT_LT((answer.q - q).cwiseAbs().maxCoeff(), 1e-6) << "trial " << trial;
    EXPECT_EQ(h.EvalVector("q"), Eigen::VectorXd(answer.q));
  }
}

TEST_F(IkBlockTest, AnUnreachableTargetGivesAReasonAndHoldsTheSeed) {
  IkBlock block(kinematics_, X_ET_, motion::JointLimits::Ur10Default());
  PortHarness h(block);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(3.0, 0.0, 0.5);
  const Vector6d seed = Vector6d::Constant(0.1);
  h.Fix("X_RT", far).Fix("q_seed", Eigen::VectorXd(seed));
  const IkAnswer& answer = h.Eval<IkAnswer>("answer");
  EXPECT_FALSE(answer.ok);
  EXPECT_EQ(answer.num_solutions, 0);
  EXPECT_FALSE(answer.reason.empty());
  EXPECT_EQ(h.EvalVector("q"), Eigen::VectorXd(seed));
  EXPECT_TRUE(h.EvalVector("q").allFinite());
}

TEST_F(IkBlockTest, NanInputsNeverProduceNanJoints) {
  IkBlock block(kinematics_, X_ET_, motion::JointLimits::Ur10Default());
  PortHarness h(block);
  Eigen::Isometry3d bad = Eigen::Isometry3d::Identity();
  bad.translation().x() = std::numeric_limits<double>::quiet_NaN();
  h.Fix("X_RT", bad).Fix("q_seed", Eigen::VectorXd::Zero(6));
  EXPECT_FALSE(h.Eval<IkAnswer>("answer").ok);
  EXPECT_TRUE(h.EvalVector("q").allFinite());
  h.Fix("X_RT", ToolPose(Vector6d::Constant(0.3)));
  h.Fix("q_seed", Eigen::VectorXd::Constant(6, std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(h.Eval<IkAnswer>("answer").ok);
  EXPECT_EQ(h.Eval<IkAnswer>("answer").reason, "the seed is not finite");
  EXPECT_TRUE(h.EvalVector("q").allFinite());
}

TEST_F(IkBlockTest, TheFilterChoosesAmongSolutionsAndRunsOncePerInputChange) {
  std::atomic<int> calls{0};
  const Vector6d q_original = (Vector6d() << 0.2, -1.2, 1.4, -1.6, -1.5, 0.3).finished();
  // Refuse the branch nearest the seed: the block must return another branch.
  IkBlock block(kinematics_, X_ET_, motion::JointLimits::Ur10Default(), [&](const Vector6d& q) {
    ++calls;
    return (q - q_original).norm() > 1e-6;
  });
  PortHarness h(block);
  h.Fix("X_RT", ToolPose(q_original)).Fix("q_seed", Eigen::VectorXd(q_original));
  const IkAnswer& answer = h.Eval<IkAnswer>("answer");
  ASSERT_TRUE(answer.ok) << answer.reason;
  EXPECT_EQ(answer.num_rejected, 1);
  EXPECT_GT((answer.q - q_original).norm(), 1e-3);
  EXPECT_LT((ToolPose(answer.q).translation() - ToolPose(q_original).translation()).norm(), 1e-9);
  const int after_first = calls;
  h.EvalVector("q");
  h.Eval<IkAnswer>("answer");
  EXPECT_EQ(calls, after_first);  // cached
  IkBlock refuse_all(kinematics_, X_ET_, motion::JointLimits::Ur10Default(), [](const Vector6d&) { return false; });
  PortHarness r(refuse_all);
  r.Fix("X_RT", ToolPose(q_original)).Fix("q_seed", Eigen::VectorXd(q_original));
  EXPECT_FALSE(r.Eval<IkAnswer>("answer").ok);
  EXPECT_NE(r.Eval<IkAnswer>("answer").reason.find("rejected by the validity filter"), std::string::npos);
}

TEST_F(IkBlockTest, TheThesisLimitSetRestrictsSolutions) {
  IkBlock block(kinematics_, X_ET_, motion::JointLimits::ThesisTable41());
  PortHarness h(block);
  const motion::JointLimits limits = motion::JointLimits::ThesisTable41();
  Vector6d q = 0.5 * (limits.lower() + limits.upper());
  h.Fix("X_RT", ToolPose(q)).Fix("q_seed", Eigen::VectorXd(q));
  const IkAnswer& answer = h.Eval<IkAnswer>("answer");
  ASSERT_TRUE(answer.ok) << answer.reason;
  EXPECT_TRUE(limits.Contains(answer.q, 1e-12));
}

TEST_F(IkBlockTest, FreeYawFindsASuctionPoseTheExactYawCannotReach) {
  // Wrist 3 limited to +-0.5 rad: a target turned 2 rad about the pad axis is out of reach
  // exactly, but a suction pick may turn about that axis.
  const motion::JointLimits ur10 = motion::JointLimits::Ur10Default();
  Eigen::VectorXd lower = ur10.lower(), upper = ur10.upper();
  lower[5] = -0.5;
  upper[5] = 0.5;
  const motion::JointLimits narrow("narrow_wrist_3", ur10.joint_names(), lower, upper, ur10.velocity(),
                                   ur10.acceleration());
  const Vector6d q = (Vector6d() << 0.3, -1.4, 1.6, -1.8, -1.57, 0.2).finished();
  const Eigen::Isometry3d target = ToolPose(q) * Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitZ());

  IkBlock exact(kinematics_, X_ET_, narrow);
  PortHarness e(exact);
  e.Fix("X_RT", target).Fix("q_seed", Eigen::VectorXd(q));
  EXPECT_FALSE(e.Eval<IkAnswer>("answer").ok);

  IkBlock free_yaw(kinematics_, X_ET_, narrow, nullptr, 36);
  PortHarness f(free_yaw);
  f.Fix("X_RT", target).Fix("q_seed", Eigen::VectorXd(q));
  const IkAnswer& answer = f.Eval<IkAnswer>("answer");
  ASSERT_TRUE(answer.ok) << answer.reason;
  EXPECT_TRUE(narrow.Contains(answer.q, 1e-12));
  const Eigen::Isometry3d reached = ToolPose(answer.q);
  EXPECT_LT((reached.translation() - target.translation()).norm(), 1e-9);
  EXPECT_GT(reached.linear().col(2).dot(target.linear().col(2)), 1.0 - 1e-12);  // same pad axis
}

TEST_F(IkBlockTest, BadConstructionIsReported) {
  motion::JointLimits two("two", {"a", "b"}, Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1), Eigen::Vector2d(1, 1),
                          Eigen::Vector2d(1, 1));
  TRACEPICK_EXPECT_THROWS_MESSAGE(IkBlock(kinematics_, X_ET_, two), std::logic_error, "have 2 joints; a UR arm has 6");
  TRACEPICK_EXPECT_THROWS_MESSAGE(IkBlock(kinematics_, X_ET_, motion::JointLimits::Ur10Default(), nullptr, -1),
                                  std::logic_error, "free_yaw_samples must be >= 0, got -1");
}

}  // namespace
}  // namespace tracepick::pick
