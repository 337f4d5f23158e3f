#include "tracepick/systems/motion/kinematics/joint_limits.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "tracepick/systems/motion/kinematics/kinematic_chain.h"

namespace tracepick::motion {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<std::string> UrJointNames() {
  return {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"};
}

Eigen::VectorXd Vec6(double a, double b, double c, double d, double e, double f) {
  Eigen::VectorXd v(6);
  v << a, b, c, d, e, f;
  return v;
}

// UR10 (CB3 and e-Series) velocities: 120 deg/s for base and shoulder, 180 deg/s for the
// others (UR10 manual v3.13 / UR10e manual v5.8, via Universal_Robots_ROS2_Description
// config/ur10/joint_limits.yaml).
Eigen::VectorXd Ur10Velocity() {
  const double v120 = 120.0 * kPi / 180.0, v180 = kPi;
  return Vec6(v120, v120, v180, v180, v180, v180);
}

// UR publishes no joint acceleration limits. 5 rad/s^2 is the placeholder of
// Universal_Robots_ROS2_Description config/ur10/joint_limits.yaml; for scale, URScript movej
// defaults to a = 1.4 rad/s^2 and ur_rtde clamps commands at 40 rad/s^2.
Eigen::VectorXd Ur10Acceleration() { return Eigen::VectorXd::Constant(6, 5.0); }

std::string Fmt(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

std::string JointLimitViolation::ToString() const {
  return "joint " + std::to_string(index) + " (" + joint_name + ") = " + Fmt(value) + " is outside [" + Fmt(lower) +
         ", " + Fmt(upper) + "]";
}

JointLimits::JointLimits(std::string name, std::vector<std::string> joint_names, Eigen::VectorXd lower,
                         Eigen::VectorXd upper, Eigen::VectorXd velocity, Eigen::VectorXd acceleration)
    : name_(std::move(name)),
      joint_names_(std::move(joint_names)),
      lower_(std::move(lower)),
      upper_(std::move(upper)),
      velocity_(std::move(velocity)),
      acceleration_(std::move(acceleration)) {
  const Eigen::Index n = static_cast<Eigen::Index>(joint_names_.size());
  if (lower_.size() != n || upper_.size() != n || velocity_.size() != n || acceleration_.size() != n) {
    throw std::logic_error("JointLimits '" + name_ + "': " + std::to_string(n) + " joint names but " +
                           std::to_string(lower_.size()) + " lower, " + std::to_string(upper_.size()) + " upper, " +
                           std::to_string(velocity_.size()) + " velocity and " + std::to_string(acceleration_.size()) +
                           " acceleration limits");
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::string where = "JointLimits '" + name_ + "': joint " + std::to_string(i) + " (" + joint_names_[i] + ")";
    if (std::isnan(lower_[i]) || std::isnan(upper_[i]) || lower_[i] > upper_[i]) {
      throw std::logic_error(where + ": needs lower <= upper, got [" + Fmt(lower_[i]) + ", " + Fmt(upper_[i]) + "]");
    }
    if (!(velocity_[i] > 0.0) || !(acceleration_[i] > 0.0)) {
      throw std::logic_error(where + ": velocity and acceleration limits must be > 0, got " + Fmt(velocity_[i]) +
                             " and " + Fmt(acceleration_[i]));
    }
  }
}

JointLimits JointLimits::Ur10Default() {
  // UR10 manual: +-360 deg on every joint. (Universal_Robots_ROS2_Description narrows the elbow
  // to +-180 deg because the upper arm blocks it beyond that; use a custom set for that.)
  const double two_pi = 2.0 * kPi;
  return JointLimits("ur10_default", UrJointNames(), Eigen::VectorXd::Constant(6, -two_pi),
                     Eigen::VectorXd::Constant(6, two_pi), Ur10Velocity(), Ur10Acceleration());
}

JointLimits JointLimits::ThesisTable41() {
  // Thesis table 4.1 "Joint Limits" (rad), verbatim:
  //   Shoulder Pan Joint (2.094, 2.16)   Shoulder Lift Joint (-pi, pi)   Elbow (1.0472, pi)
  //   Wrist 1 (2.9, 2 pi)                Wrist 2 (-pi, pi)               Wrist 3 (-pi, pi)
  // The shoulder-pan range as printed is only 0.066 rad (3.8 deg) wide, which looks like a typo
  // in the source (2.094 rad is 120 deg; perhaps (-2.094, 2.16) was meant). It is kept verbatim
  // as a named set; choose another set for real work.
  return JointLimits("thesis_table_4_1", UrJointNames(), Vec6(2.094, -kPi, 1.0472, 2.9, -kPi, -kPi),
                     Vec6(2.16, kPi, kPi, 2.0 * kPi, kPi, kPi), Ur10Velocity(), Ur10Acceleration());
}

std::vector<std::string> JointLimits::NamedSetNames() { return {"ur10_default", "thesis_table_4_1"}; }

JointLimits JointLimits::Named(const std::string& name) {
  if (name == "ur10_default") return Ur10Default();
  if (name == "thesis_table_4_1") return ThesisTable41();
  std::string known;
  for (const std::string& n : NamedSetNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::logic_error("JointLimits: no named set '" + name + "' (known: " + known + ")");
}

JointLimits JointLimits::FromChain(const KinematicChain& chain, std::string name) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // URDF writers put velocity="0" for "not given"; it becomes unlimited here.
  const Eigen::VectorXd velocity = chain.velocity_limits().unaryExpr([](double v) { return v > 0.0 ? v : kInf; });
  return JointLimits(std::move(name), chain.joint_names(), chain.lower_limits(), chain.upper_limits(), velocity,
                     Eigen::VectorXd::Constant(chain.num_joints(), kInf));
}

void JointLimits::CheckSize(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  if (q.size() != size()) {
    throw std::logic_error("JointLimits '" + name_ + "': q has " + std::to_string(q.size()) + " entries, the set has " +
                           std::to_string(size()) + " joints");
  }
}

bool JointLimits::Contains(const Eigen::Ref<const Eigen::VectorXd>& q, double tolerance) const {
  CheckSize(q);
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    if (!(q[i] >= lower_[i] - tolerance && q[i] <= upper_[i] + tolerance)) return false;
  }
  return true;
}

std::optional<JointLimitViolation> JointLimits::FindViolation(const Eigen::Ref<const Eigen::VectorXd>& q,
                                                              double tolerance) const {
  CheckSize(q);
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    if (!(q[i] >= lower_[i] - tolerance && q[i] <= upper_[i] + tolerance)) {
      return JointLimitViolation{static_cast<int>(i), joint_names_[i], q[i], lower_[i], upper_[i]};
    }
  }
  return std::nullopt;
}

void JointLimits::CheckContains(const Eigen::Ref<const Eigen::VectorXd>& q, double tolerance) const {
  if (const auto violation = FindViolation(q, tolerance)) {
    throw std::runtime_error("JointLimits '" + name_ + "': " + violation->ToString());
  }
}

}  // namespace tracepick::motion
