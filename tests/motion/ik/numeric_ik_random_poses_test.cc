// Success statistics of NumericIkSolver over random reachable UR10 poses (FK of random in-limit
// joints) from random in-limit seeds. Goal: >= 99.9 % within 1e-6 m and 1e-5 rad.
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include "ik_test_util.h"
#include "tracepick/systems/motion/ik/numeric_ik_solver.h"
#include "tracepick/systems/motion/kinematics/joint_limits.h"
#include "tracepick/systems/motion/kinematics/kinematic_chain.h"

namespace tracepick::motion {
namespace {

using test::PositionError;
using test::RandomIn;
using test::RotationError;
using test::Ur10Model;
using test::ZAxisError;

constexpr double kPositionTolerance = 1e-6;
constexpr double kRotationTolerance = 1e-5;

// Per case: the target for joints q_true. Returns the number solved; every returned solution
// must be within the limits, finite and reproduce the target as the mode asks.
int CountSolved(const NumericIkSolver& solver, const JointLimits& sampling, IkMode mode, int cases, std::uint64_t seed,
                const std::function<Eigen::Isometry3d(const Eigen::Isometry3d&, std::mt19937_64*)>& perturb = {}) {
  NumericIkOptions options = solver.options();
  options.mode = mode;
  std::mt19937_64 rng(seed);
  int solved = 0;
  for (int k = 0; k < cases; ++k) {
    const Eigen::VectorXd q_true = RandomIn(sampling, &rng);
    Eigen::Isometry3d X = solver.chain().CalcPose(q_true);
    if (perturb) X = perturb(X, &rng);
    const Eigen::VectorXd seed_q = RandomIn(sampling, &rng);
    const NumericIkResult result = solver.Solve(X, seed_q, options);
    if (result.q.size() != solver.num_joints() || !result.q.allFinite()) {
      ADD_FAILURE() << "case " << k << ": bad joints " << result.q.transpose();
      continue;
    }
    EXPECT_TRUE(solver.limits().Contains(result.q)) << "case " << k << ": " << result.q.transpose();
    if (!result.ok()) {
      // The rate decides (the goal allows 0.1 %); show which failed.
      std::printf("case %d not solved: %s: %s\n", k, to_string(result.status), result.reason.c_str());
      continue;
    }
    const Eigen::Isometry3d X_solved = solver.chain().CalcPose(result.q);
    EXPECT_LE(PositionError(X_solved, X), kPositionTolerance) << "case " << k;
    if (mode == IkMode::kFullPose) {
      EXPECT_LE(RotationError(X_solved, X), kRotationTolerance) << "case " << k;
    }
    if (mode == IkMode::kFreeYaw) {
      EXPECT_LE(ZAxisError(X_solved, X), kRotationTolerance) << "case " << k;
    }
    EXPECT_LE(result.position_error, kPositionTolerance);
    EXPECT_LE(result.rotation_error, kRotationTolerance);
    ++solved;
  }
  return solved;
}

// >= 99.9 % solved.
void ExpectRate(int solved, int cases) {
  std::printf("solved %d / %d\n", solved, cases);
  EXPECT_GE(solved, 0.999 * cases) << solved << " of " << cases;
}

TEST(NumericIkRandomPosesTest, Ur10Tool0FullPose) {
  const KinematicChain chain(Ur10Model(), "base_link", "tool0");
  const NumericIkSolver solver(chain);
  ExpectRate(CountSolved(solver, JointLimits::Ur10Default(), IkMode::kFullPose, 2000, 1), 2000);
}

TEST(NumericIkRandomPosesTest, Ur10SuctionTcpFullPose) {
  const KinematicChain chain(Ur10Model(), "base_link", "tcp_s");
  const NumericIkSolver solver(chain, JointLimits::Ur10Default());
  ExpectRate(CountSolved(solver, JointLimits::Ur10Default(), IkMode::kFullPose, 2000, 2), 2000);
}

TEST(NumericIkRandomPosesTest, Ur10PositionOnlyIgnoresTheRotation) {
  const KinematicChain chain(Ur10Model(), "base_link", "tcp_s");
  const NumericIkSolver solver(chain);
  // Any rotation at all: only the position is asked for.
  auto random_rotation = [](const Eigen::Isometry3d& X, std::mt19937_64* rng) {
    Eigen::Isometry3d Y = X;
    std::normal_distribution<double> normal;
    Eigen::Quaterniond r(normal(*rng), normal(*rng), normal(*rng), normal(*rng));
    Y.linear() = r.normalized().toRotationMatrix();
    return Y;
  };
  ExpectRate(CountSolved(solver, JointLimits::Ur10Default(), IkMode::kPositionOnly, 500, 3, random_rotation), 500);
}

TEST(NumericIkRandomPosesTest, Ur10FreeYawAnyRotationAboutToolZ) {
  const KinematicChain chain(Ur10Model(), "base_link", "tcp_s");
  const NumericIkSolver solver(chain);
  // The reachable pose turned about its own z by an arbitrary angle.
  auto turn_about_z = [](const Eigen::Isometry3d& X, std::mt19937_64* rng) {
    const double angle = std::uniform_real_distribution<double>(-M_PI, M_PI)(*rng);
    return Eigen::Isometry3d(X * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
  };
  ExpectRate(CountSolved(solver, JointLimits::Ur10Default(), IkMode::kFreeYaw, 1000, 4, turn_about_z), 1000);
}

// Thesis table 4.1 (a 0.066 rad wide shoulder-pan range): targets from configurations inside
// the set, seeds inside it, solutions must stay inside it.
TEST(NumericIkRandomPosesTest, ThesisTable41Limits) {
  const KinematicChain chain(Ur10Model(), "base_link", "tcp_s");
  const JointLimits thesis = JointLimits::ThesisTable41();
  const NumericIkSolver solver(chain, thesis);
  ExpectRate(CountSolved(solver, thesis, IkMode::kFullPose, 2000, 5), 2000);
  ExpectRate(CountSolved(solver, thesis, IkMode::kFreeYaw, 500, 6), 500);
}

}  // namespace
}  // namespace tracepick::motion
