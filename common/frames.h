#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tracepick {

/// A rotation whose z column is the unit vector `z` (the caller normalizes it): x is the robot/world
/// axis least aligned with z (X, or Y when z is within ~25° of X) made orthogonal to z, y = z × x.
/// For frames where only the z direction matters: a pad or pen tip on a surface, a camera looking
/// along a normal, tangent directions of a surface (columns 0 and 1).
inline Eigen::Matrix3d RotationWithZAxis(const Eigen::Vector3d& z) {
  const Eigen::Vector3d helper = std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d x = (helper - helper.dot(z) * z).normalized();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

/// A frame at p whose z axis points straight down (-z of R), x along R's x and y along -y: a
/// tool or camera looking down at the table (OpenCV camera: image u along x_R, v along -y_R).
inline Eigen::Isometry3d LookingDown(const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  X.translation() = p;
  return X;
}

}  // namespace tracepick
