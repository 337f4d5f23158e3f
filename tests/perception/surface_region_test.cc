#include "tracepick/perception/surface_region.h"

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::perception {
namespace {

// A 40 x 30 image of the floor at 0.48 m with a 10 x 8 px block 5 mm higher (a plate) at
// u 5-14, v 5-12, and a ramp at u 25-34 rising 2 mm per pixel from the floor (a tilted face).
DepthImage Scene() {
  DepthImage depth(40, 30, 0.48f);
  for (int v = 5; v <= 12; ++v) {
    for (int u = 5; u <= 14; ++u) depth.set(u, v, 0.475f);
  }
  for (int v = 0; v < 30; ++v) {
    for (int u = 25; u <= 34; ++u) depth.set(u, v, 0.48f - 0.002f * static_cast<float>(u - 24));
  }
  return depth;
}

TEST(SurfaceRegionTest, AFaceEndsAtADepthStep) {
  const SurfaceRegion plate(Scene(), 8, 8);
  EXPECT_EQ(plate.size(), 80);
  EXPECT_TRUE(plate.Contains(5, 5));
  EXPECT_TRUE(plate.Contains(14, 12));
  EXPECT_FALSE(plate.Contains(4, 8));   // the floor beside it
  EXPECT_FALSE(plate.Contains(-1, 8));  // outside the image
  EXPECT_NEAR(plate.centroid().x(), 9.5, 1e-12);
  EXPECT_NEAR(plate.centroid().y(), 8.5, 1e-12);
}

TEST(SurfaceRegionTest, ASlopeWithinTheStepIsOneSurfaceAndHolesSplitIt) {
  // The floor and the ramp are connected (2 mm per pixel < 3 mm), the plate is not.
  DepthImage depth = Scene();
  const SurfaceRegion floor(depth, 0, 0);
  EXPECT_EQ(floor.size(), 25 * 30 - 80 + 10 * 30);  // not the floor right of the ramp's top
  EXPECT_TRUE(floor.Contains(34, 0));
  EXPECT_FALSE(floor.Contains(8, 8));
  SurfaceRegionOptions strict;
  strict.max_step = 0.001f;
  EXPECT_FALSE(SurfaceRegion(depth, 0, 0, strict).Contains(25, 0));
  // A column of invalid pixels (the sensor's holes at an edge) cuts the plate in two.
  for (int v = 0; v < 30; ++v) depth.set(10, v, 0.0f);
  const SurfaceRegion left(depth, 8, 8);
  EXPECT_EQ(left.size(), 5 * 8);
  EXPECT_FALSE(left.Contains(12, 8));
}

TEST(SurfaceRegionTest, StaysWithinItsRadiusAndIsEmptyAtAnInvalidSeed) {
  const DepthImage depth = Scene();
  SurfaceRegionOptions small;
  small.max_radius_px = 2;
  const SurfaceRegion near(depth, 8, 8, small);
  EXPECT_EQ(near.size(), 25);
  EXPECT_FALSE(near.Contains(11, 8));
  DepthImage holed = depth;
  holed.set(8, 8, 0.0f);
  const SurfaceRegion none(holed, 8, 8);
  EXPECT_TRUE(none.empty());
  EXPECT_FALSE(none.Contains(8, 8));
  EXPECT_EQ(none.centroid(), Eigen::Vector2d(8, 8));
  EXPECT_TRUE(SurfaceRegion(depth, 100, 100).empty());
}

TEST(SurfaceRegionTest, RejectsBadOptions) {
  SurfaceRegionOptions options;
  options.max_step = -0.001f;
  TRACEPICK_EXPECT_THROWS_MESSAGE(SurfaceRegion(Scene(), 8, 8, options), std::invalid_argument, "max_step");
  options = SurfaceRegionOptions{};
  options.max_radius_px = -1;
  TRACEPICK_EXPECT_THROWS_MESSAGE(SurfaceRegion(Scene(), 8, 8, options), std::invalid_argument, "max_radius_px");
}

}  // namespace
}  // namespace tracepick::perception
