#include "tracepick/perception/camera_projection.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::perception {
namespace {

Eigen::Isometry3d RandomPose(std::mt19937_64* rng) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> position(-2.0, 2.0);
  const Eigen::Quaterniond q = Eigen::Quaterniond(normal(*rng), normal(*rng), normal(*rng), normal(*rng)).normalized();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.toRotationMatrix();
  X.translation() = Eigen::Vector3d(position(*rng), position(*rng), position(*rng));
  return X;
}

TEST(CameraProjectionTest, RobotPointToPixelAndBackAreInversesForRandomCameraPoses) {
  const CameraIntrinsics K = CameraIntrinsics::RealSenseD435iDepth1280x720();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> pixel_u(-0.5, K.width() - 0.5);
  std::uniform_real_distribution<double> pixel_v(-0.5, K.height() - 0.5);
  std::uniform_real_distribution<double> depth(0.1, 3.0);
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Isometry3d X_RC = RandomPose(&rng);
    const Eigen::Vector2d uv(pixel_u(rng), pixel_v(rng));
    const double z = depth(rng);
    const Eigen::Vector3d p_R = PixelToRobotPoint(uv.x(), uv.y(), z, X_RC, K);
    const PixelProjection back = RobotPointToPixel(p_R, X_RC, K);
    ASSERT_TRUE(back.ok()) << trial;
    EXPECT_LT((back.uv - uv).norm(), 1e-12 * uv.norm() + 1e-12) << trial;
    // The depth is z along the optical axis, not the range.
    EXPECT_NEAR((X_RC.inverse() * p_R).z(), z, 1e-12);
    // And from a robot point in front of the camera.
    const Eigen::Vector3d q_R = X_RC * Eigen::Vector3d(0.3 * (uv.x() - 640) / 640, 0.2, z);
    const PixelProjection q_I = RobotPointToPixel(q_R, X_RC, K);
    ASSERT_TRUE(q_I.in_front);
    EXPECT_LT((PixelToRobotPoint(q_I.uv.x(), q_I.uv.y(), z, X_RC, K) - q_R).norm(), 1e-12 * (1 + q_R.norm())) << trial;
  }
}

TEST(CameraProjectionTest, MatchesTheThesisHomogeneousMatrices) {
  // Eq. 3.28: P_I ~ [K 0; 0 1] ^C T_R P_R with ^C T_R = X_RC^-1 (the thesis's pose maps R into C).
  const CameraIntrinsics K(640, 480, 404.6, 401.0, 321.0, 238.0);
  std::mt19937_64 rng(2);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Isometry3d X_RC = RandomPose(&rng);
    const Eigen::Vector3d p_R = X_RC * Eigen::Vector3d(0.1, -0.05, 0.7);
    Eigen::Matrix4d K4 = Eigen::Matrix4d::Identity();
    K4.topLeftCorner<3, 3>() = K.K();
    const Eigen::Vector4d h = K4 * X_RC.inverse().matrix() * p_R.homogeneous();
    const PixelProjection projection = RobotPointToPixel(p_R, X_RC, K);
    EXPECT_NEAR(projection.uv.x(), h.x() / h.z(), 1e-9);
    EXPECT_NEAR(projection.uv.y(), h.y() / h.z(), 1e-9);
    // Eq. 3.29-3.31 with the measured depth: (^R T_I)^-1 applied to (u z, v z, z, 1).
    const Eigen::Matrix4d T_RI = K4 * X_RC.inverse().matrix();
    const Eigen::Vector4d G_I(projection.uv.x() * 0.7, projection.uv.y() * 0.7, 0.7, 1.0);
    const Eigen::Vector4d G_R = T_RI.inverse() * G_I;
    EXPECT_LT((PixelToRobotPoint(projection.uv.x(), projection.uv.y(), 0.7, X_RC, K) - G_R.head<3>()).norm(), 1e-9);
  }
}

TEST(CameraProjectionTest, FlagsPointsBehindTheCamera) {
  const CameraIntrinsics K(640, 480, 400, 400, 319.5, 239.5);
  Eigen::Isometry3d X_RC = Eigen::Isometry3d::Identity();
  X_RC.translation() = Eigen::Vector3d(0, 0, 1);
  X_RC.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();  // looking down -z_R
  EXPECT_TRUE(RobotPointToPixel({0, 0, 0}, X_RC, K).ok());
  EXPECT_EQ(RobotPointToPixel({0, 0, 0}, X_RC, K).uv, Eigen::Vector2d(319.5, 239.5));
  EXPECT_FALSE(RobotPointToPixel({0, 0, 2}, X_RC, K).in_front);
  EXPECT_FALSE(RobotPointToPixel({5, 0, 0}, X_RC, K).in_image);
}

TEST(CameraProjectionTest, RejectsPosesThatAreNotRigid) {
  const CameraIntrinsics K(640, 480, 400, 400, 319.5, 239.5);
  Eigen::Isometry3d scaled = Eigen::Isometry3d::Identity();
  scaled.linear() *= 1.01;
  TRACEPICK_EXPECT_THROWS_MESSAGE(RobotPointToPixel({0, 0, 1}, scaled, K), std::invalid_argument,
                                  "RobotPointToPixel: X_RC is not a rigid transform");
  Eigen::Isometry3d mirrored = Eigen::Isometry3d::Identity();
  mirrored.linear()(2, 2) = -1;
  TRACEPICK_EXPECT_THROWS_MESSAGE(PixelToRobotPoint(1, 1, 1, mirrored, K), std::invalid_argument, "det R = -1");
  Eigen::Isometry3d broken = Eigen::Isometry3d::Identity();
  broken.translation().x() = std::nan("");
  TRACEPICK_EXPECT_THROWS_MESSAGE(PixelToRobotPoint(1, 1, 1, broken, K), std::invalid_argument, "X_RC has non-finite entries");
  TRACEPICK_EXPECT_THROWS_MESSAGE(PixelToRobotPoint(1, 1, 0, Eigen::Isometry3d::Identity(), K), std::invalid_argument,
                                  "the depth must be positive and finite, got 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(RobotPointToPixel({0, std::nan(""), 1}, Eigen::Isometry3d::Identity(), K),
                                  std::invalid_argument, "RobotPointToPixel: the point must be finite");
}

}  // namespace
}  // namespace tracepick::perception
