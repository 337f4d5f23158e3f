#include "tracepick/systems/pick/depth_clearance.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>

#include <gtest/gtest.h>

#include "pick_cell_fixture.h"
#include "tracepick/perception/camera_projection.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/pick/grasp_planner.h"

namespace tracepick::pick {
namespace {

using testing::DefaultCellPlanner;

constexpr double kTop = 0.03;  // the target box's top (m)

// A top-down capture 0.45 m above (0.6, 0.3, kTop) of a scene of vertical-walled blocks:
// height(x, y) is the scene's top at (x, y); each ray takes the highest level it meets.
plants::CameraFrame Capture(const std::function<double(double, double)>& height, std::vector<double> levels) {
  plants::CameraFrame frame;
  frame.intrinsics = perception::CameraIntrinsics::RealSenseD435iDepth640x480();
  frame.X_RC = LookingDown(Eigen::Vector3d(0.6, 0.3, kTop + 0.45));
  frame.depth = perception::DepthImage(frame.intrinsics.width(), frame.intrinsics.height());
  std::sort(levels.begin(), levels.end(), std::greater<>());
  for (int v = 0; v < frame.depth.height(); ++v) {
    for (int u = 0; u < frame.depth.width(); ++u) {
      const Eigen::Vector3d ray = frame.X_RC.linear() * frame.intrinsics.RayAtUnitDepth(u, v);  // z_C = 1
      const Eigen::Vector3d o = frame.X_RC.translation();
      for (const double level : levels) {
        const double s = (level - o.z()) / ray.z();
        const Eigen::Vector3d p = o + s * ray;
        if (height(p.x(), p.y()) >= level - 1e-9) {
          frame.depth.set(u, v, static_cast<float>(s));
          break;
        }
      }
    }
  }
  return frame;
}

// A 40 x 40 mm box kTop high at (0.6, 0.3) on the table.
double LoneBox(double x, double y) { return std::abs(x - 0.6) < 0.02 && std::abs(y - 0.3) < 0.02 ? kTop : 0.0; }

// The same box at the bottom of a pit: 150 mm tall walls from 45 mm around its centre on.
double BoxInAPit(double x, double y) {
  if (std::hypot(x - 0.6, y - 0.3) > 0.045) return 0.15;
  return LoneBox(x, y);
}

motion::Vector6d Home() {
  motion::Vector6d q;
  q << 0.0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0.0;
  return q;
}

Eigen::VectorXd WithFingers(const motion::Vector6d& q, double finger) {
  Eigen::VectorXd q7(7);
  q7 << q, finger;
  return q7;
}

// The arm with the pad's tip at `p` (tool down).
motion::Vector6d PadAt(const Eigen::Vector3d& p) {
  const FrameIk ik = DefaultCellPlanner()->Solve("tcp_s", LookingDown(p), Home(), /*free_yaw=*/true);
  EXPECT_TRUE(ik.ok) << ik.reason;
  return ik.q;
}

TEST(DepthClearanceTest, AToolAboveTheSeenSurfaceIsClearOneInsideItIsNot) {
  const plants::CameraFrame frame = Capture(LoneBox, {kTop, 0.0});
  const DepthClearanceChecker checker(DefaultCellPlanner()->model());
  EXPECT_GT(checker.num_samples(), 500);
  const DepthClearanceResult above = checker.Check(WithFingers(PadAt({0.6, 0.3, kTop + 0.01}), 0.0), frame);
  EXPECT_TRUE(above.clear) << above.Describe();
  EXPECT_EQ(above.Describe(), "clear");
  // The pad 10 mm into the box top: what collides is the pad, about 10 mm deep.
  const DepthClearanceResult inside = checker.Check(WithFingers(PadAt({0.6, 0.3, kTop - 0.01}), 0.0), frame);
  ASSERT_FALSE(inside.clear);
  EXPECT_EQ(inside.link, "vacuum_pad_link");
  EXPECT_NEAR(inside.depth_behind, 0.01, 0.0025);
  EXPECT_NE(inside.Describe().find("vacuum_pad_link would be"), std::string::npos) << inside.Describe();
  // Within the margin (3 mm) counts as touching, not colliding.
  EXPECT_TRUE(checker.Check(WithFingers(PadAt({0.6, 0.3, kTop - 0.002}), 0.0), frame).clear);
}

// A 4 mm radius post 8 mm tall on a flat block's top at (0.6, 0.3).
double PostOnABlock(double x, double y) { return std::hypot(x - 0.6, y - 0.3) < 0.004 ? kTop + 0.008 : kTop; }

TEST(DepthClearanceTest, OnlyTheMountedCupIsChecked) {
  const plants::CameraFrame frame = Capture(PostOnABlock, {kTop + 0.008, kTop, 0.0});
  const DepthClearanceChecker checker(DefaultCellPlanner()->model());
  // The pad's tip 1 mm above the block, 10 mm beside the post.
  const Eigen::VectorXd q = WithFingers(PadAt({0.61, 0.3, kTop + 0.001}), 0.0);
  // The 30 mm cup would cover the post; the 6 mm cup (and its 8 mm fitting) stands beside it.
  const DepthClearanceResult large = checker.Check(q, frame, plants::PadSize::kLarge);
  ASSERT_FALSE(large.clear);
  EXPECT_EQ(large.link, "vacuum_pad_link");
  const DepthClearanceResult small = checker.Check(q, frame, plants::PadSize::kSmall);
  EXPECT_TRUE(small.clear) << small.Describe();
  // No pad given: every cup counts (their envelope), as a tool that ignores the cups' names sees it.
  EXPECT_FALSE(checker.Check(q, frame).clear);
}

TEST(DepthClearanceTest, NoDepthOrPointsOutsideTheImageAreFree) {
  const DepthClearanceChecker checker(DefaultCellPlanner()->model());
  plants::CameraFrame empty = Capture(LoneBox, {kTop, 0.0});
  empty.depth = perception::DepthImage(1, 1);  // what a dropped frame carries
  EXPECT_TRUE(checker.Check(WithFingers(PadAt({0.6, 0.3, kTop - 0.01}), 0.0), empty).clear);
  // A camera looking away from the tool sees nothing of it.
  plants::CameraFrame away = Capture(LoneBox, {kTop, 0.0});
  away.X_RC.translation().x() += 2.0;
  EXPECT_TRUE(checker.Check(WithFingers(PadAt({0.6, 0.3, kTop - 0.01}), 0.0), away).clear);
}

TEST(DepthClearanceTest, ThePlannerRefusesAPickWhoseGripperWouldHitWhatTheCameraSaw) {
  // The pad fits on the box top, but at every yaw the gripper body (120 x 80 mm) would enter the
  // walls around it, which the static cell model does not contain.
  const auto frame = std::make_shared<const plants::CameraFrame>(Capture(BoxInAPit, {0.15, kTop, 0.0}));
  perception::GraspCandidates candidates;
  const Eigen::Vector2d uv = perception::RobotPointToPixel({0.6, 0.3, kTop}, frame->X_RC, frame->intrinsics).uv;
  candidates.suction.push_back({true, uv.x(), uv.y(), 0.9});
  GraspPlannerConfig config;
  config.gripper = GripperPolicy::kSuctionOnly;
  const GraspPlans refused = GraspPlanner(DefaultCellPlanner(), config).Plan(candidates, frame, Home());
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.status, GraspPlans::Status::kNoFeasible);
  EXPECT_NE(refused.message.find("inside the scene the camera saw"), std::string::npos) << refused.message;
  // Without the check the same candidate is planned: the check is what refuses it.
  config.check_scene_clearance = false;
  const GraspPlans blind = GraspPlanner(DefaultCellPlanner(), config).Plan(candidates, frame, Home());
  EXPECT_TRUE(blind.ok()) << blind.message;
  // And on the lone box (no walls) the checked planner plans it.
  const auto open = std::make_shared<const plants::CameraFrame>(Capture(LoneBox, {kTop, 0.0}));
  config.check_scene_clearance = true;
  const GraspPlans planned = GraspPlanner(DefaultCellPlanner(), config).Plan(candidates, open, Home());
  EXPECT_TRUE(planned.ok()) << planned.message;
}

TEST(DepthClearanceTest, RejectsBadOptionsNamingThem) {
  const motion::RobotModel& model = DefaultCellPlanner()->model();
  DepthClearanceOptions options;
  options.margin = -0.001;
  TRACEPICK_EXPECT_THROWS_MESSAGE(DepthClearanceChecker(model, options), std::invalid_argument, "margin");
  options = {};
  options.sample_spacing = 0.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(DepthClearanceChecker(model, options), std::invalid_argument, "sample_spacing");
  options = {};
  options.root_link = "no_such_link";
  TRACEPICK_EXPECT_THROWS_MESSAGE(DepthClearanceChecker(model, options), std::invalid_argument, "no_such_link");
  options = {};
  options.root_link = "tcp";  // a frame without shapes
  TRACEPICK_EXPECT_THROWS_MESSAGE(DepthClearanceChecker(model, options), std::invalid_argument,
                                  "no collision shapes");
  GraspPlannerConfig config;
  config.scene_clearance.margin = 1.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(config.Validate(), std::invalid_argument, "margin");
}

}  // namespace
}  // namespace tracepick::pick
