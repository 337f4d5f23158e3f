#pragma once

#include <string>

#include <Eigen/Core>

namespace tracepick::motion {

/// Outcome of NumericIkSolver::Solve.
enum class IkStatus {
  kSolved,
  kInvalidTarget,        ///< the target pose has NaN/inf entries, or its rotation is not orthonormal
  kInvalidSeed,          ///< the seed has NaN/inf entries
  kSeedOutsideLimits,    ///< the seed is outside the limits and the options say IkSeedPolicy::kReject
  kUnreachable,          ///< no configuration reached the tolerance even without joint limits
  kOutsideJointLimits,   ///< solutions exist without the joint limits, none was found within them
  kMaxIterations,        ///< the iteration and restart budget ran out (no diagnosis asked for)
  kTimeout,              ///< NumericIkOptions::max_time ran out
  kRejected,             ///< solved, but refused by a validity filter (e.g. NumericIkBlock's collision check)
};

/// "solved", "invalid target", ... (short name).
const char* to_string(IkStatus status);

/// The solution of NumericIkSolver::Solve, or the best attempt and why it failed. `q` is always
/// finite and within the joint limits: on failure it is the in-limit configuration with the
/// smallest error found (the adjusted seed when nothing was solved).
struct NumericIkResult {
  IkStatus status = IkStatus::kInvalidTarget;
  /// A sentence: "solved", or why not (naming the joint, value and range where that helps).
  std::string reason;
  Eigen::VectorXd q;
  /// Errors of `q` (m, rad) as the mode measures them (rotation 0 in kPositionOnly).
  double position_error = 0.0;
  double rotation_error = 0.0;
  int iterations = 0;        ///< Levenberg-Marquardt iterations, over all starts (and the diagnosis)
  int sqp_evaluations = 0;   ///< SLSQP objective evaluations, over all starts
  int restarts = 0;          ///< random start configurations used after the seed
  int solutions_found = 0;   ///< solutions compared (NumericIkOptions::num_solutions)
  bool seed_adjusted = false;  ///< the seed was outside the limits and was moved into them

  bool ok() const { return status == IkStatus::kSolved; }
};

}  // namespace tracepick::motion
