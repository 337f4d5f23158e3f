// FcnPredictorBlock at its ports (fake networks).
#include "tracepick/perception/fcn/fcn_predictor_block.h"

#include <gtest/gtest.h>

#include "tracepick/perception/camera_intrinsics.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/framework/testing/port_harness.h"
#include "fake_network.h"

namespace tracepick::perception {
namespace {

using systems::testing::PortHarness;
using testing::Bump;
using testing::FakeNetwork;

std::shared_ptr<const FcnPredictor> MakePredictor() {
  auto suction = std::make_shared<FakeNetwork>(1, [](const FloatImage& x) {
    return std::vector<FloatImage>{Bump(static_cast<int>(x.rows()), 10, 14)};
  });
  auto grasp = std::make_shared<FakeNetwork>(4, [](const FloatImage& x) {
    const int s = static_cast<int>(x.rows());
    return std::vector<FloatImage>{Bump(s, 20, 6), FloatImage::Constant(s, s, 1.0f), FloatImage::Zero(s, s),
                                   FloatImage::Constant(s, s, 0.2f)};
  });
  FcnPredictorConfig config;
  config.preprocess.crop_size = 32;
  return std::make_shared<FcnPredictor>(suction, grasp, config);
}

struct Scene {
  CameraIntrinsics K = CameraIntrinsics::FromHorizontalFov(64, 48, 1.0);
  DepthImage depth{64, 48, 0.5f};
};

TEST(FcnPredictorBlockTest, OutputsCandidatesInFullImagePixelsAndTheMaps) {
  FcnPredictorBlock block(MakePredictor());
  PortHarness h(block);
  Scene scene;
  h.Fix("depth", scene.depth).Fix("intrinsics", scene.K).Fix("roi_center", Eigen::Vector2d(40, 30));
  // Crop window CenteredAt(40, 30, 32): (24, 14).
  const auto& suction = h.Eval<SuctionCandidate>("suction");
  ASSERT_TRUE(suction.found);
  EXPECT_DOUBLE_EQ(suction.u, 34.0);
  EXPECT_DOUBLE_EQ(suction.v, 28.0);
  const auto& grasp = h.Eval<GraspCandidate>("grasp");
  ASSERT_TRUE(grasp.found);
  EXPECT_DOUBLE_EQ(grasp.u, 44.0);
  EXPECT_DOUBLE_EQ(grasp.v, 20.0);
  EXPECT_NEAR(grasp.theta, M_PI / 4, 1e-5);  // sin 2 theta = 1, cos 2 theta = 0
  EXPECT_NEAR(grasp.width_px, 30.0, 1e-3);
  EXPECT_FALSE(h.Eval<FcnCandidates>("top_k").suction.empty());
  const auto& maps = h.Eval<FcnQualityMaps>("quality_maps");
  EXPECT_EQ(maps.suction_quality.rows(), 32);
  EXPECT_EQ(maps.grasp_angle.cols(), 32);
  EXPECT_EQ(maps.window.u0, 24);
  EXPECT_TRUE(h.Eval<FcnPrediction>("status").ok());
  EXPECT_TRUE(block.HasDirectFeedthrough(2, 0));  // roi_center -> suction

  // A new ROI changes the cached prediction.
  h.Fix("roi_center", Eigen::Vector2d(20, 20));
  EXPECT_DOUBLE_EQ(h.Eval<SuctionCandidate>("suction").u, 14.0);
}

TEST(FcnPredictorBlockTest, RoiOutsideTheImageIsAStatusNotAnException) {
  FcnPredictorBlock block(MakePredictor());
  PortHarness h(block);
  Scene scene;
  h.Fix("depth", scene.depth).Fix("intrinsics", scene.K).Fix("roi_center", Eigen::Vector2d(-5, 30));
  EXPECT_FALSE(h.Eval<SuctionCandidate>("suction").found);
  EXPECT_FALSE(h.Eval<GraspCandidate>("grasp").found);
  EXPECT_EQ(h.Eval<FcnPrediction>("status").status, FcnPredictionStatus::kRoiOutsideImage);
}

TEST(FcnPredictorBlockTest, MisuseNamesTheBlock) {
  FcnPredictorBlock block(MakePredictor());
  PortHarness h(block);
  Scene scene;
  h.Fix("depth", DepthImage(32, 32, 0.5f)).Fix("intrinsics", scene.K).Fix("roi_center", Eigen::Vector2d(10, 10));
  TRACEPICK_EXPECT_THROWS_MESSAGE(h.Eval<SuctionCandidate>("suction"), std::invalid_argument,
                                  "FcnPredictorBlock '::" + block.get_name() + "': the depth image is 32 x 32 px");
  h.Fix("depth", scene.depth).Fix("roi_center", Eigen::Vector2d(NAN, 10));
  TRACEPICK_EXPECT_THROWS_MESSAGE(h.Eval<SuctionCandidate>("suction"), std::invalid_argument, "not finite");
  TRACEPICK_EXPECT_THROWS_MESSAGE(FcnPredictorBlock(nullptr), std::invalid_argument, "null");
}

}  // namespace
}  // namespace tracepick::perception
