#include "tracepick/perception/camera_projection.h"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace tracepick::perception {
namespace {

std::string Text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.9g", value);
  return buffer;
}

}  // namespace

void CheckRigidTransform(const char* who, const char* name, const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d R = X.linear();
  if (!X.matrix().allFinite()) throw std::invalid_argument(std::string(who) + ": " + name + " has non-finite entries");
  const double orthogonality = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthogonality > 1e-6 || !(R.determinant() > 0.0)) {
    throw std::invalid_argument(std::string(who) + ": " + name +
                                " is not a rigid transform (max |R^T R - I| = " + Text(orthogonality) +
                                ", det R = " + Text(R.determinant()) + ")");
  }
}

PixelProjection RobotPointToPixel(const Eigen::Vector3d& p_R, const Eigen::Isometry3d& X_RC, const CameraIntrinsics& K) {
  CheckRigidTransform("RobotPointToPixel", "X_RC", X_RC);
  if (!p_R.allFinite()) {
    throw std::invalid_argument("RobotPointToPixel: the point must be finite, got (" + Text(p_R.x()) + ", " +
                                Text(p_R.y()) + ", " + Text(p_R.z()) + ")");
  }
  // R^T (p - t) instead of inverse(): exact for a rigid transform and cheaper.
  const Eigen::Vector3d p_C = X_RC.linear().transpose() * (p_R - X_RC.translation());
  return K.Project(p_C);
}

Eigen::Vector3d PixelToRobotPoint(double u, double v, double depth, const Eigen::Isometry3d& X_RC,
                                  const CameraIntrinsics& K) {
  CheckRigidTransform("PixelToRobotPoint", "X_RC", X_RC);
  return X_RC * K.BackProject(u, v, depth);
}

}  // namespace tracepick::perception
