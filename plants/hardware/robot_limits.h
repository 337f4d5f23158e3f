#pragma once

#include <functional>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "tracepick/plants/plant_ports.h"

namespace tracepick::motion {
class JointLimits;
}

namespace tracepick::hardware {

/// Client-side limits, checked before anything reaches the controller. A command that breaks
/// one is refused (the driver stops and latches a fault) rather than clamped: a controller that
/// asks for the impossible is broken, and silently moving somewhere else hides that.
struct RobotLimits {
  plants::ArmVector q_min{plants::ArmVector::Constant(-2 * M_PI)};
  plants::ArmVector q_max{plants::ArmVector::Constant(2 * M_PI)};
  plants::ArmVector v_max{plants::ArmVector::Constant(M_PI)};        ///< rad/s
  plants::ArmVector a_max{plants::ArmVector::Constant(40.0)};        ///< rad/s^2 (inf: not checked)
  Eigen::Vector3d workspace_min{Eigen::Vector3d::Constant(-1.5)};   ///< TCP position box in R (m)
  Eigen::Vector3d workspace_max{Eigen::Vector3d::Constant(1.5)};
  /// Position of the checked tool frame in R for joint positions q (e.g. FK of tcp); empty: the
  /// workspace box is not checked.
  std::function<Eigen::Vector3d(const plants::ArmVector&)> tool_position;

  /// Joint position/velocity/acceleration limits from a named set (JointLimits::Named).
  static RobotLimits FromJointLimits(const motion::JointLimits& limits);
  /// Throws std::invalid_argument naming a field that is not ordered or not positive.
  void Validate() const;
};

/// The first limit that commanding `q` after `q_prev` (sent `dt` earlier, with velocity
/// `v_prev`) breaks, as a message naming joint/axis, value and limit; nullopt when within all.
std::optional<std::string> FindLimitViolation(const RobotLimits& limits, const plants::ArmVector& q,
                                              const plants::ArmVector& q_prev, const plants::ArmVector& v_prev,
                                              double dt);

}  // namespace tracepick::hardware
