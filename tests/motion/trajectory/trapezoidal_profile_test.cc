#include "tracepick/systems/motion/trajectory/trapezoidal_profile.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"
#include "trajectory_test_util.h"

namespace tracepick::motion {
namespace {

using test::kInf;
using test::LogUniform;
using test::ProfileIsValid;
using test::Uniform;

TEST(TrapezoidalProfileTest, CruisesAtTheVelocityLimitWhenTheDistanceAllows) {
  // 4 rad at 1 rad/s, 1 rad/s²: 1 s up to speed, 3 s cruise, 1 s down.
  const TrapezoidalProfile p = TrapezoidalProfile::TimeOptimal(4.0, 1.0, 1.0);
  EXPECT_DOUBLE_EQ(p.duration(), 5.0);
  EXPECT_DOUBLE_EQ(p.acceleration_time(), 1.0);
  EXPECT_DOUBLE_EQ(p.cruise_time(), 3.0);
  EXPECT_DOUBLE_EQ(p.peak_velocity(), 1.0);
  EXPECT_DOUBLE_EQ(p.acceleration(), 1.0);
  EXPECT_DOUBLE_EQ(p.Evaluate(0.5).position, 0.125);
  EXPECT_DOUBLE_EQ(p.Evaluate(0.5).acceleration, 1.0);
  EXPECT_DOUBLE_EQ(p.Evaluate(2.5).position, 2.0);
  EXPECT_DOUBLE_EQ(p.Evaluate(2.5).velocity, 1.0);
  EXPECT_DOUBLE_EQ(p.Evaluate(4.5).position, 4.0 - 0.125);
  EXPECT_DOUBLE_EQ(p.Evaluate(4.5).velocity, 0.5);
  EXPECT_DOUBLE_EQ(p.Evaluate(4.5).acceleration, -1.0);
  EXPECT_EQ(p.Evaluate(4.5).jerk, 0.0);
  EXPECT_EQ(p.Evaluate(5.0).position, 4.0);
  EXPECT_EQ(p.Evaluate(99.0).position, 4.0);
  EXPECT_EQ(p.Evaluate(-1.0).position, 0.0);
  const auto switches = p.switch_times();
  EXPECT_DOUBLE_EQ(switches[0], 1.0);
  EXPECT_DOUBLE_EQ(switches[1], 4.0);
  EXPECT_DOUBLE_EQ(switches[2], 5.0);
}

TEST(TrapezoidalProfileTest, IsTriangularWhenTheVelocityLimitIsNotReached) {
  // 0.25 rad at 1 rad/s² peaks at 0.5 rad/s < 1 rad/s after 0.5 s.
  const TrapezoidalProfile p = TrapezoidalProfile::TimeOptimal(0.25, 1.0, 1.0);
  EXPECT_DOUBLE_EQ(p.duration(), 1.0);
  EXPECT_DOUBLE_EQ(p.acceleration_time(), 0.5);
  EXPECT_EQ(p.cruise_time(), 0.0);
  EXPECT_DOUBLE_EQ(p.peak_velocity(), 0.5);
  EXPECT_DOUBLE_EQ(p.Evaluate(0.5).position, 0.125);
  // At the boundary (d = v²/a) both shapes agree: 2 s, no cruise.
  const TrapezoidalProfile edge = TrapezoidalProfile::TimeOptimal(1.0, 1.0, 1.0);
  EXPECT_DOUBLE_EQ(edge.duration(), 2.0);
  EXPECT_NEAR(edge.cruise_time(), 0.0, 1e-15);
}

TEST(TrapezoidalProfileTest, NegativeDistanceMirrorsThePositiveOne) {
  const TrapezoidalProfile p = TrapezoidalProfile::TimeOptimal(-3.0, 2.0, 4.0);
  // 3 / 2 + 2 / 4 = 2 s: 0.5 s accelerating, 1 s cruising.
  EXPECT_DOUBLE_EQ(p.duration(), 2.0);
  EXPECT_DOUBLE_EQ(p.distance(), -3.0);
  EXPECT_DOUBLE_EQ(p.peak_velocity(), -2.0);
  const TrapezoidalProfile q = TrapezoidalProfile::TimeOptimal(3.0, 2.0, 4.0);
  for (double t : {0.1, 0.5, 0.9, 1.5, 1.7, 1.99}) {
    EXPECT_EQ(p.Evaluate(t).position, -q.Evaluate(t).position) << t;
    EXPECT_EQ(p.Evaluate(t).velocity, -q.Evaluate(t).velocity) << t;
    EXPECT_EQ(p.Evaluate(t).acceleration, -q.Evaluate(t).acceleration) << t;
  }
  EXPECT_EQ(p.Evaluate(2.0).position, -3.0);
}

TEST(TrapezoidalProfileTest, ZeroDistanceIsAZeroDurationRest) {
  const TrapezoidalProfile p = TrapezoidalProfile::TimeOptimal(0.0, 1.0, 1.0);
  EXPECT_EQ(p.duration(), 0.0);
  EXPECT_EQ(p.Evaluate(0.0).position, 0.0);
  EXPECT_EQ(p.Evaluate(1.0).velocity, 0.0);
  const TrapezoidalProfile stretched = TrapezoidalProfile::WithDuration(0.0, 1.0, 1.0, 3.0);
  EXPECT_EQ(stretched.Evaluate(1.0).position, 0.0);
  EXPECT_EQ(TrapezoidalProfile().duration(), 0.0);
}

TEST(TrapezoidalProfileTest, WithDurationLowersTheCruiseVelocity) {
  // 4 rad, a = 1: v² - 5 v + 4 = 0 gives v = 1 for T = 5 (the optimum with v_max = 2 is 4 s).
  const TrapezoidalProfile p = TrapezoidalProfile::WithDuration(4.0, 2.0, 1.0, 5.0);
  EXPECT_DOUBLE_EQ(p.duration(), 5.0);
  EXPECT_DOUBLE_EQ(p.peak_velocity(), 1.0);
  EXPECT_DOUBLE_EQ(p.acceleration(), 1.0);
  EXPECT_DOUBLE_EQ(p.acceleration_time(), 1.0);
  EXPECT_DOUBLE_EQ(p.cruise_time(), 3.0);
  EXPECT_DOUBLE_EQ(TrapezoidalProfile::TimeOptimal(4.0, 2.0, 1.0).duration(), 4.0);
  // A triangle stretched gets a cruise.
  const TrapezoidalProfile t = TrapezoidalProfile::WithDuration(-0.25, 1.0, 1.0, 2.0);
  EXPECT_DOUBLE_EQ(t.duration(), 2.0);
  EXPECT_GT(t.cruise_time(), 0.0);
  EXPECT_EQ(t.Evaluate(2.0).position, -0.25);
  // Exactly the optimum, or a rounding below it, gives the optimum.
  const TrapezoidalProfile optimal = TrapezoidalProfile::TimeOptimal(4.0, 2.0, 1.0);
  EXPECT_EQ(TrapezoidalProfile::WithDuration(4.0, 2.0, 1.0, 4.0).peak_velocity(), optimal.peak_velocity());
  EXPECT_EQ(TrapezoidalProfile::WithDuration(4.0, 2.0, 1.0, 4.0 * (1 - 1e-13)).duration(), optimal.duration());
}

TEST(TrapezoidalProfileTest, RejectsBadArguments) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrapezoidalProfile::TimeOptimal(std::nan(""), 1, 1), std::logic_error,
                                  "TrapezoidalProfile::TimeOptimal: distance must be finite, got nan");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrapezoidalProfile::TimeOptimal(kInf, 1, 1), std::logic_error, "distance");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrapezoidalProfile::TimeOptimal(1, 0, 1), std::logic_error,
                                  "max_velocity must be positive and finite, got 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrapezoidalProfile::TimeOptimal(1, 1, -2), std::logic_error,
                                  "max_acceleration must be positive and finite, got -2");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrapezoidalProfile::WithDuration(4, 2, 1, 3.5), std::logic_error,
                                  "TrapezoidalProfile::WithDuration: duration 3.5 is shorter than the minimum 4");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrapezoidalProfile::WithDuration(4, 2, 1, kInf), std::logic_error,
                                  "duration must be finite, got inf");
  TRACEPICK_EXPECT_THROWS_MESSAGE(TrapezoidalProfile::TimeOptimal(1, 1, 1).Evaluate(std::nan("")),
                                  std::logic_error, "TrapezoidalProfile::Evaluate: the time is NaN");
}

