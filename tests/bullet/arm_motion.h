#pragma once

// Test helpers: tool-down poses, IK onto them and smooth joint moves on a CellWorld.
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "tracepick/plants/bullet/cell_world.h"
#include "tracepick/systems/motion/kinematics/joint_limits.h"
#include "tracepick/systems/motion/kinematics/ur_kinematics.h"

namespace tracepick::bullet::testing {

/// A frame at p with its z axis pointing down (x along W's x), rotated by `tilt` about its y axis
/// (negative tilts lift the jaw side of the gripper, which sits at -x of the pad).
inline Eigen::Isometry3d ToolDown(const Eigen::Vector3d& p, double tilt = 0.0) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  X.linear() = X.linear() * Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()).toRotationMatrix();
  X.translation() = p;
  return X;
}

/// Joint positions that put `frame` (tcp, tcp_s, ...) at X_W_frame, nearest the current ones.
inline plants::ArmVector SolveIk(const CellWorld& world, const std::string& frame, const Eigen::Isometry3d& X_W_frame) {
  const motion::UrKinematics kinematics;
  const Eigen::Isometry3d X_ET = world.robot_model().CalcFixedPose("tool0", frame);
  const motion::UrIkResult result =
      kinematics.SolveTool(X_W_frame, X_ET, world.joint_positions(), motion::JointLimits::Ur10Default());
  if (!result.ok()) throw std::runtime_error(std::string("test IK failed: ") + result.reason());
  return result.best().q;
}

/// Moves the arm to `goal` along a smooth (cosine) joint-space profile over `duration`, sending
/// position and velocity feed-forward commands each control period, then holds for `hold` s.
inline void MoveTo(CellWorld* world, const plants::ArmVector& goal, double duration, double hold = 0.2) {
  const double dt = world->config().servo.control_period;
  const plants::ArmVector start = world->joint_positions();
  const int n = static_cast<int>(std::lround(duration / dt));
  for (int i = 1; i <= n; ++i) {
    const double s = 0.5 - 0.5 * std::cos(M_PI * i / n);
    const double ds = 0.5 * M_PI / duration * std::sin(M_PI * i / n);
    world->SetArmCommand(start + s * (goal - start), ds * (goal - start));
    world->StepControlPeriod();
  }
  world->SetArmCommand(goal);
  const int m = static_cast<int>(std::lround(hold / dt));
  for (int i = 0; i < m; ++i) world->StepControlPeriod();
}

inline void Wait(CellWorld* world, double seconds) {
  const int n = static_cast<int>(std::lround(seconds / world->config().servo.control_period));
  for (int i = 0; i < n; ++i) world->StepControlPeriod();
}

}  // namespace tracepick::bullet::testing
