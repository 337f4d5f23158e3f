#pragma once

#include <limits>
#include <vector>

#include <Eigen/Core>

#include "tracepick/systems/motion/trajectory/joint_trajectory.h"
#include "tracepick/systems/motion/trajectory/kinematic_limits.h"
#include "tracepick/systems/motion/trajectory/trapezoidal_profile.h"

namespace tracepick::motion {

/// A joint motion that follows a densely sampled geometric path without stopping at the samples:
/// the IK samples of a Cartesian straight line (PlanCartesianLine), or any joint-space polyline
/// fine enough that interpolating it stays on the intended path.
///
/// Geometry: q(s) is the C1 piecewise-cubic Hermite curve through the waypoints, s the cumulative
/// joint-space chord length, tangents by central differences (one-sided at the ends). Timing: s(t)
/// is one rest-to-rest trapezoidal profile over the whole length, with
///   ds/dt   <= min_i min(v_i / D1_i, sqrt(a_i / (2 D2_i))),
///   d2s/dt2 <= min_i (a_i - D2_i (ds/dt)max^2) / D1_i,
/// where D1_i and D2_i are the exact maxima of |dq_i/ds| and |d2q_i/ds2| over the curve (a cubic's
/// derivative is quadratic, its second derivative linear). Since dq/dt = q' s' and
/// d2q/dt2 = q' s'' + q'' s'^2, no joint ever exceeds its velocity or acceleration limit. It is
/// not time-optimal along the path (a TOPP-RA parameterization would use the limits locally), but
/// it is exact at the ends (starts at waypoints.front(), ends at rest at waypoints.back() bit for
/// bit) and cheap.
///
/// An immutable value type, safe to read from several threads.
class PathTrajectory {
 public:
  /// Throws std::logic_error for fewer than one waypoint, waypoints of different sizes or a size
  /// that differs from the limits', non-finite entries, or invalid limits (KinematicLimits::
  /// Validate). Consecutive waypoints within 1e-4 rad (joint-space chord) of each other are merged,
  /// keeping the first and the last exactly; a single (or all-equal) waypoint gives a
  /// zero-duration trajectory at rest there.
  PathTrajectory(const std::vector<Eigen::VectorXd>& waypoints, const KinematicLimits& limits);

  int num_joints() const { return static_cast<int>(points_.rows()); }
  double duration() const;
  /// The path length (rad, joint-space chord length) and the largest path speed (per s) and
  /// acceleration (per s^2) the timing uses.
  double length() const { return knots_.empty() ? 0.0 : knots_.back(); }
  double max_path_velocity() const { return max_path_velocity_; }
  double max_path_acceleration() const { return max_path_acceleration_; }
  /// The (merged) waypoints as columns.
  const Eigen::MatrixXd& waypoints() const { return points_; }

  /// The state at time t (before 0: at the first waypoint; after duration(): at the last). Jerk
  /// is reported as 0 (the trapezoid's and the cubic pieces' jerk are impulses). Throws
  /// std::logic_error for a NaN t.
  JointTrajectory::State Evaluate(double t) const;
  /// Samples at k * dt and a last one at duration(), like JointTrajectory::Sample.
  JointTrajectory::Samples Sample(double dt) const;

  /// The same motion up to time t, then braking to rest along the same path at `deceleration`
  /// (path units per s^2; 0 = the largest the limits allow, max_path_acceleration), e.g. when a
  /// sensor says the tool has arrived early (a pad sealed before the end of its approach). A
  /// motion timed at scaled-down limits (a gentle approach) may brake at the unscaled limits' path
  /// acceleration: the caller passes it. It rests where it stops, short of the last waypoint; a
  /// motion already at rest (t <= 0, or at or after duration()) is unchanged. Throws
  /// std::logic_error for a NaN t or a negative or non-finite deceleration.
  PathTrajectory BrakedAt(double t, double deceleration = 0.0) const;
  bool braked() const { return std::isfinite(brake_time_); }

 private:
  Eigen::MatrixXd points_;    // column k = waypoint k
  Eigen::MatrixXd tangents_;  // column k = dq/ds at waypoint k
  std::vector<double> knots_; // s at waypoint k
  TrapezoidalProfile profile_;
  double max_path_velocity_ = 0.0;
  double max_path_acceleration_ = 0.0;
  // BrakedAt: from brake_time_ on, s decelerates from (brake_s_, brake_v_) at brake_a_.
  double brake_time_ = std::numeric_limits<double>::infinity();
  double brake_s_ = 0.0;
  double brake_v_ = 0.0;
  double brake_a_ = 0.0;

  // Path position, speed and acceleration at time t (0 <= t <= duration()).
  ProfileSample PathAt(double t) const;
};

}  // namespace tracepick::motion
