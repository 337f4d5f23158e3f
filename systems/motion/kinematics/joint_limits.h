#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace tracepick::motion {

class KinematicChain;

/// The joint that breaks a JointLimits set, with its value and range.
struct JointLimitViolation {
  int index = -1;
  std::string joint_name;
  double value = 0.0;
  double lower = 0.0;
  double upper = 0.0;

  /// E.g. "joint 0 (shoulder_pan_joint) = 1.5 is outside [2.094, 2.16]".
  std::string ToString() const;
};

/// A named set of per-joint limits: position range [lower, upper] (rad or m), velocity and
/// acceleration magnitudes (per second, per second squared). Unlimited entries are +-inf.
class JointLimits {
 public:
  /// Throws std::logic_error naming the set and joint when the sizes differ, a bound is NaN,
  /// lower > upper, or a velocity or acceleration limit is not > 0.
  JointLimits(std::string name, std::vector<std::string> joint_names, Eigen::VectorXd lower, Eigen::VectorXd upper,
              Eigen::VectorXd velocity, Eigen::VectorXd acceleration);

  /// "ur10_default": the UR10's own limits (+-2 pi, 120/120/180/180/180/180 deg/s, 5 rad/s^2).
  static JointLimits Ur10Default();
  /// "thesis_table_4_1": the positions of the thesis's table 4.1, verbatim; velocity and
  /// acceleration as Ur10Default.
  static JointLimits ThesisTable41();
  /// One of NamedSetNames(); std::logic_error listing them for another name.
  static JointLimits Named(const std::string& name);
  static std::vector<std::string> NamedSetNames();
  /// Position and velocity limits from a chain's model; the URDF has no accelerations (+inf).
  static JointLimits FromChain(const KinematicChain& chain, std::string name = "urdf");

  const std::string& name() const { return name_; }
  int size() const { return static_cast<int>(joint_names_.size()); }
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }
  const Eigen::VectorXd& velocity() const { return velocity_; }
  const Eigen::VectorXd& acceleration() const { return acceleration_; }

  /// True when every q_i lies in [lower_i - tolerance, upper_i + tolerance] (NaN never does).
  /// std::logic_error when q has the wrong size.
  bool Contains(const Eigen::Ref<const Eigen::VectorXd>& q, double tolerance = 0.0) const;
  /// The first joint outside its range, or nothing.
  std::optional<JointLimitViolation> FindViolation(const Eigen::Ref<const Eigen::VectorXd>& q,
                                                   double tolerance = 0.0) const;
  /// std::runtime_error naming the set, joint, value and range when q is outside.
  void CheckContains(const Eigen::Ref<const Eigen::VectorXd>& q, double tolerance = 0.0) const;

 private:
  void CheckSize(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  std::string name_;
  std::vector<std::string> joint_names_;
  Eigen::VectorXd lower_, upper_, velocity_, acceleration_;
};

}  // namespace tracepick::motion
