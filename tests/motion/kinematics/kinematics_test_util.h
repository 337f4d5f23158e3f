#pragma once

#include <cmath>
#include <random>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tracepick/systems/motion/kinematics/joint_limits.h"
#include "tracepick/systems/motion/kinematics/models_directory.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"
#include "tracepick/systems/motion/kinematics/ur_ik_result.h"

namespace tracepick::motion::test {

inline const RobotModel& Ur10Model() {
  static const RobotModel model = RobotModel::FromUrdfFile(FindModelFile("ur10/ur10.urdf"));
  return model;
}

// Uniform in [lower, upper] per joint.
inline Vector6d RandomIn(const JointLimits& limits, std::mt19937_64* rng) {
  Vector6d q;
  for (int i = 0; i < 6; ++i) q[i] = std::uniform_real_distribution<double>(limits.lower()[i], limits.upper()[i])(*rng);
  return q;
}

inline double PositionError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}

// Rotation angle between the two (exact for small angles).
inline double RotationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

// Largest |q_i - r_i| modulo 2 pi.
inline double AngleDistance(const Vector6d& q, const Vector6d& r) {
  double worst = 0.0;
  for (int i = 0; i < 6; ++i) worst = std::max(worst, std::abs(std::remainder(q[i] - r[i], 2.0 * M_PI)));
  return worst;
}

}  // namespace tracepick::motion::test
