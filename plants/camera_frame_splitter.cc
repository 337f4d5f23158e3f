#include "tracepick/plants/camera_frame_splitter.h"

namespace tracepick::plants {

CameraFrameSplitter::CameraFrameSplitter() {
  const auto& frame_port = DeclareAbstractInputPort(port_names::kCameraFrame, CameraFrame{});
  const int frame = frame_port.get_index();
  DeclareAbstractOutputPort<perception::DepthImage>(
      "depth", perception::DepthImage(1, 1),
      [this, frame](const systems::Context& context, perception::DepthImage* depth) {
        *depth = get_input_port(frame).Eval<CameraFrame>(context).depth;
      });
  DeclareAbstractOutputPort<perception::CameraIntrinsics>(
      "intrinsics", perception::CameraIntrinsics(1, 1, 1.0, 1.0, 0.0, 0.0),
      [this, frame](const systems::Context& context, perception::CameraIntrinsics* intrinsics) {
        *intrinsics = get_input_port(frame).Eval<CameraFrame>(context).intrinsics;
      });
  DeclareAbstractOutputPort<Eigen::Isometry3d>(
      "X_RC", Eigen::Isometry3d::Identity(), [this, frame](const systems::Context& context, Eigen::Isometry3d* X_RC) {
        *X_RC = get_input_port(frame).Eval<CameraFrame>(context).X_RC;
      });
}

}  // namespace tracepick::plants
