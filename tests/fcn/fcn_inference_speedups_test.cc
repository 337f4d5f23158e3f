// The two ways to run the FCN faster (README "Performance"): bfloat16 inference
// (FcnModel::SetInferencePrecision) and both networks at once (NetworkPairRunner).
#include <filesystem>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

#include "tracepick/perception/fcn/fcn_model.h"
#include "tracepick/perception/fcn/fcn_model_file.h"
#include "tracepick/perception/fcn/fcn_precision.h"
#include "tracepick/perception/fcn/fcn_predictor.h"
#include "tracepick/perception/fcn/network_pair_runner.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "fcn_test_images.h"
#include "fake_network.h"

namespace tracepick::perception {
namespace {

namespace fs = std::filesystem;

using testing::MaxAbsDifference;
using testing::Ramp;

float Range(const std::vector<FloatImage>& maps) {
  float range = 0.0f;
  for (const FloatImage& m : maps) range = std::max(range, m.maxCoeff() - m.minCoeff());
  return range;
}

TEST(FcnPrecisionTest, NamesRoundTripAndUnknownTextIsNamed) {
  for (FcnPrecision p : {FcnPrecision::kFloat32, FcnPrecision::kBFloat16, FcnPrecision::kAuto}) {
    EXPECT_EQ(ParseFcnPrecision(FcnPrecisionName(p)), p);
  }
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseFcnPrecision("fp16"), std::invalid_argument, "'fp16': expected 'fp32', 'bf16' or 'auto'");
  EXPECT_EQ(ResolveFcnPrecision(FcnPrecision::kFloat32), FcnPrecision::kFloat32);
  EXPECT_EQ(ResolveFcnPrecision(FcnPrecision::kBFloat16), FcnPrecision::kBFloat16);
  EXPECT_EQ(ResolveFcnPrecision(FcnPrecision::kAuto),
            CpuHasFastBFloat16() ? FcnPrecision::kBFloat16 : FcnPrecision::kFloat32);
}

TEST(FcnPrecisionTest, BFloat16MapsStayWithinAPercentOfTheFloat32Maps) {
  FcnModel model(FcnArchitecture::Default(), FcnTask::kGrasp, 7);
  const FloatImage input = Ramp(64);
  const std::vector<FloatImage> fp32 = model.Forward(input);
  model.SetInferencePrecision(FcnPrecision::kBFloat16);
  EXPECT_EQ(model.inference_precision(), FcnPrecision::kBFloat16);
  const std::vector<FloatImage> bf16 = model.Forward(input);
  const float difference = MaxAbsDifference(fp32, bf16);
  EXPECT_GT(difference, 0.0f) << "the bfloat16 copy did not run";
  EXPECT_LT(difference, 0.01f * Range(fp32));
  // Back to float32: exactly the float32 outputs again (the weights were never rounded).
  model.SetInferencePrecision(FcnPrecision::kFloat32);
  EXPECT_EQ(MaxAbsDifference(fp32, model.Forward(input)), 0.0f);
}

TEST(FcnPrecisionTest, LoadingWeightsAndCloningCarryOverToTheBFloat16Copy) {
  const fs::path dir = fs::path(::testing::TempDir()) / "tracepick_fcn_precision";
  fs::create_directories(dir);
  const std::string path = (dir / "suction.pt").string();
  const FcnModel source(FcnArchitecture::Tiny(), FcnTask::kSuction, 21);
  source.SaveWeights(path);
  const FloatImage input = Ramp(32);

  FcnModel model(FcnArchitecture::Tiny(), FcnTask::kSuction, 3);  // other weights
  model.SetInferencePrecision(FcnPrecision::kBFloat16);
  const std::vector<FloatImage> before = model.Forward(input);
  model.LoadWeights(path);
  const std::vector<FloatImage> after = model.Forward(input);
  FcnModel reference = source.Clone();
  reference.SetInferencePrecision(FcnPrecision::kBFloat16);
  EXPECT_EQ(MaxAbsDifference(after, reference.Forward(input)), 0.0f) << "the copy kept the old weights";
  EXPECT_GT(MaxAbsDifference(before, after), 0.0f);

  const FcnModel clone = model.Clone();
  EXPECT_EQ(clone.inference_precision(), FcnPrecision::kBFloat16);
  EXPECT_EQ(MaxAbsDifference(after, clone.Forward(input)), 0.0f);
}

TEST(NetworkPairRunnerTest, GivesWhatTheNetworksGiveOneAfterTheOther) {
  const FcnModel suction(FcnArchitecture::Tiny(), FcnTask::kSuction, 1);
  const FcnModel grasp(FcnArchitecture::Tiny(), FcnTask::kGrasp, 2);
  const FloatImage input = Ramp(40);
  NetworkPairRunner runner;
  std::vector<FloatImage> s, g;
  for (int repeat = 0; repeat < 3; ++repeat) {  // the workers wait for the next call
    runner.Run(&suction, &grasp, input, &s, &g);
    ASSERT_EQ(s.size(), 1u);
    ASSERT_EQ(g.size(), 4u);
    EXPECT_LT(MaxAbsDifference(s, suction.Forward(input)), 1e-6f);
    EXPECT_LT(MaxAbsDifference(g, grasp.Forward(input)), 1e-6f);
  }
  runner.Run(nullptr, &grasp, input, &s, &g);
  EXPECT_TRUE(s.empty());
  EXPECT_EQ(g.size(), 4u);
}

TEST(NetworkPairRunnerTest, ANetworkThatThrowsIsRethrownAndTheRunnerStaysUsable) {
  const testing::FakeNetwork bad(1, [](const FloatImage&) -> std::vector<FloatImage> {
    throw std::runtime_error("FakeNetwork: out of memory");
  });
  const FcnModel grasp(FcnArchitecture::Tiny(), FcnTask::kGrasp, 2);
  NetworkPairRunner runner;
  std::vector<FloatImage> s, g;
  TRACEPICK_EXPECT_THROWS_MESSAGE(runner.Run(&grasp, &bad, Ramp(16), &g, &s), std::runtime_error, "out of memory");
  // Bad input is the network's own error, with its size.
  TRACEPICK_EXPECT_THROWS_MESSAGE(runner.Run(&grasp, nullptr, FloatImage(2, 2), &g, &s), std::invalid_argument,
                                  "2 x 2 px");
  runner.Run(&grasp, nullptr, Ramp(16), &g, &s);
  EXPECT_EQ(g.size(), 4u);
}

TEST(NetworkPairRunnerTest, ConcurrentCallersTakeTurns) {
  const FcnModel suction(FcnArchitecture::Tiny(), FcnTask::kSuction, 1);
  const FcnModel grasp(FcnArchitecture::Tiny(), FcnTask::kGrasp, 2);
  NetworkPairRunner runner;
  std::vector<std::vector<FloatImage>> s(4), g(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] { runner.Run(&suction, &grasp, Ramp(24 + 4 * t), &s[t], &g[t]); });
  }
  for (auto& thread : threads) thread.join();
  for (int t = 0; t < 4; ++t) {
    EXPECT_LT(MaxAbsDifference(s[t], suction.Forward(Ramp(24 + 4 * t))), 1e-6f) << "caller " << t;
    EXPECT_LT(MaxAbsDifference(g[t], grasp.Forward(Ramp(24 + 4 * t))), 1e-6f) << "caller " << t;
  }
}

