#include "tracepick/plants/synthetic/dome_poses.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::synthetic {
namespace {

TEST(DomePosesTest, PositionsLieOnTheEllipsoidAndTheCameraLooksAtTheCentre) {
  DomeParams p;
  p.a = 0.5;
  p.b = 0.4;
  p.c = 0.3;
  p.centre = Eigen::Vector3d(0.3, 0.5, 0.02);
  p.zenith_min = 0.0;
  p.zenith_max = 60.0 * M_PI / 180.0;
  p.zenith_steps = 4;
  p.azimuth_steps = 6;
  const std::vector<Eigen::Isometry3d> poses = DomePoses(p);
  ASSERT_EQ(poses.size(), 24u);
  for (const Eigen::Isometry3d& X : poses) {
    const Eigen::Vector3d d = X.translation() - p.centre;
    EXPECT_NEAR(std::pow(d.x() / p.a, 2) + std::pow(d.y() / p.b, 2) + std::pow(d.z() / p.c, 2), 1.0, 1e-9);
    const Eigen::Matrix3d R = X.linear();
    EXPECT_TRUE((R.transpose() * R).isIdentity(1e-9));
    EXPECT_NEAR(R.determinant(), 1.0, 1e-9);
    // OpenCV convention: +z of the camera points at the centre.
    EXPECT_NEAR(R.col(2).dot(-d.normalized()), 1.0, 1e-9);
    EXPECT_GE(d.z(), 0.0);  // the whole dome is above the centre for zenith <= 90 deg
  }
  // Eq. 3.1-3.3 at zenith 60 deg, azimuth 60 deg (index 3 * 6 + 1).
  const double th = 60.0 * M_PI / 180.0, ph = 60.0 * M_PI / 180.0;
  const Eigen::Vector3d expected = p.centre + Eigen::Vector3d(p.a * std::sin(th) * std::sin(ph),
                                                              -p.b * std::sin(th) * std::cos(ph), p.c * std::cos(th));
  EXPECT_TRUE(poses[3 * 6 + 1].translation().isApprox(expected, 1e-12));
  // The first view is straight above the centre, looking down.
  EXPECT_TRUE(poses[0].translation().isApprox(p.centre + Eigen::Vector3d(0, 0, p.c), 1e-12));
  EXPECT_NEAR(poses[0].linear().col(2).z(), -1.0, 1e-12);
}

TEST(DomePosesTest, AFullTurnDoesNotRepeatItsStartAndAPartialArcIncludesBothEnds) {
  DomeParams p;
  p.zenith_min = p.zenith_max = 0.5;
  p.zenith_steps = 1;
  p.azimuth_steps = 4;
  std::vector<Eigen::Isometry3d> poses = DomePoses(p);
  ASSERT_EQ(poses.size(), 4u);
  EXPECT_GT((poses[0].translation() - poses[3].translation()).norm(), 0.1);
  p.azimuth_min = 0.0;
  p.azimuth_max = M_PI / 2;
  poses = DomePoses(p);
  // phi = pi / 2 at the end: x = a sin(theta), y = 0.
  EXPECT_NEAR(poses[3].translation().x(), p.a * std::sin(0.5), 1e-12);
  EXPECT_NEAR(poses[3].translation().y(), 0.0, 1e-12);
}

TEST(DomePosesTest, BadParametersNameTheField) {
  DomeParams p;
  p.b = -1.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(DomePoses(p), std::invalid_argument, "b = -1");
  p = DomeParams{};
  p.zenith_max = 4.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(DomePoses(p), std::invalid_argument, "zenith range");
  p = DomeParams{};
  p.azimuth_steps = 0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(DomePoses(p), std::invalid_argument, "azimuth_steps = 0");
}

}  // namespace
}  // namespace tracepick::synthetic
