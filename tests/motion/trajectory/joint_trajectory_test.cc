#include "tracepick/systems/motion/trajectory/joint_trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/motion/trajectory/trajectory_planner.h"

namespace tracepick::motion {
namespace {

KinematicLimits UnitLimits(int n) {
  return KinematicLimits{Eigen::VectorXd::Ones(n), Eigen::VectorXd::Ones(n), Eigen::VectorXd::Ones(n)};
}

TEST(JointTrajectoryTest, DefaultIsEmpty) {
  const JointTrajectory trajectory;
  EXPECT_EQ(trajectory.num_joints(), 0);
  EXPECT_EQ(trajectory.num_segments(), 0);
  EXPECT_EQ(trajectory.duration(), 0.0);
  EXPECT_EQ(trajectory.segment_start_time(0), 0.0);
  EXPECT_EQ(trajectory.Evaluate(1.0).position.size(), 0);
  EXPECT_EQ(trajectory.Sample(0.1).times.size(), 1);
}

TEST(JointTrajectoryTest, RestsAtTheEndsOutsideItsTimeSpan) {
  const Eigen::Vector2d q0(0.25, -1.0), q1(1.0, 2.0);
  const JointTrajectory trajectory = PlanPointToPoint(q0, q1, UnitLimits(2), ProfileType::kJerkLimited);
  for (double t : {-5.0, 0.0}) {
    const JointTrajectory::State s = trajectory.Evaluate(t);
    EXPECT_EQ(s.position, q0);
    EXPECT_EQ(s.velocity, Eigen::Vector2d::Zero());
    EXPECT_EQ(s.acceleration, Eigen::Vector2d::Zero());
    EXPECT_EQ(s.jerk, Eigen::Vector2d::Zero());
  }
  for (double t : {trajectory.duration(), trajectory.duration() + 1.0}) {
    const JointTrajectory::State s = trajectory.Evaluate(t);
    EXPECT_EQ(s.position, q1);  // bit-exact
    EXPECT_EQ(s.velocity, Eigen::Vector2d::Zero());
    EXPECT_EQ(s.jerk, Eigen::Vector2d::Zero());
  }
  TRACEPICK_EXPECT_THROWS_MESSAGE(trajectory.Evaluate(std::nan("")), std::logic_error,
                                  "JointTrajectory::Evaluate: the time is NaN");
}

TEST(JointTrajectoryTest, EvaluateIntoReusesTheState) {
  const JointTrajectory trajectory = PlanPointToPoint(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), UnitLimits(3));
  JointTrajectory::State state;
  trajectory.Evaluate(0.3, &state);
  const double* data = state.position.data();
  trajectory.Evaluate(0.7, &state);
  EXPECT_EQ(state.position.data(), data);
  EXPECT_EQ(state.position, trajectory.Evaluate(0.7).position);
}

TEST(JointTrajectoryTest, SampleIncludesBothEndsExactly) {
  const JointTrajectory trajectory = PlanPointToPoint(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, -0.5), UnitLimits(2));
  ASSERT_DOUBLE_EQ(trajectory.duration(), 2.0);
  const JointTrajectory::Samples samples = trajectory.Sample(0.3);
  ASSERT_EQ(samples.times.size(), 8);  // 0, 0.3, ..., 1.8, then 2
  EXPECT_EQ(samples.position.rows(), 2);
  EXPECT_EQ(samples.position.cols(), 8);
  EXPECT_EQ(samples.times[0], 0.0);
  EXPECT_EQ(samples.times[3], 3 * 0.3);
  EXPECT_EQ(samples.times[7], 2.0);
  EXPECT_EQ(samples.position.col(7), Eigen::Vector2d(1, -0.5));
  EXPECT_EQ(samples.velocity.col(0), Eigen::Vector2d::Zero());
  EXPECT_EQ(samples.position.col(4), trajectory.Evaluate(4 * 0.3).position);
  EXPECT_EQ(samples.acceleration.col(4), trajectory.Evaluate(4 * 0.3).acceleration);
  // A step that divides the duration gives no duplicate end sample.
  EXPECT_EQ(trajectory.Sample(0.5).times.size(), 5);
  EXPECT_EQ(trajectory.Sample(0.5).times[4], 2.0);
  EXPECT_EQ(trajectory.Sample(10.0).times.size(), 2);

