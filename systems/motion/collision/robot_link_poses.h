#pragma once

#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tracepick/systems/motion/kinematics/robot_model.h"

namespace tracepick::motion {

/// Forward kinematics of a whole RobotModel tree: the pose X_RL of every link L in the root
/// link's frame R for one joint vector (KinematicChain does one serial chain; collision checking
/// needs every link, side branches such as the two fingers included).
///
/// Positions q: one entry per movable joint that is not a mimic, in GetMovableJointNames() order
/// (position_names()). A mimic joint is not a degree of freedom, so it takes
/// multiplier * q(master) + offset rather than an entry of its own; for the UR10 model that is
/// the six arm joints and finger_left_joint (7 entries; finger_right_joint follows the left one).
///
/// The traversal order (parents before children) and every constant transform are precomputed,
/// so CalcPoses with an output of the right size does not allocate. The object copies what it
/// needs from the model. Const methods are safe to call from several threads.
class RobotLinkPoses {
 public:
  explicit RobotLinkPoses(const RobotModel& model);

  const std::string& model_name() const { return model_name_; }
  int num_positions() const { return static_cast<int>(position_names_.size()); }
  /// The joints q refers to, in order.
  const std::vector<std::string>& position_names() const { return position_names_; }
  /// Position limits of those joints (rad or m; +-inf for continuous joints).
  const Eigen::VectorXd& lower_limits() const { return lower_; }
  const Eigen::VectorXd& upper_limits() const { return upper_; }

  int num_links() const { return static_cast<int>(link_names_.size()); }
  /// Link names in the model's link order: the order of CalcPoses' output.
  const std::vector<std::string>& link_names() const { return link_names_; }
  /// std::logic_error naming `name` when the model has no such link.
  int GetLinkIndex(const std::string& name) const;

  /// X_RL of every link, in link_names() order, written into *X_RL (resized only when its size
  /// differs from num_links(), so a reused vector means no allocation). Joint limits are not
  /// enforced: FK is defined everywhere. Throws std::logic_error for a wrong size or a
  /// non-finite entry of q, naming the joint.
  void CalcPoses(const Eigen::Ref<const Eigen::VectorXd>& q, std::vector<Eigen::Isometry3d>* X_RL) const;
  std::vector<Eigen::Isometry3d> CalcPoses(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// X_RL of one link (computes the whole tree; for a single frame in a loop use KinematicChain).
  Eigen::Isometry3d CalcPose(const Eigen::Ref<const Eigen::VectorXd>& q, const std::string& link) const;

  /// The positions of all movable joints (GetMovableJointNames() order) with the mimic
  /// couplings applied: what a URDF consumer such as a visualiser needs.
  Eigen::VectorXd CalcAllJointPositions(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  /// The checks CalcPoses does on q (size, finite), as std::logic_error naming the joint.
  void CheckPositions(const Eigen::Ref<const Eigen::VectorXd>& q) const;

 private:
  // One joint in traversal order. A movable joint is turned so that its axis is its z axis
  // (R_PJ, p_PJ include that turn; R_post undoes it for the child), so the motion is a plain
  // Rz(theta) or a translation along z.
  struct Step {
    int parent_link;
    int child_link;
    Eigen::Matrix3d R_PJ;
    Eigen::Vector3d p_PJ;
    Eigen::Matrix3d R_post;
    bool movable;
    bool prismatic;
    int position;       // index into q (the master's for a mimic), -1 for fixed joints
    double multiplier;  // joint value = multiplier * q[position] + offset
    double offset;
  };

  std::string model_name_;
  std::vector<std::string> position_names_;
  std::vector<std::string> link_names_;
  std::unordered_map<std::string, int> link_index_;
  std::vector<Step> steps_;
  int root_link_ = 0;
  // Per movable joint (GetMovableJointNames() order): which q entry drives it and how.
  std::vector<int> all_joint_position_;
  std::vector<double> all_joint_multiplier_;
  std::vector<double> all_joint_offset_;
  Eigen::VectorXd lower_, upper_;
};

}  // namespace tracepick::motion
