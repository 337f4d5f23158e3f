#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace tracepick::motion {

/// Which part of the target pose X_RF NumericIkSolver matches.
enum class IkMode {
  /// Position and orientation of F (6 constraints).
  kFullPose,
  /// The origin of F only (3 constraints); the orientation is free.
  kPositionOnly,
  /// Position and the direction of F's z axis (5 constraints). Rotation about F's z axis is
  /// free, as a suction cup does not care about it; the solver spends that freedom on staying
  /// within the joint limits and near the seed.
  kFreeYaw,
};

/// What NumericIkSolver does with a seed outside the joint limits.
enum class IkSeedPolicy {
  /// Start from the nearest in-limit configuration: a revolute joint moves by a multiple of
  /// 2 pi when that lands inside its range (the same pose), otherwise each joint is clamped.
  /// NumericIkResult::seed_adjusted reports it.
  kClamp,
  /// Solve nothing: IkStatus::kSeedOutsideLimits.
  kReject,
};

/// The local iterations run from each start configuration.
enum class IkStrategy {
  /// Damped least squares (Levenberg-Marquardt) first; when it stalls pressed against a joint
  /// limit, NLopt SLSQP on the squared error with the limits as bounds from the same start,
  /// then a Levenberg-Marquardt polish of its best point. (A stall inside the limits goes
  /// straight to the next restart.)
  kCombined,
  /// Levenberg-Marquardt with joint-limit clamping only.
  kNewtonOnly,
  /// NLopt SLSQP only (bounds = joint limits, analytic gradient).
  kSqpOnly,
};

/// Options of NumericIkSolver. Defaults are iteration budgets only, so a result depends on the
/// inputs and `random_seed` alone, not on the machine.
struct NumericIkOptions {
  IkMode mode = IkMode::kFullPose;
  IkStrategy strategy = IkStrategy::kCombined;

  /// Success: position error <= position_tolerance (m) and rotation error <=
  /// rotation_tolerance (rad; the angle of R_target^T R in kFullPose, the angle between the
  /// z axes in kFreeYaw, unused in kPositionOnly).
  double position_tolerance = 1e-6;
  double rotation_tolerance = 1e-5;

  /// Weights of the least-squares error: 1 m of position error counts as much as
  /// rotation_weight / position_weight m per rad.
  double position_weight = 1.0;
  double rotation_weight = 1.0;

  /// Levenberg-Marquardt iterations per start configuration (and again for the polish).
  int max_iterations = 100;
  /// SLSQP objective evaluations per start configuration. In kCombined SLSQP only has to find
  /// another way round the limits (the polish converges), so a short run does: on the thesis
  /// table 4.1 limits 20 evaluations solve as many starts as 100. kSqpOnly needs about 200.
  int max_sqp_evaluations = 20;
  /// Random in-limit start configurations tried after the seed.
  int max_restarts = 100;
  /// Wall-clock budget per Solve (s); 0 = none. With a budget the result may depend on the
  /// machine's speed, so it is off by default.
  double max_time = 0.0;
  /// Seeds the random restarts (std::mt19937_64), afresh in every Solve: equal inputs give
  /// equal results.
  std::uint64_t random_seed = 0;

  /// Solutions to collect (each from another start) before returning the one nearest to the
  /// seed (after IkSeedPolicy::kClamp); 1 returns the first found.
  int num_solutions = 1;
  /// w in the seed distance sum_i w_i (q_i - seed_i)^2 used to pick among solutions and 2 pi
  /// representations; empty means all ones, else one entry >= 0 per joint.
  Eigen::VectorXd joint_weights;

  IkSeedPolicy seed_policy = IkSeedPolicy::kClamp;
  /// When no solution is found, search again without the joint limits (Newton only) to tell
  /// IkStatus::kOutsideJointLimits from IkStatus::kUnreachable (else IkStatus::kMaxIterations).
  /// A solution there that 2 pi moves bring inside the limits is returned as solved.
  bool diagnose_failures = true;
  /// Random restarts of that second search.
  int max_diagnosis_restarts = 20;
};

}  // namespace tracepick::motion
