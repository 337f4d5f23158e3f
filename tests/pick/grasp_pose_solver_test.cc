#include "tracepick/systems/pick/grasp_pose_solver.h"

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tracepick/perception/camera_projection.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::pick {
namespace {

using perception::CameraIntrinsics;
using perception::DepthImage;
using perception::PixelToRobotPoint;
using perception::RobotPointToPixel;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// A plane in R: a point on it and its unit normal (towards the camera).
struct Plane {
  Eigen::Vector3d point_R;
  Eigen::Vector3d normal_R;
};

// The camera 0.5 m above the table looking straight down (C's z = -z_R, x = +x_R, y = -y_R).
Eigen::Isometry3d DownwardCamera() {
  Eigen::Isometry3d X_RC = Eigen::Isometry3d::Identity();
  X_RC.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  X_RC.translation() = Eigen::Vector3d(0.6, 0.1, 0.5);
  return X_RC;
}

// A plane through the point under the camera, tilted by `tilt` about a horizontal axis at 30 deg
// to x_R (so the tilt is neither along u nor v).
Plane TiltedPlane(double tilt) {
  const Eigen::Vector3d axis(std::cos(30 * kDeg), std::sin(30 * kDeg), 0.0);
  return {Eigen::Vector3d(0.6, 0.1, 0.0), Eigen::AngleAxisd(tilt, axis) * Eigen::Vector3d::UnitZ()};
}

// Renders the plane analytically: every pixel's ray meets it at z-depth t = n.q / n.r. Seeded
// Gaussian noise of sigma (m) on z, as a stereo camera's error lies along the depth.
DepthImage RenderPlane(const CameraIntrinsics& K, const Eigen::Isometry3d& X_RC, const Plane& plane,
                       double sigma = 0.0, std::uint64_t seed = 1) {
  const Eigen::Vector3d n_C = X_RC.linear().transpose() * plane.normal_R;
  const Eigen::Vector3d q_C = X_RC.inverse() * plane.point_R;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma > 0.0 ? sigma : 1.0);
  DepthImage image(K.width(), K.height());
  for (int v = 0; v < K.height(); ++v) {
    for (int u = 0; u < K.width(); ++u) {
      const double t = n_C.dot(q_C) / n_C.dot(K.RayAtUnitDepth(u, v));
      if (t > 0.0 && std::isfinite(t)) {
        const double z = t + (sigma > 0.0 ? noise(rng) : 0.0);
        image.mutable_data()(v, u) = static_cast<float>(std::max(z, 0.0));
      }
    }
  }
  return image;
}

// Where the pixel's ray meets the plane, exactly.
Eigen::Vector3d TruePoint(double u, double v, const CameraIntrinsics& K, const Eigen::Isometry3d& X_RC, const Plane& plane) {
  const Eigen::Vector3d n_C = X_RC.linear().transpose() * plane.normal_R;
  const Eigen::Vector3d q_C = X_RC.inverse() * plane.point_R;
  return PixelToRobotPoint(u, v, n_C.dot(q_C) / n_C.dot(K.RayAtUnitDepth(u, v)), X_RC, K);
}

double AngleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

void ExpectFinite(const GraspPoseResult& r) {
  EXPECT_TRUE(r.p_RT.allFinite());
  EXPECT_TRUE(r.X_RT.matrix().allFinite());
  EXPECT_TRUE(r.X_RT_pre.matrix().allFinite());
  EXPECT_TRUE(r.normal_R.allFinite());
  EXPECT_TRUE(std::isfinite(r.plane_rms) && std::isfinite(r.depth) && std::isfinite(r.view_angle) &&
              std::isfinite(r.jaw_angle) && std::isfinite(r.radius_px));
}

void ExpectFailed(const GraspPoseResult& r, GraspPoseStatus status) {
  EXPECT_EQ(r.status, status) << to_string(r.status) << ": " << r.reason();
  EXPECT_FALSE(r.ok());
  ExpectFinite(r);
  EXPECT_EQ(r.p_RT, Eigen::Vector3d::Zero());
  EXPECT_TRUE(r.X_RT.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_EQ(r.normal_R, Eigen::Vector3d::Zero());
}

void ExpectProperRotation(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d R = X.linear();
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
}

class GraspPoseSolverTest : public ::testing::Test {
 protected:
  const CameraIntrinsics K_ = CameraIntrinsics::RealSenseD435iDepth640x480();
  const Eigen::Isometry3d X_RC_ = DownwardCamera();
};

TEST_F(GraspPoseSolverTest, FindsThePlaneExactlyAtEveryTilt) {
  const GraspPoseSolver solver;
  for (const double tilt : {0.0, 20 * kDeg, 45 * kDeg}) {
    const Plane plane = TiltedPlane(tilt);
    const DepthImage depth = RenderPlane(K_, X_RC_, plane);
    for (const Eigen::Vector2d& uv : {Eigen::Vector2d(319.5, 239.5), Eigen::Vector2d(400, 300), Eigen::Vector2d(260.3, 201.7)}) {
      SCOPED_TRACE(testing::Message() << "tilt " << tilt / kDeg << " deg, pixel " << uv.transpose());
      const GraspPoseResult r = solver.Solve(uv.x(), uv.y(), depth, K_, X_RC_);
      ASSERT_TRUE(r.ok()) << r.reason();
      ExpectFinite(r);
      EXPECT_STREQ(r.tcp_frame(), "tcp_s");
      // On the plane, where the pixel's ray meets it.
      EXPECT_LT(std::abs(plane.normal_R.dot(r.p_RT - plane.point_R)), 1e-4);
      EXPECT_LT((r.p_RT - TruePoint(uv.x(), uv.y(), K_, X_RC_, plane)).norm(), 1e-4);
      EXPECT_EQ(r.p_RT, r.X_RT.translation());
      const perception::PixelProjection back = RobotPointToPixel(r.p_RT, X_RC_, K_);
      EXPECT_LT((back.uv - uv).norm(), 1e-9);
      // The normal, and the tool's z axis into the surface.
      EXPECT_LT(AngleBetween(r.normal_R, plane.normal_R), 0.5 * kDeg);
      const Eigen::Vector3d z_T = r.X_RT.linear().col(2);
      EXPECT_LT(z_T.dot(plane.normal_R), 0.0);
      EXPECT_LT(AngleBetween(z_T, -plane.normal_R), 0.5 * kDeg);
      EXPECT_LT((r.normal_R + z_T).norm(), 1e-12);
      ExpectProperRotation(r.X_RT);
      EXPECT_LT(r.plane_rms, 1e-6);
      EXPECT_NEAR(r.depth, (X_RC_.inverse() * r.p_RT).z(), 1e-12);
      EXPECT_EQ(r.num_valid, 317);  // the radius-10 disc
      EXPECT_EQ(r.num_inliers, r.num_valid);
    }
  }
}

TEST_F(GraspPoseSolverTest, StaysWithinTwoDegreesAndAMillimetreWithOneMillimetreNoise) {
  GraspPoseSolverConfig config;
  config.neighbourhood_radius = 15;
  const GraspPoseSolver solver(config);
  double worst_angle = 0.0;
  double worst_distance = 0.0;
  for (const double tilt : {0.0, 20 * kDeg, 45 * kDeg}) {
    const Plane plane = TiltedPlane(tilt);
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const DepthImage depth = RenderPlane(K_, X_RC_, plane, 0.001, seed);
      for (const Eigen::Vector2d& uv : {Eigen::Vector2d(319.5, 239.5), Eigen::Vector2d(410, 290)}) {
        const GraspPoseResult r = solver.Solve(uv.x(), uv.y(), depth, K_, X_RC_);
        ASSERT_TRUE(r.ok()) << r.reason();
        worst_angle = std::max(worst_angle, AngleBetween(r.normal_R, plane.normal_R));
        worst_distance = std::max(worst_distance, (r.p_RT - TruePoint(uv.x(), uv.y(), K_, X_RC_, plane)).norm());
        // The noise is along z (within 15 deg of the ray): the plane sees its normal component.
        EXPECT_NEAR(r.plane_rms, 0.001 * std::cos(r.view_angle), 0.0001);
      }
    }
  }
  EXPECT_LT(worst_angle, 2.0 * kDeg);
  EXPECT_LT(worst_distance, 0.001);
}

TEST_F(GraspPoseSolverTest, AMetricRadiusKeepsThePatchSize) {
  GraspPoseSolverConfig config;
  config.neighbourhood_radius = 0.012;
  config.radius_unit = RadiusUnit::kMetres;
  const GraspPoseSolver solver(config);
  const Plane plane = TiltedPlane(20 * kDeg);
  const GraspPoseResult r = solver.Solve(300, 250, RenderPlane(K_, X_RC_, plane, 0.001, 4), K_, X_RC_);
  ASSERT_TRUE(r.ok()) << r.reason();
  const double z = (X_RC_.inverse() * r.p_RT).z();
  EXPECT_NEAR(r.radius_px, 0.012 * K_.fx() / z, 0.05);
  EXPECT_LT(AngleBetween(r.normal_R, plane.normal_R), 2.0 * kDeg);
  EXPECT_LT((r.p_RT - TruePoint(300, 250, K_, X_RC_, plane)).norm(), 0.001);
}

TEST_F(GraspPoseSolverTest, IgnoresHolesAtAndAroundThePixel) {
  const GraspPoseSolver solver;
  const Plane plane = TiltedPlane(20 * kDeg);
  DepthImage depth = RenderPlane(K_, X_RC_, plane);
  // A hole of radius 3 px at the pixel (the thesis's unreliable single-pixel depth) and 40%
  // dropout over the rest of the neighbourhood.
  std::mt19937_64 rng(9);
  std::bernoulli_distribution drop(0.4);
  for (int v = 290; v <= 310; ++v) {
    for (int u = 390; u <= 410; ++u) {
      if ((u - 400) * (u - 400) + (v - 300) * (v - 300) <= 9 || drop(rng)) depth.set(u, v, 0.0f);
    }
  }
  EXPECT_EQ(depth.MedianDepth(400, 300, 3), 0.0f);
  const GraspPoseResult r = solver.Solve(400, 300, depth, K_, X_RC_);
  ASSERT_TRUE(r.ok()) << r.reason();
  EXPECT_LT(r.num_valid, 317 - 29);
  EXPECT_LT((r.p_RT - TruePoint(400, 300, K_, X_RC_, plane)).norm(), 1e-4);
  EXPECT_LT(AngleBetween(r.normal_R, plane.normal_R), 0.5 * kDeg);
}

TEST_F(GraspPoseSolverTest, RejectsBackgroundAndFlyingPixels) {
  const GraspPoseSolver solver;
  const Plane plane = TiltedPlane(20 * kDeg);
  DepthImage depth = RenderPlane(K_, X_RC_, plane);
  // A quarter of the disc is the bin floor 10 cm further; a few flying pixels in front.
  for (int v = 300; v <= 310; ++v) {
    for (int u = 400; u <= 410; ++u) depth.set(u, v, depth.at(u, v) + 0.1f);
  }
  for (const auto& [u, v] : {std::pair{395, 297}, std::pair{403, 296}, std::pair{397, 305}, std::pair{392, 300}}) {
    depth.set(u, v, 0.2f);
  }
  const GraspPoseResult r = solver.Solve(400, 300, depth, K_, X_RC_);
  ASSERT_TRUE(r.ok()) << r.reason();
  EXPECT_LT(r.num_inliers, r.num_valid - 60);
  EXPECT_LT((r.p_RT - TruePoint(400, 300, K_, X_RC_, plane)).norm(), 1e-4);
  EXPECT_LT(AngleBetween(r.normal_R, plane.normal_R), 0.5 * kDeg);
  EXPECT_LT(r.plane_rms, 1e-5);
}

TEST_F(GraspPoseSolverTest, ReportsFailuresAsStatusesWithoutNaN) {
  const GraspPoseSolver solver;
  const DepthImage plane = RenderPlane(K_, X_RC_, TiltedPlane(10 * kDeg));
  ExpectFailed(solver.Solve(-0.6, 100, plane, K_, X_RC_), GraspPoseStatus::kPixelOutsideImage);
  ExpectFailed(solver.Solve(639.5, 100, plane, K_, X_RC_), GraspPoseStatus::kPixelOutsideImage);
  ExpectFailed(solver.Solve(10, 480, plane, K_, X_RC_), GraspPoseStatus::kPixelOutsideImage);
  EXPECT_TRUE(solver.Solve(-0.5, 0, plane, K_, X_RC_).ok());  // the corner pixel's edge is inside

  // No valid depth at all, or none within the neighbourhood.
  const DepthImage invalid(K_.width(), K_.height());
  const GraspPoseResult none = solver.Solve(320, 240, invalid, K_, X_RC_);
  ExpectFailed(none, GraspPoseStatus::kNoValidDepth);
  EXPECT_EQ(none.num_valid, 0);
  DepthImage hole = plane;
  for (int v = 220; v <= 260; ++v) {
    for (int u = 300; u <= 340; ++u) hole.set(u, v, 0.0f);
  }
  ExpectFailed(solver.Solve(320, 240, hole, K_, X_RC_), GraspPoseStatus::kNoValidDepth);
  GraspPoseSolverConfig metric;
  metric.radius_unit = RadiusUnit::kMetres;
  metric.neighbourhood_radius = 0.01;
  ExpectFailed(GraspPoseSolver(metric).Solve(10, 10, invalid, K_, X_RC_), GraspPoseStatus::kNoValidDepth);

  // Five valid depths where twelve are needed.
  DepthImage sparse = hole;
  for (int k = 0; k < 5; ++k) sparse.set(318 + k, 240, plane.at(318 + k, 240));
  const GraspPoseResult few = solver.Solve(320, 240, sparse, K_, X_RC_);
  ExpectFailed(few, GraspPoseStatus::kTooFewNeighbours);
  EXPECT_EQ(few.num_valid, 5);

  // One row of valid depths: collinear points define no plane.
  DepthImage row = hole;
  for (int u = 310; u <= 330; ++u) row.set(u, 240, plane.at(u, 240));
  const GraspPoseResult line = solver.Solve(320, 240, row, K_, X_RC_);
  ExpectFailed(line, GraspPoseStatus::kDegeneratePlane);
  EXPECT_EQ(line.num_valid, 21);
  // ... but the camera axis needs no plane.
  GraspPoseSolverConfig axis;
  axis.approach = ApproachMode::kCameraAxis;
  EXPECT_TRUE(GraspPoseSolver(axis).Solve(320, 240, row, K_, X_RC_).ok());

  // A surface seen nearly edge-on (84 deg from the view ray).
  ExpectFailed(solver.Solve(319.5, 239.5, RenderPlane(K_, X_RC_, TiltedPlane(84 * kDeg)), K_, X_RC_),
               GraspPoseStatus::kNormalFacingAway);
  GraspPoseSolverConfig steep;
  steep.max_view_angle = 86 * kDeg;
  EXPECT_TRUE(GraspPoseSolver(steep).Solve(319.5, 239.5, RenderPlane(K_, X_RC_, TiltedPlane(84 * kDeg)), K_, X_RC_).ok());

  for (const auto status : {GraspPoseStatus::kOk, GraspPoseStatus::kPixelOutsideImage, GraspPoseStatus::kNoValidDepth,
                            GraspPoseStatus::kTooFewNeighbours, GraspPoseStatus::kDegeneratePlane,
                            GraspPoseStatus::kNormalFacingAway}) {
    GraspPoseResult r;
    r.status = status;
    EXPECT_STRNE(r.reason(), "?");
    EXPECT_STRNE(to_string(status), "?");
  }
}

TEST_F(GraspPoseSolverTest, JawXAxisImagesAlongTheGraspAngle) {
  GraspPoseSolverConfig config;
  config.tool = GraspTool::kJaw;
  const GraspPoseSolver solver(config);
  const Plane plane = TiltedPlane(35 * kDeg);
  const DepthImage depth = RenderPlane(K_, X_RC_, plane);
  const Eigen::Vector2d uv(420, 180);
  for (const double theta : {0.0, 0.6, -1.2, kPi / 2, 1.0 + kPi}) {
    SCOPED_TRACE(testing::Message() << "theta " << theta);
    const GraspPoseResult r = solver.Solve(uv.x(), uv.y(), depth, K_, X_RC_, theta);
    ASSERT_TRUE(r.ok()) << r.reason();
    EXPECT_STREQ(r.tcp_frame(), "tcp");
    ExpectProperRotation(r.X_RT);
    const Eigen::Vector3d x_T = r.X_RT.linear().col(0);
    EXPECT_NEAR(x_T.dot(r.X_RT.linear().col(2)), 0.0, 1e-12);  // perpendicular to the approach
    EXPECT_NEAR(x_T.dot(plane.normal_R), 0.0, 0.5 * kDeg);     // in the surface
    // A finger point 2 cm along x images on the line the network drew, on its canonical side.
    const double canonical = GraspPoseSolver::CanonicalJawAngle(theta);
    EXPECT_NEAR(r.jaw_angle, canonical, 1e-15);
    const Eigen::Vector2d d(std::cos(canonical), std::sin(canonical));
    const Eigen::Vector2d step = RobotPointToPixel(r.p_RT + 0.02 * x_T, X_RC_, K_).uv - uv;
    EXPECT_NEAR(step.x() * d.y() - step.y() * d.x(), 0.0, 1e-6 * step.norm());
    EXPECT_GT(step.dot(d), 0.0);
    EXPECT_GE(step.x(), -1e-9);  // the canonical side: +u (or +v for a vertical line)
  }
  // theta = 0: along the image's u direction, projected into the plane.
  const GraspPoseResult zero = solver.Solve(uv.x(), uv.y(), depth, K_, X_RC_, 0.0);
  const Eigen::Vector2d step = RobotPointToPixel(zero.p_RT + 0.02 * zero.X_RT.linear().col(0), X_RC_, K_).uv - uv;
  EXPECT_GT(step.x(), 10.0);
  EXPECT_NEAR(step.y(), 0.0, 1e-9);
}

TEST_F(GraspPoseSolverTest, ThetaAndThetaPlusPiAreTheSameGrasp) {
  GraspPoseSolverConfig config;
  config.tool = GraspTool::kJaw;
  const GraspPoseSolver solver(config);
  const DepthImage depth = RenderPlane(K_, X_RC_, TiltedPlane(25 * kDeg));
  for (const double theta : {0.0, 0.3, -0.9, 1.4, -1.5}) {
    const GraspPoseResult a = solver.Solve(350, 260, depth, K_, X_RC_, theta);
    for (const double other : {theta + kPi, theta - kPi, theta + 3 * kPi}) {
      const GraspPoseResult b = solver.Solve(350, 260, depth, K_, X_RC_, other);
      ASSERT_TRUE(a.ok() && b.ok());
      EXPECT_LT((a.X_RT.matrix() - b.X_RT.matrix()).norm(), 1e-12) << theta << " vs " << other;
    }
  }
  // The boundary: pi/2 and -pi/2 are both +pi/2.
  EXPECT_EQ(GraspPoseSolver::CanonicalJawAngle(-kPi / 2), kPi / 2);
  EXPECT_EQ(GraspPoseSolver::CanonicalJawAngle(kPi / 2), kPi / 2);
  EXPECT_NEAR(GraspPoseSolver::CanonicalJawAngle(2.0), 2.0 - kPi, 1e-15);
  EXPECT_NEAR(GraspPoseSolver::CanonicalJawAngle(-7.0), -7.0 + 2 * kPi, 1e-15);
  const GraspPoseResult up = solver.Solve(350, 260, depth, K_, X_RC_, kPi / 2);
  const GraspPoseResult down = solver.Solve(350, 260, depth, K_, X_RC_, -kPi / 2);
  EXPECT_LT((up.X_RT.matrix() - down.X_RT.matrix()).norm(), 1e-12);
}

TEST_F(GraspPoseSolverTest, SuctionYawFollowsTheImageUnlessGivenAnAngle) {
  const GraspPoseSolver solver;
  const DepthImage depth = RenderPlane(K_, X_RC_, TiltedPlane(15 * kDeg));
  const GraspPoseResult plain = solver.Solve(300, 200, depth, K_, X_RC_);
  GraspPoseSolverConfig jaw_config;
  jaw_config.tool = GraspTool::kJaw;
  const GraspPoseResult jaw = GraspPoseSolver(jaw_config).Solve(300, 200, depth, K_, X_RC_, 0.0);
  ASSERT_TRUE(plain.ok() && jaw.ok());
  EXPECT_LT((plain.X_RT.matrix() - jaw.X_RT.matrix()).norm(), 1e-15);
  const GraspPoseResult turned = solver.Solve(300, 200, depth, K_, X_RC_, 0.8);
  EXPECT_NEAR(AngleBetween(turned.X_RT.linear().col(2), plain.X_RT.linear().col(2)), 0.0, 1e-12);
  EXPECT_GT(AngleBetween(turned.X_RT.linear().col(0), plain.X_RT.linear().col(0)), 0.5);
}

TEST_F(GraspPoseSolverTest, CameraAxisModeIgnoresTheSurface) {
  GraspPoseSolverConfig config;
  config.approach = ApproachMode::kCameraAxis;
  config.tool = GraspTool::kJaw;
  const GraspPoseSolver solver(config);
  const Plane plane = TiltedPlane(45 * kDeg);
  const GraspPoseResult r = solver.Solve(380, 210, RenderPlane(K_, X_RC_, plane), K_, X_RC_, 0.0);
  ASSERT_TRUE(r.ok()) << r.reason();
  const Eigen::Vector3d optical_axis = X_RC_.linear().col(2);
  EXPECT_LT((r.X_RT.linear().col(2) - optical_axis).norm(), 1e-12);
  EXPECT_LT((r.normal_R + optical_axis).norm(), 1e-12);
  EXPECT_LT((r.X_RT.linear().col(0) - X_RC_.linear().col(0)).norm(), 1e-12);  // theta 0, fx = fy: camera x
  EXPECT_EQ(r.plane_rms, 0.0);
  // The median depth of a plane over a symmetric disc is the depth at its centre.
  EXPECT_LT((r.p_RT - TruePoint(380, 210, K_, X_RC_, plane)).norm(), 1e-4);
}

TEST_F(GraspPoseSolverTest, PreGraspPoseIsBackedOffAlongMinusZ) {
  for (const double offset : {0.03, 0.05, 0.0}) {
    GraspPoseSolverConfig config;
    config.pre_grasp_offset = offset;
    const GraspPoseResult r =
        GraspPoseSolver(config).Solve(333, 222, RenderPlane(K_, X_RC_, TiltedPlane(30 * kDeg)), K_, X_RC_);
    ASSERT_TRUE(r.ok());
    const Eigen::Vector3d z_T = r.X_RT.linear().col(2);
    EXPECT_EQ(r.X_RT_pre.linear(), r.X_RT.linear());
    EXPECT_LT((r.X_RT_pre.translation() - (r.X_RT.translation() - offset * z_T)).norm(), 1e-15);
    EXPECT_NEAR((r.X_RT_pre.translation() - r.X_RT.translation()).norm(), offset, 1e-15);
    // Backed off towards the camera: the pre-grasp pose is closer to it.
    EXPECT_LE((r.X_RT_pre.translation() - X_RC_.translation()).norm(),
              (r.X_RT.translation() - X_RC_.translation()).norm());
  }
  EXPECT_EQ(GraspPoseSolver().config().pre_grasp_offset, 0.03);  // thesis: ~30 mm
}

TEST_F(GraspPoseSolverTest, RejectsBadConfigs) {
  const auto with = [](auto change) {
    GraspPoseSolverConfig config;
    change(config);
    return config;
  };
  TRACEPICK_EXPECT_THROWS_MESSAGE(GraspPoseSolver(with([](auto& c) { c.pre_grasp_offset = -0.01; })),
                                  std::invalid_argument, "GraspPoseSolver: the pre-grasp offset must be finite and >= 0, got -0.01");
  TRACEPICK_EXPECT_THROWS_MESSAGE(GraspPoseSolver(with([](auto& c) { c.neighbourhood_radius = 0; })),
                                  std::invalid_argument, "neighbourhood radius must be positive and finite, got 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(GraspPoseSolver(with([](auto& c) { c.min_valid_neighbours = 2; })),
                                  std::invalid_argument, "min_valid_neighbours must be >= 3 (a plane needs 3 points), got 2");
  TRACEPICK_EXPECT_THROWS_MESSAGE(GraspPoseSolver(with([](auto& c) { c.outlier_threshold = std::nan(""); })),
                                  std::invalid_argument, "outlier threshold must be positive and finite, got nan");
  TRACEPICK_EXPECT_THROWS_MESSAGE(GraspPoseSolver(with([](auto& c) { c.min_inlier_band = -1; })),
                                  std::invalid_argument, "min_inlier_band must be finite and >= 0, got -1");
  TRACEPICK_EXPECT_THROWS_MESSAGE(GraspPoseSolver(with([](auto& c) { c.max_view_angle = kPi / 2; })),
                                  std::invalid_argument, "max_view_angle must be in (0, pi/2) rad, got 1.57");
  TRACEPICK_EXPECT_THROWS_MESSAGE(GraspPoseSolver(with([](auto& c) { c.min_plane_aspect = 1.0; })),
                                  std::invalid_argument, "min_plane_aspect must be > 1 and finite, got 1");
}

TEST_F(GraspPoseSolverTest, RejectsMisuse) {
  const DepthImage depth = RenderPlane(K_, X_RC_, TiltedPlane(0.0));
  const GraspPoseSolver suction;
  GraspPoseSolverConfig jaw_config;
  jaw_config.tool = GraspTool::kJaw;
  const GraspPoseSolver jaw(jaw_config);
  TRACEPICK_EXPECT_THROWS_MESSAGE(jaw.Solve(320, 240, depth, K_, X_RC_), std::invalid_argument,
                                  "GraspPoseSolver: the jaw needs the grasp angle theta");
  TRACEPICK_EXPECT_THROWS_MESSAGE(jaw.Solve(320, 240, depth, K_, X_RC_, std::nan("")), std::invalid_argument,
                                  "the jaw angle theta must be finite, got nan");
  TRACEPICK_EXPECT_THROWS_MESSAGE(suction.Solve(std::nan(""), 240, depth, K_, X_RC_), std::invalid_argument,
                                  "the pixel must be finite, got (nan, 240)");
  TRACEPICK_EXPECT_THROWS_MESSAGE(suction.Solve(320, 240, DepthImage(320, 240), K_, X_RC_), std::invalid_argument,
                                  "the depth image is 320 x 240 but the intrinsics are for 640 x 480");
  perception::BrownConradyCoefficients distortion;
  distortion.k1 = 0.1;
  const CameraIntrinsics distorted(640, 480, K_.fx(), K_.fy(), K_.cx(), K_.cy(), distortion);
  TRACEPICK_EXPECT_THROWS_MESSAGE(suction.Solve(320, 240, depth, distorted, X_RC_), std::invalid_argument,
                                  "intrinsics with distortion are not supported");
  Eigen::Isometry3d scaled = X_RC_;
  scaled.linear() *= 2.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(suction.Solve(320, 240, depth, K_, scaled), std::invalid_argument,
                                  "GraspPoseSolver: X_RC is not a rigid transform");
  EXPECT_STREQ(to_string(GraspTool::kJaw), "jaw");
  EXPECT_STREQ(TcpFrameName(GraspTool::kSuction), "tcp_s");
}

}  // namespace
}  // namespace tracepick::pick
