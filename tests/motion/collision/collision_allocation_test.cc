// Collision queries run inside planners' inner loops: tree FK into a reused vector allocates
// nothing, and the checker adds no allocations to FCL's own.
// Every malloc counts, Eigen's included (tests/test_utilities/allocation_counter.h).

#include <gtest/gtest.h>

#include "tracepick/tests/test_utilities/allocation_counter.h"

#include "collision_test_util.h"
#include "tracepick/systems/motion/collision/collision_checker.h"
#include "tracepick/systems/motion/collision/robot_link_poses.h"

namespace tracepick::motion {
namespace {

using tracepick::test::CountAllocations;

TEST(CollisionAllocationTest, LinkPosesIntoAReusedVectorDoNotAllocate) {
  const RobotLinkPoses poses(test::Ur10Model());
  std::vector<Eigen::Isometry3d> X(poses.num_links());
  const Eigen::VectorXd a = test::PickPose(), b = test::Upright();
  CountAllocations guard;
  for (int k = 0; k < 100; ++k) poses.CalcPoses(k % 2 ? a : b, &X);
  EXPECT_EQ(guard.count(), 0);
}

// FCL 0.7's libccd narrowphase allocates two small support objects per tested pair; the
// checker itself adds nothing: a query whose shapes are all apart (no narrowphase) and result
// reuse allocate nothing.
TEST(CollisionAllocationTest, CheckerAddsNoAllocationsOfItsOwn) {
  // Two spheres on a prismatic joint, and a wall: apart at q = 0, touching the wall at q = 1.
  std::vector<RobotLink> links(2);
  links[0].name = "base";
  links[0].collisions.push_back(Shape{"ball", Eigen::Isometry3d::Identity(), Geometry::Sphere(0.1)});
  links[1].name = "slider";
  links[1].collisions.push_back(Shape{"ball", Eigen::Isometry3d::Identity(), Geometry::Sphere(0.1)});
  RobotJoint joint;
  joint.name = "slide";
  joint.type = JointType::kPrismatic;
  joint.parent_link = "base";
  joint.child_link = "slider";
  joint.X_PJ.translation() = Eigen::Vector3d(0.5, 0, 0);
  joint.axis = Eigen::Vector3d::UnitX();
  joint.lower = -1;
  joint.upper = 1;
  CollisionChecker checker(RobotModel("slider", links, {joint}));
  checker.AllowCollision("base", "slider");
  checker.AddEnvironmentObject("wall", Geometry::Box(0.1, 1, 1), test::Translation(1.6, 0, 0));
  const Eigen::VectorXd apart = Eigen::VectorXd::Zero(1), hit = Eigen::VectorXd::Ones(1);
  CollisionResult result;
  checker.CheckConfiguration(hit, &result);  // builds the broadphase; one pair
  ASSERT_TRUE(result.HasPair("slider", "wall"));
  {
    CountAllocations guard;
    for (int k = 0; k < 10; ++k) EXPECT_FALSE(checker.IsInCollision(apart));
    checker.CheckConfiguration(apart, &result);
    EXPECT_FALSE(result.in_collision);
    EXPECT_EQ(guard.count(), 0);
  }
  // With the narrowphase: the same count for reporting into a reused result as for the bare
  // test, so the pair's names are copied into the strings the result already holds.
  long bare = 0, reported = 0;
  checker.CheckConfiguration(hit, &result);
  {
    CountAllocations guard;
    EXPECT_TRUE(checker.IsInCollision(hit));
    bare = guard.count();
  }
  {
    CountAllocations guard;
    checker.CheckConfiguration(hit, &result);
    reported = guard.count();
  }
  EXPECT_EQ(reported, bare);
  EXPECT_TRUE(result.HasPair("slider", "wall"));
}

}  // namespace
}  // namespace tracepick::motion
