#pragma once

#include <Eigen/Geometry>

#include "tracepick/perception/camera_intrinsics.h"
#include "tracepick/systems/framework/leaf_system.h"
#include "tracepick/systems/tracepen/pen_types.h"

namespace tracepick::tracepen {

/// Where the pen tip appears in the camera image: the ROI centre for the FCN (thesis 3.3.2).
struct PenRoi {
  Eigen::Vector3d p_R{Eigen::Vector3d::Zero()};  ///< pen tip in the robot base
  Eigen::Vector2d uv{Eigen::Vector2d::Zero()};   ///< pixel (meaningful when in_front)
  bool in_front{false};
  bool in_view{false};  ///< in front and on a pixel of the image
};

/// Eq. 3.27 in the project's notation: X_RC = X_RE X_EC (the thesis's ^C T_R = ^C T_E ^E T_R).
Eigen::Isometry3d CameraPoseFromFlange(const Eigen::Isometry3d& X_RE, const Eigen::Isometry3d& X_EC);

/// Pen tip pose X_PT in P and X_RP to the tip in R, then to a pixel with eq. 3.28
/// (perception::RobotPointToPixel):
///
///   X_PT (Eigen::Isometry3d)                  ──▶ ┌─────────────────┐
///   X_RC (Eigen::Isometry3d)                  ──▶ │ PenRoiProjector │ ──▶ roi (PenRoi)
///   intrinsics (perception::CameraIntrinsics) ──▶ └─────────────────┘ ──▶ roi_center (vector 2: u, v)
///
/// roi_center is roi.uv as a vector, the grasp proposers' ROI input (perception/grasp_candidates.h).
/// X_RP is the pen calibration (a constructor argument). Direct feedthrough from all inputs;
/// a non-rigid X_RC or non-finite pose throws std::invalid_argument naming this block.
class PenRoiProjector final : public systems::LeafSystem {
 public:
  explicit PenRoiProjector(const Eigen::Isometry3d& X_RP);
  const Eigen::Isometry3d& X_RP() const { return X_RP_; }

 private:
  void CalcRoi(const systems::Context& context, PenRoi* roi) const;
  void CalcRoiCenter(const systems::Context& context, Eigen::VectorXd* uv) const;
  Eigen::Isometry3d X_RP_;
};

}  // namespace tracepick::tracepen
