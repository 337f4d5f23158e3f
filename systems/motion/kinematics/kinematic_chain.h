#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tracepick/systems/motion/kinematics/robot_joint.h"
#include "tracepick/systems/motion/kinematics/robot_model.h"

namespace tracepick::motion {

/// The serial chain of a RobotModel from a root link R down to a frame F below it (e.g.
/// base_link -> tcp_s), for fast forward kinematics and Jacobians. Its variables q are the
/// movable joints on the path, top first; fixed joints are folded into constant transforms
/// when the chain is built, so evaluation does no allocation and no name lookup. A mimic joint
/// on the path is an ordinary variable here (the chain does not apply the coupling).
///
/// The chain copies what it needs: it does not refer to the model afterwards. Const methods are
/// safe to call from several threads.
class KinematicChain {
 public:
  /// std::logic_error when a frame does not exist or `root_link` is not above `tip_frame`.
  KinematicChain(const RobotModel& model, const std::string& root_link, const std::string& tip_frame);

  const std::string& root() const { return root_; }
  const std::string& tip() const { return tip_; }
  int num_joints() const { return static_cast<int>(steps_.size()); }
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  const std::vector<JointType>& joint_types() const { return joint_types_; }

  /// Limits of the chain's joints from the model (rad or m; rad/s or m/s; N m or N).
  const Eigen::VectorXd& lower_limits() const { return lower_; }
  const Eigen::VectorXd& upper_limits() const { return upper_; }
  const Eigen::VectorXd& velocity_limits() const { return velocity_; }
  const Eigen::VectorXd& effort_limits() const { return effort_; }

  /// X_RF(q). q must have num_joints() finite entries (std::logic_error naming the joint).
  Eigen::Isometry3d CalcPose(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  /// Geometric Jacobian of F in R, expressed in R, **angular rows on top**:
  /// [w_RF; v_RFo] = J q̇ (Drake's spatial-velocity order), where v_RFo is the velocity of F's
  /// origin. Column i: revolute [a_i; a_i x (p_RFo - p_RJi)], prismatic [0; a_i], with a_i the
  /// joint axis in R.
  Eigen::MatrixXd CalcJacobian(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  /// Both at once without allocating: `J` must be 6 x num_joints() (std::logic_error otherwise).
  void CalcPoseAndJacobian(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Isometry3d* X_RF,
                           Eigen::Ref<Eigen::MatrixXd> J) const;

 private:
  // One movable joint: X_prev_J (from the previous joint's moved frame, or R, to this joint's
  // frame, turned so that the joint axis is its z axis), then a motion along/about z.
  struct Step {
    Eigen::Matrix3d R;
    Eigen::Vector3d p;
    bool prismatic;
  };

  void CheckQ(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  std::string root_;
  std::string tip_;
  std::vector<std::string> joint_names_;
  std::vector<JointType> joint_types_;
  std::vector<Step> steps_;
  Eigen::Matrix3d R_last_F_ = Eigen::Matrix3d::Identity();  // last moved joint frame (or R) -> F
  Eigen::Vector3d p_last_F_ = Eigen::Vector3d::Zero();
  Eigen::VectorXd lower_, upper_, velocity_, effort_;
};

}  // namespace tracepick::motion
