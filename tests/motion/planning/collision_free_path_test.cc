#include "tracepick/systems/motion/planning/collision_free_path.h"

#include <cmath>

#include <gtest/gtest.h>

#include "../collision/collision_test_util.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/motion/trajectory/trajectory_planner.h"

namespace tracepick::motion {
namespace {

using test::AddTable;
using test::ToolDownAt;
using test::Translation;
using test::Ur10Model;

constexpr double kStep = 0.005;

// The UR10 on its table with a 0.55 m high wall in front of the base, between a pick on the left
// and a place on the right: the straight joint path sweeps the tool through the wall.
class CollisionFreePathTest : public ::testing::Test {
 protected:
  CollisionFreePathTest() : checker_(Ur10Model()) {
    AddTable(&checker_);
    checker_.AddEnvironmentObject("wall", Geometry::Box(0.5, 0.04, 0.55), Translation(-0.75, 0.0, 0.275));
    left_ = ToolDownAt(Eigen::Vector3d(-0.7, -0.35, 0.25));
    right_ = ToolDownAt(Eigen::Vector3d(-0.7, 0.35, 0.25));
  }

  CollisionChecker checker_;
  JointLimits limits_ = JointLimits::Ur10Default();
  Eigen::VectorXd left_, right_;
};

void ExpectFreeChain(CollisionChecker* checker, const std::vector<Eigen::VectorXd>& waypoints) {
  for (size_t k = 0; k + 1 < waypoints.size(); ++k) {
    const PathCheckResult check = checker->CheckPath(waypoints[k], waypoints[k + 1], kStep);
    EXPECT_FALSE(check.in_collision) << "segment " << k << ": " << check.collision.ToString();
  }
}

TEST_F(CollisionFreePathTest, AFreeStraightPathNeedsNoPlanner) {
  checker_.RemoveObject("wall");
  const CollisionFreePathResult r = PlanCollisionFreePath(&checker_, left_, right_, limits_);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_FALSE(r.used_planner);
  EXPECT_EQ(r.reason, "straight path is free");
  ASSERT_EQ(r.waypoints.size(), 2u);
  EXPECT_EQ(r.waypoints[0], left_);
  EXPECT_EQ(r.waypoints[1], right_);
}

TEST_F(CollisionFreePathTest, PlansAroundAWallThatBlocksTheStraightPath) {
  const CollisionFreePathResult r = PlanCollisionFreePath(&checker_, left_, right_, limits_);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_TRUE(r.used_planner);
  EXPECT_TRUE(r.straight_check.in_collision);
  EXPECT_TRUE(r.straight_check.collision.Involves("wall")) << r.straight_check.collision.ToString();
  ASSERT_GE(r.waypoints.size(), 3u);
  EXPECT_LE(r.waypoints.size(), static_cast<size_t>(r.raw_waypoints));
  EXPECT_EQ(r.waypoints.front(), left_);  // bit-exact endpoints
  EXPECT_EQ(r.waypoints.back(), right_);
  for (const auto& q : r.waypoints) {
    EXPECT_TRUE(limits_.Contains(q.head(6)));
    EXPECT_EQ(q[6], left_[6]);  // the finger is held, not planned
  }
  ExpectFreeChain(&checker_, r.waypoints);

  // Time-parameterized, the sampled trajectory is still free and ends exactly at the goal.
  std::vector<Eigen::VectorXd> arm;
  for (const auto& q : r.waypoints) arm.push_back(q.head(6));
  const JointLimits& L = limits_;
  const JointTrajectory trajectory = PlanPath(arm, KinematicLimits(L.velocity(), L.acceleration()));
  const JointTrajectory::Samples samples = trajectory.Sample(0.01);
  Eigen::MatrixXd positions(7, samples.position.cols());
  positions.topRows(6) = samples.position;
  positions.row(6).setConstant(left_[6]);
  EXPECT_FALSE(checker_.CheckTrajectory(positions, kStep).in_collision);
  EXPECT_EQ(Eigen::VectorXd(samples.position.rightCols(1)), right_.head(6));
}

TEST_F(CollisionFreePathTest, SameSeedSamePathWhateverRanBefore) {
  CollisionFreePathOptions options;
  options.seed = 7;
  const CollisionFreePathResult a = PlanCollisionFreePath(&checker_, left_, right_, limits_, options);
  options.seed = 8;
  (void)PlanCollisionFreePath(&checker_, right_, left_, limits_, options);  // disturbs any global RNG
  options.seed = 7;
  const CollisionFreePathResult b = PlanCollisionFreePath(&checker_, left_, right_, limits_, options);
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_EQ(a.planner_iterations, b.planner_iterations);
  ASSERT_EQ(a.waypoints.size(), b.waypoints.size());
  for (size_t k = 0; k < a.waypoints.size(); ++k) EXPECT_EQ(a.waypoints[k], b.waypoints[k]) << "waypoint " << k;
}

TEST_F(CollisionFreePathTest, ReportsAnExhaustedBudgetAndBlockedEndpoints) {
  CollisionFreePathOptions options;
  options.max_planner_iterations = 1;
  CollisionFreePathResult r = PlanCollisionFreePath(&checker_, left_, right_, limits_, options);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.waypoints.empty());
  EXPECT_NE(r.reason.find("found no path in 1 iterations"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("wall"), std::string::npos) << r.reason;

  const Eigen::VectorXd in_wall = ToolDownAt(Eigen::Vector3d(-0.75, 0.0, 0.3));
  r = PlanCollisionFreePath(&checker_, in_wall, right_, limits_);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("the start is in collision"), std::string::npos) << r.reason;
  EXPECT_TRUE(r.straight_check.collision.Involves("wall"));
  r = PlanCollisionFreePath(&checker_, left_, in_wall, limits_);
  EXPECT_NE(r.reason.find("the goal is in collision"), std::string::npos) << r.reason;

  Eigen::VectorXd outside = left_;
  outside[0] = 7.0;
  r = PlanCollisionFreePath(&checker_, outside, right_, limits_);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("the start is outside the joint limits"), std::string::npos) << r.reason;
}

TEST_F(CollisionFreePathTest, RejectsMalformedRequests) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(PlanCollisionFreePath(&checker_, left_.head(6), right_, limits_), std::logic_error,
                                  "q_start has 6 entries but the collision checker has 7 positions");
  Eigen::VectorXd nan_goal = right_;
  nan_goal[2] = std::nan("");
  TRACEPICK_EXPECT_THROWS_MESSAGE(PlanCollisionFreePath(&checker_, left_, nan_goal, limits_), std::logic_error,
                                  "q_goal is not finite");
  Eigen::VectorXd wider = right_;
  wider[6] = 0.015;
  TRACEPICK_EXPECT_THROWS_MESSAGE(PlanCollisionFreePath(&checker_, left_, wider, limits_), std::logic_error,
                                  "position 6 is not planned");
  CollisionFreePathOptions options;
  options.max_check_step = 0.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(PlanCollisionFreePath(&checker_, left_, right_, limits_, options), std::logic_error,
                                  "max_check_step");
  TRACEPICK_EXPECT_THROWS_MESSAGE(PlanCollisionFreePath(nullptr, left_, right_, limits_), std::logic_error,
                                  "checker is null");
}

}  // namespace
}  // namespace tracepick::motion
