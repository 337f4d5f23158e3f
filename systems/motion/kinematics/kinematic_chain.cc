#include "tracepick/systems/motion/kinematics/kinematic_chain.h"

#include <cmath>
#include <stdexcept>

namespace tracepick::motion {
namespace {

// Applies one step's constant transform and joint motion to (R, p) = X_R(current frame).
template <typename Step>
inline void Advance(const Step& step, double q, Eigen::Matrix3d* R, Eigen::Vector3d* p) {
  *p += *R * step.p;
  *R = *R * step.R;
  if (step.prismatic) {
    *p += R->col(2) * q;
  } else {
    // R * Rz(q), touching only the two columns that change.
    const double c = std::cos(q), s = std::sin(q);
    const Eigen::Vector3d x = R->col(0);
    R->col(0) = c * x + s * R->col(1);
    R->col(1) = c * R->col(1) - s * x;
  }
}

}  // namespace

KinematicChain::KinematicChain(const RobotModel& model, const std::string& root_link, const std::string& tip_frame)
    : root_(root_link), tip_(tip_frame) {
  // X_acc: from the last moved frame (or R) to the current frame along the path.
  Eigen::Isometry3d X_acc = Eigen::Isometry3d::Identity();
  for (int j : model.GetJointPath(root_link, tip_frame)) {
    const RobotJoint& joint = model.joints()[j];
    if (!joint.is_movable()) {
      X_acc = X_acc * joint.X_PJ;
      continue;
    }
    // Turn the joint frame so that its axis is z: J' = J Q. The child frame is then
    // C = J' Motion_z(q) Q^T, so Q^T starts the next constant.
    const Eigen::Matrix3d Q = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), joint.axis).toRotationMatrix();
    Eigen::Isometry3d X_Q = Eigen::Isometry3d::Identity();
    X_Q.linear() = Q;
    const Eigen::Isometry3d X_step = X_acc * joint.X_PJ * X_Q;
    steps_.push_back(Step{X_step.linear(), X_step.translation(), joint.type == JointType::kPrismatic});
    joint_names_.push_back(joint.name);
    joint_types_.push_back(joint.type);
    X_acc = X_Q.inverse();
  }
  R_last_F_ = X_acc.linear();
  p_last_F_ = X_acc.translation();

  const int n = num_joints();
  lower_.resize(n);
  upper_.resize(n);
  velocity_.resize(n);
  effort_.resize(n);
  for (int i = 0; i < n; ++i) {
    const RobotJoint& joint = model.GetJoint(joint_names_[i]);
    lower_[i] = joint.lower;
    upper_[i] = joint.upper;
    velocity_[i] = joint.velocity_limit;
    effort_[i] = joint.effort_limit;
  }
}

void KinematicChain::CheckQ(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  if (q.size() != num_joints()) {
    throw std::logic_error("KinematicChain " + root_ + " -> " + tip_ + ": q has " + std::to_string(q.size()) +
                           " entries, the chain has " + std::to_string(num_joints()) + " joints");
  }
  for (int i = 0; i < q.size(); ++i) {
    if (!std::isfinite(q[i])) {
      throw std::logic_error("KinematicChain " + root_ + " -> " + tip_ + ": q[" + std::to_string(i) + "] (" +
                             joint_names_[i] + ") is not finite: " + std::to_string(q[i]));
    }
  }
}

Eigen::Isometry3d KinematicChain::CalcPose(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  CheckQ(q);
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < steps_.size(); ++i) Advance(steps_[i], q[i], &R, &p);
  Eigen::Isometry3d X_RF;
  X_RF.linear() = R * R_last_F_;
  X_RF.translation() = p + R * p_last_F_;
  X_RF.makeAffine();
  return X_RF;
}

Eigen::MatrixXd KinematicChain::CalcJacobian(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  Eigen::MatrixXd J(6, num_joints());
  Eigen::Isometry3d X_RF;
  CalcPoseAndJacobian(q, &X_RF, J);
  return J;
}

void KinematicChain::CalcPoseAndJacobian(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Isometry3d* X_RF,
                                         Eigen::Ref<Eigen::MatrixXd> J) const {
  CheckQ(q);
  if (X_RF == nullptr) throw std::logic_error("KinematicChain::CalcPoseAndJacobian: X_RF is null");
  if (J.rows() != 6 || J.cols() != num_joints()) {
    throw std::logic_error("KinematicChain " + root_ + " -> " + tip_ + ": the Jacobian must be 6 x " +
                           std::to_string(num_joints()) + ", got " + std::to_string(J.rows()) + " x " +
                           std::to_string(J.cols()));
  }
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < steps_.size(); ++i) {
    const Step& step = steps_[i];
    const Eigen::Vector3d origin = p + R * step.p;
    const Eigen::Vector3d axis = R * step.R.col(2);
    // Revolute columns hold (axis, joint origin) until the tip position is known.
    if (step.prismatic) {
      J.col(i) << Eigen::Vector3d::Zero(), axis;
    } else {
      J.col(i) << axis, origin;
    }
    Advance(step, q[i], &R, &p);
  }
  const Eigen::Vector3d p_RF = p + R * p_last_F_;
  for (size_t i = 0; i < steps_.size(); ++i) {
    if (!steps_[i].prismatic) {
      const Eigen::Vector3d axis = J.col(i).head<3>();
      J.col(i).tail<3>() = axis.cross(p_RF - J.col(i).tail<3>());
    }
  }
  X_RF->linear() = R * R_last_F_;
  X_RF->translation() = p_RF;
  X_RF->makeAffine();
}

}  // namespace tracepick::motion
