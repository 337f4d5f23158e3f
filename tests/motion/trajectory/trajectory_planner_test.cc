#include "tracepick/systems/motion/trajectory/trajectory_planner.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::motion {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

KinematicLimits Limits(const Eigen::VectorXd& v, const Eigen::VectorXd& a, const Eigen::VectorXd& j = {}) {
  return KinematicLimits{v, a, j};
}

TEST(TrajectoryPlannerTest, TimeSynchronizationStretchesTheFasterJoints) {
  // Joint 0: 4 rad at 1 rad/s, 1 rad/s² takes 5 s. Joint 1: 1 rad alone takes 2 s; re-timed to
  // 5 s with a = 1 it cruises at the root of v² - 5 v + 1 = 0.
  const KinematicLimits limits = Limits(Eigen::Vector2d(1, 1), Eigen::Vector2d(1, 1));
  const JointTrajectory trajectory =
      PlanPointToPoint(Eigen::Vector2d(0, 2), Eigen::Vector2d(4, 1), limits);
  EXPECT_EQ(trajectory.num_joints(), 2);
  EXPECT_EQ(trajectory.num_segments(), 1);
  EXPECT_EQ(trajectory.profile_type(), ProfileType::kTrapezoidal);
  EXPECT_EQ(trajectory.synchronization(), Synchronization::kTime);
  EXPECT_DOUBLE_EQ(trajectory.duration(), 5.0);
  const JointTrajectory::State mid = trajectory.Evaluate(2.5);
  EXPECT_DOUBLE_EQ(mid.position[0], 2.0);
  EXPECT_DOUBLE_EQ(mid.velocity[0], 1.0);
  EXPECT_DOUBLE_EQ(mid.position[1], 1.5);
  EXPECT_DOUBLE_EQ(mid.velocity[1], -(5.0 - std::sqrt(21.0)) / 2.0);
  EXPECT_DOUBLE_EQ(trajectory.Evaluate(0.1).acceleration[1], -1.0);
  const JointTrajectory::State end = trajectory.Evaluate(5.0);
  EXPECT_EQ(end.position, Eigen::Vector2d(4, 1));
  EXPECT_EQ(end.velocity, Eigen::Vector2d::Zero());
  EXPECT_EQ(end.acceleration, Eigen::Vector2d::Zero());
  // Both are still moving just before the end: they stop together.
  const JointTrajectory::State before = trajectory.Evaluate(5.0 - 1e-6);
  EXPECT_GT(before.velocity[0], 0.0);
  EXPECT_LT(before.velocity[1], 0.0);
}

TEST(TrajectoryPlannerTest, PhaseSynchronizationIsTheStraightSegmentAndMayBeSlower) {
  // Joint 0 (2 rad) is velocity-bound, joint 1 (1 rad) acceleration-bound. Time-synchronized:
  // max(2 / 1 + 1 / 10, 2 sqrt(1 / 1)) = 2.1 s. Along the straight line the path parameter
  // (2 rad long) gets v = min(1, 10 * 2) = 1, a = min(10, 1 * 2) = 2: 2 / 1 + 1 / 2 = 2.5 s.
  const KinematicLimits limits = Limits(Eigen::Vector2d(1, 10), Eigen::Vector2d(10, 1));
  const Eigen::Vector2d q0(0.5, -1.0), q1(2.5, 0.0);
  const JointTrajectory timed = PlanPointToPoint(q0, q1, limits, ProfileType::kTrapezoidal, Synchronization::kTime);
  const JointTrajectory phased = PlanPointToPoint(q0, q1, limits, ProfileType::kTrapezoidal, Synchronization::kPhase);
  EXPECT_DOUBLE_EQ(timed.duration(), 2.1);
  EXPECT_DOUBLE_EQ(phased.duration(), 2.5);
  EXPECT_EQ(phased.synchronization(), Synchronization::kPhase);
  for (double t = 0.0; t <= 2.5; t += 0.01) {
    const JointTrajectory::State s = phased.Evaluate(t);
    // On the segment: (q - q0) = fraction * (q1 - q0), the same fraction for both joints.
    const double fraction = (s.position[0] - q0[0]) / 2.0;
    EXPECT_NEAR(s.position[1] - q0[1], fraction * 1.0, 1e-15) << t;
    EXPECT_NEAR(s.velocity[1], 0.5 * s.velocity[0], 1e-15) << t;
    EXPECT_LE(std::abs(s.velocity[0]), 1.0 + 1e-12);
    EXPECT_LE(std::abs(s.acceleration[1]), 1.0 + 1e-12);
  }
  // The time-synchronized path leaves the segment.
  const JointTrajectory::State s = timed.Evaluate(0.5);
  EXPECT_GT(std::abs((s.position[1] - q0[1]) - 0.5 * (s.position[0] - q0[0])), 1e-3);
}

