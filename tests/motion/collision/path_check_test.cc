#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "collision_test_util.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/motion/collision/collision_checker.h"

namespace tracepick::motion {
namespace {

using test::PickPose;
using test::Q;
using test::ToolDownAt;
using test::Translation;
using test::Ur10Model;

constexpr double kStep = 0.005;  // 5 mm

// The tool, pointing down with the jaw tips at z = 0.25, slides from y = -0.45 to y = 0.15.
struct Sweep {
  Eigen::VectorXd a = ToolDownAt({-0.7, -0.45, 0.25});
  Eigen::VectorXd b = ToolDownAt({-0.7, 0.15, 0.25});
};

// A plate across the sweep, `thickness` thick along y at y: from z = 0.05 up to 0.28 (the
// jaws and the pad pass through its top 3-4 cm), 0.8 m wide along x so nothing goes round it.
void AddPlate(CollisionChecker* checker, double y, double thickness) {
  checker->AddEnvironmentObject("plate", Geometry::Box(0.8, thickness, 0.23), Translation(-0.7, y, 0.05 + 0.115));
}

// Largest distance any surface point of any robot collision shape travels (summed over
// `substeps` chords, so close to its arc length) between configurations a and b.
double MaxTravel(const RobotLinkPoses& poses, const Eigen::VectorXd& a, const Eigen::VectorXd& b, int substeps) {
  const RobotModel& model = Ur10Model();
  std::vector<Eigen::Isometry3d> X_prev = poses.CalcPoses(a), X;
  std::vector<double> travel;
  for (int k = 1; k <= substeps; ++k) {
    poses.CalcPoses(a + (b - a) * (static_cast<double>(k) / substeps), &X);
    size_t n = 0;
    for (const RobotLink& link : model.links()) {
      const int i = poses.GetLinkIndex(link.name);
      for (const Shape& shape : link.collisions) {
        for (const Eigen::Vector3d& p_G : test::SurfacePoints(shape.geometry)) {
          const Eigen::Vector3d p_L = shape.X_LG * p_G;
          if (travel.size() <= n) travel.push_back(0.0);
          travel[n++] += (X[i] * p_L - X_prev[i] * p_L).norm();
        }
      }
    }
    X_prev = X;
  }
  return *std::max_element(travel.begin(), travel.end());
}

TEST(PathCheckTest, MotionWeightsFollowTheTree) {
  CollisionChecker checker(Ur10Model());
  const Eigen::VectorXd w = checker.CalcMotionWeights();
  ASSERT_EQ(w.size(), 7);
  // Joints nearer the base carry more of the arm; the shoulder's two axes cross.
  EXPECT_DOUBLE_EQ(w[0], w[1]);
  for (int i = 1; i < 5; ++i) EXPECT_GT(w[i], w[i + 1]) << i;
  EXPECT_GT(w[0], 1.3);  // the stretched arm reaches ~1.4 m from the base axis
  EXPECT_LT(w[0], 2.0);
  EXPECT_DOUBLE_EQ(w[6], 2.0);  // the left finger, and the right one through the mimic
  EXPECT_DOUBLE_EQ(checker.CalcMotionBound(PickPose(), PickPose()), 0.0);
  const Eigen::VectorXd q = Q(0.1, -1.0, 1.0, -1.5, -1.2, 0.5, 0.015);
  EXPECT_DOUBLE_EQ(checker.CalcMotionBound(PickPose(), q), checker.CalcMotionBound(q, PickPose()));
  EXPECT_NEAR(checker.CalcMotionBound(PickPose(), q), w.dot((q - PickPose()).cwiseAbs()), 1e-12);
  // An attached part below the tool lengthens every arm lever.
  checker.AttachObject("part", "tcp", Geometry::Sphere(0.05), Translation(0, 0, 0.1));
  const Eigen::VectorXd longer = checker.CalcMotionWeights();
  for (int i = 0; i < 6; ++i) EXPECT_GT(longer[i], w[i]) << i;
}

TEST(PathCheckTest, StepBoundHoldsAgainstDenseSampling) {
  CollisionChecker checker(Ur10Model());
  const RobotLinkPoses& poses = checker.link_poses();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> delta(-0.4, 0.4);
  double tightest = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd a = test::RandomConfiguration(poses, &rng);
    Eigen::VectorXd b = a;
    for (int i = 0; i < 6; ++i) b[i] += delta(rng);
    b[6] = std::uniform_real_distribution<double>(0.0, 0.02)(rng);
    const double bound = checker.CalcMotionBound(a, b);
    const int n = static_cast<int>(std::ceil(bound / kStep));
    const double whole = MaxTravel(poses, a, b, 20 * n);
    EXPECT_LE(whole, bound * (1 + 1e-9)) << "trial " << trial;
    tightest = std::max(tightest, whole / bound);
    // Between two consecutive checks, 20 times finer: no point moves more than max_step.
    for (int i = 0; i < n; i += std::max(1, n / 15)) {
      const Eigen::VectorXd qi = a + (b - a) * (static_cast<double>(i) / n);
      const Eigen::VectorXd qj = a + (b - a) * (static_cast<double>(i + 1) / n);
      EXPECT_LE(MaxTravel(poses, qi, qj, 20), kStep * (1 + 1e-9)) << "trial " << trial << " step " << i;
    }
  }
  // Conservative, but not absurdly so.
  EXPECT_GT(tightest, 0.5);

