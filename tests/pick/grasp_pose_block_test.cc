#include "tracepick/systems/pick/grasp_pose_block.h"

#include <gtest/gtest.h>

#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/framework/testing/port_harness.h"

namespace tracepick::pick {
namespace {

using perception::CameraIntrinsics;
using perception::DepthImage;
using systems::testing::PortHarness;

// A camera 0.8 m above the table looking straight down at a flat surface 0.5 m away.
struct FlatScene {
  CameraIntrinsics K = CameraIntrinsics::RealSenseD435iDepth640x480();
  DepthImage depth{K.width(), K.height(), 0.5f};
  Eigen::Isometry3d X_RC = [] {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear().col(0) = -Eigen::Vector3d::UnitY();
    X.linear().col(1) = -Eigen::Vector3d::UnitX();
    X.linear().col(2) = -Eigen::Vector3d::UnitZ();
    X.translation() = Eigen::Vector3d(0.6, 0.0, 0.8);
    return X;
  }();

  void FixAll(PortHarness* h, const PixelTarget& target) const {
    h->Fix("depth", depth).Fix("intrinsics", K).Fix("X_RC", X_RC).Fix("target", target);
  }
};

TEST(GraspPoseBlockTest, TurnsAPixelIntoASuctionTargetBelowTheCamera) {
  GraspPoseBlock block;
  PortHarness h(block);
  FlatScene scene;
  scene.FixAll(&h, PixelTarget{scene.K.cx(), scene.K.cy(), std::nullopt});
  const GraspPoseResult& grasp = h.Eval<GraspPoseResult>("grasp");
  ASSERT_TRUE(grasp.ok()) << grasp.reason();
  EXPECT_TRUE(grasp.X_RT.translation().isApprox(Eigen::Vector3d(0.6, 0.0, 0.3), 1e-6));
  // The tool z axis points into the surface (down); the pre-grasp is backed off above it.
  EXPECT_TRUE(grasp.X_RT.linear().col(2).isApprox(-Eigen::Vector3d::UnitZ(), 1e-6));
  const double offset = block.solver().config().pre_grasp_offset;
  EXPECT_TRUE(grasp.X_RT_pre.translation().isApprox(Eigen::Vector3d(0.6, 0.0, 0.3 + offset), 1e-6));
  EXPECT_TRUE(block.HasDirectFeedthrough(3, 0));  // target -> grasp
}

TEST(GraspPoseBlockTest, DataFailuresAreAStatusNotAnException) {
  GraspPoseBlock block;
  PortHarness h(block);
  FlatScene scene;
  scene.FixAll(&h, PixelTarget{-10.0, 5.0, std::nullopt});
  EXPECT_EQ(h.Eval<GraspPoseResult>("grasp").status, GraspPoseStatus::kPixelOutsideImage);
  EXPECT_TRUE(h.Eval<GraspPoseResult>("grasp").X_RT.matrix().allFinite());
  DepthImage holes(scene.K.width(), scene.K.height(), 0.0f);
  h.Fix("depth", holes).Fix("target", PixelTarget{100.0, 100.0, std::nullopt});
  EXPECT_EQ(h.Eval<GraspPoseResult>("grasp").status, GraspPoseStatus::kNoValidDepth);
}

TEST(GraspPoseBlockTest, MisuseNamesTheBlock) {
  GraspPoseSolverConfig jaw;
  jaw.tool = GraspTool::kJaw;
  GraspPoseBlock block(jaw);
  PortHarness h(block);
  FlatScene scene;
  scene.FixAll(&h, PixelTarget{320.0, 240.0, std::nullopt});
  TRACEPICK_EXPECT_THROWS_MESSAGE(h.Eval<GraspPoseResult>("grasp"), std::invalid_argument,
                                  "GraspPoseBlock '::" + block.get_name() + "'");
  h.Fix("target", PixelTarget{320.0, 240.0, 0.3});
  EXPECT_TRUE(h.Eval<GraspPoseResult>("grasp").ok());
  h.Fix("depth", DepthImage(320, 240, 0.5f));
  EXPECT_THROW(h.Eval<GraspPoseResult>("grasp"), std::invalid_argument);
}

}  // namespace
}  // namespace tracepick::pick
