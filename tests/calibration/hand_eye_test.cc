#include "tracepick/perception/calibration/hand_eye_calibration.h"

#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "tracepick/perception/calibration/charuco_board.h"
#include "tracepick/perception/calibration/rigid_registration.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "tracepick/systems/tracepen/hand_eye_simulation.h"

namespace tracepick::perception {
namespace {

using tracepen::HandEyeSimConfig;

HandEyeSimConfig Config() {
  HandEyeSimConfig c;
  c.X_EC = tracepen::DefaultSimulatedXEC();
  return c;
}

TEST(CharucoBoardTest, RenderedBoardIsDetectedAtItsTruePose) {
  const HandEyeSimConfig config = Config();
  const CharucoBoardMeshes meshes = BuildCharucoBoardMeshes(config.board, 0.0);
  Eigen::Isometry3d X_RC = Eigen::Isometry3d::Identity();
  X_RC.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();  // looking down
  X_RC.translation() = config.X_RB * meshes.centre_B + Eigen::Vector3d(0.02, -0.01, 0.45);
  const CharucoDetection d = DetectCharucoBoard(tracepen::RenderBoardImage(config, X_RC), config.board, config.K);
  ASSERT_TRUE(d.ok) << d.reason;
  EXPECT_EQ(d.corners, config.board.corner_count());
  const Eigen::Isometry3d X_CB_true = X_RC.inverse() * config.X_RB;
  EXPECT_LT(TranslationError(d.X_CB, X_CB_true), 1e-3);
  EXPECT_LT(RotationError(d.X_CB, X_CB_true), 0.2 * M_PI / 180);
  EXPECT_LT(d.reprojection_rms_px, 0.5);
}

TEST(CharucoBoardTest, BadSpecsAreRejected) {
  CharucoBoardSpec even;
  even.squares_y = 6;
  TRACEPICK_EXPECT_THROWS_MESSAGE(even.Validate(), std::invalid_argument, "squares_y = 6 is even");
  CharucoBoardSpec big_marker;
  big_marker.marker_length = 0.05;
  TRACEPICK_EXPECT_THROWS_MESSAGE(big_marker.Validate(), std::invalid_argument, "marker_length must be in (0, square_length");
  const HandEyeSimConfig config = Config();
  TRACEPICK_EXPECT_THROWS_MESSAGE(DetectCharucoBoard(ColorImage(10, 10), config.board, config.K), std::invalid_argument,
                                  "the image is 10x10 but the intrinsics are 1280x720");
}

TEST(HandEyeTest, StrategyGivesFifteenPosesAboutThePivot) {
  const Eigen::Isometry3d X_RC0(Eigen::Translation3d(0.5, 0, 0.5) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  const Eigen::Vector3d pivot(0.5, 0, 0);
  const auto poses = HandEyeStrategyCameraPoses(X_RC0, pivot, 0.2);
  ASSERT_EQ(poses.size(), 15u);
  for (const auto& X : poses) {
    EXPECT_NEAR((X.translation() - pivot).norm(), 0.5, 0.05 + 1e-12);
    // Still looking at the pivot.
    EXPECT_NEAR((X.inverse() * pivot).normalized().z(), 1.0, 1e-12);
  }
  EXPECT_NEAR(RotationError(poses[1], X_RC0), 0.2, 1e-12);
}

TEST(HandEyeTest, AllFiveMethodsRecoverTheCameraFromRenderedChArUcoViews) {
  const HandEyeSimConfig config = Config();
  const tracepen::HandEyeSimResult result = tracepen::SimulateHandEyeCalibration(config);
  EXPECT_EQ(result.used, 15);
  ASSERT_EQ(result.methods.size(), 5u);
  for (const auto& m : result.methods) {
    std::cout << HandEyeMethodName(m.method) << ": translation error " << m.translation_error_m * 1e3 << " mm, rotation error "
              << m.rotation_error_rad * 180 / M_PI << " deg\n";
    // Andreff's joint linear solution is the most noise-sensitive (opencv#17986, #24871): it
    // misses the 1 mm goal in this simulation; the other four meet it.
    const double limit = m.method == HandEyeMethod::kAndreff ? 2e-3 : 1e-3;
    EXPECT_LT(m.translation_error_m, limit) << HandEyeMethodName(m.method);
    EXPECT_LT(m.rotation_error_rad, 0.1 * M_PI / 180) << HandEyeMethodName(m.method);
  }
}

TEST(HandEyeTest, ExactPosesAreRecoveredExactlyAndBadInputRejected) {
  const Eigen::Isometry3d X_EC = tracepen::DefaultSimulatedXEC();
  const Eigen::Isometry3d X_RB(Eigen::Translation3d(0.6, 0.1, 0.0));
  const Eigen::Isometry3d X_RC0(Eigen::Translation3d(0.6, 0.1, 0.5) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  std::vector<Eigen::Isometry3d> X_RE, X_CB;
  for (const auto& X_RC : HandEyeStrategyCameraPoses(X_RC0, X_RB.translation(), 0.3)) {
    X_RE.push_back(X_RC * X_EC.inverse());
    X_CB.push_back(X_RC.inverse() * X_RB);
  }
  for (HandEyeMethod m : AllHandEyeMethods()) {
    const Eigen::Isometry3d X = CalibrateHandEye(X_RE, X_CB, m);
    std::cout << HandEyeMethodName(m) << " exact: " << TranslationError(X, X_EC) << " m, " << RotationError(X, X_EC) << " rad\n";
    EXPECT_LT(TranslationError(X, X_EC), 1e-6) << HandEyeMethodName(m);
    EXPECT_LT(RotationError(X, X_EC), 1e-6) << HandEyeMethodName(m);
  }
  EXPECT_EQ(ParseHandEyeMethod("daniilidis"), HandEyeMethod::kDaniilidis);
  TRACEPICK_EXPECT_THROWS_MESSAGE(ParseHandEyeMethod("foo"), std::invalid_argument, "unknown hand-eye method 'foo'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(CalibrateHandEye({X_RE[0], X_RE[1]}, {X_CB[0], X_CB[1]}, HandEyeMethod::kTsai),
                                  std::invalid_argument, "needs at least 3 samples");
  X_RE[2].linear() *= 2.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(CalibrateHandEye(X_RE, X_CB, HandEyeMethod::kTsai), std::invalid_argument, "sample 2 X_RE");
}

}  // namespace
}  // namespace tracepick::perception