TEST(FcnPredictorTest, ParallelNetworksPredictWhatSequentialOnesDo) {
  auto suction = std::make_shared<FcnModel>(FcnArchitecture::Tiny(), FcnTask::kSuction, 4);
  auto grasp = std::make_shared<FcnModel>(FcnArchitecture::Tiny(), FcnTask::kGrasp, 5);
  FcnPredictorConfig config;
  config.preprocess.crop_size = 32;
  const FcnPredictor sequential(suction, grasp, config);
  config.parallel_networks = true;
  const FcnPredictor parallel(suction, grasp, config);
  DepthImage depth(64, 48, 0.5f);
  for (int v = 20; v < 30; ++v)
    for (int u = 25; u < 40; ++u) depth.set(u, v, 0.47f);
  const FcnPrediction a = sequential.Predict(depth, Eigen::Vector2d(30, 25));
  const FcnPrediction b = parallel.Predict(depth, Eigen::Vector2d(30, 25));
  ASSERT_TRUE(a.ok()) << a.message;
  ASSERT_TRUE(b.ok()) << b.message;
  EXPECT_EQ(a.suction.u, b.suction.u);
  EXPECT_EQ(a.suction.v, b.suction.v);
  EXPECT_NEAR(a.suction.quality, b.suction.quality, 1e-6);
  EXPECT_EQ(a.grasp.u, b.grasp.u);
  EXPECT_NEAR(a.grasp.theta, b.grasp.theta, 1e-6);
}

}  // namespace
}  // namespace tracepick::perception
