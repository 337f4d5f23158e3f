#include "tracepick/systems/motion/kinematics/ur_kinematics.h"

#include <cmath>
#include <iostream>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "kinematics_test_util.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/motion/kinematics/kinematic_chain.h"

namespace tracepick::motion {
namespace {

using test::AngleDistance;
using test::PositionError;
using test::RandomIn;
using test::RotationError;
using test::Ur10Model;

constexpr double kTol = 1e-9;

// FK -> IK over random in-limit configurations: the original is among the solutions (within
// 2 pi per joint), and every solution is inside the limits and reproduces the pose.
void ExpectRoundTrips(const UrKinematics& ur, const JointLimits& limits, int trials, uint64_t seed_value) {
  std::mt19937_64 rng(seed_value);
  const Vector6d seed = 0.5 * (limits.lower() + limits.upper());
  int found = 0, total_solutions = 0;
  double worst_p = 0, worst_r = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const Vector6d q = RandomIn(limits, &rng);
    const Eigen::Isometry3d X = ur.CalcFlangePose(q);
    const UrIkResult result = ur.SolveFlange(X, seed, limits);
    ASSERT_TRUE(result.ok()) << "trial " << trial << ": " << result.reason() << " for q = " << q.transpose();
    bool has_original = false;
    for (const UrIkSolution& s : result) {
      ASSERT_TRUE(s.q.allFinite());
      EXPECT_TRUE(limits.Contains(s.q)) << s.q.transpose();
      const Eigen::Isometry3d X_fk = ur.CalcFlangePose(s.q);
      worst_p = std::max(worst_p, PositionError(X_fk, X));
      worst_r = std::max(worst_r, RotationError(X_fk, X));
      has_original = has_original || AngleDistance(s.q, q) < 1e-6;
    }
    EXPECT_TRUE(has_original) << "trial " << trial << ": q = " << q.transpose();
    found += has_original;
    total_solutions += result.size();
  }
  EXPECT_EQ(found, trials);
  EXPECT_LT(worst_p, kTol);
  EXPECT_LT(worst_r, kTol);
  std::cout << "[ " << ur.dh().name << " / " << limits.name() << " ] " << trials << " round trips, "
            << double(total_solutions) / trials << " solutions each, worst FK error " << worst_p << " m, " << worst_r
            << " rad\n";
}

TEST(UrKinematicsTest, Ur10RoundTripOnTenThousandConfigurations) {
  ExpectRoundTrips(UrKinematics(DhParameters::Ur10()), JointLimits::Ur10Default(), 10000, 11);
}

TEST(UrKinematicsTest, Ur10eRoundTrip) {
  const UrKinematics ur(DhParameters::Ur10e());
  EXPECT_DOUBLE_EQ(ur.dh().d[0], 0.1807);
  EXPECT_DOUBLE_EQ(ur.dh().a[2], -0.57155);
  ExpectRoundTrips(ur, JointLimits::Ur10Default(), 3000, 12);
}

TEST(UrKinematicsTest, ThesisLimitSetMapsEverySolutionIntoIt) {
  ExpectRoundTrips(UrKinematics(), JointLimits::ThesisTable41(), 2000, 13);
}

TEST(UrKinematicsTest, GenericPoseHasEightSolutions) {
  const UrKinematics ur;
  const Vector6d q = (Vector6d() << 0.3, -1.1, 1.3, -1.9, -1.4, 0.6).finished();
  const UrIkResult result = ur.SolveFlange(ur.CalcFlangePose(q), Vector6d::Zero(), JointLimits::Ur10Default());
  ASSERT_EQ(result.size(), 8);
  EXPECT_EQ(result.num_candidates(), 8);
  EXPECT_EQ(result.status(), UrIkStatus::kSolved);
  int configurations = 0;
  for (const UrIkSolution& s : result) configurations |= 1 << s.configuration;
  EXPECT_EQ(configurations, 0xFF);  // each of the 8 branches once
}

TEST(UrKinematicsTest, SolutionsAreSortedNearestToTheSeed) {
  const UrKinematics ur;
  const JointLimits limits = JointLimits::Ur10Default();
  std::mt19937_64 rng(21);
  for (int trial = 0; trial < 200; ++trial) {
    const Vector6d q = RandomIn(limits, &rng);
    const UrIkResult result = ur.SolveFlange(ur.CalcFlangePose(q), q, limits);
    ASSERT_TRUE(result.ok());
    // Seeded with the original, the original itself (same representation) comes first.
    EXPECT_LT((result.best().q - q).cwiseAbs().maxCoeff(), 1e-6) << q.transpose();
    EXPECT_LT(result.best().distance, 1e-12);
    for (int i = 1; i < result.size(); ++i) EXPECT_LE(result[i - 1].distance, result[i].distance);
    for (const UrIkSolution& s : result) EXPECT_NEAR(s.distance, (s.q - q).squaredNorm(), 1e-12);
  }
}

TEST(UrKinematicsTest, WeightsChangeTheOrder) {
  const UrKinematics ur;
  const Vector6d q = (Vector6d() << 0.3, -1.1, 1.3, -1.9, -1.4, 0.6).finished();
  const Eigen::Isometry3d X = ur.CalcFlangePose(q);
  UrIkOptions options;
  options.weights << 1, 1, 1, 1, 1, 1;
  const Vector6d seed = Vector6d::Zero();
  const UrIkResult plain = ur.SolveFlange(X, seed, JointLimits::Ur10Default(), options);
  options.weights << 100, 0, 0, 0, 0, 0;  // only the base counts
  const UrIkResult base_only = ur.SolveFlange(X, seed, JointLimits::Ur10Default(), options);
  ASSERT_TRUE(plain.ok() && base_only.ok());
  EXPECT_NEAR(base_only.best().distance, 100 * base_only.best().q[0] * base_only.best().q[0], 1e-12);
  for (const UrIkSolution& s : base_only) EXPECT_GE(std::abs(s.q[0]), std::abs(base_only.best().q[0]) - 1e-12);
}

TEST(UrKinematicsTest, PicksTheRepresentationNearestTheSeedWithinLimits) {
  const UrKinematics ur;
  const JointLimits limits = JointLimits::Ur10Default();
  const Vector6d q = (Vector6d() << 0.3, -1.1, 1.3, -1.9, -1.4, 0.6).finished();
  const Eigen::Isometry3d X = ur.CalcFlangePose(q);
  for (double s : {-6.0, -3.5, 0.0, 2.5, 6.0}) {
    const Vector6d seed = Vector6d::Constant(s);
    const UrIkResult result = ur.SolveFlange(X, seed, limits);
    ASSERT_EQ(result.size(), 8);
    for (const UrIkSolution& solution : result) {
      for (int j = 0; j < 6; ++j) {
        // No other in-limit representation of this joint is nearer to the seed.
        for (double alternative : {solution.q[j] - 2 * M_PI, solution.q[j] + 2 * M_PI}) {
          if (alternative >= limits.lower()[j] && alternative <= limits.upper()[j]) {
            EXPECT_LE(std::abs(solution.q[j] - s), std::abs(alternative - s) + 1e-12);
          }
        }
      }
    }
  }
}

TEST(UrKinematicsTest, ThesisLimitsRejectPosesOutsideThem) {
  const UrKinematics ur;
  // Shoulder pan 0 is far outside the printed (2.094, 2.16): no branch fits.
  const Vector6d q = (Vector6d() << 0.0, -1.1, 1.3, 3.5, -1.4, 0.6).finished();
  const UrIkResult result = ur.SolveFlange(ur.CalcFlangePose(q), Vector6d::Zero(), JointLimits::ThesisTable41());
  EXPECT_FALSE(result.ok());
  EXPECT_EQ(result.status(), UrIkStatus::kOutsideJointLimits);
  EXPECT_EQ(result.num_candidates(), 8);
  EXPECT_STREQ(result.reason(), "every analytic solution is outside the joint limits");
  TRACEPICK_EXPECT_THROWS_MESSAGE(result.best(), std::logic_error, "no solution: every analytic solution is outside");
}

TEST(UrKinematicsTest, UnreachableTargetsGiveAReasonNotNaN) {
  const UrKinematics ur;
  const JointLimits limits = JointLimits::Ur10Default();
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() << 3.0, 0.5, 0.2;
  UrIkResult result = ur.SolveFlange(far, Vector6d::Zero(), limits);
  EXPECT_EQ(result.status(), UrIkStatus::kOutOfReach);
  EXPECT_EQ(result.size(), 0);
  EXPECT_NE(std::string(result.reason()).find("out of the arm's reach"), std::string::npos);

  Eigen::Isometry3d nan_pose = Eigen::Isometry3d::Identity();
  nan_pose.translation().x() = std::numeric_limits<double>::quiet_NaN();
  result = ur.SolveFlange(nan_pose, Vector6d::Zero(), limits);
  EXPECT_EQ(result.status(), UrIkStatus::kInvalidTarget);
  EXPECT_EQ(result.size(), 0);
  Eigen::Isometry3d skewed = Eigen::Isometry3d::Identity();
  skewed.linear()(0, 1) = 0.3;
  EXPECT_EQ(ur.SolveFlange(skewed, Vector6d::Zero(), limits).status(), UrIkStatus::kInvalidTarget);
  Eigen::Isometry3d inf_rotation = Eigen::Isometry3d::Identity();
  inf_rotation.linear()(2, 2) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(ur.SolveFlange(inf_rotation, Vector6d::Zero(), limits).status(), UrIkStatus::kInvalidTarget);
}

TEST(UrKinematicsTest, ToolFramesFromTheModel) {
  const RobotModel& model = Ur10Model();
  const UrKinematics ur;
  const JointLimits limits = JointLimits::Ur10Default();
  std::mt19937_64 rng(31);
  for (const char* tool : {"tcp", "tcp_s", "tcp_c"}) {
    const KinematicChain chain(model, "base_link", tool);
    const Eigen::Isometry3d X_ET = model.CalcFixedPose("tool0", tool);
    for (int trial = 0; trial < 200; ++trial) {
      const Vector6d q = RandomIn(limits, &rng);
      const Eigen::Isometry3d X_BT = chain.CalcPose(q);
      const UrIkResult result = ur.SolveTool(X_BT, X_ET, Vector6d::Zero(), limits);
      ASSERT_TRUE(result.ok()) << tool << ": " << result.reason();
      bool has_original = false;
      for (const UrIkSolution& s : result) {
        EXPECT_LT(PositionError(chain.CalcPose(s.q), X_BT), kTol) << tool;
        EXPECT_LT(RotationError(chain.CalcPose(s.q), X_BT), kTol) << tool;
        has_original = has_original || AngleDistance(s.q, q) < 1e-6;
      }
      EXPECT_TRUE(has_original) << tool;
    }
  }
}

// A robot's factory calibration (deltas of 1-2 mm and mrad, the size UR reports): the nominal
// analytic solution plus refinement on the calibrated FK. Every returned solution reproduces the
// calibrated pose; next to a singularity (within ~0.01-0.1 rad) a calibrated branch can be
// missed, so the original is required for nearly all, not all, configurations.
TEST(UrKinematicsTest, CalibratedParametersAreRefined) {
  DhParameters dh = DhParameters::Ur10();
  dh.delta_a = {0.0002, -0.0011, 0.0009, 0.0003, -0.0002, 0.0};
  dh.delta_d = {0.0004, 0.0012, -0.0013, 0.0006, 0.0003, -0.0002};
  dh.delta_theta = {0.0, 0.0011, -0.0021, 0.0009, 0.0004, -0.0003};
  dh.delta_alpha = {0.0006, -0.0002, 0.0003, -0.0004, 0.0002, 0.0};
  ASSERT_TRUE(dh.has_calibration());
  EXPECT_FALSE(dh.Nominal().has_calibration());
  const UrKinematics calibrated(dh), nominal(dh.Nominal());
  const Vector6d q0 = (Vector6d() << 0.3, -1.1, 1.3, -1.9, -1.4, 0.6).finished();
  EXPECT_GT(PositionError(calibrated.CalcFlangePose(q0), nominal.CalcFlangePose(q0)), 1e-3);  // mm apart

  const JointLimits limits = JointLimits::Ur10Default();
  std::mt19937_64 rng(41);
  const int trials = 2000;
  int solved = 0, found = 0;
  double worst_p = 0, worst_r = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const Vector6d q = RandomIn(limits, &rng);
    const Eigen::Isometry3d X = calibrated.CalcFlangePose(q);
    const UrIkResult result = calibrated.SolveFlange(X, Vector6d::Zero(), limits);
    solved += result.ok();
    bool has_original = false;
    for (const UrIkSolution& s : result) {
      worst_p = std::max(worst_p, PositionError(calibrated.CalcFlangePose(s.q), X));
      worst_r = std::max(worst_r, RotationError(calibrated.CalcFlangePose(s.q), X));
      has_original = has_original || AngleDistance(s.q, q) < 1e-6;
    }
    found += has_original;
  }
  std::cout << "[ calibrated ] " << solved << " / " << trials << " solved, original found in " << found
            << ", worst FK error " << worst_p << " m, " << worst_r << " rad\n";
  EXPECT_LT(worst_p, kTol);
  EXPECT_LT(worst_r, kTol);
  EXPECT_GE(solved, trials - 2);
  EXPECT_GE(found, trials * 99 / 100);
}

