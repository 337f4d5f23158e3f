#include "tracepick/perception/depth_image.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::perception {
namespace {

TEST(DepthImageTest, ConstructsFilledOrFromAMatrix) {
  const DepthImage empty(4, 3);
  EXPECT_EQ(empty.width(), 4);
  EXPECT_EQ(empty.height(), 3);
  EXPECT_EQ(empty.CountValid(), 0);

  DepthImage::Matrix m(2, 3);  // 2 rows (height) x 3 columns (width), row-major
  m << 0.5f, 0.6f, 0.0f, 0.8f, 0.9f, 1.0f;
  const DepthImage image(m);
  EXPECT_EQ(image.width(), 3);
  EXPECT_EQ(image.height(), 2);
  EXPECT_EQ(image.at(1, 0), 0.6f);  // (u, v) = (column, row)
  EXPECT_EQ(image.at(0, 1), 0.8f);
  EXPECT_EQ(image(2, 1), 1.0f);
  EXPECT_EQ(image.data().data()[3], 0.8f);  // row-major storage
  EXPECT_EQ(image.CountValid(), 5);
  EXPECT_EQ(DepthImage(5, 2, 1.5f).CountValid(), 10);
}

TEST(DepthImageTest, RejectsBadSizesAndDepths) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(DepthImage(0, 3), std::invalid_argument,
                                  "DepthImage: the size must be at least 1 x 1, got 0 x 3");
  TRACEPICK_EXPECT_THROWS_MESSAGE(DepthImage(2, 2, -1.0f), std::invalid_argument, "fill depth must be finite and >= 0, got -1");
  DepthImage::Matrix m = DepthImage::Matrix::Constant(2, 3, 1.0f);
  m(1, 2) = std::numeric_limits<float>::quiet_NaN();
  TRACEPICK_EXPECT_THROWS_MESSAGE(DepthImage{m}, std::invalid_argument,
                                  "the depth at pixel (2, 1) must be finite and >= 0 (0 = invalid), got nan");
  TRACEPICK_EXPECT_THROWS_MESSAGE(DepthImage{DepthImage::Matrix(0, 3)}, std::invalid_argument, "empty");
}

TEST(DepthImageTest, AccessorsCheckBounds) {
  DepthImage image(4, 3);
  image.set(3, 2, 0.7f);
  EXPECT_EQ(image.at(3, 2), 0.7f);
  TRACEPICK_EXPECT_THROWS_MESSAGE(image.at(4, 0), std::out_of_range, "DepthImage::at: pixel (4, 0) is outside the 4 x 3 image");
  TRACEPICK_EXPECT_THROWS_MESSAGE(image.at(0, -1), std::out_of_range, "pixel (0, -1)");
  TRACEPICK_EXPECT_THROWS_MESSAGE(image.set(0, 3, 1.0f), std::out_of_range, "DepthImage::set: pixel (0, 3)");
  TRACEPICK_EXPECT_THROWS_MESSAGE(image.set(0, 0, -0.1f), std::invalid_argument, "got -0.1");
  TRACEPICK_EXPECT_THROWS_MESSAGE(image.set(0, 0, std::numeric_limits<float>::infinity()), std::invalid_argument, "got inf");
}

TEST(DepthImageTest, IsValidMeansMeasuredAndInside) {
  DepthImage image(3, 3, 1.0f);
  image.set(1, 1, 0.0f);
  EXPECT_TRUE(image.IsValid(0, 0));
  EXPECT_FALSE(image.IsValid(1, 1));   // 0 = no measurement
  EXPECT_FALSE(image.IsValid(-1, 0));  // outside: false, not an error
  EXPECT_FALSE(image.IsValid(0, 3));
  // Garbage written through the raw access never passes as depth.
  image.mutable_data()(0, 2) = std::numeric_limits<float>::quiet_NaN();
  image.mutable_data()(2, 0) = std::numeric_limits<float>::infinity();
  image.mutable_data()(2, 2) = -1.0f;
  EXPECT_FALSE(image.IsValid(2, 0));
  EXPECT_FALSE(image.IsValid(0, 2));
  EXPECT_FALSE(image.IsValid(2, 2));
  EXPECT_EQ(image.CountValid(), 5);
}