TEST(TrapezoidalProfileTest, ExtremeDistancesGiveFiniteProfiles) {
  for (double d : {1e-300, -1e-200, 1e-20, 1e6}) {
    const TrapezoidalProfile p = TrapezoidalProfile::TimeOptimal(d, 3.0, 0.01);
    EXPECT_TRUE(std::isfinite(p.duration())) << d;
    EXPECT_EQ(p.Evaluate(p.duration()).position, d);
    EXPECT_TRUE(ProfileIsValid(p, d, 3.0, 0.01, kInf)) << d;
    const TrapezoidalProfile q = TrapezoidalProfile::WithDuration(d, 3.0, 0.01, 1e3 + 2 * p.duration());
    EXPECT_TRUE(ProfileIsValid(q, d, 3.0, 0.01, kInf)) << d;
  }
  // Below the smallest normal number the velocity underflows: a step, never a NaN.
  const TrapezoidalProfile step = TrapezoidalProfile::WithDuration(5e-324, 1.0, 1.0, 1e10);
  EXPECT_EQ(step.Evaluate(1.0).position, 5e-324);
  EXPECT_EQ(step.Evaluate(1.0).velocity, 0.0);
}

// The closed forms, independently: T = d / v + v / a when d >= v² / a, else 2 sqrt(d / a).
double ReferenceMinimumTime(double d, double v, double a) {
  d = std::abs(d);
  return d >= v * v / a ? d / v + v / a : 2.0 * std::sqrt(d / a);
}

