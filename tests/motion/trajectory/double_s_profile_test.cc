#include "tracepick/systems/motion/trajectory/double_s_profile.h"

#include <algorithm>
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

TEST(DoubleSProfileTest, ReachesBothLimits) {
  // 10 rad, v = a = j = 1: 1 s jerk up to a = 1, 0 s at it (v = 1 is reached exactly when the
  // acceleration returns to 0 after another 1 s), 8 s cruise, mirrored down: 12 s.
  const DoubleSProfile p = DoubleSProfile::TimeOptimal(10.0, 1.0, 1.0, 1.0);
  EXPECT_DOUBLE_EQ(p.duration(), 12.0);
  EXPECT_DOUBLE_EQ(p.jerk_time(), 1.0);
  EXPECT_DOUBLE_EQ(p.acceleration_time(), 2.0);
  EXPECT_DOUBLE_EQ(p.cruise_time(), 8.0);
  EXPECT_DOUBLE_EQ(p.peak_velocity(), 1.0);
  EXPECT_DOUBLE_EQ(p.peak_acceleration(), 1.0);
  EXPECT_DOUBLE_EQ(p.Evaluate(1.0).position, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(p.Evaluate(1.0).velocity, 0.5);
  EXPECT_DOUBLE_EQ(p.Evaluate(0.5).jerk, 1.0);
  EXPECT_DOUBLE_EQ(p.Evaluate(1.5).jerk, -1.0);
  EXPECT_DOUBLE_EQ(p.Evaluate(2.0).position, 1.0);  // v t_acc / 2
  EXPECT_DOUBLE_EQ(p.Evaluate(6.0).position, 5.0);
  EXPECT_DOUBLE_EQ(p.Evaluate(10.5).jerk, -1.0);
  EXPECT_DOUBLE_EQ(p.Evaluate(11.5).jerk, 1.0);
  EXPECT_DOUBLE_EQ(p.Evaluate(11.0).position, 10.0 - 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(p.Evaluate(11.0).acceleration, -1.0);
  EXPECT_EQ(p.Evaluate(12.0).position, 10.0);

  // With a constant-acceleration segment: a = 1 reached after 1 s, held 1 s, v = 2 at 3 s.
  const DoubleSProfile q = DoubleSProfile::TimeOptimal(20.0, 2.0, 1.0, 1.0);
  EXPECT_DOUBLE_EQ(q.acceleration_time(), 3.0);
  EXPECT_DOUBLE_EQ(q.cruise_time(), 20.0 / 2.0 - 3.0);
  EXPECT_DOUBLE_EQ(q.duration(), 13.0);
  EXPECT_DOUBLE_EQ(q.Evaluate(1.5).acceleration, 1.0);
  EXPECT_EQ(q.Evaluate(1.5).jerk, 0.0);
  EXPECT_DOUBLE_EQ(q.Evaluate(1.5).velocity, 1.0);
}

TEST(DoubleSProfileTest, VelocityReachedButNotAcceleration) {
  // a_max = 2 would need v >= a²/j = 4; v_max = 1 is reached with a peak of sqrt(v j) = 1.
  const DoubleSProfile p = DoubleSProfile::TimeOptimal(10.0, 1.0, 2.0, 1.0);
  EXPECT_DOUBLE_EQ(p.duration(), 12.0);
  EXPECT_DOUBLE_EQ(p.peak_acceleration(), 1.0);
  EXPECT_DOUBLE_EQ(p.jerk_time(), 1.0);
  EXPECT_DOUBLE_EQ(p.cruise_time(), 8.0);
}

TEST(DoubleSProfileTest, AccelerationReachedButNotVelocity) {
  // 4 rad, v_max = 10, a = j = 1: v² + v - 4 = 0, v = (sqrt(17) - 1) / 2, T = 2 (v + 1).
  const DoubleSProfile p = DoubleSProfile::TimeOptimal(4.0, 10.0, 1.0, 1.0);
  const double v = (std::sqrt(17.0) - 1.0) / 2.0;
  EXPECT_DOUBLE_EQ(p.peak_velocity(), v);
  EXPECT_DOUBLE_EQ(p.peak_acceleration(), 1.0);
  EXPECT_DOUBLE_EQ(p.duration(), 1.0 + std::sqrt(17.0));
  EXPECT_EQ(p.cruise_time(), 0.0);
  EXPECT_DOUBLE_EQ(p.Evaluate(p.duration() / 2).position, 2.0);
}

TEST(DoubleSProfileTest, NeitherLimitReached) {
  // 2 rad, j = 2, large v and a: four jerk segments of cbrt(d / (2 j)) = cbrt(0.5) s.
  const DoubleSProfile p = DoubleSProfile::TimeOptimal(-2.0, 10.0, 10.0, 2.0);
  const double tj = std::cbrt(0.5);
  EXPECT_DOUBLE_EQ(p.jerk_time(), tj);
  EXPECT_DOUBLE_EQ(p.duration(), 4.0 * tj);
  EXPECT_DOUBLE_EQ(p.peak_acceleration(), 2.0 * tj);
  EXPECT_DOUBLE_EQ(p.peak_velocity(), -2.0 * tj * tj);
  EXPECT_NEAR(p.Evaluate(2.0 * tj).position, -1.0, 1e-15);
  EXPECT_DOUBLE_EQ(p.Evaluate(0.5 * tj).jerk, -2.0);
  EXPECT_EQ(p.Evaluate(p.duration()).position, -2.0);
}

TEST(DoubleSProfileTest, WithDurationLowersTheCruiseVelocity) {
  // v = a = j = 1 over 10 rad takes 12 s at v = 1 = a² / j, so any slower profile stays below
  // a_max (the cubic regime): for 22 s the jerk time u solves 2 u³ - 22 u² + 10 = 0, v = u².
  const DoubleSProfile p = DoubleSProfile::WithDuration(10.0, 1.0, 1.0, 1.0, 22.0);
  EXPECT_NEAR(p.duration(), 22.0, 1e-13);
  const double u = p.jerk_time();
  EXPECT_NEAR(2 * u * u * u - 22 * u * u + 10, 0.0, 1e-12);
  EXPECT_NEAR(p.peak_velocity(), u * u, 1e-15);
  EXPECT_EQ(p.Evaluate(22.0).position, 10.0);
  // Quadratic regime: 20 rad, v_max = 2 (optimum 13 s) stretched to 14 s keeps a = 1:
  // 20 / v + v + 1 = 14, v = (13 - sqrt(89)) / 2.
  const DoubleSProfile q = DoubleSProfile::WithDuration(20.0, 2.0, 1.0, 1.0, 14.0);
  EXPECT_DOUBLE_EQ(q.peak_velocity(), (13.0 - std::sqrt(89.0)) / 2.0);
  EXPECT_DOUBLE_EQ(q.peak_acceleration(), 1.0);
  EXPECT_NEAR(q.duration(), 14.0, 1e-13);
  const DoubleSProfile optimal = DoubleSProfile::TimeOptimal(20.0, 2.0, 1.0, 1.0);
  EXPECT_EQ(DoubleSProfile::WithDuration(20.0, 2.0, 1.0, 1.0, 13.0).duration(), optimal.duration());
}

TEST(DoubleSProfileTest, RejectsBadArguments) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(DoubleSProfile::TimeOptimal(1, 1, 1, 0), std::logic_error,
                                  "DoubleSProfile::TimeOptimal: max_jerk must be positive and finite, got 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(DoubleSProfile::TimeOptimal(1, 1, kInf, 1), std::logic_error,
                                  "max_acceleration must be positive and finite, got inf");
  TRACEPICK_EXPECT_THROWS_MESSAGE(DoubleSProfile::TimeOptimal(-kInf, 1, 1, 1), std::logic_error,
                                  "distance must be finite, got -inf");
  TRACEPICK_EXPECT_THROWS_MESSAGE(DoubleSProfile::WithDuration(20, 2, 1, 1, 12.9), std::logic_error,
                                  "DoubleSProfile::WithDuration: duration 12.9 is shorter than the minimum 13");
  TRACEPICK_EXPECT_THROWS_MESSAGE(DoubleSProfile().Evaluate(std::nan("")), std::logic_error, "the time is NaN");
}

TEST(DoubleSProfileTest, ExtremeDistancesGiveFiniteProfiles) {
  for (double d : {1e-300, -1e-200, 1e-20, 1e6}) {
    const DoubleSProfile p = DoubleSProfile::TimeOptimal(d, 3.0, 0.5, 20.0);
    EXPECT_TRUE(ProfileIsValid(p, d, 3.0, 0.5, 20.0)) << d;
    const DoubleSProfile q = DoubleSProfile::WithDuration(d, 3.0, 0.5, 20.0, 1e3 + 2 * p.duration());
    EXPECT_TRUE(ProfileIsValid(q, d, 3.0, 0.5, 20.0)) << d;
    EXPECT_NEAR(q.duration(), 1e3 + 2 * p.duration(), 1e-12 * q.duration()) << d;
  }
}

// An independent optimum: the farthest any rest-to-rest double S of duration T can go is
// max over the peak velocity v of v (T - t_acc(v)) (concave in v), found by golden section;
// the minimum time for d is where that reaches d (bisection).
double AccelerationTime(double v, double a, double j) { return v * j >= a * a ? v / a + a / j : 2 * std::sqrt(v / j); }

double FarthestDistance(double T, double v_max, double a, double j) {
  // The largest v whose acceleration phase fits in T / 2.
  const double v_fit = T / 2 >= 2 * a / j ? a * (T / 2 - a / j) : j * (T / 4) * (T / 4);
  double lo = 0.0, hi = std::min(v_max, v_fit);
  const auto f = [&](double v) { return v * (T - AccelerationTime(v, a, j)); };
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int i = 0; i < 200; ++i) {
    const double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    if (f(x1) < f(x2)) lo = x1; else hi = x2;
  }
  return f(0.5 * (lo + hi));
}

