#include "tracepick/perception/camera_intrinsics.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::perception {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

TEST(CameraIntrinsicsTest, StoresItsParametersAndK) {
  const CameraIntrinsics K(640, 480, 400.0, 410.0, 320.5, 239.0);
  EXPECT_EQ(K.width(), 640);
  EXPECT_EQ(K.height(), 480);
  EXPECT_EQ(K.fx(), 400.0);
  EXPECT_EQ(K.fy(), 410.0);
  EXPECT_EQ(K.cx(), 320.5);
  EXPECT_EQ(K.cy(), 239.0);
  EXPECT_FALSE(K.has_distortion());
  Eigen::Matrix3d expected;
  expected << 400, 0, 320.5, 0, 410, 239, 0, 0, 1;
  EXPECT_EQ(K.K(), expected);
}

TEST(CameraIntrinsicsTest, RejectsBadParameters) {
  const double nan = std::nan("");
  TRACEPICK_EXPECT_THROWS_MESSAGE(CameraIntrinsics(0, 480, 1, 1, 0, 0), std::invalid_argument,
                                  "CameraIntrinsics: width must be >= 1, got 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(CameraIntrinsics(640, -2, 1, 1, 0, 0), std::invalid_argument, "height must be >= 1, got -2");
  TRACEPICK_EXPECT_THROWS_MESSAGE(CameraIntrinsics(640, 480, -5, 1, 0, 0), std::invalid_argument,
                                  "fx must be positive and finite, got -5");
  TRACEPICK_EXPECT_THROWS_MESSAGE(CameraIntrinsics(640, 480, 1, 0, 0, 0), std::invalid_argument, "fy must be positive");
  TRACEPICK_EXPECT_THROWS_MESSAGE(CameraIntrinsics(640, 480, 1, 1, nan, 0), std::invalid_argument, "cx must be finite, got nan");
  TRACEPICK_EXPECT_THROWS_MESSAGE(CameraIntrinsics(640, 480, 1, 1, 0, std::numeric_limits<double>::infinity()),
                                  std::invalid_argument, "cy must be finite, got inf");
  BrownConradyCoefficients bad;
  bad.p2 = nan;
  TRACEPICK_EXPECT_THROWS_MESSAGE(CameraIntrinsics(640, 480, 1, 1, 0, 0, bad), std::invalid_argument, "distortion p2");
  TRACEPICK_EXPECT_THROWS_MESSAGE(CameraIntrinsics::FromHorizontalFov(640, 480, kPi), std::invalid_argument,
                                  "horizontal field of view must be in (0, pi) rad, got 3.14159");
}

TEST(CameraIntrinsicsTest, ProjectAndBackProjectAreInverses) {
  const CameraIntrinsics K(1280, 720, 674.4, 671.2, 641.3, 357.8);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> lateral(-1.5, 1.5);
  std::uniform_real_distribution<double> forward(0.1, 3.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Vector3d p_C(lateral(rng), lateral(rng), forward(rng));
    const PixelProjection projection = K.Project(p_C);
    ASSERT_TRUE(projection.in_front);
    const Eigen::Vector3d back = K.BackProject(projection.uv.x(), projection.uv.y(), p_C.z());
    EXPECT_LT((back - p_C).norm(), 1e-12 * p_C.norm()) << trial;
    // And the other way round, from a pixel and a depth.
    const Eigen::Vector2d uv(lateral(rng) * 800 + 640, lateral(rng) * 500 + 360);
    const PixelProjection again = K.Project(K.BackProject(uv.x(), uv.y(), p_C.z()));
    EXPECT_LT((again.uv - uv).norm(), 1e-12 * uv.norm()) << trial;
  }
}

TEST(CameraIntrinsicsTest, ProjectFlagsPointsBehindOrOutside) {
  const CameraIntrinsics K(640, 480, 400, 400, 319.5, 239.5);
  EXPECT_TRUE(K.Project({0, 0, 1}).ok());
  EXPECT_EQ(K.Project({0, 0, 1}).uv, Eigen::Vector2d(319.5, 239.5));

  const PixelProjection behind = K.Project({0.1, 0.1, -1});
  EXPECT_FALSE(behind.in_front);
  EXPECT_FALSE(behind.in_image);
  EXPECT_EQ(behind.uv, Eigen::Vector2d::Zero());  // not NaN, not mirrored
  EXPECT_FALSE(K.Project({0.1, 0.1, 0.0}).in_front);

  const PixelProjection outside = K.Project({1.0, 0, 1});  // u = 719.5
  EXPECT_TRUE(outside.in_front);
  EXPECT_FALSE(outside.in_image);
  EXPECT_NEAR(outside.uv.x(), 719.5, 1e-12);
  // A huge off-axis ratio overflows: still no inf.
  const PixelProjection overflow = K.Project({1e300, 0, 1e-300});
  EXPECT_FALSE(overflow.in_image);
  EXPECT_TRUE(overflow.uv.allFinite());
  TRACEPICK_EXPECT_THROWS_MESSAGE(K.Project({std::nan(""), 0, 1}), std::invalid_argument, "Project: the point must be finite");
}

TEST(CameraIntrinsicsTest, ContainsCoversWholePixels) {
  const CameraIntrinsics K(4, 3, 10, 10, 1.5, 1.0);
  EXPECT_TRUE(K.Contains(-0.5, -0.5));
  EXPECT_TRUE(K.Contains(3.49, 2.49));
  EXPECT_FALSE(K.Contains(3.5, 1.0));
  EXPECT_FALSE(K.Contains(1.0, 2.5));
  EXPECT_FALSE(K.Contains(-0.51, 1.0));
}

TEST(CameraIntrinsicsTest, BackProjectRejectsBadDepths) {
  const CameraIntrinsics K(640, 480, 400, 400, 319.5, 239.5);
  TRACEPICK_EXPECT_THROWS_MESSAGE(K.BackProject(1, 2, 0.0), std::invalid_argument,
                                  "BackProject: the depth must be positive and finite, got 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(K.BackProject(1, 2, -0.5), std::invalid_argument, "got -0.5");
  TRACEPICK_EXPECT_THROWS_MESSAGE(K.BackProject(std::nan(""), 2, 1.0), std::invalid_argument, "the pixel must be finite");
}

TEST(CameraIntrinsicsTest, RealSenseDefaultsMatchTheNominalFieldOfView) {
  const CameraIntrinsics hd = CameraIntrinsics::RealSenseD435iDepth1280x720();
  EXPECT_EQ(hd.width(), 1280);
  EXPECT_EQ(hd.height(), 720);
  EXPECT_NEAR(hd.fx(), 674.4, 0.05);
  EXPECT_EQ(hd.fx(), hd.fy());
  EXPECT_DOUBLE_EQ(hd.cx(), 639.5);
  EXPECT_DOUBLE_EQ(hd.cy(), 359.5);
  EXPECT_NEAR(hd.horizontal_fov(), 87.0 * kDeg, 1e-12);
  EXPECT_NEAR(hd.vertical_fov() / kDeg, 56.2, 0.05);

  const CameraIntrinsics vga = CameraIntrinsics::RealSenseD435iDepth640x480();
  EXPECT_EQ(vga.width(), 640);
  EXPECT_EQ(vga.height(), 480);
  EXPECT_NEAR(vga.fx(), 0.6 * hd.fx(), 1e-9);
  EXPECT_EQ(vga.fx(), vga.fy());
  EXPECT_DOUBLE_EQ(vga.cx(), 319.5);
  EXPECT_DOUBLE_EQ(vga.cy(), 239.5);
  EXPECT_NEAR(vga.horizontal_fov() / kDeg, 76.7, 0.05);
  EXPECT_NEAR(vga.vertical_fov() / kDeg, 61.3, 0.05);
}

TEST(CameraIntrinsicsTest, CropShiftsThePrincipalPoint) {
  const CameraIntrinsics K(640, 480, 400, 410, 320.25, 241.75);
  const CameraIntrinsics crop = K.Crop(100, 60, 300, 200);
  EXPECT_EQ(crop.width(), 300);
  EXPECT_EQ(crop.height(), 200);
  EXPECT_EQ(crop.fx(), 400);
  EXPECT_EQ(crop.fy(), 410);
  // Any point lands on the same scene pixel, shifted by the window's corner.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> lateral(-0.3, 0.3);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d p_C(lateral(rng), lateral(rng), 1.0 + lateral(rng));
    const Eigen::Vector2d full = K.Project(p_C).uv;
    const Eigen::Vector2d cropped = crop.Project(p_C).uv;
    EXPECT_NEAR(cropped.x(), full.x() - 100, 1e-9);
    EXPECT_NEAR(cropped.y(), full.y() - 60, 1e-9);
  }
  EXPECT_NO_THROW(K.Crop(0, 0, 640, 480));
  TRACEPICK_EXPECT_THROWS_MESSAGE(K.Crop(400, 0, 300, 480), std::invalid_argument,
                                  "Crop: the window (u0, v0, width, height) = (400, 0, 300, 480) is not inside the 640 x 480 image");
  TRACEPICK_EXPECT_THROWS_MESSAGE(K.Crop(-1, 0, 10, 10), std::invalid_argument, "(-1, 0, 10, 10)");
  TRACEPICK_EXPECT_THROWS_MESSAGE(K.Crop(0, 0, 0, 10), std::invalid_argument, "not inside");
}

TEST(CameraIntrinsicsTest, ResizeMapsPixelCentresLikeCvResize) {
  const CameraIntrinsics K(640, 480, 400, 410, 320.25, 241.75);
  const CameraIntrinsics half = K.Resize(320, 240);
  EXPECT_DOUBLE_EQ(half.fx(), 200);
  EXPECT_DOUBLE_EQ(half.fy(), 205);
  // Pixel edges scale: the centre of the top-left source pixel (0, 0) maps to -0.25, as the
  // top-left destination pixel covers source pixels 0 and 1.
  const CameraIntrinsics sizes[] = {half, K.Resize(200, 150), K.Resize(1000, 480), K.Scale(0.5), K.Scale(1.7)};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> lateral(-0.3, 0.3);
  for (const CameraIntrinsics& resized : sizes) {
    const double sx = static_cast<double>(resized.width()) / K.width();
    const double sy = static_cast<double>(resized.height()) / K.height();
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::Vector3d p_C(lateral(rng), lateral(rng), 1.0 + lateral(rng));
      const Eigen::Vector2d full = K.Project(p_C).uv;
      const Eigen::Vector2d small = resized.Project(p_C).uv;
      EXPECT_NEAR(small.x() + 0.5, sx * (full.x() + 0.5), 1e-9);
      EXPECT_NEAR(small.y() + 0.5, sy * (full.y() + 0.5), 1e-9);
    }
    // The image edges stay the image edges: same field of view.
    EXPECT_NEAR(resized.horizontal_fov(), K.horizontal_fov(), 1e-12);
    EXPECT_NEAR(resized.vertical_fov(), K.vertical_fov(), 1e-12);
  }
  EXPECT_EQ(K.Scale(0.5).width(), 320);
  EXPECT_EQ(K.Scale(1.7).width(), 1088);
  EXPECT_EQ(K.Scale(1.7).height(), 816);
  TRACEPICK_EXPECT_THROWS_MESSAGE(K.Resize(0, 10), std::invalid_argument, "Resize: the new width must be >= 1, got 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(K.Scale(-2), std::invalid_argument, "Scale: the factor must be positive and finite, got -2");
  TRACEPICK_EXPECT_THROWS_MESSAGE(K.Scale(1e-4), std::invalid_argument, "gives a 0 x 0 image");
}

TEST(CameraIntrinsicsTest, CropOfResizeCentresTheRealSenseVgaMode) {
  // The FCN's centre crop: crop then resize, or resize then crop, agree on the intrinsics.
  const CameraIntrinsics K = CameraIntrinsics::RealSenseD435iDepth1280x720();
  const CameraIntrinsics a = K.Crop(320, 60, 600, 600).Resize(300, 300);
  const CameraIntrinsics b = K.Resize(640, 360).Crop(160, 30, 300, 300);
  EXPECT_DOUBLE_EQ(a.fx(), b.fx());
  EXPECT_DOUBLE_EQ(a.cx(), b.cx());
  EXPECT_DOUBLE_EQ(a.cy(), b.cy());
}

TEST(CameraIntrinsicsTest, DistortionIsAPlaceholderThatRefusesToBeIgnored) {
  BrownConradyCoefficients coefficients;
  EXPECT_TRUE(coefficients.IsZero());
  coefficients.k1 = -0.05;
  const CameraIntrinsics K(640, 480, 400, 400, 319.5, 239.5, coefficients);
  EXPECT_TRUE(K.has_distortion());
  EXPECT_EQ(K.distortion().k1, -0.05);
  EXPECT_EQ(K.Crop(10, 10, 100, 100).distortion().k1, -0.05);
  EXPECT_EQ(K.Resize(320, 240).distortion().k1, -0.05);
  TRACEPICK_EXPECT_THROWS_MESSAGE(K.Project({0, 0, 1}), std::logic_error, "Project: Brown-Conrady distortion is not implemented");
  TRACEPICK_EXPECT_THROWS_MESSAGE(K.BackProject(1, 1, 1), std::logic_error, "BackProject");
}

}  // namespace
}  // namespace tracepick::perception
