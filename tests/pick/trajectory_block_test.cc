#include "tracepick/systems/pick/trajectory_block.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "tracepick/systems/analysis/simulator.h"
#include "tracepick/systems/motion/trajectory/path_trajectory.h"
#include "tracepick/systems/framework/diagram_builder.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/framework/testing/port_harness.h"

namespace tracepick::pick {
namespace {

using systems::testing::PortHarness;
using systems::testing::VectorNear;
using State = JointMotionStatus::State;

motion::KinematicLimits Limits(int n) {
  return motion::KinematicLimits(Eigen::VectorXd::Constant(n, 2.0), Eigen::VectorXd::Constant(n, 4.0),
                                 Eigen::VectorXd::Constant(n, 40.0));
}

JointMotionRequest Request(std::uint64_t sequence, std::vector<Eigen::VectorXd> waypoints) {
  JointMotionRequest request;
  request.sequence = sequence;
  request.waypoints = std::move(waypoints);
  return request;
}

JointMotionRequest StopRequest(std::uint64_t sequence) {
  JointMotionRequest stop;
  stop.sequence = sequence;
  stop.stop = true;
  return stop;
}

// Runs the block's update at time t (as the simulator would at a periodic event).
void UpdateAt(PortHarness* h, double t) {
  h->SetTime(t);
  h->UnrestrictedUpdate();
}

TEST(TrajectoryBlockTest, HoldsTheInitialConfigurationUntilARequest) {
  TrajectoryBlock block(Limits(2), Eigen::Vector2d(0.1, -0.2), 0.002);
  PortHarness h(block);
  EXPECT_TRUE(VectorNear(h.EvalVector("q_ref"), Eigen::Vector2d(0.1, -0.2)));
  EXPECT_TRUE(VectorNear(h.EvalVector("v_ref"), Eigen::Vector2d::Zero()));
  EXPECT_EQ(h.Eval<JointMotionStatus>("status").state, State::kIdle);
  EXPECT_FALSE(block.HasDirectFeedthrough(0, 0));
  UpdateAt(&h, 0.0);  // no request (the input is optional and open)
  EXPECT_EQ(h.Eval<JointMotionStatus>("status").state, State::kIdle);
}

TEST(TrajectoryBlockTest, FollowsARequestAndReportsDone) {
  TrajectoryBlock block(Limits(2), Eigen::Vector2d::Zero(), 0.002);
  PortHarness h(block);
  h.Fix("request", Request(7, {Eigen::Vector2d(1.0, -0.5)}));
  UpdateAt(&h, 1.0);
  const auto& status = h.Eval<JointMotionStatus>("status");
  EXPECT_EQ(status.state, State::kMoving);
  EXPECT_EQ(status.sequence, 7u);
  EXPECT_EQ(status.start_time, 1.0);
  // 1 rad at 2 rad/s, 4 rad/s^2: 0.5 s ramp + 0.5 s ramp... = 1.0 s for the slowest joint.
  EXPECT_NEAR(status.duration, 1.0, 1e-12);
  const double duration = status.duration;
  h.SetTime(1.0 + duration / 2);
  const Eigen::VectorXd mid = h.EvalVector("q_ref");
  EXPECT_NEAR(mid[0], 0.5, 1e-12);
  EXPECT_GT(h.EvalVector("v_ref")[0], 0.0);
  h.SetTime(1.0 + duration);
  EXPECT_TRUE(VectorNear(h.EvalVector("q_ref"), Eigen::Vector2d(1.0, -0.5), 0.0));
  EXPECT_TRUE(h.Eval<JointMotionStatus>("status").done());
  UpdateAt(&h, 3.0);
  EXPECT_TRUE(h.Eval<JointMotionStatus>("status").done());
  EXPECT_TRUE(VectorNear(h.EvalVector("q_ref"), Eigen::Vector2d(1.0, -0.5), 0.0));
  // The same sequence number again is not a new request.
  UpdateAt(&h, 4.0);
  EXPECT_TRUE(h.Eval<JointMotionStatus>("status").done());
}

TEST(TrajectoryBlockTest, FollowsADensePathWithoutStoppingAtItsSamples) {
  TrajectoryBlock block(Limits(2), Eigen::Vector2d::Zero(), 0.002);
  PortHarness h(block);
  // A quarter circle of radius 1 rad through 50 samples.
  std::vector<Eigen::VectorXd> arc;
  for (int k = 1; k <= 50; ++k) {
    const double a = M_PI / 2 * k / 50.0;
    arc.push_back(Eigen::Vector2d(std::sin(a), 1.0 - std::cos(a)));
  }
  JointMotionRequest request = Request(3, arc);
  request.follow_path = true;
  h.Fix("request", request);
  UpdateAt(&h, 0.0);
  const JointMotionStatus status = h.Eval<JointMotionStatus>("status");
  ASSERT_EQ(status.state, State::kMoving) << status.message;
  // Point to point through the same samples would stop 50 times.
  request.follow_path = false;
  TrajectoryBlock stop_and_go(Limits(2), Eigen::Vector2d::Zero(), 0.002);
  PortHarness h2(stop_and_go);
  h2.Fix("request", request);
  UpdateAt(&h2, 0.0);
  EXPECT_LT(status.duration * 3, h2.Eval<JointMotionStatus>("status").duration);
  // Midway the reference is on the arc (radius 1 about (0, 1)) and moving.
  h.SetTime(status.duration / 2);
  const Eigen::VectorXd q = h.EvalVector("q_ref");
  EXPECT_NEAR((q - Eigen::Vector2d(0.0, 1.0)).norm(), 1.0, 1e-3);
  EXPECT_GT(h.EvalVector("v_ref").norm(), 0.1);
  h.SetTime(status.duration);
  EXPECT_TRUE(VectorNear(h.EvalVector("q_ref"), arc.back(), 0.0));
  EXPECT_TRUE(h.Eval<JointMotionStatus>("status").done());

  // Jerk-limited timing is not available along a path.
  request.sequence = 4;
  request.follow_path = true;
  request.profile = motion::ProfileType::kJerkLimited;
  h.Fix("request", request);
  UpdateAt(&h, 10.0);
  EXPECT_EQ(h.Eval<JointMotionStatus>("status").state, State::kRejected);
  EXPECT_NE(h.Eval<JointMotionStatus>("status").message.find("trapezoidal profile only"), std::string::npos);
}

// speed_scale s stretches the same motion in time by 1/s.
TEST(TrajectoryBlockTest, SpeedScaleSlowsTheSameMotionDown) {
  TrajectoryBlock block(Limits(2), Eigen::Vector2d::Zero(), 0.002);
  PortHarness h(block);
  JointMotionRequest request = Request(1, {Eigen::Vector2d(1.0, -0.5)});
  request.speed_scale = 0.25;
  h.Fix("request", request);
  UpdateAt(&h, 0.0);
  const auto& status = h.Eval<JointMotionStatus>("status");
  ASSERT_EQ(status.state, State::kMoving) << status.message;
  EXPECT_NEAR(status.duration, 4.0, 1e-9);  // 1.0 s at full speed
  h.SetTime(2.0);
  EXPECT_NEAR(h.EvalVector("q_ref")[0], 0.5, 1e-9);
  for (const double bad : {0.0, -0.5, 1.5, std::numeric_limits<double>::quiet_NaN()}) {
    TrajectoryBlock fresh(Limits(2), Eigen::Vector2d::Zero(), 0.002);
    PortHarness g(fresh);
    request.speed_scale = bad;
    g.Fix("request", request);
    UpdateAt(&g, 0.0);
    EXPECT_EQ(g.Eval<JointMotionStatus>("status").state, State::kRejected);
    EXPECT_NE(g.Eval<JointMotionStatus>("status").message.find("speed_scale"), std::string::npos);
  }
}

TEST(TrajectoryBlockTest, InvalidRequestsAreRejectedAndTheReferenceHolds) {
  TrajectoryBlock block(Limits(2), Eigen::Vector2d(0.3, 0.3), 0.002, Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1));
  PortHarness h(block);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::pair<JointMotionRequest, std::string>> cases = {
      {Request(1, {}), "no waypoints"},
      {Request(2, {Eigen::Vector3d(0, 0, 0)}), "waypoint 0 has 3 entries, expected 2"},
      {Request(3, {Eigen::Vector2d(0, nan)}), "waypoint 0, joint 1 is not finite"},
      {Request(4, {Eigen::Vector2d(0, 0), Eigen::Vector2d(2.0, 0)}), "waypoint 1, joint 0 = 2 is outside [-1, 1]"},
  };
  double t = 0.0;
  for (const auto& [request, message] : cases) {
    h.Fix("request", request);
    UpdateAt(&h, t += 0.01);
    const auto& status = h.Eval<JointMotionStatus>("status");
    EXPECT_EQ(status.state, State::kRejected) << message;
    EXPECT_EQ(status.sequence, request.sequence);
    EXPECT_NE(status.message.find(message), std::string::npos) << status.message;
    EXPECT_TRUE(VectorNear(h.EvalVector("q_ref"), Eigen::Vector2d(0.3, 0.3), 0.0));
    EXPECT_TRUE(h.EvalVector("v_ref").isZero());
  }
}

TEST(TrajectoryBlockTest, ARequestWhileMovingIsRejectedAndTheMotionGoesOn) {
  TrajectoryBlock block(Limits(1), Eigen::VectorXd::Zero(1), 0.002);
  PortHarness h(block);
  h.Fix("request", Request(1, {Eigen::VectorXd::Constant(1, 2.0)}));
  UpdateAt(&h, 0.0);
  h.Fix("request", Request(2, {Eigen::VectorXd::Constant(1, -2.0)}));
  UpdateAt(&h, 0.4);
  const auto& status = h.Eval<JointMotionStatus>("status");
  EXPECT_EQ(status.state, State::kRejected);
  EXPECT_NE(status.message.find("motion 1 is still running"), std::string::npos) << status.message;
  // The first motion continues to its goal (no dead stop), then the next request is accepted.
  EXPECT_GT(h.EvalVector("v_ref")[0], 0.0);
  h.SetTime(10.0);
  EXPECT_EQ(h.EvalVector("q_ref")[0], 2.0);
  h.Fix("request", Request(3, {Eigen::VectorXd::Constant(1, -2.0)}));
  UpdateAt(&h, 10.0);
  EXPECT_EQ(h.Eval<JointMotionStatus>("status").state, State::kMoving);
  EXPECT_EQ(h.EvalVector("q_ref")[0], 2.0);  // starts where the first one ended
}

// A guarded move: a stop brakes the followed path along it, and the status says where it rests.
TEST(TrajectoryBlockTest, AStopBrakesAFollowedPathWhereItIsAndSaysWhereItRests) {
  TrajectoryBlock block(Limits(2), Eigen::Vector2d::Zero(), 0.002);
  PortHarness h(block);
  std::vector<Eigen::VectorXd> line;
  for (int k = 1; k <= 20; ++k) line.push_back(Eigen::Vector2d(0.05 * k, 0.025 * k));
  JointMotionRequest request = Request(1, line);
  request.follow_path = true;
  h.Fix("request", request);
  UpdateAt(&h, 0.0);
  const JointMotionStatus planned = h.Eval<JointMotionStatus>("status");
  EXPECT_TRUE(VectorNear(planned.rest_position, line.back(), 0.0));
  const double t_stop = planned.duration / 4;  // still speeding up
  h.SetTime(t_stop);
  const Eigen::VectorXd q_at_stop = h.EvalVector("q_ref");
  JointMotionRequest stop = StopRequest(2);
  h.Fix("request", stop);
  UpdateAt(&h, t_stop);
  const JointMotionStatus braking = h.Eval<JointMotionStatus>("status");
  ASSERT_EQ(braking.state, State::kMoving) << braking.message;
  EXPECT_EQ(braking.sequence, 2u);
  EXPECT_LT(braking.duration, planned.duration);
  // It goes on from where it was (no jump), along the line, and rests short of its end.
  EXPECT_TRUE(VectorNear(h.EvalVector("q_ref"), q_at_stop, 1e-12));
  const Eigen::VectorXd rest = braking.rest_position;
  EXPECT_GT(rest[0], q_at_stop[0]);
  EXPECT_LT(rest[0], line.back()[0]);
  EXPECT_NEAR(rest[1], rest[0] / 2, 1e-9);
  h.SetTime(braking.start_time + braking.duration);
  EXPECT_TRUE(h.Eval<JointMotionStatus>("status").done());
  EXPECT_TRUE(VectorNear(h.EvalVector("q_ref"), rest, 1e-12));
  EXPECT_LT(h.EvalVector("v_ref").norm(), 1e-12);
  // At rest already: a stop is done at once; during a point-to-point motion it is refused.
  stop.sequence = 3;
  h.Fix("request", stop);
  UpdateAt(&h, 10.0);
  EXPECT_TRUE(h.Eval<JointMotionStatus>("status").done());
  h.Fix("request", Request(4, {Eigen::Vector2d(0.0, 0.0)}));
  UpdateAt(&h, 10.0);
  stop.sequence = 5;
  h.Fix("request", stop);
  UpdateAt(&h, 10.2);
  EXPECT_EQ(h.Eval<JointMotionStatus>("status").state, State::kRejected);
  EXPECT_NE(h.Eval<JointMotionStatus>("status").message.find("only a followed path is braked"), std::string::npos);
}

// A guarded stop of a gentle motion (speed_scale 0.5: a quarter of the acceleration) brakes at
// the arm's full limits, not at the gentle ones: a pad that sealed early presses on less.
TEST(TrajectoryBlockTest, AStopOfAGentleMotionBrakesAtTheFullLimits) {
  TrajectoryBlock block(Limits(2), Eigen::Vector2d::Zero(), 0.002);
  PortHarness h(block);
  std::vector<Eigen::VectorXd> path{Eigen::Vector2d::Zero()};
  for (int k = 1; k <= 20; ++k) path.push_back(Eigen::Vector2d(0.05 * k, 0.0));
  JointMotionRequest request = Request(1, {path.begin() + 1, path.end()});
  request.follow_path = true;
  request.speed_scale = 0.5;
  h.Fix("request", request);
  UpdateAt(&h, 0.0);
  const double t_stop = h.Eval<JointMotionStatus>("status").duration / 2;
  h.SetTime(t_stop);
  const double speed = h.EvalVector("v_ref").norm();  // the path speed: a straight line in joint space
  ASSERT_GT(speed, 0.1);
  h.Fix("request", StopRequest(2));
  UpdateAt(&h, t_stop);
  const JointMotionStatus braking = h.Eval<JointMotionStatus>("status");
  const double full = motion::PathTrajectory(path, Limits(2)).max_path_acceleration();
  EXPECT_NEAR(full, 4.0, 1e-9);
  EXPECT_NEAR(braking.start_time + braking.duration - t_stop, speed / full, 1e-9);
}

// A path planned from measured joints a hair off the reference starts at the reference, at full
// speed: the near sample is not a piece of its own.
TEST(TrajectoryBlockTest, AFollowedPathFromJointsNextToTheReferenceJoinsIt) {
  std::vector<Eigen::VectorXd> line;
  for (int k = 0; k <= 20; ++k) line.push_back(Eigen::Vector2d(0.01 * k, 0.0));
  std::vector<Eigen::VectorXd> off = line;
  off.front() = Eigen::Vector2d(0.0, 1e-3);  // the measured joints, 1 mrad off
  auto duration = [](const std::vector<Eigen::VectorXd>& path) {
    TrajectoryBlock block(Limits(2), Eigen::Vector2d::Zero(), 0.002);
    PortHarness h(block);
    JointMotionRequest request = Request(1, path);
    request.follow_path = true;
    h.Fix("request", request);
    UpdateAt(&h, 0.0);
    return h.Eval<JointMotionStatus>("status").duration;
  };
  EXPECT_NEAR(duration(off), duration(line), 1e-12);
  EXPECT_GT(duration(line), 0.0);
}

TEST(TrajectoryBlockTest, BadConstructionIsReported) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrajectoryBlock(Limits(2), Eigen::Vector3d::Zero(), 0.002), std::logic_error,
                                  "q_initial must have 2 finite entries");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrajectoryBlock(Limits(2), Eigen::Vector2d::Zero(), 0.0), std::logic_error,
                                  "period must be positive and finite, got 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(
      TrajectoryBlock(Limits(2), Eigen::Vector2d::Zero(), 0.002, Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)),
      std::logic_error, "joint 0 has lower limit 1 above upper limit 0");
  motion::KinematicLimits bad(Eigen::Vector2d(1, -1), Eigen::Vector2d(1, 1));
  EXPECT_THROW(TrajectoryBlock(bad, Eigen::Vector2d::Zero(), 0.002), std::logic_error);
}

