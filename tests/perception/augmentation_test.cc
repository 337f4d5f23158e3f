#include "tracepick/perception/labels/augmentation.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tracepick/perception/dataset/fcn_metrics.h"
#include "tracepick/perception/labels/label_maps.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::perception {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kS = 48;

FcnSample SuctionSample() {
  FcnSample s;
  s.name = "suction";
  s.input = FloatImage(kS, kS);
  for (int v = 0; v < kS; ++v)
    for (int u = 0; u < kS; ++u) s.input(v, u) = static_cast<float>(u + 2 * v) / (3.0f * kS);
  s.suction_discs = {Eigen::Vector3d(30, 12, 4)};
  s.targets = {RenderSuctionLabel(kS, kS, s.suction_discs)};
  return s;
}

FcnSample GraspSample(double theta) {
  FcnSample s;
  s.name = "grasp";
  s.input = FloatImage(kS, kS);
  for (int v = 0; v < kS; ++v)
    for (int u = 0; u < kS; ++u) s.input(v, u) = static_cast<float>((u * 7 + v * 3) % 11) / 10.0f;
  const Eigen::Vector2d c(28, 20), d(std::cos(theta), std::sin(theta));
  s.grasps = {GraspRectangle::FromContactPoints(c - 8 * d, c + 8 * d, 6)};
  GraspLabelConfig config;
  config.max_width_px = 32;
  auto m = RenderGraspLabels(kS, kS, s.grasps, config);
  s.targets = {m.quality, m.sin2, m.cos2, m.width};
  return s;
}

double DecodedAngleAtBest(const FcnSample& s) {
  const BestPixel b = FindBestPixel(s.targets[0]);
  const int u = static_cast<int>(b.uv.x()), v = static_cast<int>(b.uv.y());
  return DecodeGraspAngle(s.targets[1](v, u), s.targets[2](v, u));
}

TEST(AugmentationTest, FlippingTwiceIsIdentity) {
  for (const FcnSample& s : {SuctionSample(), GraspSample(0.4), GraspSample(-kPi / 2)}) {
    const FcnSample once = FlipVertical(s);
    EXPECT_NE(once.input, s.input);
    const FcnSample twice = FlipVertical(once);
    EXPECT_EQ(twice.input, s.input);
    ASSERT_EQ(twice.targets.size(), s.targets.size());
    for (size_t i = 0; i < s.targets.size(); ++i) EXPECT_EQ(twice.targets[i], s.targets[i]) << i;
    for (size_t i = 0; i < s.suction_discs.size(); ++i) {
      EXPECT_TRUE(twice.suction_discs[i].isApprox(s.suction_discs[i], 1e-12));
    }
    for (size_t i = 0; i < s.grasps.size(); ++i) {
      EXPECT_TRUE(twice.grasps[i].center.isApprox(s.grasps[i].center, 1e-12));
      EXPECT_DOUBLE_EQ(twice.grasps[i].theta, s.grasps[i].theta);
    }
    const FcnSample h = FlipHorizontal(FlipHorizontal(s));
    EXPECT_EQ(h.input, s.input);
  }
}

TEST(AugmentationTest, FlipNegatesTheGraspAngleWithWrap) {
  for (double theta : {0.4, -1.2, 0.0, -kPi / 2, kPi / 4}) {
    const FcnSample f = FlipVertical(GraspSample(theta));
    const double expected = WrapGraspAngle(-WrapGraspAngle(theta));
    EXPECT_NEAR(f.grasps[0].theta, expected, 1e-12) << theta;
    // The label images say the same.
    EXPECT_NEAR(DecodedAngleAtBest(f), expected, 1e-5) << theta;
    // v -> S - 1 - v.
    EXPECT_NEAR(f.grasps[0].center.y(), kS - 1 - 20.0, 1e-12);
    const FcnSample h = FlipHorizontal(GraspSample(theta));
    EXPECT_NEAR(h.grasps[0].theta, expected, 1e-12) << theta;
    EXPECT_NEAR(h.grasps[0].center.x(), kS - 1 - 28.0, 1e-12);
  }
  // The flipped label images equal labels rendered from the flipped geometry.
  const FcnSample f = FlipVertical(GraspSample(0.4));
  GraspLabelConfig config;
  config.max_width_px = 32;
  const auto m = RenderGraspLabels(kS, kS, f.grasps, config);
  EXPECT_LE((m.sin2 - f.targets[1]).cwiseAbs().maxCoeff(), 1e-6f);
}

