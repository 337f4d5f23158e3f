#pragma once

#include <vector>

#include <Eigen/Core>

#include "tracepick/systems/motion/trajectory/double_s_profile.h"
#include "tracepick/systems/motion/trajectory/trajectory_options.h"
#include "tracepick/systems/motion/trajectory/trapezoidal_profile.h"

namespace tracepick::motion {

namespace internal {
class JointTrajectoryWriter;
}  // namespace internal

/// A planned joint-space motion through waypoints 0..num_segments(), at rest at every waypoint:
/// segment k runs from waypoint k to waypoint k + 1 during [segment_start_time(k),
/// segment_start_time(k + 1)]. Times are seconds from the start of the trajectory (t = 0);
/// before it the trajectory rests at the first waypoint, after duration() at the last.
///
/// An immutable value type: built by PlanPointToPoint / PlanPath, copied like a vector (its
/// storage is three flat arrays, under 100 bytes per joint and segment: a copy is three
/// allocations and a memcpy), safe to read from several threads. Positions at waypoint times,
/// and at and after duration(), are the waypoints bit-exactly.
class JointTrajectory {
 public:
  /// Position, velocity, acceleration and jerk of every joint (rad, rad/s, rad/s², rad/s³).
  /// Trapezoidal profiles report zero jerk (it is an impulse at their switch times).
  struct State {
    Eigen::VectorXd position;
    Eigen::VectorXd velocity;
    Eigen::VectorXd acceleration;
    Eigen::VectorXd jerk;
  };

  /// Samples of the trajectory: column i of each matrix (num_joints() rows) is at times[i].
  struct Samples {
    Eigen::VectorXd times;
    Eigen::MatrixXd position;
    Eigen::MatrixXd velocity;
    Eigen::MatrixXd acceleration;
    Eigen::MatrixXd jerk;
  };

  /// No joints, no segments, zero duration.
  JointTrajectory() = default;

  int num_joints() const { return static_cast<int>(waypoints_.rows()); }
  int num_segments() const { return waypoints_.cols() > 0 ? static_cast<int>(waypoints_.cols()) - 1 : 0; }
  double duration() const { return start_times_.empty() ? 0.0 : start_times_.back(); }
  ProfileType profile_type() const { return profile_type_; }
  Synchronization synchronization() const { return synchronization_; }
  /// The waypoints as columns (num_joints() x (num_segments() + 1)).
  const Eigen::MatrixXd& waypoints() const { return waypoints_; }
  /// Time at which segment k starts (0 <= k <= num_segments(); k = num_segments() gives
  /// duration()). Throws std::logic_error for k out of range.
  double segment_start_time(int k) const;
  /// Every time at which some joint's profile switches segment (its jerk, or for trapezoids its
  /// acceleration, changes), the segment boundaries included; sorted, without duplicates. Useful
  /// to sample the corners exactly.
  std::vector<double> BreakTimes() const;

  /// The state at time t. Throws std::logic_error if t is NaN.
  State Evaluate(double t) const;
  /// Same, written into `state`, whose vectors are resized only when their size differs from
  /// num_joints(): with a reused `state` this does not allocate.
  void Evaluate(double t, State* state) const;

  /// Samples at t = 0, dt, 2 dt, ... (k * dt, not accumulated) and a last one at duration()
  /// exactly; a zero-duration trajectory gives the one sample at t = 0. Throws std::logic_error if
  /// dt is not positive and finite or would give more than 1e8 samples.
  Samples Sample(double dt) const;

 private:
  friend class internal::JointTrajectoryWriter;

  // Per segment: the first of its profiles in trapezoids_ or double_s_ (whichever profile_type_
  // selects), num_joints() of them for kTime, one (the path parameter) for kPhase.
  int profile_index(int segment) const {
    return synchronization_ == Synchronization::kTime ? segment * num_joints() : segment;
  }
  template <typename Profile>
  void EvaluateSegment(const std::vector<Profile>& profiles, int segment, double tau, State* state) const;

  ProfileType profile_type_ = ProfileType::kTrapezoidal;
  Synchronization synchronization_ = Synchronization::kTime;
  Eigen::MatrixXd waypoints_;        // column k is waypoint k
  std::vector<double> start_times_;  // num_segments() + 1 entries; the last is duration()
  std::vector<TrapezoidalProfile> trapezoids_;
  // kPhase: along segment k joint i is at q_k[i] + (q_{k+1}[i] - q_k[i]) * s / D, with s the
  // shared profile's position and D its distance, the segment's largest joint distance (which
  // keeps the profile's limits finite however small the motion).
  std::vector<DoubleSProfile> double_s_;
};

}  // namespace tracepick::motion