TEST(TrajectoryBlockTest, InASimulationTheReferenceNeverExceedsTheLimits) {
  systems::DiagramBuilder builder("motion");
  auto* block = builder.AddNamedSystem<TrajectoryBlock>("trajectory", Limits(3), Eigen::Vector3d::Zero(), 0.002);
  builder.ExportInput(block->get_input_port(0), "request");
  builder.ExportOutput(block->GetOutputPort("q_ref"), "q_ref");
  builder.ExportOutput(block->GetOutputPort("v_ref"), "v_ref");
  builder.ExportOutput(block->GetOutputPort("status"), "status");
  auto diagram = builder.Build();
  systems::Simulator simulator(*diagram);
  auto request = Request(1, {Eigen::Vector3d(1.0, -0.5, 0.25), Eigen::Vector3d(0.0, 0.0, 0.0)});
  request.profile = motion::ProfileType::kJerkLimited;
  diagram->get_input_port(0).FixValue(&simulator.get_mutable_context(), request);
  Eigen::VectorXd previous_v = Eigen::VectorXd::Zero(3);
  double max_speed = 0.0, max_accel = 0.0;
  simulator.set_monitor([&](const systems::Context& c) {
    const Eigen::VectorXd& v = diagram->GetOutputPort("v_ref").Eval(c);
    max_speed = std::max(max_speed, v.cwiseAbs().maxCoeff());
    max_accel = std::max(max_accel, ((v - previous_v) / 0.002).cwiseAbs().maxCoeff());
    previous_v = v;
    const auto& status = diagram->GetOutputPort("status").Eval<JointMotionStatus>(c);
    return status.done() ? systems::EventStatus::ReachedTermination("done") : systems::EventStatus::DidNothing();
  });
  const auto result = simulator.AdvanceTo(10.0);
  EXPECT_TRUE(result.reached_termination());
  EXPECT_LE(max_speed, 2.0 + 1e-9);
  EXPECT_LE(max_accel, 4.0 + 1e-6);
  EXPECT_TRUE(VectorNear(diagram->GetOutputPort("q_ref").Eval(simulator.get_context()), Eigen::Vector3d::Zero(), 0.0));
}

}  // namespace
}  // namespace tracepick::pick
