// The analytic UR IK at its singularities and at top-down bin-picking orientations: finite
// solutions whose FK reproduces the target, or a reason when there is none.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "kinematics_test_util.h"
#include "tracepick/systems/motion/kinematics/kinematic_chain.h"
#include "tracepick/systems/motion/kinematics/ur_kinematics.h"

namespace tracepick::motion {
namespace {

using test::AngleDistance;
using test::PositionError;
using test::RotationError;

constexpr double kTol = 1e-9;
constexpr double kPi = M_PI;

// Solves for FK(q) and checks every solution; returns whether q itself was among them.
bool SolveAndCheck(const UrKinematics& ur, const Vector6d& q, const Vector6d& seed, double match_tolerance = 1e-6) {
  const Eigen::Isometry3d X = ur.CalcFlangePose(q);
  const UrIkResult result = ur.SolveFlange(X, seed, JointLimits::Ur10Default());
  EXPECT_TRUE(result.ok()) << result.reason() << " for q = " << q.transpose();
  bool found = false;
  for (const UrIkSolution& s : result) {
    EXPECT_TRUE(s.q.allFinite());
    EXPECT_LT(PositionError(ur.CalcFlangePose(s.q), X), kTol) << s.q.transpose();
    EXPECT_LT(RotationError(ur.CalcFlangePose(s.q), X), kTol) << s.q.transpose();
    found = found || AngleDistance(s.q, q) < match_tolerance;
  }
  return found;
}

Vector6d Q(double a, double b, double c, double d, double e, double f) { return (Vector6d() << a, b, c, d, e, f).finished(); }

TEST(UrIkSingularityTest, WristSingularityTakesTheta6FromTheSeed) {
  const UrKinematics ur;
  std::mt19937_64 rng(51);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (double theta5 : {0.0, kPi, -kPi}) {
    for (int trial = 0; trial < 200; ++trial) {
      const Vector6d q = Q(angle(rng), angle(rng), angle(rng), angle(rng), theta5, angle(rng));
      // Seeded with the original theta6, the original comes back exactly.
      const Vector6d seed = Q(0, 0, 0, 0, 0, q[5]);
      EXPECT_TRUE(SolveAndCheck(ur, q, seed)) << q.transpose();
      const UrIkResult result = ur.SolveFlange(ur.CalcFlangePose(q), seed, JointLimits::Ur10Default());
      ASSERT_TRUE(result.ok());
      int singular = 0;
      for (const UrIkSolution& s : result) {
        if (!s.wrist_singular) continue;  // the other shoulder branch has a regular wrist
        ++singular;
        EXPECT_NEAR(s.q[5], q[5], 1e-12);
      }
      EXPECT_GE(singular, 2);  // elbow up and down of the original shoulder branch
      // Any other seed still solves it (theta6 = seed, joints 2-4 absorb the rest).
      SolveAndCheck(ur, q, Q(0, 0, 0, 0, 0, 1.0));
    }
  }
}

TEST(UrIkSingularityTest, NearWristSingularityStaysAccurate) {
  const UrKinematics ur;
  for (double theta5 : {1e-4, 1e-7, 1e-10, 1e-12, 1e-13, 1e-15, -1e-11, kPi - 1e-9}) {
    const Vector6d q = Q(0.4, -1.2, 1.6, -2.0, theta5, 0.7);
    SolveAndCheck(ur, q, Vector6d::Zero());
  }
}

TEST(UrIkSingularityTest, StretchedAndFoldedElbow) {
  const UrKinematics ur;
  std::mt19937_64 rng(52);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (double theta3 : {0.0, kPi, 1e-9, -1e-12}) {
    for (int trial = 0; trial < 100; ++trial) {
      const Vector6d q = Q(angle(rng), angle(rng), theta3, angle(rng), angle(rng), angle(rng));
      // At |cos theta3| = 1 theta3 is ill-conditioned (sqrt of rounding): match loosely; the FK
      // check inside SolveAndCheck stays at 1e-9.
      EXPECT_TRUE(SolveAndCheck(ur, q, Vector6d::Zero(), 1e-5)) << q.transpose();
    }
  }
  // Both at once: stretched elbow and straight wrist.
  EXPECT_TRUE(SolveAndCheck(ur, Q(0.2, -0.5, 0.0, 0.3, 0.0, 0.0), Vector6d::Zero(), 1e-5));
}

// The shoulder singularity: the wrist centre's projection into the arm plane lies on the base
// axis (the wrist-2 centre is exactly d4 from it), where the two theta1 roots meet.
TEST(UrIkSingularityTest, WristCentreAtTheShoulderSingularity) {
  const UrKinematics ur;
  const double d6 = ur.dh().d[5];
  // Horizontal offset of the wrist-2 centre along the arm plane's x axis, as a function of theta4.
  auto offset = [&](Vector6d q) {
    const Eigen::Isometry3d X = ur.CalcFlangePose(q);
    const Eigen::Vector3d p5 = X.translation() - d6 * X.linear().col(2);
    return p5.x() * std::cos(q[0]) + p5.y() * std::sin(q[0]);
  };
  int solved = 0;
  for (double theta1 : {0.0, 0.7, -2.5}) {
    for (double theta5 : {0.5, -1.2, 2.0}) {
      // Upper arm near vertical, elbow bent so the wrist comes back over the base.
      Vector6d q = Q(theta1, -kPi / 2 - 0.2, 0.4, 0.0, theta5, 0.3);
      auto f = [&](double theta4) {
        Vector6d r = q;
        r[3] = theta4;
        return offset(r);
      };
      // Bracket a sign change of the offset over theta4, then bisect to the singular theta4.
      double lo = -kPi, f_lo = f(lo), hi = lo;
      for (double t = -kPi + 0.01; t <= kPi; t += 0.01) {
        if ((f(t) > 0) != (f_lo > 0)) {
          hi = t;
          break;
        }
        lo = t;
        f_lo = f(t);
      }
      ASSERT_GT(hi, lo) << "no sign change";
      for (int it = 0; it < 100; ++it) {
        const double mid = 0.5 * (lo + hi);
        if ((f(mid) > 0) == (f_lo > 0)) {
          lo = mid;
          f_lo = f(mid);
        } else {
          hi = mid;
        }
      }
      q[3] = 0.5 * (lo + hi);
      const Eigen::Isometry3d X = ur.CalcFlangePose(q);
      const Eigen::Vector3d p5 = X.translation() - d6 * X.linear().col(2);
      ASSERT_NEAR(std::hypot(p5.x(), p5.y()), ur.dh().d[3], 1e-12);
      // theta1 is ill-conditioned there (sqrt of rounding), so match loosely.
      EXPECT_TRUE(SolveAndCheck(ur, q, Vector6d::Zero(), 1e-6)) << q.transpose();
      ++solved;
    }
  }
  EXPECT_EQ(solved, 9);
}

TEST(UrIkSingularityTest, WristCentreOnTheBaseAxisIsUnreachable) {
  const UrKinematics ur;
  // Flange pointing down with the wrist-2 centre right above the base: inside the d4 cylinder.
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  X.translation() << 0.0, 0.0, 0.5 - ur.dh().d[5];
  const UrIkResult result = ur.SolveFlange(X, Vector6d::Zero(), JointLimits::Ur10Default());
  EXPECT_FALSE(result.ok());
  EXPECT_EQ(result.status(), UrIkStatus::kTooCloseToBaseAxis);
  EXPECT_NE(std::string(result.reason()).find("closer to the base axis than the shoulder offset d4"), std::string::npos);
}

// Bin picking: tool z straight down (-z of the base), exactly axis-aligned, at grid positions
// over a work table, for the flange and for the gripper's TCPs. (IKFast UR solvers are known to
// miss such poses.)
TEST(UrIkSingularityTest, TopDownPoses) {
  const RobotModel& model = test::Ur10Model();
  const UrKinematics ur;
  const JointLimits limits = JointLimits::Ur10Default();
  int solved = 0, tried = 0;
  for (const char* tool : {"tool0", "tcp", "tcp_s", "tcp_c"}) {
    const Eigen::Isometry3d X_ET = model.CalcFixedPose("tool0", tool);
    const KinematicChain chain(model, "base_link", tool);
    for (double x = -0.9; x <= 0.91; x += 0.3) {
      for (double y = -0.9; y <= 0.91; y += 0.3) {
        for (double z : {-0.2, 0.0, 0.3, 0.6}) {
          for (double yaw : {0.0, kPi / 2, kPi, -kPi / 2, 0.3}) {
            Eigen::Isometry3d X_BT = Eigen::Isometry3d::Identity();
            X_BT.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                            Eigen::Vector3d(1, -1, -1).asDiagonal();
            if (yaw == kPi / 2) X_BT.linear() << 0, 1, 0, 1, 0, 0, 0, 0, -1;  // exact zeros and ones
            X_BT.translation() << x, y, z;
            const UrIkResult result = ur.SolveTool(X_BT, X_ET, Vector6d::Zero(), limits);
            ++tried;
            const double radius = std::hypot(x, y);
            if (radius > 0.35 && radius < 0.9 && z <= 0.3) {
              EXPECT_TRUE(result.ok()) << tool << " at " << x << " " << y << " " << z << " yaw " << yaw << ": "
                                       << result.reason();
            }
            if (!result.ok()) {
              EXPECT_NE(result.status(), UrIkStatus::kSolved);
              continue;
            }
            ++solved;
            EXPECT_GE(result.size(), 2);
            for (const UrIkSolution& s : result) {
              ASSERT_TRUE(s.q.allFinite());
              EXPECT_LT(PositionError(chain.CalcPose(s.q), X_BT), kTol);
              EXPECT_LT(RotationError(chain.CalcPose(s.q), X_BT), kTol);
            }
          }
        }
      }
    }
  }
  EXPECT_GT(solved, tried / 2);
}

}  // namespace
}  // namespace tracepick::motion
