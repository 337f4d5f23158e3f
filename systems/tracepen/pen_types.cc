#include "tracepick/systems/tracepen/pen_types.h"

#include <cmath>

namespace tracepick::tracepen {

Eigen::Isometry3d PenTipPoseOnSurface(const Eigen::Vector3d& p_R, const Eigen::Vector3d& n_R) {
  const Eigen::Vector3d z = -n_R.normalized();
  // Any x perpendicular to z; pick the robot axis least aligned with z for conditioning.
  const Eigen::Vector3d helper = std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d x = (helper - helper.dot(z) * z).normalized();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = z.cross(x);
  X.linear().col(2) = z;
  X.translation() = p_R;
  return X;
}

}  // namespace tracepick::tracepen
