#pragma once

#include <cmath>
#include <random>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tracepick/systems/motion/kinematics/joint_limits.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"

namespace tracepick::motion::test {

inline const RobotModel& Ur10Model() {
  static const RobotModel model = RobotModel::FromUrdfFile(FindModelFile("ur10/ur10.urdf"));
  return model;
}

// Uniform in [lower, upper] per joint (finite limits).
inline Eigen::VectorXd RandomIn(const JointLimits& limits, std::mt19937_64* rng) {
  Eigen::VectorXd q(limits.size());
  for (int i = 0; i < limits.size(); ++i) {
    q[i] = std::uniform_real_distribution<double>(limits.lower()[i], limits.upper()[i])(*rng);
  }
  return q;
}

inline double PositionError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}

// Rotation angle between the two.
inline double RotationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

// Angle between the z axes of the two.
inline double ZAxisError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  const Eigen::Vector3d za = a.linear().col(2), zb = b.linear().col(2);
  return std::atan2(za.cross(zb).norm(), za.dot(zb));
}

}  // namespace tracepick::motion::test