TEST(AugmentationTest, QuarterTurnMapsTheDiscCentre) {
  const FcnSample s = SuctionSample();  // disc at (30, 12), c = (23.5, 23.5)
  const FcnSample r = Rotate(s, kPi / 2);
  // +90 deg turns +u towards +v: (u, v) -> (c + (c_v - v), c + (u - c_u)) = (35, 30).
  EXPECT_NEAR(r.suction_discs[0].x(), 35.0, 1e-9);
  EXPECT_NEAR(r.suction_discs[0].y(), 30.0, 1e-9);
  EXPECT_EQ(r.targets[0](30, 35), 1.0f);
  EXPECT_EQ(r.targets[0](12, 30), 0.0f);
  // Exact pixel permutation: the rotated label equals the label rendered at the new centre.
  EXPECT_EQ(r.targets[0], RenderSuctionLabel(kS, kS, r.suction_discs));
  EXPECT_EQ(r.input(30, 35), s.input(12, 30));
  // Four quarter turns are the identity.
  FcnSample k = s;
  for (int i = 0; i < 4; ++i) k = Rotate(k, kPi / 2);
  EXPECT_EQ(k.input, s.input);
  EXPECT_EQ(k.targets[0], s.targets[0]);
}

TEST(AugmentationTest, RotationAddsToTheGraspAngle) {
  const FcnSample s = GraspSample(0.3);
  const FcnSample r = Rotate(s, 0.5);
  EXPECT_NEAR(r.grasps[0].theta, 0.8, 1e-12);
  EXPECT_NEAR(DecodedAngleAtBest(r), 0.8, 1e-5);
  const FcnSample w = Rotate(s, 1.5);  // 1.8 wraps to 1.8 - pi
  EXPECT_NEAR(w.grasps[0].theta, 1.8 - kPi, 1e-12);
  EXPECT_NEAR(DecodedAngleAtBest(w), 1.8 - kPi, 1e-5);
  // The quality region follows the centre (its centroid, to nearest-neighbour accuracy).
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int n = 0;
  for (int v = 0; v < kS; ++v)
    for (int u = 0; u < kS; ++u)
      if (r.targets[0](v, u) > 0.5f) {
        sum += Eigen::Vector2d(u, v);
        ++n;
      }
  ASSERT_GT(n, 0);
  EXPECT_LT((sum / n - r.grasps[0].center).norm(), 1.0);
}

TEST(AugmentationTest, ZoomScalesAboutTheCentre) {
  const FcnSample s = SuctionSample();
  const FcnSample z = Zoom(s, 1.5);
  EXPECT_NEAR(z.suction_discs[0].x(), 23.5 + 1.5 * (30 - 23.5), 1e-12);
  EXPECT_NEAR(z.suction_discs[0].z(), 6.0, 1e-12);
  const FcnSample g = Zoom(GraspSample(0.2), 1.25);
  EXPECT_NEAR(g.grasps[0].width, 20.0, 1e-9);
  EXPECT_NEAR(g.grasps[0].theta, 0.2, 1e-12);
  EXPECT_FLOAT_EQ(g.targets[3].maxCoeff(), 0.625f);  // 16 / 32 * 1.25
  TRACEPICK_EXPECT_THROWS_MESSAGE(Zoom(s, 0.0), std::invalid_argument, "factor 0");
}

TEST(AugmentationTest, SeededAugmenterIsReproducible) {
  AugmentationConfig config;
  config.max_rotation_rad = kPi;
  config.min_zoom = 0.8;
  config.max_zoom = 1.2;
  config.depth_noise_sigma = 0.01;
  const std::vector<FcnSample> samples = {SuctionSample(), GraspSample(0.1)};
  Augmenter a(config, 42), b(config, 42), c(config, 43);
  const auto ea = a.Expand(samples, 2), eb = b.Expand(samples, 2), ec = c.Expand(samples, 2);
  ASSERT_EQ(ea.size(), 6u);
  EXPECT_EQ(ea[0].input, samples[0].input);  // originals first
  for (size_t i = 0; i < ea.size(); ++i) {
    EXPECT_EQ(ea[i].input, eb[i].input) << i;
    for (size_t k = 0; k < ea[i].targets.size(); ++k) EXPECT_EQ(ea[i].targets[k], eb[i].targets[k]);
  }
  EXPECT_NE(ea[2].input, ec[2].input);
  EXPECT_TRUE((ea[2].input.array() >= 0.0f).all() && (ea[2].input.array() <= 1.0f).all());
  config.min_zoom = 2.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(Augmenter(config, 1), std::invalid_argument,
                                  "min_zoom = 2, max_zoom = 1.2");
}

TEST(AugmentationTest, RejectsMismatchedSamples) {
  FcnSample s = SuctionSample();
  s.targets[0] = FloatImage::Zero(10, 10);
  TRACEPICK_EXPECT_THROWS_MESSAGE(FlipVertical(s), std::invalid_argument,
                                  "sample 'suction': target 0 is 10 x 10, input is 48 x 48");
  s.targets = {FloatImage::Zero(kS, kS), FloatImage::Zero(kS, kS)};
  TRACEPICK_EXPECT_THROWS_MESSAGE(Rotate(s, 1.0), std::invalid_argument, "has 2 targets");
}

}  // namespace
}  // namespace tracepick::perception