double ReferenceMinimumTime(double d, double v, double a, double j) {
  double lo = 0.0, hi = 1e-6;
  while (FarthestDistance(hi, v, a, j) < d) hi *= 2;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (FarthestDistance(mid, v, a, j) < d ? lo : hi) = mid;
  }
  return hi;
}

TEST(DoubleSProfileTest, MatchesAnIndependentNumericalOptimum) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const double d = LogUniform(rng, 1e-6, 6.3);
    const double v = LogUniform(rng, 0.01, 50.0);
    const double a = LogUniform(rng, 0.01, 1e3);
    const double j = LogUniform(rng, 0.1, 1e5);
    const double T = DoubleSProfile::TimeOptimal(d, v, a, j).duration();
    ASSERT_NEAR(T, ReferenceMinimumTime(d, v, a, j), 1e-8 * T) << d << " " << v << " " << a << " " << j;
  }
}

TEST(DoubleSProfileTest, RandomProfilesAreSaturatedAndWithinLimits) {
  std::mt19937_64 rng(20240602);
  for (int trial = 0; trial < 3000; ++trial) {
    const double d = test::RandomDistance(rng);
    const double v = LogUniform(rng, 0.01, 50.0);
    const double a = LogUniform(rng, 0.01, 1e3);
    const double j = LogUniform(rng, 0.1, 1e5);
    const DoubleSProfile optimal = DoubleSProfile::TimeOptimal(d, v, a, j);
    ASSERT_TRUE(ProfileIsValid(optimal, d, v, a, j));
    if (d != 0.0) {
      // Time-optimal structure: jerk at its limit; the acceleration at its limit or no
      // constant-acceleration segment; the velocity at its limit or no cruise.
      EXPECT_EQ(optimal.jerk(), j);
      EXPECT_TRUE(optimal.peak_acceleration() == a ||
                  optimal.acceleration_time() <= 2 * optimal.jerk_time() * (1 + 1e-12));
      EXPECT_TRUE(std::abs(optimal.peak_velocity()) == v || optimal.cruise_time() == 0.0);
    }
    const double T = optimal.duration() * (1.0 + LogUniform(rng, 1e-12, 100.0));
    const DoubleSProfile stretched = DoubleSProfile::WithDuration(d, v, a, j, T);
    if (d != 0.0) {
      ASSERT_NEAR(stretched.duration(), T, 1e-12 * T) << d << " " << v << " " << a << " " << j;
    }
    ASSERT_TRUE(ProfileIsValid(stretched, d, v, a, j));
  }
}

}  // namespace
}  // namespace tracepick::motion
