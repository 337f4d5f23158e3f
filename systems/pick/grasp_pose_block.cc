#include "tracepick/systems/pick/grasp_pose_block.h"

#include <stdexcept>
#include <string>

namespace tracepick::pick {

using perception::CameraIntrinsics;
using perception::DepthImage;

GraspPoseBlock::GraspPoseBlock(const GraspPoseSolverConfig& config) : solver_(config) {
  const CameraIntrinsics model = CameraIntrinsics::RealSenseD435iDepth640x480();
  DeclareAbstractInputPort("depth", DepthImage(model.width(), model.height()));
  DeclareAbstractInputPort("intrinsics", model);
  DeclareAbstractInputPort("X_RC", Eigen::Isometry3d::Identity());
  DeclareAbstractInputPort("target", PixelTarget{});
  DeclareAbstractOutputPort("grasp", &GraspPoseBlock::CalcGrasp, {all_input_ports_ticket()});
}

void GraspPoseBlock::CalcGrasp(const systems::Context& context, GraspPoseResult* grasp) const {
  const auto& depth = get_input_port(0).Eval<DepthImage>(context);
  const auto& intrinsics = get_input_port(1).Eval<CameraIntrinsics>(context);
  const auto& X_RC = get_input_port(2).Eval<Eigen::Isometry3d>(context);
  const auto& target = get_input_port(3).Eval<PixelTarget>(context);
  try {
    *grasp = solver_.Solve(target.u, target.v, depth, intrinsics, X_RC, target.jaw_angle);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("GraspPoseBlock '" + GetPathName() + "': " + e.what());
  }
}

}  // namespace tracepick::pick
