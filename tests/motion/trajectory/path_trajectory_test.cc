#include "tracepick/systems/motion/trajectory/path_trajectory.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/motion/cartesian/cartesian_line.h"
#include "tracepick/systems/motion/kinematics/joint_limits.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"
#include "tracepick/systems/motion/kinematics/ur_kinematics.h"
#include "tracepick/systems/motion/trajectory/trajectory_planner.h"

namespace tracepick::motion {
namespace {

KinematicLimits Ur10Limits() {
  const JointLimits limits = JointLimits::Ur10Default();
  return KinematicLimits(limits.velocity(), limits.acceleration());
}

// Every sample within the limits (up to rounding), and the reported velocity is the derivative of
// the position (central differences), so the bound is on the real motion.
void ExpectWithinLimits(const PathTrajectory& trajectory, const KinematicLimits& limits) {
  const double dt = 1e-3;
  const JointTrajectory::Samples s = trajectory.Sample(dt);
  for (int k = 0; k < s.times.size(); ++k) {
    for (int i = 0; i < trajectory.num_joints(); ++i) {
      ASSERT_LE(std::abs(s.velocity(i, k)), limits.max_velocity[i] * (1 + 1e-9)) << "joint " << i << " t " << s.times[k];
      ASSERT_LE(std::abs(s.acceleration(i, k)), limits.max_acceleration[i] * (1 + 1e-9))
          << "joint " << i << " t " << s.times[k];
    }
  }
  for (int k = 1; k + 2 < s.times.size(); ++k) {
    const Eigen::VectorXd fd = (s.position.col(k + 1) - s.position.col(k - 1)) / (2 * dt);
    const double scale = s.velocity.col(k).cwiseAbs().maxCoeff() + 1e-3;
    ASSERT_LT((fd - s.velocity.col(k)).cwiseAbs().maxCoeff(), 0.02 * scale + 1e-3) << "t " << s.times[k];
  }
}

TEST(PathTrajectoryTest, FollowsACartesianApproachWithoutStoppingAtItsSamples) {
  const RobotModel model = RobotModel::FromUrdfFile(FindModelFile("ur10/ur10.urdf"));
  const Eigen::Isometry3d X_ET = model.CalcFixedPose("tool0", "tcp_s");
  const UrKinematics kinematics;
  const JointLimits limits = JointLimits::Ur10Default();
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  start.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  start.translation() = Eigen::Vector3d(0.7, 0.1, 0.25);
  Eigen::Isometry3d goal = start;
  goal.translation().z() = 0.15;  // a 100 mm approach along the pad axis
  Vector6d seed;
  seed << 0.0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0.0;
  const Vector6d q0 = kinematics.SolveTool(start, X_ET, seed, limits).best().q;
  const CartesianLineResult line = PlanCartesianLine(kinematics, X_ET, start, goal, q0, limits);
  ASSERT_TRUE(line.ok) << line.reason;
  ASSERT_GT(line.waypoints.size(), 40u);

  const PathTrajectory trajectory(line.waypoints, Ur10Limits());
  ExpectWithinLimits(trajectory, Ur10Limits());
  EXPECT_EQ(trajectory.Evaluate(0.0).position, line.waypoints.front());
  EXPECT_EQ(trajectory.Evaluate(trajectory.duration()).position, line.waypoints.back());
  EXPECT_EQ(trajectory.Evaluate(trajectory.duration() + 1.0).velocity.norm(), 0.0);

  // The tool stays on the straight line between the samples (within 0.1 mm).
  const JointTrajectory::Samples s = trajectory.Sample(2e-3);
  double worst = 0.0;
  for (int k = 0; k < s.times.size(); ++k) {
    const Vector6d q = s.position.col(k);
    const Eigen::Vector3d p = (kinematics.CalcFlangePose(q) * X_ET).translation();
    worst = std::max(worst, std::hypot(p.x() - 0.7, p.y() - 0.1));
    EXPECT_GE(p.z(), 0.15 - 1e-4);
    EXPECT_LE(p.z(), 0.25 + 1e-4);
  }
  EXPECT_LT(worst, 1e-4);

  // Stopping at every sample (PlanPath) takes many times longer.
  const JointTrajectory stop_and_go = PlanPath(line.waypoints, Ur10Limits());
  EXPECT_LT(trajectory.duration() * 3, stop_and_go.duration());
}

TEST(PathTrajectoryTest, RandomSmoothPathsNeverExceedALimit) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 30; ++trial) {
    // A random cubic curve in joint space, sampled at 30 points.
    Eigen::MatrixXd c(6, 4);
    for (int i = 0; i < c.size(); ++i) c.data()[i] = u(rng);
    std::vector<Eigen::VectorXd> points;
    for (int k = 0; k < 30; ++k) {
      const double x = k / 29.0;
      points.push_back(c.col(0) + x * c.col(1) + x * x * c.col(2) + x * x * x * c.col(3));
    }
    KinematicLimits limits(Eigen::VectorXd::Constant(6, 0.5 + trial * 0.1), Eigen::VectorXd::Constant(6, 1.0 + trial));
    const PathTrajectory trajectory(points, limits);
    SCOPED_TRACE("trial " + std::to_string(trial));
    ExpectWithinLimits(trajectory, limits);
    EXPECT_EQ(trajectory.Evaluate(1e9).position, points.back());
  }
}

