#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tracepick/systems/motion/ik/numeric_ik_options.h"
#include "tracepick/systems/motion/ik/numeric_ik_result.h"
#include "tracepick/systems/motion/kinematics/joint_limits.h"
#include "tracepick/systems/motion/kinematics/kinematic_chain.h"

namespace tracepick::motion {

/// Numeric inverse kinematics for any serial KinematicChain (root R to frame F) within a
/// JointLimits set, after TRAC-IK (P. Beeson, B. Ames, "TRAC-IK: An Open-Source Library for
/// Improved Solving of Generic Inverse Kinematics", Humanoids 2015): from each start
/// configuration, the seed first and then random in-limit configurations,
///   1. Levenberg-Marquardt (damped least squares) on the pose error; a step that would leave
///      the limits moves a revolute joint by 2 pi where that stays inside, else pins the joint
///      at its bound and re-solves for the others;
///   2. if that stalls against a limit, NLopt SLSQP on the squared error with the limits as
///      bounds and an analytic gradient, from the same start, then a Levenberg-Marquardt polish;
/// until a solution is within tolerance or the budget runs out (NumericIkOptions). Revolute
/// joints of a solution are then moved by multiples of 2 pi, within the limits, nearest to the
/// seed. The restarts come from NumericIkOptions::random_seed, so Solve is deterministic.
///
/// Input errors that are data (NaN target or seed, seed outside the limits with
/// IkSeedPolicy::kReject) and failures to solve are statuses, never exceptions; the returned
/// joints are always finite and within the limits. Misuse (wrong seed size, bad options) throws
/// std::logic_error. Solve is const and keeps no state, so one solver may serve several threads.
class NumericIkSolver {
 public:
  /// Uses the chain's own limits (JointLimits::FromChain). std::logic_error for invalid options
  /// or a chain without joints.
  explicit NumericIkSolver(const KinematicChain& chain, NumericIkOptions options = NumericIkOptions());
  /// `limits` must name the chain's joints in order (std::logic_error otherwise).
  NumericIkSolver(const KinematicChain& chain, const JointLimits& limits,
                  NumericIkOptions options = NumericIkOptions());

  const KinematicChain& chain() const { return chain_; }
  const JointLimits& limits() const { return limits_; }
  const NumericIkOptions& options() const { return options_; }
  int num_joints() const { return chain_.num_joints(); }

  /// Joints q within the limits with X_RF(q) = `X_RF` (as far as the mode asks), starting from
  /// `seed` (num_joints() entries, else std::logic_error).
  NumericIkResult Solve(const Eigen::Isometry3d& X_RF, const Eigen::Ref<const Eigen::VectorXd>& seed) const;
  /// The same with other options for this call (e.g. another mode); std::logic_error when they
  /// are invalid.
  NumericIkResult Solve(const Eigen::Isometry3d& X_RF, const Eigen::Ref<const Eigen::VectorXd>& seed,
                        const NumericIkOptions& options) const;

 private:
  void CheckOptions(const NumericIkOptions& options) const;

  KinematicChain chain_;
  JointLimits limits_;
  NumericIkOptions options_;
};

}  // namespace tracepick::motion