TEST(TrajectoryPlannerTest, PhaseSynchronizationCostsNothingWhenOneJointBindsEveryLimit) {
  // Joint 0 has the smallest limit / distance ratios for both limits.
  const KinematicLimits limits = Limits(Eigen::Vector3d(1, 3, 2), Eigen::Vector3d(2, 9, 5));
  const Eigen::Vector3d q0(0, 0, 0), q1(3, -2, 0.5);
  const JointTrajectory timed = PlanPointToPoint(q0, q1, limits);
  const JointTrajectory phased = PlanPointToPoint(q0, q1, limits, ProfileType::kTrapezoidal, Synchronization::kPhase);
  EXPECT_DOUBLE_EQ(phased.duration(), timed.duration());
  EXPECT_DOUBLE_EQ(timed.duration(), 3.0 / 1.0 + 1.0 / 2.0);
}

TEST(TrajectoryPlannerTest, JerkLimitedSynchronization) {
  // Joint 0: 10 rad at v = a = j = 1 takes 12 s; joint 1 (0.5 rad) is re-timed to 12 s.
  const KinematicLimits limits = Limits(Eigen::Vector2d(1, 1), Eigen::Vector2d(1, 1), Eigen::Vector2d(1, 1));
  const JointTrajectory trajectory =
      PlanPointToPoint(Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 0.5), limits, ProfileType::kJerkLimited);
  EXPECT_EQ(trajectory.profile_type(), ProfileType::kJerkLimited);
  EXPECT_DOUBLE_EQ(trajectory.duration(), 12.0);
  EXPECT_DOUBLE_EQ(trajectory.Evaluate(0.5).jerk[0], 1.0);
  EXPECT_DOUBLE_EQ(trajectory.Evaluate(0.1).jerk[1], 1.0);  // jerk stays at its limit
  EXPECT_NEAR(trajectory.Evaluate(6.0).position[1], 0.25, 1e-15);
  EXPECT_EQ(trajectory.Evaluate(12.0).position, Eigen::Vector2d(10, 0.5));
  EXPECT_GT(trajectory.Evaluate(12.0 - 1e-3).velocity[1], 0.0);

  const JointTrajectory phased = PlanPointToPoint(Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 0.5), limits,
                                                  ProfileType::kJerkLimited, Synchronization::kPhase);
  EXPECT_DOUBLE_EQ(phased.duration(), 12.0);
  EXPECT_NEAR(phased.Evaluate(3.0).position[1], phased.Evaluate(3.0).position[0] / 20.0, 1e-15);
}

TEST(TrajectoryPlannerTest, ZeroMotionIsAZeroDurationTrajectory) {
  const KinematicLimits limits = Limits(Eigen::Vector3d::Ones(), Eigen::Vector3d::Ones(), Eigen::Vector3d::Ones());
  const Eigen::Vector3d q(0.1, -0.2, 0.3);
  for (ProfileType profile : {ProfileType::kTrapezoidal, ProfileType::kJerkLimited}) {
    for (Synchronization sync : {Synchronization::kTime, Synchronization::kPhase}) {
      const JointTrajectory trajectory = PlanPointToPoint(q, q, limits, profile, sync);
      EXPECT_EQ(trajectory.duration(), 0.0);
      EXPECT_EQ(trajectory.Evaluate(0.0).position, q);
      EXPECT_EQ(trajectory.Evaluate(1.0).velocity, Eigen::Vector3d::Zero());
    }
  }
}

TEST(TrajectoryPlannerTest, ZeroDistanceJointsStayExactlyPut) {
  const KinematicLimits limits = Limits(Eigen::Vector3d::Ones(), Eigen::Vector3d::Ones(), Eigen::Vector3d::Ones());
  const Eigen::Vector3d q0(0.1, -0.2, 0.3), q1(1.1, -0.2, -0.7);
  for (ProfileType profile : {ProfileType::kTrapezoidal, ProfileType::kJerkLimited}) {
    for (Synchronization sync : {Synchronization::kTime, Synchronization::kPhase}) {
      const JointTrajectory trajectory = PlanPointToPoint(q0, q1, limits, profile, sync);
      for (double t = 0.0; t < trajectory.duration(); t += 0.05) {
        const JointTrajectory::State s = trajectory.Evaluate(t);
        EXPECT_EQ(s.position[1], -0.2);
        EXPECT_EQ(s.velocity[1], 0.0);
      }
    }
  }
}

