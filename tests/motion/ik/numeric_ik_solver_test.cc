#include "tracepick/systems/motion/ik/numeric_ik_solver.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "ik_test_util.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/motion/kinematics/joint_limits.h"
#include "tracepick/systems/motion/kinematics/kinematic_chain.h"
#include "tracepick/systems/motion/kinematics/ur_kinematics.h"

namespace tracepick::motion {
namespace {

using test::PositionError;
using test::RandomIn;
using test::RotationError;
using test::Ur10Model;
using test::ZAxisError;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Eigen::VectorXd Vec6(double a, double b, double c, double d, double e, double f) {
  Eigen::VectorXd v(6);
  v << a, b, c, d, e, f;
  return v;
}

// A typical pick configuration, well away from singularities.
Eigen::VectorXd PickJoints() { return Vec6(0.3, -1.2, 1.4, -1.8, -1.57, 0.4); }

KinematicChain Tool0Chain() { return KinematicChain(Ur10Model(), "base_link", "tool0"); }

// The UR10 set with wrist 3 narrowed to +-0.5 rad.
JointLimits NarrowWrist3() {
  const JointLimits base = JointLimits::Ur10Default();
  Eigen::VectorXd lower = base.lower(), upper = base.upper();
  lower[5] = -0.5;
  upper[5] = 0.5;
  return JointLimits("narrow_wrist_3", base.joint_names(), lower, upper, base.velocity(), base.acceleration());
}

void ExpectFiniteInLimits(const NumericIkSolver& solver, const NumericIkResult& result) {
  ASSERT_EQ(result.q.size(), solver.num_joints());
  EXPECT_TRUE(result.q.allFinite()) << result.q.transpose();
  EXPECT_TRUE(solver.limits().Contains(result.q)) << result.q.transpose();
  EXPECT_TRUE(std::isfinite(result.position_error));
  EXPECT_TRUE(std::isfinite(result.rotation_error));
}

TEST(NumericIkSolverTest, SolvesAPoseFromANearbySeedToTheSameJoints) {
  const KinematicChain chain = Tool0Chain();
  const NumericIkSolver solver(chain);
  EXPECT_EQ(solver.num_joints(), 6);
  EXPECT_EQ(solver.limits().name(), "urdf");
  const Eigen::VectorXd q = PickJoints();
  const Eigen::Isometry3d X = chain.CalcPose(q);
  const NumericIkResult result = solver.Solve(X, q + Eigen::VectorXd::Constant(6, 0.05));
  ASSERT_TRUE(result.ok()) << result.reason;
  EXPECT_EQ(result.status, IkStatus::kSolved);
  EXPECT_EQ(result.reason, "solved");
  EXPECT_EQ(result.restarts, 0);
  EXPECT_EQ(result.solutions_found, 1);
  EXPECT_GT(result.iterations, 0);
  EXPECT_FALSE(result.seed_adjusted);
  EXPECT_LT((result.q - q).lpNorm<Eigen::Infinity>(), 1e-5);
  EXPECT_LE(PositionError(chain.CalcPose(result.q), X), 1e-6);
  EXPECT_LE(RotationError(chain.CalcPose(result.q), X), 1e-5);
  EXPECT_LE(result.position_error, 1e-6);
  EXPECT_LE(result.rotation_error, 1e-5);
}

TEST(NumericIkSolverTest, SeedAtTheSolutionNeedsNoIteration) {
  const KinematicChain chain = Tool0Chain();
  const NumericIkSolver solver(chain);
  const NumericIkResult result = solver.Solve(chain.CalcPose(PickJoints()), PickJoints());
  ASSERT_TRUE(result.ok());
  EXPECT_EQ(result.iterations, 0);
  EXPECT_EQ(result.q, PickJoints());
}

// A solution is moved by 2 pi per revolute joint towards the seed, within the limits.
TEST(NumericIkSolverTest, PicksThe2PiRepresentationNearestTheSeed) {
  const KinematicChain chain = Tool0Chain();
  const NumericIkSolver solver(chain);
  const Eigen::VectorXd q = PickJoints();
  Eigen::VectorXd seed = q;
  seed[1] += 2 * M_PI + 0.02;
  seed[5] -= 2 * M_PI - 0.02;
  const NumericIkResult result = solver.Solve(chain.CalcPose(q), seed);
  ASSERT_TRUE(result.ok());
  EXPECT_NEAR(result.q[0], q[0], 1e-5);
  EXPECT_NEAR(result.q[1], q[1] + 2 * M_PI, 1e-5);
  EXPECT_NEAR(result.q[5], q[5] - 2 * M_PI, 1e-5);
}

TEST(NumericIkSolverTest, NearestOfSeveralSolutions) {
  const KinematicChain chain = Tool0Chain();
  const Eigen::VectorXd q = PickJoints();
  const Eigen::Isometry3d X = chain.CalcPose(q);
  NumericIkOptions options;
  options.num_solutions = 6;
  const NumericIkSolver solver(chain, options);
  // Six solutions from six starts (the seed, then restarts): the nearest to the seed wins, so
  // it is never farther than the first found.
  const Eigen::VectorXd seed = q + Vec6(0.4, -0.4, 0.4, -0.4, 0.4, -0.4);
  const NumericIkResult several = solver.Solve(X, seed);
  ASSERT_TRUE(several.ok()) << several.reason;
  EXPECT_EQ(several.solutions_found, 6);
  EXPECT_GE(several.restarts, 5);
  options.num_solutions = 1;
  const NumericIkResult first = solver.Solve(X, seed, options);
  ASSERT_TRUE(first.ok());
  EXPECT_LE((several.q - seed).squaredNorm(), (first.q - seed).squaredNorm() + 1e-12);
  EXPECT_LE(PositionError(chain.CalcPose(several.q), X), 1e-6);
}

TEST(NumericIkSolverTest, PositionOnly) {
  const KinematicChain chain(Ur10Model(), "base_link", "tcp_s");
  NumericIkOptions options;
  options.mode = IkMode::kPositionOnly;
  const NumericIkSolver solver(chain, options);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << 0.6, -0.4, 0.3;
  X.linear() = Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const NumericIkResult result = solver.Solve(X, PickJoints());
  ASSERT_TRUE(result.ok()) << result.reason;
  ExpectFiniteInLimits(solver, result);
  EXPECT_LE(PositionError(chain.CalcPose(result.q), X), 1e-6);
  EXPECT_EQ(result.rotation_error, 0.0);
  // A non-orthonormal rotation is no error in this mode: it is not used.
  X.linear() = Eigen::Matrix3d::Constant(7.0);
  EXPECT_TRUE(solver.Solve(X, PickJoints()).ok());
}

// Free yaw: the pose turned about the tool z axis by any angle is solved, the z axis and the
// position match, and the wrist-3 angle stays near the seed (rotation about z is free).
TEST(NumericIkSolverTest, FreeYawSolvesATargetTurnedAboutToolZ) {
  const KinematicChain chain(Ur10Model(), "base_link", "tcp_s");
  NumericIkOptions options;
  options.mode = IkMode::kFreeYaw;
  const NumericIkSolver solver(chain, options);
  const Eigen::VectorXd q = PickJoints();
  for (double angle : {0.0, 0.7, -2.3, 3.1}) {
    const Eigen::Isometry3d X = chain.CalcPose(q) * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ());
    const NumericIkResult result = solver.Solve(X, q);
    ASSERT_TRUE(result.ok()) << "angle " << angle << ": " << result.reason;
    ExpectFiniteInLimits(solver, result);
    const Eigen::Isometry3d X_solved = chain.CalcPose(result.q);
    EXPECT_LE(PositionError(X_solved, X), 1e-6) << angle;
    EXPECT_LE(ZAxisError(X_solved, X), 1e-5) << angle;
    EXPECT_LE(result.rotation_error, 1e-5);
    // The seed already satisfies the free-yaw target: nothing moves.
    EXPECT_LT((result.q - q).lpNorm<Eigen::Infinity>(), 1e-6) << angle;
  }
}

// Free yaw spends the free rotation on the limits: with wrist 3 confined to +-0.5 rad a target
// turned by 2 rad about tool z has no full-pose solution (the analytic IK confirms), but a
// free-yaw one within the limits.
TEST(NumericIkSolverTest, FreeYawStaysWithinLimitsWhereTheFullPoseCannot) {
  const KinematicChain chain = Tool0Chain();
  const JointLimits limits = NarrowWrist3();
  Eigen::VectorXd q = PickJoints();
  q[5] = 0.0;
  const Eigen::Isometry3d X = chain.CalcPose(q) * Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitZ());
  ASSERT_FALSE(UrKinematics().SolveFlange(X, Vector6d(q), limits).ok());

