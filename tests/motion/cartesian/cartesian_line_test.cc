#include "tracepick/systems/motion/cartesian/cartesian_line.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"

namespace tracepick::motion {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

class CartesianLineTest : public ::testing::Test {
 protected:
  CartesianLineTest()
      : model_(RobotModel::FromUrdfFile(FindModelFile("ur10/ur10.urdf"))),
        X_ET_(model_.CalcFixedPose("tool0", "tcp_s")),
        limits_(JointLimits::Ur10Default()) {}

  // The tool pointing straight down (tool z along -z of the base) at p.
  static Eigen::Isometry3d DownAt(const Eigen::Vector3d& p) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
    X.translation() = p;
    return X;
  }

  Vector6d Solve(const Eigen::Isometry3d& X_RT) const {
    Vector6d seed;
    seed << 0.0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0.0;
    return kinematics_.SolveTool(X_RT, X_ET_, seed, limits_).best().q;
  }

  RobotModel model_;
  UrKinematics kinematics_;
  Eigen::Isometry3d X_ET_;
  JointLimits limits_;
};

TEST_F(CartesianLineTest, VerticalApproachFollowsTheLine) {
  const Eigen::Isometry3d start = DownAt({0.7, 0.1, 0.25});
  const Eigen::Isometry3d goal = DownAt({0.7, 0.1, 0.15});
  const Vector6d q0 = Solve(start);
  const CartesianLineOptions options;
  const CartesianLineResult result = PlanCartesianLine(kinematics_, X_ET_, start, goal, q0, limits_, options);
  ASSERT_TRUE(result.ok) << result.reason;
  EXPECT_EQ(result.reason, "ok");
  EXPECT_EQ(result.failed_sample, -1);
  // 100 mm at 2 mm: 50 steps, 51 samples.
  EXPECT_EQ(result.num_samples, 51);
  ASSERT_EQ(static_cast<int>(result.waypoints.size()), 51);
  EXPECT_TRUE(result.waypoints.front().isApprox(Eigen::VectorXd(q0)));

  const Eigen::Vector3d a = start.translation();
  const Eigen::Vector3d direction = (goal.translation() - a).normalized();
  for (size_t i = 0; i < result.waypoints.size(); ++i) {
    const Eigen::VectorXd& q = result.waypoints[i];
    ASSERT_EQ(q.size(), 6);
    ASSERT_TRUE(q.allFinite());
    EXPECT_TRUE(limits_.Contains(q));
    const Eigen::Isometry3d X = kinematics_.CalcFlangePose(q) * X_ET_;
    const Eigen::Vector3d d = X.translation() - a;
    const double along = d.dot(direction);
    EXPECT_LT((d - along * direction).norm(), 1e-9) << "sample " << i;
    EXPECT_NEAR(along, 0.1 * static_cast<double>(i) / 50.0, 1e-9) << "sample " << i;
    // The orientation stays pointing down.
    EXPECT_LT(Eigen::AngleAxisd(X.linear().transpose() * start.linear()).angle(), 1e-9) << "sample " << i;
    if (i > 0) {
      EXPECT_LE((q - result.waypoints[i - 1]).cwiseAbs().maxCoeff(), options.max_joint_step);
      EXPECT_LE((X.translation() - (kinematics_.CalcFlangePose(result.waypoints[i - 1]) * X_ET_).translation()).norm(),
                options.max_translation_step + 1e-12);
    }
  }
  const Eigen::Isometry3d X_end = kinematics_.CalcFlangePose(result.waypoints.back()) * X_ET_;
  EXPECT_LT((X_end.translation() - goal.translation()).norm(), 1e-9);
}

TEST_F(CartesianLineTest, RotationIsSampledByAngle) {
  const Eigen::Isometry3d start = DownAt({0.6, -0.2, 0.3});
  Eigen::Isometry3d goal = start;
  goal.linear() = start.linear() * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const CartesianLineResult result =
      PlanCartesianLine(kinematics_, X_ET_, start, goal, Solve(start), limits_, CartesianLineOptions());
  ASSERT_TRUE(result.ok) << result.reason;
  // 0.5 rad at 1 degree: ceil(28.65) = 29 steps.
  EXPECT_EQ(result.num_samples, 30);
  const Eigen::Isometry3d X_end = kinematics_.CalcFlangePose(result.waypoints.back()) * X_ET_;
  EXPECT_LT(Eigen::AngleAxisd(X_end.linear().transpose() * goal.linear()).angle(), 1e-9);
  EXPECT_LT((X_end.translation() - goal.translation()).norm(), 1e-9);
}

TEST_F(CartesianLineTest, LineOutOfReachFailsAtASample) {
  // From 0.8 m out to 2 m: the UR10 reaches ~1.3 m.
  const Eigen::Isometry3d start = DownAt({0.8, 0.0, 0.3});
  const Eigen::Isometry3d goal = DownAt({2.0, 0.0, 0.3});
  const CartesianLineResult result =
      PlanCartesianLine(kinematics_, X_ET_, start, goal, Solve(start), limits_, CartesianLineOptions());
  EXPECT_FALSE(result.ok);
  EXPECT_GT(result.failed_sample, 0);
  EXPECT_LT(result.failed_sample, result.num_samples);
  EXPECT_NE(result.reason.find("sample " + std::to_string(result.failed_sample)), std::string::npos)
      << result.reason;
  EXPECT_TRUE(result.waypoints.empty());
  // Near the stretched elbow the arm's branch ends: the nearest solution left is the other wrist
  // branch (a flip of joint 4), then nothing at all.
  const bool no_ik = result.reason.find("no IK solution at sample") != std::string::npos;
  const bool flip = result.reason.find("between samples") != std::string::npos;
  EXPECT_TRUE(no_ik || flip) << result.reason;
}