TEST(DepthImageTest, CropCopiesTheWindow) {
  DepthImage::Matrix m(3, 4);
  m << 1, 2, 3, 4,  //
      5, 6, 7, 8,   //
      9, 10, 11, 12;
  const DepthImage crop = DepthImage(m).Crop(1, 1, 3, 2);
  EXPECT_EQ(crop.width(), 3);
  EXPECT_EQ(crop.height(), 2);
  EXPECT_EQ(crop.at(0, 0), 6.0f);
  EXPECT_EQ(crop.at(2, 1), 12.0f);
  EXPECT_EQ(DepthImage(m).Crop(0, 0, 4, 3).data(), m);
  TRACEPICK_EXPECT_THROWS_MESSAGE(DepthImage(m).Crop(2, 0, 3, 1), std::invalid_argument,
                                  "DepthImage::Crop: the window (u0, v0, width, height) = (2, 0, 3, 1) is not inside the 4 x 3 image");
  TRACEPICK_EXPECT_THROWS_MESSAGE(DepthImage(m).Crop(0, 0, 1, 0), std::invalid_argument, "not inside");
}

TEST(DepthImageTest, MedianDepthSkipsHolesAndShrugsOffOutliers) {
  DepthImage image(7, 7, 0.5f);
  // Holes around and at the centre, two flying pixels and one background pixel.
  image.set(3, 3, 0.0f);
  image.set(2, 3, 0.0f);
  image.set(3, 2, 0.0f);
  image.set(4, 4, 0.05f);
  image.set(2, 2, 3.0f);
  image.set(4, 2, 2.5f);
  image.set(3, 4, 0.52f);
  // Radius 1 disc (5 pixels): 3 holes, then {0.52, 0.5}: even count -> mean.
  EXPECT_FLOAT_EQ(image.MedianDepth(3, 3, 1), 0.51f);
  // Radius 2 (13 pixels, 10 valid): the outliers do not move it.
  EXPECT_FLOAT_EQ(image.MedianDepth(3, 3, 2), 0.5f);
  EXPECT_FLOAT_EQ(image.MedianDepth(3, 3, 0), 0.0f);  // the hole itself: no valid depth
  EXPECT_FLOAT_EQ(image.MedianDepth(4, 4, 0), 0.05f);
  // At the corner the disc is clipped to the image.
  EXPECT_FLOAT_EQ(image.MedianDepth(0, 0, 3), 0.5f);
  EXPECT_EQ(DepthImage(5, 5).MedianDepth(2, 2, 10), 0.0f);  // all invalid: 0, never NaN
  TRACEPICK_EXPECT_THROWS_MESSAGE(image.MedianDepth(7, 0, 1), std::out_of_range, "MedianDepth: pixel (7, 0) is outside");
  TRACEPICK_EXPECT_THROWS_MESSAGE(image.MedianDepth(1, 1, -1), std::invalid_argument, "the radius must be >= 0, got -1");
}

TEST(DepthImageTest, MedianDepthUsesADisc) {
  DepthImage image(5, 5, 1.0f);
  // The square's corners are outside the radius-2 disc: even 4 huge values there do not count.
  image.set(0, 0, 9.0f);
  image.set(4, 0, 9.0f);
  image.set(0, 4, 9.0f);
  image.set(4, 4, 9.0f);
  image.set(1, 0, 0.0f);
  for (int i = 0; i < 5; ++i) image.set(i, 2, 2.0f);
  // The 13-pixel disc (the hole at (1, 0) is outside it too): 5 of its 13 depths are 2.0.
  EXPECT_FLOAT_EQ(image.MedianDepth(2, 2, 2), 1.0f);
}

}  // namespace
}  // namespace tracepick::perception
