#include "tracepick/systems/pick/pick_sequencer.h"

#include <cmath>

#include <gtest/gtest.h>

#include "pick_cell_fixture.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/framework/testing/port_harness.h"
#include "tracepick/systems/tracepen/pen_roi_projector.h"
#include "tracepick/systems/tracepen/pen_types.h"

namespace tracepick::pick {
namespace {

using systems::testing::PortHarness;
using testing::DefaultCellPlanner;

motion::Vector6d Home() {
  motion::Vector6d q;
  q << 0.0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0.0;
  return q;
}

PickSequencerConfig Config() {
  PickSequencerConfig config;
  config.ready_q = Home();  // already there: no ready motion
  config.touch_timeout = 1.0;
  config.max_touches = 2;
  return config;
}

// The sequencer at its ports, with the arm resting at home and the trajectory idle.
struct Rig {
  explicit Rig(PickSequencerConfig config = Config()) : sequencer(DefaultCellPlanner(), config), h(sequencer) {
    h.Fix(plants::port_names::kJointPosition, Eigen::VectorXd(Home()));
    h.Fix(plants::port_names::kGripperState, plants::GripperState{});
    h.Fix("motion_status", JointMotionStatus{});
    h.Fix("grasp_plans", GraspPlans{});
    h.Fix("pen_roi", tracepen::PenRoi{});
    Touch(0, false);
  }
  void Touch(std::int64_t sequence, bool valid) {
    h.Fix("pen_touch", tracepen::PenTouch{sequence, 0.0, Eigen::Isometry3d::Identity()});
    h.Fix("pen_tracking", tracepen::PenTracking{valid, valid ? "ok" : "occluded"});
  }
  void StepAt(double t) {
    h.SetTime(t);
    h.UnrestrictedUpdate();
  }
  const PickOutcome& outcome() { return h.Eval<PickOutcome>("outcome"); }
  PickSequencer sequencer;
  PortHarness h;
};

TEST(PickSequencerTest, RequestsATouchAndLatchesItsPose) {
  Rig rig;
  EXPECT_EQ(rig.h.Eval<std::int64_t>("touch_request"), 0);
  rig.StepAt(0.0);
  EXPECT_EQ(rig.h.Eval<std::int64_t>("touch_request"), 1);
  EXPECT_EQ(rig.outcome().phase, PickPhase::kWaitTouch);
  EXPECT_EQ(rig.h.Eval<JointMotionRequest>("motion_request").sequence, 0u);  // at the ready pose already
  Eigen::Isometry3d X_PT = Eigen::Isometry3d::Identity();
  X_PT.translation() = Eigen::Vector3d(0.7, 0.05, 0.1);
  rig.h.Fix("pen_touch", tracepen::PenTouch{1, 0.5, X_PT});
  rig.h.Fix("pen_tracking", tracepen::PenTracking{true, "ok"});
  rig.StepAt(0.5);
  EXPECT_EQ(rig.outcome().phase, PickPhase::kMoveToView);
  EXPECT_TRUE(rig.h.Eval<Eigen::Isometry3d>("touch_pose").isApprox(X_PT));
  // The next update plans the camera move above the touched point (pen_roi now sees it).
  tracepen::PenRoi roi;
  roi.p_R = Eigen::Vector3d(0.7, 0.05, 0.1);
  rig.h.Fix("pen_roi", roi);
  rig.StepAt(0.502);
  const auto& request = rig.h.Eval<JointMotionRequest>("motion_request");
  EXPECT_EQ(request.sequence, 1u);
  ASSERT_FALSE(request.waypoints.empty());
  const Eigen::Isometry3d X_RC = DefaultCellPlanner()->CalcFramePose("tcp_c", request.waypoints.back());
  EXPECT_LT((X_RC.translation() - Eigen::Vector3d(0.7, 0.05, 0.1 + 0.45)).norm(), 1e-6);
  EXPECT_LT(X_RC.linear().col(2).z(), -0.999);  // looking down
}

TEST(PickSequencerTest, LostTrackingAsksAgainThenFails) {
  Rig rig;
  rig.StepAt(0.0);
  rig.Touch(1, false);
  rig.StepAt(0.1);
  EXPECT_EQ(rig.h.Eval<std::int64_t>("touch_request"), 2);  // another touch
  EXPECT_FALSE(rig.outcome().done);
  rig.Touch(2, false);
  rig.StepAt(0.2);
  ASSERT_TRUE(rig.outcome().done);
  EXPECT_EQ(rig.outcome().cause, PickCause::kPenTrackingLost);
  EXPECT_NE(rig.outcome().message.find("occluded"), std::string::npos) << rig.outcome().message;
  EXPECT_STREQ(PickCauseName(rig.outcome().cause), "pen_tracking_lost");
}

TEST(PickSequencerTest, NoTouchEndsInAPenTimeout) {
  Rig rig;
  rig.StepAt(0.0);
  rig.StepAt(0.9);
  EXPECT_FALSE(rig.outcome().done);
  rig.StepAt(1.1);
  ASSERT_TRUE(rig.outcome().done);
  EXPECT_EQ(rig.outcome().cause, PickCause::kPenTimeout);
  EXPECT_NEAR(rig.outcome().cycle_time(), 1.1, 1e-12);
  // Done is final: later updates change nothing.
  rig.StepAt(5.0);
  EXPECT_NEAR(rig.outcome().end_time, 1.1, 1e-12);
}

void FinishMotion(Rig* rig) {
  JointMotionStatus done;
  done.sequence = rig->h.Eval<JointMotionRequest>("motion_request").sequence;
  done.state = JointMotionStatus::State::kDone;
  rig->h.Fix("motion_status", done);
}

// The latest motion request started at t and runs for another second.
void StillMoving(Rig* rig, double t) {
  JointMotionStatus moving;
  moving.sequence = rig->h.Eval<JointMotionRequest>("motion_request").sequence;
  moving.state = JointMotionStatus::State::kMoving;
  moving.start_time = t;
  moving.duration = 1.0;
  rig->h.Fix("motion_status", moving);
}

// The camera position at the end of the latest motion request.
Eigen::Vector3d RequestedCameraPosition(Rig* rig) {
  const JointMotionRequest& request = rig->h.Eval<JointMotionRequest>("motion_request");
  EXPECT_FALSE(request.waypoints.empty());
  if (request.waypoints.empty()) return Eigen::Vector3d::Constant(NAN);
  return DefaultCellPlanner()->CalcFramePose("tcp_c", request.waypoints.back()).translation();
}

// The touched point of DriveThroughTheCapture.
const Eigen::Vector3d kTouchedPoint(0.7, 0.05, 0.1);

// From the move to a view: its motion, the settle and a capture that takes `plans`; returns
// where the view motion put the camera.
Eigen::Vector3d DriveThroughTheView(Rig* rig, double* t, const GraspPlans& plans) {
  EXPECT_EQ(rig->outcome().phase, PickPhase::kMoveToView) << rig->outcome().message;
  rig->StepAt(*t += 0.002);  // requests the view motion
  const Eigen::Vector3d p_C = RequestedCameraPosition(rig);
  FinishMotion(rig);
  rig->StepAt(*t += 0.002);  // -> settle
  rig->h.Fix("grasp_plans", plans);
  rig->StepAt(*t += 1.0);    // -> capture
  rig->StepAt(*t += 0.002);  // the plans are taken
  return p_C;
}

// Drives the rig through touch, view and settle to a capture that takes `plans`; returns where
// the view motion put the camera.
Eigen::Vector3d DriveThroughTheCapture(Rig* rig, double* t, const GraspPlans& plans) {
  rig->StepAt(*t);  // asks for a touch
  Eigen::Isometry3d X_PT = Eigen::Isometry3d::Identity();
  X_PT.translation() = kTouchedPoint;
  rig->h.Fix("pen_touch", tracepen::PenTouch{1, *t, X_PT});
  rig->h.Fix("pen_tracking", tracepen::PenTracking{true, "ok"});
  tracepen::PenRoi roi;
  roi.p_R = X_PT.translation();
  roi.in_view = true;
  rig->h.Fix("pen_roi", roi);
  rig->StepAt(*t += 0.002);  // -> move to view
  return DriveThroughTheView(rig, t, plans);
}

// A suction (or jaw) plan whose pre-grasp pose is home and whose approach moves joint 1 by
// 0.05 rad in 10 samples.
GraspPlans OnePlan(GraspTool tool = GraspTool::kSuction) {
  GraspPlans plans;
  plans.status = GraspPlans::Status::kOk;
  GraspPlan plan;
  plan.tool = tool;
  plan.jaw_opening_m = 0.03;
  plan.q_pre = plan.q_above = Home();
  plan.X_RT_pre.translation() = Eigen::Vector3d(0.0, 0.0, 0.04);  // the approach is 4 cm long
  for (int k = 0; k <= 10; ++k) {
    motion::Vector6d q = Home();
    q[1] += 0.005 * k;
    plan.approach.push_back(q);
  }
  plans.plans.push_back(plan);
  return plans;
}

// Drives the rig through touch, view, settle and capture to the approach of OnePlan(tool).
void DriveToTheApproach(Rig* rig, double* t, GraspTool tool = GraspTool::kSuction) {
  DriveThroughTheCapture(rig, t, OnePlan(tool));
  ASSERT_EQ(rig->outcome().phase, PickPhase::kMoveToPreGrasp) << rig->outcome().message;
  FinishMotion(rig);
  rig->StepAt(*t += 0.002);  // the approach
  ASSERT_EQ(rig->outcome().phase, PickPhase::kApproach) << rig->outcome().message;
}

// From the approach (DriveToTheApproach): the approach ends, the pad seals, the lift starts.
void SealAndLift(Rig* rig, double* t) {
  FinishMotion(rig);
  rig->StepAt(*t += 0.002);
  ASSERT_EQ(rig->outcome().phase, PickPhase::kGrip);
  plants::GripperState sealed;
  sealed.sealed = true;
  rig->h.Fix(plants::port_names::kGripperState, sealed);
  rig->StepAt(*t += 0.002);
  ASSERT_EQ(rig->outcome().phase, PickPhase::kLift) << rig->outcome().message;
}

TEST(PickSequencerTest, APadThatSealsBeforeTheApproachEndsBrakesTheArmAndLiftsStraightUp) {
  Rig rig;
  double t = 0.0;
  DriveToTheApproach(&rig, &t);
  const JointMotionRequest approach = rig.h.Eval<JointMotionRequest>("motion_request");
  ASSERT_TRUE(approach.follow_path);
  EXPECT_FALSE(approach.stop);
  JointMotionStatus moving;
  moving.sequence = approach.sequence;
  moving.state = JointMotionStatus::State::kMoving;
  moving.start_time = t;
  moving.duration = 1.0;
  rig.h.Fix("motion_status", moving);
  rig.StepAt(t += 0.1);
  EXPECT_EQ(rig.h.Eval<JointMotionRequest>("motion_request").sequence, approach.sequence);  // still going
  plants::GripperState sealed;
  sealed.sealed = true;
  rig.h.Fix(plants::port_names::kGripperState, sealed);
  rig.StepAt(t += 0.002);
  const JointMotionRequest stop = rig.h.Eval<JointMotionRequest>("motion_request");
  EXPECT_TRUE(stop.stop);
  EXPECT_EQ(stop.sequence, approach.sequence + 1);
  EXPECT_EQ(rig.outcome().phase, PickPhase::kApproach);
  // Braked to rest 2 mrad on: the grip, then a lift planned from where the reference rests.
  JointMotionStatus rested;
  rested.sequence = stop.sequence;
  rested.state = JointMotionStatus::State::kDone;
  rested.rest_position = approach.waypoints[3];
  rig.h.Fix("motion_status", rested);
  rig.StepAt(t += 0.002);
  EXPECT_EQ(rig.outcome().phase, PickPhase::kGrip);
  rig.StepAt(t += 0.002);
  EXPECT_EQ(rig.outcome().phase, PickPhase::kLift);
  const JointMotionRequest lift = rig.h.Eval<JointMotionRequest>("motion_request");
  EXPECT_FALSE(lift.stop);
  ASSERT_FALSE(lift.waypoints.empty());
  EXPECT_TRUE(systems::testing::VectorNear(lift.waypoints.front(), approach.waypoints[3], 1e-9));
  // Straight up from there (tcp_s rises, keeps its x and y), by the approach's length and the
  // lift height in one line: no joint move after it, whose arc would drag the part sideways.
  const auto planner = DefaultCellPlanner();
  const Eigen::Vector3d p0 = planner->CalcFramePose("tcp_s", lift.waypoints.front()).translation();
  const Eigen::Vector3d p1 = planner->CalcFramePose("tcp_s", lift.waypoints.back()).translation();
  EXPECT_NEAR(p1.z() - p0.z(), 0.04 + Config().lift_height, 1e-6);
  for (const Eigen::VectorXd& q : lift.waypoints) {
    EXPECT_LT((planner->CalcFramePose("tcp_s", q).translation() - p0).head<2>().norm(), 1e-6);
  }
  rig.h.Fix(plants::port_names::kJointPosition, lift.waypoints.back());
  FinishMotion(&rig);
  rig.StepAt(t += 0.002);
  EXPECT_EQ(rig.outcome().phase, PickPhase::kTransfer) << rig.outcome().message;
}

TEST(PickSequencerTest, TheJawLiftsOnlyASettledGripAndAFlickerIsNotADrop) {
  PickSequencerConfig config = Config();
  config.jaw_settle_time = 0.05;
  config.jaw_loss_time = 0.02;
  config.recapture_after_drop = false;  // a drop ends the cycle (the recapture: below)
  Rig rig(config);
  double t = 0.0;
  DriveToTheApproach(&rig, &t, GraspTool::kJaw);
  FinishMotion(&rig);
  rig.StepAt(t += 0.002);
  ASSERT_EQ(rig.outcome().phase, PickPhase::kGrip);
  EXPECT_EQ(rig.h.Eval<plants::GripperCommand>(plants::port_names::kGripperCommand).distance_mm, 0);  // closing
  plants::GripperState holding;
  holding.object_detected = true;
  holding.jaw_width_m = 0.028;
  plants::GripperState flicker = holding;
  flicker.object_detected = false;
  // Detected, lost for a step (the part still slides into place), detected again: the 50 ms
  // start over at the second report.
  rig.h.Fix(plants::port_names::kGripperState, holding);
  rig.StepAt(t += 0.002);
  rig.StepAt(t += 0.03);
  rig.h.Fix(plants::port_names::kGripperState, flicker);
  rig.StepAt(t += 0.002);
  EXPECT_EQ(rig.outcome().phase, PickPhase::kGrip);
  rig.h.Fix(plants::port_names::kGripperState, holding);
  const double again = t += 0.002;
  rig.StepAt(again);
  rig.StepAt(t = again + 0.04);
  EXPECT_EQ(rig.outcome().phase, PickPhase::kGrip) << "lifted a grip held for 40 ms only";
  rig.StepAt(t = again + 0.05);
  ASSERT_EQ(rig.outcome().phase, PickPhase::kLift);
  // Lifting: a report missing for 10 ms is no drop; missing for 20 ms is.
  StillMoving(&rig, t);
  rig.h.Fix(plants::port_names::kGripperState, flicker);
  const double lost = t += 0.002;
  rig.StepAt(lost);
  rig.StepAt(t = lost + 0.01);
  rig.h.Fix(plants::port_names::kGripperState, holding);
  rig.StepAt(t += 0.002);
  EXPECT_FALSE(rig.outcome().done) << rig.outcome().message;
  rig.h.Fix(plants::port_names::kGripperState, flicker);
  const double dropped = t += 0.002;
  rig.StepAt(dropped);
  rig.StepAt(t = dropped + 0.018);
  EXPECT_FALSE(rig.outcome().done);
  rig.StepAt(t = dropped + 0.02);
  ASSERT_TRUE(rig.outcome().done);
  EXPECT_EQ(rig.outcome().cause, PickCause::kDroppedInLift);
}

// A pad that loses the part while lifting lets go, goes back to the view pose, captures and
// plans again, and tries the new plan; with no attempt left, the drop ends the cycle.
TEST(PickSequencerTest, APartDroppedWhileLiftingIsLookedAtAgain) {
  for (const int max_attempts : {2, 1}) {
    SCOPED_TRACE(max_attempts);
    PickSequencerConfig config = Config();
    config.max_attempts = max_attempts;
    Rig rig(config);
    double t = 0.0;
    DriveToTheApproach(&rig, &t);
    plants::GripperState sealed;
    sealed.sealed = true;
    rig.h.Fix(plants::port_names::kGripperState, sealed);
    rig.StepAt(t += 0.002);  // sealed on the way down: brakes
    FinishMotion(&rig);
    rig.StepAt(t += 0.002);  // -> grip
    rig.StepAt(t += 0.002);  // sealed: -> lift
    ASSERT_EQ(rig.outcome().phase, PickPhase::kLift) << rig.outcome().message;
    StillMoving(&rig, t);
    rig.h.Fix(plants::port_names::kGripperState, plants::GripperState{});  // the seal is gone
    rig.StepAt(t += 0.002);
    if (max_attempts == 1) {
      ASSERT_TRUE(rig.outcome().done);
      EXPECT_EQ(rig.outcome().cause, PickCause::kDroppedInLift);
      continue;
    }
    ASSERT_FALSE(rig.outcome().done) << rig.outcome().message;
    EXPECT_EQ(rig.outcome().phase, PickPhase::kMoveToView);
    EXPECT_FALSE(rig.h.Eval<plants::GripperCommand>(plants::port_names::kGripperCommand).activate_module);
    const std::int64_t lift = rig.h.Eval<JointMotionRequest>("motion_request").sequence;
    rig.StepAt(t += 0.002);  // the lift goes on: no view motion yet
    EXPECT_EQ(rig.h.Eval<JointMotionRequest>("motion_request").sequence, lift);
    FinishMotion(&rig);
    rig.StepAt(t += 0.002);  // the view motion at once: this pad's lift had cleared the bin
    const JointMotionRequest view = rig.h.Eval<JointMotionRequest>("motion_request");
    EXPECT_EQ(view.sequence, lift + 1);
    ASSERT_FALSE(view.waypoints.empty());
    const Eigen::Vector3d p_C = DefaultCellPlanner()->CalcFramePose("tcp_c", view.waypoints.back()).translation();
    EXPECT_LT((p_C - Eigen::Vector3d(0.7, 0.05, 0.1 + config.view_height)).norm(), 1e-6);
    FinishMotion(&rig);
    rig.StepAt(t += 0.002);  // -> settle
    rig.StepAt(t += 1.0);    // -> capture
    rig.StepAt(t += 0.2);    // the second capture's plans: the next attempt
    EXPECT_EQ(rig.outcome().phase, PickPhase::kMoveToPreGrasp) << rig.outcome().message;
    EXPECT_EQ(rig.outcome().captures, 2);
    EXPECT_EQ(rig.outcome().attempts, 2);
  }
}

// A jaw backs out along its approach before a joint move takes it up over the rim. When it drops
// the part during the back-out, that move up still comes before the joint move to the view pose
// (whose arc, from low in the bin, would sweep the open fingers through the pile).
TEST(PickSequencerTest, ADropBeforeTheLiftClearsTheBinRisesOverTheRimBeforeTheViewMove) {
  PickSequencerConfig config = Config();
  config.jaw_settle_time = 0.0;
  config.jaw_loss_time = 0.0;
  Rig rig(config);
  double t = 0.0;
  DriveToTheApproach(&rig, &t, GraspTool::kJaw);
  FinishMotion(&rig);
  rig.StepAt(t += 0.002);  // -> grip
  plants::GripperState holding;
  holding.object_detected = true;
  holding.jaw_width_m = 0.028;
  rig.h.Fix(plants::port_names::kGripperState, holding);
  rig.StepAt(t += 0.002);  // held: -> lift, backing out along the approach
  ASSERT_EQ(rig.outcome().phase, PickPhase::kLift) << rig.outcome().message;
  const JointMotionRequest back_out = rig.h.Eval<JointMotionRequest>("motion_request");
  EXPECT_TRUE(back_out.follow_path);
  StillMoving(&rig, t);
  rig.h.Fix(plants::port_names::kGripperState, plants::GripperState{});  // dropped
  rig.StepAt(t += 0.002);
  ASSERT_EQ(rig.outcome().phase, PickPhase::kMoveToView) << rig.outcome().message;
  FinishMotion(&rig);  // the back-out ends at home (the approach's start)
  rig.StepAt(t += 0.002);
  const JointMotionRequest up = rig.h.Eval<JointMotionRequest>("motion_request");
  ASSERT_EQ(up.sequence, back_out.sequence + 1);
  ASSERT_EQ(up.waypoints.size(), 1u);
  const auto planner = DefaultCellPlanner();
  const Eigen::Vector3d p0 = planner->CalcFramePose("tcp", Home()).translation();
  const Eigen::Vector3d p1 = planner->CalcFramePose("tcp", up.waypoints.front()).translation();
  EXPECT_NEAR(p1.z(), std::max(p0.z() + config.lift_height, config.min_lift_z), 1e-6);
  EXPECT_LT((p1 - p0).head<2>().norm(), 1e-6);  // straight up
  rig.h.Fix(plants::port_names::kJointPosition, up.waypoints.front());
  FinishMotion(&rig);
  rig.StepAt(t += 0.002);  // now the view motion: the camera above the touched point
  const JointMotionRequest view = rig.h.Eval<JointMotionRequest>("motion_request");
  ASSERT_EQ(view.sequence, up.sequence + 1);
  const Eigen::Vector3d p_C = planner->CalcFramePose("tcp_c", view.waypoints.back()).translation();
  EXPECT_LT((p_C - Eigen::Vector3d(0.7, 0.05, 0.1 + config.view_height)).norm(), 1e-6);
  FinishMotion(&rig);
  rig.StepAt(t += 0.002);
  EXPECT_EQ(rig.outcome().phase, PickPhase::kSettle);
}

// Touch-ahead in steady state: the cycle starts with the touch requested while the arm carries
// the previous part to the place pose and lets it go; it waits for the touch only after that, and
// its time ends when its own part has cleared the bin (the next touch could be asked for then),
// although it goes on to place the part.
TEST(PickSequencerTest, WithTouchAheadTheCycleEndsWhenItsPartClearsTheBin) {
  PickSequencerConfig config = Config();
  config.touch_ahead = true;
  config.begin_with_previous_transfer = true;
  config.touch_timeout = 5.0;  // counted from the request at t = 0
  Rig rig(config);
  rig.StepAt(0.0);
  EXPECT_EQ(rig.h.Eval<std::int64_t>("touch_request"), 1);  // asked for at once
  ASSERT_EQ(rig.outcome().phase, PickPhase::kFinishPrevious) << rig.outcome().message;
  const JointMotionRequest carry = rig.h.Eval<JointMotionRequest>("motion_request");
  ASSERT_FALSE(carry.waypoints.empty());
  const Eigen::Vector3d place = DefaultCellPlanner()->CalcFramePose("tcp_s", carry.waypoints.back()).translation();
  EXPECT_LT((place - config.place_point_R).norm(), 1e-6) << place.transpose();
  FinishMotion(&rig);
  rig.StepAt(0.9);  // at the place pose: let go
  const auto& release = rig.h.Eval<plants::GripperCommand>(plants::port_names::kGripperCommand);
  EXPECT_FALSE(release.activate_module);
  EXPECT_EQ(release.distance_mm, 40);
  rig.StepAt(0.9 + config.release_time - 0.01);
  EXPECT_EQ(rig.outcome().phase, PickPhase::kFinishPrevious);
  double t = 0.9 + config.release_time;
  rig.StepAt(t);
  ASSERT_EQ(rig.outcome().phase, PickPhase::kWaitTouch);
  DriveToTheApproach(&rig, &t);
  ASSERT_NO_FATAL_FAILURE(SealAndLift(&rig, &t));
  for (int i = 0; i < 3 && rig.outcome().phase == PickPhase::kLift; ++i) {
    EXPECT_FALSE(rig.outcome().next_touch_time) << "asked for the next touch with the part still in the bin";
    FinishMotion(&rig);
    rig.StepAt(t += 0.002);
  }
  ASSERT_EQ(rig.outcome().phase, PickPhase::kTransfer) << rig.outcome().message;
  const double cleared = t;
  ASSERT_TRUE(rig.outcome().next_touch_time);
  EXPECT_DOUBLE_EQ(*rig.outcome().next_touch_time, cleared);
  FinishMotion(&rig);
  rig.StepAt(t += 0.5);
  rig.StepAt(t += config.release_time);
  ASSERT_TRUE(rig.outcome().done);
  EXPECT_TRUE(rig.outcome().success) << rig.outcome().message;
  EXPECT_GT(rig.outcome().end_time, cleared);
  EXPECT_DOUBLE_EQ(rig.outcome().cycle_time(), cleared);  // from the touch request at t = 0
  ASSERT_FALSE(rig.outcome().phases.empty());
  EXPECT_EQ(rig.outcome().phases.front().first, "finish_previous");
  EXPECT_NEAR(rig.outcome().phases.front().second, 0.9 + config.release_time, 1e-9);
}

// The next touch may be asked for as soon as the held part is out of the bin: its lowest point
// lay at or above the bin floor, so once the TCP has risen touch_ahead_rise above the grip. A
// part lost after that is not looked for again: the operator is already reaching into the bin.
TEST(PickSequencerTest, WithTouchAheadTheNextTouchIsAskedForOnceThePartIsOutOfTheBin) {
  PickSequencerConfig config = Config();
  config.touch_ahead = true;
  config.touch_ahead_rise = 0.1;
  ASSERT_TRUE(config.recapture_after_drop);
  Rig rig(config);
  double t = 0.0;
  DriveToTheApproach(&rig, &t);
  ASSERT_NO_FATAL_FAILURE(SealAndLift(&rig, &t));
  const JointMotionRequest lift = rig.h.Eval<JointMotionRequest>("motion_request");
  StillMoving(&rig, t);
  rig.StepAt(t += 0.002);  // at the grip still
  EXPECT_FALSE(rig.outcome().next_touch_time);
  // Halfway up the straight lift (0.04 + lift_height = 0.19 m): 0.095 m, not yet out.
  rig.h.Fix(plants::port_names::kJointPosition, lift.waypoints[lift.waypoints.size() / 2]);
  rig.StepAt(t += 0.002);
  EXPECT_FALSE(rig.outcome().next_touch_time);
  rig.h.Fix(plants::port_names::kJointPosition, lift.waypoints.back());
  const double out_of_the_bin = t += 0.002;
  rig.StepAt(out_of_the_bin);
  ASSERT_TRUE(rig.outcome().next_touch_time);
  EXPECT_DOUBLE_EQ(*rig.outcome().next_touch_time, out_of_the_bin);
  EXPECT_EQ(rig.outcome().phase, PickPhase::kLift);
  rig.h.Fix(plants::port_names::kGripperState, plants::GripperState{});  // the part falls
  rig.StepAt(t += 0.002);
  ASSERT_TRUE(rig.outcome().done);
  EXPECT_EQ(rig.outcome().cause, PickCause::kDroppedInLift);
  EXPECT_DOUBLE_EQ(rig.outcome().cycle_time(), out_of_the_bin);
}

GraspPlans NothingExecutable(const std::string& why) {
  GraspPlans plans;
  plans.status = GraspPlans::Status::kNoFeasible;
  plans.message = why;
  return plans;
}

TEST(PickSequencerTest, WhereNothingIsExecutableTheCameraLooksAgainFromCloserOnce) {
  PickSequencerConfig config = Config();
  {  // Off (the sequencer's default): the first look's failure ends the cycle.
    Rig rig(config);
    double t = 0.0;
    DriveThroughTheCapture(&rig, &t, NothingExecutable("the pad fits nowhere"));
    ASSERT_TRUE(rig.outcome().done);
    EXPECT_EQ(rig.outcome().cause, PickCause::kNoReachableGrasp);
    EXPECT_EQ(rig.outcome().captures, 1);
  }
  config.close_view_height = 0.3;
  for (const bool second_look_finds_a_plan : {true, false}) {
    SCOPED_TRACE(second_look_finds_a_plan);
    Rig rig(config);
    double t = 0.0;
    const Eigen::Vector3d first = DriveThroughTheCapture(&rig, &t, NothingExecutable("the pad fits nowhere"));
    EXPECT_LT((first - kTouchedPoint - Eigen::Vector3d(0, 0, config.view_height)).norm(), 1e-6);
    ASSERT_FALSE(rig.outcome().done) << rig.outcome().message;
    const Eigen::Vector3d close = DriveThroughTheView(
        &rig, &t, second_look_finds_a_plan ? OnePlan() : NothingExecutable("the rim runs off an edge"));
    EXPECT_LT((close - kTouchedPoint - Eigen::Vector3d(0, 0, 0.3)).norm(), 1e-6);
    EXPECT_EQ(rig.outcome().captures, 2);
    if (second_look_finds_a_plan) {
      EXPECT_EQ(rig.outcome().phase, PickPhase::kMoveToPreGrasp) << rig.outcome().message;
      continue;
    }
    // Once: the second failure ends the cycle, with the first look's cause and both reasons.
    ASSERT_TRUE(rig.outcome().done);
    EXPECT_EQ(rig.outcome().cause, PickCause::kNoReachableGrasp);
    EXPECT_EQ(rig.outcome().message, "the pad fits nowhere; at the close look: the rim runs off an edge");
  }
}

TEST(PickSequencerTest, AfterEveryPlanFailedItsGripTheCameraLooksAgainFromCloser) {
  PickSequencerConfig config = Config();
  config.close_view_height = 0.3;
  for (const int max_attempts : {3, 1}) {
    SCOPED_TRACE(max_attempts);
    config.max_attempts = max_attempts;
    Rig rig(config);
    double t = 0.0;
    DriveToTheApproach(&rig, &t);
    FinishMotion(&rig);
    rig.StepAt(t += 0.002);  // -> grip; the pad never seals
    ASSERT_EQ(rig.outcome().phase, PickPhase::kGrip);
    rig.StepAt(t += config.seal_timeout + 0.01);  // -> retreat
    ASSERT_EQ(rig.outcome().phase, PickPhase::kRetreat);
    FinishMotion(&rig);
    rig.StepAt(t += 0.002);  // the only plan has failed
    if (max_attempts == 1) {  // no attempt left to use what a second look finds
      ASSERT_TRUE(rig.outcome().done);
      EXPECT_EQ(rig.outcome().cause, PickCause::kNoSeal);
      continue;
    }
    ASSERT_FALSE(rig.outcome().done) << rig.outcome().message;
    const Eigen::Vector3d close = DriveThroughTheView(&rig, &t, NothingExecutable("nothing seen"));
    EXPECT_LT((close - kTouchedPoint - Eigen::Vector3d(0, 0, 0.3)).norm(), 1e-6);
    ASSERT_TRUE(rig.outcome().done);
    EXPECT_EQ(rig.outcome().cause, PickCause::kNoSeal);  // what went wrong first
    EXPECT_NE(rig.outcome().message.find("; at the close look: nothing seen"), std::string::npos) << rig.outcome().message;
  }
}

TEST(PickSequencerTest, EveryCauseHasAName) {
  for (const PickCause cause : AllPickCauses()) EXPECT_STRNE(PickCauseName(cause), "unknown");
  EXPECT_EQ(AllPickCauses().size(), 18u);
}

TEST(PickSequencerTest, RejectsBadConfig) {
  PickSequencerConfig config = Config();
  config.approach_speed = 0.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(PickSequencer(DefaultCellPlanner(), config), std::invalid_argument, "approach_speed");
  config = Config();
  config.jaw_force_n = 11;
  TRACEPICK_EXPECT_THROWS_MESSAGE(PickSequencer(DefaultCellPlanner(), config), std::invalid_argument, "jaw_force_n");
  config = Config();
  config.jaw_settle_time = -0.01;
  TRACEPICK_EXPECT_THROWS_MESSAGE(PickSequencer(DefaultCellPlanner(), config), std::invalid_argument, "jaw_settle_time");
  config = Config();
  config.jaw_loss_time = NAN;
  TRACEPICK_EXPECT_THROWS_MESSAGE(PickSequencer(DefaultCellPlanner(), config), std::invalid_argument, "jaw_loss_time");
  config = Config();
  config.max_attempts = 0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(PickSequencer(DefaultCellPlanner(), config), std::invalid_argument, "max_attempts");
  config = Config();
  config.touch_ahead_rise = -0.1;
  TRACEPICK_EXPECT_THROWS_MESSAGE(PickSequencer(DefaultCellPlanner(), config), std::invalid_argument, "touch_ahead_rise");
  config = Config();
  config.close_view_height = config.view_height;  // not closer
  TRACEPICK_EXPECT_THROWS_MESSAGE(PickSequencer(DefaultCellPlanner(), config), std::invalid_argument,
                                  "close_view_height 0.450000 must be below view_height");
  config.close_view_height = -0.3;
  TRACEPICK_EXPECT_THROWS_MESSAGE(PickSequencer(DefaultCellPlanner(), config), std::invalid_argument, "close_view_height");
  config = Config();
  config.begin_with_previous_transfer = true;  // without touch_ahead no cycle leaves a part to carry
  TRACEPICK_EXPECT_THROWS_MESSAGE(PickSequencer(DefaultCellPlanner(), config), std::invalid_argument,
                                  "begin_with_previous_transfer needs touch_ahead");
}

}  // namespace
}  // namespace tracepick::pick