  const NumericIkSolver solver(chain, limits);
  const NumericIkResult full = solver.Solve(X, q);
  EXPECT_EQ(full.status, IkStatus::kOutsideJointLimits) << full.reason;
  EXPECT_NE(full.reason.find("narrow_wrist_3"), std::string::npos) << full.reason;
  EXPECT_NE(full.reason.find("wrist_3_joint"), std::string::npos) << full.reason;
  ExpectFiniteInLimits(solver, full);

  NumericIkOptions options;
  options.mode = IkMode::kFreeYaw;
  const NumericIkResult free_yaw = solver.Solve(X, q, options);
  ASSERT_TRUE(free_yaw.ok()) << free_yaw.reason;
  ExpectFiniteInLimits(solver, free_yaw);
  const Eigen::Isometry3d X_solved = chain.CalcPose(free_yaw.q);
  EXPECT_LE(PositionError(X_solved, X), 1e-6);
  EXPECT_LE(ZAxisError(X_solved, X), 1e-5);
  EXPECT_GT(RotationError(X_solved, X), 1.0);  // the yaw was indeed given up
}

TEST(NumericIkSolverTest, UnreachablePoseFailsWithAReason) {
  const KinematicChain chain = Tool0Chain();
  const NumericIkSolver solver(chain);
  Eigen::Isometry3d X = chain.CalcPose(PickJoints());
  X.translation() += Eigen::Vector3d(3.0, 0.0, 0.0);
  const NumericIkResult result = solver.Solve(X, PickJoints());
  EXPECT_EQ(result.status, IkStatus::kUnreachable) << result.reason;
  EXPECT_FALSE(result.ok());
  EXPECT_NE(result.reason.find("out of reach"), std::string::npos) << result.reason;
  EXPECT_EQ(result.restarts, solver.options().max_restarts);
  ExpectFiniteInLimits(solver, result);
  EXPECT_GT(result.position_error, 0.5);
  EXPECT_STREQ(to_string(result.status), "unreachable");
}

