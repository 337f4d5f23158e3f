#pragma once

#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>

#include "tracepick/systems/motion/kinematics/robot_joint.h"
#include "tracepick/systems/motion/kinematics/robot_link.h"

namespace tracepick::motion {

/// A tree of links and joints (a robot description) in plain types: what kinematics, collision
/// checking and physics need, without any URDF library in the interface. Named frames such as
/// tool0, tcp, tcp_s and tcp_c are massless links on fixed joints, so every frame is a link.
///
/// Construction checks the whole model (and FromUrdf* the file as well); every problem is a
/// std::runtime_error naming the source, the link or joint and the bad value. Lookups of names
/// that do not exist are API misuse: std::logic_error naming the name.
class RobotModel {
 public:
  /// Parses a URDF file with urdfdom. Errors name the file, then the link/joint and problem:
  /// missing or unreadable file, XML syntax (with line and column), anything urdfdom reports
  /// (even what it would only log and skip, such as an <inertial> without <inertia>), and this
  /// class's checks (see the constructor).
  static RobotModel FromUrdfFile(const std::string& path);
  /// Same for a URDF document in memory; `source_name` stands for the file in messages, and
  /// relative mesh names stay relative.
  static RobotModel FromUrdfString(const std::string& urdf_xml, const std::string& source_name = "<string>");

  /// Builds and checks a model: link and joint names unique and non-empty; one root; every
  /// joint's links exist; each link has at most one parent joint; no cycles; mass finite and
  /// >= 0; inertia finite, symmetric, positive semidefinite and satisfying the triangle
  /// inequality; geometry sizes finite and > 0 (a mesh needs a file name); poses finite; joint
  /// axes non-zero (normalised here); revolute and prismatic joints have finite lower <= upper;
  /// velocity and effort limits >= 0; a mimic names another movable joint that is not a mimic
  /// itself. Continuous joints get position limits of +-inf. `name` is used in messages.
  RobotModel(std::string name, std::vector<RobotLink> links, std::vector<RobotJoint> joints);

  const std::string& name() const { return name_; }
  int num_links() const { return static_cast<int>(links_.size()); }
  int num_joints() const { return static_cast<int>(joints_.size()); }
  int num_movable_joints() const;
  const std::vector<RobotLink>& links() const { return links_; }
  const std::vector<RobotJoint>& joints() const { return joints_; }

  bool HasLink(const std::string& name) const { return link_index_.count(name) > 0; }
  bool HasJoint(const std::string& name) const { return joint_index_.count(name) > 0; }
  /// Indices into links()/joints(); std::logic_error naming `name` when it does not exist.
  int GetLinkIndex(const std::string& name) const;
  int GetJointIndex(const std::string& name) const;
  const RobotLink& GetLink(const std::string& name) const { return links_[GetLinkIndex(name)]; }
  const RobotJoint& GetJoint(const std::string& name) const { return joints_[GetJointIndex(name)]; }

  const RobotLink& root_link() const { return links_[root_]; }
  /// The joint whose child is `link`, or nullptr for the root.
  const RobotJoint* GetParentJoint(const std::string& link) const;
  /// The links one joint below `link`, in joint order.
  std::vector<std::string> GetChildLinkNames(const std::string& link) const;
  /// True when `ancestor` is `descendant` or on its path to the root.
  bool IsAncestor(const std::string& ancestor, const std::string& descendant) const;
  /// Indices of the joints from `ancestor` down to `descendant` (top first; empty when they are
  /// the same link). std::logic_error when `ancestor` is not an ancestor of `descendant`.
  std::vector<int> GetJointPath(const std::string& ancestor, const std::string& descendant) const;
  /// X_AD for two links joined by fixed joints only (e.g. tool0 -> tcp_s); std::logic_error
  /// naming the movable joint otherwise.
  Eigen::Isometry3d CalcFixedPose(const std::string& ancestor, const std::string& descendant) const;
  std::vector<std::string> GetMovableJointNames() const;
  /// Sum of all link masses (kg).
  double CalcTotalMass() const;

 private:
  // `context` starts every error message (e.g. "URDF 'ur10.urdf'"); empty: "robot model '<name>'".
  RobotModel(std::string name, std::vector<RobotLink> links, std::vector<RobotJoint> joints, std::string context);
  // Relative mesh names are resolved against `base_dir` unless it is empty.
  static RobotModel FromUrdf(const std::string& urdf_xml, const std::string& source_name, const std::string& base_dir);

  std::string name_;
  std::vector<RobotLink> links_;
  std::vector<RobotJoint> joints_;
  std::unordered_map<std::string, int> link_index_;
  std::unordered_map<std::string, int> joint_index_;
  std::vector<int> parent_joint_;  // per link, -1 at the root
  std::vector<int> parent_link_;   // per joint
  std::vector<int> child_link_;    // per joint
  int root_ = 0;
};

}  // namespace tracepick::motion
