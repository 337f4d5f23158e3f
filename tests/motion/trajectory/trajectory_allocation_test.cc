// Planning allocates only the returned trajectory's own storage; replanning into a trajectory
// and evaluating into a reused state allocate nothing: both run in control loops. Every malloc
// counts, Eigen's included (tests/test_utilities/allocation_counter.h).

#include <gtest/gtest.h>

#include "tracepick/tests/test_utilities/allocation_counter.h"

#include "tracepick/systems/motion/trajectory/trajectory_planner.h"

namespace tracepick::motion {
namespace {

using tracepick::test::CountAllocations;

KinematicLimits Ur10Limits() {
  KinematicLimits limits;
  limits.max_velocity = (Eigen::VectorXd(6) << 2.09, 2.09, 3.14, 3.14, 3.14, 3.14).finished();
  limits.max_acceleration = Eigen::VectorXd::Constant(6, 8.0);
  limits.max_jerk = Eigen::VectorXd::Constant(6, 200.0);
  return limits;
}

TEST(TrajectoryAllocationTest, PlanningAllocatesOnlyTheTrajectory) {
  const KinematicLimits limits = Ur10Limits();
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(6);
  const Eigen::VectorXd q1 = (Eigen::VectorXd(6) << 1, -2, 0.5, 0, 3, -1).finished();
  for (ProfileType profile : {ProfileType::kTrapezoidal, ProfileType::kJerkLimited}) {
    for (Synchronization sync : {Synchronization::kTime, Synchronization::kPhase}) {
      long allocations = 0;
      {
        CountAllocations guard;
        const JointTrajectory trajectory = PlanPointToPoint(q0, q1, limits, profile, sync);
        allocations = guard.count();
      }
      // The waypoint matrix, the segment start times and the profiles.
      EXPECT_EQ(allocations, 3);

      JointTrajectory reused = PlanPointToPoint(q1, q0, limits, profile, sync);
      JointTrajectory::State state = reused.Evaluate(0.0);
      {
        CountAllocations guard;
        PlanPointToPoint(q0, q1, limits, profile, sync, &reused);
        for (double t = 0.0; t < reused.duration(); t += 0.01) reused.Evaluate(t, &state);
        allocations = guard.count();
      }
      EXPECT_EQ(allocations, 0);
    }
  }
}

TEST(TrajectoryAllocationTest, FixedSizeArgumentsAreNotCopied) {
  const KinematicLimits limits = Ur10Limits();
  const Eigen::Matrix<double, 6, 1> q0 = Eigen::Matrix<double, 6, 1>::Zero();
  const Eigen::Matrix<double, 6, 1> q1 = Eigen::Matrix<double, 6, 1>::Constant(0.5);
  long allocations = 0;
  {
    CountAllocations guard;
    const JointTrajectory trajectory = PlanPointToPoint(q0, q1, limits);
    allocations = guard.count();
  }
  EXPECT_EQ(allocations, 3);
}

}  // namespace
}  // namespace tracepick::motion
