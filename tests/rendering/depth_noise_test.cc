#include "tracepick/plants/rendering/depth_noise.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::rendering {
namespace {

using perception::CameraIntrinsics;
using perception::DepthImage;

const CameraIntrinsics kK = CameraIntrinsics::RealSenseD435iDepth640x480();

// Only the Gaussian part: no edges (flat image), no minimum range.
DepthNoiseParams GaussianOnly() {
  DepthNoiseParams p;
  p.min_range = 0.0;
  p.edge_jump = 0.0;
  return p;
}

TEST(DepthNoiseTest, StdMatchesStereoFormula) {
  for (const double z : {0.5, 1.0, 2.0}) {
    DepthImage depth(640, 480, static_cast<float>(z));
    RandomGenerator rng(7);
    const DepthNoiseParams p = GaussianOnly();
    ApplyDepthNoise(p, kK, &rng, &depth);
    double sum = 0.0, sum2 = 0.0;
    const int n = depth.CountValid();
    ASSERT_EQ(n, 640 * 480);
    for (int v = 0; v < 480; ++v) {
      for (int u = 0; u < 640; ++u) {
        const double e = depth(u, v) - z;
        sum += e;
        sum2 += e * e;
      }
    }
    const double mean = sum / n;
    const double std = std::sqrt(sum2 / n - mean * mean);
    const double sigma = p.subpixel * z * z / (kK.fx() * p.baseline);
    EXPECT_NEAR(std, sigma, 0.1 * sigma) << "z = " << z;
    EXPECT_NEAR(mean, 0.0, 5.0 * sigma / std::sqrt(n)) << "z = " << z;  // unbiased
  }
  // The D435 figure of the reference: ~0.9 mm at 0.5 m for f = 424 px.
  EXPECT_NEAR(0.08 * 0.25 / (424 * 0.05), 0.00094, 0.00001);
}

TEST(DepthNoiseTest, SameSeedSameImageOtherSeedOther) {
  DepthImage a(64, 48, 0.7f), b(64, 48, 0.7f), c(64, 48, 0.7f);
  RandomGenerator ra(3), rb(3), rc(4);
  ApplyDepthNoise({}, kK.Resize(64, 48), &ra, &a);
  ApplyDepthNoise({}, kK.Resize(64, 48), &rb, &b);
  ApplyDepthNoise({}, kK.Resize(64, 48), &rc, &c);
  EXPECT_TRUE(a.data() == b.data());
  EXPECT_FALSE(a.data() == c.data());
  EXPECT_TRUE(ra == rb);
}

TEST(DepthNoiseTest, DisabledLeavesImageAndGeneratorUntouched) {
  DepthImage depth(64, 48, 0.7f);
  depth.set(3, 4, 0.1f);
  depth.set(5, 4, 0.0f);
  const DepthImage before = depth;
  RandomGenerator rng(9);
  const RandomGenerator rng_before = rng;
  DepthNoiseParams p;
  p.enabled = false;
  ApplyDepthNoise(p, kK.Resize(64, 48), &rng, &depth);
  EXPECT_TRUE(depth.data() == before.data());
  EXPECT_TRUE(rng == rng_before);
}

TEST(DepthNoiseTest, DepthEdgesAreInvalidatedOnBothSides) {
  // Left half a box top at 0.5 m, right half the bin floor at 0.8 m; a hole stays a hole.
  DepthImage depth(40, 10, 0.8f);
  for (int v = 0; v < 10; ++v) {
    for (int u = 0; u < 20; ++u) depth.set(u, v, 0.5f);
  }
  for (int u = 30; u < 40; ++u) depth.set(u, 5, 0.0f);
  const CameraIntrinsics K = kK.Resize(40, 10);
  for (const int width : {0, 1, 2}) {
    DepthImage noisy = depth;
    RandomGenerator rng(1);
    DepthNoiseParams p;
    p.edge_width = width;
    ApplyDepthNoise(p, K, &rng, &noisy);
    for (int v = 0; v < 10; ++v) {
      for (int u = 0; u < 40; ++u) {
        // Columns 19 | 20 hold the jump; the band is 2 + 2 width columns wide.
        const bool edge = u >= 19 - width && u <= 20 + width;
        // The hole row's neighbours: 0 is no jump, so they survive.
        const bool hole = v == 5 && u >= 30;
        EXPECT_EQ(noisy.IsValid(u, v), !edge && !hole) << "width " << width << " pixel " << u << ", " << v;
      }
    }
  }
  // A jump below edge_jump is no edge.
  DepthImage gentle(40, 10, 0.8f);
  for (int u = 0; u < 20; ++u) {
    for (int v = 0; v < 10; ++v) gentle.set(u, v, 0.79f);
  }
  RandomGenerator rng(1);
  ApplyDepthNoise({}, K, &rng, &gentle);
  EXPECT_EQ(gentle.CountValid(), 400);
}

TEST(DepthNoiseTest, ThinFeaturesVanish) {
  // A 2 px wide rod 0.3 m above the floor: both its columns are edge pixels.
  DepthImage depth(40, 10, 0.8f);
  for (int v = 0; v < 10; ++v) {
    depth.set(10, v, 0.5f);
    depth.set(11, v, 0.5f);
  }
  RandomGenerator rng(2);
  DepthNoiseParams p;
  p.edge_width = 0;
  ApplyDepthNoise(p, kK.Resize(40, 10), &rng, &depth);
  for (int v = 0; v < 10; ++v) {
    EXPECT_FALSE(depth.IsValid(10, v));
    EXPECT_FALSE(depth.IsValid(11, v));
  }
}

TEST(DepthNoiseTest, MinimumRangeDropoutAndQuantisation) {
  DepthImage depth(100, 100, 0.6f);
  for (int u = 0; u < 100; ++u) depth.set(u, 0, 0.2f);  // too near for the D435
  DepthNoiseParams p;
  p.edge_jump = 0.0;
  p.dropout = 0.25;
  p.depth_unit = 0.001;
  RandomGenerator rng(5);
  const CameraIntrinsics K = kK.Resize(100, 100);
  ApplyDepthNoise(p, K, &rng, &depth);
  const double sigma = p.subpixel * 0.36 / (K.fx() * p.baseline);
  int valid = 0;
  for (int u = 0; u < 100; ++u) EXPECT_FALSE(depth.IsValid(u, 0));
  for (int v = 1; v < 100; ++v) {
    for (int u = 0; u < 100; ++u) {
      if (!depth.IsValid(u, v)) continue;
      ++valid;
      const double mm = depth(u, v) * 1000.0;
      EXPECT_NEAR(mm, std::round(mm), 1e-3) << "quantised to 1 mm";
      EXPECT_NEAR(depth(u, v), 0.6, 6.0 * sigma + 0.0005);
    }
  }
  // 9900 candidates, a quarter dropped: 7425 +- ~43 (1 sigma).
  EXPECT_NEAR(valid, 7425, 250);
}

TEST(DepthNoiseTest, NoisyDepthNeverNegativeOrNan) {
  // An absurd subpixel error makes some samples fall below zero: they read 0, not a negative depth.
  DepthImage depth(64, 48, 2.0f);
  DepthNoiseParams p = GaussianOnly();
  p.subpixel = 50.0;
  RandomGenerator rng(11);
  ApplyDepthNoise(p, kK.Resize(64, 48), &rng, &depth);
  int zeros = 0;
  for (int v = 0; v < 48; ++v) {
    for (int u = 0; u < 64; ++u) {
      ASSERT_TRUE(depth(u, v) >= 0.0f && std::isfinite(depth(u, v)));
      zeros += depth(u, v) == 0.0f;
    }
  }
  EXPECT_GT(zeros, 0);
}

TEST(DepthNoiseTest, BadInputGivesClearErrors) {
  DepthImage depth(64, 48, 1.0f);
  RandomGenerator rng;
  const CameraIntrinsics K = kK.Resize(64, 48);
  DepthNoiseParams p;
  p.baseline = 0.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(ApplyDepthNoise(p, K, &rng, &depth), std::invalid_argument,
                                  "DepthNoiseParams.baseline = 0");
  p = {};
  p.subpixel = -1.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(ApplyDepthNoise(p, K, &rng, &depth), std::invalid_argument, "subpixel");
  p = {};
  p.dropout = 1.5;
  TRACEPICK_EXPECT_THROWS_MESSAGE(ApplyDepthNoise(p, K, &rng, &depth), std::invalid_argument, "dropout");
  p = {};
  p.edge_width = -1;
  TRACEPICK_EXPECT_THROWS_MESSAGE(ApplyDepthNoise(p, K, &rng, &depth), std::invalid_argument, "edge_width");
  p = {};
  p.min_range = std::nan("");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ApplyDepthNoise(p, K, &rng, &depth), std::invalid_argument, "min_range");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ApplyDepthNoise({}, kK, &rng, &depth), std::invalid_argument,
                                  "depth image is 64x48 but the intrinsics are 640x480");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ApplyDepthNoise({}, K, nullptr, &depth), std::invalid_argument, "rng is null");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ApplyDepthNoise({}, K, &rng, nullptr), std::invalid_argument, "depth is null");
}

}  // namespace
}  // namespace tracepick::rendering
