#pragma once

#include <Eigen/Geometry>

#include "tracepick/perception/camera_intrinsics.h"

namespace tracepick::perception {

// The thesis's projection between robot and image coordinates (section 3.3.2, eq. 3.26-3.31) in
// the project's notation. The thesis's camera pose "^C T_R" (eq. 3.27) maps robot coordinates into
// the camera: it is X_CR = X_RC^-1, where X_RC (the pose of the camera C in the robot base R) is
// what the camera driver and the kinematics report.

/// Eq. 3.28: the pixel of the robot-frame point p_R, p_C = X_RC^-1 p_R projected by K. The flags
/// say whether it is in front of the camera and inside the image. Throws std::invalid_argument for
/// a non-finite point or an X_RC that is not a rigid transform (CheckRigidTransform).
PixelProjection RobotPointToPixel(const Eigen::Vector3d& p_R, const Eigen::Isometry3d& X_RC, const CameraIntrinsics& K);

/// Eq. 3.29-3.31 with the depth the image lost: the robot-frame point seen at pixel (u, v) at
/// z-depth `depth` (m, along the optical axis, as the depth image stores it), p_R = X_RC K^-1
/// (u, v, 1) depth. Throws std::invalid_argument as CameraIntrinsics::BackProject does, and for a
/// bad X_RC.
Eigen::Vector3d PixelToRobotPoint(double u, double v, double depth, const Eigen::Isometry3d& X_RC,
                                  const CameraIntrinsics& K);

/// Throws std::invalid_argument ("<who>: <name> ...") unless X is finite with a proper rotation
/// (|R^T R - I| <= 1e-6 entrywise, det R > 0): a scaled or mirrored pose would silently distort
/// every grasp computed from it.
void CheckRigidTransform(const char* who, const char* name, const Eigen::Isometry3d& X);

}  // namespace tracepick::perception
