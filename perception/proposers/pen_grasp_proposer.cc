#include "tracepick/perception/proposers/pen_grasp_proposer.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "tracepick/perception/proposers/proposer_inputs.h"

namespace tracepick::perception {

using systems::Context;

void PenGraspProposerConfig::Validate() const {
  if (!(std::isfinite(jaw_max_opening) && jaw_max_opening > 0.0)) {
    std::ostringstream os;
    os << "PenGraspProposerConfig: jaw_max_opening " << jaw_max_opening << " m must be positive and finite";
    throw std::invalid_argument(os.str());
  }
  if (depth_radius_px < 0) {
    throw std::invalid_argument("PenGraspProposerConfig: depth_radius_px " + std::to_string(depth_radius_px) +
                                " must be >= 0");
  }
}

GraspCandidates ProposePenGrasps(const DepthImage& depth, const CameraIntrinsics& intrinsics,
                                 const Eigen::Vector2d& roi_center, const PenGraspProposerConfig& config) {
  config.Validate();
  CheckProposerInputs(depth, intrinsics, roi_center);
  GraspCandidates result;
  int u = 0;
  int v = 0;
  if (!RoiPixel(intrinsics, roi_center, &u, &v)) return result;
  const double z = depth.MedianDepth(u, v, config.depth_radius_px);
  if (!(z > 0.0)) return result;
  result.suction.push_back(SuctionCandidate{true, roi_center.x(), roi_center.y(), 1.0});
  // A fronto-parallel opening of jaw_max_opening at depth z spans f w / z pixels.
  const double width_px = config.jaw_max_opening * std::sqrt(intrinsics.fx() * intrinsics.fy()) / z;
  result.grasp.push_back(GraspCandidate{true, roi_center.x(), roi_center.y(), 0.0, width_px, 1.0});
  return result;
}

PenGraspProposer::PenGraspProposer(const PenGraspProposerConfig& config) : config_(config) {
  config_.Validate();
  const CameraIntrinsics model = CameraIntrinsics::RealSenseD435iDepth640x480();
  DeclareAbstractInputPort(kProposerDepthPort, DepthImage(model.width(), model.height()));
  DeclareAbstractInputPort(kProposerIntrinsicsPort, model);
  DeclareVectorInputPort(kProposerRoiCenterPort, 2);
  DeclareAbstractOutputPort(kProposerTopKPort, &PenGraspProposer::CalcTopK, {all_input_ports_ticket()});
}

void PenGraspProposer::CalcTopK(const Context& context, GraspCandidates* top_k) const {
  const auto& depth = get_input_port(0).Eval<DepthImage>(context);
  const auto& intrinsics = get_input_port(1).Eval<CameraIntrinsics>(context);
  const Eigen::VectorXd& roi = get_input_port(2).Eval(context);
  try {
    *top_k = ProposePenGrasps(depth, intrinsics, Eigen::Vector2d(roi(0), roi(1)), config_);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("PenGraspProposer '" + GetPathName() + "': " + e.what());
  }
}

}  // namespace tracepick::perception
