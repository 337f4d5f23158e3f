#pragma once

#include <array>

#include "tracepick/systems/motion/trajectory/profile_sample.h"

namespace tracepick::motion {

/// Jerk-limited ("double S", seven segments) rest-to-rest motion of one coordinate over a signed
/// `distance` with |v| <= max_velocity, |a| <= max_acceleration and |j| <= max_jerk. Jerk is
/// +j, 0, -j while accelerating, 0 while cruising, and -j, 0, +j while decelerating; the
/// constant-acceleration segments vanish when max_acceleration is not reached and the cruise
/// vanishes when max_velocity is not reached. Position, velocity and acceleration are continuous
/// (C2); the profile starts and ends with zero velocity and acceleration.
///
/// A cheap value type (nine doubles). The deceleration is the mirror image of the acceleration
/// measured back from the end, so position(duration()) is `distance` exactly.
class DoubleSProfile {
 public:
  /// Zero distance, zero duration.
  DoubleSProfile() = default;

  /// The minimum-time profile: among all rest-to-rest motions (zero velocity and acceleration at
  /// both ends) that respect the three limits, none covers `distance` in less time. Throws
  /// std::logic_error for a non-finite distance or a limit that is not positive and finite.
  static DoubleSProfile TimeOptimal(double distance, double max_velocity, double max_acceleration,
                                    double max_jerk);

  /// The profile of the same family that takes exactly `duration` (>= the time-optimal one): jerk
  /// and (where reached) acceleration stay at their limits and the cruise velocity v is lowered
  /// to the root of duration = |distance| / v + t_acc(v), t_acc the time to reach v from rest
  /// (a quadratic when max_acceleration is reached, a cubic solved in closed form and polished by
  /// Newton otherwise). A `duration` below the optimum by at most 1e-12 relative is taken as the
  /// optimum; further below throws std::logic_error, as do the arguments TimeOptimal rejects
  /// and a non-finite duration.
  static DoubleSProfile WithDuration(double distance, double max_velocity, double max_acceleration,
                                     double max_jerk, double duration);

  double distance() const { return sign_ * distance_; }
  double duration() const { return duration_; }
  /// Signed cruise (or peak) velocity.
  double peak_velocity() const { return sign_ * velocity_; }
  /// Magnitude of the peak acceleration (max_acceleration when reached).
  double peak_acceleration() const { return acceleration_; }
  /// Magnitude of the jerk in the jerk segments.
  double jerk() const { return jerk_; }
  /// Length of each of the four jerk segments.
  double jerk_time() const { return jerk_time_; }
  /// Length of the whole acceleration phase (jerk up, constant acceleration, jerk down).
  double acceleration_time() const { return acceleration_time_; }
  double cruise_time() const { return cruise_time_; }
  /// The ends of the seven segments (some coincide when a segment has zero length).
  std::array<double, 7> switch_times() const;

  /// State at time t (seconds from the start); at rest at 0 before the start and at distance()
  /// after the end. Throws std::logic_error if t is NaN.
  ProfileSample Evaluate(double t) const;

 private:
  // Builds the profile of magnitude `distance` (>= 0) from its cruise velocity. A positive
  // `duration` fixes the end time (re-timed profiles end exactly together); zero makes the cruise
  // the distance left after accelerating and braking, negative means no cruise (time-optimal
  // without reaching max_velocity).
  static DoubleSProfile FromPeakVelocity(double distance, double velocity, double max_acceleration,
                                         double max_jerk, double sign, double duration);
  // The acceleration phase (0 <= t <= acceleration_time_), positive direction.
  ProfileSample EvaluateAcceleration(double t) const;

  double sign_ = 1.0;
  double distance_ = 0.0;  // magnitude
  double velocity_ = 0.0;
  double acceleration_ = 0.0;
  double jerk_ = 0.0;
  double jerk_time_ = 0.0;
  double acceleration_time_ = 0.0;
  double cruise_time_ = 0.0;
  double duration_ = 0.0;
};

}  // namespace tracepick::motion
