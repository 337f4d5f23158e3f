#pragma once

namespace tracepick::motion {

/// Which 1-D profile every joint (or the path parameter) follows between two waypoints.
enum class ProfileType {
  /// Acceleration-limited: TrapezoidalProfile. Velocity is continuous (C1), acceleration jumps.
  kTrapezoidal,
  /// Jerk-limited: DoubleSProfile. Acceleration is continuous (C2); needs KinematicLimits::max_jerk.
  kJerkLimited,
};

/// How the joints of one point-to-point motion are made to start and stop together.
enum class Synchronization {
  /// Time-synchronized: the motion takes T = max over joints of that joint's time-optimal
  /// duration, the least any motion within the per-joint limits can take, and every other joint
  /// is re-timed to exactly T in its own profile shape, with a lower cruise velocity and its
  /// acceleration (and jerk) still at the limit. The joint-space path is in general not a
  /// straight line.
  kTime,
  /// Phase-synchronized: every joint follows q0 + s(t) (q1 - q0) / |q1 - q0|_inf with one shared
  /// 1-D profile s(t), time-optimal under the tightest per-joint limit ratios, so the joint-space
  /// path is the straight segment, to rounding (handy for collision checking). The duration is the
  /// least any straight-line motion within the limits can take; it is >= the kTime duration and
  /// equal to it when the same joint has the smallest limit-to-distance ratio for every limit
  /// (e.g. when the limits are proportional to the distances).
  kPhase,
};

}  // namespace tracepick::motion