TEST(TrajectoryPlannerTest, ReplanningIntoATrajectoryGivesTheSameResult) {
  const KinematicLimits limits =
      Limits(Eigen::Vector2d(1, 2), Eigen::Vector2d(3, 4), Eigen::Vector2d(50, 60));
  JointTrajectory reused = PlanPath({Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), Eigen::Vector2d(2, 0)}, limits);
  PlanPointToPoint(Eigen::Vector2d(0.3, 0.1), Eigen::Vector2d(-1, 2), limits, ProfileType::kJerkLimited,
                   Synchronization::kPhase, &reused);
  const JointTrajectory fresh = PlanPointToPoint(Eigen::Vector2d(0.3, 0.1), Eigen::Vector2d(-1, 2), limits,
                                                 ProfileType::kJerkLimited, Synchronization::kPhase);
  EXPECT_EQ(reused.num_segments(), 1);
  EXPECT_EQ(reused.duration(), fresh.duration());
  EXPECT_EQ(reused.BreakTimes(), fresh.BreakTimes());
  for (double t = 0.0; t < fresh.duration(); t += 0.01) {
    EXPECT_EQ(reused.Evaluate(t).position, fresh.Evaluate(t).position);
  }
}

TEST(TrajectoryPlannerTest, RejectsBadInputNamingTheJoint) {
  const KinematicLimits limits = Limits(Eigen::Vector3d::Ones(), Eigen::Vector3d::Ones());
  const Eigen::Vector3d q(0, 0, 0);
  TRACEPICK_EXPECT_THROWS_MESSAGE(PlanPointToPoint(Eigen::Vector2d(0, 0), q, limits), std::logic_error,
                                  "PlanPointToPoint: q_start has 2 entries but the limits have 3 joints");
  TRACEPICK_EXPECT_THROWS_MESSAGE(PlanPointToPoint(q, Eigen::Vector3d(0, std::nan(""), 0), limits),
                                  std::logic_error, "PlanPointToPoint: q_goal, joint 1 must be finite, got nan");
  TRACEPICK_EXPECT_THROWS_MESSAGE(PlanPointToPoint(q, Eigen::Vector3d(0, 0, kInf), limits), std::logic_error,
                                  "joint 2 must be finite, got inf");
  TRACEPICK_EXPECT_THROWS_MESSAGE(PlanPointToPoint(q, q, limits, ProfileType::kJerkLimited), std::logic_error,
                                  "max_jerk is empty but a jerk-limited profile was requested");
  KinematicLimits bad = limits;
  bad.max_acceleration[2] = -1.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(PlanPointToPoint(q, q, bad), std::logic_error,
                                  "KinematicLimits: max_acceleration of joint 2 must be positive and finite, got -1");
  TRACEPICK_EXPECT_THROWS_MESSAGE(PlanPath({}, limits), std::logic_error, "PlanPath: the waypoint list is empty");
  TRACEPICK_EXPECT_THROWS_MESSAGE(PlanPath({q, q, Eigen::Vector2d(1, 1)}, limits), std::logic_error,
                                  "PlanPath: waypoint 2 has 2 entries but the limits have 3 joints");
  TRACEPICK_EXPECT_THROWS_MESSAGE(PlanPath({q, Eigen::Vector3d(std::nan(""), 0, 0)}, limits), std::logic_error,
                                  "PlanPath: waypoint 1, joint 0 must be finite, got nan");
  TRACEPICK_EXPECT_THROWS_MESSAGE(
      PlanPointToPoint(q, q, limits, ProfileType::kTrapezoidal, Synchronization::kTime, nullptr), std::logic_error,
      "trajectory is null");
  TRACEPICK_EXPECT_THROWS_MESSAGE(PlanPointToPoint(Eigen::Vector3d(-1e308, 0, 0), Eigen::Vector3d(1e308, 0, 0), limits),
                                  std::logic_error, "PlanPointToPoint: the motion of joint 0 overflows");
  TRACEPICK_EXPECT_THROWS_MESSAGE(PlanPath({q, q, Eigen::Vector3d(0, 1e308, 0), Eigen::Vector3d(0, -1e308, 0)}, limits),
                                  std::logic_error, "PlanPath: the motion of joint 1 in segment 2 overflows");
  // A failed replan leaves the trajectory as it was.
  JointTrajectory trajectory = PlanPointToPoint(q, Eigen::Vector3d(1, 1, 1), limits);
  const double duration = trajectory.duration();
  EXPECT_THROW(PlanPointToPoint(q, Eigen::Vector3d(1, std::nan(""), 1), limits, ProfileType::kTrapezoidal,
                                Synchronization::kTime, &trajectory),
               std::logic_error);
  EXPECT_EQ(trajectory.duration(), duration);
}

}  // namespace
}  // namespace tracepick::motion
