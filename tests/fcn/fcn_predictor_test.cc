// GG-CNN post-processing and the predictor, on known maps (fake networks: no torch).
#include "tracepick/perception/fcn/fcn_predictor.h"

#include <cmath>
#include <thread>

#include <gtest/gtest.h>

#include "tracepick/perception/fcn/fcn_postprocessing.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "fake_network.h"

namespace tracepick::perception {
namespace {

using testing::Bump;
using testing::FakeNetwork;

constexpr int kCrop = 32;

FcnPredictorConfig SmallConfig() {
  FcnPredictorConfig config;
  config.preprocess.crop_size = kCrop;
  config.peak_min_distance_px = 4;
  return config;
}

// Quality bump at crop pixel (cu, cv); grasp angle theta everywhere; width w / 150.
std::shared_ptr<FakeNetwork> GraspNet(double cu, double cv, double theta, float width) {
  return std::make_shared<FakeNetwork>(4, [=](const FloatImage& x) {
    const int s = static_cast<int>(x.rows());
    return std::vector<FloatImage>{Bump(s, cu, cv), FloatImage::Constant(s, s, static_cast<float>(std::sin(2 * theta))),
                                   FloatImage::Constant(s, s, static_cast<float>(std::cos(2 * theta))),
                                   FloatImage::Constant(s, s, width)};
  });
}
std::shared_ptr<FakeNetwork> SuctionNet(double cu, double cv) {
  return std::make_shared<FakeNetwork>(1, [=](const FloatImage& x) {
    return std::vector<FloatImage>{Bump(static_cast<int>(x.rows()), cu, cv)};
  });
}

TEST(FcnPostprocessingTest, GaussianSmoothKeepsMassAndMovesNoPeak) {
  const FloatImage map = Bump(31, 15, 15, 1.0);
  const FloatImage smooth = GaussianSmooth(map, 2.0);
  EXPECT_NEAR(smooth.sum(), map.sum(), 1e-3 * map.sum());
  Eigen::Index v, u;
  smooth.maxCoeff(&v, &u);
  EXPECT_EQ(u, 15);
  EXPECT_EQ(v, 15);
  EXPECT_LT(smooth.maxCoeff(), map.maxCoeff());
  EXPECT_EQ(GaussianSmooth(map, 0.0), map);
  TRACEPICK_EXPECT_THROWS_MESSAGE(GaussianSmooth(map, -1.0), std::invalid_argument, "sigma");
}

TEST(FcnPostprocessingTest, LocalMaximaBestFirstWithMinimumDistance) {
  FloatImage map = Bump(40, 10, 12, 2.0, 0.6f) + Bump(40, 30, 25, 2.0, 0.9f) + Bump(40, 31, 27, 2.0, 0.1f);
  map(0, 39) = 0.3f;  // a border pixel can be a peak
  const auto peaks = FindLocalMaxima(map, 5, 0.2f, 10);
  ASSERT_EQ(peaks.size(), 3u);
  EXPECT_EQ(peaks[0].u, 30);
  EXPECT_EQ(peaks[0].v, 25);
  EXPECT_EQ(peaks[1].u, 10);
  EXPECT_EQ(peaks[1].v, 12);
  EXPECT_EQ(peaks[2].u, 39);
  EXPECT_EQ(peaks[2].v, 0);
  EXPECT_EQ(FindLocalMaxima(map, 5, 0.2f, 1).size(), 1u);
  EXPECT_EQ(FindLocalMaxima(map, 5, 1.5f, 10).size(), 0u);
  // A plateau: its first pixel in row-major order comes first, the others are >= d away.
  const auto flat = FindLocalMaxima(FloatImage::Constant(8, 8, 0.5f), 3, 0.0f, 0);
  ASSERT_EQ(flat.size(), 9u);  // a 3 x 3 grid: u, v in {0, 3, 6}
  EXPECT_EQ(flat[0].u, 0);
  EXPECT_EQ(flat[0].v, 0);
  EXPECT_EQ(flat[1].u, 3);
  EXPECT_EQ(flat[1].v, 0);
  FloatImage bad = map;
  bad(4, 7) = INFINITY;
  TRACEPICK_EXPECT_THROWS_MESSAGE(FindLocalMaxima(bad, 5, 0.0f, 1), std::invalid_argument, "pixel (7, 4)");
}

TEST(FcnPredictorTest, KnownMapsGiveKnownBestPixelAngleAndWidth) {
  const FcnPredictor predictor(SuctionNet(20, 9), GraspNet(7, 25, 0.6, 0.4f), SmallConfig());
  const CropWindow window{100, 50, kCrop};
  const FcnPrediction p = predictor.PredictCrop(FloatImage::Constant(kCrop, kCrop, 0.5f), window);
  ASSERT_TRUE(p.ok());
  ASSERT_TRUE(p.suction.found);
  EXPECT_DOUBLE_EQ(p.suction.u, 120.0);
  EXPECT_DOUBLE_EQ(p.suction.v, 59.0);
  ASSERT_TRUE(p.grasp.found);
  EXPECT_DOUBLE_EQ(p.grasp.u, 107.0);
  EXPECT_DOUBLE_EQ(p.grasp.v, 75.0);
  EXPECT_NEAR(p.grasp.theta, 0.6, 1e-5);
  EXPECT_NEAR(p.grasp.width_px, 60.0, 1e-3);
  EXPECT_EQ(p.maps.suction_quality.rows(), kCrop);
  EXPECT_EQ(p.maps.window.u0, 100);
  EXPECT_EQ(p.top_k.suction.front().u, p.suction.u);
}

TEST(FcnPredictorTest, AngleNearNinetyDegreesWrapsIntoTheGraspRange) {
  const FcnPredictorConfig config = SmallConfig();
  for (double theta : {-1.5, 1.5, -M_PI / 2}) {
    const FcnPredictor predictor(nullptr, GraspNet(16, 16, theta, 0.2f), config);
    const FcnPrediction p = predictor.PredictCrop(FloatImage::Constant(kCrop, kCrop, 0.5f), {0, 0, kCrop});
    double expected = theta >= M_PI / 2 ? theta - M_PI : theta;
    EXPECT_NEAR(std::remainder(p.grasp.theta - expected, M_PI), 0.0, 1e-5) << theta;
    EXPECT_GE(p.grasp.theta, -M_PI / 2);
    EXPECT_LT(p.grasp.theta, M_PI / 2);
    EXPECT_FALSE(p.suction.found);
  }
}

TEST(FcnPredictorTest, TopKHoldsSeparatePeaksBestFirst) {
  auto net = std::make_shared<FakeNetwork>(1, [](const FloatImage& x) {
    const int s = static_cast<int>(x.rows());
    return std::vector<FloatImage>{Bump(s, 5, 5, 1.0, 0.5f) + Bump(s, 25, 20, 1.0, 0.9f) + Bump(s, 10, 28, 1.0, 0.7f)};
  });
  FcnPredictorConfig config = SmallConfig();
  config.quality_sigma_px = 0.0;
  config.top_k = 2;
  const FcnPredictor predictor(net, nullptr, config);
  const FcnPrediction p = predictor.PredictCrop(FloatImage::Constant(kCrop, kCrop, 0.5f), {0, 0, kCrop});
  ASSERT_EQ(p.top_k.suction.size(), 2u);
  EXPECT_DOUBLE_EQ(p.top_k.suction[0].u, 25.0);
  EXPECT_DOUBLE_EQ(p.top_k.suction[1].u, 10.0);
  EXPECT_NEAR(p.top_k.suction[1].quality, 0.7, 1e-5);
}

// A depth image with a ROI near the top-right corner: the crop reaches outside the image, the
// candidates still come out in full-image pixels.
TEST(FcnPredictorTest, FullImageCoordinatesFromACropOverTheBorder) {
  const FcnPredictor predictor(SuctionNet(10, 14), GraspNet(3, 20, 0.0, 0.1f), SmallConfig());
  const DepthImage depth(64, 48, 0.5f);
  const FcnPrediction p = predictor.Predict(depth, Eigen::Vector2d(60.2, 4.7));
  ASSERT_TRUE(p.ok()) << p.message;
  // CropWindow::CenteredAt(60, 5, 32): u0 = 44, v0 = -11.
  EXPECT_EQ(p.maps.window.u0, 44);
  EXPECT_EQ(p.maps.window.v0, -11);
  EXPECT_DOUBLE_EQ(p.suction.u, 54.0);
  EXPECT_DOUBLE_EQ(p.suction.v, 3.0);
  EXPECT_DOUBLE_EQ(p.grasp.u, 47.0);
  EXPECT_DOUBLE_EQ(p.grasp.v, 9.0);
}

TEST(FcnPredictorTest, DataFailuresAreAStatusMisuseThrows) {
  const FcnPredictor predictor(SuctionNet(10, 10), nullptr, SmallConfig());
  const DepthImage depth(64, 48, 0.5f);
  const FcnPrediction outside = predictor.Predict(depth, Eigen::Vector2d(64.6, 10));
  EXPECT_EQ(outside.status, FcnPredictionStatus::kRoiOutsideImage);
  EXPECT_FALSE(outside.suction.found);
  EXPECT_NE(outside.message.find("outside the 64 x 48 image"), std::string::npos) << outside.message;
  const FcnPrediction holes = predictor.Predict(DepthImage(64, 48, 0.0f), Eigen::Vector2d(30, 20));
  EXPECT_EQ(holes.status, FcnPredictionStatus::kNoValidDepth);
  EXPECT_FALSE(holes.suction.found);
  TRACEPICK_EXPECT_THROWS_MESSAGE(predictor.Predict(depth, Eigen::Vector2d(NAN, 1)), std::invalid_argument,
                                  "not finite");
  TRACEPICK_EXPECT_THROWS_MESSAGE(predictor.PredictCrop(FloatImage::Zero(40, 40), {0, 0, 40}), std::invalid_argument,
                                  "input crop is 40 x 40 px, the models expect 32 x 32");
  FloatImage nan = FloatImage::Constant(kCrop, kCrop, 0.5f);
  nan(2, 3) = NAN;
  TRACEPICK_EXPECT_THROWS_MESSAGE(predictor.PredictCrop(nan, {0, 0, kCrop}), std::invalid_argument, "pixel (3, 2)");
  TRACEPICK_EXPECT_THROWS_MESSAGE(FcnPredictor(nullptr, nullptr), std::invalid_argument, "neither");
  TRACEPICK_EXPECT_THROWS_MESSAGE(FcnPredictor(GraspNet(1, 1, 0, 0), nullptr), std::invalid_argument,
                                  "4 output channels, expected 1");
  FcnPredictorConfig bad = SmallConfig();
  bad.top_k = 0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(FcnPredictor(SuctionNet(1, 1), nullptr, bad), std::invalid_argument, "top_k");
  TRACEPICK_EXPECT_THROWS_MESSAGE(FcnPredictor::FromFiles("/nonexistent/suction.pt", ""), std::runtime_error,
                                  "/nonexistent/suction.pt");
}

TEST(FcnPredictorTest, ConcurrentPredictionsShareOnePredictor) {
  const FcnPredictor predictor(SuctionNet(12, 18), GraspNet(20, 8, 0.3, 0.2f), SmallConfig());
  const DepthImage depth(64, 48, 0.5f);
  const FcnPrediction reference = predictor.Predict(depth, Eigen::Vector2d(30, 25));
  std::vector<FcnPrediction> results(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] { results[t] = predictor.Predict(depth, Eigen::Vector2d(30, 25)); });
  }
  for (auto& thread : threads) thread.join();
  for (const FcnPrediction& r : results) {
    EXPECT_EQ(r.suction.u, reference.suction.u);
    EXPECT_EQ(r.grasp.theta, reference.grasp.theta);
  }
}

}  // namespace
}  // namespace tracepick::perception