TEST(NumericIkSolverTest, WithoutDiagnosisTheBudgetIsTheReason) {
  const KinematicChain chain = Tool0Chain();
  NumericIkOptions options;
  options.diagnose_failures = false;
  options.max_restarts = 3;
  const NumericIkSolver solver(chain, options);
  Eigen::Isometry3d X = chain.CalcPose(PickJoints());
  X.translation() += Eigen::Vector3d(0.0, 0.0, 3.0);
  const NumericIkResult result = solver.Solve(X, PickJoints());
  EXPECT_EQ(result.status, IkStatus::kMaxIterations) << result.reason;
  EXPECT_NE(result.reason.find("3 random restarts"), std::string::npos) << result.reason;
  EXPECT_EQ(result.restarts, 3);
  ExpectFiniteInLimits(solver, result);
}

TEST(NumericIkSolverTest, TimeBudget) {
  const KinematicChain chain = Tool0Chain();
  NumericIkOptions options;
  options.max_time = 1e-4;
  options.max_restarts = 1000000;
  const NumericIkSolver solver(chain, options);
  Eigen::Isometry3d X = chain.CalcPose(PickJoints());
  X.translation() += Eigen::Vector3d(3.0, 0.0, 0.0);
  const NumericIkResult result = solver.Solve(X, PickJoints());
  EXPECT_EQ(result.status, IkStatus::kTimeout) << result.reason;
  EXPECT_LT(result.restarts, 1000000);
  ExpectFiniteInLimits(solver, result);
  // A reachable target is still solved within a budget.
  options.max_time = 0.5;
  EXPECT_TRUE(solver.Solve(chain.CalcPose(PickJoints()), Eigen::VectorXd::Zero(6), options).ok());
}

