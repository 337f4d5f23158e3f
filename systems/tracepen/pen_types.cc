#include "tracepick/systems/tracepen/pen_types.h"

#include <cmath>

#include "tracepick/common/frames.h"

namespace tracepick::tracepen {

Eigen::Isometry3d PenTipPoseOnSurface(const Eigen::Vector3d& p_R, const Eigen::Vector3d& n_R) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = RotationWithZAxis(-n_R.normalized());  // any x perpendicular to the axis
  X.translation() = p_R;
  return X;
}

}  // namespace tracepick::tracepen
