#include "tracepick/systems/motion/collision/robot_link_poses.h"

#include <cmath>
#include <stdexcept>

namespace tracepick::motion {

RobotLinkPoses::RobotLinkPoses(const RobotModel& model) : model_name_(model.name()) {
  for (const RobotLink& link : model.links()) {
    link_index_.emplace(link.name, static_cast<int>(link_names_.size()));
    link_names_.push_back(link.name);
  }
  root_link_ = model.GetLinkIndex(model.root_link().name);

  // Position variables: movable joints without a mimic, in GetMovableJointNames() order.
  const std::vector<std::string> movable = model.GetMovableJointNames();
  std::unordered_map<std::string, int> position_of;
  for (const std::string& name : movable) {
    const RobotJoint& joint = model.GetJoint(name);
    if (joint.mimic) continue;
    position_of.emplace(name, static_cast<int>(position_names_.size()));
    position_names_.push_back(name);
  }
  lower_.resize(num_positions());
  upper_.resize(num_positions());
  for (int i = 0; i < num_positions(); ++i) {
    const RobotJoint& joint = model.GetJoint(position_names_[i]);
    lower_[i] = joint.lower;
    upper_[i] = joint.upper;
  }
  for (const std::string& name : movable) {
    const RobotJoint& joint = model.GetJoint(name);
    if (joint.mimic) {
      all_joint_position_.push_back(position_of.at(joint.mimic->joint));
      all_joint_multiplier_.push_back(joint.mimic->multiplier);
      all_joint_offset_.push_back(joint.mimic->offset);
    } else {
      all_joint_position_.push_back(position_of.at(name));
      all_joint_multiplier_.push_back(1.0);
      all_joint_offset_.push_back(0.0);
    }
  }

  // Breadth-first from the root: every step's parent pose is known when it runs.
  std::vector<std::vector<int>> joints_below(link_names_.size());
  for (size_t j = 0; j < model.joints().size(); ++j) {
    joints_below[link_index_.at(model.joints()[j].parent_link)].push_back(static_cast<int>(j));
  }
  std::vector<int> queue{root_link_};
  for (size_t head = 0; head < queue.size(); ++head) {
    for (int j : joints_below[queue[head]]) {
      const RobotJoint& joint = model.joints()[j];
      Step step;
      step.parent_link = queue[head];
      step.child_link = link_index_.at(joint.child_link);
      step.movable = joint.is_movable();
      step.prismatic = joint.type == JointType::kPrismatic;
      Eigen::Matrix3d Q = Eigen::Matrix3d::Identity();
      if (step.movable) {
        Q = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), joint.axis).toRotationMatrix();
      }
      step.R_PJ = joint.X_PJ.linear() * Q;
      step.p_PJ = joint.X_PJ.translation();
      step.R_post = Q.transpose();
      if (!step.movable) {
        step.position = -1;
        step.multiplier = 0.0;
        step.offset = 0.0;
      } else if (joint.mimic) {
        step.position = position_of.at(joint.mimic->joint);
        step.multiplier = joint.mimic->multiplier;
        step.offset = joint.mimic->offset;
      } else {
        step.position = position_of.at(joint.name);
        step.multiplier = 1.0;
        step.offset = 0.0;
      }
      steps_.push_back(step);
      queue.push_back(step.child_link);
    }
  }
}

int RobotLinkPoses::GetLinkIndex(const std::string& name) const {
  const auto it = link_index_.find(name);
  if (it == link_index_.end()) throw std::logic_error("robot model '" + model_name_ + "' has no link '" + name + "'");
  return it->second;
}

void RobotLinkPoses::CheckPositions(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  if (q.size() != num_positions()) {
    std::string names;
    for (const std::string& name : position_names_) names += (names.empty() ? "" : ", ") + name;
    throw std::logic_error("robot model '" + model_name_ + "': q has " + std::to_string(q.size()) +
                           " entries, expected " + std::to_string(num_positions()) + " (" + names + ")");
  }
  for (int i = 0; i < q.size(); ++i) {
    if (!std::isfinite(q[i])) {
      throw std::logic_error("robot model '" + model_name_ + "': q[" + std::to_string(i) + "] (" + position_names_[i] +
                             ") is not finite: " + std::to_string(q[i]));
    }
  }
}

void RobotLinkPoses::CalcPoses(const Eigen::Ref<const Eigen::VectorXd>& q, std::vector<Eigen::Isometry3d>* X_RL) const {
  CheckPositions(q);
  if (X_RL->size() != link_names_.size()) X_RL->resize(link_names_.size());
  std::vector<Eigen::Isometry3d>& X = *X_RL;
  X[root_link_].setIdentity();
  for (const Step& step : steps_) {
    const Eigen::Isometry3d& X_RP = X[step.parent_link];
    Eigen::Isometry3d& X_RC = X[step.child_link];
    Eigen::Matrix3d R = X_RP.linear() * step.R_PJ;
    Eigen::Vector3d p = X_RP.translation() + X_RP.linear() * step.p_PJ;
    if (step.movable) {
      const double value = step.multiplier * q[step.position] + step.offset;
      if (step.prismatic) {
        p += R.col(2) * value;
      } else {
        // R * Rz(value), touching only the two columns that change.
        const double c = std::cos(value), s = std::sin(value);
        const Eigen::Vector3d x = R.col(0);
        R.col(0) = c * x + s * R.col(1);
        R.col(1) = c * R.col(1) - s * x;
      }
      R = R * step.R_post;
    }
    X_RC.linear() = R;
    X_RC.translation() = p;
    X_RC.makeAffine();
  }
}

std::vector<Eigen::Isometry3d> RobotLinkPoses::CalcPoses(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  std::vector<Eigen::Isometry3d> X_RL(link_names_.size());
  CalcPoses(q, &X_RL);
  return X_RL;
}

Eigen::Isometry3d RobotLinkPoses::CalcPose(const Eigen::Ref<const Eigen::VectorXd>& q, const std::string& link) const {
  const int index = GetLinkIndex(link);
  return CalcPoses(q)[index];
}

Eigen::VectorXd RobotLinkPoses::CalcAllJointPositions(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  CheckPositions(q);
  Eigen::VectorXd all(all_joint_position_.size());
  for (size_t i = 0; i < all_joint_position_.size(); ++i) {
    all[i] = all_joint_multiplier_[i] * q[all_joint_position_[i]] + all_joint_offset_[i];
  }
  return all;
}

}  // namespace tracepick::motion
