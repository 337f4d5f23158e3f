#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tracepick::perception {

/// The five solvers of cv::calibrateHandEye (AX = XB).
enum class HandEyeMethod { kTsai, kPark, kHoraud, kAndreff, kDaniilidis };
const char* HandEyeMethodName(HandEyeMethod method);  ///< "tsai", "park", ...
/// Parses a name as printed by HandEyeMethodName; throws std::invalid_argument listing them.
HandEyeMethod ParseHandEyeMethod(const std::string& name);
std::vector<HandEyeMethod> AllHandEyeMethods();

/// Eye-in-hand calibration: X_EC (camera C in the flange E) from samples i of the flange pose
/// X_RE[i] (robot kinematics) and the board pose X_CB[i] (camera detection), the board fixed in R.
/// Throws std::invalid_argument for fewer than 3 samples, different counts, non-rigid or
/// non-finite poses, and std::runtime_error if OpenCV returns a non-finite or non-rigid result.
Eigen::Isometry3d CalibrateHandEye(const std::vector<Eigen::Isometry3d>& X_RE,
                                   const std::vector<Eigen::Isometry3d>& X_CB, HandEyeMethod method);

/// The sample poses of the thesis's strategy (section 4.3.4, the MoveIt plugin's advice): the
/// start camera pose X_RC0, then rotations of it by +-`angle` about the camera's x, y and z axes,
/// about the pairs xy, xz, yz and about all three (normalized axis) — 1 + 7 x 2 = 15 poses.
/// Each rotation pivots about the point p_R_pivot (the board centre), so the board stays in view,
/// and the camera then steps along its optical axis by -10 %, 0 or +10 % of the start range in
/// turn (so the motions do not all share one fixed point).
std::vector<Eigen::Isometry3d> HandEyeStrategyCameraPoses(const Eigen::Isometry3d& X_RC0,
                                                          const Eigen::Vector3d& p_R_pivot, double angle);

}  // namespace tracepick::perception
