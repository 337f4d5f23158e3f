#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "tracepick/perception/calibration/charuco_board.h"
#include "tracepick/perception/calibration/hand_eye_calibration.h"
#include "tracepick/perception/camera_intrinsics.h"

namespace tracepick::tracepen {

/// Eye-in-hand calibration in simulation (thesis 4.3.4): a ChArUco board lies on the table, the
/// eye-in-hand camera (true X_EC) visits the thesis strategy's poses
/// (perception::HandEyeStrategyCameraPoses around a top-down view of the board), the renderer
/// draws the board's colour image at each pose (supersampled, box-filtered: anti-aliased edges
/// as a real lens gives), aruco detects it, and cv::calibrateHandEye solves for X_EC.
struct HandEyeSimConfig {
  perception::CharucoBoardSpec board;
  /// Board on the table, printed side up (B's front normal is -z_B: OpenCV's board frame).
  Eigen::Isometry3d X_RB{Eigen::Translation3d(0.6, -0.1, 0.0) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX())};
  Eigen::Isometry3d X_EC{Eigen::Isometry3d::Identity()};  ///< truth (set by the caller)
  perception::CameraIntrinsics K = perception::CameraIntrinsics::RealSenseD435iDepth1280x720();
  int supersample{2};
  double distance_m{0.35};  ///< camera to board centre in the start pose
  double angle_rad{0.26};   ///< strategy rotation (15 deg)
  double robot_sigma_m{0.0};    ///< flange position noise per axis
  double robot_sigma_rad{0.0};  ///< flange rotation noise per axis
  std::uint64_t seed{1};
};

struct HandEyeSimSample {
  Eigen::Isometry3d X_RE{Eigen::Isometry3d::Identity()};  ///< as the robot reports it
  perception::CharucoDetection detection;
};

struct HandEyeMethodResult {
  perception::HandEyeMethod method{perception::HandEyeMethod::kTsai};
  Eigen::Isometry3d X_EC{Eigen::Isometry3d::Identity()};
  double translation_error_m{0.0};
  double rotation_error_rad{0.0};
};

struct HandEyeSimResult {
  std::vector<HandEyeSimSample> samples;  ///< all poses, detected or not
  int used{0};                            ///< samples with a detection
  std::vector<HandEyeMethodResult> methods;  ///< all five, vs the true X_EC
};

/// The default true X_EC: a camera 5 cm off the flange axis, 4 cm out, looking along the flange z.
Eigen::Isometry3d DefaultSimulatedXEC();

/// Runs the procedure. Throws std::runtime_error when fewer than 3 views detect the board.
HandEyeSimResult SimulateHandEyeCalibration(const HandEyeSimConfig& config);

/// Renders the board's colour image seen from X_RC (exposed for tests and the CLI).
perception::ColorImage RenderBoardImage(const HandEyeSimConfig& config, const Eigen::Isometry3d& X_RC);

}  // namespace tracepick::tracepen