TEST(NumericIkSolverTest, NaNTargetOrSeedIsAnErrorStatus) {
  const KinematicChain chain = Tool0Chain();
  const NumericIkSolver solver(chain);
  Eigen::Isometry3d X = chain.CalcPose(PickJoints());
  X.translation().x() = kNaN;
  NumericIkResult result = solver.Solve(X, PickJoints());
  EXPECT_EQ(result.status, IkStatus::kInvalidTarget);
  EXPECT_NE(result.reason.find("non-finite"), std::string::npos) << result.reason;
  ExpectFiniteInLimits(solver, result);
  EXPECT_EQ(result.q, PickJoints());

  X = chain.CalcPose(PickJoints());
  X.linear()(1, 2) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(solver.Solve(X, PickJoints()).status, IkStatus::kInvalidTarget);

  Eigen::VectorXd seed = PickJoints();
  seed[2] = kNaN;
  result = solver.Solve(chain.CalcPose(PickJoints()), seed);
  EXPECT_EQ(result.status, IkStatus::kInvalidSeed);
  EXPECT_NE(result.reason.find("seed[2] (elbow_joint) is not finite"), std::string::npos) << result.reason;
  ExpectFiniteInLimits(solver, result);
  EXPECT_EQ(result.q[2], 0.0);  // the middle of +-2 pi
}

TEST(NumericIkSolverTest, NonOrthonormalRotationIsAnInvalidTarget) {
  const KinematicChain chain = Tool0Chain();
  const NumericIkSolver solver(chain);
  Eigen::Isometry3d X = chain.CalcPose(PickJoints());
  X.linear() *= 1.01;
  const NumericIkResult result = solver.Solve(X, PickJoints());
  EXPECT_EQ(result.status, IkStatus::kInvalidTarget);
  EXPECT_NE(result.reason.find("not orthonormal"), std::string::npos) << result.reason;
  X = chain.CalcPose(PickJoints());
  X.linear().col(0) *= -1.0;  // a reflection
  EXPECT_EQ(solver.Solve(X, PickJoints()).status, IkStatus::kInvalidTarget);
}

// Documented policy: kClamp (default) moves the seed into the limits, by 2 pi where that is
// enough, else by clamping; kReject returns kSeedOutsideLimits naming the joint.
TEST(NumericIkSolverTest, SeedOutsideLimits) {
  const KinematicChain chain = Tool0Chain();
  const JointLimits thesis = JointLimits::ThesisTable41();
  const NumericIkSolver solver(chain, thesis);
  const Eigen::VectorXd inside = Vec6(2.12, -1.0, 1.5, 4.0, 1.0, 0.5);
  ASSERT_TRUE(thesis.Contains(inside));
  const Eigen::Isometry3d X = chain.CalcPose(inside);

  Eigen::VectorXd outside = inside;
  outside[0] = 0.0;             // clamped to 2.094
  outside[3] = 4.0 - 2 * M_PI;  // 2 pi back into [2.9, 2 pi]
  NumericIkResult result = solver.Solve(X, outside);
  ASSERT_TRUE(result.ok()) << result.reason;
  EXPECT_TRUE(result.seed_adjusted);
  ExpectFiniteInLimits(solver, result);
  EXPECT_LE(PositionError(chain.CalcPose(result.q), X), 1e-6);

  NumericIkOptions options;
  options.seed_policy = IkSeedPolicy::kReject;
  result = solver.Solve(X, outside, options);
  EXPECT_EQ(result.status, IkStatus::kSeedOutsideLimits);
  EXPECT_NE(result.reason.find("thesis_table_4_1"), std::string::npos) << result.reason;
  EXPECT_NE(result.reason.find("joint 0 (shoulder_pan_joint) = 0 is outside [2.094, 2.16]"), std::string::npos)
      << result.reason;
  ExpectFiniteInLimits(solver, result);
  // Clamped seed, joint by joint.
  EXPECT_DOUBLE_EQ(result.q[0], 2.094);
  EXPECT_NEAR(result.q[3], 4.0, 1e-12);
}

TEST(NumericIkSolverTest, SameRandomSeedSameResult) {
  const KinematicChain chain(Ur10Model(), "base_link", "tcp_s");
  NumericIkOptions options;
  options.random_seed = 42;
  options.num_solutions = 3;
  const NumericIkSolver a(chain, options), b(chain, options);
  std::mt19937_64 rng(7);
  for (int k = 0; k < 20; ++k) {
    const Eigen::Isometry3d X = chain.CalcPose(RandomIn(JointLimits::Ur10Default(), &rng));
    const Eigen::VectorXd seed = RandomIn(JointLimits::Ur10Default(), &rng);
    const NumericIkResult first = a.Solve(X, seed), again = a.Solve(X, seed), other = b.Solve(X, seed);
    ASSERT_TRUE(first.ok());
    EXPECT_EQ(first.q, again.q);
    EXPECT_EQ(first.q, other.q);
    EXPECT_EQ(first.iterations, other.iterations);
    EXPECT_EQ(first.sqp_evaluations, other.sqp_evaluations);
    EXPECT_EQ(first.restarts, other.restarts);
  }
}

