#pragma once

#include <array>

#include "tracepick/systems/motion/trajectory/profile_sample.h"

namespace tracepick::motion {

/// Rest-to-rest motion of one coordinate over a signed `distance` with |v| <= max_velocity and
/// |a| <= max_acceleration: accelerate at +-a, cruise at the peak velocity, decelerate at -+a
/// (no cruise, "triangular", when the distance is too short to reach max_velocity). Jerk is
/// unbounded at the three switches; Evaluate reports it as 0.
///
/// A cheap value type (seven doubles). The profile is symmetric: the deceleration is evaluated as
/// the mirror image of the acceleration measured back from the end, so position(duration()) is
/// `distance` exactly.
class TrapezoidalProfile {
 public:
  /// Zero distance, zero duration.
  TrapezoidalProfile() = default;

  /// The minimum-time profile: no rest-to-rest motion within the limits covers `distance` in
  /// less time. Throws std::logic_error for a non-finite distance or a limit that is not positive
  /// and finite.
  static TrapezoidalProfile TimeOptimal(double distance, double max_velocity, double max_acceleration);

  /// The profile of the same family that takes exactly `duration` (>= the time-optimal duration):
  /// acceleration stays at max_acceleration and the cruise velocity is lowered to the root of
  /// duration = |distance| / v + v / max_acceleration. A `duration` below the optimum by at most
  /// 1e-12 relative is taken as the optimum (rounding of a caller's max); further below throws
  /// std::logic_error, as do the arguments TimeOptimal rejects and a non-finite duration.
  static TrapezoidalProfile WithDuration(double distance, double max_velocity, double max_acceleration,
                                         double duration);

  double distance() const { return sign_ * distance_; }
  double duration() const { return duration_; }
  /// Signed cruise (or, when triangular, peak) velocity.
  double peak_velocity() const { return sign_ * velocity_; }
  /// Magnitude of the acceleration during the first and last phase.
  double acceleration() const { return acceleration_; }
  /// Length of the acceleration phase (equal to the deceleration phase).
  double acceleration_time() const { return acceleration_time_; }
  double cruise_time() const { return cruise_time_; }
  /// End of acceleration, end of cruise, end of motion.
  std::array<double, 3> switch_times() const {
    return {acceleration_time_, acceleration_time_ + cruise_time_, duration_};
  }

  /// State at time t (seconds from the start); at rest at 0 before the start and at distance()
  /// after the end. Throws std::logic_error if t is NaN.
  ProfileSample Evaluate(double t) const;

 private:
  // Builds the profile of magnitude `distance` (>= 0) from its cruise velocity. A positive
  // `duration` fixes the end time (re-timed profiles end exactly together); zero makes the cruise
  // the distance left after accelerating and braking.
  static TrapezoidalProfile FromPeakVelocity(double distance, double velocity, double acceleration,
                                             double sign, double duration);

  double sign_ = 1.0;
  double distance_ = 0.0;  // magnitude
  double velocity_ = 0.0;
  double acceleration_ = 0.0;
  double acceleration_time_ = 0.0;
  double cruise_time_ = 0.0;
  double duration_ = 0.0;
};

}  // namespace tracepick::motion
