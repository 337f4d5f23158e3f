#pragma once

// Helpers shared by the trajectory tests: random arguments and checks of sampled profiles.

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <ostream>
#include <vector>

#include <gtest/gtest.h>

#include "tracepick/systems/motion/trajectory/profile_sample.h"

namespace tracepick::motion::test {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Allowed relative excess over a limit (the brief: 1e-9).
constexpr double kLimitSlack = 1e-9;

inline double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

inline double LogUniform(std::mt19937_64& rng, double lo, double hi) {
  return std::exp(Uniform(rng, std::log(lo), std::log(hi)));
}

/// A signed distance: 10% zero, 15% tiny (1e-12 .. 1e-5), else up to 2 pi.
inline double RandomDistance(std::mt19937_64& rng) {
  const double kind = Uniform(rng, 0.0, 1.0);
  const double sign = Uniform(rng, 0.0, 1.0) < 0.5 ? -1.0 : 1.0;
  if (kind < 0.10) return 0.0;
  if (kind < 0.25) return sign * LogUniform(rng, 1e-12, 1e-5);
  return sign * LogUniform(rng, 1e-4, 6.3);
}

/// Sample times over [0, T]: `count` evenly spaced, every time in `corners` and 1e-9 T either
/// side of it, clamped to [0, T] and sorted.
inline std::vector<double> DenseTimes(double T, int count, const std::vector<double>& corners) {
  std::vector<double> times;
  for (int k = 0; k <= count; ++k) times.push_back(T * k / count);
  const double eps = 1e-9 * T;
  for (double c : corners) {
    for (double t : {c - eps, c, c + eps}) times.push_back(std::clamp(t, 0.0, T));
  }
  std::sort(times.begin(), times.end());
  return times;
}

/// The rounding of a sample time t, as a time step: a few ulp.
inline double TimeRounding(double t) { return 4.0 * std::numeric_limits<double>::epsilon() * std::abs(t); }

/// Where a 1-D check failed (streamed only on a failure: building text per sample is slow).
struct Where {
  double t, T, distance, v_max, a_max, j_max;
};

inline std::ostream& operator<<(std::ostream& out, const Where& w) {
  const auto precision = out.precision(17);
  out << " at t = " << w.t << " of " << w.T << " (distance " << w.distance << ", limits " << w.v_max << ", "
      << w.a_max << ", " << w.j_max << ")";
  out.precision(precision);
  return out;
}

/// Checks a 1-D rest-to-rest profile by sampling: limits (jerk only when finite) respected to
/// kLimitSlack, at rest at 0 and `distance` exactly at both ends, monotone, and position,
/// velocity (and, with a finite jerk limit, acceleration) Lipschitz with the next limit's
/// constant between consecutive samples, which makes them continuous.
template <typename Profile>
::testing::AssertionResult ProfileIsValid(const Profile& profile, double distance, double v_max, double a_max,
                                          double j_max) {
  const double T = profile.duration();
  if (!std::isfinite(T) || T < 0.0) return ::testing::AssertionFailure() << "duration " << T;
  const auto switches = profile.switch_times();
  const std::vector<double> times = DenseTimes(T, 300, std::vector<double>(switches.begin(), switches.end()));
  const ProfileSample start = profile.Evaluate(0.0);
  const ProfileSample end = profile.Evaluate(T);
  if (start.position != 0.0 || start.velocity != 0.0 || start.acceleration != 0.0) {
    return ::testing::AssertionFailure() << "not at rest at 0 at the start";
  }
  if (end.position != distance || end.velocity != 0.0 || end.acceleration != 0.0) {
    return ::testing::AssertionFailure() << "end " << end.position << " (v " << end.velocity << ") != " << distance;
  }
  const double sign = distance < 0.0 ? -1.0 : 1.0;
  const double p_tol = 4.0 * std::numeric_limits<double>::epsilon() * std::abs(distance);
  ProfileSample previous = start;
  double t_previous = 0.0;
  for (double t : times) {
    const ProfileSample s = profile.Evaluate(t);
    const Where where{t, T, distance, v_max, a_max, j_max};
    // Sample times are rounded to ulp(t): allow the limits' rates over that much more time.
    const double dt = t - t_previous + TimeRounding(t);
    if (!std::isfinite(s.position) || !std::isfinite(s.velocity) || !std::isfinite(s.acceleration) ||
        !std::isfinite(s.jerk)) {
      return ::testing::AssertionFailure() << "non-finite state" << where;
    }
    if (std::abs(s.velocity) > v_max * (1 + kLimitSlack)) {
      return ::testing::AssertionFailure() << "velocity " << s.velocity << where;
    }
    if (std::abs(s.acceleration) > a_max * (1 + kLimitSlack)) {
      return ::testing::AssertionFailure() << "acceleration " << s.acceleration << where;
    }
    if (std::isfinite(j_max) && std::abs(s.jerk) > j_max * (1 + kLimitSlack)) {
      return ::testing::AssertionFailure() << "jerk " << s.jerk << where;
    }
    if (sign * (s.position - previous.position) < -p_tol) {
      return ::testing::AssertionFailure() << "moves backwards" << where;
    }
    if (std::abs(s.position - previous.position) > v_max * dt * (1 + kLimitSlack) + p_tol) {
      return ::testing::AssertionFailure() << "position jumps by " << s.position - previous.position << where;
    }
    if (std::abs(s.velocity - previous.velocity) > a_max * dt * (1 + kLimitSlack) + 1e-12 * v_max) {
      return ::testing::AssertionFailure() << "velocity jumps by " << s.velocity - previous.velocity << where;
    }
    if (std::isfinite(j_max) &&
        std::abs(s.acceleration - previous.acceleration) > j_max * dt * (1 + kLimitSlack) + 1e-12 * a_max) {
      return ::testing::AssertionFailure() << "acceleration jumps by " << s.acceleration - previous.acceleration
                                           << where;
    }
    previous = s;
    t_previous = t;
  }
  return ::testing::AssertionSuccess();
}

}  // namespace tracepick::motion::test
