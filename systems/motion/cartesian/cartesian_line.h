#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tracepick/systems/motion/kinematics/joint_limits.h"
#include "tracepick/systems/motion/kinematics/ur_kinematics.h"

namespace tracepick::motion {

/// Options of PlanCartesianLine.
struct CartesianLineOptions {
  /// Largest tool translation (m) between two consecutive samples.
  double max_translation_step = 0.002;
  /// Largest tool rotation (rad) between two consecutive samples (1 degree).
  double max_rotation_step = 3.14159265358979323846 / 180.0;
  /// Largest change of any joint (rad) between two consecutive samples; a larger one means the
  /// IK jumped branches (typically near a singularity) and the line is rejected.
  double max_joint_step = 0.1;
  /// Largest position (m) and rotation (rad) error of FK(q_start) against X_RT_start.
  double start_tolerance = 1e-6;
  /// Passed to every IK solve.
  UrIkOptions ik_options;
};

/// The outcome of PlanCartesianLine.
struct CartesianLineResult {
  bool ok = false;
  /// "ok", or a sentence saying why the line was rejected (naming the sample where it applies).
  std::string reason;
  /// The sample that failed (IK or joint step), -1 when none did (ok, or a rejected input).
  int failed_sample = -1;
  /// Samples of the line (the start included), also on failure: the line's sample count.
  int num_samples = 0;
  /// Joint configurations (6 entries each), one per sample from q_start to the goal; empty when
  /// the line was rejected.
  std::vector<Eigen::VectorXd> waypoints;
};

/// Plans the straight-line motion of a tool frame T (fixed to the UR flange E at X_ET) from
/// X_RT_start to X_RT_goal, both in the IK base frame (base_link): the position is interpolated
/// linearly and the rotation by slerp (shortest arc) with one shared parameter, at n + 1 evenly
/// spaced samples, n the least that keeps both the translation and the rotation between
/// consecutive samples within options.max_*_step. Sample 0 is q_start; each further sample is the
/// IK solution (within `limits`) nearest to the previous sample's configuration.
///
/// The line is rejected (ok = false, never NaN in the result) when a pose or q_start is not
/// finite or a rotation is not orthonormal, FK(q_start) is not X_RT_start (within
/// options.start_tolerance), q_start is outside `limits`, some sample has no IK solution, or a
/// joint moves more than options.max_joint_step between consecutive samples.
/// std::logic_error for options that are not positive and finite, or q_start / limits not of
/// size 6.
CartesianLineResult PlanCartesianLine(const UrKinematics& kinematics, const Eigen::Isometry3d& X_ET,
                                      const Eigen::Isometry3d& X_RT_start, const Eigen::Isometry3d& X_RT_goal,
                                      const Eigen::Ref<const Eigen::VectorXd>& q_start, const JointLimits& limits,
                                      const CartesianLineOptions& options = CartesianLineOptions());

}  // namespace tracepick::motion
