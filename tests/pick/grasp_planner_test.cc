#include "tracepick/systems/pick/grasp_planner.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

#include <gtest/gtest.h>

#include "pick_cell_fixture.h"
#include "tracepick/perception/camera_projection.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/framework/testing/port_harness.h"

namespace tracepick::pick {
namespace {

using testing::DefaultCellPlanner;

// A top-down capture 0.45 m above a `length` x `width` x 30 mm box (length along R's x)
// standing on the table at (0.6, 0.3): exact depth from the box's top and the table.
plants::CameraFrame BoxFrame(double length = 0.06, double width = 0.02) {
  plants::CameraFrame frame;
  frame.intrinsics = perception::CameraIntrinsics::RealSenseD435iDepth640x480();
  const Eigen::Vector3d top(0.6, 0.3, 0.03);
  frame.X_RC = LookingDown(top + Eigen::Vector3d(0, 0, 0.45));
  frame.depth = perception::DepthImage(frame.intrinsics.width(), frame.intrinsics.height());
  for (int v = 0; v < frame.depth.height(); ++v) {
    for (int u = 0; u < frame.depth.width(); ++u) {
      // Ray from the camera; hit the box top (z = 0.03) if inside its footprint, else the table.
      const Eigen::Vector3d ray = frame.X_RC.linear() * frame.intrinsics.RayAtUnitDepth(u, v);  // z_C = 1 scaling
      const Eigen::Vector3d o = frame.X_RC.translation();
      const double s_top = (0.03 - o.z()) / ray.z();
      const Eigen::Vector3d p = o + s_top * ray;
      const bool on_box = std::abs(p.x() - 0.6) < 0.5 * length && std::abs(p.y() - 0.3) < 0.5 * width;
      const double s = on_box ? s_top : (0.0 - o.z()) / ray.z();
      frame.depth.set(u, v, static_cast<float>(s));  // z-depth: the ray is scaled to z_C = 1
    }
  }
  return frame;
}

Eigen::Vector2d PixelOf(const plants::CameraFrame& frame, const Eigen::Vector3d& p_R) {
  return perception::RobotPointToPixel(p_R, frame.X_RC, frame.intrinsics).uv;
}

motion::Vector6d Home() {
  motion::Vector6d q;
  q << 0.0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0.0;
  return q;
}

TEST(GraspPlannerTest, PlansASuctionPickOnTheBoxTop) {
  const auto frame = std::make_shared<const plants::CameraFrame>(BoxFrame());
  GraspPlannerConfig config;
  config.gripper = GripperPolicy::kSuctionOnly;
  const GraspPlanner planner(DefaultCellPlanner(), config);
  perception::GraspCandidates candidates;
  const Eigen::Vector2d uv = PixelOf(*frame, {0.6, 0.3, 0.03});
  candidates.suction.push_back({true, uv.x(), uv.y(), 0.9});
  const GraspPlans plans = planner.Plan(candidates, frame, Home());
  ASSERT_TRUE(plans.ok()) << plans.message;
  const GraspPlan& plan = plans.plans.front();
  // The 20 mm wide top is too narrow for the 30 mm pad: the 10 mm pad is chosen.
  EXPECT_EQ(plan.pad, plants::PadSize::kMedium);
  EXPECT_EQ(plan.GripperName(), "suction_M");
  EXPECT_LT((plan.p_RS - Eigen::Vector3d(0.6, 0.3, 0.03)).norm(), 0.002);
  EXPECT_GT(plan.normal_R.z(), 0.999);
  // Pre-grasp above, approach ending pressed into the surface, IK consistent with the plan.
  EXPECT_NEAR(plan.X_RT_pre.translation().z() - plan.p_RS.z(), config.pre_grasp_distance, 1e-6);
  EXPECT_NEAR(plan.p_RS.z() - plan.X_RT.translation().z(), config.suction_press, 1e-6);
  ASSERT_GE(plan.approach.size(), 2u);
  const Eigen::Isometry3d end = DefaultCellPlanner()->CalcFramePose("tcp_s", plan.approach.back());
  EXPECT_LT((end.translation() - plan.X_RT.translation()).norm(), 1e-6);
}

// A post standing where the fingers (45 mm beside the pad, 10 mm above its lip) would be at the
// yaw the IK prefers: the pad turns about its axis until the fingers are clear.
TEST(GraspPlannerTest, APadTurnsItsYawToKeepTheFingersOffANeighbour) {
  GraspPlannerConfig config;
  config.gripper = GripperPolicy::kSuctionOnly;
  const GraspPlanner planner(DefaultCellPlanner(), config);
  const plants::CameraFrame box = BoxFrame(0.1, 0.06);
  const Eigen::Vector2d uv = PixelOf(box, {0.6, 0.3, 0.03});
  perception::GraspCandidates candidates;
  candidates.suction.push_back({true, uv.x(), uv.y(), 0.9});
  const GraspPlans free = planner.Plan(candidates, std::make_shared<const plants::CameraFrame>(box), Home());
  ASSERT_TRUE(free.ok()) << free.message;
  const Eigen::Vector3d fingers = free.plans.front().X_RT * Eigen::Vector3d(-0.045, 0.0, -0.01);
  plants::CameraFrame blocked = box;
  for (int v = 0; v < blocked.depth.height(); ++v) {
    for (int u = 0; u < blocked.depth.width(); ++u) {
      const Eigen::Vector3d ray = blocked.X_RC.linear() * blocked.intrinsics.RayAtUnitDepth(u, v);
      const Eigen::Vector3d o = blocked.X_RC.translation();
      const Eigen::Vector3d p = o + (0.09 - o.z()) / ray.z() * ray;  // a 90 mm high post top
      if ((p - fingers).head<2>().norm() < 0.015) blocked.depth.set(u, v, static_cast<float>((0.09 - o.z()) / ray.z()));
    }
  }
  const GraspPlans turned = planner.Plan(candidates, std::make_shared<const plants::CameraFrame>(blocked), Home());
  ASSERT_TRUE(turned.ok()) << turned.message;
  const GraspPlan& plan = turned.plans.front();
  EXPECT_LT((plan.p_RS - Eigen::Vector3d(0.6, 0.3, 0.03)).norm(), 0.002);  // the same spot
  const Eigen::Vector3d moved = plan.X_RT * Eigen::Vector3d(-0.045, 0.0, -0.01);
  EXPECT_GT((moved - fingers).head<2>().norm(), 0.02);  // the fingers went elsewhere
}

// A housing lying open side up, seen from 0.45 m: its 72 x 34 mm cavity floor 6 mm above the
// table (long side along R's x), 3 mm walls up to 30 mm, which the camera loses (a D435's
// stereo fails at such jumps: no depth over the walls and a pixel either side), the table
// around it.
plants::CameraFrame PocketFrame() {
  plants::CameraFrame frame;
  frame.intrinsics = perception::CameraIntrinsics::RealSenseD435iDepth640x480();
  const Eigen::Vector3d floor(0.6, 0.3, 0.006);
  frame.X_RC = LookingDown(floor + Eigen::Vector3d(0, 0, 0.45));
  frame.depth = perception::DepthImage(frame.intrinsics.width(), frame.intrinsics.height());
  const double pixel = 0.45 / frame.intrinsics.fx();  // m per pixel at the pocket
  for (int v = 0; v < frame.depth.height(); ++v) {
    for (int u = 0; u < frame.depth.width(); ++u) {
      const Eigen::Vector3d ray = frame.X_RC.linear() * frame.intrinsics.RayAtUnitDepth(u, v);
      const Eigen::Vector3d o = frame.X_RC.translation();
      const double s_floor = (0.006 - o.z()) / ray.z();
      const Eigen::Vector3d p = o + s_floor * ray;
      const double dx = std::abs(p.x() - 0.6), dy = std::abs(p.y() - 0.3);
      const bool inside = dx < 0.036 - pixel && dy < 0.017 - pixel;
      const bool wall = dx < 0.039 + pixel && dy < 0.020 + pixel;
      frame.depth.set(u, v, inside ? static_cast<float>(s_floor) : wall ? 0.0f : static_cast<float>(-o.z() / ray.z()));
    }
  }
  return frame;
}

// A motor standing on end on the floor (z = 0) at (0.6, 0.3): a 28 x 28 mm flange 39 mm up,
// turned `yaw` about the vertical, its shaft (2.5 mm radius) 6 mm above that.
plants::CameraFrame StandingMotorFrame(double yaw = 0.0) {
  plants::CameraFrame frame;
  frame.intrinsics = perception::CameraIntrinsics::RealSenseD435iDepth640x480();
  frame.X_RC = LookingDown(Eigen::Vector3d(0.6, 0.3, 0.039 + 0.45));
  frame.depth = perception::DepthImage(frame.intrinsics.width(), frame.intrinsics.height());
  for (int v = 0; v < frame.depth.height(); ++v) {
    for (int u = 0; u < frame.depth.width(); ++u) {
      const Eigen::Vector3d ray = frame.X_RC.linear() * frame.intrinsics.RayAtUnitDepth(u, v);
      const Eigen::Vector3d o = frame.X_RC.translation();
      double s = -o.z() / ray.z();  // the floor
      for (const auto& [z, inside] : {std::pair<double, std::function<bool(double, double)>>{
                                          0.045, [](double x, double y) { return std::hypot(x, y) < 0.0025; }},
                                      {0.039, [yaw](double x, double y) {
                                         const double c = std::cos(yaw), s = std::sin(yaw);
                                         return std::max(std::abs(c * x + s * y), std::abs(-s * x + c * y)) < 0.014;
                                       }}}) {
        const Eigen::Vector3d p = o + ((z - o.z()) / ray.z()) * ray;
        if (inside(p.x() - 0.6, p.y() - 0.3)) {
          s = (z - o.z()) / ray.z();
          break;
        }
      }
      frame.depth.set(u, v, static_cast<float>(s));
    }
  }
  return frame;
}

// The operator touches the flange near its edge, 11 mm off the axis. No pad fits the flange
// there; searched around the touched point, a small pad fits on the floor beside the motor,
// where its 30 mm room circle lies flat best. That is not a fit on the part: it was taken, and
// then the candidate was refused as "on the bin floor". Now the search goes on to the flange.
TEST(GraspPlannerTest, APadFitOnTheFloorBesideASmallFaceDoesNotCount) {
  const auto frame = std::make_shared<const plants::CameraFrame>(StandingMotorFrame());
  GraspPlannerConfig config;
  config.gripper = GripperPolicy::kSuctionOnly;
  config.floor_z = 0.0;
  perception::GraspCandidates candidates;
  const Eigen::Vector2d uv = PixelOf(*frame, {0.611, 0.3, 0.039});
  candidates.suction.push_back({true, uv.x(), uv.y(), 0.9});
  const GraspPlans plans = GraspPlanner(DefaultCellPlanner(), config).Plan(candidates, frame, Home(), uv);
  ASSERT_TRUE(plans.ok()) << plans.message;
  const GraspPlan& plan = plans.plans.front();
  EXPECT_NE(plan.pad, plants::PadSize::kLarge);
  EXPECT_NEAR(plan.p_RS.z(), 0.039, 0.002);  // on the flange
}

// Touched on the shaft: the 10 mm pad fits the flange only on ~2 mm of each diagonal (its
// circle + rim margin between the shaft and the corners), which the rings around the touch, 4 mm
// and 45 deg apart, miss on a flange turned between their directions. The face-clearance search
// finds one; without it no pad fits.
TEST(GraspPlannerTest, ASmallPadFindsTheNarrowWindowOnAMotorFlange) {
  const double yaw = M_PI / 8;
  const auto frame = std::make_shared<const plants::CameraFrame>(StandingMotorFrame(yaw));
  GraspPlannerConfig config;
  config.gripper = GripperPolicy::kSuctionOnly;
  config.floor_z = 0.0;
  config.min_pad_holding_force = 3.0;  // a 200 g motor x 1.5: not the 6 mm pad
  perception::GraspCandidates candidates;
  const Eigen::Vector2d uv = PixelOf(*frame, {0.6, 0.3, 0.045});
  candidates.suction.push_back({true, uv.x(), uv.y(), 0.9});
  const GraspPlans plans = GraspPlanner(DefaultCellPlanner(), config).Plan(candidates, frame, Home());
  ASSERT_TRUE(plans.ok()) << plans.message;
  const GraspPlan& plan = plans.plans.front();
  EXPECT_EQ(plan.pad, plants::PadSize::kMedium);
  EXPECT_NEAR(plan.p_RS.z(), 0.039, 0.001);  // on the flange
  const Eigen::Vector2d off = plan.p_RS.head<2>() - Eigen::Vector2d(0.6, 0.3);
  // Where the plant's seal test seals a 10 mm pad: clear of the shaft and inside the square.
  EXPECT_GE(off.norm(), 0.0025 + 0.005);
  const Eigen::Vector2d in_flange = Eigen::Rotation2Dd(-yaw) * off;
  EXPECT_LE(in_flange.cwiseAbs().maxCoeff(), 0.014 - 0.005);
  config.pad_clearance_tries = 0;
  const GraspPlans rings = GraspPlanner(DefaultCellPlanner(), config).Plan(candidates, frame, Home());
  EXPECT_FALSE(rings.ok()) << rings.plans.front().p_RS.transpose();
  EXPECT_NE(rings.message.find("pad M"), std::string::npos) << rings.message;
}

TEST(GraspPlannerTest, ASmallPadInAPocketMovesTowardsItsMiddle) {
  const auto frame = std::make_shared<const plants::CameraFrame>(PocketFrame());
  GraspPlannerConfig config;
  config.gripper = GripperPolicy::kSuctionOnly;
  config.pad = PadPolicy::kMedium;
  perception::GraspCandidates candidates;
  // 8 mm off the pocket's middle line: the 10 mm pad fits there, but the 30 mm room it wants
  // around it would reach the wall 17 mm from the middle.
  const Eigen::Vector2d uv = PixelOf(*frame, {0.6, 0.308, 0.006});
  candidates.suction.push_back({true, uv.x(), uv.y(), 0.9});
  const GraspPlans plans = GraspPlanner(DefaultCellPlanner(), config).Plan(candidates, frame, Home());
  ASSERT_TRUE(plans.ok()) << plans.message;
  EXPECT_EQ(plans.plans.front().pad, plants::PadSize::kMedium);
  EXPECT_LT(std::abs(plans.plans.front().p_RS.y() - 0.3), 0.0045);  // moved towards the middle
  // Without it the pad stays where it was proposed.
  config.small_pad_room_radius = 0.0;
  const GraspPlans plain = GraspPlanner(DefaultCellPlanner(), config).Plan(candidates, frame, Home());
  ASSERT_TRUE(plain.ok()) << plain.message;
  EXPECT_NEAR(plain.plans.front().p_RS.y(), 0.308, 0.002);
}

// A 20 x 20 mm post (like the motor): the vacuum pad, 45 mm beside the jaw and 10 mm lower than
// its fingertips, stays clear of it.
TEST(GraspPlannerTest, PlansAJawPickAcrossTheBox) {
  const auto frame = std::make_shared<const plants::CameraFrame>(BoxFrame(0.02));
  GraspPlannerConfig config;
  config.gripper = GripperPolicy::kJawOnly;
  const GraspPlanner planner(DefaultCellPlanner(), config);
  perception::GraspCandidates candidates;
  const Eigen::Vector2d uv = PixelOf(*frame, {0.6, 0.3, 0.03});
  // Closing across the box's 20 mm (R's y): in the image of a camera looking down with x_C = x_R,
  // y_C = -y_R, that is the v direction.
  const double width_px = 0.02 * frame->intrinsics.fx() / 0.45;
  candidates.grasp.push_back({true, uv.x(), uv.y(), M_PI / 2, width_px, 0.8});
  candidates.suction.push_back({true, uv.x(), uv.y(), 0.99});  // ignored: jaw-only
  const GraspPlans plans = planner.Plan(candidates, frame, Home());
  ASSERT_TRUE(plans.ok()) << plans.message;
  const GraspPlan& plan = plans.plans.front();
  EXPECT_EQ(plan.tool, GraspTool::kJaw);
  // Fully open: nothing beside the box.
  EXPECT_NEAR(plan.jaw_opening_m, config.jaw_max_opening, 1e-12);
  // Fingers go down beside the box (30 mm tall) as far as the vacuum pad beside them, its lip
  // 10 mm below their tips, stays jaw_floor_clearance above the table: 17 of the 20 mm.
  EXPECT_NEAR(plan.grip_depth_m, 0.03 - 0.01 - config.jaw_floor_clearance, 1e-3);
  const Eigen::Isometry3d X_RS = DefaultCellPlanner()->CalcFramePose("tcp_s", plan.approach.back());
  EXPECT_NEAR(X_RS.translation().z(), config.jaw_floor_clearance, 1e-3);
  // The fingers close along the tcp's y axis: that must be R's y (either sign).
  EXPECT_GT(std::abs(plan.X_RT.linear().col(1).y()), 0.99) << plan.X_RT.linear();
}

// Across the 60 mm box the pad would land on the box's end (it reaches 30 to 60 mm from the jaw's
// centre along the box) at any half-turn: the depth check refuses it, naming the pad.
TEST(GraspPlannerTest, RefusesAJawPickWhereThePadWouldHitThePart) {
  const auto frame = std::make_shared<const plants::CameraFrame>(BoxFrame(0.06));
  GraspPlannerConfig config;
  config.gripper = GripperPolicy::kJawOnly;
  perception::GraspCandidates candidates;
  const Eigen::Vector2d uv = PixelOf(*frame, {0.6, 0.3, 0.03});
  candidates.grasp.push_back({true, uv.x(), uv.y(), M_PI / 2, 0.02 * frame->intrinsics.fx() / 0.45, 0.8});
  const GraspPlans plans = GraspPlanner(DefaultCellPlanner(), config).Plan(candidates, frame, Home());
  ASSERT_FALSE(plans.ok());
  EXPECT_NE(plans.message.find("vacuum_pad_link would be"), std::string::npos) << plans.message;
}

// Near either end of an 80 mm bar the jaw grips across it with the pad beside the fingers
// beyond the near end: turned the other way, the pad (10 mm below the fingertips) would land on
// the bar. Whichever half-turn the closing direction gives first, the planner takes the one the
// pad has room at.
TEST(GraspPlannerTest, TheJawTurnsHalfATurnToPutThePadBesideTheNearEnd) {
  const auto frame = std::make_shared<const plants::CameraFrame>(BoxFrame(0.08, 0.02));
  GraspPlannerConfig config;
  config.gripper = GripperPolicy::kJawOnly;
  config.jaw_angle_step = 0.0;  // the proposed closing direction only (15 deg off, the pad clears the bar too)
  const GraspPlanner planner(DefaultCellPlanner(), config);
  for (const double end : {1.0, -1.0}) {
    const double x = 0.6 + end * 0.025;  // 15 mm from the end
    const Eigen::Vector2d uv = PixelOf(*frame, {x, 0.3, 0.03});
    perception::GraspCandidates candidates;
    candidates.grasp.push_back({true, uv.x(), uv.y(), M_PI / 2, 0.02 * frame->intrinsics.fx() / 0.45, 0.8});
    const GraspPlans plans = planner.Plan(candidates, frame, Home());
    ASSERT_TRUE(plans.ok()) << "end " << end << ": " << plans.message;
    const GraspPlan& plan = plans.plans.front();
    const Eigen::Vector3d pad = DefaultCellPlanner()->CalcFramePose("tcp_s", plan.approach.back()).translation();
    EXPECT_GT(end * (pad.x() - 0.6), 0.04 + 0.015) << "end " << end << ": the pad is over the bar at " << pad.transpose();
    EXPECT_GT(plan.grip_depth_m, 0.01) << "end " << end;
  }
}

// A capture 0.45 m above a 20 x 20 x 30 mm post standing on the floor of the cell's bin at
// (0.75, y), the bin's +y wall (inner face y = 0.2, top z = 0.21) beside it: exact depth of the
// post, the wall and the floor (axis-aligned boxes, the nearest hit along each pixel's ray).
plants::CameraFrame PostByTheWallFrame(double y, double length = 0.02) {
  struct Box {
    Eigen::Vector3d lo, hi;
  };
  const std::vector<Box> boxes = {{{0.74, y - 0.5 * length, 0.01}, {0.76, y + 0.5 * length, 0.04}},  // the post
                                  {{0.44, 0.2, 0.0}, {1.06, 0.21, 0.21}},             // the wall
                                  {{0.44, -0.21, 0.0}, {1.06, 0.21, 0.01}}};          // the floor
  plants::CameraFrame frame;
  frame.intrinsics = perception::CameraIntrinsics::RealSenseD435iDepth640x480();
  frame.X_RC = LookingDown(Eigen::Vector3d(0.75, y, 0.04 + 0.45));
  frame.depth = perception::DepthImage(frame.intrinsics.width(), frame.intrinsics.height());
  for (int v = 0; v < frame.depth.height(); ++v) {
    for (int u = 0; u < frame.depth.width(); ++u) {
      const Eigen::Vector3d ray = frame.X_RC.linear() * frame.intrinsics.RayAtUnitDepth(u, v);  // z_C = 1
      const Eigen::Vector3d o = frame.X_RC.translation();
      double nearest = INFINITY;
      for (const Box& b : boxes) {  // slab test
        double enter = 0.0, leave = INFINITY;
        for (int i = 0; i < 3; ++i) {
          if (std::abs(ray[i]) < 1e-12) {
            if (o[i] < b.lo[i] || o[i] > b.hi[i]) enter = INFINITY;
            continue;
          }
          const double t0 = (b.lo[i] - o[i]) / ray[i], t1 = (b.hi[i] - o[i]) / ray[i];
          enter = std::max(enter, std::min(t0, t1));
          leave = std::min(leave, std::max(t0, t1));
        }
        if (enter <= leave) nearest = std::min(nearest, enter);
      }
      frame.depth.set(u, v, std::isfinite(nearest) ? static_cast<float>(nearest) : 0.0f);
    }
  }
  return frame;
}

// A 20 x 44 mm post 60 mm (centre) from the bin's wall, its long side towards it: the jaw can
// close only across the 20 mm, so the gripper body's 120 mm side faces the wall and, upright,
// reaches into it. Tilted 20 deg about the closing axis, through the grip, the body leans away
// and the fingers still close on the post's two sides at the same point.
TEST(GraspPlannerTest, TheJawLeansAwayFromAWallItCannotGripBesideUpright) {
  const double y = 0.2 - 0.06;
  const auto frame = std::make_shared<const plants::CameraFrame>(PostByTheWallFrame(y, 0.044));
  GraspPlannerConfig config;
  config.gripper = GripperPolicy::kJawOnly;
  const Eigen::Vector2d uv = PixelOf(*frame, {0.75, y, 0.04});
  const Eigen::Vector2d along = PixelOf(*frame, {0.76, y, 0.04}) - uv;
  perception::GraspCandidates candidates;
  candidates.grasp.push_back({true, uv.x(), uv.y(), std::atan2(along.y(), along.x()), 0.02 * frame->intrinsics.fx() / 0.45, 0.8});
  const GraspPlans plans = GraspPlanner(DefaultCellPlanner(), config).Plan(candidates, frame, Home());
  ASSERT_TRUE(plans.ok()) << plans.message;
  const GraspPlan& plan = plans.plans.front();
  const Eigen::Vector3d approach = plan.X_RT.linear().col(2);  // tcp z: from the body towards the part
  EXPECT_NEAR(std::acos(-approach.z()), config.jaw_max_tilt, 1e-6);
  EXPECT_GT(approach.y(), 0.3) << "the body does not lean away from the wall: " << approach.transpose();
  EXPECT_GT(std::abs(plan.X_RT.linear().col(1).x()), 1.0 - 1e-9) << "the fingers no longer close along R's x";
  EXPECT_LT((plan.X_RT.translation().head<2>() - Eigen::Vector2d(0.75, y)).norm(), 0.001);
  config.jaw_max_tilt = 0.0;
  const GraspPlans upright = GraspPlanner(DefaultCellPlanner(), config).Plan(candidates, frame, Home());
  EXPECT_FALSE(upright.ok()) << "the upright jaw was planned";
}

// A candidate 10 mm from the edge of a 60 x 60 mm top: the 30 mm pad does not fit there, but a
// few millimetres inwards; the planner moves it there rather than taking the 10 mm pad.
TEST(GraspPlannerTest, MovesTheLargePadInwardsWhereItFits) {
  const auto frame = std::make_shared<const plants::CameraFrame>(BoxFrame(0.06, 0.06));
  GraspPlannerConfig config;
  config.gripper = GripperPolicy::kSuctionOnly;
  perception::GraspCandidates candidates;
  const Eigen::Vector2d uv = PixelOf(*frame, {0.62, 0.3, 0.03});  // 10 mm from the +x edge
  candidates.suction.push_back({true, uv.x(), uv.y(), 0.9});
  const GraspPlans plans = GraspPlanner(DefaultCellPlanner(), config).Plan(candidates, frame, Home());
  ASSERT_TRUE(plans.ok()) << plans.message;
  const GraspPlan& plan = plans.plans.front();
  EXPECT_EQ(plan.pad, plants::PadSize::kLarge);
  // Its rim (15 mm + the 1.5 mm margin) lies on the top now, and it moved no farther than the
  // search reaches.
  EXPECT_LE(plan.p_RS.x(), 0.62 - 0.002);
  EXPECT_LE(std::abs(plan.p_RS.x() - 0.6) + 0.015 + config.rim_margin, 0.03 + 0.0015);
  EXPECT_LE((plan.p_RS - Eigen::Vector3d(0.62, 0.3, 0.03)).norm(), config.pad_search_radius + 0.002);
  // Without the search the same candidate gets the 10 mm pad.
  config.pad_search_radius = 0.0;
  const GraspPlans unsearched = GraspPlanner(DefaultCellPlanner(), config).Plan(candidates, frame, Home());
  ASSERT_TRUE(unsearched.ok()) << unsearched.message;
  EXPECT_EQ(unsearched.plans.front().pad, plants::PadSize::kMedium);
}

// Two candidates: the better one fits only the 10 mm pad (on the 20 mm wide box), the other the
// 30 mm pad (on a 60 x 60 mm box beside it). The large pad's plan comes first (pad_weight_medium).
TEST(GraspPlannerTest, RanksACandidateTheLargePadFitsFirst) {
  plants::CameraFrame two = BoxFrame(0.06, 0.02);
  const plants::CameraFrame big = BoxFrame(0.06, 0.06);
  // Paste the big box 80 mm along +y into the frame (its pixels, shifted by that offset).
  const Eigen::Vector2d shift = PixelOf(two, {0.6, 0.38, 0.03}) - PixelOf(two, {0.6, 0.3, 0.03});
  for (int v = 0; v < two.depth.height(); ++v) {
    for (int u = 0; u < two.depth.width(); ++u) {
      const int su = u - static_cast<int>(std::lround(shift.x())), sv = v - static_cast<int>(std::lround(shift.y()));
      if (big.depth.Contains(su, sv) && big.depth(su, sv) < two.depth(u, v) - 0.01f) two.depth.set(u, v, big.depth(su, sv));
    }
  }
  const auto frame = std::make_shared<const plants::CameraFrame>(two);
  GraspPlannerConfig config;
  config.gripper = GripperPolicy::kSuctionOnly;
  perception::GraspCandidates candidates;
  const Eigen::Vector2d narrow = PixelOf(*frame, {0.6, 0.3, 0.03}), wide = PixelOf(*frame, {0.6, 0.38, 0.03});
  candidates.suction.push_back({true, narrow.x(), narrow.y(), 0.9});
  candidates.suction.push_back({true, wide.x(), wide.y(), 0.7});
  const GraspPlans plans = GraspPlanner(DefaultCellPlanner(), config).Plan(candidates, frame, Home());
  ASSERT_TRUE(plans.ok()) << plans.message;
  ASSERT_EQ(plans.plans.size(), 2u) << (plans.rejected.empty() ? "" : plans.rejected.front());
  EXPECT_EQ(plans.plans[0].pad, plants::PadSize::kLarge);
  EXPECT_EQ(plans.plans[0].candidate, 1);
  EXPECT_NEAR(plans.plans[0].score, 0.7, 1e-9);
  EXPECT_EQ(plans.plans[1].pad, plants::PadSize::kMedium);
  EXPECT_NEAR(plans.plans[1].score, 0.9 * config.pad_weight_medium, 1e-9);
}

// A cylinder of radius r (28 mm: the motor's body), 35 mm long, lying on the table at
// (0.6, 0.3), its axis along R's y: exact depth from the camera 0.45 m above its top.
plants::CameraFrame CylinderFrame(double r = 0.014) {
  plants::CameraFrame frame;
  frame.intrinsics = perception::CameraIntrinsics::RealSenseD435iDepth640x480();
  frame.X_RC = LookingDown(Eigen::Vector3d(0.6, 0.3, 2 * r + 0.45));
  frame.depth = perception::DepthImage(frame.intrinsics.width(), frame.intrinsics.height());
  for (int v = 0; v < frame.depth.height(); ++v) {
    for (int u = 0; u < frame.depth.width(); ++u) {
      const Eigen::Vector3d ray = frame.X_RC.linear() * frame.intrinsics.RayAtUnitDepth(u, v);  // z_C = 1
      const Eigen::Vector3d o = frame.X_RC.translation();
      double s = (0.0 - o.z()) / ray.z();  // the table
      // (x - 0.6)^2 + (z - r)^2 = r^2 along o + s ray: the nearer root, within the length.
      const double dx = o.x() - 0.6, dz = o.z() - r;
      const double a = ray.x() * ray.x() + ray.z() * ray.z(), b = 2 * (dx * ray.x() + dz * ray.z());
      const double c = dx * dx + dz * dz - r * r, disc = b * b - 4 * a * c;
      if (disc >= 0.0) {
        const double hit = (-b - std::sqrt(disc)) / (2 * a);
        if (std::abs(o.y() + hit * ray.y() - 0.3) < 0.0175) s = hit;
      }
      frame.depth.set(u, v, static_cast<float>(s));
    }
  }
  return frame;
}

// Proposed across the cylinder at 45 deg (39.6 mm: the fingers land on it) and with a wrong
// width: the planner turns the jaw across the axis, where the depth image shows it 28 mm wide,
// and opens it fully. Without the angle search the same candidate is refused.
TEST(GraspPlannerTest, TurnsTheJawAcrossALyingCylinderAndMeasuresItsWidth) {
  const auto frame = std::make_shared<const plants::CameraFrame>(CylinderFrame());
  GraspPlannerConfig config;
  config.gripper = GripperPolicy::kJawOnly;
  const Eigen::Vector3d top(0.6, 0.3, 0.028);
  const Eigen::Vector2d uv = PixelOf(*frame, top);
  const Eigen::Vector2d along = PixelOf(*frame, top + 0.01 * Eigen::Vector3d(M_SQRT1_2, M_SQRT1_2, 0.0)) - uv;
  perception::GraspCandidates candidates;
  candidates.grasp.push_back({true, uv.x(), uv.y(), std::atan2(along.y(), along.x()), 10.0, 0.9});
  const GraspPlans plans = GraspPlanner(DefaultCellPlanner(), config).Plan(candidates, frame, Home());
  ASSERT_TRUE(plans.ok()) << plans.message;
  const GraspPlan& plan = plans.plans.front();
  const Eigen::Vector3d closing = plan.X_RT.linear().col(1);  // the fingers close along tcp's y
  // Within an angle step of the cross-section (a 15 deg chord, 29 mm, counts as narrow as 28 mm).
  EXPECT_LT(std::abs(closing.y()), std::sin(config.jaw_angle_step + 1e-6)) << closing.transpose();
  EXPECT_NEAR(plan.jaw_opening_m, config.jaw_max_opening, 1e-12);
  EXPECT_GT(plan.grip_depth_m, 0.01);
  config.jaw_angle_step = 0.0;
  const GraspPlans fixed = GraspPlanner(DefaultCellPlanner(), config).Plan(candidates, frame, Home());
  EXPECT_EQ(fixed.status, GraspPlans::Status::kNoFeasible) << "the oblique jaw was planned";
}

// The 10 mm pad on top of a lying 24 mm cylinder: its rim, checked 6.5 mm out, lies 1.9 mm below
// the tangent plane across the axis and on it along the axis. The plant's seal test fits a
// plane to the rim (within 2 mm: a lip seals on that), so the planner measures the rim from the
// plane through its median point too; from the tangent plane, 7 rim points missed.
TEST(GraspPlannerTest, TheSmallPadFitsOnACurvedSideItsLipSealsOn) {
  const auto frame = std::make_shared<const plants::CameraFrame>(CylinderFrame(0.012));
  GraspPlannerConfig config;
  config.gripper = GripperPolicy::kSuctionOnly;
  config.min_pad_holding_force = 5.0;  // the 6 mm pad is out, as in the pick diagram
  config.pad_search_radius = 0.0;      // the pad at the candidate, or nowhere
  const Eigen::Vector3d top(0.6, 0.3, 0.024);
  const Eigen::Vector2d uv = PixelOf(*frame, top);
  perception::GraspCandidates candidates;
  candidates.suction.push_back({true, uv.x(), uv.y(), 0.9});
  const GraspPlans plans = GraspPlanner(DefaultCellPlanner(), config).Plan(candidates, frame, Home());
  ASSERT_TRUE(plans.ok()) << plans.message;
  EXPECT_EQ(plans.plans.front().pad, plants::PadSize::kMedium);
  EXPECT_NEAR(plans.plans.front().p_RS.z(), 0.024, 0.001);
  // A step is not a curve: the same pad half on a box top and half on the table beyond its edge.
  const auto step = std::make_shared<const plants::CameraFrame>(BoxFrame(0.06, 0.02));
  const Eigen::Vector2d edge = PixelOf(*step, Eigen::Vector3d(0.6, 0.3 + 0.008, 0.03));
  perception::GraspCandidates on_edge;
  on_edge.suction.push_back({true, edge.x(), edge.y(), 0.9});
  config.pad = PadPolicy::kMedium;
  const GraspPlans refused = GraspPlanner(DefaultCellPlanner(), config).Plan(on_edge, step, Home());
  EXPECT_FALSE(refused.ok()) << "a pad over the box's edge was planned";
}

// The operator touched one end of a 120 x 40 mm box top; the candidate lies 60 mm off, at its
// other end: farther than max_roi_distance, but on the touched surface. Cut in two by a 10 mm gap
// (two parts side by side, at one height), the same candidate is on a neighbour and refused.
// A 120 x 40 mm box top, and the same cut in two by a 10 mm gap at x = 0.6 (two neighbours).
plants::CameraFrame SplitBoxFrame() {
  plants::CameraFrame split = BoxFrame(0.12, 0.04);
  for (int v = 0; v < split.depth.height(); ++v) {
    for (int u = 0; u < split.depth.width(); ++u) {
      const Eigen::Vector3d p = perception::PixelToRobotPoint(u, v, split.depth(u, v), split.X_RC, split.intrinsics);
      if (std::abs(p.x() - 0.6) < 0.005 && p.z() > 0.02) split.depth.set(u, v, 0.48f);  // the table through the gap
    }
  }
  return split;
}

TEST(GraspPlannerTest, AcceptsAFarCandidateOnTheTouchedSurfaceOnly) {
  GraspPlannerConfig config;
  config.gripper = GripperPolicy::kSuctionOnly;
  config.touched_point_fallback = false;  // the proposed candidate alone
  const GraspPlanner planner(DefaultCellPlanner(), config);
  const plants::CameraFrame whole = BoxFrame(0.12, 0.04);
  const plants::CameraFrame split = SplitBoxFrame();
  const Eigen::Vector2d touched = PixelOf(whole, {0.57, 0.3, 0.03});
  const Eigen::Vector2d uv = PixelOf(whole, {0.63, 0.3, 0.03});
  perception::GraspCandidates candidates;
  candidates.suction.push_back({true, uv.x(), uv.y(), 0.9});
  ASSERT_GT(0.06, config.max_roi_distance);
  const GraspPlans on_surface =
      planner.Plan(candidates, std::make_shared<const plants::CameraFrame>(whole), Home(), touched);
  ASSERT_TRUE(on_surface.ok()) << on_surface.message;
  EXPECT_LT((on_surface.plans.front().p_RS - Eigen::Vector3d(0.63, 0.3, 0.03)).norm(), 0.002);
  const GraspPlans neighbour =
      planner.Plan(candidates, std::make_shared<const plants::CameraFrame>(split), Home(), touched);
  EXPECT_EQ(neighbour.status, GraspPlans::Status::kNoFeasible);
  ASSERT_EQ(neighbour.rejected.size(), 1u);
  EXPECT_NE(neighbour.rejected.front().find("not on the touched surface"), std::string::npos) << neighbour.rejected.front();
  // Beyond max_roi_surface_distance even the same surface is refused.
  GraspPlannerConfig near = config;
  near.max_roi_surface_distance = 0.05;
  EXPECT_EQ(GraspPlanner(DefaultCellPlanner(), near)
                .Plan(candidates, std::make_shared<const plants::CameraFrame>(whole), Home(), touched)
                .status,
            GraspPlans::Status::kNoFeasible);
}

// The network's only candidate lies on the neighbour: the touched point itself is planned.
TEST(GraspPlannerTest, FallsBackToTheTouchedPointWhenNoProposalIsUsable) {
  GraspPlannerConfig config;
  config.gripper = GripperPolicy::kSuctionOnly;
  const GraspPlanner planner(DefaultCellPlanner(), config);
  const auto split = std::make_shared<const plants::CameraFrame>(SplitBoxFrame());
  const Eigen::Vector2d touched = PixelOf(*split, {0.57, 0.3, 0.03});
  const Eigen::Vector2d neighbour = PixelOf(*split, {0.63, 0.3, 0.03});
  perception::GraspCandidates candidates;
  candidates.suction.push_back({true, neighbour.x(), neighbour.y(), 0.9});
  const GraspPlans plans = planner.Plan(candidates, split, Home(), touched);
  ASSERT_TRUE(plans.ok()) << plans.message;
  ASSERT_EQ(plans.plans.size(), 1u);
  EXPECT_EQ(plans.plans.front().candidate, -1);
  EXPECT_EQ(plans.plans.front().score, 0.0);
  EXPECT_LT((plans.plans.front().p_RS - Eigen::Vector3d(0.57, 0.3, 0.03)).norm(), 0.002);
  ASSERT_EQ(plans.rejected.size(), 1u);
  EXPECT_NE(plans.rejected.front().find("not on the touched surface"), std::string::npos);
  // A proposal at the touched pixel is not planned twice; without a touch there is no fallback.
  candidates.suction.push_back({true, touched.x() + 1.0, touched.y(), 0.5});
  const GraspPlans proposed = planner.Plan(candidates, split, Home(), touched);
  ASSERT_EQ(proposed.plans.size(), 1u);
  EXPECT_EQ(proposed.plans.front().candidate, 1);
  candidates.suction.pop_back();
  const GraspPlans untouched = planner.Plan(candidates, split, Home());
  ASSERT_EQ(untouched.plans.size(), 1u);
  EXPECT_EQ(untouched.plans.front().candidate, 0);
}

// With the floor's height known, a candidate on it (beside the box) is refused, the box top is not.
TEST(GraspPlannerTest, RefusesACandidateOnTheBinFloor) {
  const auto frame = std::make_shared<const plants::CameraFrame>(BoxFrame());
  GraspPlannerConfig config;
  config.gripper = GripperPolicy::kSuctionOnly;
  config.floor_z = 0.0;  // the table of BoxFrame
  const GraspPlanner planner(DefaultCellPlanner(), config);
  perception::GraspCandidates candidates;
  const Eigen::Vector2d floor = PixelOf(*frame, {0.6, 0.36, 0.0});
  candidates.suction.push_back({true, floor.x(), floor.y(), 0.9});
  const GraspPlans refused = planner.Plan(candidates, frame, Home());
  EXPECT_EQ(refused.status, GraspPlans::Status::kNoFeasible);
  ASSERT_EQ(refused.rejected.size(), 1u);
  EXPECT_NE(refused.rejected.front().find("on the bin floor"), std::string::npos) << refused.rejected.front();
  const Eigen::Vector2d top = PixelOf(*frame, {0.6, 0.3, 0.03});
  candidates.suction.push_back({true, top.x(), top.y(), 0.8});
  const GraspPlans taken = planner.Plan(candidates, frame, Home());
  ASSERT_TRUE(taken.ok()) << taken.message;
  EXPECT_EQ(taken.plans.front().candidate, 1);
  // Unknown (NaN, the default), the floor is a surface like any other.
  EXPECT_TRUE(std::isnan(GraspPlannerConfig{}.floor_z));
}

TEST(GraspPlannerTest, ReportsDroppedFramesMissingCandidatesAndUnreachableOnes) {
  const GraspPlanner planner(DefaultCellPlanner());
  auto dropped = std::make_shared<plants::CameraFrame>(BoxFrame());
  dropped->depth = perception::DepthImage(1, 1);
  EXPECT_EQ(planner.Plan({}, dropped, Home()).status, GraspPlans::Status::kNoFrame);
  const auto frame = std::make_shared<const plants::CameraFrame>(BoxFrame());
  EXPECT_EQ(planner.Plan({}, frame, Home()).status, GraspPlans::Status::kNoCandidates);
  perception::GraspCandidates outside;
  outside.suction.push_back({true, -50.0, 10.0, 0.5});
  const GraspPlans none = planner.Plan(outside, frame, Home());
  EXPECT_EQ(none.status, GraspPlans::Status::kNoFeasible);
  ASSERT_EQ(none.rejected.size(), 1u);
  EXPECT_NE(none.rejected.front().find("suction candidate 0"), std::string::npos) << none.rejected.front();
}

TEST(GraspPlannerTest, IsABlockWithPorts) {
  const GraspPlanner planner(DefaultCellPlanner());
  systems::testing::PortHarness h(planner);
  h.Fix("candidates", perception::GraspCandidates{}).Fix(plants::port_names::kCameraFrame, BoxFrame());
  h.Fix("q", Eigen::VectorXd(Home()));
  EXPECT_EQ(h.Eval<GraspPlans>("plans").status, GraspPlans::Status::kNoCandidates);
}

TEST(GraspPlannerTest, RejectsBadConfig) {
  GraspPlannerConfig config;
  config.pad_min_inlier_share = 0.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(GraspPlanner(DefaultCellPlanner(), config), std::invalid_argument,
                                  "pad_min_inlier_share");
  config = GraspPlannerConfig{};
  config.max_plans = 0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(GraspPlanner(DefaultCellPlanner(), config), std::invalid_argument, "max_plans");
  config = GraspPlannerConfig{};
  config.max_roi_surface_distance = -0.01;
  TRACEPICK_EXPECT_THROWS_MESSAGE(GraspPlanner(DefaultCellPlanner(), config), std::invalid_argument,
                                  "max_roi_surface_distance");
  config = GraspPlannerConfig{};
  config.jaw_max_tilt = 0.7;
  TRACEPICK_EXPECT_THROWS_MESSAGE(GraspPlanner(DefaultCellPlanner(), config), std::invalid_argument, "jaw_max_tilt");
  config = GraspPlannerConfig{};
  config.pad_search_directions = 0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(GraspPlanner(DefaultCellPlanner(), config), std::invalid_argument,
                                  "pad_search_directions must be >= 1");
  config = GraspPlannerConfig{};
  config.pad_clearance_tries = -1;
  TRACEPICK_EXPECT_THROWS_MESSAGE(GraspPlanner(DefaultCellPlanner(), config), std::invalid_argument,
                                  "pad_clearance_tries must be >= 0");
  config = GraspPlannerConfig{};
  config.jaw_angle_step = -0.1;
  TRACEPICK_EXPECT_THROWS_MESSAGE(GraspPlanner(DefaultCellPlanner(), config), std::invalid_argument, "jaw_angle_step");
  config = GraspPlannerConfig{};
  config.floor_z = INFINITY;
  TRACEPICK_EXPECT_THROWS_MESSAGE(GraspPlanner(DefaultCellPlanner(), config), std::invalid_argument, "floor_z");
  config = GraspPlannerConfig{};
  config.surface_region.max_step = 0.0f;
  TRACEPICK_EXPECT_THROWS_MESSAGE(GraspPlanner(DefaultCellPlanner(), config), std::invalid_argument, "max_step");
  TRACEPICK_EXPECT_THROWS_MESSAGE(GraspPlanner(nullptr), std::invalid_argument, "null");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseGripperPolicy("both"), std::invalid_argument, "suction-only");
  EXPECT_EQ(ParseGripperPolicy("jaw-only"), GripperPolicy::kJawOnly);
  EXPECT_EQ(ParsePadPolicy("M"), PadPolicy::kMedium);
}

}  // namespace
}  // namespace tracepick::pick
