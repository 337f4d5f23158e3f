#include "tracepick/systems/motion/trajectory/kinematic_limits.h"

#include <string>

#include "tracepick/systems/motion/trajectory/trajectory_checks.h"

namespace tracepick::motion {
namespace {

constexpr char kWhere[] = "KinematicLimits";

void CheckEntries(const char* name, const Eigen::VectorXd& values) {
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (!(values[i] > 0.0) || !std::isfinite(values[i])) {
      internal::ThrowBadArgument(kWhere, std::string(name) + " of joint " + std::to_string(i) +
                                             " must be positive and finite, got " +
                                             internal::NumberText(values[i]));
    }
  }
}

void CheckSize(const char* name, const Eigen::VectorXd& values, Eigen::Index expected) {
  if (values.size() != expected) {
    internal::ThrowBadArgument(kWhere, std::string(name) + " has " + std::to_string(values.size()) +
                                           " entries but max_velocity has " + std::to_string(expected));
  }
}

}  // namespace

void KinematicLimits::Validate(bool require_jerk) const {
  if (max_velocity.size() == 0) internal::ThrowBadArgument(kWhere, "max_velocity is empty (no joints)");
  CheckSize("max_acceleration", max_acceleration, max_velocity.size());
  if (require_jerk && !has_jerk()) {
    internal::ThrowBadArgument(kWhere, "max_jerk is empty but a jerk-limited profile was requested");
  }
  if (has_jerk()) CheckSize("max_jerk", max_jerk, max_velocity.size());
  CheckEntries("max_velocity", max_velocity);
  CheckEntries("max_acceleration", max_acceleration);
  CheckEntries("max_jerk", max_jerk);
}

}  // namespace tracepick::motion
