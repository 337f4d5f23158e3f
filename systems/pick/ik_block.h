#pragma once

#include <functional>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tracepick/systems/framework/leaf_system.h"
#include "tracepick/systems/motion/kinematics/joint_limits.h"
#include "tracepick/systems/motion/kinematics/ur_kinematics.h"

namespace tracepick::pick {

/// The answer of an IkBlock: the chosen joints, or why there are none.
struct IkAnswer {
  bool ok{false};
  motion::Vector6d q{motion::Vector6d::Zero()};  ///< the solution (the seed when !ok)
  int num_solutions{0};                          ///< in-limit analytic solutions found (all yaws)
  int num_rejected{0};                           ///< of those, refused by the validity filter
  std::string reason;                            ///< "solved", or why not
};

/// Inverse kinematics of a UR arm for one tool frame, as a block.
///
///   X_RT (Eigen::Isometry3d) ──▶ ┌─────────┐ ──▶ answer (IkAnswer)
///   q_seed (6, rad)          ──▶ │ IkBlock │ ──▶ q (6, rad)
///                                └─────────┘
///
/// X_RT is the target pose of the tool frame T (tcp, tcp_s or tcp_c) in the robot base frame R.
/// All analytic solutions within the joint limits are computed (systems/motion/kinematics), nearest
/// to the seed first; the first one the optional validity filter accepts (e.g. a collision check)
/// is returned; with free yaw, over targets turned about the tool z axis. Outputs are computed on
/// demand and cached until an input changes, so the IK runs
/// only when the sequencer asks. `q` is the answer's q: the seed when there is no solution, never
/// NaN.
class IkBlock final : public systems::LeafSystem {
 public:
  /// Says whether a joint solution may be used (true = accept).
  using Filter = std::function<bool(const motion::Vector6d& q)>;

  /// `X_ET`: the tool frame in the flange frame (RobotModel::CalcFixedPose("tool0", tool)).
  /// `free_yaw_samples` > 0 treats rotation about the tool z axis as free (a suction pad does not
  /// care): the target is also tried rotated by k * 2 pi / free_yaw_samples about its z axis and
  /// the solution nearest the seed over all of them wins. 0 solves the exact pose.
  IkBlock(motion::UrKinematics kinematics, const Eigen::Isometry3d& X_ET, motion::JointLimits limits,
          Filter filter = nullptr, int free_yaw_samples = 0);

  const motion::JointLimits& limits() const { return limits_; }

 private:
  void CalcAnswer(const systems::Context& context, IkAnswer* answer) const;
  void CalcQ(const systems::Context& context, Eigen::VectorXd* q) const;

  motion::UrKinematics kinematics_;
  Eigen::Isometry3d X_ET_;
  motion::JointLimits limits_;
  Filter filter_;
  int free_yaw_samples_;
};

}  // namespace tracepick::pick