TEST(PathTrajectoryTest, OneOrRepeatedWaypointsRestThere) {
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(6, 0.3);
  const PathTrajectory trajectory({q, q, q}, Ur10Limits());
  EXPECT_EQ(trajectory.duration(), 0.0);
  EXPECT_EQ(trajectory.waypoints().cols(), 1);
  EXPECT_EQ(trajectory.Evaluate(0.5).position, q);
  EXPECT_EQ(trajectory.Sample(0.1).times.size(), 1);
}

TEST(PathTrajectoryTest, ANearDuplicateWaypointDoesNotSlowThePath) {
  // A straight 0.1 rad line in 20 samples, once as it is and once with the start repeated 1e-7
  // rad off (the trajectory block prepends its reference, which can sit that close to the first
  // IK sample): both take the same time, and both end exactly at the last sample.
  std::vector<Eigen::VectorXd> line;
  for (int k = 0; k <= 20; ++k) line.push_back(Eigen::VectorXd::Constant(6, 0.3 + 0.005 * k));
  std::vector<Eigen::VectorXd> near = line;
  near.insert(near.begin() + 1, line.front() + Eigen::VectorXd::Constant(6, 1e-7));
  const PathTrajectory plain(line, Ur10Limits()), repeated(near, Ur10Limits());
  EXPECT_GT(plain.duration(), 0.05);
  EXPECT_NEAR(repeated.duration(), plain.duration(), 1e-9);
  EXPECT_EQ(repeated.Evaluate(repeated.duration()).position, line.back());
  EXPECT_EQ(repeated.Evaluate(0.0).position, line.front());
  // A near last sample goes, the last one stays.
  std::vector<Eigen::VectorXd> near_end = line;
  near_end.insert(near_end.end() - 1, line.back() - Eigen::VectorXd::Constant(6, 1e-7));
  const PathTrajectory end(near_end, Ur10Limits());
  EXPECT_NEAR(end.duration(), plain.duration(), 1e-9);
  EXPECT_EQ(end.Evaluate(end.duration()).position, line.back());
  // Two waypoints closer than the merge distance are still a (tiny) motion to the last one.
  const PathTrajectory tiny({line.front(), line.front() + Eigen::VectorXd::Constant(6, 1e-8)}, Ur10Limits());
  EXPECT_EQ(tiny.Evaluate(tiny.duration()).position, line.front() + Eigen::VectorXd::Constant(6, 1e-8));
}