  // Pure base rotation of the stretched arm: the bound is the reach times the angle.
  const Eigen::VectorXd a = Q(0, 0, 0, 0, 0, 0), b = Q(0.5, 0, 0, 0, 0, 0);
  EXPECT_GT(MaxTravel(poses, a, b, 200) / checker.CalcMotionBound(a, b), 0.8);
}

TEST(PathCheckTest, ThinObstacleInTheMiddleOfASegmentIsCaught) {
  CollisionChecker checker(Ur10Model());
  const Sweep sweep;
  AddPlate(&checker, -0.15, 0.006);  // 6 mm: thicker than the 5 mm step
  ASSERT_FALSE(checker.IsInCollision(sweep.a));
  ASSERT_FALSE(checker.IsInCollision(sweep.b));
  const PathCheckResult result = checker.CheckPath(sweep.a, sweep.b, kStep);
  ASSERT_TRUE(result.in_collision);
  EXPECT_EQ(result.segment, 0);
  EXPECT_GT(result.fraction, 0.3);
  EXPECT_LT(result.fraction, 0.7);
  EXPECT_GT(result.num_steps, 100);
  EXPECT_LT(result.num_checks, result.num_steps + 1);  // stopped at the first hit
  EXPECT_TRUE(result.q.isApprox(sweep.a + result.fraction * (sweep.b - sweep.a), 1e-12));
  EXPECT_TRUE(result.collision.in_collision);
  EXPECT_TRUE(result.collision.Involves("plate")) << result.collision.ToString();
  EXPECT_EQ(result.collision.pairs[0].body_b, "plate");
  EXPECT_EQ(checker.CheckConfiguration(result.q).pairs.size(), result.collision.pairs.size());
  // The previous sample was free: this is the first colliding one.
  const double previous = result.fraction - 1.0 / result.num_steps;
  EXPECT_FALSE(checker.IsInCollision(sweep.a + previous * (sweep.b - sweep.a)));

  // Checking only the endpoints (a step longer than the whole motion) misses it.
  const PathCheckResult coarse = checker.CheckPath(sweep.a, sweep.b, 10.0);
  EXPECT_FALSE(coarse.in_collision);
  EXPECT_EQ(coarse.num_checks, 2);
  EXPECT_EQ(coarse.segment, -1);
}

TEST(PathCheckTest, AgreesWithMuchDenserSampling) {
  const Sweep sweep;
  for (double y = -0.38; y <= 0.08; y += 0.023) {
    CollisionChecker checker(Ur10Model());
    AddPlate(&checker, y, 0.0055);
    const PathCheckResult result = checker.CheckPath(sweep.a, sweep.b, kStep);
    // Ten times denser on the same parameter grid: its first hit cannot come later.
    const int dense = 10 * result.num_steps;
    int first = -1;
    for (int i = 0; i <= dense && first < 0; ++i) {
      if (checker.IsInCollision(sweep.a + (sweep.b - sweep.a) * (static_cast<double>(i) / dense))) first = i;
    }
    ASSERT_GE(first, 0) << "y " << y;  // the tool passes through every plate position
    EXPECT_TRUE(result.in_collision) << "y " << y;
    EXPECT_LE(static_cast<double>(first) / dense, result.fraction + 1e-12) << "y " << y;
    // And within the distance the geometry moves in one step.
    EXPECT_LE(result.fraction - static_cast<double>(first) / dense, 1.0 / result.num_steps + 1e-12) << "y " << y;
  }
}

TEST(PathCheckTest, TrajectoryReportsTheSegment) {
  CollisionChecker checker(Ur10Model());
  const Sweep sweep;
  AddPlate(&checker, -0.15, 0.006);
  const Eigen::VectorXd up = ToolDownAt({-0.7, -0.45, 0.45});
  const Eigen::VectorXd over = ToolDownAt({-0.7, 0.15, 0.45});
  Eigen::MatrixXd around(7, 4);
  around << sweep.a, up, over, sweep.b;  // up, across above the plate, down
  const PathCheckResult ok = checker.CheckTrajectory(around, kStep);
  EXPECT_FALSE(ok.in_collision) << ok.collision.ToString();
  EXPECT_EQ(ok.num_checks, ok.num_steps + 1);  // shared waypoints are checked once
  EXPECT_EQ(ok.segment, -1);

  Eigen::MatrixXd through(7, 3);
  through << up, sweep.a, sweep.b;  // down, then straight through the plate
  const PathCheckResult hit = checker.CheckTrajectory(through, kStep);
  ASSERT_TRUE(hit.in_collision);
  EXPECT_EQ(hit.segment, 1);
  EXPECT_GT(hit.fraction, 0.0);
  EXPECT_TRUE(hit.collision.Involves("plate"));

  // One configuration: a plain check.
  EXPECT_EQ(checker.CheckTrajectory(sweep.a, kStep).num_checks, 1);
  Eigen::MatrixXd start_in(7, 2);
  start_in << ToolDownAt({-0.7, -0.15, 0.25}), sweep.b;
  const PathCheckResult at_start = checker.CheckTrajectory(start_in, kStep);
  EXPECT_TRUE(at_start.in_collision);
  EXPECT_EQ(at_start.num_checks, 1);
  EXPECT_EQ(at_start.fraction, 0.0);
}

TEST(PathCheckTest, BadInputGivesClearErrors) {
  CollisionChecker checker(Ur10Model());
  const Eigen::VectorXd q = PickPose();
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.CheckPath(q, q, 0.0), std::logic_error, "max_step must be positive and finite, got 0 m");
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.CheckPath(q, q, -1.0), std::logic_error, "max_step");
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.CheckPath(q, q, std::numeric_limits<double>::quiet_NaN()), std::logic_error,
                                  "max_step");
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.CheckPath(q, q.head(6), kStep), std::logic_error, "q has 6 entries, expected 7");
  Eigen::VectorXd bad = q;
  bad[0] = std::numeric_limits<double>::quiet_NaN();
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.CheckPath(bad, q, kStep), std::logic_error, "q[0] (shoulder_pan_joint) is not finite");
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.CalcMotionBound(q, bad), std::logic_error, "not finite");
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.CheckTrajectory(Eigen::MatrixXd(6, 3), kStep), std::logic_error,
                                  "positions has 6 rows, expected 7");
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.CheckTrajectory(Eigen::MatrixXd(7, 0), kStep), std::logic_error, "no configurations");
  TRACEPICK_EXPECT_THROWS_MESSAGE(checker.CheckPath(q, Q(3, -1.0, 1.0, -1.5, -1.2, 0.5), 1e-7), std::logic_error,
                                  "would need more than 10000000 checks");
}

}  // namespace
}  // namespace tracepick::motion
