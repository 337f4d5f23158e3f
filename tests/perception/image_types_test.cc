#include <gtest/gtest.h>

#include "tracepick/perception/color_image.h"
#include "tracepick/perception/label_image.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::perception {
namespace {

TEST(ColorImageTest, StoresInterleavedRgbRowMajor) {
  ColorImage image(4, 3, Rgb{1, 2, 3});
  EXPECT_EQ(image.at(3, 2), (Rgb{1, 2, 3}));
  image.set(2, 1, Rgb{10, 20, 30});
  EXPECT_EQ(image(2, 1), (Rgb{10, 20, 30}));
  // Pixel (2, 1) is element 1 * 4 + 2 = 6: bytes 18, 19, 20.
  EXPECT_EQ(image.data()[18], 10);
  EXPECT_EQ(image.data()[20], 30);
  EXPECT_EQ(image.data().size(), 36u);
}

TEST(ColorImageTest, RejectsEmptySizeAndPixelsOutside) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(ColorImage(0, 3), std::invalid_argument, "0 x 3");
  ColorImage image(4, 3);
  TRACEPICK_EXPECT_THROWS_MESSAGE(image.at(4, 0), std::out_of_range, "(4, 0)");
  TRACEPICK_EXPECT_THROWS_MESSAGE(image.set(0, -1, Rgb{}), std::out_of_range, "(0, -1)");
}

TEST(LabelImageTest, CountsLabelsAndChecksBounds) {
  LabelImage labels(5, 4);
  EXPECT_EQ(labels.Count(LabelImage::kNone), 20);
  labels.set(1, 2, 7);
  labels.set(4, 3, 7);
  labels.set(0, 0, -1);
  EXPECT_EQ(labels.Count(7), 2);
  EXPECT_EQ(labels.at(1, 2), 7);
  EXPECT_EQ(labels(0, 0), -1);
  TRACEPICK_EXPECT_THROWS_MESSAGE(labels.at(5, 0), std::out_of_range, "(5, 0)");
  TRACEPICK_EXPECT_THROWS_MESSAGE(LabelImage(3, 0), std::invalid_argument, "3 x 0");
}

}  // namespace
}  // namespace tracepick::perception