TEST_F(CartesianLineTest, LineThroughTheBaseAxisFails) {
  // Across the shoulder-singularity cylinder around the base axis.
  const Eigen::Isometry3d start = DownAt({0.5, 0.05, 0.4});
  const Eigen::Isometry3d goal = DownAt({-0.5, 0.05, 0.4});
  const CartesianLineResult result =
      PlanCartesianLine(kinematics_, X_ET_, start, goal, Solve(start), limits_, CartesianLineOptions());
  EXPECT_FALSE(result.ok);
  EXPECT_GT(result.failed_sample, 0);
  EXPECT_NE(result.reason.find("sample " + std::to_string(result.failed_sample)), std::string::npos)
      << result.reason;
  EXPECT_NE(result.reason.find("no IK solution at sample"), std::string::npos) << result.reason;
  EXPECT_NE(result.reason.find("shoulder-singularity"), std::string::npos) << result.reason;
  EXPECT_TRUE(result.waypoints.empty());
}

TEST_F(CartesianLineTest, TinyJointStepLimitRejectsTheLine) {
  const Eigen::Isometry3d start = DownAt({0.7, 0.1, 0.25});
  const Eigen::Isometry3d goal = DownAt({0.7, 0.1, 0.15});
  CartesianLineOptions options;
  options.max_joint_step = 1e-4;
  const CartesianLineResult result = PlanCartesianLine(kinematics_, X_ET_, start, goal, Solve(start), limits_, options);
  EXPECT_FALSE(result.ok);
  EXPECT_EQ(result.failed_sample, 1);
  EXPECT_NE(result.reason.find("between samples 0 and 1"), std::string::npos) << result.reason;
}

TEST_F(CartesianLineTest, StartConfigurationMustMatchTheStartPose) {
  const Eigen::Isometry3d start = DownAt({0.7, 0.1, 0.25});
  const Eigen::Isometry3d goal = DownAt({0.7, 0.1, 0.15});
  Vector6d q0 = Solve(start);
  q0[1] += 1e-3;  // ~1 mm off at the tool
  const CartesianLineResult result =
      PlanCartesianLine(kinematics_, X_ET_, start, goal, q0, limits_, CartesianLineOptions());
  EXPECT_FALSE(result.ok);
  EXPECT_EQ(result.failed_sample, -1);
  EXPECT_NE(result.reason.find("does not reproduce the start pose"), std::string::npos) << result.reason;
  EXPECT_TRUE(result.waypoints.empty());
}

TEST_F(CartesianLineTest, NonFiniteInputsAreRejected) {
  const Eigen::Isometry3d start = DownAt({0.7, 0.1, 0.25});
  const Eigen::Isometry3d goal = DownAt({0.7, 0.1, 0.15});
  const Vector6d q0 = Solve(start);
  Eigen::Isometry3d bad = goal;
  bad.translation().z() = kNaN;
  CartesianLineResult result = PlanCartesianLine(kinematics_, X_ET_, start, bad, q0, limits_);
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.reason.find("goal pose"), std::string::npos) << result.reason;
  EXPECT_TRUE(result.waypoints.empty());

  bad = start;
  bad.linear()(0, 0) = kNaN;
  result = PlanCartesianLine(kinematics_, X_ET_, bad, goal, q0, limits_);
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.reason.find("start pose"), std::string::npos) << result.reason;

  bad = goal;
  bad.linear() *= 2.0;  // not a rotation
  result = PlanCartesianLine(kinematics_, X_ET_, start, bad, q0, limits_);
  EXPECT_FALSE(result.ok);

  Vector6d q_nan = q0;
  q_nan[3] = kNaN;
  result = PlanCartesianLine(kinematics_, X_ET_, start, goal, q_nan, limits_);
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.reason.find("q_start is not finite"), std::string::npos) << result.reason;
}

TEST_F(CartesianLineTest, BadOptionsAndSizesThrow) {
  const Eigen::Isometry3d start = DownAt({0.7, 0.1, 0.25});
  const Vector6d q0 = Solve(start);
  CartesianLineOptions options;
  options.max_translation_step = 0.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(PlanCartesianLine(kinematics_, X_ET_, start, start, q0, limits_, options),
                                  std::logic_error, "max_translation_step");
  options = CartesianLineOptions();
  options.max_joint_step = kNaN;
  TRACEPICK_EXPECT_THROWS_MESSAGE(PlanCartesianLine(kinematics_, X_ET_, start, start, q0, limits_, options),
                                  std::logic_error, "max_joint_step");
  TRACEPICK_EXPECT_THROWS_MESSAGE(
      PlanCartesianLine(kinematics_, X_ET_, start, start, Eigen::VectorXd::Zero(7), limits_), std::logic_error,
      "6 entries");
}

TEST_F(CartesianLineTest, ZeroLengthLineIsOneStep) {
  const Eigen::Isometry3d start = DownAt({0.7, 0.1, 0.25});
  const CartesianLineResult result = PlanCartesianLine(kinematics_, X_ET_, start, start, Solve(start), limits_);
  ASSERT_TRUE(result.ok) << result.reason;
  EXPECT_EQ(result.num_samples, 2);
  EXPECT_LT((result.waypoints[1] - result.waypoints[0]).norm(), 1e-9);
}

}  // namespace
}  // namespace tracepick::motion
