#include "tracepick/perception/labels/preprocessing.h"

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::perception {
namespace {

TEST(PreprocessingTest, CropWindowCentresOnTheRoundedPixel) {
  const CropWindow w = CropWindow::CenteredAt(100.4, 50.6, 156);
  EXPECT_EQ(w.u0, 100 - 78);
  EXPECT_EQ(w.v0, 51 - 78);
  EXPECT_EQ(w.size, 156);
  EXPECT_EQ(w.ToCrop({100, 51}), Eigen::Vector2d(78, 78));
  EXPECT_EQ(w.ToFull(w.ToCrop({3.5, -2})), Eigen::Vector2d(3.5, -2));
  const CropWindow odd = CropWindow::CenteredAt(10, 10, 5);
  EXPECT_EQ(odd.u0, 8);  // pixels 8..12, centre 10
  TRACEPICK_EXPECT_THROWS_MESSAGE(CropWindow::CenteredAt(1, 1, 0), std::invalid_argument,
                                  "size 0 >= 1");
}

TEST(PreprocessingTest, CropAtTheBorderPadsWithInvalidDepth) {
  DepthImage d(10, 8);
  for (int v = 0; v < 8; ++v)
    for (int u = 0; u < 10; ++u) d.set(u, v, 1.0f + u + 100 * v);
  const DepthImage c = CropDepth(d, CropWindow::CenteredAt(0, 0, 5));  // u0 = v0 = -2
  for (int v = 0; v < 5; ++v)
    for (int u = 0; u < 5; ++u) {
      if (u < 2 || v < 2) EXPECT_EQ(c(u, v), 0.0f) << u << ", " << v;
      else EXPECT_EQ(c(u, v), d(u - 2, v - 2));
    }
  // Bottom-right corner and a window entirely outside.
  const DepthImage br = CropDepth(d, CropWindow::CenteredAt(9, 7, 4));
  EXPECT_EQ(br(2, 2), d(9, 7));
  EXPECT_EQ(br(3, 3), 0.0f);
  EXPECT_EQ(CropDepth(d, {50, 50, 3}).CountValid(), 0);
}

TEST(PreprocessingTest, NormalizationRanges) {
  DepthImage d(4, 1);
  d.set(0, 0, 0.2f);
  d.set(1, 0, 0.7f);
  d.set(2, 0, 1.2f);
  d.set(3, 0, 2.0f);
  PreprocessConfig fixed;
  fixed.normalization = DepthNormalization::kFixedRange;
  fixed.holes = HoleFilling::kZero;
  const FloatImage f = NormalizeDepth(d, fixed);
  EXPECT_NEAR(f(0, 0), 0.0f, 1e-6);  // 0.2f is not exactly 0.2
  EXPECT_NEAR(f(0, 1), 0.5f, 1e-6);
  EXPECT_FLOAT_EQ(f(0, 2), 1.0f);
  EXPECT_FLOAT_EQ(f(0, 3), 1.0f);  // clamped
  PreprocessConfig centered;
  centered.holes = HoleFilling::kZero;  // default kCropCentered, span 0.2 m
  DepthImage e(3, 1);
  e.set(0, 0, 0.50f);
  e.set(1, 0, 0.55f);
  e.set(2, 0, 0.90f);
  const FloatImage g = NormalizeDepth(e, centered);
  EXPECT_NEAR(g(0, 1), 0.5f, 1e-6);   // the median maps to 0.5
  EXPECT_NEAR(g(0, 0), 0.25f, 1e-6);  // 5 cm nearer = -0.25
  EXPECT_FLOAT_EQ(g(0, 2), 1.0f);
  EXPECT_TRUE((g.array() >= 0.0f).all() && (g.array() <= 1.0f).all());
  TRACEPICK_EXPECT_THROWS_MESSAGE(NormalizeDepth(DepthImage(3, 3), centered), std::runtime_error,
                                  "holds no valid depth");
  PreprocessConfig bad;
  bad.near_m = 2.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(NormalizeDepth(d, bad), std::invalid_argument,
                                  "near_m = 2, far_m = 1.2");
}

TEST(PreprocessingTest, InpaintFillsHolesFromTheirSurroundings) {
  DepthImage d(32, 32, 0.5f);
  for (int v = 12; v < 16; ++v)
    for (int u = 12; u < 16; ++u) d.set(u, v, 0.0f);
  PreprocessConfig c;  // crop-centred, inpaint
  c.crop_size = 32;
  const FloatImage f = PreprocessDepth(d, {0, 0, 32}, c);
  for (int v = 0; v < 32; ++v)
    for (int u = 0; u < 32; ++u) EXPECT_NEAR(f(v, u), 0.5f, 1e-3) << u << ", " << v;
  // A step: holes take values between the two sides, never 0.
  DepthImage s(32, 32);
  for (int v = 0; v < 32; ++v)
    for (int u = 0; u < 32; ++u) s.set(u, v, u < 16 ? 0.45f : 0.55f);
  s.set(16, 16, 0.0f);
  s.set(15, 16, 0.0f);
  const FloatImage g = PreprocessDepth(s, {0, 0, 32}, c);
  EXPECT_GT(g(16, 16), 0.2f);
  EXPECT_LT(g(16, 16), 0.8f);
  // The fast neighbour fill does the same job.
  c.holes = HoleFilling::kNearest;
  const FloatImage n = PreprocessDepth(s, {0, 0, 32}, c);
  EXPECT_GT(n(16, 16), 0.2f);
  EXPECT_LT(n(16, 16), 0.8f);
  EXPECT_EQ(n(3, 3), g(3, 3));  // valid pixels untouched
  const FloatImage nb = PreprocessDepth(d, CropWindow::CenteredAt(0, 0, 32), c);
  EXPECT_NEAR(nb.minCoeff(), 0.5f, 1e-6);
  EXPECT_NEAR(nb.maxCoeff(), 0.5f, 1e-6);
  // Zero mode leaves them at 0.
  c.holes = HoleFilling::kZero;
  EXPECT_EQ(PreprocessDepth(s, {0, 0, 32}, c)(16, 16), 0.0f);
  // Out-of-image padding is filled like holes.
  c.holes = HoleFilling::kInpaint;
  const FloatImage border = PreprocessDepth(d, CropWindow::CenteredAt(0, 0, 32), c);
  EXPECT_NEAR(border(0, 0), 0.5f, 1e-3);
}

TEST(PreprocessingTest, ConfigStringRoundTrips) {
  PreprocessConfig c;
  c.crop_size = 96;
  c.normalization = DepthNormalization::kFixedRange;
  c.near_m = 0.25;
  c.far_m = 0.8125;
  c.holes = HoleFilling::kZero;
  EXPECT_EQ(PreprocessConfig::Parse(c.ToString()), c);
  c.holes = HoleFilling::kNearest;
  EXPECT_EQ(PreprocessConfig::Parse(c.ToString()), c);
  EXPECT_EQ(PreprocessConfig::Parse(PreprocessConfig().ToString()), PreprocessConfig());
  EXPECT_EQ(PreprocessConfig().ToString(),
            "crop=156 norm=crop_centered near=0.2 far=1.2 span=0.2 holes=inpaint radius=1");
  c.span_m = 0.1 + 0.2;  // not a short decimal: still exact
  EXPECT_EQ(PreprocessConfig::Parse(c.ToString()).span_m, c.span_m);
  TRACEPICK_EXPECT_THROWS_MESSAGE(PreprocessConfig::Parse("crop=12 norm=weird"),
                                  std::invalid_argument, "token 'norm=weird'");
}

}  // namespace
}  // namespace tracepick::perception