TEST(NumericIkSolverTest, EachStrategySolves) {
  const KinematicChain chain = Tool0Chain();
  std::mt19937_64 rng(11);
  for (IkStrategy strategy : {IkStrategy::kCombined, IkStrategy::kNewtonOnly, IkStrategy::kSqpOnly}) {
    NumericIkOptions options;
    options.strategy = strategy;
    // Alone, SLSQP must converge by itself, not just find a way round the limits.
    if (strategy == IkStrategy::kSqpOnly) options.max_sqp_evaluations = 200;
    const NumericIkSolver solver(chain, options);
    int solved = 0;
    for (int k = 0; k < 50; ++k) {
      const Eigen::Isometry3d X = chain.CalcPose(RandomIn(JointLimits::Ur10Default(), &rng));
      const NumericIkResult result = solver.Solve(X, RandomIn(JointLimits::Ur10Default(), &rng));
      ExpectFiniteInLimits(solver, result);
      if (!result.ok()) continue;
      ++solved;
      EXPECT_LE(PositionError(chain.CalcPose(result.q), X), 1e-6);
      EXPECT_LE(RotationError(chain.CalcPose(result.q), X), 1e-5);
      if (strategy == IkStrategy::kNewtonOnly) {
        EXPECT_EQ(result.sqp_evaluations, 0);
      }
      if (strategy == IkStrategy::kSqpOnly) {
        EXPECT_EQ(result.iterations, 0);
      }
    }
    EXPECT_GE(solved, 49) << "strategy " << static_cast<int>(strategy);
  }
}

// Within wide limits Newton alone does it; against the narrow thesis limits the combined
// strategy falls back to SLSQP (and a Newton polish) when Newton stalls at a bound.
TEST(NumericIkSolverTest, CombinedStrategyUsesSqpAtTheLimits) {
  const KinematicChain chain = Tool0Chain();
  const JointLimits thesis = JointLimits::ThesisTable41();
  const NumericIkSolver solver(chain, thesis);
  std::mt19937_64 rng(13);
  int sqp_evaluations = 0;
  for (int k = 0; k < 50; ++k) {
    const Eigen::Isometry3d X = chain.CalcPose(RandomIn(thesis, &rng));
    const NumericIkResult result = solver.Solve(X, RandomIn(thesis, &rng));
    ASSERT_TRUE(result.ok()) << result.reason;
    EXPECT_TRUE(thesis.Contains(result.q));
    sqp_evaluations += result.sqp_evaluations;
    EXPECT_LE(result.sqp_evaluations, (result.restarts + 1) * solver.options().max_sqp_evaluations);
  }
  EXPECT_GT(sqp_evaluations, 0);
}

// Any serial chain: fewer joints than constraints (3 joints, position only = square; full pose
// on a 3-joint chain uses the joint-space normal equations), and a redundant chain with a
// prismatic joint.
TEST(NumericIkSolverTest, OtherChains) {
  const KinematicChain arm(Ur10Model(), "base_link", "forearm_link");
  ASSERT_EQ(arm.num_joints(), 3);
  const NumericIkSolver solver(arm);
  const Eigen::Vector3d q(0.4, -1.0, 1.2);
  const NumericIkResult full = solver.Solve(arm.CalcPose(q), Eigen::VectorXd::Zero(3));
  ASSERT_TRUE(full.ok()) << full.reason;
  EXPECT_LE(RotationError(arm.CalcPose(full.q), arm.CalcPose(q)), 1e-5);
  NumericIkOptions position_only;
  position_only.mode = IkMode::kPositionOnly;
  EXPECT_TRUE(solver.Solve(arm.CalcPose(q), Eigen::VectorXd::Zero(3), position_only).ok());

  const KinematicChain finger(Ur10Model(), "base_link", "finger_left_link");
  ASSERT_EQ(finger.num_joints(), 7);
  EXPECT_EQ(finger.joint_types()[6], JointType::kPrismatic);
  const NumericIkSolver redundant(finger);
  Eigen::VectorXd q7(7);
  q7 << PickJoints(), 0.01;
  const Eigen::Isometry3d X = finger.CalcPose(q7);
  const NumericIkResult result = redundant.Solve(X, Eigen::VectorXd::Zero(7));
  ASSERT_TRUE(result.ok()) << result.reason;
  ExpectFiniteInLimits(redundant, result);
  EXPECT_LE(PositionError(finger.CalcPose(result.q), X), 1e-6);
  EXPECT_LE(RotationError(finger.CalcPose(result.q), X), 1e-5);
}