TEST(TrapezoidalProfileTest, RandomProfilesAreOptimalAndWithinLimits) {
  std::mt19937_64 rng(20240601);
  for (int trial = 0; trial < 3000; ++trial) {
    const double d = test::RandomDistance(rng);
    const double v = LogUniform(rng, 0.01, 50.0);
    const double a = LogUniform(rng, 0.01, 1e3);
    const TrapezoidalProfile optimal = TrapezoidalProfile::TimeOptimal(d, v, a);
    ASSERT_NEAR(optimal.duration(), ReferenceMinimumTime(d, v, a), 1e-12 * ReferenceMinimumTime(d, v, a))
        << d << " " << v << " " << a;
    ASSERT_TRUE(ProfileIsValid(optimal, d, v, a, kInf));
    // Optimality: the limit of the phase is active (bang-bang acceleration, cruise at v_max
    // or no cruise at all).
    if (d != 0.0) {
      EXPECT_EQ(optimal.acceleration(), a);
      EXPECT_TRUE(optimal.cruise_time() <= 1e-12 * optimal.duration() || std::abs(optimal.peak_velocity()) == v);
    }
    const double T = optimal.duration() * (1.0 + LogUniform(rng, 1e-12, 100.0));
    const TrapezoidalProfile stretched = TrapezoidalProfile::WithDuration(d, v, a, T);
    if (d != 0.0) {
      ASSERT_NEAR(stretched.duration(), T, 1e-12 * T) << d << " " << v << " " << a;
    }
    ASSERT_TRUE(ProfileIsValid(stretched, d, v, a, kInf));
  }
}

}  // namespace
}  // namespace tracepick::motion
