#include "tracepick/systems/tracepen/pen_roi_projector.h"

#include <stdexcept>
#include <string>

#include "tracepick/perception/camera_projection.h"
#include "tracepick/systems/tracepen/pen_types.h"

namespace tracepick::tracepen {

Eigen::Isometry3d CameraPoseFromFlange(const Eigen::Isometry3d& X_RE, const Eigen::Isometry3d& X_EC) {
  perception::CheckRigidTransform("CameraPoseFromFlange", "X_RE", X_RE);
  perception::CheckRigidTransform("CameraPoseFromFlange", "X_EC", X_EC);
  return X_RE * X_EC;
}

PenRoiProjector::PenRoiProjector(const Eigen::Isometry3d& X_RP) : X_RP_(X_RP) {
  perception::CheckRigidTransform("PenRoiProjector", "X_RP", X_RP);
  DeclareAbstractInputPort(pen_ports::kXPT, Eigen::Isometry3d::Identity());
  DeclareAbstractInputPort("X_RC", Eigen::Isometry3d::Identity());
  DeclareAbstractInputPort("intrinsics", perception::CameraIntrinsics::RealSenseD435iDepth640x480());
  DeclareAbstractOutputPort("roi", &PenRoiProjector::CalcRoi, {all_input_ports_ticket()});
  DeclareVectorOutputPort("roi_center", 2, &PenRoiProjector::CalcRoiCenter, {all_input_ports_ticket()});
}

void PenRoiProjector::CalcRoiCenter(const systems::Context& context, Eigen::VectorXd* uv) const {
  PenRoi roi;
  CalcRoi(context, &roi);
  *uv = roi.uv;
}

void PenRoiProjector::CalcRoi(const systems::Context& context, PenRoi* roi) const {
  const auto& X_PT = get_input_port(0).Eval<Eigen::Isometry3d>(context);
  const auto& X_RC = get_input_port(1).Eval<Eigen::Isometry3d>(context);
  const auto& K = get_input_port(2).Eval<perception::CameraIntrinsics>(context);
  try {
    if (!X_PT.matrix().allFinite()) throw std::invalid_argument("X_PT is not finite");
    roi->p_R = X_RP_ * X_PT.translation();
    const perception::PixelProjection px = perception::RobotPointToPixel(roi->p_R, X_RC, K);
    roi->uv = px.uv;
    roi->in_front = px.in_front;
    roi->in_view = px.ok();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("PenRoiProjector '" + GetPathName() + "': " + e.what());
  }
}

}  // namespace tracepick::tracepen
