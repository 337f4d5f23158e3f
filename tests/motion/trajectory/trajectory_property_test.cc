// Randomized properties of the synchronized planners: for thousands of random start/goal pairs
// and limits (tiny and zero distances, limits spanning decades across joints) the sampled
// trajectories stay within every limit, start and end at rest exactly at the endpoints, stop
// together, have the optimal duration, are continuous (C1, or C2 when jerk-limited) and, when
// phase-synchronized, stay on the straight segment.

#include <algorithm>
#include <cmath>
#include <random>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tracepick/systems/motion/trajectory/trajectory_planner.h"
#include "trajectory_test_util.h"

namespace tracepick::motion {
namespace {

using test::kLimitSlack;
using test::LogUniform;
using test::Uniform;

constexpr int kJoints = 6;
constexpr int kCases = 2000;

struct Case {
  Eigen::VectorXd q0, q1;
  KinematicLimits limits;
};

Case RandomCase(std::mt19937_64& rng) {
  Case c;
  c.q0.resize(kJoints);
  c.q1.resize(kJoints);
  c.limits.max_velocity.resize(kJoints);
  c.limits.max_acceleration.resize(kJoints);
  c.limits.max_jerk.resize(kJoints);
  const bool all_tiny = Uniform(rng, 0, 1) < 0.03;
  const bool no_motion = Uniform(rng, 0, 1) < 0.01;
  for (int i = 0; i < kJoints; ++i) {
    c.q0[i] = Uniform(rng, -3.0, 3.0);
    double d = test::RandomDistance(rng);
    if (all_tiny) d = LogUniform(rng, 1e-12, 1e-9);
    if (no_motion) d = 0.0;
    c.q1[i] = c.q0[i] + d;
    c.limits.max_velocity[i] = LogUniform(rng, 0.02, 30.0);
    c.limits.max_acceleration[i] = LogUniform(rng, 0.05, 500.0);
    c.limits.max_jerk[i] = LogUniform(rng, 0.5, 2e4);
  }
  return c;
}

// The duration each mode must have, from the 1-D time-optimal profiles: the slowest joint's
// optimum for kTime; for kPhase the optimum of the straight line, whose path parameter (the
// largest joint distance L) is bound by the smallest limit_i * L / |delta_i|.
double ExpectedDuration(const Case& c, ProfileType profile, Synchronization sync) {
  const auto& l = c.limits;
  const Eigen::VectorXd delta = c.q1 - c.q0;
  const bool jerk = profile == ProfileType::kJerkLimited;
  if (sync == Synchronization::kTime) {
    double T = 0.0;
    for (int i = 0; i < kJoints; ++i) {
      T = std::max(T, jerk ? DoubleSProfile::TimeOptimal(delta[i], l.max_velocity[i], l.max_acceleration[i],
                                                         l.max_jerk[i])
                                 .duration()
                           : TrapezoidalProfile::TimeOptimal(delta[i], l.max_velocity[i], l.max_acceleration[i])
                                 .duration());
    }
    return T;
  }
  const double length = delta.cwiseAbs().maxCoeff();
  if (length == 0.0) return 0.0;
  double v = test::kInf, a = test::kInf, j = test::kInf;
  for (int i = 0; i < kJoints; ++i) {
    if (delta[i] == 0.0) continue;
    const double share = std::abs(delta[i]) / length;
    v = std::min(v, l.max_velocity[i] / share);
    a = std::min(a, l.max_acceleration[i] / share);
    j = std::min(j, l.max_jerk[i] / share);
  }
  return jerk ? DoubleSProfile::TimeOptimal(length, v, a, j).duration()
              : TrapezoidalProfile::TimeOptimal(length, v, a).duration();
}

// Where a check failed, streamed only on a failure.
struct JointAt {
  int joint;
  double t, T;
};

std::ostream& operator<<(std::ostream& out, const JointAt& w) {
  const auto precision = out.precision(17);
  out << " for joint " << w.joint << " at t = " << w.t << " of " << w.T;
  out.precision(precision);
  return out;
}

::testing::AssertionResult TrajectoryIsValid(const Case& c, ProfileType profile, Synchronization sync) {
  const JointTrajectory trajectory = PlanPointToPoint(c.q0, c.q1, c.limits, profile, sync);
  const KinematicLimits& l = c.limits;
  const bool jerk_limited = profile == ProfileType::kJerkLimited;
  const double T = trajectory.duration();
  const Eigen::VectorXd delta = c.q1 - c.q0;

  // Optimal duration. Phase synchronization can only be slower than time synchronization.
  const double expected = ExpectedDuration(c, profile, sync);
  if (!(std::abs(T - expected) <= 1e-12 * expected)) {
    return ::testing::AssertionFailure() << "duration " << T << " != optimum " << expected;
  }
  if (sync == Synchronization::kPhase && T < ExpectedDuration(c, profile, Synchronization::kTime) * (1 - 1e-12)) {
    return ::testing::AssertionFailure() << "phase-synchronized faster than the slowest joint";
  }

  // Exact endpoints at rest.
  for (double t : {0.0, T, T + 1.0}) {
    const JointTrajectory::State s = trajectory.Evaluate(t);
    if (s.position != (t == 0.0 ? c.q0 : c.q1) || !s.velocity.isZero(0) || !s.acceleration.isZero(0)) {
      return ::testing::AssertionFailure() << "not at rest at the endpoint at t = " << t;
    }
  }
  if (T == 0.0) return ::testing::AssertionSuccess();

  // Every moving joint is still moving just before T and already moving just after 0: they
  // start and stop together.
  const JointTrajectory::State early = trajectory.Evaluate(1e-7 * T);
  const JointTrajectory::State late = trajectory.Evaluate(T * (1 - 1e-7));
  for (int i = 0; i < kJoints; ++i) {
    if (delta[i] == 0.0) continue;
    if (!(early.velocity[i] * delta[i] > 0.0) || !(late.velocity[i] * delta[i] > 0.0)) {
      return ::testing::AssertionFailure() << "joint " << i << " is not moving at both ends (v "
                                           << early.velocity[i] << ", " << late.velocity[i] << ")";
    }
  }

  // Dense samples and the switch times (and either side of them).
  const std::vector<double> times = test::DenseTimes(T, 400, trajectory.BreakTimes());
  const int longest = [&] {
    Eigen::Index k;
    delta.cwiseAbs().maxCoeff(&k);
    return static_cast<int>(k);
  }();
  const double p_tol = 8 * std::numeric_limits<double>::epsilon() * (c.q0.cwiseAbs().maxCoeff() + 4.0);
  JointTrajectory::State previous = trajectory.Evaluate(0.0), s;
  double t_previous = 0.0;
  for (double t : times) {
    trajectory.Evaluate(t, &s);
    // Sample times are rounded to ulp(t): allow the limits' rates over that much more time.
    const double dt = t - t_previous + test::TimeRounding(t);
    for (int i = 0; i < kJoints; ++i) {
      const JointAt where{i, t, T};
      const double v = l.max_velocity[i], a = l.max_acceleration[i], j = l.max_jerk[i];
      if (!std::isfinite(s.position[i]) || !std::isfinite(s.velocity[i]) || !std::isfinite(s.acceleration[i]) ||
          !std::isfinite(s.jerk[i])) {
        return ::testing::AssertionFailure() << "non-finite state" << where;
      }
      if (std::abs(s.velocity[i]) > v * (1 + kLimitSlack)) {
        return ::testing::AssertionFailure() << "velocity " << s.velocity[i] << " > " << v << where;
      }
      if (std::abs(s.acceleration[i]) > a * (1 + kLimitSlack)) {
        return ::testing::AssertionFailure() << "acceleration " << s.acceleration[i] << " > " << a << where;
      }
      if (jerk_limited && std::abs(s.jerk[i]) > j * (1 + kLimitSlack)) {
        return ::testing::AssertionFailure() << "jerk " << s.jerk[i] << " > " << j << where;
      }
      // Lipschitz bounds between consecutive samples: continuous position and velocity, and
      // acceleration when jerk-limited.
      if (std::abs(s.position[i] - previous.position[i]) > v * dt * (1 + kLimitSlack) + p_tol) {
        return ::testing::AssertionFailure() << "position jumps by " << s.position[i] - previous.position[i]
                                             << where;
      }
      if (std::abs(s.velocity[i] - previous.velocity[i]) > a * dt * (1 + kLimitSlack) + 1e-12 * v) {
        return ::testing::AssertionFailure() << "velocity jumps by " << s.velocity[i] - previous.velocity[i]
                                             << where;
      }
      if (jerk_limited &&
          std::abs(s.acceleration[i] - previous.acceleration[i]) > j * dt * (1 + kLimitSlack) + 1e-12 * a) {
        return ::testing::AssertionFailure() << "acceleration jumps by "
                                             << s.acceleration[i] - previous.acceleration[i] << where;
      }
      // Rest-to-rest profiles never overshoot or reverse.
      if (delta[i] == 0.0 ? s.position[i] != c.q0[i] || s.velocity[i] != 0.0 : s.velocity[i] * delta[i] < 0.0) {
        return ::testing::AssertionFailure() << "moves against its distance" << where;
      }
    }
    if (sync == Synchronization::kPhase) {
      // On the segment: every joint's progress is the longest joint's fraction of its distance.
      const double fraction = (s.position[longest] - c.q0[longest]) / delta[longest];
      for (int i = 0; i < kJoints; ++i) {
        if (std::abs(s.position[i] - c.q0[i] - fraction * delta[i]) > p_tol + 1e-15 * std::abs(delta[i])) {
          return ::testing::AssertionFailure() << "joint " << i << " leaves the straight segment by "
                                               << s.position[i] - c.q0[i] - fraction * delta[i] << " at t = " << t;
        }
        const double v_expected = s.velocity[longest] * delta[i] / delta[longest];
        if (std::abs(s.velocity[i] - v_expected) > 1e-14 * std::abs(v_expected) + 1e-300) {
          return ::testing::AssertionFailure() << "joint " << i << " velocity is off the segment direction at t = "
                                               << t;
        }
      }
    }
    previous = s;
    t_previous = t;
  }
  return ::testing::AssertionSuccess();
}

void RunCases(ProfileType profile, Synchronization sync, uint64_t seed) {
  std::mt19937_64 rng(seed);
  for (int k = 0; k < kCases; ++k) {
    const Case c = RandomCase(rng);
    ASSERT_TRUE(TrajectoryIsValid(c, profile, sync)) << "case " << k << "\n q0 " << c.q0.transpose().format(
        Eigen::IOFormat(17)) << "\n q1 " << c.q1.transpose().format(Eigen::IOFormat(17));
  }
}

TEST(TrajectoryPropertyTest, TrapezoidalTimeSynchronized) {
  RunCases(ProfileType::kTrapezoidal, Synchronization::kTime, 1);
}
TEST(TrajectoryPropertyTest, TrapezoidalPhaseSynchronized) {
  RunCases(ProfileType::kTrapezoidal, Synchronization::kPhase, 2);
}
TEST(TrajectoryPropertyTest, JerkLimitedTimeSynchronized) {
  RunCases(ProfileType::kJerkLimited, Synchronization::kTime, 3);
}
TEST(TrajectoryPropertyTest, JerkLimitedPhaseSynchronized) {
  RunCases(ProfileType::kJerkLimited, Synchronization::kPhase, 4);
}

// Multi-waypoint paths: continuous through the waypoints, at rest exactly on each, durations add.
TEST(TrajectoryPropertyTest, PathsAreContinuousThroughTheWaypoints) {
  std::mt19937_64 rng(5);
  for (int k = 0; k < 300; ++k) {
    const Case c = RandomCase(rng);
    std::vector<Eigen::VectorXd> waypoints = {c.q0};
    const int count = 1 + static_cast<int>(Uniform(rng, 0, 5));
    for (int w = 0; w < count; ++w) {
      Eigen::VectorXd q = waypoints.back();
      for (int i = 0; i < kJoints; ++i) q[i] += test::RandomDistance(rng);
      waypoints.push_back(q);
    }
    const ProfileType profile = k % 2 ? ProfileType::kJerkLimited : ProfileType::kTrapezoidal;
    const Synchronization sync = k % 4 < 2 ? Synchronization::kTime : Synchronization::kPhase;
    const JointTrajectory path = PlanPath(waypoints, c.limits, profile, sync);
    ASSERT_EQ(path.num_segments(), count);
    double sum = 0.0;
    for (int w = 0; w < count; ++w) {
      sum += PlanPointToPoint(waypoints[w], waypoints[w + 1], c.limits, profile, sync).duration();
      const JointTrajectory::State s = path.Evaluate(path.segment_start_time(w + 1));
      ASSERT_EQ(s.position, waypoints[w + 1]);
      ASSERT_TRUE(s.velocity.isZero(0));
    }
    ASSERT_NEAR(path.duration(), sum, 1e-12 * sum);
    const std::vector<double> times = test::DenseTimes(path.duration(), 1000, path.BreakTimes());
    JointTrajectory::State previous = path.Evaluate(0.0), s;
    double t_previous = 0.0;
    for (double t : times) {
      path.Evaluate(t, &s);
      const double dt = t - t_previous + test::TimeRounding(t);
      for (int i = 0; i < kJoints; ++i) {
        ASSERT_LE(std::abs(s.position[i] - previous.position[i]),
                  c.limits.max_velocity[i] * dt * (1 + kLimitSlack) + 1e-14)
            << "case " << k << " joint " << i << " t " << t;
        ASSERT_LE(std::abs(s.velocity[i] - previous.velocity[i]),
                  c.limits.max_acceleration[i] * dt * (1 + kLimitSlack) + 1e-12 * c.limits.max_velocity[i])
            << "case " << k << " joint " << i << " t " << t;
      }
      previous = s;
      t_previous = t;
    }
  }
}

}  // namespace
}  // namespace tracepick::motion