TEST(NumericIkSolverTest, RejectsMisuse) {
  const KinematicChain chain = Tool0Chain();
  const NumericIkSolver solver(chain);
  TRACEPICK_EXPECT_THROWS_MESSAGE(solver.Solve(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(5)),
                                  std::logic_error, "the seed has 5 entries, the chain has 6 joints");
  const KinematicChain arm(Ur10Model(), "base_link", "forearm_link");
  TRACEPICK_EXPECT_THROWS_MESSAGE(NumericIkSolver(arm, JointLimits::Ur10Default()), std::logic_error,
                                  "joint limits 'ur10_default' have 6 joints, the chain has 3");
  const KinematicChain wrist(Ur10Model(), "wrist_2_link", "tool0");
  ASSERT_EQ(wrist.num_joints(), 1);
  const JointLimits misnamed("misnamed", {"shoulder_pan_joint"}, Eigen::VectorXd::Constant(1, -1.0),
                             Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Ones(1), Eigen::VectorXd::Ones(1));
  TRACEPICK_EXPECT_THROWS_MESSAGE(NumericIkSolver(wrist, misnamed), std::logic_error,
                                  "joint limits 'misnamed' name joint 0 'shoulder_pan_joint', the chain has "
                                  "'wrist_3_joint'");
  const KinematicChain none(Ur10Model(), "tool0", "tcp_s");
  TRACEPICK_EXPECT_THROWS_MESSAGE(NumericIkSolver{none}, std::logic_error, "the chain has no movable joints");

  NumericIkOptions options;
  options.position_tolerance = 0.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(NumericIkSolver(chain, options), std::logic_error,
                                  "position_tolerance must be finite and > 0, got 0");
  options = NumericIkOptions();
  options.max_iterations = 0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(solver.Solve(Eigen::Isometry3d::Identity(), PickJoints(), options),
                                  std::logic_error, "max_iterations must be >= 1, got 0");
  options = NumericIkOptions();
  options.max_time = -1.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(NumericIkSolver(chain, options), std::logic_error, "max_time must be finite");
  options = NumericIkOptions();
  options.joint_weights = Eigen::VectorXd::Ones(3);
  TRACEPICK_EXPECT_THROWS_MESSAGE(NumericIkSolver(chain, options), std::logic_error,
                                  "joint_weights has 3 entries, the chain has 6 joints");
  options.joint_weights = Vec6(1, 1, 1, 1, 1, -1);
  TRACEPICK_EXPECT_THROWS_MESSAGE(NumericIkSolver(chain, options), std::logic_error,
                                  "joint_weights[5] must be finite and >= 0, got -1");
}

TEST(NumericIkSolverTest, StatusNames) {
  EXPECT_STREQ(to_string(IkStatus::kSolved), "solved");
  EXPECT_STREQ(to_string(IkStatus::kInvalidTarget), "invalid target");
  EXPECT_STREQ(to_string(IkStatus::kInvalidSeed), "invalid seed");
  EXPECT_STREQ(to_string(IkStatus::kSeedOutsideLimits), "seed outside joint limits");
  EXPECT_STREQ(to_string(IkStatus::kUnreachable), "unreachable");
  EXPECT_STREQ(to_string(IkStatus::kOutsideJointLimits), "outside joint limits");
  EXPECT_STREQ(to_string(IkStatus::kMaxIterations), "max iterations");
  EXPECT_STREQ(to_string(IkStatus::kTimeout), "timeout");
}

}  // namespace
}  // namespace tracepick::motion
