#include <cmath>

#include <gtest/gtest.h>

#include "tracepick/perception/calibration/rigid_registration.h"
#include "tracepick/perception/camera_projection.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/framework/testing/port_harness.h"
#include "tracepick/systems/tracepen/pen_calibration_simulation.h"
#include "tracepick/systems/tracepen/pen_roi_projector.h"

namespace tracepick::tracepen {
namespace {

using perception::CameraIntrinsics;
using systems::testing::PortHarness;

Eigen::Isometry3d TrackerPose() {
  return Eigen::Isometry3d(Eigen::Translation3d(1.5, 1.0, 1.8) * Eigen::AngleAxisd(2.2, Eigen::Vector3d(0.2, 0.3, 1).normalized()));
}

TEST(PenCalibrationSimulationTest, WholeChainRecoversXRP) {
  PenCalibrationSimConfig config;
  config.X_RP = TrackerPose();
  config.poses = 12;
  config.robot_sigma_m = 0.0;
  config.tracker_sigma_m = 0.0;
  const PenCalibrationSimResult exact = SimulatePenCalibration(config);
  ASSERT_EQ(exact.pairs.p_P.size(), 12u);
  const perception::RigidFit fit = perception::FitLeastSquares(exact.pairs.p_P, exact.pairs.p_R);
  EXPECT_LT(perception::TranslationError(fit.X_RP, config.X_RP), 1e-9);
  EXPECT_LT(perception::RotationError(fit.X_RP, config.X_RP), 1e-9);
  const perception::RigidFit three = perception::FitThreePoint(exact.pairs.p_P, exact.pairs.p_R);
  EXPECT_LT(perception::TranslationError(three.X_RP, config.X_RP), 1e-9);

  // Lighthouse 1 mm per axis (1.7 mm per point) + UR 0.1 mm, 12 poses: the transfer error on
  // 12 other poses is ~2 mm RMS (1.4 mm would be the ideal-geometry figure; the reachable poses
  // cluster), well below a single point's error times sqrt(2).
  config.robot_sigma_m = 0.0001;
  config.tracker_sigma_m = 0.001;
  config.seed = 4;
  const PenCalibrationSimResult noisy = SimulatePenCalibration(config);
  config.seed = 99;
  config.robot_sigma_m = config.tracker_sigma_m = 0.0;
  const PenCalibrationSimResult check = SimulatePenCalibration(config);
  const perception::RigidFit lsq = perception::FitLeastSquares(noisy.pairs.p_P, noisy.pairs.p_R);
  double sum = 0.0;
  for (double e : perception::TransferErrors(lsq.X_RP, check.pairs.p_P, check.pairs.p_R)) sum += e * e;
  EXPECT_LT(std::sqrt(sum / 12), 0.003);
  EXPECT_GT(lsq.rms_m, 0.0003);
}

TEST(PenRoiProjectorTest, PenTipLandsOnItsPixelAndRoundTrips) {
  const Eigen::Isometry3d X_RP = TrackerPose();
  PenRoiProjector projector(X_RP);
  PortHarness h(projector);
  const CameraIntrinsics K = CameraIntrinsics::RealSenseD435iDepth640x480();
  // Flange 0.4 m above the table, camera from the flange by X_EC (eq. 3.27).
  const Eigen::Isometry3d X_RE(Eigen::Translation3d(0.6, 0.05, 0.45) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  const Eigen::Isometry3d X_EC(Eigen::Translation3d(0.0, 0.05, 0.04) * Eigen::AngleAxisd(0.03, Eigen::Vector3d::UnitZ()));
  const Eigen::Isometry3d X_RC = CameraPoseFromFlange(X_RE, X_EC);
  const Eigen::Vector3d p_R(0.62, 0.1, 0.02);
  Eigen::Isometry3d X_PT = Eigen::Isometry3d::Identity();
  X_PT.translation() = X_RP.inverse() * p_R;
  h.Fix(pen_ports::kXPT, X_PT).Fix("X_RC", X_RC).Fix("intrinsics", K);
  const PenRoi roi = h.Eval<PenRoi>("roi");
  ASSERT_TRUE(roi.in_view);
  EXPECT_TRUE(roi.p_R.isApprox(p_R, 1e-12));
  // Pixel -> 3D (with the depth the image would give) -> pixel.
  const double depth = (X_RC.inverse() * p_R).z();
  const Eigen::Vector3d back = perception::PixelToRobotPoint(roi.uv.x(), roi.uv.y(), depth, X_RC, K);
  EXPECT_LT((back - p_R).norm(), 1e-9);
  const Eigen::Vector2d again = perception::RobotPointToPixel(back, X_RC, K).uv;
  EXPECT_LT((again - roi.uv).norm(), 0.1);
  EXPECT_LT((again - roi.uv).norm(), 1e-6);
  // roi_center: the same pixel as a vector, the proposers' input.
  EXPECT_TRUE(h.EvalVector("roi_center").isApprox(roi.uv, 1e-12));
  // Far to the side: not in view.
  X_PT.translation() = X_RP.inverse() * Eigen::Vector3d(2.0, 0.0, 0.0);
  h.Fix(pen_ports::kXPT, X_PT);
  EXPECT_FALSE(h.Eval<PenRoi>("roi").in_view);
  Eigen::Isometry3d scaled = X_RC;
  scaled.linear() *= 2.0;
  h.Fix("X_RC", scaled);
  TRACEPICK_EXPECT_THROWS_MESSAGE(h.Eval<PenRoi>("roi"), std::invalid_argument, "PenRoiProjector '");
}

}  // namespace
}  // namespace tracepick::tracepen
