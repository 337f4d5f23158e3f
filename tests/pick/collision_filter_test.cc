#include "tracepick/systems/pick/collision_filter.h"

#include <cmath>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/framework/testing/port_harness.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"
#include "tracepick/systems/pick/ik_block.h"

namespace tracepick::pick {
namespace {

using systems::testing::PortHarness;

class CollisionFilterTest : public ::testing::Test {
 protected:
  CollisionFilterTest()
      : model_(motion::RobotModel::FromUrdfFile(motion::FindModelFile("ur10/ur10.urdf"))),
        checker_(std::make_shared<motion::CollisionChecker>(model_)) {
    Eigen::Isometry3d X_table = Eigen::Isometry3d::Identity();
    X_table.translation().z() = -0.025;
    checker_->AddEnvironmentObject("table", motion::Geometry::Box(4.0, 4.0, 0.05), X_table);
    checker_->AllowCollision("base_link", "table");
    // The bin of the pick-motion example, in front of the robot.
    checker_->AddBin("bin", Eigen::Isometry3d(Eigen::Translation3d(0.7, 0.0, 0.01)), Eigen::Vector3d(0.4, 0.3, 0.15),
                     0.01);
  }

  static Eigen::Isometry3d DownAt(const Eigen::Vector3d& p) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
    X.translation() = p;
    return X;
  }

  motion::RobotModel model_;
  std::shared_ptr<motion::CollisionChecker> checker_;
  const Eigen::VectorXd fingers_ = Eigen::VectorXd::Constant(1, 0.02);
};

TEST_F(CollisionFilterTest, TheIkBlockSkipsSolutionsThatHitTheBinOrTable) {
  const Eigen::Isometry3d X_ET = model_.CalcFixedPose("tool0", "tcp_s");
  const CollisionFreeFilter filter(checker_, fingers_);
  IkBlock block(motion::UrKinematics(), X_ET, motion::JointLimits::Ur10Default(), filter);
  PortHarness h(block);
  motion::Vector6d home;
  home << 0.0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0.0;
  h.Fix("X_RT", DownAt({0.7, 0.0, 0.18})).Fix("q_seed", Eigen::VectorXd(home));
  const IkAnswer& answer = h.Eval<IkAnswer>("answer");
  ASSERT_TRUE(answer.ok) << answer.reason;
  // The nearest solution reaches over the bin with the forearm through it (see the pick-motion
  // example); the filter refuses it and others, and the answer is free.
  EXPECT_GE(answer.num_rejected, 1);
  EXPECT_EQ(filter.num_refused(), answer.num_rejected);
  Eigen::VectorXd q(7);
  q << answer.q, 0.02;
  EXPECT_FALSE(checker_->IsInCollision(q));
}

TEST_F(CollisionFilterTest, SharedAcrossThreadsGivesTheSameAnswers) {
  const CollisionFreeFilter filter(checker_, fingers_);
  motion::Vector6d q_free, q_table;
  q_free << 0.0, -M_PI / 2, 0.0, -M_PI / 2, 0.0, 0.0;        // upright
  q_table << 0.0, 0.0, 0.0, 0.0, 0.0, 0.0;                     // arm stretched along the table
  std::vector<int> wrong(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int k = 0; k < 200; ++k) {
        if (!filter(q_free)) ++wrong[t];
        if (filter(q_table)) ++wrong[t];
      }
    });
  }
  for (auto& thread : threads) thread.join();
  for (int t = 0; t < 4; ++t) EXPECT_EQ(wrong[t], 0) << "thread " << t;
  EXPECT_EQ(filter.num_checked(), 1600);
  EXPECT_EQ(filter.num_refused(), 800);
}

TEST_F(CollisionFilterTest, RejectsMisuse) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(CollisionFreeFilter(nullptr), std::logic_error, "checker is null");
  TRACEPICK_EXPECT_THROWS_MESSAGE(CollisionFreeFilter(checker_, Eigen::VectorXd::Zero(8)), std::logic_error,
                                  "8 held positions but the checker has only 7");
  const CollisionFreeFilter filter(checker_, fingers_);
  TRACEPICK_EXPECT_THROWS_MESSAGE(filter(Eigen::VectorXd::Zero(5)), std::logic_error,
                                  "a solution of 5 joints plus 1 held positions does not fill the checker's 7");
}

}  // namespace
}  // namespace tracepick::pick