TEST(PathTrajectoryTest, BrakingStopsOnThePathWithinTheLimits) {
  std::vector<Eigen::VectorXd> arc;
  for (int k = 0; k <= 40; ++k) {
    const double a = M_PI / 2 * k / 40.0;
    arc.push_back((Eigen::VectorXd(6) << std::sin(a), 1.0 - std::cos(a), 0.2, 0.0, 0.1 * a, 0.0).finished());
  }
  const PathTrajectory full(arc, Ur10Limits());
  const double t = 0.4 * full.duration();
  const PathTrajectory braked = full.BrakedAt(t);
  EXPECT_FALSE(full.braked());
  EXPECT_TRUE(braked.braked());
  EXPECT_LT(braked.duration(), full.duration());
  EXPECT_GT(braked.duration(), t);
  // The same motion before t, no jump at t, within the limits while braking, at rest on the arc.
  EXPECT_EQ(braked.Evaluate(0.5 * t).position, full.Evaluate(0.5 * t).position);
  EXPECT_LT((braked.Evaluate(t).velocity - full.Evaluate(t).velocity).norm(), 1e-9);
  ExpectWithinLimits(braked, Ur10Limits());
  const JointTrajectory::State rest = braked.Evaluate(braked.duration() + 1.0);
  EXPECT_LT(rest.velocity.norm(), 1e-12);
  EXPECT_NEAR(std::hypot(rest.position[0], rest.position[1] - 1.0), 1.0, 1e-3);
  EXPECT_GT(rest.position[0], full.Evaluate(t).position[0]);
  EXPECT_LT(rest.position[0], arc.back()[0]);
  // Braking at rest changes nothing.
  EXPECT_EQ(full.BrakedAt(0.0).duration(), full.duration());
  EXPECT_EQ(full.BrakedAt(full.duration()).Evaluate(full.duration()).position, arc.back());
  TRACEPICK_EXPECT_THROWS_MESSAGE(full.BrakedAt(std::nan("")), std::logic_error, "NaN");
  TRACEPICK_EXPECT_THROWS_MESSAGE(full.BrakedAt(t, -1.0), std::logic_error, "deceleration");
}

// A motion timed at 0.4 of the limits (a gentle approach) that brakes at the full limits' path
// deceleration stops 1 / 0.4^2 = 6.25 times sooner, and still within the full limits.
TEST(PathTrajectoryTest, AGentleMotionBrakesAtTheFullLimits) {
  std::vector<Eigen::VectorXd> line;
  for (int k = 0; k <= 20; ++k) line.push_back(Eigen::VectorXd::Constant(6, 0.01 * k));
  const KinematicLimits full_limits = Ur10Limits();
  const KinematicLimits gentle(0.4 * full_limits.max_velocity, 0.16 * full_limits.max_acceleration);
  const PathTrajectory gentle_path(line, gentle);
  const double full_deceleration = PathTrajectory(line, full_limits).max_path_acceleration();
  EXPECT_NEAR(full_deceleration / gentle_path.max_path_acceleration(), 1.0 / 0.16, 1e-9);
  const double t = 0.5 * gentle_path.duration();
  const PathTrajectory soft = gentle_path.BrakedAt(t);
  const PathTrajectory hard = gentle_path.BrakedAt(t, full_deceleration);
  const double from = gentle_path.Evaluate(t).position[0];
  const double soft_distance = soft.Evaluate(soft.duration()).position[0] - from;
  const double hard_distance = hard.Evaluate(hard.duration()).position[0] - from;
  EXPECT_GT(soft_distance, 0.0);
  EXPECT_NEAR(hard_distance / soft_distance, 0.16, 1e-6);
  EXPECT_NEAR((hard.duration() - t) / (soft.duration() - t), 0.16, 1e-9);
  ExpectWithinLimits(hard, full_limits);
}

TEST(PathTrajectoryTest, RejectsBadInput) {
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  TRACEPICK_EXPECT_THROWS_MESSAGE(PathTrajectory({}, Ur10Limits()), std::logic_error, "waypoint list is empty");
  TRACEPICK_EXPECT_THROWS_MESSAGE(PathTrajectory({q, Eigen::VectorXd::Zero(5)}, Ur10Limits()), std::logic_error,
                                  "waypoint 1 has 5 joints but the limits have 6");
  Eigen::VectorXd nan = q;
  nan[3] = std::nan("");
  TRACEPICK_EXPECT_THROWS_MESSAGE(PathTrajectory({q, nan}, Ur10Limits()), std::logic_error, "waypoint 1 is not finite");
  const PathTrajectory trajectory({q, Eigen::VectorXd::Ones(6)}, Ur10Limits());
  TRACEPICK_EXPECT_THROWS_MESSAGE(trajectory.Evaluate(std::nan("")), std::logic_error, "t is NaN");
  TRACEPICK_EXPECT_THROWS_MESSAGE(trajectory.Sample(0.0), std::logic_error, "dt = 0");
}

}  // namespace
}  // namespace tracepick::motion