  TRACEPICK_EXPECT_THROWS_MESSAGE(trajectory.Sample(0.0), std::logic_error,
                                  "JointTrajectory::Sample: dt must be positive and finite, got 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(trajectory.Sample(std::nan("")), std::logic_error, "dt");
  TRACEPICK_EXPECT_THROWS_MESSAGE(trajectory.Sample(1e-9), std::logic_error, "more than 1e8 samples");
}

TEST(JointTrajectoryTest, PathRestsExactlyAtEveryWaypoint) {
  const std::vector<Eigen::VectorXd> waypoints = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, -1, 0.5),
                                                  Eigen::Vector3d(1, -1, 0.5), Eigen::Vector3d(0.2, 0.3, -0.1)};
  const KinematicLimits limits = UnitLimits(3);
  for (ProfileType profile : {ProfileType::kTrapezoidal, ProfileType::kJerkLimited}) {
    for (Synchronization sync : {Synchronization::kTime, Synchronization::kPhase}) {
      const JointTrajectory path = PlanPath(waypoints, limits, profile, sync);
      ASSERT_EQ(path.num_segments(), 3);
      double sum = 0.0;
      for (int k = 0; k < 3; ++k) {
        const double d = PlanPointToPoint(waypoints[k], waypoints[k + 1], limits, profile, sync).duration();
        EXPECT_DOUBLE_EQ(path.segment_start_time(k + 1) - path.segment_start_time(k), d);
        sum += d;
      }
      EXPECT_DOUBLE_EQ(path.duration(), sum);
      EXPECT_EQ(path.segment_start_time(1), path.segment_start_time(2));  // the repeated waypoint
      for (int k = 0; k <= 3; ++k) {
        const JointTrajectory::State s = path.Evaluate(path.segment_start_time(k));
        EXPECT_EQ(s.position, waypoints[k]) << k;
        EXPECT_EQ(s.velocity, Eigen::Vector3d::Zero()) << k;
        EXPECT_EQ(s.acceleration, Eigen::Vector3d::Zero()) << k;
      }
      EXPECT_EQ(path.waypoints().col(3), waypoints[3]);
      TRACEPICK_EXPECT_THROWS_MESSAGE(path.segment_start_time(4), std::logic_error,
                                      "segment 4 is out of range [0, 3]");
    }
  }
}

TEST(JointTrajectoryTest, OneWaypointIsAZeroDurationRest) {
  const Eigen::Vector2d q(0.5, 0.7);
  const JointTrajectory trajectory = PlanPath({q}, UnitLimits(2), ProfileType::kJerkLimited);
  EXPECT_EQ(trajectory.num_segments(), 0);
  EXPECT_EQ(trajectory.duration(), 0.0);
  EXPECT_EQ(trajectory.Evaluate(0.0).position, q);
  EXPECT_EQ(trajectory.Evaluate(3.0).position, q);
  EXPECT_EQ(trajectory.BreakTimes(), std::vector<double>{0.0});
  const JointTrajectory::Samples samples = trajectory.Sample(0.01);
  ASSERT_EQ(samples.times.size(), 1);
  EXPECT_EQ(samples.position.col(0), q);
}

TEST(JointTrajectoryTest, BreakTimesHoldEverySwitch) {
  // Joint 0 cruises (switches at 1 and 4 s of 5 s); joint 1 is re-timed to 5 s.
  const JointTrajectory trajectory =
      PlanPath({Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 1), Eigen::Vector2d(4, 1.25)},
               KinematicLimits{Eigen::Vector2d(1, 1), Eigen::Vector2d(1, 1)});
  const std::vector<double> breaks = trajectory.BreakTimes();
  EXPECT_TRUE(std::is_sorted(breaks.begin(), breaks.end()));
  EXPECT_EQ(std::adjacent_find(breaks.begin(), breaks.end()), breaks.end());
  for (double t : {0.0, 1.0, 4.0, 5.0, 5.5, 6.0}) {
    EXPECT_NE(std::find(breaks.begin(), breaks.end(), t), breaks.end()) << t;
  }
  EXPECT_EQ(breaks.back(), trajectory.duration());
  // Acceleration changes only at a break time.
  for (size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double a = breaks[i] + 1e-9, b = breaks[i + 1] - 1e-9;
    if (b <= a) continue;
    EXPECT_EQ(trajectory.Evaluate(a).acceleration, trajectory.Evaluate(b).acceleration) << breaks[i];
  }
}

TEST(JointTrajectoryTest, CopiesAreIndependentValues) {
  JointTrajectory a = PlanPointToPoint(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), UnitLimits(2));
  const JointTrajectory copy = a;
  a = PlanPointToPoint(Eigen::Vector2d(0, 0), Eigen::Vector2d(3, 3), UnitLimits(2));
  EXPECT_EQ(copy.Evaluate(copy.duration()).position, Eigen::Vector2d(1, 1));
  EXPECT_EQ(a.Evaluate(a.duration()).position, Eigen::Vector2d(3, 3));
}

}  // namespace
}  // namespace tracepick::motion
