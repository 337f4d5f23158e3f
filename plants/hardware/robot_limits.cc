#include "tracepick/plants/hardware/robot_limits.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "tracepick/systems/motion/kinematics/joint_limits.h"

namespace tracepick::hardware {

RobotLimits RobotLimits::FromJointLimits(const motion::JointLimits& limits) {
  if (limits.size() != plants::kArmJointCount)
    throw std::invalid_argument("RobotLimits: joint limit set '" + limits.name() + "' has " +
                                std::to_string(limits.size()) + " joints, expected 6");
  RobotLimits r;
  r.q_min = limits.lower();
  r.q_max = limits.upper();
  r.v_max = limits.velocity();
  if (limits.acceleration().size() == 6) r.a_max = limits.acceleration();
  return r;
}

void RobotLimits::Validate() const {
  for (int i = 0; i < 6; ++i) {
    if (!(q_min[i] < q_max[i]))
      throw std::invalid_argument("RobotLimits: joint " + std::to_string(i) + " q_min " + std::to_string(q_min[i]) +
                                  " is not below q_max " + std::to_string(q_max[i]));
    if (!(v_max[i] > 0) || !(a_max[i] > 0))
      throw std::invalid_argument("RobotLimits: joint " + std::to_string(i) + " v_max/a_max must be > 0");
  }
  for (int k = 0; k < 3; ++k)
    if (!(workspace_min[k] < workspace_max[k]))
      throw std::invalid_argument(std::string("RobotLimits: workspace ") + "xyz"[k] + " min " +
                                  std::to_string(workspace_min[k]) + " is not below max " +
                                  std::to_string(workspace_max[k]));
}

std::optional<std::string> FindLimitViolation(const RobotLimits& L, const plants::ArmVector& q,
                                              const plants::ArmVector& q_prev, const plants::ArmVector& v_prev,
                                              double dt) {
  std::ostringstream s;
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(q[i])) {
      s << "joint " << i << " command is " << q[i];
      return s.str();
    }
    if (q[i] < L.q_min[i] || q[i] > L.q_max[i]) {
      s << "joint " << i << " position " << q[i] << " rad is outside [" << L.q_min[i] << ", " << L.q_max[i] << "]";
      return s.str();
    }
  }
  const plants::ArmVector v = (q - q_prev) / dt;
  for (int i = 0; i < 6; ++i)
    if (std::abs(v[i]) > L.v_max[i] * (1 + 1e-9)) {
      s << "joint " << i << " velocity " << v[i] << " rad/s (step " << q[i] - q_prev[i] << " rad in " << dt
        << " s) exceeds " << L.v_max[i];
      return s.str();
    }
  for (int i = 0; i < 6; ++i) {
    const double a = (v[i] - v_prev[i]) / dt;
    if (std::abs(a) > L.a_max[i] * (1 + 1e-9)) {
      s << "joint " << i << " acceleration " << a << " rad/s^2 exceeds " << L.a_max[i];
      return s.str();
    }
  }
  if (L.tool_position) {
    const Eigen::Vector3d p = L.tool_position(q);
    for (int k = 0; k < 3; ++k)
      if (p[k] < L.workspace_min[k] || p[k] > L.workspace_max[k]) {
        s << "tool position " << "xyz"[k] << " = " << p[k] << " m is outside the workspace box [" << L.workspace_min[k]
          << ", " << L.workspace_max[k] << "]";
        return s.str();
      }
  }
  return std::nullopt;
}

}  // namespace tracepick::hardware