TEST(UrKinematicsTest, EnumeratesAllRepresentations) {
  const JointLimits limits = JointLimits::Ur10Default();
  const Vector6d q = (Vector6d() << 1.0, -1.0, 2.0, -3.0, 0.5, 6.0).finished();
  const std::vector<Vector6d> all = UrKinematics::EnumerateRepresentations(q, limits);
  EXPECT_EQ(all.size(), 64u);
  const UrKinematics ur;
  for (const Vector6d& r : all) {
    EXPECT_TRUE(limits.Contains(r));
    EXPECT_LT(AngleDistance(r, q), 1e-12);
    EXPECT_LT(PositionError(ur.CalcFlangePose(r), ur.CalcFlangePose(q)), 1e-12);
  }
  EXPECT_EQ(UrKinematics::EnumerateRepresentations(q, JointLimits::ThesisTable41()).size(), 0u);  // pan 1.0 is outside
}

TEST(UrKinematicsTest, RejectsApiMisuse) {
  const UrKinematics ur;
  const Eigen::Isometry3d X = ur.CalcFlangePose(Vector6d::Constant(0.4));
  TRACEPICK_EXPECT_THROWS_MESSAGE(ur.SolveFlange(X, Vector6d::Constant(std::nan("")), JointLimits::Ur10Default()),
                                  std::logic_error, "the seed is not finite");
  const JointLimits five("five", {"a", "b", "c", "d", "e"}, Eigen::VectorXd::Zero(5), Eigen::VectorXd::Ones(5),
                         Eigen::VectorXd::Ones(5), Eigen::VectorXd::Ones(5));
  TRACEPICK_EXPECT_THROWS_MESSAGE(ur.SolveFlange(X, Vector6d::Zero(), five), std::logic_error,
                                  "the joint limits 'five' have 5 joints, a UR arm has 6");
  DhParameters not_ur = DhParameters::Ur10();
  not_ur.alpha[1] = 0.1;
  TRACEPICK_EXPECT_THROWS_MESSAGE(UrKinematics{not_ur}, std::logic_error, "are not a UR arm's");
  DhParameters nan_dh = DhParameters::Ur10();
  nan_dh.delta_d[3] = std::nan("");
  TRACEPICK_EXPECT_THROWS_MESSAGE(UrKinematics{nan_dh}, std::logic_error, "DH parameters of joint 4 are not finite");
  TRACEPICK_EXPECT_THROWS_MESSAGE(UrIkResult().at(0), std::logic_error, "the result has 0 solutions");
}

}  // namespace
}  // namespace tracepick::motion
