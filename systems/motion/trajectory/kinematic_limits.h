#pragma once

#include <utility>

#include <Eigen/Core>

namespace tracepick::motion {

/// Per-joint kinematic limits of a robot, symmetric about zero: |v_i| <= max_velocity[i] (rad/s),
/// |a_i| <= max_acceleration[i] (rad/s²) and, for jerk-limited profiles, |j_i| <= max_jerk[i]
/// (rad/s³). The planners call Validate() on every request.
struct KinematicLimits {
  KinematicLimits() = default;
  /// Unchecked: see Validate.
  KinematicLimits(Eigen::VectorXd max_velocity_in, Eigen::VectorXd max_acceleration_in,
                  Eigen::VectorXd max_jerk_in = Eigen::VectorXd())
      : max_velocity(std::move(max_velocity_in)),
        max_acceleration(std::move(max_acceleration_in)),
        max_jerk(std::move(max_jerk_in)) {}

  Eigen::VectorXd max_velocity;
  Eigen::VectorXd max_acceleration;
  /// Empty when only trapezoidal (acceleration-limited) profiles are planned.
  Eigen::VectorXd max_jerk;

  int num_joints() const { return static_cast<int>(max_velocity.size()); }
  bool has_jerk() const { return max_jerk.size() > 0; }

  /// Throws std::logic_error, naming the limit, the joint and the value, unless there is at least
  /// one joint, the vectors have the same size (max_jerk may be empty unless `require_jerk`) and
  /// every entry is positive and finite.
  void Validate(bool require_jerk = false) const;
};

}  // namespace tracepick::motion
