#include "tracepick/systems/pick/pick_motion_planner.h"

#include <cmath>

#include <gtest/gtest.h>

#include "pick_cell_fixture.h"
#include "tracepick/common/frames.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"

namespace tracepick::pick {
namespace {

motion::RobotModel Ur10() { return motion::RobotModel::FromUrdfFile(motion::FindModelFile("ur10/ur10.urdf")); }

// The pad on a part 13 mm from the bin's +y wall, leaning 15 deg so the gripper body clears the
// wall: the 10 mm cup (its fitting 6.5 mm in radius) is free of the wall, the 30 mm one is not.
TEST(PickMotionPlannerTest, EachCupIsCheckedWithItsOwnShape) {
  const auto planner = PickMotionPlanner::WithCups(Ur10(), testing::DefaultCell);
  Eigen::Isometry3d X_RS = LookingDown(Eigen::Vector3d(0.75, 0.2 - 0.013, 0.05));
  X_RS.linear() = Eigen::AngleAxisd(15.0 * M_PI / 180.0, Eigen::Vector3d::UnitX()).toRotationMatrix() * X_RS.linear();
  motion::Vector6d seed;
  seed << 0.0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0.0;
  const FrameIk medium = planner->ForPad(plants::PadSize::kMedium).Solve("tcp_s", X_RS, seed, true);
  ASSERT_TRUE(medium.ok) << medium.reason;
  EXPECT_FALSE(planner->ForPad(plants::PadSize::kLarge).IsCollisionFree(medium.q));
  EXPECT_FALSE(planner->IsCollisionFree(medium.q));  // every cup: their envelope
  EXPECT_TRUE(planner->ForPad(plants::PadSize::kSmall).IsCollisionFree(medium.q));
  const FrameIk envelope = planner->Solve("tcp_s", X_RS, seed, true);
  EXPECT_FALSE(envelope.ok);
  EXPECT_NE(envelope.reason.find("collides"), std::string::npos) << envelope.reason;
  // A planner built with one checker has no cups of its own: ForPad is itself.
  const PickMotionPlanner single(Ur10(), testing::DefaultCell(Ur10()));
  EXPECT_EQ(&single.ForPad(plants::PadSize::kMedium), &single);
}

}  // namespace
}  // namespace tracepick::pick
