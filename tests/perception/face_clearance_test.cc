#include "tracepick/perception/face_clearance.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::perception {
namespace {

constexpr double kTolerance = 0.0015;  // m, the planner's rim tolerance

// fx = 500 px at 0.5 m: a pixel is 1 mm everywhere on the 0.5 m plane.
CameraIntrinsics Intrinsics() { return CameraIntrinsics(80, 60, 500.0, 500.0, 39.5, 29.5); }

// The floor at 0.5 m with a 21 x 21 px plate 5 mm nearer at u, v 20-40 (a 21 mm square face).
DepthImage Plate() {
  DepthImage depth(80, 60, 0.5f);
  for (int v = 20; v <= 40; ++v) {
    for (int u = 20; u <= 40; ++u) depth.set(u, v, 0.495f);
  }
  return depth;
}

TEST(FaceClearanceTest, IsTheDistanceToTheFacesEdgeInMetres) {
  const FaceClearance face(Plate(), Intrinsics(), 30, 30, 25, kTolerance);
  ASSERT_FALSE(face.empty());
  EXPECT_EQ(face.size(), 21 * 21);
  // The middle pixel is 11 pixels from the first floor pixel, so 10.5 from the edge between.
  const double mm_per_px = 0.495 / 500.0;
  EXPECT_NEAR(face.At(30, 30), 10.5 * mm_per_px, 1e-6);
  EXPECT_NEAR(face.max(), face.At(30, 30), 1e-9);
  EXPECT_NEAR(face.At(20, 30), 0.5 * mm_per_px, 1e-6);  // an edge pixel
  EXPECT_EQ(face.At(19, 30), 0.0);                      // the floor
  EXPECT_TRUE(face.Contains(40, 40));
  EXPECT_FALSE(face.Contains(41, 40));
  EXPECT_FALSE(face.Contains(-5, 30));  // outside the window
}

TEST(FaceClearanceTest, FindsTheNarrowWindowsBesideARaisedBoss) {
  // A 5 x 5 px boss 6 mm up in the plate's middle (a shaft): the most room is on the diagonals,
  // between the boss and the plate's corners (4.5 px), less along the axes (3.5 px).
  DepthImage depth = Plate();
  for (int v = 28; v <= 32; ++v) {
    for (int u = 28; u <= 32; ++u) depth.set(u, v, 0.489f);
  }
  const FaceClearance face(depth, Intrinsics(), 22, 22, 25, kTolerance);
  EXPECT_EQ(face.size(), 21 * 21 - 25);
  EXPECT_FALSE(face.Contains(30, 30));
  const double mm = 0.495 / 500.0;
  // Along the axis, 3 px beside the boss and 7 from the edge: 2.5 px of room.
  EXPECT_NEAR(face.At(35, 30), 2.5 * mm, 1e-6);
  const auto centres = face.CentresFor(4.0 * mm, Eigen::Vector2d(30, 30), 20.0);
  ASSERT_FALSE(centres.empty());
  double previous = 1.0;
  for (const Eigen::Vector2i& c : centres) {
    const double room = face.At(c.x(), c.y());
    EXPECT_GE(room, 4.0 * mm);
    EXPECT_LE(room, previous);  // the roomiest first
    previous = room;
    // Only beside the diagonals: off both of the boss's axis bands.
    EXPECT_TRUE(std::abs(c.x() - 30) > 2 && std::abs(c.y() - 30) > 2) << c.transpose();
  }
  // Nothing farther than asked, and nothing where no disc that size fits.
  for (const Eigen::Vector2i& c : face.CentresFor(3.5 * mm, Eigen::Vector2d(22, 22), 3.0)) {
    EXPECT_LE((c.cast<double>() - Eigen::Vector2d(22, 22)).norm(), 3.0);
  }
  EXPECT_TRUE(face.CentresFor(face.max() + 1e-4, Eigen::Vector2d(30, 30), 50.0).empty());
}

TEST(FaceClearanceTest, AStepTheCameraSmearsIsOffTheFace) {
  // A boss 5.5 mm up, seen through a ring of pixels halfway up (2.8 and 2.7 mm steps: within the
  // flood fill's 3 mm): the region runs up onto the boss, the plane test takes it off.
  DepthImage depth = Plate();
  for (int v = 27; v <= 33; ++v) {
    for (int u = 27; u <= 33; ++u) depth.set(u, v, 0.4922f);
  }
  for (int v = 28; v <= 32; ++v) {
    for (int u = 28; u <= 32; ++u) depth.set(u, v, 0.4895f);
  }
  const FaceClearance smeared(depth, Intrinsics(), 22, 22, 25, 0.0);
  EXPECT_TRUE(smeared.Contains(30, 30));
  const FaceClearance face(depth, Intrinsics(), 22, 22, 25, kTolerance);
  EXPECT_FALSE(face.Contains(30, 30));
  EXPECT_FALSE(face.Contains(27, 27));
  EXPECT_TRUE(face.Contains(26, 26));
  EXPECT_EQ(face.size(), 21 * 21 - 49);
  EXPECT_LT(face.max(), smeared.max());
}

TEST(FaceClearanceTest, TheWindowAndHolesBoundTheFace) {
  // The floor is wide, but the window of 5 px round the seed ends it: 5.5 px of room at the seed.
  const DepthImage depth = Plate();
  const FaceClearance floor(depth, Intrinsics(), 8, 8, 5, kTolerance);
  EXPECT_NEAR(floor.At(8, 8), 5.5 * 0.5 / 500.0, 1e-6);
  // A hole in the plate (the sensor's dropout) is off the face like an edge.
  DepthImage holed = depth;
  holed.set(30, 30, 0.0f);
  const FaceClearance face(holed, Intrinsics(), 22, 22, 25, kTolerance);
  EXPECT_NEAR(face.At(31, 30), 0.5 * 0.495 / 500.0, 1e-6);
  // An invalid seed gives an empty face.
  const FaceClearance none(holed, Intrinsics(), 30, 30, 25, kTolerance);
  EXPECT_TRUE(none.empty());
  EXPECT_EQ(none.At(30, 30), 0.0);
  EXPECT_TRUE(none.CentresFor(0.0, Eigen::Vector2d(30, 30), 10.0).empty());
}

TEST(FaceClearanceTest, RejectsAMismatchedImageAndANegativeWindow) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(FaceClearance(DepthImage(40, 30, 0.5f), Intrinsics(), 5, 5, 5, kTolerance), std::invalid_argument,
                     "the depth image is 40x30, the intrinsics 80x60");
  TRACEPICK_EXPECT_THROWS_MESSAGE(FaceClearance(Plate(), Intrinsics(), 5, 5, -1, kTolerance), std::invalid_argument,
                                  "window_radius_px");
  TRACEPICK_EXPECT_THROWS_MESSAGE(FaceClearance(Plate(), Intrinsics(), 5, 5, 5, -0.001), std::invalid_argument,
                                  "plane_tolerance");
}

}  // namespace
}  // namespace tracepick::perception
