#include "tracepick/systems/motion/trajectory/trapezoidal_profile.h"

#include <algorithm>
#include <cmath>

#include "tracepick/systems/motion/trajectory/trajectory_checks.h"

namespace tracepick::motion {
namespace {

void CheckArguments(const char* where, double distance, double max_velocity, double max_acceleration) {
  internal::CheckFinite(where, "distance", distance);
  internal::CheckPositiveFinite(where, "max_velocity", max_velocity);
  internal::CheckPositiveFinite(where, "max_acceleration", max_acceleration);
}

}  // namespace

TrapezoidalProfile TrapezoidalProfile::FromPeakVelocity(double distance, double velocity,
                                                        double acceleration, double sign, double duration) {
  TrapezoidalProfile profile;
  profile.sign_ = sign;
  profile.distance_ = distance;
  if (!(velocity > 0.0)) {
    // Zero distance, or one so small (below ~1e-300) that the velocity underflowed: no motion
    // is representable, so the profile steps to `distance` at t = 0.
    return profile;
  }
  profile.velocity_ = velocity;
  profile.acceleration_ = acceleration;
  profile.acceleration_time_ = velocity / acceleration;
  // The accelerating half and the mirrored decelerating half meet when distance = v * (t_acc +
  // t_cruise); the velocity was solved for that, so either form of the cruise is consistent to
  // rounding (which may make it slightly negative at the triangular limit).
  if (duration > 0.0) {
    profile.cruise_time_ = std::max(0.0, duration - 2.0 * profile.acceleration_time_);
    profile.duration_ = duration;
  } else {
    profile.cruise_time_ = std::max(0.0, distance / velocity - profile.acceleration_time_);
    profile.duration_ = 2.0 * profile.acceleration_time_ + profile.cruise_time_;
  }
  return profile;
}

TrapezoidalProfile TrapezoidalProfile::TimeOptimal(double distance, double max_velocity,
                                                   double max_acceleration) {
  CheckArguments("TrapezoidalProfile::TimeOptimal", distance, max_velocity, max_acceleration);
  const double sign = distance < 0.0 ? -1.0 : 1.0;
  const double d = std::abs(distance);
  // Bang-bang in acceleration with a cruise at the velocity limit if the distance allows it
  // (d >= v_max² / a_max), else a triangle whose peak sqrt(d * a_max) stays below v_max.
  if (d * max_acceleration >= max_velocity * max_velocity) {
    return FromPeakVelocity(d, max_velocity, max_acceleration, sign, 0.0);
  }
  const double t_acc = std::sqrt(d / max_acceleration);
  return FromPeakVelocity(d, max_acceleration * t_acc, max_acceleration, sign, 2.0 * t_acc);
}

TrapezoidalProfile TrapezoidalProfile::WithDuration(double distance, double max_velocity,
                                                    double max_acceleration, double duration) {
  constexpr char kWhere[] = "TrapezoidalProfile::WithDuration";
  CheckArguments(kWhere, distance, max_velocity, max_acceleration);
  internal::CheckFinite(kWhere, "duration", duration);
  const TrapezoidalProfile optimal = TimeOptimal(distance, max_velocity, max_acceleration);
  if (duration <= optimal.duration_) {
    internal::CheckNotFasterThanOptimal(kWhere, duration, optimal.duration_, distance);
    return optimal;
  }
  const double d = optimal.distance_;
  if (d == 0.0) return optimal;
  // duration = d / v + v / a  <=>  v² - a T v + a d = 0; the smaller root keeps t_acc <= T / 2.
  // Written as 2 (d / T) / (1 + sqrt(1 - 4 d / (a T²))): no cancellation, no overflow.
  const double x = 4.0 * d / (max_acceleration * duration * duration);
  if (!(x < 1.0)) return optimal;  // only by rounding at the triangular optimum
  double velocity = 2.0 * (d / duration) / (1.0 + std::sqrt(1.0 - x));
  velocity = std::min(velocity, optimal.velocity_);  // never above the optimum's (rounding)
  return FromPeakVelocity(d, velocity, max_acceleration, optimal.sign_, duration);
}

ProfileSample TrapezoidalProfile::Evaluate(double t) const {
  internal::CheckTime("TrapezoidalProfile::Evaluate", t);
  ProfileSample s;
  if (!(t > 0.0)) return s;
  if (t >= duration_) {
    s.position = sign_ * distance_;
    return s;
  }
  if (t < acceleration_time_) {
    s.position = 0.5 * acceleration_ * t * t;
    s.velocity = acceleration_ * t;
    s.acceleration = acceleration_;
  } else if (t < acceleration_time_ + cruise_time_) {
    s.position = velocity_ * (t - 0.5 * acceleration_time_);
    s.velocity = velocity_;
  } else {
    // Deceleration as the mirror of the acceleration, measured back from the end (at most
    // t_acc: rounding of the switch time must not raise the velocity above the cruise).
    const double r = std::min(duration_ - t, acceleration_time_);
    s.position = distance_ - 0.5 * acceleration_ * r * r;
    s.velocity = acceleration_ * r;
    s.acceleration = -acceleration_;
  }
  s.position *= sign_;
  s.velocity *= sign_;
  s.acceleration *= sign_;
  return s;
}

}  // namespace tracepick::motion
