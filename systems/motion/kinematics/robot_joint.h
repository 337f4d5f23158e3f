#pragma once

#include <limits>
#include <optional>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tracepick::motion {

/// The supported URDF joint types (floating and planar joints are rejected when parsing).
enum class JointType { kRevolute, kContinuous, kPrismatic, kFixed };

/// "revolute", "continuous", "prismatic" or "fixed".
const char* to_string(JointType type);

/// URDF <mimic>: q = multiplier * q(joint) + offset.
struct JointMimic {
  std::string joint;
  double multiplier = 1.0;
  double offset = 0.0;
};

/// A joint between a parent link P and a child link C. The joint frame J is fixed in P at
/// `X_PJ`; the child frame C coincides with J at q = 0 and moves relative to J by a rotation of
/// q about `axis` (revolute, continuous) or a translation of q along it (prismatic).
struct RobotJoint {
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  std::string name;
  JointType type = JointType::kFixed;
  std::string parent_link;
  std::string child_link;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit vector in J (and C)
  double lower = -kInf;                             ///< position limits (rad or m); +-inf when unlimited
  double upper = kInf;
  double velocity_limit = kInf;                     ///< rad/s or m/s; inf when not given
  double effort_limit = kInf;                       ///< N m or N; inf when not given
  double damping = 0.0;                             ///< URDF <dynamics>
  double friction = 0.0;
  std::optional<JointMimic> mimic;

  bool is_movable() const { return type != JointType::kFixed; }
  /// X_JC(q): the child frame in the joint frame.
  Eigen::Isometry3d CalcJointMotion(double q) const;
};

}  // namespace tracepick::motion
